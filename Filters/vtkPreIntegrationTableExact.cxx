// The Exact table integrator (ComputeExact): owns the interval model (the colour moments
// of every bin interval) and the sliding-window kernel over it. It sees the transfer
// functions only as a SampledTransferFunction. The table math knows no OpenGL and no
// pipeline.
#include "vtkPreIntegrationTableIntegrators.h"

#include "vtkSMPThreadLocal.h"

#include <vector>

namespace vtkPreIntegrationTableInternals
{
namespace
{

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

} // anonymous namespace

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

}
