// vtkPreIntegrationSampling: the automatic samples per voxel (one on data smooth enough
// for the transfer functions, else two). CPU only: knows no OpenGL, nothing of the
// slices; the bricks' layout and ranges come from vtkPreIntegrationBricks.
#include "vtkPreIntegrationSampling.h"

#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPreIntegrationBricks.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <type_traits>

namespace
{
constexpr int Bins = 1024; // the transfer functions' slope is measured per bin of the range

// 8 delta of the cells (x, y, z), y and z even and >= 2, per slice pair: Out[(z / 2 *
// Count[1] + by) * Count[0] + bx] = the largest of the brick's cells in that slice. Branch
// free along x (the boundary rows and texels are left out), in integers for 8- and 16-bit
// data, so that the compiler vectorises it.
template <typename T>
struct CellDeltas
{
  using A = typename std::conditional<std::is_integral<T>::value && sizeof(T) <= 2, int,
    double>::type;
  const T* V;
  const int* Size;
  const int* B;
  const int* Count;
  float* Out;
  static A Abs(A v) { return v < 0 ? -v : v; }
  void operator()(vtkIdType p0, vtkIdType p1) const
  {
    const int nx = this->Size[0], ny = this->Size[1], nz = this->Size[2];
    const size_t sy = nx, sz = static_cast<size_t>(nx) * ny;
    for (vtkIdType p = p0; p < p1; ++p)
    {
      const int z = static_cast<int>(2 * p);
      float* out = this->Out + static_cast<size_t>(p) * this->Count[1] * this->Count[0];
      std::fill(out, out + static_cast<size_t>(this->Count[1]) * this->Count[0], 0.0f);
      if (z < 2 || z + 1 >= nz)
      {
        continue;
      }
      std::vector<A> d(nx, 0);
      for (int y = 2; y + 1 < ny; y += 2)
      {
        // The row's deltas first (one pass, vectorised), then their maxima per brick.
        const T* c = this->V + z * sz + y * sy;
        for (int x = 1; x + 1 < nx; ++x)
        {
          const A v = c[x];
          const A exy = A(c[x + sy + 1]) - A(c[x + sy]) - A(c[x + 1]) + v;
          const A exz = A(c[x + sz + 1]) - A(c[x + sz]) - A(c[x + 1]) + v;
          const A eyz = A(c[x + sz + sy]) - A(c[x + sz]) - A(c[x + sy]) + v;
          const A fxx = Abs(A(c[x + 1]) - 2 * v + A(c[x - 1]));
          const A fyy = Abs(A(c[x + sy]) - 2 * v + A(c[x - sy]));
          const A fzz = Abs(A(c[x + sz]) - 2 * v + A(c[x - sz]));
          d[x] = Abs(exy) + Abs(exz) + Abs(eyz) + std::max(fxx, std::max(fyy, fzz));
        }
        float* row = out + std::min(y / this->B[1], this->Count[1] - 1) * this->Count[0];
        for (int b = 0; b < this->Count[0]; ++b)
        {
          const int x0 = b * this->B[0];
          const int x1 = b + 1 == this->Count[0] ? nx : std::min(nx, (b + 1) * this->B[0]);
          A m = 0;
          for (int x = x0; x < x1; ++x)
          {
            m = std::max(m, d[x]);
          }
          row[b] = std::max(row[b], static_cast<float>(m) / 8.0f);
        }
      }
    }
  }
};

template <typename T>
void Deltas(const T* v, const int size[3], const int* brick, const int* count, float* out)
{
  CellDeltas<T> f{ v, size, brick, count, out };
  vtkSMPTools::For(0, (size[2] + 1) / 2, f);
}
}

//------------------------------------------------------------------------------
void vtkPreIntegrationSampling::Build(
  vtkDataArray* scalars, const int size[3], const vtkPreIntegrationBricks& bricks)
{
  this->Delta.clear();
  ++this->BuildTime;
  if (!scalars || scalars->GetNumberOfComponents() != 1 || !scalars->HasStandardMemoryLayout() ||
    bricks.GetNumberOfBricks() == 0)
  {
    return;
  }
  const int* count = bricks.GetCount();
  const int* brick = bricks.GetBrickSize();
  const size_t perSlice = static_cast<size_t>(count[0]) * count[1];
  std::vector<float> slices(perSlice * ((size[2] + 1) / 2));
  bool done = true;
  switch (scalars->GetDataType())
  {
    vtkTemplateMacro(Deltas(static_cast<const VTK_TT*>(scalars->GetVoidPointer(0)), size, brick,
      count, slices.data()));
    default:
      done = false;
  }
  if (!done)
  {
    return;
  }
  // Each brick: the largest of its slices' (slice pair z/2 belongs to brick z / B).
  this->Delta.assign(static_cast<size_t>(bricks.GetNumberOfBricks()), 0.0f);
  for (size_t p = 0; p < slices.size() / perSlice; ++p)
  {
    const int bz = std::min(static_cast<int>(2 * p) / brick[2], count[2] - 1);
    float* d = this->Delta.data() + bz * perSlice;
    const float* s = slices.data() + p * perSlice;
    for (size_t i = 0; i < perSlice; ++i)
    {
      d[i] = std::max(d[i], s[i]);
    }
  }
}

//------------------------------------------------------------------------------
int vtkPreIntegrationSampling::SamplesPerVoxel(vtkPiecewiseFunction* opacity,
  vtkColorTransferFunction* color, const double range[2], const vtkPreIntegrationBricks& bricks)
{
  if (this->Delta.empty() || !opacity || !color || !(range[1] > range[0]) ||
    this->Delta.size() != static_cast<size_t>(bricks.GetNumberOfBricks()))
  {
    this->Ratio = 0.0;
    return 2;
  }
  if (opacity == this->Opacity && color == this->Color &&
    opacity->GetMTime() == this->OpacityTime && color->GetMTime() == this->ColorTime &&
    this->BuildTime == this->ResultBuild && range[0] == this->Range[0] &&
    range[1] == this->Range[1])
  {
    return this->Result;
  }
  this->Opacity = opacity;
  this->Color = color;
  this->OpacityTime = opacity->GetMTime();
  this->ColorTime = color->GetMTime();
  this->ResultBuild = this->BuildTime;
  this->Range[0] = range[0];
  this->Range[1] = range[1];

  // The slope per bin: opacity, plus colour times opacity, per scalar unit; the opacity
  // nodes' segments too, so that a spike narrower than a bin is not missed.
  const double lo = range[0], width = range[1] - range[0], bin = width / (Bins - 1);
  std::vector<double> a(Bins), c(3 * Bins);
  opacity->GetTable(range[0], range[1], Bins, a.data());
  color->GetTable(range[0], range[1], Bins, c.data());
  std::vector<double> slope(Bins - 1);
  for (int i = 0; i + 1 < Bins; ++i)
  {
    double dc = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      dc = std::max(dc, std::abs(c[3 * (i + 1) + k] - c[3 * i + k]));
    }
    slope[i] = (std::abs(a[i + 1] - a[i]) + std::min(a[i], a[i + 1]) * dc) / bin;
  }
  double node[4], last[4] = { 0.0, 0.0, 0.0, 0.0 };
  for (int j = 0; j < opacity->GetSize(); ++j)
  {
    opacity->GetNodeValue(j, node);
    if (j > 0 && node[0] > last[0])
    {
      const double s = std::abs(node[1] - last[1]) / (node[0] - last[0]);
      const int i0 = std::max(0, static_cast<int>(std::floor((last[0] - lo) / bin)));
      const int i1 = std::min(Bins - 2, static_cast<int>(std::floor((node[0] - lo) / bin)));
      for (int i = i0; i <= i1; ++i)
      {
        slope[i] = std::max(slope[i], s);
      }
    }
    std::copy(node, node + 4, last);
  }
  // Range maxima in O(1): level l holds the max of 2^l bins from each bin on.
  std::vector<std::vector<double>> levels{ slope };
  for (int l = 1; (1 << l) <= Bins - 1; ++l)
  {
    const std::vector<double>& p = levels.back();
    std::vector<double> next(p.size());
    const int h = 1 << (l - 1);
    for (size_t i = 0; i < p.size(); ++i)
    {
      next[i] = std::max(p[i], i + h < p.size() ? p[i + h] : 0.0);
    }
    levels.push_back(std::move(next));
  }
  double ratio = 0.0;
  for (int b = 0; b < bricks.GetNumberOfBricks(); ++b)
  {
    const double d = this->Delta[b];
    if (d <= 0.0)
    {
      continue;
    }
    const int i0 = std::min(Bins - 2, std::max(0, static_cast<int>((bricks.GetMin(b) - lo) / bin)));
    const int i1 = std::min(Bins - 2, std::max(i0, static_cast<int>((bricks.GetMax(b) - lo) / bin)));
    int l = 0;
    while ((2 << l) <= i1 - i0 + 1)
    {
      ++l;
    }
    const double s = std::max(levels[l][i0], levels[l][i1 - (1 << l) + 1]);
    ratio = std::max(ratio, d * s);
  }
  this->Ratio = ratio;
  this->Result = ratio <= MaximumRatio ? 1 : 2;
  return this->Result;
}
