#include "vtkPreIntegrationBricks.h"

#include "vtkDataArray.h"
#include "vtkPiecewiseFunction.h"
#include "vtkType.h"

#include <algorithm>
#include <limits>

namespace
{
// Min/max over the texel box [lo, hi] (inclusive) of a contiguous array.
template <typename T>
void BoxRange(const T* v, const int size[3], const int lo[3], const int hi[3], double& mn,
  double& mx)
{
  T a = std::numeric_limits<T>::max();
  T b = std::numeric_limits<T>::lowest();
  for (int z = lo[2]; z <= hi[2]; ++z)
  {
    for (int y = lo[1]; y <= hi[1]; ++y)
    {
      const T* row = v + (static_cast<size_t>(z) * size[1] + y) * size[0];
      for (int x = lo[0]; x <= hi[0]; ++x)
      {
        a = std::min(a, row[x]);
        b = std::max(b, row[x]);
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

void vtkPreIntegrationBricks::Build(vtkDataArray* scalars, const int size[3], bool cells)
{
  for (int k = 0; k < 3; ++k)
  {
    this->Size[k] = size[k];
    const int length = cells ? size[k] : size[k] - 1; // index range [0, length]
    this->BrickSize[k] = std::max(4, (length + 7) / 8);
    this->Count[k] = length > 0 ? (length + this->BrickSize[k] - 1) / this->BrickSize[k] : 1;
    this->Length[k] = length;
  }
  const int n = this->GetNumberOfBricks();
  this->Min.assign(n, 0.0);
  this->Max.assign(n, 0.0);
  this->Drawn.clear();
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
        double mn = 0.0, mx = 0.0;
        if (contiguous)
        {
          switch (scalars->GetDataType())
          {
            vtkTemplateMacro(BoxRange(
              static_cast<const VTK_TT*>(scalars->GetVoidPointer(0)), size, lo, hi, mn, mx));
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
                  (static_cast<vtkIdType>(z) * size[1] + y) * size[0] + x, 0);
                mn = std::min(mn, v);
                mx = std::max(mx, v);
              }
            }
          }
        }
        const int i = bx + this->Count[0] * (by + this->Count[1] * bz);
        this->Min[i] = mn;
        this->Max[i] = mx;
      }
    }
  }
}

double vtkPreIntegrationBricks::Classify(vtkPiecewiseFunction* opacity, double binWidth)
{
  this->Drawn.clear();
  const int n = this->GetNumberOfBricks();
  if (n == 0)
  {
    return 1.0;
  }
  std::vector<char> visible(n);
  for (int i = 0; i < n; ++i)
  {
    visible[i] = MaxOn(opacity, this->Min[i] - binWidth, this->Max[i] + binWidth) > 0.0;
  }
  const int* c = this->Count;
  for (int bz = 0; bz < c[2]; ++bz)
  {
    for (int by = 0; by < c[1]; ++by)
    {
      for (int bx = 0; bx < c[0]; ++bx)
      {
        bool draw = false;
        for (int dz = -1; dz <= 1 && !draw; ++dz)
        {
          for (int dy = -1; dy <= 1 && !draw; ++dy)
          {
            for (int dx = -1; dx <= 1 && !draw; ++dx)
            {
              const int x = bx + dx, y = by + dy, z = bz + dz;
              draw = x >= 0 && y >= 0 && z >= 0 && x < c[0] && y < c[1] && z < c[2] &&
                visible[x + c[0] * (y + c[1] * z)];
            }
          }
        }
        if (draw)
        {
          const int b[3] = { bx, by, bz };
          std::array<int, 6> box;
          for (int k = 0; k < 3; ++k)
          {
            box[2 * k] = b[k] * this->BrickSize[k];
            box[2 * k + 1] = std::min((b[k] + 1) * this->BrickSize[k], this->Length[k]);
          }
          this->Drawn.push_back(box);
        }
      }
    }
  }
  return static_cast<double>(this->Drawn.size()) / n;
}

void vtkPreIntegrationBricks::GetDrawnCorners(const int e0[3], const bool thin[3],
  const double lo[3], const double hi[3], const double indexToEye[16],
  std::vector<std::array<double, 24>>& corners) const
{
  corners.clear();
  for (const std::array<int, 6>& b : this->Drawn)
  {
    double a[3], z[3];
    bool empty = false;
    for (int k = 0; k < 3; ++k)
    {
      a[k] = thin[k] ? lo[k] : std::max(lo[k], static_cast<double>(e0[k] + b[2 * k]));
      z[k] = thin[k] ? hi[k] : std::min(hi[k], static_cast<double>(e0[k] + b[2 * k + 1]));
      empty = empty || !(z[k] > a[k]);
    }
    if (empty)
    {
      continue; // cropped away
    }
    std::array<double, 24> box;
    for (int c = 0; c < 8; ++c)
    {
      const double p[3] = { (c & 1) ? z[0] : a[0], (c & 2) ? z[1] : a[1], (c & 4) ? z[2] : a[2] };
      double e[4];
      for (int r = 0; r < 4; ++r)
      {
        e[r] = indexToEye[4 * r] * p[0] + indexToEye[4 * r + 1] * p[1] +
          indexToEye[4 * r + 2] * p[2] + indexToEye[4 * r + 3];
      }
      for (int k = 0; k < 3; ++k)
      {
        box[3 * c + k] = e[k] / e[3];
      }
    }
    corners.push_back(box);
  }
}
