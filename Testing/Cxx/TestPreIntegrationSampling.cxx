// The automatic samples per voxel (vtkPreIntegrationSampling, private) reads bricks
// lazily: it must decide exactly as reading every brick would. Asserted on a smooth
// 16-bit field, uint8 noise and a float field, under spikes at several places and widths
// and a smooth ramp:
// - every brick's delta (computed here, brute force, in double) is at most its range (the
//   bound that lets a brick go unread);
// - SamplesPerVoxel == 1 exactly when the brute-force max over bricks of delta times the
//   functions' slope is <= MaximumRatio; GetLastRatio() is at most that max, and above
//   the threshold when 2;
// - a sharp function on the noise reads a small part of the bricks; a new Build forgets
//   the deltas; Clear gives two samples per voxel.
#include "vtkPreIntegrationSampling.h"

#include "vtkColorTransferFunction.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPreIntegrationBricks.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnsignedShortArray.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <random>
#include <vector>

namespace
{
int failures = 0;
void Check(bool ok, const std::string& what)
{
  if (!ok)
  {
    std::cerr << "FAILED: " << what << "\n";
    ++failures;
  }
}

// Brute force: per brick, the largest (|fxy| + |fxz| + |fyz| + max(|fxx|, |fyy|, |fzz|)) / 8
// over its cells at even y and z >= 2 (the documented measure), in double.
std::vector<double> BruteDeltas(vtkDataArray* a, const int n[3], const vtkPreIntegrationBricks& b)
{
  const int* B = b.GetBrickSize();
  const int* C = b.GetCount();
  std::vector<double> out(b.GetNumberOfBricks(), 0.0);
  auto v = [&](int x, int y, int z) { return a->GetComponent(x + n[0] * (y + n[1] * z), 0); };
  for (int z = 2; z + 1 < n[2]; z += 2)
  {
    for (int y = 2; y + 1 < n[1]; y += 2)
    {
      for (int x = 1; x + 1 < n[0]; ++x)
      {
        const double c = v(x, y, z);
        const double exy = v(x + 1, y + 1, z) - v(x, y + 1, z) - v(x + 1, y, z) + c;
        const double exz = v(x + 1, y, z + 1) - v(x, y, z + 1) - v(x + 1, y, z) + c;
        const double eyz = v(x, y + 1, z + 1) - v(x, y, z + 1) - v(x, y + 1, z) + c;
        const double fxx = std::abs(v(x + 1, y, z) - 2 * c + v(x - 1, y, z));
        const double fyy = std::abs(v(x, y + 1, z) - 2 * c + v(x, y - 1, z));
        const double fzz = std::abs(v(x, y, z + 1) - 2 * c + v(x, y, z - 1));
        const double d =
          (std::abs(exy) + std::abs(exz) + std::abs(eyz) + std::max({ fxx, fyy, fzz })) / 8.0;
        const int i = std::min(x / B[0], C[0] - 1) +
          C[0] * (std::min(y / B[1], C[1] - 1) + C[1] * std::min(z / B[2], C[2] - 1));
        out[i] = std::max(out[i], d);
      }
    }
  }
  return out;
}

// The slope the class documents: per bin of 1024 over the range, |d opacity| + min
// opacity * max |d colour|, per scalar unit, raised to each opacity segment's slope; per
// brick, its largest over the bins its range touches.
double BruteRatio(vtkPiecewiseFunction* o, vtkColorTransferFunction* c, const double r[2],
  const vtkPreIntegrationBricks& b, const std::vector<double>& delta)
{
  const int bins = 1024;
  const double bin = (r[1] - r[0]) / (bins - 1);
  std::vector<double> a(bins), rgb(3 * bins), s(bins - 1);
  o->GetTable(r[0], r[1], bins, a.data());
  c->GetTable(r[0], r[1], bins, rgb.data());
  for (int i = 0; i + 1 < bins; ++i)
  {
    double dc = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      dc = std::max(dc, std::abs(rgb[3 * (i + 1) + k] - rgb[3 * i + k]));
    }
    s[i] = (std::abs(a[i + 1] - a[i]) + std::min(a[i], a[i + 1]) * dc) / bin;
  }
  double p[4], q[4];
  for (int j = 1; j < o->GetSize(); ++j)
  {
    o->GetNodeValue(j - 1, p);
    o->GetNodeValue(j, q);
    if (q[0] > p[0])
    {
      const int i0 = std::max(0, static_cast<int>(std::floor((p[0] - r[0]) / bin)));
      const int i1 = std::min(bins - 2, static_cast<int>(std::floor((q[0] - r[0]) / bin)));
      for (int i = i0; i <= i1; ++i)
      {
        s[i] = std::max(s[i], std::abs(q[1] - p[1]) / (q[0] - p[0]));
      }
    }
  }
  double ratio = 0.0;
  for (int i = 0; i < b.GetNumberOfBricks(); ++i)
  {
    const int i0 = std::min(bins - 2, std::max(0, static_cast<int>((b.GetMin(i) - r[0]) / bin)));
    const int i1 = std::min(bins - 2, std::max(i0, static_cast<int>((b.GetMax(i) - r[0]) / bin)));
    ratio = std::max(ratio, delta[i] * *std::max_element(s.begin() + i0, s.begin() + i1 + 1));
  }
  return ratio;
}

void Spike(vtkPiecewiseFunction* o, const double r[2], double at, double halfWidth, double peak)
{
  const double c = r[0] + at * (r[1] - r[0]), w = halfWidth * (r[1] - r[0]);
  o->RemoveAllPoints();
  o->AddPoint(r[0], 0.0);
  o->AddPoint(c - w, 0.0);
  o->AddPoint(c, peak);
  o->AddPoint(c + w, 0.0);
  o->AddPoint(r[1], 0.0);
}

void Case(const char* name, vtkDataArray* a, const int n[3])
{
  vtkPreIntegrationBricks bricks;
  bricks.Build(a, n, false);
  const std::vector<double> delta = BruteDeltas(a, n, bricks);
  bool bounded = true;
  for (int i = 0; i < bricks.GetNumberOfBricks(); ++i)
  {
    bounded = bounded && delta[i] <= bricks.GetMax(i) - bricks.GetMin(i) + 1e-9;
  }
  Check(bounded, std::string(name) + ": every brick's delta is at most its range");

  double r[2];
  a->GetRange(r, 0);
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(r[0], 0.2, 0.3, 1.0);
  color->AddRGBPoint(r[1], 1.0, 0.8, 0.2);
  vtkNew<vtkPiecewiseFunction> o;
  const double widths[] = { 0.003, 0.02, 0.1, 0.45 };
  const double peaks[] = { 0.6, 0.05, 0.005 };
  int ones = 0, twos = 0;
  for (double w : widths)
  {
    for (double peak : peaks)
    {
      for (double at : { 0.3, 0.5, 0.7 })
      {
        Spike(o, r, at, w, peak);
        vtkPreIntegrationSampling s;
        s.Build(a, n, bricks);
        const int got = s.SamplesPerVoxel(o, color, r, bricks);
        const double want = BruteRatio(o, color, r, bricks, delta);
        char what[256];
        std::snprintf(what, sizeof(what), "%s, spike at %.1f half width %.3f peak %.3f: %d sample(s) "
          "per voxel, ratio %.4g, brute force %.4g", name, at, w, peak, got, s.GetLastRatio(), want);
        Check(got == (want <= vtkPreIntegrationSampling::MaximumRatio ? 1 : 2), what);
        Check(s.GetLastRatio() <= want * (1 + 1e-6) + 1e-12 &&
            (got == 1 || s.GetLastRatio() > vtkPreIntegrationSampling::MaximumRatio),
          std::string(what) + " (the ratio)");
        (got == 1 ? ones : twos)++;
        // Cached: the same answer without reading more; a new Build forgets the deltas.
        const double read = s.GetMeasuredFraction();
        Check(s.SamplesPerVoxel(o, color, r, bricks) == got && s.GetMeasuredFraction() == read,
          std::string(what) + " (cached)");
        s.Build(a, n, bricks);
        Check(s.GetMeasuredFraction() == 0.0, std::string(what) + " (a Build forgets)");
        s.Clear();
        Check(s.SamplesPerVoxel(o, color, r, bricks) == 2, std::string(what) + " (Clear)");
      }
    }
  }
  std::cout << name << ": " << ones << " cases at one sample per voxel, " << twos << " at two\n";
}
}

int TestPreIntegrationSampling(int, char*[])
{
  const int n[3] = { 64, 48, 40 };
  const vtkIdType count = static_cast<vtkIdType>(n[0]) * n[1] * n[2];
  std::mt19937 rng(7);

  // A smooth 16-bit field (one sample per voxel under wide functions, two under spikes).
  vtkNew<vtkUnsignedShortArray> smooth;
  smooth->SetNumberOfTuples(count);
  vtkNew<vtkFloatArray> wavy;
  wavy->SetNumberOfTuples(count);
  for (int z = 0; z < n[2]; ++z)
  {
    for (int y = 0; y < n[1]; ++y)
    {
      for (int x = 0; x < n[0]; ++x)
      {
        const double f = std::sin(0.11 * x + 0.05 * y) + std::cos(0.07 * y - 0.03 * z) +
          std::sin(0.09 * z + 0.02 * x);
        const vtkIdType i = x + n[0] * (y + static_cast<vtkIdType>(n[1]) * z);
        smooth->SetValue(i, static_cast<unsigned short>(std::lround(10000.0 + 9000.0 * f)));
        wavy->SetValue(i, static_cast<float>(f * f * f + 0.3 * std::sin(0.8 * x)));
      }
    }
  }
  Case("smooth uint16", smooth, n);
  Case("float", wavy, n);

  // Noise with a quiet region: reading it all is the worst case; a sharp function stops
  // at the first row of bricks over the threshold.
  vtkNew<vtkUnsignedCharArray> noise;
  noise->SetNumberOfTuples(count);
  std::uniform_int_distribution<int> u(0, 255);
  for (vtkIdType i = 0; i < count; ++i)
  {
    noise->SetValue(i, static_cast<unsigned char>(i % n[0] < n[0] / 2 ? 128 : u(rng)));
  }
  Case("uint8 noise", noise, n);
  {
    vtkPreIntegrationBricks bricks;
    bricks.Build(noise, n, false);
    vtkPreIntegrationSampling s;
    s.Build(noise, n, bricks);
    double r[2] = { 0.0, 255.0 };
    vtkNew<vtkPiecewiseFunction> o;
    Spike(o, r, 0.5, 0.01, 0.8);
    vtkNew<vtkColorTransferFunction> color;
    color->AddRGBPoint(0.0, 1.0, 1.0, 1.0);
    color->AddRGBPoint(255.0, 1.0, 1.0, 1.0);
    Check(s.SamplesPerVoxel(o, color, r, bricks) == 2, "noise, sharp: two samples per voxel");
    Check(s.GetMeasuredFraction() > 0.0 && s.GetMeasuredFraction() <= 0.25,
      "noise, sharp: at most a quarter of the bricks read (" +
        std::to_string(s.GetMeasuredFraction()) + ")");
  }
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
