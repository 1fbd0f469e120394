// vtkPreIntegrationVolumeTexture: the upload of one scalar component as a 3D texture in
// its own type, its value scale and scalar range. Knows nothing of the
// vtkVolumeProperty or of how the texture is sampled.
#include "vtkPreIntegrationVolumeTexture.h"

#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkShortArray.h"
#include "vtkUnsignedShortArray.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkTextureObject.h"
#include "vtkPreIntegrationGL.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>
#include <vector>

namespace
{
struct GLFormat
{
  unsigned int Internal;
  unsigned int Type;
  double Scale; // scalar = texel value * Scale
};

bool NativeFormat(int vtkType, GLFormat& f)
{
  switch (vtkType)
  {
    case VTK_UNSIGNED_CHAR:
      f = { GL_R8, GL_UNSIGNED_BYTE, 255.0 };
      return true;
    case VTK_SIGNED_CHAR:
      f = { GL_R8_SNORM, GL_BYTE, 127.0 };
      return true;
    case VTK_CHAR:
      if (std::is_signed<char>::value)
      {
        f = { GL_R8_SNORM, GL_BYTE, 127.0 };
      }
      else
      {
        f = { GL_R8, GL_UNSIGNED_BYTE, 255.0 };
      }
      return true;
    case VTK_UNSIGNED_SHORT:
      f = { GL_R16, GL_UNSIGNED_SHORT, 65535.0 };
      return true;
    case VTK_SHORT:
      f = { GL_R16_SNORM, GL_SHORT, 32767.0 };
      return true;
    case VTK_FLOAT:
      f = { GL_R32F, GL_FLOAT, 1.0 };
      return true;
    default:
      return false;
  }
}

// out[i] = factor * in[first + i], i < n, for 8-bit in (contiguous when possible).
template <typename Out>
void Widen(vtkDataArray* in, int factor, vtkIdType first, vtkIdType n, Out* out)
{
  if (in->HasStandardMemoryLayout() && in->GetDataTypeSize() == 1)
  {
    if (in->GetDataType() == VTK_UNSIGNED_CHAR ||
      (in->GetDataType() == VTK_CHAR && !std::is_signed<char>::value))
    {
      const unsigned char* p = static_cast<const unsigned char*>(in->GetVoidPointer(0)) + first;
      for (vtkIdType i = 0; i < n; ++i)
      {
        out[i] = static_cast<Out>(factor * p[i]);
      }
    }
    else
    {
      const signed char* p = static_cast<const signed char*>(in->GetVoidPointer(0)) + first;
      for (vtkIdType i = 0; i < n; ++i)
      {
        out[i] = static_cast<Out>(factor * p[i]);
      }
    }
    return;
  }
  for (vtkIdType i = 0; i < n; ++i)
  {
    out[i] = static_cast<Out>(factor * in->GetComponent(first + i, 0));
  }
}

// Range of the float values; false when one is NaN or infinite.
bool FiniteRange(const float* v, vtkIdType n, double range[2])
{
  float lo = std::numeric_limits<float>::max();
  float hi = -lo;
  bool finite = true;
  for (vtkIdType i = 0; i < n; ++i)
  {
    const float x = v[i];
    finite = finite && std::isfinite(x);
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
  range[0] = lo;
  range[1] = hi;
  return finite;
}
}

vtkPreIntegrationVolumeTexture::vtkPreIntegrationVolumeTexture() = default;

vtkPreIntegrationVolumeTexture::~vtkPreIntegrationVolumeTexture() = default;

bool vtkPreIntegrationVolumeTexture::Upload(vtkOpenGLRenderWindow* window,
  vtkDataArray* scalars, const int dims[3], bool promote8Bit, std::string& error,
  bool& converted)
{
  converted = false;
  const vtkIdType count = static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2];
  if (scalars->GetNumberOfComponents() != 1 || scalars->GetNumberOfTuples() != count)
  {
    error = "the scalars do not match the texture size";
    return false;
  }

  // The texture needs a plain contiguous array of a type OpenGL can take.
  vtkSmartPointer<vtkDataArray> data = scalars;
  GLFormat format;
  int widen = 0; // 8-bit data widened to 16 bits, by this factor, as it is uploaded
  if (!NativeFormat(scalars->GetDataType(), format))
  {
    vtkNew<vtkFloatArray> f;
    f->DeepCopy(scalars);
    data = f;
    converted = true;
    NativeFormat(VTK_FLOAT, format);
  }
  else if (promote8Bit && format.Type == GL_UNSIGNED_BYTE)
  {
    widen = 257;
    format = { GL_R16, GL_UNSIGNED_SHORT, 255.0 };
  }
  else if (promote8Bit && format.Type == GL_BYTE)
  {
    // 256 c: -128 becomes -32768, which reads as -1 = -127.996 (-127 as R8_SNORM).
    widen = 256;
    format = { GL_R16_SNORM, GL_SHORT, 32767.0 / 256.0 };
  }
  else if (!scalars->HasStandardMemoryLayout())
  {
    data.TakeReference(vtkDataArray::CreateDataArray(scalars->GetDataType()));
    data->DeepCopy(scalars);
  }

  if (data->GetDataType() == VTK_FLOAT)
  {
    if (!FiniteRange(static_cast<const float*>(data->GetVoidPointer(0)), count, this->Range))
    {
      error = "the scalars contain NaN or infinite values (not supported: replace them, "
              "e.g. with vtkImageMathematics or numpy, before rendering)";
      this->ReleaseGraphicsResources(window);
      return false;
    }
  }
  else
  {
    scalars->GetRange(this->Range, 0); // scalar units, before any widening
  }

  // A new input of the texture's size and format (a time step) is written into the
  // texture it has: a new one costs llvmpipe an allocation whose pages the kernel then
  // zeroes, a quarter of a time step's cost (issue 19).
  const bool reuse = this->Texture && this->Texture->GetHandle() &&
    this->Texture->GetContext() == window && this->Texture->GetWidth() == static_cast<unsigned>(dims[0]) &&
    this->Texture->GetHeight() == static_cast<unsigned>(dims[1]) &&
    this->Texture->GetDepth() == static_cast<unsigned>(dims[2]) &&
    this->Texture->GetInternalFormat(VTK_VOID, 1, false) == format.Internal &&
    this->Texture->GetDataType(VTK_VOID) == format.Type;
  if (!reuse)
  {
    this->ReleaseGraphicsResources(window);
    this->Prepare(window, format.Internal, GL_RED, format.Type);
    const int type = widen ? (widen == 257 ? VTK_UNSIGNED_SHORT : VTK_SHORT) : data->GetDataType();
    if (!this->Create(window, dims, 1, type, widen ? nullptr : data->GetVoidPointer(0), error))
    {
      return false;
    }
  }
  if ((reuse || widen) && !this->Write(window, dims, data, widen, format.Type, error))
  {
    return false;
  }
  this->Channels = 1;
  this->ValueScale = format.Scale;
  this->ChannelScale[0] = format.Scale;
  this->ScalarType = converted ? VTK_FLOAT : scalars->GetDataType();
  this->MemorySize = count * (widen ? 2 : data->GetDataTypeSize());
  return true;
}

bool vtkPreIntegrationVolumeTexture::Write(vtkOpenGLRenderWindow* window, const int dims[3],
  vtkDataArray* data, int widen, unsigned int type, std::string& error)
{
  // 8-bit data is widened a few slices at a time, into a buffer that stays in the cache.
  vtkOpenGLState* state = window->GetState();
  GLint alignment = 4;
  glGetIntegerv(GL_UNPACK_ALIGNMENT, &alignment);
  state->vtkglPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  this->Texture->Activate();
  const size_t slice = static_cast<size_t>(dims[0]) * dims[1];
  const int chunk = widen ? std::max(1, static_cast<int>((1 << 20) / std::max<size_t>(slice, 1))) : dims[2];
  std::vector<unsigned short> buffer(widen ? slice * std::min(chunk, dims[2]) : 0);
  for (int z = 0; z < dims[2]; z += chunk)
  {
    const int n = std::min(chunk, dims[2] - z);
    const void* pixels = static_cast<const char*>(data->GetVoidPointer(0)) + z * slice * data->GetDataTypeSize();
    if (widen)
    {
      Widen(data, widen, z * static_cast<vtkIdType>(slice), n * static_cast<vtkIdType>(slice), buffer.data());
      pixels = buffer.data();
    }
    glTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, z, dims[0], dims[1], n, GL_RED, type, pixels);
  }
  this->Texture->Deactivate();
  state->vtkglPixelStorei(GL_UNPACK_ALIGNMENT, alignment);
  if (glGetError() == GL_OUT_OF_MEMORY)
  {
    error = "could not write the 3D texture (out of GPU memory?)";
    this->ReleaseGraphicsResources(window);
    return false;
  }
  return true;
}

void vtkPreIntegrationVolumeTexture::Prepare(
  vtkOpenGLRenderWindow* window, unsigned int internal, unsigned int format, unsigned int type)
{
  if (!this->Texture)
  {
    this->Texture = vtkSmartPointer<vtkTextureObject>::New();
  }
  this->Texture->SetContext(window);
  this->Texture->ResetFormatAndType();
  this->Texture->SetInternalFormat(internal);
  this->Texture->SetFormat(format);
  this->Texture->SetDataType(type);
  this->Texture->SetWrapS(vtkTextureObject::ClampToEdge);
  this->Texture->SetWrapT(vtkTextureObject::ClampToEdge);
  this->Texture->SetWrapR(vtkTextureObject::ClampToEdge);
}

bool vtkPreIntegrationVolumeTexture::Create(vtkOpenGLRenderWindow* window, const int dims[3],
  int channels, int vtkType, void* data, std::string& error)
{
  // Rows of 8/16-bit data need not be 4-byte aligned.
  vtkOpenGLState* state = window->GetState();
  GLint alignment = 4;
  glGetIntegerv(GL_UNPACK_ALIGNMENT, &alignment);
  state->vtkglPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  const bool ok =
    this->Texture->Create3DFromRaw(dims[0], dims[1], dims[2], channels, vtkType, data);
  state->vtkglPixelStorei(GL_UNPACK_ALIGNMENT, alignment);
  if (!ok)
  {
    error = "could not create the 3D texture (out of GPU memory?)";
    this->Texture->ReleaseGraphicsResources(window);
    this->MemorySize = 0;
  }
  return ok;
}

void vtkPreIntegrationVolumeTexture::Drop()
{
  // vtkTextureObject deletes nothing once its (weakly held) window is gone.
  this->Texture = nullptr;
  this->ScalarType = VTK_VOID;
  this->MemorySize = 0;
}

void vtkPreIntegrationVolumeTexture::ReleaseGraphicsResources(vtkWindow* window)
{
  if (this->Texture)
  {
    this->Texture->ReleaseGraphicsResources(window);
  }
  this->ScalarType = VTK_VOID;
  this->MemorySize = 0;
}
