// vtkPreIntegrationVolumeTexture::UploadComponents: 2 to 4 components of a multi-component
// array as the channels of one 16-bit normalised 3D texture, each over its own range
// (independent components mixed in the slabs); UploadRGBA: dependent RGBA as VTK 9.1's
// shader sees it. Knows nothing of the vtkVolumeProperty.
#include "vtkPreIntegrationVolumeTexture.h"

#include "vtkArrayDispatch.h"
#include "vtkDataArray.h"
#include "vtkDataArrayRange.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkPreIntegrationComponentRanges.h"
#include "vtkSMPTools.h"
#include "vtkTextureObject.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedShortArray.h"
#include "vtkPreIntegrationGL.h"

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
  vtkDataArray* scalars, const int dims[3], const int* components, int n, std::string& error,
  const vtkPreIntegrationComponentRanges* fixed)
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
    if (fixed)
    {
      fixed->GetEffectiveRange(scalars, components[k], r);
    }
    else
    {
      scalars->GetFiniteRange(r, components[k]);
    }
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
  for (int k = 0; k < n; ++k)
  {
    this->ChannelScale[k] = this->ComponentRanges[k][1] - this->ComponentRanges[k][0];
  }
  std::copy(this->ComponentRanges[0], this->ComponentRanges[0] + 2, this->Range);
  this->ScalarType = VTK_UNSIGNED_SHORT;
  this->MemorySize = count * n * static_cast<vtkIdType>(sizeof(unsigned short));
  return true;
}

namespace
{
// VTK 9.1's raw RGBA values (vtkVolumeTexture: GL's normalisation of char and short types,
// the CPU's per-component normalisation of the larger ones, float as it is).
struct RawWorker
{
  template <typename ArrayT>
  void operator()(ArrayT* in, const double (*ranges)[2], int vtkType, float* outF,
    unsigned short* outU, std::atomic<bool>* finite)
  {
    const auto values = vtk::DataArrayValueRange<4>(in);
    double scale[4], lo[4];
    for (int k = 0; k < 4; ++k)
    {
      switch (vtkType)
      {
        case VTK_UNSIGNED_CHAR:
          scale[k] = 257.0; // to 16 bits: the same normalised value
          lo[k] = 0.0;
          break;
        case VTK_SIGNED_CHAR:
          scale[k] = 1.0 / 127.0;
          lo[k] = 0.0;
          break;
        case VTK_SHORT:
          scale[k] = 1.0 / 32767.0;
          lo[k] = 0.0;
          break;
        case VTK_UNSIGNED_SHORT:
        case VTK_FLOAT:
          scale[k] = 1.0;
          lo[k] = 0.0;
          break;
        default:
          scale[k] = 1.0 / (ranges[k][1] - ranges[k][0]);
          lo[k] = ranges[k][0];
      }
    }
    vtkSMPTools::For(0, values.size(),
      [&](vtkIdType begin, vtkIdType end)
      {
        bool ok = true;
        for (vtkIdType i = begin; i < end; ++i)
        {
          const double v = static_cast<double>(values[i]);
          ok = ok && std::isfinite(v);
          const double raw = (v - lo[i % 4]) * scale[i % 4];
          if (outU)
          {
            outU[i] = static_cast<unsigned short>(std::min(std::max(raw, 0.0), 65535.0) + 0.5);
          }
          else
          {
            outF[i] = static_cast<float>(raw);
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

int vtkPreIntegrationVolumeTexture::ChannelBytes(int vtkType, bool rgba)
{
  if (!rgba)
  {
    return 2; // normalised 16-bit
  }
  return vtkType == VTK_UNSIGNED_CHAR || vtkType == VTK_UNSIGNED_SHORT ? 2 : 4;
}

bool vtkPreIntegrationVolumeTexture::UploadRGBA(
  vtkOpenGLRenderWindow* window, vtkDataArray* scalars, const int dims[3], std::string& error,
  const vtkPreIntegrationComponentRanges* fixed)
{
  const vtkIdType count = static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2];
  if (scalars->GetNumberOfComponents() != 4 || scalars->GetNumberOfTuples() != count)
  {
    error = "the scalars do not match the texture size";
    return false;
  }
  for (int k = 0; k < 4; ++k)
  {
    double* r = this->ComponentRanges[k];
    if (fixed)
    {
      fixed->GetEffectiveRange(scalars, k, r);
    }
    else
    {
      scalars->GetFiniteRange(r, k);
    }
    if (!(r[1] > r[0]))
    {
      r[0] -= 0.5;
      r[1] += 0.5;
    }
  }
  const int type = scalars->GetDataType();
  const bool wide = ChannelBytes(type, true) == 2;
  vtkSmartPointer<vtkDataArray> data;
  if (wide)
  {
    data = vtkSmartPointer<vtkUnsignedShortArray>::New();
  }
  else
  {
    data = vtkSmartPointer<vtkFloatArray>::New();
  }
  data->SetNumberOfComponents(4);
  data->SetNumberOfTuples(count);
  std::atomic<bool> finite(true);
  float* f = wide ? nullptr : static_cast<float*>(data->GetVoidPointer(0));
  unsigned short* u = wide ? static_cast<unsigned short*>(data->GetVoidPointer(0)) : nullptr;
  RawWorker worker;
  if (!vtkArrayDispatch::Dispatch::Execute(scalars, worker, this->ComponentRanges, type, f, u,
        &finite))
  {
    worker(scalars, this->ComponentRanges, type, f, u, &finite);
  }
  if (!finite)
  {
    error = "the scalars contain NaN or infinite values (not supported: replace them, "
            "e.g. with vtkImageMathematics or numpy, before rendering)";
    return false;
  }
  this->Prepare(window, wide ? GL_RGBA16 : GL_RGBA32F, GL_RGBA, wide ? GL_UNSIGNED_SHORT : GL_FLOAT);
  if (!this->Create(window, dims, 4, data->GetDataType(), data->GetVoidPointer(0), error))
  {
    return false;
  }
  this->Channels = 4;
  this->ValueScale = 1.0;
  for (int k = 0; k < 4; ++k) // (RawWorker's normalisation, inverted)
  {
    const double width = this->ComponentRanges[k][1] - this->ComponentRanges[k][0];
    this->ChannelScale[k] = type == VTK_UNSIGNED_CHAR ? 255.0
      : type == VTK_SIGNED_CHAR                        ? 127.0
      : type == VTK_SHORT                              ? 32767.0
      : type == VTK_UNSIGNED_SHORT                     ? 65535.0
      : type == VTK_FLOAT                              ? 1.0
                                                       : width;
  }
  std::copy(this->ComponentRanges[3], this->ComponentRanges[3] + 2, this->Range);
  this->ScalarType = data->GetDataType();
  this->MemorySize = count * 4 * static_cast<vtkIdType>(data->GetDataTypeSize());
  return true;
}
