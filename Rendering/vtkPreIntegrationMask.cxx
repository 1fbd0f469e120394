// vtkPreIntegrationMask: a binary mask as an R8 3D texture (255 where the mask is above 0),
// or a label map as each voxel's layer of the label tables, uploaded when it changes. Knows nothing of the vtkVolumeProperty nor of the shaders.
#include "vtkPreIntegrationMask.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkPointData.h"
#include "vtkTextureObject.h"
#include "vtkPreIntegrationGL.h"

#include <cmath>
#include <vector>

vtkPreIntegrationMask::vtkPreIntegrationMask() = default;
vtkPreIntegrationMask::~vtkPreIntegrationMask() = default;

bool vtkPreIntegrationMask::Update(vtkOpenGLRenderWindow* window, vtkImageData* mask, bool cells,
  const int size[3], const std::map<int, int>* layers, std::string& error)
{
  vtkDataArray* scalars =
    cells ? mask->GetCellData()->GetScalars() : mask->GetPointData()->GetScalars();
  if (!scalars || scalars->GetNumberOfComponents() != 1)
  {
    error = std::string("the mask input has no one-component ") + (cells ? "cell" : "point") +
      " scalars (as the volume's)";
    return false;
  }
  int dims[3];
  mask->GetDimensions(dims);
  for (int k = 0; k < 3; ++k)
  {
    const int n = cells ? std::max(dims[k] - 1, 1) : dims[k];
    if (n != size[k])
    {
      error = "the mask's size (" + std::to_string(cells ? dims[0] - 1 : dims[0]) + " x " +
        std::to_string(cells ? dims[1] - 1 : dims[1]) + " x " +
        std::to_string(cells ? dims[2] - 1 : dims[2]) + ") is not the volume's (" +
        std::to_string(size[0]) + " x " + std::to_string(size[1]) + " x " +
        std::to_string(size[2]) + ")";
      return false;
    }
  }
  if (this->Texture && this->Texture->GetHandle() && this->Uploaded == scalars &&
    this->UploadedMTime == scalars->GetMTime() && this->UploadedLabels == (layers != nullptr) &&
    (!layers || *layers == this->UploadedLayers))
  {
    return true;
  }
  const vtkIdType count = static_cast<vtkIdType>(size[0]) * size[1] * size[2];
  std::vector<unsigned char> texels(static_cast<size_t>(count));
  if (!layers)
  {
    for (vtkIdType i = 0; i < count; ++i)
    {
      texels[i] = scalars->GetComponent(i, 0) > 0.0 ? 255 : 0; // VTK: skipped where <= 0
    }
  }
  else
  {
    for (vtkIdType i = 0; i < count; ++i)
    {
      const double v = std::floor(scalars->GetComponent(i, 0) + 0.5);
      const auto it = v >= 1.0 && v < 2147483647.0 ? layers->find(static_cast<int>(v))
                                                   : layers->end();
      texels[i] = it != layers->end() ? static_cast<unsigned char>(it->second) : 0;
    }
  }
  if (!this->Texture)
  {
    this->Texture = vtkSmartPointer<vtkTextureObject>::New();
  }
  this->Texture->SetContext(window);
  this->Texture->ResetFormatAndType();
  this->Texture->SetInternalFormat(GL_R8);
  this->Texture->SetFormat(GL_RED);
  this->Texture->SetDataType(GL_UNSIGNED_BYTE);
  this->Texture->SetWrapS(vtkTextureObject::ClampToEdge);
  this->Texture->SetWrapT(vtkTextureObject::ClampToEdge);
  this->Texture->SetWrapR(vtkTextureObject::ClampToEdge);
  this->Texture->SetMinificationFilter(vtkTextureObject::Nearest);
  this->Texture->SetMagnificationFilter(vtkTextureObject::Nearest);
  vtkOpenGLState* state = window->GetState();
  GLint alignment = 4;
  glGetIntegerv(GL_UNPACK_ALIGNMENT, &alignment);
  state->vtkglPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  const bool ok = this->Texture->Create3DFromRaw(
    size[0], size[1], size[2], 1, VTK_UNSIGNED_CHAR, texels.data());
  state->vtkglPixelStorei(GL_UNPACK_ALIGNMENT, alignment);
  if (!ok)
  {
    error = "could not create the mask texture (out of GPU memory?)";
    this->ReleaseGraphicsResources(window);
    return false;
  }
  this->Uploaded = scalars;
  this->UploadedMTime = scalars->GetMTime();
  this->UploadedLabels = layers != nullptr;
  this->UploadedLayers = layers ? *layers : std::map<int, int>();
  this->MemorySize = count;
  return true;
}

void vtkPreIntegrationMask::ReleaseGraphicsResources(vtkWindow* window)
{
  if (this->Texture)
  {
    this->Texture->ReleaseGraphicsResources(window);
  }
  this->Uploaded = nullptr;
  this->MemorySize = 0;
}

void vtkPreIntegrationMask::Drop()
{
  this->Texture = nullptr;
  this->Uploaded = nullptr;
  this->MemorySize = 0;
}
