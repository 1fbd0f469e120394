// The IntegralFunctions table integrator (ComputeIntegralFunctions, Engel et al.): the
// running integrals of tau and of c tau over the sampled pieces, then one closed form per
// entry; for the front-weighted table also their first moments. It sees the transfer
// functions only as a SampledTransferFunction. The table math knows no OpenGL and no
// pipeline.
#include "vtkPreIntegrationTableIntegrators.h"

#include <memory>
#include <vector>

namespace vtkPreIntegrationTableInternals
{

namespace
{

// The front-weighted analogue, with the same approximation (no attenuation inside the
// slab): A_f = alpha int (1 - w) tau / int tau, C_f = alpha int (1 - w) c tau / int tau,
// w = (x - i) / (j - i) the position in the slab, x the scalar in bins. With the first
// moments T1(x) = int x tau and K1(x) = int x c tau (pieces have constant tau and linear
// colour, so these are exact on the sampled functions):
// int_i^j (1 - w) f dx / (j - i) = (j dF - dF1) / (j - i)^2 for F = T, K (either order).
class FrontMoments
{
public:
  explicit FrontMoments(const SampledTransferFunction& tf)
    : N(tf.TableSize)
    , Values(8 * static_cast<size_t>(tf.TableSize), 0.0)
  {
    double acc[8] = { 0, 0, 0, 0, 0, 0, 0, 0 }; // T, K rgb, T1, K1 rgb
    const double lo = tf.Lo, delta = tf.Delta;
    for (int m = 0; m + 1 < this->N; ++m)
    {
      for (int j = tf.BinStart[m]; j < tf.BinStart[m + 1]; ++j)
      {
        const double depth = tf.PieceDepth[j];
        const double x0 = (tf.X[j] - lo) / delta, x1 = (tf.X[j + 1] - lo) / delta;
        const double* c = &tf.PieceColor[6 * static_cast<size_t>(j)];
        acc[0] += depth;
        acc[4] += depth * 0.5 * (x0 + x1);
        for (int k = 0; k < 3; ++k)
        {
          const double dc = c[3 + k] - c[k], dx = x1 - x0;
          acc[1 + k] += depth * 0.5 * (c[k] + c[3 + k]);
          acc[5 + k] += depth * (x0 * c[k] + 0.5 * (x0 * dc + dx * c[k]) + dx * dc / 3.0);
        }
      }
      std::copy(acc, acc + 8, &this->Values[8 * static_cast<size_t>(m + 1)]);
    }
  }

  // The entry sf = i, sb = j (i != j) of the front-weighted table, given its alpha.
  void Entry(int i, int j, double alpha, float* o) const
  {
    const double* vi = &this->Values[8 * static_cast<size_t>(i)];
    const double* vj = &this->Values[8 * static_cast<size_t>(j)];
    const double dT = vj[0] - vi[0];
    if (!(std::abs(dT) > 0.0))
    {
      o[0] = o[1] = o[2] = o[3] = 0.0f;
      return;
    }
    const double scale = alpha / ((j - i) * dT); // alpha / int tau, and 1 / (j - i)
    for (int c = 0; c < 4; ++c)
    {
      const double f = c < 3 ? vj[1 + c] - vi[1 + c] : dT;
      const double f1 = c < 3 ? vj[5 + c] - vi[5 + c] : vj[4] - vi[4];
      o[c] = static_cast<float>(scale * (j * f - f1));
    }
  }

private:
  const int N;
  std::vector<double> Values; // per table value: T, K rgb, T1, K1 rgb
};

}

//------------------------------------------------------------------------------
// IntegralFunctions (Engel et al.): T(s) = int tau, K(s) = int c tau, and per slab
// alpha = 1 - exp(-d dT / ds) exactly, C = alpha dK / dT: the slab's tau-weighted mean
// colour, ignoring the attenuation inside the slab.
bool ComputeIntegralFunctions(const SampledTransferFunction& tf, double d, float* out,
  float* front, const ProgressFunction& progress)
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
  std::unique_ptr<FrontMoments> moments;
  if (front)
  {
    WriteFrontDiagonal(tf, d, front);
    moments.reset(new FrontMoments(tf));
  }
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
        if (moments)
        {
          moments->Entry(
            i, static_cast<int>(j), alpha, front + 4 * (static_cast<size_t>(j) * n + i));
        }
      }
    }
  };
  return RunBatched(0, n, n, rows, progress);
}

}
