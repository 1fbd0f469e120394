#include "vtkPreIntegrationTableTextures.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPointData.h"
#include "vtkPreIntegrationTable.h"
#include "vtkTextureObject.h"
#include "vtkVolumeProperty.h"
#include "vtk_glew.h"

#include <algorithm>

bool vtkPreIntegrationTableTextures::Key::operator==(const Key& o) const
{
  return this->Property == o.Property && this->PropertyMTime == o.PropertyMTime &&
    this->InputMTime == o.InputMTime && this->Method == o.Method &&
    this->TableSize == o.TableSize && this->UseInputRange == o.UseInputRange &&
    this->Range[0] == o.Range[0] && this->Range[1] == o.Range[1];
}

vtkPreIntegrationTableTextures::vtkPreIntegrationTableTextures() = default;

vtkPreIntegrationTableTextures::~vtkPreIntegrationTableTextures() = default;

const vtkPreIntegrationTableTextures::Entry* vtkPreIntegrationTableTextures::Get(
  vtkOpenGLRenderWindow* window, vtkPreIntegrationTable* table, int mode, double distance,
  bool& uploaded, std::string& error)
{
  uploaded = false;
  Key key;
  key.Property = table->GetVolumeProperty();
  key.PropertyMTime = key.Property ? key.Property->GetMTime() : 0;
  vtkImageData* input = vtkImageData::SafeDownCast(table->GetInputDataObject(0, 0));
  key.InputMTime = input ? input->GetMTime() : 0;
  key.Method = table->GetMethod();
  key.TableSize = table->GetTableSize();
  key.UseInputRange = table->GetUseInputScalarRange();
  table->GetScalarRange(key.Range);
  if (!(key == this->CurrentKey))
  {
    this->ReleaseGraphicsResources(window);
    this->CurrentKey = key;
  }
  for (const Entry& e : this->Entries)
  {
    if (e.Mode == mode && e.Distance == distance && e.Texture->GetHandle())
    {
      return &e;
    }
  }

  table->SetSampleDistance(distance);
  table->Update();
  vtkImageData* out = table->GetOutput();
  vtkFloatArray* values =
    out ? vtkFloatArray::SafeDownCast(out->GetPointData()->GetScalars()) : nullptr;
  int dims[3] = { 0, 0, 0 };
  if (out)
  {
    out->GetDimensions(dims);
  }
  if (!values || values->GetNumberOfComponents() != 4 || dims[0] < 2 || dims[0] != dims[1])
  {
    error = "the pre-integration table could not be computed";
    return nullptr;
  }
  const int n = dims[0];
  Entry e;
  e.Mode = mode;
  e.Distance = distance;
  e.Size = n;
  e.Range[0] = out->GetOrigin()[0];
  e.Range[1] = out->GetOrigin()[0] + out->GetSpacing()[0] * (n - 1);
  e.Texture = vtkSmartPointer<vtkTextureObject>::New();
  e.Texture->SetContext(window);
  e.Texture->SetWrapS(vtkTextureObject::ClampToEdge);
  e.Texture->SetWrapT(vtkTextureObject::ClampToEdge);
  e.Texture->SetMinificationFilter(vtkTextureObject::Linear);
  e.Texture->SetMagnificationFilter(vtkTextureObject::Linear);
  e.Texture->SetInternalFormat(GL_RGBA32F);
  e.Texture->SetFormat(GL_RGBA);
  e.Texture->SetDataType(GL_FLOAT);
  bool ok;
  if (mode == 0)
  {
    ok = e.Texture->Create2DFromRaw(n, n, 4, VTK_FLOAT, values->GetPointer(0));
  }
  else
  {
    std::vector<float> diagonal(4 * static_cast<size_t>(n));
    for (int i = 0; i < n; ++i)
    {
      const float* v = values->GetPointer(4 * (static_cast<vtkIdType>(i) * n + i));
      std::copy(v, v + 4, diagonal.data() + 4 * i);
    }
    ok = e.Texture->Create2DFromRaw(n, 1, 4, VTK_FLOAT, diagonal.data());
  }
  if (!ok)
  {
    error = "could not create the table texture";
    e.Texture->ReleaseGraphicsResources(window);
    return nullptr;
  }
  uploaded = true;
  if (this->Entries.size() >= 8) // a spacing sweep must not pile textures up
  {
    this->Entries.front().Texture->ReleaseGraphicsResources(window);
    this->Entries.erase(this->Entries.begin());
  }
  this->Entries.push_back(e);
  return &this->Entries.back();
}

void vtkPreIntegrationTableTextures::ReleaseGraphicsResources(vtkWindow* window)
{
  for (Entry& e : this->Entries)
  {
    e.Texture->ReleaseGraphicsResources(window);
  }
  this->Entries.clear();
  this->CurrentKey = Key();
}
