// The Exact table integrator (ComputeExact): the sliding-window kernel over the interval
// model (vtkPreIntegrationTableExactModel.h), for the table and the front-weighted table.
// It sees the transfer functions only as a SampledTransferFunction. The table math knows
// no OpenGL and no pipeline.
#include "vtkPreIntegrationTableExactModel.h"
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
constexpr int GroupSize = 8; // slab lengths k per task: their entries lie side by side

// The front-weighted table (see SetComputeFrontWeighted) needs the first moment of the
// position w in the slab, B = d int w c tau T dw (RGB, and A with c = 1); then
// C_f = C - B, A_f = alpha - B. A slab of k sub-slabs m = 0 ... k - 1 has w = (m + t) / k,
// t the position inside sub-slab m, so k B = sum_m T_<m (m C_m + M_m) with M_m the
// sub-slab's own moment h int t c tau T dt. Runs X, Y of n_X, n_Y sub-slabs compose
// associatively: k B_XY = k B_X + T_X (k B_Y + n_X C_Y). Within a sub-slab t is a
// function of the optical depth phi (piecewise linear: tau is constant on each piece), so
// M_m is integrated as the colour is, with g(phi) = t(phi) (c(phi), 1) in place of c: the
// model holds the mean and L2-best slope of g per part.

struct ExactScratch
{
  std::vector<double> T, F, B;          // sub-slabs: transmittance, colour front/back order
  std::vector<double> PreT, PreF, PreB; // composites from the block start to m
  std::vector<double> SufT, SufF, SufB; // composites from m to the block end
  std::vector<DepthWeights> Pieces;
  std::vector<float> Front, Back; // GroupSize x N entries of sf < sb and sf > sb
  // Front-weighted table only, RGBA per sub-slab: the moments M in both orders, the run
  // moments k B from the block start to m and from m to the block end, both orders.
  std::vector<double> MF, MB, PreMF, PreMB, SufMF, SufMB;
  std::vector<float> FrontFW, BackFW; // as Front, Back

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

  void ResizeFrontWeighted(int m)
  {
    if (static_cast<int>(this->MF.size()) == 4 * m)
    {
      return;
    }
    this->FrontFW.assign(static_cast<size_t>(GroupSize) * 4 * (m + 1), 0.0f);
    this->BackFW.assign(static_cast<size_t>(GroupSize) * 4 * (m + 1), 0.0f);
    for (auto* v : { &this->MF, &this->MB, &this->PreMF, &this->PreMB, &this->SufMF,
           &this->SufMB })
    {
      v->assign(4 * static_cast<size_t>(m), 0.0);
    }
  }
};

class ExactKernel
{
public:
  ExactKernel(const SampledTransferFunction& tf, const IntervalModel& model, double d,
    float* out, float* front)
    : TF(tf)
    , Model(model)
    , D(d)
    , Out(out)
    , FrontOut(front)
  {
  }

  void Initialize() {}
  void Reduce() {}

  // Tasks are groups of GroupSize consecutive slab lengths k (group g: k = 1 + g G ...).
  void operator()(vtkIdType g0, vtkIdType g1)
  {
    ExactScratch& s = this->Scratch.Local();
    s.Resize(this->Model.Intervals);
    if (this->FrontOut)
    {
      s.ResizeFrontWeighted(this->Model.Intervals);
    }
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
        if (this->FrontOut)
        {
          this->SubSlabMoments(k, s);
          this->MomentRuns(k, s);
          this->MomentWindows(k, s, &s.FrontFW[static_cast<size_t>(k - k0) * 4 * n],
            &s.BackFW[static_cast<size_t>(k - k0) * 4 * n]);
        }
      }
      this->Scatter(k0, k1, s.Front, s.Back, this->Out);
      if (this->FrontOut)
      {
        this->Scatter(k0, k1, s.FrontFW, s.BackFW, this->FrontOut);
      }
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

  // Front-weighted table: the moments M of every sub-slab of length d / k, both orders
  // (MB: traversed from its back, t measured from there), RGBA. As SubSlabs, with g.
  void SubSlabMoments(int k, ExactScratch& s)
  {
    const double h = this->D / k;
    const double inverseH = k / this->D;
    for (int m = 0; m < this->Model.Intervals; ++m)
    {
      double* mf = &s.MF[4 * static_cast<size_t>(m)];
      double* mb = &s.MB[4 * static_cast<size_t>(m)];
      const double depth = h * this->Model.Depth[m];
      if (!(depth > 0.0))
      {
        mf[0] = mf[1] = mf[2] = mf[3] = mb[0] = mb[1] = mb[2] = mb[3] = 0.0;
        continue;
      }
      if (depth > MaxSegmentDepth * MaxSegments)
      {
        this->CompositeMoments(m, h, mf, mb);
        continue;
      }
      const double inverseDepth = inverseH * this->Model.InverseDepth[m];
      int p = 1;
      while (depth > MaxSegmentDepth * p)
      {
        p *= 2;
      }
      const DepthWeights w = Weights(depth / p, p * inverseDepth);
      const double q = w.Transmittance;
      const double g = w.E1 - 0.5 * w.Alpha; // weight of the slope
      const double* seg = this->Model.MomentLevel(m, p);
      double f[4] = { 0, 0, 0, 0 }, r[4] = { 0, 0, 0, 0 };
      for (int i = p - 1; i >= 0; --i) // front to back
      {
        const double* x = seg + MomentStride * i;
        for (int c = 0; c < 4; ++c)
        {
          f[c] = f[c] * q + w.Alpha * x[c] + g * x[4 + c];
        }
      }
      for (int i = 0; i < p; ++i) // back to front: slope reversed
      {
        const double* x = seg + MomentStride * i;
        for (int c = 0; c < 4; ++c)
        {
          r[c] = r[c] * q + w.Alpha * x[c] - g * x[4 + c];
        }
      }
      // From the back the position is 1 - t: M_b = (back-to-front composite) - r.
      const double* b = &s.B[3 * static_cast<size_t>(m)];
      for (int c = 0; c < 4; ++c)
      {
        mf[c] = f[c];
        mb[c] = (c < 3 ? b[c] : 1.0 - s.T[m]) - r[c];
      }
    }
  }

  // A thick sub-slab's moments from its sampled pieces (tau constant, colour and t linear
  // on each: WeightedEmission), both orders.
  void CompositeMoments(int m, double h, double* mf, double* mb)
  {
    const SampledTransferFunction& tf = this->TF;
    const int j0 = tf.BinStart[m];
    const int j1 = tf.BinStart[m + 1];
    const double x0 = tf.X[j0];
    const double length = tf.X[j1] - x0;
    double tf_ = 1.0, tb = 1.0;
    std::fill(mf, mf + 4, 0.0);
    std::fill(mb, mb + 4, 0.0);
    for (int j = j0; j < j1; ++j)
    {
      const double a = h * tf.PieceDepth[j];
      if (!(a > 0.0))
      {
        continue;
      }
      const DepthWeights w = Weights(a);
      const double e2 = SecondMoment(a, w);
      const double ta = (tf.X[j] - x0) / length, tb1 = (tf.X[j + 1] - x0) / length;
      const double* c0 = &tf.PieceColor[6 * static_cast<size_t>(j)];
      for (int c = 0; c < 4; ++c)
      {
        const double ca = c < 3 ? c0[c] : 1.0, cb = c < 3 ? c0[c + 3] : 1.0;
        mf[c] += tf_ * WeightedEmission(w, e2, ta, tb1, ca, cb);
      }
      tf_ *= w.Transmittance;
    }
    for (int j = j1 - 1; j >= j0; --j)
    {
      const double a = h * tf.PieceDepth[j];
      if (!(a > 0.0))
      {
        continue;
      }
      const DepthWeights w = Weights(a);
      const double e2 = SecondMoment(a, w);
      const double ta = 1.0 - (tf.X[j + 1] - x0) / length, tb1 = 1.0 - (tf.X[j] - x0) / length;
      const double* c0 = &tf.PieceColor[6 * static_cast<size_t>(j)];
      for (int c = 0; c < 4; ++c)
      {
        const double ca = c < 3 ? c0[c + 3] : 1.0, cb = c < 3 ? c0[c] : 1.0;
        mb[c] += tb * WeightedEmission(w, e2, ta, tb1, ca, cb);
      }
      tb *= w.Transmittance;
    }
  }

  // The run moments k B of the blocks of k sub-slabs, as Windows' prefixes and suffixes
  // (after Windows, whose composites they read): RGBA, C_Y = (colour, 1 - T_Y).
  void MomentRuns(int k, ExactScratch& s)
  {
    const int intervals = this->Model.Intervals;
    for (int start = 0; start < intervals; start += k)
    {
      const int end = std::min(start + k, intervals) - 1;
      // Prefixes [start, m]: m joins at the back (forward) and at the front (reverse).
      double pf[4] = { 0, 0, 0, 0 }, pb[4] = { 0, 0, 0, 0 }, yb[4] = { 0, 0, 0, 0 };
      double pt = 1.0; // transmittance of [start, m - 1]
      for (int m = start; m <= end; ++m)
      {
        const double t = s.T[m];
        const double n = m - start;
        const double* f = &s.F[3 * static_cast<size_t>(m)];
        const double* mf = &s.MF[4 * static_cast<size_t>(m)];
        const double* mb = &s.MB[4 * static_cast<size_t>(m)];
        const double cm[4] = { f[0], f[1], f[2], 1.0 - t };
        for (int c = 0; c < 4; ++c)
        {
          pf[c] += pt * (mf[c] + n * cm[c]);
          pb[c] = mb[c] + t * (pb[c] + yb[c]);
        }
        std::copy(pf, pf + 4, &s.PreMF[4 * static_cast<size_t>(m)]);
        std::copy(pb, pb + 4, &s.PreMB[4 * static_cast<size_t>(m)]);
        pt = s.PreT[m];
        const double* b = &s.PreB[3 * static_cast<size_t>(m)]; // [m ... start], next Y
        yb[0] = b[0];
        yb[1] = b[1];
        yb[2] = b[2];
        yb[3] = 1.0 - pt;
      }
      // Suffixes [m, end]: m joins at the front (forward) and at the back (reverse).
      double sf[4] = { 0, 0, 0, 0 }, sb[4] = { 0, 0, 0, 0 }, yf[4] = { 0, 0, 0, 0 };
      double st = 1.0; // transmittance of [m + 1, end]
      for (int m = end; m >= start; --m)
      {
        const double t = s.T[m];
        const double n = end - m;
        const double* b = &s.B[3 * static_cast<size_t>(m)];
        const double* mf = &s.MF[4 * static_cast<size_t>(m)];
        const double* mb = &s.MB[4 * static_cast<size_t>(m)];
        const double cm[4] = { b[0], b[1], b[2], 1.0 - t };
        for (int c = 0; c < 4; ++c)
        {
          sf[c] = mf[c] + t * (sf[c] + yf[c]);
          sb[c] += st * (mb[c] + n * cm[c]);
        }
        std::copy(sf, sf + 4, &s.SufMF[4 * static_cast<size_t>(m)]);
        std::copy(sb, sb + 4, &s.SufMB[4 * static_cast<size_t>(m)]);
        st = s.SufT[m];
        const double* f = &s.SufF[3 * static_cast<size_t>(m)]; // [m, end], next Y
        yf[0] = f[0];
        yf[1] = f[1];
        yf[2] = f[2];
        yf[3] = 1.0 - st;
      }
    }
  }

  // The front-weighted entries of the slabs of k intervals, as Windows: C_f = C - B,
  // A_f = alpha - B_A, with (suffix X of a block) over (prefix Y of the next).
  void MomentWindows(int k, ExactScratch& s, float* front, float* back)
  {
    const int n = this->TF.TableSize;
    auto at = [](const std::vector<double>& v, int m) { return &v[4 * static_cast<size_t>(m)]; };
    auto rgb = [](const std::vector<double>& v, int m) { return &v[3 * static_cast<size_t>(m)]; };
    const double inverseK = 1.0 / k;
    for (int i = 0; i + k < n; ++i)
    {
      const int e = i + k - 1; // the slab covers intervals [i, e]
      const int r = i % k;     // the suffix has k - r sub-slabs, the prefix r
      const double st = s.SufT[i];
      const double pt = r ? s.PreT[e] : 1.0;
      const double t = r ? st * pt : st;
      double cf[4], cb[4], bf[4], bb[4];
      for (int c = 0; c < 4; ++c)
      {
        const double xf = c < 3 ? rgb(s.SufF, i)[c] : 1.0 - st;
        const double xb = c < 3 ? rgb(s.SufB, i)[c] : 1.0 - st;
        if (!r)
        {
          cf[c] = xf;
          cb[c] = xb;
          bf[c] = at(s.SufMF, i)[c];
          bb[c] = at(s.SufMB, i)[c];
          continue;
        }
        const double yf = c < 3 ? rgb(s.PreF, e)[c] : 1.0 - pt;
        const double yb = c < 3 ? rgb(s.PreB, e)[c] : 1.0 - pt;
        cf[c] = c < 3 ? xf + st * yf : 1.0 - t;
        cb[c] = c < 3 ? yb + pt * xb : 1.0 - t;
        bf[c] = at(s.SufMF, i)[c] + st * (at(s.PreMF, e)[c] + (k - r) * yf);
        bb[c] = at(s.PreMB, e)[c] + pt * (at(s.SufMB, i)[c] + r * xb);
      }
      float* of = front + 4 * static_cast<size_t>(i);
      float* ob = back + 4 * static_cast<size_t>(i);
      for (int c = 0; c < 4; ++c)
      {
        of[c] = static_cast<float>(cf[c] - bf[c] * inverseK);
        ob[c] = static_cast<float>(cb[c] - bb[c] * inverseK);
      }
    }
  }

  // Row r holds the entries of sf < sb = r at columns r - k and those of sf > sb at
  // columns r + k: for consecutive k, side by side.
  void Scatter(int k0, int k1, const std::vector<float>& front, const std::vector<float>& back,
    float* out)
  {
    const int n = this->TF.TableSize;
    for (int r = 0; r < n; ++r)
    {
      float* row = out + 4 * static_cast<size_t>(r) * n;
      for (int k = k0; k < k1 && r - k >= 0; ++k)
      {
        const float* x = &front[(static_cast<size_t>(k - k0) * n + (r - k)) * 4];
        std::copy(x, x + 4, row + 4 * (r - k));
      }
      for (int k = k0; k < k1 && r + k < n; ++k)
      {
        const float* x = &back[(static_cast<size_t>(k - k0) * n + r) * 4];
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
  float* const FrontOut; // nullptr: no front-weighted table
  vtkSMPThreadLocal<ExactScratch> Scratch;
};

} // anonymous namespace

//------------------------------------------------------------------------------
bool ComputeExact(const SampledTransferFunction& tf, double d, float* out, float* front,
  const ProgressFunction& progress)
{
  IntervalModel model;
  model.Build(tf, front != nullptr);
  WriteDiagonal(tf, d, out);
  if (front)
  {
    WriteFrontDiagonal(tf, d, front);
  }
  ExactKernel kernel(tf, model, d, out, front);
  const int groups = (tf.TableSize - 1 + GroupSize - 1) / GroupSize;
  return RunBatched(0, groups, tf.TableSize, kernel, progress);
}

}
