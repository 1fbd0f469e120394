// The Exact table against an independent fine quadrature of the slab integrals
// (ReferenceIntegrator: 2000 midpoint steps per entry, its own transfer-function
// evaluation), on narrow spikes whose nodes are >= 4 bins apart.
// Required: RMS <= 2e-4 over all entries and channels, max <= 2e-3 for d = 0.25, 1, 4 and
// <= 5e-3 for d = 16 (unit distance 1). The front-weighted table (ComputeFrontWeighted)
// against the same quadrature with each step weighted by 1 - w: the same limits, and
// Exact within 1e-5 of BruteForce; with the option on the first table is bit-identical.
#include "PreIntegrationTestUtilities.h"

namespace
{
// The front-weighted table of the same entries: Exact against the weighted quadrature
// and against BruteForce; the first table with the option on equal to exact (option off).
int CheckFrontWeighted(vtkVolumeProperty* property,
  const preint_test::ReferenceIntegrator& reference, const std::vector<double>& exact, double lo,
  double hi, int n, double d, double maxAllowed)
{
  const auto tables =
    preint_test::ComputeTables(property, lo, hi, n, d, vtkPreIntegrationTable::Exact);
  const auto brute =
    preint_test::ComputeTables(property, lo, hi, n, d, vtkPreIntegrationTable::BruteForce);
  const std::vector<double> ref = reference.Table(lo, hi, n, d, 2000, true);
  if (tables[1].size() != ref.size() || brute[1].size() != ref.size())
  {
    std::cerr << "FAILED: no front-weighted table for d = " << d << "\n";
    return 1;
  }
  int failures = 0;
  if (tables[0] != exact)
  {
    std::cerr << "FAILED: d " << d << ": the first table changes with ComputeFrontWeighted on\n";
    ++failures;
  }
  const preint_test::ErrorStats e = preint_test::Compare(tables[1], ref);
  const preint_test::ErrorStats b = preint_test::Compare(tables[1], brute[1]);
  std::cout << "  front-weighted d " << d << ": Exact vs quadrature RMS " << e.Rms << " max "
            << e.Max << " at ";
  preint_test::Describe(std::cout, e.MaxIndex, n);
  std::cout << "; vs BruteForce max " << b.Max << "\n";
  if (!(e.Rms <= 2e-4) || !(e.Max <= maxAllowed))
  {
    std::cerr << "FAILED: front-weighted d " << d << " RMS " << e.Rms << " (<= 2e-4) max "
              << e.Max << " (<= " << maxAllowed << ")\n";
    ++failures;
  }
  if (!(b.Max <= 1e-5))
  {
    std::cerr << "FAILED: front-weighted d " << d << " Exact vs BruteForce max " << b.Max
              << " (<= 1e-5)\n";
    ++failures;
  }
  return failures;
}

// Transfer functions that are not piecewise linear: midpoints and sharpness between opacity
// nodes, an HSV colour function, opacity clamping off with nodes inside the range. The
// reference evaluates them with VTK's own GetValue / GetColor at every step (on a sparse
// subset of entries: that is slow).
int CheckVTKEvaluation()
{
  const int n = 96;
  const double lo = 0.0, hi = 95.0; // nodes >= 4 bins apart
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->ClampingOff(); // 0 below 10 and above 85
  opacity->AddPoint(10, 0.1, 0.5, 0.0);
  opacity->AddPoint(30, 0.0, 0.3, 0.6);
  opacity->AddPoint(36, 0.95, 0.7, 0.9);
  opacity->AddPoint(42, 0.05, 0.5, 0.0);
  opacity->AddPoint(70, 0.4, 0.5, 0.0);
  opacity->AddPoint(85, 0.2, 0.5, 0.0);
  vtkNew<vtkColorTransferFunction> color;
  color->SetColorSpaceToHSV();
  color->AddRGBPoint(10, 1, 0, 0);
  color->AddRGBPoint(36, 0, 0, 1, 0.3, 0.5);
  color->AddRGBPoint(60, 0, 1, 0);
  color->AddRGBPoint(90, 1, 1, 0);
  vtkNew<vtkVolumeProperty> property;
  property->SetScalarOpacity(opacity);
  property->SetColor(color);
  int failures = 0;
  for (double d : { 1.0, 16.0 })
  {
    const std::vector<double> exact =
      preint_test::ComputeTable(property, lo, hi, n, d, vtkPreIntegrationTable::Exact);
    std::vector<double> a, b;
    const double delta = (hi - lo) / (n - 1);
    const int q = 2000;
    for (int j = 0; j < n; j += 5)
    {
      for (int i = 0; i < n; i += 3)
      {
        const double sf = lo + i * delta, sb = lo + j * delta;
        double trans = 1.0, acc[3] = { 0, 0, 0 };
        for (int k = 0; k < q; ++k)
        {
          const double s = sf + (k + 0.5) / q * (sb - sf);
          double c[3];
          color->GetColor(s, c);
          const double alphaU = std::min(std::max(opacity->GetValue(s), 0.0), 1.0 - 1e-30);
          const double alpha = -std::expm1(std::log1p(-alphaU) * d / q);
          for (int m = 0; m < 3; ++m)
          {
            acc[m] += trans * alpha * c[m];
          }
          trans *= 1.0 - alpha;
        }
        const double ref[4] = { acc[0], acc[1], acc[2], 1.0 - trans };
        a.insert(a.end(), ref, ref + 4);
        const double* e = &exact[4 * (static_cast<size_t>(j) * n + i)];
        b.insert(b.end(), e, e + 4);
      }
    }
    const preint_test::ErrorStats e = preint_test::Compare(b, a);
    const double maxAllowed = d >= 16.0 ? 5e-3 : 2e-3;
    std::cout << "VTK evaluation (midpoint/sharpness, HSV, no clamping) d " << d
              << ": Exact vs quadrature RMS " << e.Rms << " max " << e.Max << "\n";
    if (!(e.Rms <= 2e-4) || !(e.Max <= maxAllowed))
    {
      std::cerr << "FAILED: VTK evaluation d " << d << "\n";
      ++failures;
    }
  }
  return failures;
}
}

int TestPreIntegrationTableAccuracy(int, char*[])
{
  const int n = 128;
  const double lo = -50.0, hi = 300.0;
  const int steps = 2000;
  int failures = 0;
  for (int variant = 0; variant < 2; ++variant)
  {
    vtkNew<vtkVolumeProperty> property;
    preint_test::MakeSpikyProperty(property, lo, hi, n, variant);
    const preint_test::ReferenceIntegrator reference(property);
    const double distances[] = { 0.25, 1.0, 4.0, 16.0 };
    for (double d : distances)
    {
      if (variant == 1 && (d == 0.25 || d == 4.0))
      {
        continue; // the gray / u = 2.5 variant: two distances suffice
      }
      const std::vector<double> exact =
        preint_test::ComputeTable(property, lo, hi, n, d, vtkPreIntegrationTable::Exact);
      const std::vector<double> ref = reference.Table(lo, hi, n, d, steps);
      if (exact.size() != ref.size())
      {
        std::cerr << "no table for d = " << d << "\n";
        return 1;
      }
      const preint_test::ErrorStats e = preint_test::Compare(exact, ref);
      const double maxAllowed = d >= 16.0 ? 5e-3 : 2e-3;
      std::cout << "variant " << variant << " d " << d << ": Exact vs quadrature RMS " << e.Rms
                << " max " << e.Max << " at ";
      preint_test::Describe(std::cout, e.MaxIndex, n);
      std::cout << "\n";
      if (!(e.Rms <= 2e-4) || !(e.Max <= maxAllowed))
      {
        std::cerr << "FAILED: variant " << variant << " d " << d << " RMS " << e.Rms << " (<= 2e-4)"
                  << " max " << e.Max << " (<= " << maxAllowed << ")\n";
        ++failures;
      }
      failures += CheckFrontWeighted(property, reference, exact, lo, hi, n, d, maxAllowed);
    }
  }
  failures += CheckVTKEvaluation();
  return failures ? 1 : 0;
}
