// The IntegralFunctions table integrator (ComputeIntegralFunctions, Engel et al.): the
// running integrals of tau and of c tau over the sampled pieces, then one closed form per
// entry. It sees the transfer functions only as a SampledTransferFunction. The table math
// knows no OpenGL and no pipeline.
#include "vtkPreIntegrationTableIntegrators.h"

#include <vector>

namespace vtkPreIntegrationTableInternals
{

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
