#include "vtkPreIntegrationTableInternals.h"

#include "vtkColorTransferFunction.h"
#include "vtkPiecewiseFunction.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace vtkPreIntegrationTableInternals
{
namespace
{

// Mean of -ln(y) over y linear from y0 to y1 (both in (0, 1]).
double MeanMinusLog(double y0, double y1)
{
  const double ym = 0.5 * (y0 + y1);
  const double r = 0.5 * (y1 - y0) / ym;
  if (std::abs(r) < 1e-3)
  {
    // mean of ln(1 + r t), t in [-1, 1], is -(r^2/6 + r^4/20 + r^6/42 + ...)
    const double r2 = r * r;
    return -std::log(ym) + r2 * (1.0 / 6.0 + r2 * (1.0 / 20.0 + r2 / 42.0));
  }
  const double f0 = y0 * std::log(y0) - y0;
  const double f1 = y1 * std::log(y1) - y1;
  return -(f1 - f0) / (y1 - y0);
}

// A slab of optical depth a > 0 whose colour is linear in the optical depth, from c0 at
// its front to c1 at its back: C = c0 (alpha - e1) + c1 e1, with
// e1 = int_0^1 t a exp(-a t) dt = alpha / a - exp(-a).
struct DepthWeights
{
  double Transmittance; // exp(-a)
  double Alpha;         // 1 - exp(-a)
  double E1;
};

inline DepthWeights Weights(double a, double inverseA)
{
  const double em = std::expm1(-a);
  DepthWeights w;
  w.Transmittance = 1.0 + em;
  w.Alpha = -em;
  w.E1 = w.Alpha * inverseA - w.Transmittance;
  return w;
}

inline DepthWeights Weights(double a)
{
  return Weights(a, 1.0 / a);
}

// Runs f over [first, last) in sequential batches, each in parallel, reporting progress
// between batches: about one batch per 2^18 table entries (small tables run in one).
template <typename Functor>
bool RunBatched(vtkIdType first, vtkIdType last, int tableSize, Functor& f,
  const ProgressFunction& progress)
{
  const vtkIdType total = last - first;
  if (total <= 0)
  {
    return !progress || progress(1.0);
  }
  const vtkIdType entries = static_cast<vtkIdType>(tableSize) * tableSize;
  const vtkIdType batches =
    std::min<vtkIdType>(total, std::max<vtkIdType>(1, std::min<vtkIdType>(20, entries >> 18)));
  for (vtkIdType b = 0; b < batches; ++b)
  {
    const vtkIdType b0 = first + total * b / batches;
    const vtkIdType b1 = first + total * (b + 1) / batches;
    vtkSMPTools::For(b0, b1, 1, f);
    if (progress && !progress(static_cast<double>(b + 1) / batches))
    {
      return false;
    }
  }
  return true;
}

// The constant slabs of the diagonal: alpha = 1 - exp(-d tau(s)), C = c(s) alpha.
void WriteDiagonal(const SampledTransferFunction& tf, double d, float* out)
{
  const int n = tf.TableSize;
  for (int i = 0; i < n; ++i)
  {
    const double alpha = -std::expm1(-d * tf.NodeTau[i]);
    float* o = out + 4 * (static_cast<size_t>(i) * n + i);
    for (int c = 0; c < 3; ++c)
    {
      o[c] = static_cast<float>(tf.NodeColor[3 * i + c] * alpha);
    }
    o[3] = static_cast<float>(alpha);
  }
}

//------------------------------------------------------------------------------
// Exact: the sliding window of DESIGN.md section 2 over sub-slabs, one per bin interval.
//
// A slab of k >= 1 bins crosses k intervals with sub-slabs of the same length h = d / k.
// Within one sub-slab the colour is integrated as a function of the optical depth phi
// (0 at the sub-slab's front, 1 at its back): phi is cut into P equal parts, on each the
// colour is replaced by its L2-best linear function (mean and first moment of the
// interval's sampled colour), which integrates exactly in closed form, and the P parts
// share the transmittance exp(-A / P). P grows with the sub-slab's depth A (P = 1 for
// thin ones); the thickest sub-slabs composite the sampled pieces themselves.
constexpr int MaxSegments = 16;                   // P in 1, 2, 4, 8, 16
constexpr int SegmentsPerInterval = 2 * MaxSegments - 1; // all levels
constexpr int SegmentStride = 6;                  // mean RGB, slope RGB
constexpr double MaxSegmentDepth = 0.1;           // a = A / P above this: next level
constexpr int GroupSize = 8; // slab lengths k per task: their entries lie side by side

struct IntervalModel
{
  int Intervals = 0;
  std::vector<double> Depth;    // per interval: optical depth per unit sub-slab length
  std::vector<double> InverseDepth; // 1 / Depth (0 where Depth is 0)
  std::vector<double> Segments; // per interval: SegmentsPerInterval x SegmentStride

  const double* Level(int m, int p) const
  {
    return this->Segments.data() +
      (static_cast<size_t>(m) * SegmentsPerInterval + (p - 1)) * SegmentStride;
  }

  void Build(const SampledTransferFunction& tf)
  {
    this->Intervals = tf.TableSize - 1;
    this->Depth.assign(this->Intervals, 0.0);
    this->InverseDepth.assign(this->Intervals, 0.0);
    this->Segments.assign(
      static_cast<size_t>(this->Intervals) * SegmentsPerInterval * SegmentStride, 0.0);
    vtkSMPTools::For(0, this->Intervals, [&](vtkIdType m0, vtkIdType m1) {
      std::vector<double> phi;
      for (vtkIdType m = m0; m < m1; ++m)
      {
        this->BuildInterval(tf, static_cast<int>(m), phi);
      }
    });
  }

  void BuildInterval(const SampledTransferFunction& tf, int m, std::vector<double>& phi)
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
    double* all = this->Segments.data() + static_cast<size_t>(m) * SegmentsPerInterval * SegmentStride;
    for (int part = 0; part < SegmentsPerInterval; ++part)
    {
      double* x = all + part * SegmentStride;
      for (int c = 0; c < 3; ++c)
      {
        x[3 + c] = 12.0 * (x[3 + c] - 0.5 * x[c]);
      }
    }
  }
};

struct ExactScratch
{
  std::vector<double> T, F, B;          // sub-slabs: transmittance, colour front/back order
  std::vector<double> PreT, PreF, PreB; // composites from the block start to m
  std::vector<double> SufT, SufF, SufB; // composites from m to the block end
  std::vector<DepthWeights> Pieces;
  std::vector<float> Front, Back; // GroupSize x N entries of sf < sb and sf > sb

  void Resize(int m)
  {
    if (static_cast<int>(this->T.size()) == m)
    {
      return;
    }
    this->Front.assign(static_cast<size_t>(GroupSize) * 4 * (m + 1), 0.0f);
    this->Back.assign(static_cast<size_t>(GroupSize) * 4 * (m + 1), 0.0f);
    for (auto* v : { &this->T, &this->PreT, &this->SufT })
    {
      v->assign(m, 0.0);
    }
    for (auto* v : { &this->F, &this->B, &this->PreF, &this->PreB, &this->SufF, &this->SufB })
    {
      v->assign(3 * static_cast<size_t>(m), 0.0);
    }
  }
};

class ExactKernel
{
public:
  ExactKernel(const SampledTransferFunction& tf, const IntervalModel& model, double d, float* out)
    : TF(tf)
    , Model(model)
    , D(d)
    , Out(out)
  {
  }

  void Initialize() {}
  void Reduce() {}

  // Tasks are groups of GroupSize consecutive slab lengths k (group g: k = 1 + g G ...).
  void operator()(vtkIdType g0, vtkIdType g1)
  {
    ExactScratch& s = this->Scratch.Local();
    s.Resize(this->Model.Intervals);
    const int n = this->TF.TableSize;
    for (vtkIdType g = g0; g < g1; ++g)
    {
      const int k0 = 1 + static_cast<int>(g) * GroupSize;
      const int k1 = std::min(k0 + GroupSize, n);
      for (int k = k0; k < k1; ++k)
      {
        this->SubSlabs(k, s);
        this->Windows(k, s, &s.Front[static_cast<size_t>(k - k0) * 4 * n],
          &s.Back[static_cast<size_t>(k - k0) * 4 * n]);
      }
      this->Scatter(k0, k1, s);
    }
  }

private:
  // Sub-slab m of length h = d / k: transmittance and colour in both directions.
  void SubSlabs(int k, ExactScratch& s)
  {
    const double h = this->D / k;
    const double inverseH = k / this->D;
    const int intervals = this->Model.Intervals;
    for (int m = 0; m < intervals; ++m)
    {
      double* f = &s.F[3 * static_cast<size_t>(m)];
      double* b = &s.B[3 * static_cast<size_t>(m)];
      const double depth = h * this->Model.Depth[m];
      if (!(depth > 0.0))
      {
        s.T[m] = 1.0;
        f[0] = f[1] = f[2] = b[0] = b[1] = b[2] = 0.0;
        continue;
      }
      if (depth > MaxSegmentDepth * MaxSegments)
      {
        this->Composite(m, h, s, f, b);
        continue;
      }
      const double inverseDepth = inverseH * this->Model.InverseDepth[m];
      if (depth <= MaxSegmentDepth) // one part: the common, thin case
      {
        const DepthWeights w = Weights(depth, inverseDepth);
        const double g = w.E1 - 0.5 * w.Alpha;
        const double* x = this->Model.Level(m, 1);
        for (int c = 0; c < 3; ++c)
        {
          f[c] = w.Alpha * x[c] + g * x[3 + c];
          b[c] = w.Alpha * x[c] - g * x[3 + c];
        }
        s.T[m] = w.Transmittance;
        continue;
      }
      int p = 2;
      while (depth > MaxSegmentDepth * p)
      {
        p *= 2;
      }
      const DepthWeights w = Weights(depth / p, p * inverseDepth);
      const double q = w.Transmittance;
      const double g = w.E1 - 0.5 * w.Alpha; // weight of the slope
      const double* seg = this->Model.Level(m, p);
      double fr = 0, fg = 0, fb = 0, br = 0, bg = 0, bb = 0;
      for (int i = p - 1; i >= 0; --i) // front to back: part 0 first, slope as is
      {
        const double* x = seg + SegmentStride * i;
        fr = fr * q + w.Alpha * x[0] + g * x[3];
        fg = fg * q + w.Alpha * x[1] + g * x[4];
        fb = fb * q + w.Alpha * x[2] + g * x[5];
      }
      for (int i = 0; i < p; ++i) // back to front: the last part first, slope reversed
      {
        const double* x = seg + SegmentStride * i;
        br = br * q + w.Alpha * x[0] - g * x[3];
        bg = bg * q + w.Alpha * x[1] - g * x[4];
        bb = bb * q + w.Alpha * x[2] - g * x[5];
      }
      double t = q;
      for (int i = 1; i < p; i *= 2)
      {
        t *= t;
      }
      s.T[m] = t;
      f[0] = fr;
      f[1] = fg;
      f[2] = fb;
      b[0] = br;
      b[1] = bg;
      b[2] = bb;
    }
  }

  // A thick sub-slab: composite its sampled pieces exactly.
  void Composite(int m, double h, ExactScratch& s, double* f, double* b)
  {
    const SampledTransferFunction& tf = this->TF;
    const int j0 = tf.BinStart[m];
    const int j1 = tf.BinStart[m + 1];
    s.Pieces.resize(j1 - j0);
    double tf_ = 1.0;
    f[0] = f[1] = f[2] = 0.0;
    for (int j = j0; j < j1; ++j)
    {
      const double a = h * tf.PieceDepth[j];
      DepthWeights& w = s.Pieces[j - j0];
      if (!(a > 0.0))
      {
        w = DepthWeights{ 1.0, 0.0, 0.0 };
        continue;
      }
      w = Weights(a);
      const double* c0 = &tf.PieceColor[6 * static_cast<size_t>(j)];
      for (int c = 0; c < 3; ++c)
      {
        f[c] += tf_ * (c0[c] * (w.Alpha - w.E1) + c0[c + 3] * w.E1);
      }
      tf_ *= w.Transmittance;
    }
    double tb = 1.0;
    b[0] = b[1] = b[2] = 0.0;
    for (int j = j1 - 1; j >= j0; --j)
    {
      const DepthWeights& w = s.Pieces[j - j0];
      const double* c0 = &tf.PieceColor[6 * static_cast<size_t>(j)];
      for (int c = 0; c < 3; ++c)
      {
        b[c] += tb * (c0[c + 3] * (w.Alpha - w.E1) + c0[c] * w.E1);
      }
      tb *= w.Transmittance;
    }
    s.T[m] = tf_;
  }

  // Row r holds the entries of sf < sb = r at columns r - k and those of sf > sb at
  // columns r + k: for consecutive k, side by side.
  void Scatter(int k0, int k1, const ExactScratch& s)
  {
    const int n = this->TF.TableSize;
    for (int r = 0; r < n; ++r)
    {
      float* row = this->Out + 4 * static_cast<size_t>(r) * n;
      for (int k = k0; k < k1 && r - k >= 0; ++k)
      {
        const float* x = &s.Front[(static_cast<size_t>(k - k0) * n + (r - k)) * 4];
        std::copy(x, x + 4, row + 4 * (r - k));
      }
      for (int k = k0; k < k1 && r + k < n; ++k)
      {
        const float* x = &s.Back[(static_cast<size_t>(k - k0) * n + r) * 4];
        std::copy(x, x + 4, row + 4 * (r + k));
      }
    }
  }

  // Every slab of k intervals is (suffix of a block of k) over (prefix of the next block).
  // front[4 i]: the slab sf = i, sb = i + k; back[4 i]: sf = i + k, sb = i.
  void Windows(int k, ExactScratch& s, float* front, float* back)
  {
    const int intervals = this->Model.Intervals;
    const int n = this->TF.TableSize;
    for (int start = 0; start < intervals; start += k)
    {
      const int end = std::min(start + k, intervals) - 1;
      double pt = 1.0, pf[3] = { 0, 0, 0 }, pb[3] = { 0, 0, 0 };
      for (int m = start; m <= end; ++m)
      {
        const double t = s.T[m];
        const double* f = &s.F[3 * static_cast<size_t>(m)];
        const double* b = &s.B[3 * static_cast<size_t>(m)];
        double* of = &s.PreF[3 * static_cast<size_t>(m)];
        double* ob = &s.PreB[3 * static_cast<size_t>(m)];
        for (int c = 0; c < 3; ++c)
        {
          pf[c] += pt * f[c];     // [start, m-1] over m
          pb[c] = b[c] + t * pb[c]; // m over [m-1 ... start]
          of[c] = pf[c];
          ob[c] = pb[c];
        }
        pt *= t;
        s.PreT[m] = pt;
      }
      double st = 1.0, sf[3] = { 0, 0, 0 }, sb[3] = { 0, 0, 0 };
      for (int m = end; m >= start; --m)
      {
        const double t = s.T[m];
        const double* f = &s.F[3 * static_cast<size_t>(m)];
        const double* b = &s.B[3 * static_cast<size_t>(m)];
        double* of = &s.SufF[3 * static_cast<size_t>(m)];
        double* ob = &s.SufB[3 * static_cast<size_t>(m)];
        for (int c = 0; c < 3; ++c)
        {
          sf[c] = f[c] + t * sf[c]; // m over [m+1, end]
          sb[c] += st * b[c];       // [end ... m+1] over m
          of[c] = sf[c];
          ob[c] = sb[c];
        }
        st *= t;
        s.SufT[m] = st;
      }
    }
    for (int i = 0; i + k < n; ++i)
    {
      const int j = i + k;
      const int e = j - 1; // the slab covers intervals [i, e]
      double t, f[3], b[3];
      const double* sf = &s.SufF[3 * static_cast<size_t>(i)];
      const double* sb = &s.SufB[3 * static_cast<size_t>(i)];
      if (i % k == 0)
      {
        t = s.SufT[i];
        for (int c = 0; c < 3; ++c)
        {
          f[c] = sf[c];
          b[c] = sb[c];
        }
      }
      else
      {
        const double* pf = &s.PreF[3 * static_cast<size_t>(e)];
        const double* pb = &s.PreB[3 * static_cast<size_t>(e)];
        const double st = s.SufT[i];
        const double pt = s.PreT[e];
        t = st * pt;
        for (int c = 0; c < 3; ++c)
        {
          f[c] = sf[c] + st * pf[c];
          b[c] = pb[c] + pt * sb[c];
        }
      }
      const float alpha = static_cast<float>(1.0 - t);
      float* of = front + 4 * static_cast<size_t>(i);
      float* ob = back + 4 * static_cast<size_t>(i);
      for (int c = 0; c < 3; ++c)
      {
        of[c] = static_cast<float>(f[c]);
        ob[c] = static_cast<float>(b[c]);
      }
      of[3] = alpha;
      ob[3] = alpha;
    }
  }

  const SampledTransferFunction& TF;
  const IntervalModel& Model;
  const double D;
  float* const Out;
  vtkSMPThreadLocal<ExactScratch> Scratch;
};

//------------------------------------------------------------------------------
// BruteForce: every entry composites all sampled pieces between its two table values.
class BruteForceKernel
{
public:
  BruteForceKernel(const SampledTransferFunction& tf, double d, float* out)
    : TF(tf)
    , D(d)
    , Out(out)
  {
  }

  void Initialize() {}
  void Reduce() {}

  void operator()(vtkIdType k0, vtkIdType k1)
  {
    const SampledTransferFunction& tf = this->TF;
    const int n = tf.TableSize;
    const int pieces = tf.GetNumberOfPieces();
    std::vector<DepthWeights>& w = this->Scratch.Local();
    w.resize(pieces);
    for (vtkIdType k = k0; k < k1; ++k)
    {
      // Pieces of a slab of k bins: the same for every slab of k bins.
      const double h = this->D / k;
      for (int j = 0; j < pieces; ++j)
      {
        const double a = h * tf.PieceDepth[j];
        w[j] = a > 0.0 ? Weights(a) : DepthWeights{ 1.0, 0.0, 0.0 };
      }
      for (int i = 0; i + k < n; ++i)
      {
        const int j = static_cast<int>(i + k);
        const int p0 = tf.BinStart[i];
        const int p1 = tf.BinStart[j];
        double t = 1.0, f[3] = { 0, 0, 0 };
        for (int p = p0; p < p1; ++p)
        {
          const double* c0 = &tf.PieceColor[6 * static_cast<size_t>(p)];
          for (int c = 0; c < 3; ++c)
          {
            f[c] += t * (c0[c] * (w[p].Alpha - w[p].E1) + c0[c + 3] * w[p].E1);
          }
          t *= w[p].Transmittance;
        }
        double tb = 1.0, b[3] = { 0, 0, 0 };
        for (int p = p1 - 1; p >= p0; --p)
        {
          const double* c0 = &tf.PieceColor[6 * static_cast<size_t>(p)];
          for (int c = 0; c < 3; ++c)
          {
            b[c] += tb * (c0[c + 3] * (w[p].Alpha - w[p].E1) + c0[c] * w[p].E1);
          }
          tb *= w[p].Transmittance;
        }
        float* of = this->Out + 4 * (static_cast<size_t>(j) * n + i);
        float* ob = this->Out + 4 * (static_cast<size_t>(i) * n + j);
        for (int c = 0; c < 3; ++c)
        {
          of[c] = static_cast<float>(f[c]);
          ob[c] = static_cast<float>(b[c]);
        }
        of[3] = static_cast<float>(1.0 - t);
        ob[3] = static_cast<float>(1.0 - tb);
      }
    }
  }

private:
  const SampledTransferFunction& TF;
  const double D;
  float* const Out;
  vtkSMPThreadLocal<std::vector<DepthWeights>> Scratch;
};

} // anonymous namespace

//------------------------------------------------------------------------------
std::string SampledTransferFunction::Build(vtkVolumeProperty* property, double lo, double hi, int n)
{
  vtkPiecewiseFunction* opacity = property->GetScalarOpacity(0);
  if (!opacity || opacity->GetSize() == 0)
  {
    return "the scalar opacity transfer function has no points";
  }
  const bool rgb = property->GetColorChannels(0) == 3;
  vtkColorTransferFunction* ctf = rgb ? property->GetRGBTransferFunction(0) : nullptr;
  vtkPiecewiseFunction* gray = rgb ? nullptr : property->GetGrayTransferFunction(0);
  if ((rgb && (!ctf || ctf->GetSize() == 0)) || (!rgb && (!gray || gray->GetSize() == 0)))
  {
    return rgb ? "the color transfer function has no points"
               : "the gray transfer function has no points";
  }
  const double u = property->GetScalarOpacityUnitDistance(0);
  if (!std::isfinite(u) || u <= 0.0)
  {
    std::ostringstream msg;
    msg << "ScalarOpacityUnitDistance must be finite and > 0, got " << u;
    return msg.str();
  }

  this->TableSize = n;
  this->Lo = lo;
  this->Hi = hi;
  this->Delta = (hi - lo) / (n - 1);
  auto colorAt = [&](double x, double c[3]) {
    if (rgb)
    {
      ctf->GetColor(x, c);
    }
    else
    {
      c[0] = c[1] = c[2] = gray->GetValue(x);
    }
  };

  // The uniform grid, evaluated by VTK in one pass each.
  const int ng = (n - 1) * SubSamples + 1;
  const double step = (hi - lo) / (ng - 1);
  auto gridX = [&](int i) { return lo + (hi - lo) * i / (ng - 1); };
  std::vector<double> gridAlpha(ng), gridColor(3 * static_cast<size_t>(ng));
  opacity->GetTable(lo, hi, ng, gridAlpha.data());
  if (rgb)
  {
    ctf->GetTable(lo, hi, ng, gridColor.data());
  }
  else
  {
    gray->GetTable(lo, hi, ng, gridColor.data(), 3);
    for (int i = 0; i < ng; ++i)
    {
      gridColor[3 * i + 1] = gridColor[3 * i + 2] = gridColor[3 * i];
    }
  }

  // Nodes of both functions: alpha and colour have kinks, or jumps (duplicate nodes,
  // clamping off), there.
  std::vector<double> nodes;
  double v[6];
  for (int i = 0; i < opacity->GetSize(); ++i)
  {
    opacity->GetNodeValue(i, v);
    nodes.push_back(v[0]);
  }
  for (int i = 0, size = rgb ? ctf->GetSize() : gray->GetSize(); i < size; ++i)
  {
    if (rgb)
    {
      ctf->GetNodeValue(i, v);
    }
    else
    {
      gray->GetNodeValue(i, v);
    }
    nodes.push_back(v[0]);
    // VTK 9.1's vtkColorTransferFunction::GetTable returns black for a sample exactly at
    // its first node: evaluate the samples next to colour nodes one by one.
    const double g = (v[0] - lo) / step;
    if (rgb && g > -1.0 && g < ng)
    {
      for (int k = std::max(0, static_cast<int>(std::floor(g)));
           k <= std::min(ng - 1, static_cast<int>(std::ceil(g))); ++k)
      {
        ctf->GetColor(gridX(k), &gridColor[3 * static_cast<size_t>(k)]);
      }
    }
  }
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());

  // Breakpoints with their values from the left and from the right (equal but at jumps).
  const double tolerance = 1e-9 * step;
  const double side = 1e-7 * step; // where the one-sided limits are evaluated
  struct Breakpoint
  {
    double X;
    double AlphaLeft, AlphaRight;
    double ColorLeft[3], ColorRight[3];
  };
  std::vector<Breakpoint> points;
  points.reserve(ng + nodes.size());
  auto atNode = [&](double x, Breakpoint& bp) {
    bp.X = x;
    bp.AlphaLeft = opacity->GetValue(x - side);
    bp.AlphaRight = opacity->GetValue(x + side);
    colorAt(x - side, bp.ColorLeft);
    colorAt(x + side, bp.ColorRight);
  };
  this->BinStart.assign(n, 0);
  auto node = std::lower_bound(nodes.begin(), nodes.end(), lo - tolerance);
  for (int i = 0; i < ng; ++i)
  {
    const double x = gridX(i);
    if (i % SubSamples == 0)
    {
      this->BinStart[i / SubSamples] = static_cast<int>(points.size());
    }
    Breakpoint bp;
    bp.X = x;
    bp.AlphaLeft = bp.AlphaRight = gridAlpha[i];
    std::copy(&gridColor[3 * i], &gridColor[3 * i] + 3, bp.ColorLeft);
    std::copy(&gridColor[3 * i], &gridColor[3 * i] + 3, bp.ColorRight);
    if (node != nodes.end() && std::abs(*node - x) <= tolerance)
    {
      atNode(x, bp); // a node on the grid
      ++node;
    }
    points.push_back(bp);
    if (i + 1 == ng)
    {
      break;
    }
    for (; node != nodes.end() && *node < gridX(i + 1) - tolerance; ++node)
    {
      atNode(*node, bp);
      points.push_back(bp);
    }
  }

  // 1 - alpha, clamped so that tau stays finite.
  auto transparency = [](double a) {
    a = std::isnan(a) ? 0.0 : a;
    return std::max(1.0 - std::min(std::max(a, 0.0), 1.0 - AlphaEpsilon), AlphaEpsilon);
  };
  const size_t pieces = points.size() - 1;
  this->X.resize(points.size());
  this->PieceDepth.resize(pieces);
  this->PieceColor.resize(6 * pieces);
  for (size_t j = 0; j <= pieces; ++j)
  {
    this->X[j] = points[j].X;
  }
  for (size_t j = 0; j < pieces; ++j)
  {
    const Breakpoint& a = points[j];
    const Breakpoint& b = points[j + 1];
    const double meanTau = MeanMinusLog(transparency(a.AlphaRight), transparency(b.AlphaLeft)) / u;
    this->PieceDepth[j] = meanTau * (b.X - a.X) / this->Delta;
    std::copy(a.ColorRight, a.ColorRight + 3, &this->PieceColor[6 * j]);
    std::copy(b.ColorLeft, b.ColorLeft + 3, &this->PieceColor[6 * j + 3]);
  }
  // The diagonal: the functions' values at the table values themselves.
  this->NodeTau.resize(n);
  this->NodeColor.resize(3 * static_cast<size_t>(n));
  for (int m = 0; m < n; ++m)
  {
    const int g = m * SubSamples;
    this->NodeTau[m] = (0.0 - std::log(transparency(gridAlpha[g]))) / u; // +0 if clear
    std::copy(&gridColor[3 * g], &gridColor[3 * g] + 3, &this->NodeColor[3 * m]);
  }
  return std::string();
}

//------------------------------------------------------------------------------
bool ComputeExact(
  const SampledTransferFunction& tf, double d, float* out, const ProgressFunction& progress)
{
  IntervalModel model;
  model.Build(tf);
  WriteDiagonal(tf, d, out);
  ExactKernel kernel(tf, model, d, out);
  const int groups = (tf.TableSize - 1 + GroupSize - 1) / GroupSize;
  return RunBatched(0, groups, tf.TableSize, kernel, progress);
}

//------------------------------------------------------------------------------
bool ComputeBruteForce(
  const SampledTransferFunction& tf, double d, float* out, const ProgressFunction& progress)
{
  WriteDiagonal(tf, d, out);
  BruteForceKernel kernel(tf, d, out);
  return RunBatched(1, tf.TableSize, tf.TableSize, kernel, progress);
}

//------------------------------------------------------------------------------
// IntegralFunctions (Engel et al.): T(s) = int tau, K(s) = int c tau, and per slab
// alpha = 1 - exp(-d dT / ds) exactly, C = alpha dK / dT: the slab's tau-weighted mean
// colour, ignoring the attenuation inside the slab.
bool ComputeIntegralFunctions(
  const SampledTransferFunction& tf, double d, float* out, const ProgressFunction& progress)
{
  const int n = tf.TableSize;
  std::vector<double> T(n, 0.0), K(3 * static_cast<size_t>(n), 0.0);
  double t = 0.0, k[3] = { 0, 0, 0 };
  for (int m = 0; m + 1 < n; ++m)
  {
    for (int j = tf.BinStart[m]; j < tf.BinStart[m + 1]; ++j)
    {
      const double depth = tf.PieceDepth[j];
      t += depth;
      for (int c = 0; c < 3; ++c)
      {
        k[c] += depth * 0.5 *
          (tf.PieceColor[6 * static_cast<size_t>(j) + c] +
            tf.PieceColor[6 * static_cast<size_t>(j) + 3 + c]);
      }
    }
    T[m + 1] = t;
    for (int c = 0; c < 3; ++c)
    {
      K[3 * (m + 1) + c] = k[c];
    }
  }
  WriteDiagonal(tf, d, out);
  auto rows = [&](vtkIdType j0, vtkIdType j1) {
    for (vtkIdType j = j0; j < j1; ++j) // sb
    {
      for (int i = 0; i < n; ++i) // sf
      {
        if (i == j)
        {
          continue;
        }
        const double dT = std::abs(T[j] - T[i]);
        const double alpha = -std::expm1(-d * dT / std::abs(static_cast<double>(j - i)));
        float* o = out + 4 * (static_cast<size_t>(j) * n + i);
        for (int c = 0; c < 3; ++c)
        {
          const double dK = K[3 * j + c] - K[3 * i + c];
          o[c] = dT > 0.0 ? static_cast<float>(alpha * dK / (T[j] - T[i])) : 0.0f;
        }
        o[3] = static_cast<float>(alpha);
      }
    }
  };
  return RunBatched(0, n, n, rows, progress);
}

}
