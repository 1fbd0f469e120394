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
#include "vtk_glew.h"

#include <algorithm>
#include <vector>

vtkPreIntegrationGradientTexture::vtkPreIntegrationGradientTexture() = default;

vtkPreIntegrationGradientTexture::~vtkPreIntegrationGradientTexture() = default;

bool vtkPreIntegrationGradientTexture::Update(vtkOpenGLRenderWindow* window,
  vtkDataArray* scalars, const int dims[3], const double spacing[3], const double range[2],
  std::string& error)
{
  if (this->Texture && this->Texture->GetHandle() && this->Array == scalars &&
    scalars->GetMTime() <= this->UploadTime.GetMTime() &&
    std::equal(dims, dims + 3, this->Dims) && std::equal(spacing, spacing + 3, this->Spacing) &&
    range[0] == this->Range[0] && range[1] == this->Range[1])
  {
    return true;
  }
  const vtkIdType nx = dims[0], ny = dims[1], nz = dims[2];
  const vtkIdType count = nx * ny * nz;
  if (scalars->GetNumberOfTuples() != count)
  {
    error = "the scalars do not match the texture size";
    return false;
  }
  // The values as floats (exact for 8/16-bit and float data).
  vtkSmartPointer<vtkDataArray> values = scalars;
  if (scalars->GetDataType() != VTK_FLOAT || !scalars->HasStandardMemoryLayout() ||
    scalars->GetNumberOfComponents() != 1)
  {
    vtkNew<vtkFloatArray> f;
    f->SetNumberOfTuples(count);
    f->CopyComponent(0, scalars, 0);
    values = f;
  }
  const float* v = static_cast<const float*>(values->GetVoidPointer(0));

  const double width = range[1] - range[0];
  this->Scale = width > 0.0 ? 0.25 * width : 1.0;
  const double mean = (spacing[0] + spacing[1] + spacing[2]) / 3.0;
  const vtkIdType n[3] = { nx, ny, nz };
  const vtkIdType stride[3] = { 1, nx, nx * ny };
  double factor[3]; // 1/2 h_k a / s_k / Scale
  for (int k = 0; k < 3; ++k)
  {
    factor[k] = n[k] > 1 && spacing[k] != 0.0
      ? 0.5 * n[k] / (n[k] - 1.0) * mean / spacing[k] / this->Scale
      : 0.0;
  }
  std::vector<float> g(3 * static_cast<size_t>(count));
  for (vtkIdType z = 0; z < nz; ++z)
  {
    for (vtkIdType y = 0; y < ny; ++y)
    {
      const vtkIdType row = (z * ny + y) * nx;
      const vtkIdType at[3] = { 0, y, z };
      for (vtkIdType x = 0; x < nx; ++x)
      {
        const vtkIdType i = row + x;
        float* out = g.data() + 3 * i;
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
  const bool ok = this->Texture->Create3DFromRaw(
    dims[0], dims[1], dims[2], 3, VTK_FLOAT, g.data());
  state->vtkglPixelStorei(GL_UNPACK_ALIGNMENT, alignment);
  if (!ok)
  {
    error = "could not create the gradient texture (out of GPU memory?)";
    this->ReleaseGraphicsResources(window);
    return false;
  }
  this->Array = scalars;
  std::copy(dims, dims + 3, this->Dims);
  std::copy(spacing, spacing + 3, this->Spacing);
  this->Range[0] = range[0];
  this->Range[1] = range[1];
  this->UploadTime.Modified();
  this->MemorySize = 6 * count; // 3 half floats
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
