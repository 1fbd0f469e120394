// vtkPreIntegrationVolumeBricks, residency: which bricks are resident, and the uploads
// that stream the others through the resident budget (the plan, the first upload and
// the frames are in vtkPreIntegrationVolumeBricks.cxx).
#include "vtkPreIntegrationVolumeBricks.h"

#include "vtkDataArray.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkTextureObject.h"

#include <algorithm>

namespace
{
vtkIdType TexelCount(const int t[6])
{
  return static_cast<vtkIdType>(t[1] - t[0] + 1) * (t[3] - t[2] + 1) * (t[5] - t[4] + 1);
}

bool Resident(vtkTextureObject* t)
{
  return t && t->GetHandle() != 0;
}
}

//------------------------------------------------------------------------------
vtkIdType vtkPreIntegrationVolumeBricks::TextureBytes(int i) const
{
  return TexelCount(this->Bricks[i].Texels) * this->TexelSize;
}

//------------------------------------------------------------------------------
vtkIdType vtkPreIntegrationVolumeBricks::GradientBytes(int i) const
{
  return TexelCount(this->Bricks[i].Texels) * 6 * this->GradientChannels; // 3 half floats
}

//------------------------------------------------------------------------------
vtkIdType vtkPreIntegrationVolumeBricks::ResidentBytes() const
{
  return this->GetMemorySize() + this->GetGradientMemorySize();
}

//------------------------------------------------------------------------------
bool vtkPreIntegrationVolumeBricks::IsStreaming(bool gradients) const
{
  if (this->ResidentBudget <= 0 || this->Bricks.size() < 2)
  {
    return false;
  }
  vtkIdType all = 0;
  for (size_t i = 0; i < this->Bricks.size(); ++i)
  {
    all += this->TextureBytes(static_cast<int>(i)) +
      (gradients ? this->GradientBytes(static_cast<int>(i)) : 0);
  }
  return all > this->ResidentBudget;
}

//------------------------------------------------------------------------------
void vtkPreIntegrationVolumeBricks::Evict(vtkWindow* window, int keep, vtkIdType need)
{
  if (this->ResidentBudget <= 0)
  {
    return;
  }
  while (this->ResidentBytes() + need > this->ResidentBudget)
  {
    // The most recently drawn goes first: frame after frame the bricks are drawn in
    // (nearly) the same order, so the one drawn last is needed last (least recently
    // drawn first would upload every brick every frame).
    int newest = -1;
    for (int j = 0; j < static_cast<int>(this->Textures.size()); ++j)
    {
      const bool resident = Resident(this->Textures[j]->GetTexture()) ||
        Resident(this->GetGradientTexture(j));
      if (j != keep && resident && (newest < 0 || this->LastUse[j] > this->LastUse[newest]))
      {
        newest = j;
      }
    }
    if (newest < 0)
    {
      return; // only the brick to draw is left: it is drawn over the budget
    }
    this->Textures[newest]->ReleaseGraphicsResources(window);
    for (int k = 0; k < this->GradientChannels; ++k)
    {
      const size_t at = static_cast<size_t>(newest) * this->GradientChannels + k;
      if (at < this->Gradients.size() && this->Gradients[at])
      {
        this->Gradients[at]->ReleaseGraphicsResources(window);
        this->Gradients[at].reset();
      }
    }
  }
}

//------------------------------------------------------------------------------
bool vtkPreIntegrationVolumeBricks::MakeGradient(
  vtkOpenGLRenderWindow* window, int i, vtkDataArray* scalars, std::string& error)
{
  // (GradientKey: the spacing, then per channel its component and range)
  const double* spacing = this->GradientKey.data();
  for (int k = 0; k < this->GradientChannels; ++k)
  {
    std::unique_ptr<vtkPreIntegrationGradientTexture> g(new vtkPreIntegrationGradientTexture);
    const double* range = spacing + 4 + 3 * k;
    if (!g->UpdateBlock(window, scalars, this->Size, this->Bricks[i].Texels, spacing, range,
          error, this->GradientComponents[k]))
    {
      g->ReleaseGraphicsResources(window);
      return false;
    }
    this->Gradients[static_cast<size_t>(i) * this->GradientChannels + k] = std::move(g);
    ++this->GradientUploads;
  }
  this->PeakResident = std::max(this->PeakResident, this->ResidentBytes());
  return true;
}

//------------------------------------------------------------------------------
bool vtkPreIntegrationVolumeBricks::MakeResident(vtkOpenGLRenderWindow* window, int i,
  vtkDataArray* scalars, bool gradients, std::string& error)
{
  this->LastUse[i] = ++this->UseClock;
  gradients =
    gradients && static_cast<size_t>(i) * this->GradientChannels < this->Gradients.size();
  const bool texture = !Resident(this->Textures[i]->GetTexture());
  const bool gradient = gradients && !Resident(this->GetGradientTexture(i));
  const vtkIdType need =
    (texture ? this->TextureBytes(i) : 0) + (gradient ? this->GradientBytes(i) : 0);
  if (need == 0)
  {
    return true;
  }
  this->Evict(window, i, need);
  bool converted = false;
  if (texture && !this->UploadBrick(window, i, scalars, error, converted))
  {
    return false;
  }
  return !gradient || this->MakeGradient(window, i, scalars, error);
}

//------------------------------------------------------------------------------
int vtkPreIntegrationVolumeBricks::TakeUploadCount()
{
  const int n = this->Uploads;
  this->Uploads = 0;
  return n;
}

//------------------------------------------------------------------------------
vtkIdType vtkPreIntegrationVolumeBricks::TakePeakResidentBytes()
{
  const vtkIdType peak = std::max(this->PeakResident, this->ResidentBytes());
  this->PeakResident = 0;
  return peak;
}

//------------------------------------------------------------------------------
void vtkPreIntegrationVolumeBricks::ReleaseGradients(vtkWindow* window)
{
  for (auto& g : this->Gradients)
  {
    if (g)
    {
      g->ReleaseGraphicsResources(window);
    }
  }
  this->Gradients.clear();
  this->GradientArray = nullptr;
}
