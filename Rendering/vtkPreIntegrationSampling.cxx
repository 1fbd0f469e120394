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
#include <functional>
#include <utility>
#include <type_traits>

namespace
{
constexpr int Bins = 1024; // the transfer functions' slope is measured per bin of the range

// 8 delta of the cells (x, y, z), y and z even and >= 2, per item: a slice z of a row
// of bricks (bz, by) gives Out[item * Count[0] + bx] = the largest of the brick's cells in
// that slice. Branch free along x (the boundary rows and texels are left out), in
// integers for 8- and 16-bit data, so that the compiler vectorises it.
template <typename T>
struct CellDeltas
{
  using A = typename std::conditional<std::is_integral<T>::value && sizeof(T) <= 2, int,
    double>::type;
  const T* V;
  const int* Size;
  const int* B;
  const int* Count;
  const std::vector<std::pair<int, int>>* Items; // (row of bricks, slice z)
  float* Out;
  static A Abs(A v) { return v < 0 ? -v : v; }
  void operator()(vtkIdType i0, vtkIdType i1) const
  {
    const int nx = this->Size[0], ny = this->Size[1];
    const size_t sy = nx, sz = static_cast<size_t>(nx) * ny;
    std::vector<A> d(nx, 0);
    for (vtkIdType i = i0; i < i1; ++i)
    {
      const int by = (*this->Items)[i].first % this->Count[1];
      const int z = (*this->Items)[i].second;
      float* out = this->Out + static_cast<size_t>(i) * this->Count[0];
      std::fill(out, out + this->Count[0], 0.0f);
      // The rows y of brick row by (the last takes the remainder), even, >= 2, < ny - 1.
      const int y1 = by + 1 == this->Count[1] ? ny - 1 : std::min(ny - 1, (by + 1) * this->B[1]);
      for (int y = std::max(2, (by * this->B[1] + 1) & ~1); y < y1; y += 2)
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
        for (int b = 0; b < this->Count[0]; ++b)
        {
          const int x0 = std::max(1, b * this->B[0]);
          const int x1 = b + 1 == this->Count[0] ? nx - 1 : std::min(nx - 1, (b + 1) * this->B[0]);
          A m = 0;
          for (int x = x0; x < x1; ++x)
          {
            m = std::max(m, d[x]);
          }
          out[b] = std::max(out[b], static_cast<float>(m) / 8.0f);
        }
      }
    }
  }
};

template <typename T>
void Deltas(const T* v, const int size[3], const int* brick, const int* count,
  const std::vector<std::pair<int, int>>& items, float* out)
{
  CellDeltas<T> f{ v, size, brick, count, &items, out };
  vtkSMPTools::For(0, static_cast<vtkIdType>(items.size()), f);
}

// The functions' slope per bin of the range: opacity, plus colour times opacity, per
// scalar unit; the opacity nodes' segments too, so that a spike narrower than a bin is
// not missed. Level l holds the max of 2^l bins from each bin on (range maxima in O(1)).
std::vector<std::vector<double>> SlopeLevels(
  vtkPiecewiseFunction* opacity, vtkColorTransferFunction* color, const double range[2])
{
  const double lo = range[0], bin = (range[1] - range[0]) / (Bins - 1);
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
  return levels;
}
}

//------------------------------------------------------------------------------
void vtkPreIntegrationSampling::Build(
  vtkDataArray* scalars, const int size[3], const vtkPreIntegrationBricks& bricks)
{
  this->Clear();
  if (!scalars || scalars->GetNumberOfComponents() != 1 || !scalars->HasStandardMemoryLayout() ||
    bricks.GetNumberOfBricks() == 0)
  {
    return;
  }
  switch (scalars->GetDataType())
  {
    vtkTemplateMacro(this->Scalars = scalars);
    default:
      return;
  }
  std::copy(size, size + 3, this->Size);
  this->Delta.assign(static_cast<size_t>(bricks.GetNumberOfBricks()), -1.0f);
  this->RowRead.assign(static_cast<size_t>(bricks.GetCount()[1]) * bricks.GetCount()[2], 0);
}

//------------------------------------------------------------------------------
void vtkPreIntegrationSampling::Clear()
{
  this->Scalars = nullptr;
  this->Delta.clear();
  this->RowRead.clear();
  ++this->BuildTime;
}

//------------------------------------------------------------------------------
double vtkPreIntegrationSampling::GetMeasuredFraction() const
{
  if (this->Delta.empty())
  {
    return 0.0;
  }
  const auto read = std::count_if(this->Delta.begin(), this->Delta.end(), [](float d) { return d >= 0.0f; });
  return static_cast<double>(read) / this->Delta.size();
}

//------------------------------------------------------------------------------
bool vtkPreIntegrationSampling::MeasureRows(
  const std::vector<int>& rows, const vtkPreIntegrationBricks& bricks)
{
  // Slice z belongs to brick row bz = z / B (the last takes the remainder); even z only,
  // 2 <= z < nz - 1.
  const int* count = bricks.GetCount();
  const int* brick = bricks.GetBrickSize();
  const int nz = this->Size[2];
  std::vector<std::pair<int, int>> items;
  for (int r : rows)
  {
    const int bz = r / count[1];
    const int z1 = bz + 1 == count[2] ? nz - 1 : std::min(nz - 1, (bz + 1) * brick[2]);
    for (int z = std::max(2, (bz * brick[2] + 1) & ~1); z < z1; z += 2)
    {
      items.emplace_back(r, z);
    }
  }
  std::vector<float> out(items.size() * count[0]);
  bool done = true;
  switch (this->Scalars->GetDataType())
  {
    vtkTemplateMacro(Deltas(static_cast<const VTK_TT*>(this->Scalars->GetVoidPointer(0)),
      this->Size, brick, count, items, out.data()));
    default:
      done = false;
  }
  if (!done)
  {
    return false;
  }
  for (int r : rows)
  {
    std::fill_n(this->Delta.begin() + static_cast<size_t>(r) * count[0], count[0], 0.0f);
    this->RowRead[r] = 1;
  }
  for (size_t i = 0; i < items.size(); ++i)
  {
    float* d = this->Delta.data() + static_cast<size_t>(items[i].first) * count[0];
    const float* s = out.data() + i * count[0];
    for (int b = 0; b < count[0]; ++b)
    {
      d[b] = std::max(d[b], s[b]);
    }
  }
  return true;
}

//------------------------------------------------------------------------------
int vtkPreIntegrationSampling::SamplesPerVoxel(vtkPiecewiseFunction* opacity,
  vtkColorTransferFunction* color, const double range[2], const vtkPreIntegrationBricks& bricks)
{
  if (!this->Scalars || this->Delta.empty() || !opacity || !color || !(range[1] > range[0]) ||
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

  const double lo = range[0], bin = (range[1] - range[0]) / (Bins - 1);
  const std::vector<std::vector<double>> levels = SlopeLevels(opacity, color, range);
  // Per brick: the slope over its range. A brick whose delta is read counts as it is; one
  // whose bound (range times slope, delta <= range) passes the threshold is to be read.
  const int n = bricks.GetNumberOfBricks();
  const int perRow = bricks.GetCount()[0];
  std::vector<double> slopes(n, 0.0);
  std::vector<double> rowBound(this->RowRead.size(), 0.0); // the largest bound to read
  double ratio = 0.0;
  for (int b = 0; b < n; ++b)
  {
    const double width = bricks.GetMax(b) - bricks.GetMin(b);
    if (!(width > 0.0))
    {
      continue; // constant: no curvature
    }
    const int i0 = std::min(Bins - 2, std::max(0, static_cast<int>((bricks.GetMin(b) - lo) / bin)));
    const int i1 = std::min(Bins - 2, std::max(i0, static_cast<int>((bricks.GetMax(b) - lo) / bin)));
    int l = 0;
    while ((2 << l) <= i1 - i0 + 1)
    {
      ++l;
    }
    slopes[b] = std::max(levels[l][i0], levels[l][i1 - (1 << l) + 1]);
    if (this->Delta[b] >= 0.0f)
    {
      ratio = std::max(ratio, this->Delta[b] * slopes[b]);
    }
    else if (width * slopes[b] > MaximumRatio)
    {
      rowBound[b / perRow] = std::max(rowBound[b / perRow], width * slopes[b]);
    }
  }
  // The rows of bricks to read, the largest bound first (none when the bricks already
  // read decide: a new function on the same data).
  std::vector<std::pair<double, int>> rows;
  for (size_t r = 0; ratio <= MaximumRatio && r < rowBound.size(); ++r)
  {
    if (rowBound[r] > 0.0)
    {
      rows.emplace_back(rowBound[r], static_cast<int>(r));
    }
  }
  std::sort(rows.begin(), rows.end(), std::greater<std::pair<double, int>>());
  // Read the rows of bricks holding the largest bounds first, 1, 1, 2, 4, ... rows at a
  // time, until a brick passes the threshold or none is left to read.
  size_t next = 0, batch = 1;
  while (ratio <= MaximumRatio && next < rows.size())
  {
    std::vector<int> some;
    for (size_t i = next; i < std::min(rows.size(), next + batch); ++i)
    {
      some.push_back(rows[i].second);
    }
    if (!this->MeasureRows(some, bricks))
    {
      ratio = VTK_DOUBLE_MAX; // unreadable: two samples per voxel
      break;
    }
    for (int r : some)
    {
      for (int b = r * perRow; b < (r + 1) * perRow; ++b)
      {
        ratio = std::max(ratio, this->Delta[b] * slopes[b]);
      }
    }
    next += some.size();
    batch = next < 2 ? 1 : 2 * batch;
  }
  this->Ratio = ratio;
  this->Result = ratio <= MaximumRatio ? 1 : 2;
  return this->Result;
}
