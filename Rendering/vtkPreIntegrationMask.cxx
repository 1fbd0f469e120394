// vtkPreIntegrationMask: a binary mask as an R8 3D texture (255 where the mask is above 0),
// or a label map as each voxel's layer of the label tables, uploaded when it changes; in
// a volume's bricks, a texture per brick, streamed through a budget. Knows nothing of the
// vtkVolumeProperty nor of the shaders.
#include "vtkPreIntegrationMask.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkPointData.h"
#include "vtkTextureObject.h"
#include "vtkPreIntegrationGL.h"

#include <algorithm>
#include <cmath>

namespace
{
bool Resident(vtkTextureObject* t)
{
  return t && t->GetHandle() != 0;
}

// The size check: the mask must have the volume's texture size.
bool CheckSize(vtkImageData* mask, bool cells, const int size[3], std::string& error)
{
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
  return true;
}
}

vtkPreIntegrationMask::vtkPreIntegrationMask() = default;
vtkPreIntegrationMask::~vtkPreIntegrationMask() = default;

//------------------------------------------------------------------------------
bool vtkPreIntegrationMask::Update(vtkOpenGLRenderWindow* window, vtkImageData* mask, bool cells,
  const int size[3], const std::map<int, int>* layers, const std::vector<Box>& bricks,
  vtkIdType budget, std::string& error, int other)
{
  vtkDataArray* scalars =
    cells ? mask->GetCellData()->GetScalars() : mask->GetPointData()->GetScalars();
  if (!scalars || scalars->GetNumberOfComponents() != 1)
  {
    error = std::string("the mask input has no one-component ") + (cells ? "cell" : "point") +
      " scalars (as the volume's)";
    return false;
  }
  if (!CheckSize(mask, cells, size, error))
  {
    return false;
  }
  const Box whole = { 0, size[0] - 1, 0, size[1] - 1, 0, size[2] - 1 };
  const std::vector<Box> boxes = bricks.empty() ? std::vector<Box>(1, whole) : bricks;
  const vtkIdType streamed = bricks.empty() ? 0 : budget;
  if (this->Uploaded == scalars && this->UploadedMTime == scalars->GetMTime() &&
    this->UploadedLabels == (layers != nullptr) && (!layers || *layers == this->UploadedLayers) &&
    other == this->UploadedOther &&
    boxes == this->Boxes && streamed == this->Budget &&
    (streamed > 0 || Resident(this->Textures[0])))
  {
    return true;
  }
  this->ReleaseGraphicsResources(window);
  const vtkIdType count = static_cast<vtkIdType>(size[0]) * size[1] * size[2];
  this->Texels.assign(static_cast<size_t>(count), 0);
  for (vtkIdType i = 0; i < count; ++i)
  {
    const double v = scalars->GetComponent(i, 0);
    if (!layers)
    {
      this->Texels[i] = v > 0.0 ? 255 : 0; // VTK: skipped where <= 0
      continue;
    }
    const double r = std::floor(v + 0.5);
    const auto it =
      r >= 1.0 && r < 2147483647.0 ? layers->find(static_cast<int>(r)) : layers->end();
    this->Texels[i] = it != layers->end() ? static_cast<unsigned char>(it->second)
      : r >= 1.0                          ? static_cast<unsigned char>(other)
                                          : 0;
  }
  std::copy(size, size + 3, this->Size);
  this->Boxes = boxes;
  this->Budget = streamed;
  this->Textures.assign(boxes.size(), nullptr);
  this->LastUse.assign(boxes.size(), 0);
  // Streaming: uploaded as drawn (MakeResident); otherwise every texture now.
  for (int i = 0; streamed == 0 && i < static_cast<int>(boxes.size()); ++i)
  {
    if (!this->UploadBox(window, i, error))
    {
      this->ReleaseGraphicsResources(window);
      return false;
    }
  }
  if (streamed == 0)
  {
    this->Texels.clear();
    this->Texels.shrink_to_fit();
  }
  this->Uploaded = scalars;
  this->UploadedMTime = scalars->GetMTime();
  this->UploadedLabels = layers != nullptr;
  this->UploadedLayers = layers ? *layers : std::map<int, int>();
  this->UploadedOther = other;
  return true;
}

//------------------------------------------------------------------------------
vtkIdType vtkPreIntegrationMask::BoxBytes(int i) const
{
  const Box& b = this->Boxes[i];
  return static_cast<vtkIdType>(b[1] - b[0] + 1) * (b[3] - b[2] + 1) * (b[5] - b[4] + 1);
}

//------------------------------------------------------------------------------
bool vtkPreIntegrationMask::UploadBox(vtkOpenGLRenderWindow* window, int i, std::string& error)
{
  const Box& b = this->Boxes[i];
  const int nx = b[1] - b[0] + 1, ny = b[3] - b[2] + 1, nz = b[5] - b[4] + 1;
  // The whole volume (one texture) is uploaded from the texels as they are.
  const bool whole = nx == this->Size[0] && ny == this->Size[1] && nz == this->Size[2];
  std::vector<unsigned char> box(whole ? 0 : static_cast<size_t>(this->BoxBytes(i)));
  for (int z = 0; !whole && z < nz; ++z)
  {
    for (int y = 0; y < ny; ++y)
    {
      const size_t from = (static_cast<size_t>(b[4] + z) * this->Size[1] + (b[2] + y)) *
          this->Size[0] + b[0];
      std::copy_n(this->Texels.begin() + from, nx,
        box.begin() + (static_cast<size_t>(z) * ny + y) * nx);
    }
  }
  vtkSmartPointer<vtkTextureObject>& t = this->Textures[i];
  if (!t)
  {
    t = vtkSmartPointer<vtkTextureObject>::New();
  }
  t->SetContext(window);
  t->ResetFormatAndType();
  t->SetInternalFormat(GL_R8);
  t->SetFormat(GL_RED);
  t->SetDataType(GL_UNSIGNED_BYTE);
  t->SetWrapS(vtkTextureObject::ClampToEdge);
  t->SetWrapT(vtkTextureObject::ClampToEdge);
  t->SetWrapR(vtkTextureObject::ClampToEdge);
  t->SetMinificationFilter(vtkTextureObject::Nearest);
  t->SetMagnificationFilter(vtkTextureObject::Nearest);
  vtkOpenGLState* state = window->GetState();
  GLint alignment = 4;
  glGetIntegerv(GL_UNPACK_ALIGNMENT, &alignment);
  state->vtkglPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  const bool ok = t->Create3DFromRaw(
    nx, ny, nz, 1, VTK_UNSIGNED_CHAR, whole ? this->Texels.data() : box.data());
  state->vtkglPixelStorei(GL_UNPACK_ALIGNMENT, alignment);
  if (!ok)
  {
    error = "could not create the mask texture (out of GPU memory?)";
    t->ReleaseGraphicsResources(window);
    return false;
  }
  ++this->Uploads;
  this->LastUse[i] = ++this->UseClock;
  return true;
}

//------------------------------------------------------------------------------
bool vtkPreIntegrationMask::MakeResident(vtkOpenGLRenderWindow* window, int i, std::string& error)
{
  if (i < 0 || i >= static_cast<int>(this->Textures.size()))
  {
    error = "no mask texture for brick " + std::to_string(i);
    return false;
  }
  this->LastUse[i] = ++this->UseClock;
  if (Resident(this->Textures[i]))
  {
    return true;
  }
  // The most recently drawn goes first (as the volume's bricks: drawn in nearly the same
  // order every frame); brick i is uploaded even when it alone exceeds the budget.
  const vtkIdType need = this->BoxBytes(i);
  while (this->GetMemorySize() + need > this->Budget)
  {
    int newest = -1;
    for (int j = 0; j < static_cast<int>(this->Textures.size()); ++j)
    {
      if (j != i && Resident(this->Textures[j]) &&
        (newest < 0 || this->LastUse[j] > this->LastUse[newest]))
      {
        newest = j;
      }
    }
    if (newest < 0)
    {
      break;
    }
    this->Textures[newest]->ReleaseGraphicsResources(window);
  }
  return this->UploadBox(window, i, error);
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkPreIntegrationMask::GetTexture(int i) const
{
  return i >= 0 && i < static_cast<int>(this->Textures.size()) && Resident(this->Textures[i])
    ? this->Textures[i].Get()
    : nullptr;
}

//------------------------------------------------------------------------------
vtkIdType vtkPreIntegrationMask::GetMemorySize() const
{
  vtkIdType sum = 0;
  for (size_t i = 0; i < this->Textures.size(); ++i)
  {
    sum += Resident(this->Textures[i]) ? this->BoxBytes(static_cast<int>(i)) : 0;
  }
  return sum;
}

//------------------------------------------------------------------------------
int vtkPreIntegrationMask::TakeUploadCount()
{
  const int n = this->Uploads;
  this->Uploads = 0;
  return n;
}

//------------------------------------------------------------------------------
void vtkPreIntegrationMask::Forget()
{
  this->Uploaded = nullptr;
  this->Boxes.clear();
  this->Texels.clear();
  this->Texels.shrink_to_fit();
  this->Budget = 0;
}

//------------------------------------------------------------------------------
void vtkPreIntegrationMask::ReleaseGraphicsResources(vtkWindow* window)
{
  for (auto& t : this->Textures)
  {
    if (t)
    {
      t->ReleaseGraphicsResources(window);
    }
  }
  this->Textures.clear();
  this->Forget();
}

//------------------------------------------------------------------------------
void vtkPreIntegrationMask::Drop()
{
  this->Textures.clear();
  this->Forget();
}
