// vtkPreIntegrationBricks: the bricks' scalar ranges, their visibility for a scalar
// opacity and the visible bricks' boundary surface. CPU only: knows no OpenGL and
// nothing of the vtkVolumeProperty beyond the opacity function it is handed.
#include "vtkPreIntegrationBricks.h"

#include "vtkDataArray.h"
#include "vtkPiecewiseFunction.h"
#include "vtkSMPTools.h"
#include "vtkType.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace
{
constexpr int MaximumBricksPerAxis = 32;

// The bricks' ranges, min/max being separable: per z slice, each row's windows along x
// (one per brick column: texels [b B - 1, (b + 1) B + 1]), then their windows along y;
// then, per brick, the slices' along z. Every texel is read about once (a box per
// brick read each (B + 2)^3 / B^3 times); slices in parallel (vtkSMPTools).
// Get(t) is the component's value at tuple t.
template <typename Get>
struct SliceWindows
{
  Get Value;
  const int* Size;
  const int* B;
  const int* Count;
  double* Lo; // [(z * Count[1] + by) * Count[0] + bx]
  double* Hi;
  void operator()(vtkIdType z0, vtkIdType z1) const
  {
    const int nx = this->Count[0];
    std::vector<double> rowLo(static_cast<size_t>(this->Size[1]) * nx);
    std::vector<double> rowHi(rowLo.size());
    for (vtkIdType z = z0; z < z1; ++z)
    {
      for (int y = 0; y < this->Size[1]; ++y)
      {
        const vtkIdType row = (z * this->Size[1] + y) * this->Size[0];
        for (int b = 0; b < nx; ++b)
        {
          const int x0 = std::max(0, b * this->B[0] - 1);
          const int x1 = std::min(this->Size[0] - 1, (b + 1) * this->B[0] + 1);
          auto a = this->Value(row + x0);
          auto h = a;
          for (int x = x0 + 1; x <= x1; ++x)
          {
            const auto v = this->Value(row + x);
            a = std::min(a, v);
            h = std::max(h, v);
          }
          rowLo[static_cast<size_t>(y) * nx + b] = static_cast<double>(a);
          rowHi[static_cast<size_t>(y) * nx + b] = static_cast<double>(h);
        }
      }
      for (int by = 0; by < this->Count[1]; ++by)
      {
        const int y0 = std::max(0, by * this->B[1] - 1);
        const int y1 = std::min(this->Size[1] - 1, (by + 1) * this->B[1] + 1);
        double* lo = this->Lo + (z * this->Count[1] + by) * nx;
        double* hi = this->Hi + (z * this->Count[1] + by) * nx;
        std::copy_n(&rowLo[static_cast<size_t>(y0) * nx], nx, lo);
        std::copy_n(&rowHi[static_cast<size_t>(y0) * nx], nx, hi);
        for (int y = y0 + 1; y <= y1; ++y)
        {
          for (int b = 0; b < nx; ++b)
          {
            lo[b] = std::min(lo[b], rowLo[static_cast<size_t>(y) * nx + b]);
            hi[b] = std::max(hi[b], rowHi[static_cast<size_t>(y) * nx + b]);
          }
        }
      }
    }
  }
};

template <typename Get>
void SliceRanges(Get get, const int size[3], const int brick[3], const int count[3],
  std::vector<double>& lo, std::vector<double>& hi)
{
  SliceWindows<Get> w{ get, size, brick, count, lo.data(), hi.data() };
  vtkSMPTools::For(0, size[2], w);
}

// SliceWindows for one contiguous component (the common case), in the other order: the
// rows of each y window first, element by element (vectorised), then the x windows of
// the Count[1] rows that leaves.
template <typename T>
struct DenseSliceWindows
{
  const T* V;
  const int* Size;
  const int* B;
  const int* Count;
  double* Lo;
  double* Hi;
  void operator()(vtkIdType z0, vtkIdType z1) const
  {
    const int n = this->Size[0];
    std::vector<T> lo(n), hi(n);
    for (vtkIdType z = z0; z < z1; ++z)
    {
      for (int by = 0; by < this->Count[1]; ++by)
      {
        const int y0 = std::max(0, by * this->B[1] - 1);
        const int y1 = std::min(this->Size[1] - 1, (by + 1) * this->B[1] + 1);
        const T* row = this->V + (z * this->Size[1] + y0) * n;
        std::copy_n(row, n, lo.data());
        std::copy_n(row, n, hi.data());
        for (int y = y0 + 1; y <= y1; ++y)
        {
          row += n;
          T* l = lo.data();
          T* h = hi.data();
          for (int x = 0; x < n; ++x)
          {
            l[x] = std::min(l[x], row[x]);
            h[x] = std::max(h[x], row[x]);
          }
        }
        double* outLo = this->Lo + (z * this->Count[1] + by) * this->Count[0];
        double* outHi = this->Hi + (z * this->Count[1] + by) * this->Count[0];
        for (int b = 0; b < this->Count[0]; ++b)
        {
          const int x0 = std::max(0, b * this->B[0] - 1);
          const int x1 = std::min(n - 1, (b + 1) * this->B[0] + 1);
          T a = lo[x0], m = hi[x0];
          for (int x = x0 + 1; x <= x1; ++x)
          {
            a = std::min(a, lo[x]);
            m = std::max(m, hi[x]);
          }
          outLo[b] = static_cast<double>(a);
          outHi[b] = static_cast<double>(m);
        }
      }
    }
  }
};

// Component c of tuples of nc values of a contiguous array.
template <typename T>
struct Contiguous
{
  const T* V;
  int Nc, C;
  T operator()(vtkIdType t) const { return this->V[t * this->Nc + this->C]; }
};

// Any array, through GetComponent.
struct Generic
{
  vtkDataArray* A;
  int C;
  double operator()(vtkIdType t) const { return this->A->GetComponent(t, this->C); }
};

template <typename T>
void ContiguousRanges(const T* v, int nc, int c, const int size[3], const int brick[3],
  const int count[3], std::vector<double>& lo, std::vector<double>& hi)
{
  if (nc == 1)
  {
    DenseSliceWindows<T> w{ v, size, brick, count, lo.data(), hi.data() };
    vtkSMPTools::For(0, size[2], w);
    return;
  }
  SliceRanges(Contiguous<T>{ v, nc, c }, size, brick, count, lo, hi);
}

// Whether a piecewise function is above 0 anywhere on [a, b], from its nodes: a node
// inside with a positive value, or an end where it is positive (between two nodes VTK's
// curves stay between the nodes' values, so a segment between two zero nodes is zero;
// only an end on a segment with a positive node asks the function). Built once per
// Classify: a brick costs two binary searches instead of a pass over the nodes.
class PositiveOn
{
public:
  explicit PositiveOn(vtkPiecewiseFunction* f)
    : F(f)
  {
    double node[4];
    this->Positive.push_back(0);
    for (int i = 0; i < f->GetSize(); ++i)
    {
      f->GetNodeValue(i, node);
      this->X.push_back(node[0]);
      this->Y.push_back(node[1]);
      this->Positive.push_back(this->Positive.back() + (node[1] > 0.0));
    }
  }
  bool operator()(double a, double b) const
  {
    // Nodes strictly inside (a, b): [i0, i1).
    const size_t i0 = std::upper_bound(this->X.begin(), this->X.end(), a) - this->X.begin();
    const size_t i1 = std::lower_bound(this->X.begin(), this->X.end(), b) - this->X.begin();
    if (i1 > i0 && this->Positive[i1] > this->Positive[i0])
    {
      return true;
    }
    return this->At(a) > 0.0 || this->At(b) > 0.0;
  }

private:
  double At(double t) const
  {
    const size_t n = this->X.size();
    const size_t i = std::upper_bound(this->X.begin(), this->X.end(), t) - this->X.begin();
    if (n > 0 && i > 0 && i < n && this->Y[i - 1] <= 0.0 && this->Y[i] <= 0.0)
    {
      return 0.0; // on a segment between two zero nodes
    }
    return this->F->GetValue(t);
  }
  vtkPiecewiseFunction* F;
  std::vector<double> X, Y;
  std::vector<int> Positive; // Positive[i]: nodes before i with a value > 0
};
}

void vtkPreIntegrationBricks::Build(
  vtkDataArray* scalars, const int size[3], bool cells, const int* components, int count)
{
  static const int first = 0;
  if (!components)
  {
    components = &first;
    count = 1;
  }
  this->Channels = count;
  for (int k = 0; k < 3; ++k)
  {
    const int length = cells ? size[k] : size[k] - 1; // index range [0, length]
    // Fine enough to follow the shape of the visible region, coarse enough for a small
    // boundary surface (at most 32 bricks per axis, at least 4 voxels each).
    this->BrickSize[k] = std::max(4, (length + MaximumBricksPerAxis - 1) / MaximumBricksPerAxis);
    this->Count[k] = length > 0 ? (length + this->BrickSize[k] - 1) / this->BrickSize[k] : 1;
    this->Length[k] = length;
  }
  const int n = this->GetNumberOfBricks();
  this->Min.assign(static_cast<size_t>(n) * count, 0.0);
  this->Max.assign(static_cast<size_t>(n) * count, 0.0);
  this->VisibleFlags.assign(n, 1);
  this->NumberOfVisible = n;
  for (int k = 0; k < 3; ++k)
  {
    this->VisibleLo[k] = 0;
    this->VisibleHi[k] = this->Count[k] - 1;
  }
  this->Classified = false;
  this->Changed = true;
  const bool contiguous = scalars->HasStandardMemoryLayout();
  const int nc = scalars->GetNumberOfComponents();
  const size_t slices = static_cast<size_t>(size[2]) * this->Count[1] * this->Count[0];
  std::vector<double> sliceLo(slices), sliceHi(slices);
  for (int c = 0; c < count; ++c)
  {
    bool done = false;
    if (contiguous)
    {
      done = true;
      switch (scalars->GetDataType())
      {
        vtkTemplateMacro(ContiguousRanges(static_cast<const VTK_TT*>(scalars->GetVoidPointer(0)),
          nc, components[c], size, this->BrickSize, this->Count, sliceLo, sliceHi));
        default:
          done = false;
      }
    }
    if (!done)
    {
      SliceRanges(Generic{ scalars, components[c] }, size, this->BrickSize, this->Count, sliceLo,
        sliceHi);
    }
    // Samples in [a, e] read texels a - 1 .. e + 1 at most (points or cells).
    for (int bz = 0; bz < this->Count[2]; ++bz)
    {
      const int z0 = std::max(0, bz * this->BrickSize[2] - 1);
      const int z1 = std::min(size[2] - 1, (bz + 1) * this->BrickSize[2] + 1);
      for (int by = 0; by < this->Count[1]; ++by)
      {
        for (int bx = 0; bx < this->Count[0]; ++bx)
        {
          double mn = VTK_DOUBLE_MAX, mx = -VTK_DOUBLE_MAX;
          for (int z = z0; z <= z1; ++z)
          {
            const size_t j = (static_cast<size_t>(z) * this->Count[1] + by) * this->Count[0] + bx;
            mn = std::min(mn, sliceLo[j]);
            mx = std::max(mx, sliceHi[j]);
          }
          const size_t i = bx + static_cast<size_t>(this->Count[0]) * (by + this->Count[1] * bz);
          this->Min[i * count + c] = mn;
          this->Max[i * count + c] = mx;
        }
      }
    }
  }
}

double vtkPreIntegrationBricks::Classify(const Channel* channels, int count)
{
  const int n = this->GetNumberOfBricks();
  if (n == 0 || count != this->Channels)
  {
    return 1.0;
  }
  bool same = this->Classified && static_cast<int>(this->ClassifiedChannels.size()) == count;
  for (int c = 0; same && c < count; ++c)
  {
    const Channel& a = channels[c];
    const Channel& b = this->ClassifiedChannels[c];
    same = a.Opacity == b.Opacity && a.Opacity->GetMTime() == this->ClassifiedMTimes[c] &&
      a.Bin == b.Bin && a.Scale == b.Scale && a.Offset == b.Offset && a.Low == b.Low &&
      a.High == b.High;
  }
  if (same)
  {
    return static_cast<double>(this->NumberOfVisible) / n;
  }
  this->ClassifiedChannels.assign(channels, channels + count);
  this->ClassifiedMTimes.clear();
  for (int c = 0; c < count; ++c)
  {
    this->ClassifiedMTimes.push_back(channels[c].Opacity->GetMTime());
  }
  this->Classified = true;
  std::vector<PositiveOn> positive;
  for (int c = 0; c < count; ++c)
  {
    positive.emplace_back(channels[c].Opacity);
  }
  int visible = 0;
  bool changed = false;
  for (int k = 0; k < 3; ++k)
  {
    this->VisibleLo[k] = this->Count[k];
    this->VisibleHi[k] = -1;
  }
  for (int z = 0, i = 0; z < this->Count[2]; ++z)
  {
    for (int y = 0; y < this->Count[1]; ++y)
    {
      for (int x = 0; x < this->Count[0]; ++x, ++i)
      {
        char v = 0;
        for (int c = 0; c < count && !v; ++c)
        {
          // (Scale > 0: the ends map to the ends.)
          const Channel& ch = channels[c];
          const size_t j = static_cast<size_t>(i) * count + c;
          const double lo = ch.Offset + ch.Scale * std::min(std::max(this->Min[j], ch.Low), ch.High);
          const double hi = ch.Offset + ch.Scale * std::min(std::max(this->Max[j], ch.Low), ch.High);
          v = positive[c](lo - ch.Bin, hi + ch.Bin);
        }
        changed = changed || v != this->VisibleFlags[i];
        this->VisibleFlags[i] = v;
        visible += v;
        if (v)
        {
          const int b[3] = { x, y, z };
          for (int k = 0; k < 3; ++k)
          {
            this->VisibleLo[k] = std::min(this->VisibleLo[k], b[k]);
            this->VisibleHi[k] = std::max(this->VisibleHi[k], b[k]);
          }
        }
      }
    }
  }
  this->Changed = this->Changed || changed;
  this->NumberOfVisible = visible;
  this->ComputeAxisSaving();
  return static_cast<double>(visible) / n;
}

void vtkPreIntegrationBricks::ComputeAxisSaving()
{
  for (int a = 0; a < 3; ++a)
  {
    this->AxisSaving[a] = 0.0;
    if (this->VisibleHi[a] < 0)
    {
      continue;
    }
    // Columns along a through the visible box: the bricks between each column's first
    // and last visible one are drawn; the others (and empty columns) bounded away.
    const int u = (a + 1) % 3, v = (a + 2) % 3;
    double drawn = 0.0, all = 0.0;
    int b[3];
    for (b[v] = this->VisibleLo[v]; b[v] <= this->VisibleHi[v]; ++b[v])
    {
      for (b[u] = this->VisibleLo[u]; b[u] <= this->VisibleHi[u]; ++b[u])
      {
        int first = -1, last = -1;
        for (b[a] = this->VisibleLo[a]; b[a] <= this->VisibleHi[a]; ++b[a])
        {
          if (this->Visible(b[0], b[1], b[2]))
          {
            first = first < 0 ? b[a] : first;
            last = b[a];
          }
        }
        drawn += first < 0 ? 0.0 : last - first + 1.0;
        all += this->VisibleHi[a] - this->VisibleLo[a] + 1.0;
      }
    }
    this->AxisSaving[a] = all > 0.0 ? 1.0 - drawn / all : 0.0;
  }
}

double vtkPreIntegrationBricks::GetRayBoundSaving(const double dir[3]) const
{
  double sum = 0.0, weight = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    const double w = std::abs(dir[a]) / this->BrickSize[a]; // bricks crossed per unit
    sum += w * this->AxisSaving[a];
    weight += w;
  }
  return weight > 0.0 ? sum / weight : 0.0;
}

bool vtkPreIntegrationBricks::GetVisibleBounds(double bounds[6]) const
{
  if (this->VisibleHi[0] < 0)
  {
    return false;
  }
  for (int k = 0; k < 3; ++k)
  {
    bounds[2 * k] = this->VisibleLo[k] * this->BrickSize[k];
    bounds[2 * k + 1] =
      std::min((this->VisibleHi[k] + 1) * this->BrickSize[k], this->Length[k]);
  }
  return true;
}

int vtkPreIntegrationBricks::BuildSurface(const int e0[3], const bool thin[3],
  const double lo[3], const double hi[3], std::vector<float>& out) const
{
  const size_t start = out.size();
  // Brick edges along each axis: brick b spans [edge(b), edge(b + 1)].
  std::vector<float> edges[3];
  for (int k = 0; k < 3; ++k)
  {
    for (int b = 0; b <= this->Count[k]; ++b)
    {
      const double e = thin[k] ? (b == 0 ? lo[k] : hi[k])
                               : e0[k] + std::min(b * this->BrickSize[k], this->Length[k]);
      edges[k].push_back(static_cast<float>(e));
    }
  }
  const int* c = this->Count;
  for (int z = 0; z < c[2]; ++z)
  {
    for (int y = 0; y < c[1]; ++y)
    {
      for (int x = 0; x < c[0]; ++x)
      {
        if (!this->Visible(x, y, z))
        {
          continue;
        }
        const int b[3] = { x, y, z };
        for (int axis = 0; axis < 3; ++axis)
        {
          for (int side = 0; side < 2; ++side)
          {
            int nb[3] = { x, y, z };
            nb[axis] += side ? 1 : -1;
            if (this->Visible(nb[0], nb[1], nb[2]))
            {
              continue; // an inner face
            }
            // The face's corners: the brick's corners with this axis fixed.
            const int u = (axis + 1) % 3, v = (axis + 2) % 3;
            const float w = edges[axis][b[axis] + side];
            const float us[2] = { edges[u][b[u]], edges[u][b[u] + 1] };
            const float vs[2] = { edges[v][b[v]], edges[v][b[v] + 1] };
            const int quad[6][2] = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 0 }, { 1, 1 }, { 0, 1 } };
            for (const auto& q : quad)
            {
              float p[3];
              p[axis] = w;
              p[u] = us[q[0]];
              p[v] = vs[q[1]];
              out.insert(out.end(), p, p + 3);
            }
          }
        }
      }
    }
  }
  return static_cast<int>((out.size() - start) / 3);
}
