// The BruteForce table integrator (ComputeBruteForce), O(N^3 x 16), for validation: the
// table and the front-weighted table, each entry compositing its pieces one by one. It
// sees the transfer functions only as a SampledTransferFunction. The table math knows no
// OpenGL and no pipeline.
#include "vtkPreIntegrationTableIntegrators.h"

#include "vtkSMPThreadLocal.h"

#include <vector>

namespace vtkPreIntegrationTableInternals
{
namespace
{

// BruteForce: every entry composites all sampled pieces between its two table values.
class BruteForceKernel
{
public:
  BruteForceKernel(const SampledTransferFunction& tf, double d, float* out, float* front)
    : TF(tf)
    , D(d)
    , Out(out)
    , FrontOut(front)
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
      if (this->FrontOut)
      {
        std::vector<double>& e2 = this->SecondMoments.Local();
        e2.resize(pieces);
        for (int j = 0; j < pieces; ++j)
        {
          const double a = h * tf.PieceDepth[j];
          e2[j] = a > 0.0 ? SecondMoment(a, w[j]) : 0.0;
        }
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
        if (this->FrontOut)
        {
          this->FrontWeighted(i, j, w, this->FrontOut + 4 * (static_cast<size_t>(j) * n + i),
            this->FrontOut + 4 * (static_cast<size_t>(i) * n + j));
        }
      }
    }
  }

private:
  // The slabs between table values i < j, both ways, composited with the lighting weight
  // 1 - w (w = the position in the slab, 0 at its front): sf = i, sb = j into of and
  // sf = j, sb = i into ob. The weight is linear in the position, so on a piece (tau
  // constant, colour linear) the integrand is quadratic: WeightedEmission.
  void FrontWeighted(int i, int j, const std::vector<DepthWeights>& w, float* of, float* ob)
  {
    const SampledTransferFunction& tf = this->TF;
    const std::vector<double>& e2s = this->SecondMoments.Local();
    const int p0 = tf.BinStart[i];
    const int p1 = tf.BinStart[j];
    const double x0 = tf.X[p0];
    const double length = tf.X[p1] - x0;
    double t = 1.0, f[4] = { 0, 0, 0, 0 };
    for (int p = p0; p < p1; ++p) // front to back: 1 - w from 1 at x0 to 0 at the end
    {
      const double a = this->D / (j - i) * tf.PieceDepth[p];
      if (!(a > 0.0))
      {
        continue;
      }
      const double e2 = e2s[p];
      const double l0 = 1.0 - (tf.X[p] - x0) / length;
      const double l1 = 1.0 - (tf.X[p + 1] - x0) / length;
      const double* c0 = &tf.PieceColor[6 * static_cast<size_t>(p)];
      for (int c = 0; c < 3; ++c)
      {
        f[c] += t * WeightedEmission(w[p], e2, l0, l1, c0[c], c0[c + 3]);
      }
      f[3] += t * WeightedEmission(w[p], e2, l0, l1, 1.0, 1.0);
      t *= w[p].Transmittance;
    }
    double tb = 1.0, b[4] = { 0, 0, 0, 0 };
    for (int p = p1 - 1; p >= p0; --p) // back to front: 1 - w from 0 at x0 + length
    {
      const double a = this->D / (j - i) * tf.PieceDepth[p];
      if (!(a > 0.0))
      {
        continue;
      }
      const double e2 = e2s[p];
      const double l0 = (tf.X[p + 1] - x0) / length;
      const double l1 = (tf.X[p] - x0) / length;
      const double* c0 = &tf.PieceColor[6 * static_cast<size_t>(p)];
      for (int c = 0; c < 3; ++c)
      {
        b[c] += tb * WeightedEmission(w[p], e2, l0, l1, c0[c + 3], c0[c]);
      }
      b[3] += tb * WeightedEmission(w[p], e2, l0, l1, 1.0, 1.0);
      tb *= w[p].Transmittance;
    }
    for (int c = 0; c < 4; ++c)
    {
      of[c] = static_cast<float>(f[c]);
      ob[c] = static_cast<float>(b[c]);
    }
  }

  const SampledTransferFunction& TF;
  const double D;
  float* const Out;
  float* const FrontOut; // nullptr: no front-weighted table
  vtkSMPThreadLocal<std::vector<DepthWeights>> Scratch;
  vtkSMPThreadLocal<std::vector<double>> SecondMoments; // per piece, with Scratch
};

} // anonymous namespace

//------------------------------------------------------------------------------
bool ComputeBruteForce(const SampledTransferFunction& tf, double d, float* out, float* front,
  const ProgressFunction& progress)
{
  WriteDiagonal(tf, d, out);
  if (front)
  {
    WriteFrontDiagonal(tf, d, front);
  }
  BruteForceKernel kernel(tf, d, out, front);
  return RunBatched(1, tf.TableSize, tf.TableSize, kernel, progress);
}

}
