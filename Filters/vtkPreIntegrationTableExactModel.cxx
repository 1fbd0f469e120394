// The Exact integrator's interval model (vtkPreIntegrationTableExactModel.h): the depth
// of every bin interval and the per-part moments of its colour and, for the front-weighted
// table, of its position times its colour. It sees the transfer functions only as a
// SampledTransferFunction. The table math knows no OpenGL and no pipeline.
#include "vtkPreIntegrationTableExactModel.h"

#include "vtkSMPTools.h"

#include <algorithm>

namespace vtkPreIntegrationTableInternals
{

//------------------------------------------------------------------------------
void IntervalModel::Build(const SampledTransferFunction& tf, bool front)
{
  this->Intervals = tf.TableSize - 1;
  this->Depth.assign(this->Intervals, 0.0);
  this->InverseDepth.assign(this->Intervals, 0.0);
  this->Segments.assign(
    static_cast<size_t>(this->Intervals) * SegmentsPerInterval * SegmentStride, 0.0);
  if (front)
  {
    this->Moments.assign(
      static_cast<size_t>(this->Intervals) * SegmentsPerInterval * MomentStride, 0.0);
  }
  vtkSMPTools::For(0, this->Intervals, [&](vtkIdType m0, vtkIdType m1) {
    std::vector<double> phi;
    for (vtkIdType m = m0; m < m1; ++m)
    {
      this->BuildInterval(tf, static_cast<int>(m), phi);
      if (front && this->Depth[m] > 0.0)
      {
        this->BuildMoments(tf, static_cast<int>(m), phi);
      }
    }
  });
}

//------------------------------------------------------------------------------
void IntervalModel::BuildInterval(
  const SampledTransferFunction& tf, int m, std::vector<double>& phi)
{
  const int j0 = tf.BinStart[m];
  const int j1 = tf.BinStart[m + 1];
  phi.assign(j1 - j0 + 1, 0.0);
  for (int j = j0; j < j1; ++j)
  {
    phi[j - j0 + 1] = phi[j - j0] + tf.PieceDepth[j];
  }
  const double total = phi.back();
  this->Depth[m] = total;
  if (!(total > 0.0))
  {
    return;
  }
  this->InverseDepth[m] = 1.0 / total;
  for (double& p : phi)
  {
    p /= total; // the last one is exactly 1
  }
  // Moments on the finest level by walking the pieces, the coarser levels by merging
  // pairs of parts.
  double* fine = this->Segments.data() +
    (static_cast<size_t>(m) * SegmentsPerInterval + (MaxSegments - 1)) * SegmentStride;
  const int p = MaxSegments;
  // m0 = int f dt, m1 = int f t dt over each part, t its local coordinate in [0, 1]
  for (int j = j0; j < j1; ++j)
  {
    const double a = phi[j - j0];
    const double b = phi[j - j0 + 1];
    if (!(b > a))
    {
      continue; // a transparent piece emits nothing
    }
    const double* ca = &tf.PieceColor[6 * static_cast<size_t>(j)];
    const double* cb = ca + 3;
    for (int part = std::min(p - 1, static_cast<int>(a * p)); part < p; ++part)
    {
      const double u = std::max(a, static_cast<double>(part) / p);
      const double v = (part == p - 1) ? b : std::min(b, static_cast<double>(part + 1) / p);
      if (v > u)
      {
        const double tu = u * p - part;
        const double tv = v * p - part;
        const double len = tv - tu;
        const double wu = (u - a) / (b - a);
        const double wv = (v - a) / (b - a);
        double* x = fine + static_cast<size_t>(part) * SegmentStride;
        for (int c = 0; c < 3; ++c)
        {
          const double fu = ca[c] + (cb[c] - ca[c]) * wu;
          const double fv = ca[c] + (cb[c] - ca[c]) * wv;
          x[c] += len * 0.5 * (fu + fv);
          x[3 + c] += len * (fu * (2.0 * tu + tv) + fv * (tu + 2.0 * tv)) / 6.0;
        }
      }
      if (v >= b)
      {
        break;
      }
    }
  }
  for (int q = MaxSegments / 2; q >= 1; q /= 2)
  {
    const double* child = this->Level(m, 2 * q);
    double* parent = this->Segments.data() +
      (static_cast<size_t>(m) * SegmentsPerInterval + (q - 1)) * SegmentStride;
    for (int part = 0; part < q; ++part)
    {
      const double* l = child + 2 * part * SegmentStride;
      const double* r = l + SegmentStride;
      double* x = parent + part * SegmentStride;
      for (int c = 0; c < 3; ++c)
      {
        x[c] = 0.5 * (l[c] + r[c]);
        x[3 + c] = 0.25 * (l[3 + c] + r[c] + r[3 + c]);
      }
    }
  }
  // (mean, first moment) -> (mean, slope of the L2-best line)
  double* all =
    this->Segments.data() + static_cast<size_t>(m) * SegmentsPerInterval * SegmentStride;
  for (int part = 0; part < SegmentsPerInterval; ++part)
  {
    double* x = all + part * SegmentStride;
    for (int c = 0; c < 3; ++c)
    {
      x[3 + c] = 12.0 * (x[3 + c] - 0.5 * x[c]);
    }
  }
}

//------------------------------------------------------------------------------
// The parts' mean and slope of g = t (c, 1), t the geometric position in the interval,
// given phi (normalised by BuildInterval). On a piece t and c are linear in phi, so g is
// quadratic and Simpson's rule integrates g and g x exactly.
void IntervalModel::BuildMoments(
  const SampledTransferFunction& tf, int m, const std::vector<double>& phi)
{
  const int j0 = tf.BinStart[m];
  const int j1 = tf.BinStart[m + 1];
  const double x0 = tf.X[j0];
  const double length = tf.X[j1] - x0;
  double* all =
    this->Moments.data() + static_cast<size_t>(m) * SegmentsPerInterval * MomentStride;
  double* fine = all + (MaxSegments - 1) * MomentStride;
  const int p = MaxSegments;
  for (int j = j0; j < j1; ++j)
  {
    const double a = phi[j - j0];
    const double b = phi[j - j0 + 1];
    if (!(b > a))
    {
      continue;
    }
    const double ta = (tf.X[j] - x0) / length;
    const double tb = (tf.X[j + 1] - x0) / length;
    const double* ca = &tf.PieceColor[6 * static_cast<size_t>(j)];
    for (int part = std::min(p - 1, static_cast<int>(a * p)); part < p; ++part)
    {
      const double u = std::max(a, static_cast<double>(part) / p);
      const double v = (part == p - 1) ? b : std::min(b, static_cast<double>(part + 1) / p);
      if (v > u)
      {
        const double xu = u * p - part, xv = v * p - part, xm = 0.5 * (xu + xv);
        const double len6 = (xv - xu) / 6.0;
        const double wu = (u - a) / (b - a), wv = (v - a) / (b - a), wm = 0.5 * (wu + wv);
        const double pu = ta + (tb - ta) * wu, pv = ta + (tb - ta) * wv;
        const double pm = ta + (tb - ta) * wm;
        double* x = fine + static_cast<size_t>(part) * MomentStride;
        for (int c = 0; c < 4; ++c)
        {
          const double c0 = c < 3 ? ca[c] : 1.0, c1 = c < 3 ? ca[3 + c] : 1.0;
          const double gu = pu * (c0 + (c1 - c0) * wu), gv = pv * (c0 + (c1 - c0) * wv);
          const double gm = pm * (c0 + (c1 - c0) * wm);
          x[c] += len6 * (gu + 4.0 * gm + gv);
          x[4 + c] += len6 * (gu * xu + 4.0 * gm * xm + gv * xv);
        }
      }
      if (v >= b)
      {
        break;
      }
    }
  }
  for (int q = MaxSegments / 2; q >= 1; q /= 2)
  {
    const double* child = all + (2 * q - 1) * MomentStride;
    double* parent = all + (q - 1) * MomentStride;
    for (int part = 0; part < q; ++part)
    {
      const double* l = child + 2 * part * MomentStride;
      const double* r = l + MomentStride;
      double* x = parent + part * MomentStride;
      for (int c = 0; c < 4; ++c)
      {
        x[c] = 0.5 * (l[c] + r[c]);
        x[4 + c] = 0.25 * (l[4 + c] + r[c] + r[4 + c]);
      }
    }
  }
  for (int part = 0; part < SegmentsPerInterval; ++part)
  {
    double* x = all + part * MomentStride;
    for (int c = 0; c < 4; ++c)
    {
      x[4 + c] = 12.0 * (x[4 + c] - 0.5 * x[c]);
    }
  }
}
}
