// The BruteForce table integrator (ComputeBruteForce), O(N^3 x 16), for validation. It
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
bool ComputeBruteForce(
  const SampledTransferFunction& tf, double d, float* out, const ProgressFunction& progress)
{
  WriteDiagonal(tf, d, out);
  BruteForceKernel kernel(tf, d, out);
  return RunBatched(1, tf.TableSize, tf.TableSize, kernel, progress);
}

}
