// vtkPreIntegrationComponentTables: one pre-integration table (and its textures) per
// visible independent component, each over its channel's range with its component's
// proxy property. Knows no transfer-function math and nothing of the slices.
#include "vtkPreIntegrationComponentTables.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkPreIntegrationComponents.h"
#include "vtkPreIntegrationFrame.h"
#include "vtkPreIntegrationVolumeTexture.h"
#include "vtkPointData.h"
#include "vtkPreIntegrationTable.h"
#include "vtkTextureObject.h"
#include "vtkVolumeProperty.h"

#include <algorithm>

vtkPreIntegrationComponentTables::vtkPreIntegrationComponentTables() = default;
vtkPreIntegrationComponentTables::~vtkPreIntegrationComponentTables() = default;

//------------------------------------------------------------------------------
bool vtkPreIntegrationComponentTables::Update(vtkOpenGLRenderWindow* window,
  vtkPreIntegrationTable* settings, int n, vtkVolumeProperty* const* properties,
  const double (*ranges)[2], const int* modes, const bool* fronts, double distance,
  int& uploads, std::string& error)
{
  uploads = 0;
  for (int k = 0; k < n && k < MaximumComponents; ++k)
  {
    vtkPreIntegrationTable* table = this->Tables[k];
    vtkImageData* input = this->Inputs[k];
    vtkDataArray* old = input->GetPointData()->GetScalars();
    if (!old || old->GetTuple1(0) != ranges[k][0] || old->GetTuple1(1) != ranges[k][1])
    {
      // The table's input gives it the range (changed only when the range does).
      vtkNew<vtkFloatArray> values;
      values->SetNumberOfTuples(2);
      values->SetTuple1(0, ranges[k][0]);
      values->SetTuple1(1, ranges[k][1]);
      input->SetDimensions(2, 1, 1);
      input->GetPointData()->SetScalars(values);
      input->Modified();
    }
    if (table->GetInputDataObject(0, 0) != input)
    {
      table->SetInputData(input);
    }
    if (table->GetVolumeProperty() != properties[k])
    {
      table->SetVolumeProperty(properties[k]);
    }
    table->SetMethod(settings->GetMethod());
    table->SetTableSize(settings->GetTableSize());
    table->SetTransparencyFloor(settings->GetTransparencyFloor()); // (gradient opacity)
    table->UseInputScalarRangeOn();
    bool uploaded = false;
    this->Last[k] =
      this->Textures[k].Get(window, table, modes[k], distance, uploaded, error, fronts[k]);
    if (!this->Last[k])
    {
      return false;
    }
    uploads += uploaded ? 1 : 0;
  }
  return true;
}

//------------------------------------------------------------------------------
const vtkPreIntegrationTableTextures::Entry* vtkPreIntegrationComponentTables::UpdateFor(
  vtkOpenGLRenderWindow* window, vtkPreIntegrationTable* settings,
  const vtkPreIntegrationInputInfo& info, vtkPreIntegrationComponents& components,
  const vtkPreIntegrationVolumeTexture& volume, int mode, double distance, int& uploads,
  std::string& error)
{
  vtkVolumeProperty* props[MaximumComponents];
  double ranges[MaximumComponents][2];
  int modes[MaximumComponents];
  bool fronts[MaximumComponents];
  const int n = info.IsMixed() ? info.Components : (info.Dependent == 2 ? 2 : 1);
  for (int k = 0; k < n; ++k)
  {
    props[k] = components.GetComponentProperty(k);
    const int channel = info.IsMixed() ? k : (k == 0 ? info.Dependent - 1 : 0);
    std::copy(volume.GetComponentRange(channel), volume.GetComponentRange(channel) + 2,
      ranges[k]);
    modes[k] = info.IsMixed() || k == 0 ? mode : 1; // (LA's colours: post-classification)
    fronts[k] = !info.IsMixed() && k == 0 && mode == 0;
  }
  return this->Update(window, settings, n, props, ranges, modes, fronts, distance, uploads, error)
    ? this->Last[0]
    : nullptr;
}

//------------------------------------------------------------------------------
void vtkPreIntegrationComponentTables::ReleaseGraphicsResources(vtkWindow* window)
{
  for (auto& t : this->Textures)
  {
    t.ReleaseGraphicsResources(window);
  }
  std::fill(this->Last, this->Last + MaximumComponents, nullptr);
}

//------------------------------------------------------------------------------
void vtkPreIntegrationComponentTables::Drop()
{
  for (auto& t : this->Textures)
  {
    t.Drop();
  }
  std::fill(this->Last, this->Last + MaximumComponents, nullptr);
}

//------------------------------------------------------------------------------
vtkIdType vtkPreIntegrationComponentTables::GetMemorySize() const
{
  vtkIdType bytes = 0;
  for (const auto& t : this->Textures)
  {
    bytes += t.GetMemorySize();
  }
  return bytes;
}
