// vtkPVOIIOImageStackReader: the file list adapter.
#include "vtkPVOIIOImageStackReader.h"

#include "vtkObjectFactory.h"
#include "vtkStringArray.h"

vtkStandardNewMacro(vtkPVOIIOImageStackReader);

vtkPVOIIOImageStackReader::vtkPVOIIOImageStackReader() = default;
vtkPVOIIOImageStackReader::~vtkPVOIIOImageStackReader() = default;

void vtkPVOIIOImageStackReader::AddFileName(const char* name)
{
  if (name && *name)
  {
    this->List->InsertNextValue(name);
    // A copy: the base class keeps the array it is given.
    vtkNew<vtkStringArray> names;
    names->DeepCopy(this->List);
    this->SetFileNames(names);
  }
}

void vtkPVOIIOImageStackReader::ClearFileNames()
{
  this->List->Reset();
  this->SetFileNames(nullptr);
}

void vtkPVOIIOImageStackReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileNames listed: " << this->List->GetNumberOfValues() << "\n";
}
