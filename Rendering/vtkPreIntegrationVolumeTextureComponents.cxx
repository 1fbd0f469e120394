// vtkPreIntegrationVolumeTexture::UploadComponents: 2 to 4 components of a multi-component
// array as the channels of one 16-bit normalised 3D texture, each over its own range
// (independent components mixed in the slabs). Knows nothing of the vtkVolumeProperty.
#include "vtkPreIntegrationVolumeTexture.h"

#include "vtkArrayDispatch.h"
#include "vtkDataArray.h"
#include "vtkDataArrayRange.h"
#include "vtkNew.h"
#include "vtkSMPTools.h"
#include "vtkTextureObject.h"
#include "vtkUnsignedShortArray.h"
#include "vtk_glew.h"

#include <algorithm>
#include <atomic>
#include <cmath>

namespace
{
// out[t n + k] = 65535 (v_t,c_k - lo_k) / (hi_k - lo_k), rounded; finite is cleared on a
// NaN or infinite value.
struct NormaliseWorker
{
  template <typename ArrayT>
  void operator()(ArrayT* in, const int* components, int n, const double (*ranges)[2],
    unsigned short* out, std::atomic<bool>* finite)
  {
    const auto tuples = vtk::DataArrayTupleRange(in);
    double scale[4], lo[4];
    for (int k = 0; k < n; ++k)
    {
      lo[k] = ranges[k][0];
      scale[k] = 65535.0 / (ranges[k][1] - ranges[k][0]);
    }
    vtkSMPTools::For(0, tuples.size(),
      [&](vtkIdType begin, vtkIdType end)
      {
        bool ok = true;
        for (vtkIdType t = begin; t < end; ++t)
        {
          const auto tuple = tuples[t];
          for (int k = 0; k < n; ++k)
          {
            const double v = static_cast<double>(tuple[components[k]]);
            ok = ok && std::isfinite(v);
            const double u = std::min(std::max((v - lo[k]) * scale[k], 0.0), 65535.0);
            out[t * n + k] = static_cast<unsigned short>(u + 0.5);
          }
        }
        if (!ok)
        {
          *finite = false;
        }
      });
  }
};
}

bool vtkPreIntegrationVolumeTexture::UploadComponents(vtkOpenGLRenderWindow* window,
  vtkDataArray* scalars, const int dims[3], const int* components, int n, std::string& error)
{
  const vtkIdType count = static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2];
  if (n < 2 || n > 4 || scalars->GetNumberOfTuples() != count)
  {
    error = "the scalars do not match the texture size";
    return false;
  }
  for (int k = 0; k < n; ++k)
  {
    double* r = this->ComponentRanges[k];
    scalars->GetFiniteRange(r, components[k]);
    if (!(r[1] > r[0])) // a constant component: +-0.5 around it (as one scalar's table)
    {
      r[0] -= 0.5;
      r[1] += 0.5;
    }
  }
  vtkNew<vtkUnsignedShortArray> data;
  data->SetNumberOfComponents(n);
  data->SetNumberOfTuples(count);
  std::atomic<bool> finite(true);
  NormaliseWorker worker;
  if (!vtkArrayDispatch::Dispatch::Execute(
        scalars, worker, components, n, this->ComponentRanges, data->GetPointer(0), &finite))
  {
    worker(scalars, components, n, this->ComponentRanges, data->GetPointer(0), &finite);
  }
  if (!finite)
  {
    error = "the scalars contain NaN or infinite values (not supported: replace them, "
            "e.g. with vtkImageMathematics or numpy, before rendering)";
    return false;
  }
  static const unsigned int internal[5] = { 0, 0, GL_RG16, GL_RGB16, GL_RGBA16 };
  static const unsigned int format[5] = { 0, 0, GL_RG, GL_RGB, GL_RGBA };
  this->Prepare(window, internal[n], format[n], GL_UNSIGNED_SHORT);
  if (!this->Create(window, dims, n, VTK_UNSIGNED_SHORT, data->GetVoidPointer(0), error))
  {
    return false;
  }
  this->Channels = n;
  this->ValueScale = 1.0; // (per channel: the ranges)
  std::copy(this->ComponentRanges[0], this->ComponentRanges[0] + 2, this->Range);
  this->ScalarType = VTK_UNSIGNED_SHORT;
  this->MemorySize = count * n * static_cast<vtkIdType>(sizeof(unsigned short));
  return true;
}
