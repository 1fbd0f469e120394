// Helpers shared by the vtkPreIntegrationTable tests: test transfer functions, running the
// filter, and an independent reference integration of the slab integrals.
#ifndef PreIntegrationTestUtilities_h
#define PreIntegrationTestUtilities_h

#include "vtkColorTransferFunction.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPreIntegrationTable.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <vector>

namespace preint_test
{

// Narrow spikes, a near-opaque plateau, and colours that change at every node, with all
// nodes at least 4 table bins apart (positions given in bins, deliberately off the grid).
// variant 0: RGB colour, unit distance 1. variant 1: gray colour, unit distance 2.5.
inline void MakeSpikyProperty(vtkVolumeProperty* property, double lo, double hi, int n, int variant)
{
  const double delta = (hi - lo) / (n - 1);
  auto at = [&](double bins) { return lo + bins * delta; };
  const double b = (n - 1) / 64.0; // the layout is given for 64 bins and scaled
  vtkNew<vtkPiecewiseFunction> opacity;
  const double a[][2] = { { 0, 0.0 }, { 20.3, 0.0 }, { 24.5, 0.9 }, { 28.6, 0.0 }, { 40, 0.0 },
    { 44.2, 0.5 }, { 48.3, 0.05 }, { 56, 0.05 }, { 60.1, 0.99 }, { 63, 0.99 } };
  for (const auto& p : a)
  {
    opacity->AddPoint(at(p[0] * b), p[1]);
  }
  property->SetScalarOpacity(opacity);
  if (variant == 0)
  {
    vtkNew<vtkColorTransferFunction> color;
    const double c[][4] = { { 0, 0.1, 0.2, 0.9 }, { 20.3, 1, 0, 0 }, { 24.5, 0, 1, 0 },
      { 28.6, 0, 0, 1 }, { 44.2, 1, 1, 0 }, { 52, 0, 1, 1 }, { 60.1, 1, 0, 1 }, { 63, 1, 1, 1 } };
    for (const auto& p : c)
    {
      color->AddRGBPoint(at(p[0] * b), p[1], p[2], p[3]);
    }
    property->SetColor(color);
    property->SetScalarOpacityUnitDistance(1.0);
  }
  else
  {
    vtkNew<vtkPiecewiseFunction> gray;
    const double g[][2] = { { 0, 0.2 }, { 20.3, 1.0 }, { 24.5, 0.1 }, { 28.6, 0.8 },
      { 44.2, 0.0 }, { 52, 1.0 }, { 60.1, 0.3 }, { 63, 1.0 } };
    for (const auto& p : g)
    {
      gray->AddPoint(at(p[0] * b), p[1]);
    }
    property->SetColor(gray);
    property->SetScalarOpacityUnitDistance(2.5);
  }
}

// The filter's table as doubles, row-major [sb][sf][rgba]. Empty on failure.
inline std::vector<double> ComputeTable(vtkVolumeProperty* property, double lo, double hi, int n,
  double d, int method)
{
  vtkNew<vtkPreIntegrationTable> table;
  table->SetVolumeProperty(property);
  table->SetScalarRange(lo, hi);
  table->SetTableSize(n);
  table->SetSampleDistance(d);
  table->SetMethod(method);
  table->Update();
  auto* a = vtkFloatArray::SafeDownCast(table->GetOutput()->GetPointData()->GetScalars());
  std::vector<double> v;
  if (!a || a->GetNumberOfTuples() != static_cast<vtkIdType>(n) * n)
  {
    return v;
  }
  v.assign(a->GetPointer(0), a->GetPointer(0) + 4 * static_cast<size_t>(n) * n);
  return v;
}

// The filter's table and its front-weighted table ("PreIntegrationFront"), both as
// doubles [sb][sf][rgba]. Empty on failure.
inline std::array<std::vector<double>, 2> ComputeTables(vtkVolumeProperty* property, double lo,
  double hi, int n, double d, int method)
{
  vtkNew<vtkPreIntegrationTable> table;
  table->SetVolumeProperty(property);
  table->SetScalarRange(lo, hi);
  table->SetTableSize(n);
  table->SetSampleDistance(d);
  table->SetMethod(method);
  table->ComputeFrontWeightedOn();
  table->Update();
  vtkPointData* pd = table->GetOutput()->GetPointData();
  auto* a = vtkFloatArray::SafeDownCast(pd->GetScalars());
  auto* f = vtkFloatArray::SafeDownCast(
    pd->GetArray(vtkPreIntegrationTable::GetFrontWeightedArrayName()));
  std::array<std::vector<double>, 2> v;
  const vtkIdType size = static_cast<vtkIdType>(n) * n;
  if (!a || !f || a->GetNumberOfTuples() != size || f->GetNumberOfTuples() != size ||
    f->GetNumberOfComponents() != 4)
  {
    return v;
  }
  v[0].assign(a->GetPointer(0), a->GetPointer(0) + 4 * size);
  v[1].assign(f->GetPointer(0), f->GetPointer(0) + 4 * size);
  return v;
}

// Piecewise-linear evaluation of the nodes of a transfer function, written independently
// of VTK's (valid for the default midpoint 0.5 / sharpness 0, with clamping).
struct LinearNodes
{
  std::vector<double> X;
  std::vector<std::array<double, 3>> V;

  void FromOpacity(vtkPiecewiseFunction* f)
  {
    double v[4];
    for (int i = 0; i < f->GetSize(); ++i)
    {
      f->GetNodeValue(i, v);
      this->X.push_back(v[0]);
      this->V.push_back({ { v[1], v[1], v[1] } });
    }
  }
  void FromColor(vtkColorTransferFunction* f)
  {
    double v[6];
    for (int i = 0; i < f->GetSize(); ++i)
    {
      f->GetNodeValue(i, v);
      this->X.push_back(v[0]);
      this->V.push_back({ { v[1], v[2], v[3] } });
    }
  }
  void Eval(double x, double out[3]) const
  {
    const size_t hi = std::upper_bound(this->X.begin(), this->X.end(), x) - this->X.begin();
    if (hi == 0 || hi == this->X.size())
    {
      const auto& e = hi == 0 ? this->V.front() : this->V.back();
      std::copy(e.begin(), e.end(), out);
      return;
    }
    const double t = (x - this->X[hi - 1]) / (this->X[hi] - this->X[hi - 1]);
    for (int c = 0; c < 3; ++c)
    {
      out[c] = (1 - t) * this->V[hi - 1][c] + t * this->V[hi][c];
    }
  }
};

// The model of DESIGN.md section 1 integrated directly: q midpoint steps of length d / q,
// each a constant slab, composited front to back.
struct ReferenceIntegrator
{
  LinearNodes Opacity, Color;
  double UnitDistance = 1.0;

  explicit ReferenceIntegrator(vtkVolumeProperty* p)
  {
    this->Opacity.FromOpacity(p->GetScalarOpacity());
    if (p->GetColorChannels() == 3)
    {
      this->Color.FromColor(p->GetRGBTransferFunction());
    }
    else
    {
      this->Color.FromOpacity(p->GetGrayTransferFunction());
    }
    this->UnitDistance = p->GetScalarOpacityUnitDistance();
  }

  // With front: each step weighted by 1 - w (w its midpoint in the slab), i.e. the
  // front-weighted entry (C_f, A_f).
  void Slab(double sf, double sb, double d, int q, double rgba[4], bool front = false) const
  {
    double trans = 1.0, acc[3] = { 0, 0, 0 }, share = 0.0;
    for (int i = 0; i < q; ++i)
    {
      const double w = (i + 0.5) / q;
      const double weight = front ? 1.0 - w : 1.0;
      const double s = sf + w * (sb - sf);
      double a[3], c[3];
      this->Opacity.Eval(s, a);
      this->Color.Eval(s, c);
      const double alphaU = std::min(std::max(a[0], 0.0), 1.0 - 1e-30);
      const double tau = -std::log1p(-alphaU) / this->UnitDistance;
      const double alpha = -std::expm1(-tau * d / q);
      for (int k = 0; k < 3; ++k)
      {
        acc[k] += weight * trans * alpha * c[k];
      }
      share += weight * trans * alpha;
      trans *= 1.0 - alpha;
    }
    rgba[0] = acc[0];
    rgba[1] = acc[1];
    rgba[2] = acc[2];
    rgba[3] = front ? share : 1.0 - trans;
  }

  // Whole table, row-major [sb][sf][rgba], in parallel over rows; with front the
  // front-weighted table.
  std::vector<double> Table(double lo, double hi, int n, double d, int q, bool front = false) const
  {
    std::vector<double> t(4 * static_cast<size_t>(n) * n);
    const double delta = (hi - lo) / (n - 1);
    vtkSMPTools::For(0, n, [&](vtkIdType j0, vtkIdType j1) {
      for (vtkIdType j = j0; j < j1; ++j)
      {
        for (int i = 0; i < n; ++i)
        {
          this->Slab(lo + i * delta, lo + j * delta, d, q, &t[4 * (j * n + i)], front);
        }
      }
    });
    return t;
  }
};

struct ErrorStats
{
  double Rms = 0.0;
  double Max = 0.0;
  size_t MaxIndex = 0;
};

inline ErrorStats Compare(const std::vector<double>& a, const std::vector<double>& b)
{
  ErrorStats e;
  double sum = 0.0;
  for (size_t i = 0; i < a.size(); ++i)
  {
    const double d = std::abs(a[i] - b[i]);
    sum += d * d;
    if (d > e.Max)
    {
      e.Max = d;
      e.MaxIndex = i;
    }
  }
  e.Rms = a.empty() ? 0.0 : std::sqrt(sum / a.size());
  return e;
}

// "entry (sf index, sb index) channel c" of a flat table index
inline void Describe(std::ostream& os, size_t index, int n)
{
  const size_t e = index / 4;
  os << "(sf " << e % n << ", sb " << e / n << ", channel " << index % 4 << ")";
}

}

#endif
