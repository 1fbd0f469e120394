// vtkPreIntegrationGradientTexture: VTK 9.1's central-difference gradient of a volume,
// computed on the CPU and uploaded as a half-float 3D texture, redone only when the data
// changes. Knows nothing of the vtkVolumeProperty, the lights or the shaders.
#include "vtkPreIntegrationGradientTexture.h"

#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkTextureObject.h"
#include "vtkPreIntegrationGL.h"

#include <algorithm>
#include <vector>

vtkPreIntegrationGradientTexture::vtkPreIntegrationGradientTexture() = default;

vtkPreIntegrationGradientTexture::~vtkPreIntegrationGradientTexture() = default;

namespace
{
// The gradient of v (dims texels, x fastest) as 3 floats per texel: (F(i + 1) - F(i - 1))
// factor_k, clamped to the edges.
void Differences(const float* v, const vtkIdType n[3], const double factor[3], float* g)
{
  const vtkIdType stride[3] = { 1, n[0], n[0] * n[1] };
  for (vtkIdType z = 0; z < n[2]; ++z)
  {
    for (vtkIdType y = 0; y < n[1]; ++y)
    {
      const vtkIdType row = (z * n[1] + y) * n[0];
      const vtkIdType at[3] = { 0, y, z };
      for (vtkIdType x = 0; x < n[0]; ++x)
      {
        const vtkIdType i = row + x;
        float* out = g + 3 * i;
        for (int k = 0; k < 3; ++k)
        {
          const vtkIdType c = k == 0 ? x : at[k];
          const vtkIdType lo = c > 0 ? i - stride[k] : i;
          const vtkIdType hi = c + 1 < n[k] ? i + stride[k] : i;
          out[k] = static_cast<float>((static_cast<double>(v[hi]) - v[lo]) * factor[k]);
        }
      }
    }
  }
}
}

bool vtkPreIntegrationGradientTexture::Update(vtkOpenGLRenderWindow* window,
  vtkDataArray* scalars, const int dims[3], const double spacing[3], const double range[2],
  std::string& error, int component)
{
  if (this->Texture && this->Texture->GetHandle() && this->Array == scalars &&
    this->Component == component && scalars->GetMTime() <= this->UploadTime.GetMTime() &&
    std::equal(dims, dims + 3, this->Dims) && std::equal(spacing, spacing + 3, this->Spacing) &&
    range[0] == this->Range[0] && range[1] == this->Range[1])
  {
    return true;
  }
  const int whole[6] = { 0, dims[0] - 1, 0, dims[1] - 1, 0, dims[2] - 1 };
  return this->UpdateBlock(window, scalars, dims, whole, spacing, range, error, component);
}

bool vtkPreIntegrationGradientTexture::UpdateBlock(vtkOpenGLRenderWindow* window,
  vtkDataArray* scalars, const int dims[3], const int texels[6], const double spacing[3],
  const double range[2], std::string& error, int component)
{
  const vtkIdType nx = dims[0], ny = dims[1], nz = dims[2];
  if (scalars->GetNumberOfTuples() != nx * ny * nz)
  {
    error = "the scalars do not match the texture size";
    return false;
  }
  // The block and one more texel layer where the volume goes on (so that its texels'
  // differences are the whole volume's), as floats (exact for 8/16-bit and float data).
  vtkIdType lo[3], n[3], out[3], skip[3];
  for (int k = 0; k < 3; ++k)
  {
    lo[k] = std::max(texels[2 * k] - 1, 0);
    n[k] = std::min(texels[2 * k + 1] + 1, dims[k] - 1) - lo[k] + 1;
    out[k] = texels[2 * k + 1] - texels[2 * k] + 1;
    skip[k] = texels[2 * k] - lo[k];
  }
  const bool plainFloat = scalars->GetDataType() == VTK_FLOAT &&
    scalars->HasStandardMemoryLayout() && scalars->GetNumberOfComponents() == 1;
  const bool whole = n[0] == nx && n[1] == ny && n[2] == nz;
  const float* all = plainFloat ? static_cast<const float*>(scalars->GetVoidPointer(0)) : nullptr;
  vtkNew<vtkFloatArray> copy;
  if (whole && !plainFloat)
  {
    copy->SetNumberOfTuples(nx * ny * nz);
    copy->CopyComponent(0, scalars, component);
    all = copy->GetPointer(0);
  }
  std::vector<float> v(whole ? 0 : static_cast<size_t>(n[0] * n[1] * n[2]));
  size_t at = 0;
  for (vtkIdType z = 0; z < n[2] && !whole; ++z)
  {
    for (vtkIdType y = 0; y < n[1]; ++y)
    {
      const vtkIdType from = ((lo[2] + z) * ny + lo[1] + y) * nx + lo[0];
      for (vtkIdType x = 0; x < n[0]; ++x, ++at)
      {
        v[at] =
          all ? all[from + x] : static_cast<float>(scalars->GetComponent(from + x, component));
      }
    }
  }

  const double width = range[1] - range[0];
  this->Scale = width > 0.0 ? 0.25 * width : 1.0;
  const double mean = (spacing[0] + spacing[1] + spacing[2]) / 3.0;
  double factor[3]; // 1/2 h_k a / s_k / Scale, h_k of the whole volume
  for (int k = 0; k < 3; ++k)
  {
    factor[k] = dims[k] > 1 && spacing[k] != 0.0
      ? 0.5 * dims[k] / (dims[k] - 1.0) * mean / spacing[k] / this->Scale
      : 0.0;
  }
  std::vector<float> g(3 * static_cast<size_t>(n[0] * n[1] * n[2]));
  Differences(whole ? all : v.data(), n, factor, g.data());
  if (n[0] != out[0] || n[1] != out[1] || n[2] != out[2])
  {
    std::vector<float> block(3 * static_cast<size_t>(out[0] * out[1] * out[2]));
    float* to = block.data();
    for (vtkIdType z = 0; z < out[2]; ++z)
    {
      for (vtkIdType y = 0; y < out[1]; ++y, to += 3 * out[0])
      {
        const float* row = g.data() + 3 * (((z + skip[2]) * n[1] + y + skip[1]) * n[0] + skip[0]);
        std::copy(row, row + 3 * out[0], to);
      }
    }
    g.swap(block);
  }

  if (!this->Texture)
  {
    this->Texture = vtkSmartPointer<vtkTextureObject>::New();
  }
  this->Texture->SetContext(window);
  this->Texture->ResetFormatAndType();
  this->Texture->SetInternalFormat(GL_RGB16F);
  this->Texture->SetFormat(GL_RGB);
  this->Texture->SetDataType(GL_FLOAT);
  this->Texture->SetWrapS(vtkTextureObject::ClampToEdge);
  this->Texture->SetWrapT(vtkTextureObject::ClampToEdge);
  this->Texture->SetWrapR(vtkTextureObject::ClampToEdge);
  this->Texture->SetMinificationFilter(vtkTextureObject::Linear);
  this->Texture->SetMagnificationFilter(vtkTextureObject::Linear);
  vtkOpenGLState* state = window->GetState();
  GLint alignment = 4;
  glGetIntegerv(GL_UNPACK_ALIGNMENT, &alignment);
  state->vtkglPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  const bool ok = this->Texture->Create3DFromRaw(static_cast<unsigned int>(out[0]),
    static_cast<unsigned int>(out[1]), static_cast<unsigned int>(out[2]), 3, VTK_FLOAT, g.data());
  state->vtkglPixelStorei(GL_UNPACK_ALIGNMENT, alignment);
  if (!ok)
  {
    error = "could not create the gradient texture (out of GPU memory?)";
    this->ReleaseGraphicsResources(window);
    return false;
  }
  this->Array = scalars;
  this->Component = component;
  std::copy(dims, dims + 3, this->Dims);
  std::copy(spacing, spacing + 3, this->Spacing);
  this->Range[0] = range[0];
  this->Range[1] = range[1];
  this->UploadTime.Modified();
  this->MemorySize = 6 * out[0] * out[1] * out[2]; // 3 half floats
  ++this->UploadCount;
  return true;
}

void vtkPreIntegrationGradientTexture::Drop()
{
  this->Texture = nullptr;
  this->Array = nullptr;
  this->MemorySize = 0;
}

void vtkPreIntegrationGradientTexture::ReleaseGraphicsResources(vtkWindow* window)
{
  if (this->Texture)
  {
    this->Texture->ReleaseGraphicsResources(window);
  }
  this->Array = nullptr;
  this->MemorySize = 0;
}
