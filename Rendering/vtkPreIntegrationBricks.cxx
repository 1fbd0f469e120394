// vtkPreIntegrationBricks: the bricks' scalar ranges, their visibility for a scalar
// opacity and the visible bricks' boundary surface. CPU only: knows no OpenGL and
// nothing of the vtkVolumeProperty beyond the opacity function it is handed.
#include "vtkPreIntegrationBricks.h"

#include "vtkDataArray.h"
#include "vtkPiecewiseFunction.h"
#include "vtkType.h"

#include <algorithm>
#include <limits>

namespace
{
constexpr int MaximumBricksPerAxis = 32;

// Min/max over the texel box [lo, hi] (inclusive) of a contiguous array.
// Min and max of component c of tuples of nc values.
template <typename T>
void BoxRange(const T* v, int nc, int c, const int size[3], const int lo[3], const int hi[3],
  double& mn, double& mx)
{
  T a = std::numeric_limits<T>::max();
  T b = std::numeric_limits<T>::lowest();
  for (int z = lo[2]; z <= hi[2]; ++z)
  {
    for (int y = lo[1]; y <= hi[1]; ++y)
    {
      const T* row = v + ((static_cast<size_t>(z) * size[1] + y) * size[0]) * nc + c;
      for (int x = lo[0]; x <= hi[0]; ++x)
      {
        a = std::min(a, row[static_cast<size_t>(x) * nc]);
        b = std::max(b, row[static_cast<size_t>(x) * nc]);
      }
    }
  }
  mn = static_cast<double>(a);
  mx = static_cast<double>(b);
}

// The largest opacity on [a, b] of a piecewise function (between nodes VTK's curves stay
// between the nodes' values).
double MaxOn(vtkPiecewiseFunction* f, double a, double b)
{
  double m = std::max(f->GetValue(a), f->GetValue(b));
  double node[4];
  for (int i = 0; i < f->GetSize(); ++i)
  {
    f->GetNodeValue(i, node);
    if (node[0] > a && node[0] < b)
    {
      m = std::max(m, node[1]);
    }
  }
  return m;
}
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
  for (int bz = 0; bz < this->Count[2]; ++bz)
  {
    for (int by = 0; by < this->Count[1]; ++by)
    {
      for (int bx = 0; bx < this->Count[0]; ++bx)
      {
        const int b[3] = { bx, by, bz };
        int lo[3], hi[3];
        for (int k = 0; k < 3; ++k)
        {
          // Samples in [a, e] read texels a - 1 .. e + 1 at most (points or cells).
          lo[k] = std::max(0, b[k] * this->BrickSize[k] - 1);
          hi[k] = std::min(size[k] - 1, (b[k] + 1) * this->BrickSize[k] + 1);
        }
        const int i = bx + this->Count[0] * (by + this->Count[1] * bz);
        const int nc = scalars->GetNumberOfComponents();
        for (int c = 0; c < count; ++c)
        {
          double mn = 0.0, mx = 0.0;
          if (contiguous)
          {
            switch (scalars->GetDataType())
            {
              vtkTemplateMacro(BoxRange(static_cast<const VTK_TT*>(scalars->GetVoidPointer(0)),
                nc, components[c], size, lo, hi, mn, mx));
              default:
                mn = -VTK_DOUBLE_MAX;
                mx = VTK_DOUBLE_MAX;
            }
          }
          else
          {
            mn = VTK_DOUBLE_MAX;
            mx = -VTK_DOUBLE_MAX;
            for (int z = lo[2]; z <= hi[2]; ++z)
            {
              for (int y = lo[1]; y <= hi[1]; ++y)
              {
                for (int x = lo[0]; x <= hi[0]; ++x)
                {
                  const double v = scalars->GetComponent(
                    (static_cast<vtkIdType>(z) * size[1] + y) * size[0] + x, components[c]);
                  mn = std::min(mn, v);
                  mx = std::max(mx, v);
                }
              }
            }
          }
          this->Min[static_cast<size_t>(i) * count + c] = mn;
          this->Max[static_cast<size_t>(i) * count + c] = mx;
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
          v = MaxOn(ch.Opacity, lo - ch.Bin, hi + ch.Bin) > 0.0;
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
  return static_cast<double>(visible) / n;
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
