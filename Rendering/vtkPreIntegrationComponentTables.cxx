// vtkPreIntegrationComponentTables: one pre-integration table (and its textures) per
// visible independent component, each over its channel's range with its component's
// proxy property. Knows no transfer-function math and nothing of the slices.
#include "vtkPreIntegrationComponentTables.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkPreIntegrationTable.h"
#include "vtkTextureObject.h"
#include "vtkVolumeProperty.h"

vtkPreIntegrationComponentTables::vtkPreIntegrationComponentTables() = default;
vtkPreIntegrationComponentTables::~vtkPreIntegrationComponentTables() = default;

//------------------------------------------------------------------------------
bool vtkPreIntegrationComponentTables::Update(vtkOpenGLRenderWindow* window,
  vtkPreIntegrationTable* settings, int n, vtkVolumeProperty* const* properties,
  const double (*ranges)[2], int mode, double distance, int& uploads, std::string& error)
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
    table->UseInputScalarRangeOn();
    bool uploaded = false;
    this->Last[k] = this->Textures[k].Get(window, table, mode, distance, uploaded, error);
    if (!this->Last[k])
    {
      return false;
    }
    uploads += uploaded ? 1 : 0;
  }
  return true;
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
