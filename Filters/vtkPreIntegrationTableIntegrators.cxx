// The table's diagonal, written the same way by every integrator (see
// vtkPreIntegrationTableIntegrators.h). The table math knows no OpenGL and no pipeline.
#include "vtkPreIntegrationTableIntegrators.h"

namespace vtkPreIntegrationTableInternals
{

//------------------------------------------------------------------------------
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
void WriteFrontDiagonal(const SampledTransferFunction& tf, double d, float* front)
{
  const int n = tf.TableSize;
  for (int i = 0; i < n; ++i)
  {
    const double a = d * tf.NodeTau[i];
    double share = 0.0;
    if (a > 0.0)
    {
      const DepthWeights w = Weights(a);
      share = w.Alpha - w.E1;
    }
    float* o = front + 4 * (static_cast<size_t>(i) * n + i);
    for (int c = 0; c < 3; ++c)
    {
      o[c] = static_cast<float>(tf.NodeColor[3 * i + c] * share);
    }
    o[3] = static_cast<float>(share);
  }
}

}
