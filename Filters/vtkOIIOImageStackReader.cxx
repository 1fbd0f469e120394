// vtkOIIOImageStackReader: the algorithm's settings, its two pipeline passes and its error
// reports. The jobs themselves live in private helpers: vtkOIIOImageStackFiles (finding the
// files), vtkOIIOImageStackProbe (their headers) and vtkOIIOImageStackSlices (the pixels);
// they report failures back here, where the error code and message are set. The reader
// knows no rendering.
#include "vtkOIIOImageStackReader.h"

#include "vtkDataArray.h"
#include "vtkErrorCode.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"

#include "vtkOIIOImageStackFiles.h"
#include "vtkOIIOImageStackInternals.h"
#include "vtkOIIOImageStackProbe.h"
#include "vtkOIIOImageStackSlices.h"

#include <algorithm>
#include <string>

// -----------------------------------------------------------------------------------------
// What the last RequestInformation found (the helpers fill and read it).
struct vtkOIIOImageStackReader::vtkInternals : public vtkOIIOImageStackInfo
{
};

vtkStandardNewMacro(vtkOIIOImageStackReader);

//------------------------------------------------------------------------------
vtkOIIOImageStackReader::vtkOIIOImageStackReader()
  : Internals(new vtkInternals)
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
vtkOIIOImageStackReader::~vtkOIIOImageStackReader()
{
  this->SetFileName(nullptr);
  this->SetFilePattern(nullptr);
  this->SetFileNames(nullptr);
}

//------------------------------------------------------------------------------
void vtkOIIOImageStackReader::SetFileNames(vtkStringArray* names)
{
  if (names == this->FileNames)
  {
    return;
  }
  if (this->FileNames)
  {
    this->FileNames->UnRegister(this);
  }
  this->FileNames = names;
  if (this->FileNames)
  {
    this->FileNames->Register(this);
  }
  this->Modified();
}

//------------------------------------------------------------------------------
vtkMTimeType vtkOIIOImageStackReader::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  if (this->FileNames)
  {
    t = std::max(t, this->FileNames->GetMTime());
  }
  return t;
}

//------------------------------------------------------------------------------
int vtkOIIOImageStackReader::GetInputMode() const
{
  return this->Internals->Mode;
}

const char* vtkOIIOImageStackReader::GetInputModeAsString() const
{
  switch (this->Internals->Mode)
  {
    case FileNamesInput:
      return "FileNames";
    case FilePatternInput:
      return "FilePattern";
    case DirectoryInput:
      return "Directory";
    case MultiImageFileInput:
      return "MultiImageFile";
    default:
      return "None";
  }
}

int vtkOIIOImageStackReader::GetNumberOfSlices() const
{
  return this->Internals->Valid ? this->Internals->NumberOfSlices : 0;
}

int vtkOIIOImageStackReader::GetNumberOfFileChannels() const
{
  return this->Internals->Valid ? this->Internals->Channels : 0;
}

const char* vtkOIIOImageStackReader::GetFileFormatName() const
{
  return this->Internals->FormatName.c_str();
}

bool vtkOIIOImageStackReader::GetSpacingFromFile() const
{
  return this->Internals->Valid && this->Internals->SpacingFromFile;
}

std::string vtkOIIOImageStackReader::GetSliceName(int k) const
{
  return this->Internals->Valid ? this->Internals->SliceName(k) : std::string();
}

//------------------------------------------------------------------------------
int vtkOIIOImageStackReader::NaturalCompare(const char* a, const char* b)
{
  return vtkOIIOImageStackFiles::NaturalCompare(a, b);
}

//------------------------------------------------------------------------------
// Resolves the input into Internals->Files / Mode / NumberOfSlices (no pixels read).
bool vtkOIIOImageStackReader::BuildSliceList()
{
  std::string warning;
  vtkOIIOImageStackError error;
  const bool found = vtkOIIOImageStackFiles::Find(this->FileNames, this->FilePattern,
    this->FileRange, this->FileName, *this->Internals, warning, error);
  if (!warning.empty())
  {
    vtkWarningMacro(<< warning);
  }
  if (!found)
  {
    this->SetErrorCode(error.Code);
    vtkErrorMacro(<< error.Message);
  }
  return found;
}

//------------------------------------------------------------------------------
// Reads the first slice's header (for a multi-image file: every subimage's header).
bool vtkOIIOImageStackReader::ReadFirstHeader()
{
  vtkOIIOImageStackError error;
  if (!vtkOIIOImageStackProbe::ReadFirstHeader(*this->Internals, this->Component,
        this->UseFileSpacing != 0, this->DataSpacing, error))
  {
    this->SetErrorCode(error.Code);
    vtkErrorMacro(<< error.Message);
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
int vtkOIIOImageStackReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkInternals& internals = *this->Internals;
  internals.Reset();
  this->SetErrorCode(vtkErrorCode::NoError);
  if (!this->BuildSliceList() || !this->ReadFirstHeader())
  {
    // Reported by the error message and GetErrorCode(); the output is an empty image with
    // an empty whole extent, which downstream filters handle, so the request succeeds
    // (returning 0 would only add the executive's dump of the request).
    const int mode = internals.Mode;
    internals.Reset();
    internals.Mode = mode;
    const int empty[6] = { 0, -1, 0, -1, 0, -1 };
    outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), empty, 6);
    outInfo->Set(vtkDataObject::SPACING(), this->DataSpacing, 3);
    outInfo->Set(vtkDataObject::ORIGIN(), this->DataOrigin, 3);
    // Downstream filters ask for a scalar type even of an empty image.
    vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_UNSIGNED_CHAR, 1);
    if (vtkImageData* output = vtkImageData::GetData(outInfo))
    {
      output->Initialize();
    }
    return 1;
  }
  internals.Valid = true;

  const int whole[6] = { 0, internals.Width - 1, 0, internals.Height - 1, 0,
    internals.NumberOfSlices - 1 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole, 6);
  outInfo->Set(vtkDataObject::SPACING(), internals.Spacing, 3);
  outInfo->Set(vtkDataObject::ORIGIN(), this->DataOrigin, 3);
  const int comps = this->Component == AllChannels ? internals.Channels : 1;
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, internals.VTKType, comps);
  outInfo->Set(CAN_PRODUCE_SUB_EXTENT(), 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkOIIOImageStackReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkImageData* output = vtkImageData::GetData(outInfo);
  if (!output)
  {
    vtkErrorMacro("No output image data object");
    return 0;
  }
  if (!this->Internals->Valid)
  {
    output->Initialize(); // RequestInformation failed and said why
    return 1;
  }
  this->SetErrorCode(vtkErrorCode::NoError);

  int ext[6];
  outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), ext);
  const int whole[6] = { 0, this->Internals->Width - 1, 0, this->Internals->Height - 1, 0,
    this->Internals->NumberOfSlices - 1 };
  for (int i = 0; i < 3; ++i)
  {
    ext[2 * i] = std::max(ext[2 * i], whole[2 * i]);
    ext[2 * i + 1] = std::min(ext[2 * i + 1], whole[2 * i + 1]);
  }
  this->AllocateOutputData(output, outInfo, ext);
  output->SetSpacing(this->Internals->Spacing);
  output->SetOrigin(this->DataOrigin);
  if (vtkDataArray* scalars = output->GetPointData()->GetScalars())
  {
    scalars->SetName("ImageFile");
  }
  if (ext[0] > ext[1] || ext[2] > ext[3] || ext[4] > ext[5])
  {
    return 1; // an empty request
  }
  if (!this->ReadSlices(output, ext))
  {
    // The whole extent promised data that is not there: fail the request so that
    // downstream filters do not run on it (the executive reports the failed request too).
    output->Initialize();
    return 0;
  }
  return 1;
}

bool vtkOIIOImageStackReader::ReadSlices(vtkImageData* output, const int ext[6])
{
  vtkOIIOImageStackError error;
  if (!vtkOIIOImageStackSlices::Read(*this->Internals, this->Component,
        this->FileLowerLeft != 0, output, ext, this, error))
  {
    this->SetErrorCode(error.Code);
    vtkErrorMacro(<< error.Message);
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkOIIOImageStackReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "FileNames: ";
  if (this->FileNames)
  {
    os << this->FileNames->GetNumberOfValues() << " file(s)\n";
  }
  else
  {
    os << "(none)\n";
  }
  os << indent << "FilePattern: " << (this->FilePattern ? this->FilePattern : "(none)") << "\n";
  os << indent << "FileRange: " << this->FileRange[0] << " " << this->FileRange[1] << "\n";
  os << indent << "Component: " << this->Component
     << (this->Component == Luminance ? " (luminance)"
                                      : (this->Component == AllChannels ? " (all channels)" : ""))
     << "\n";
  os << indent << "FileLowerLeft: " << this->FileLowerLeft << "\n";
  os << indent << "DataSpacing: " << this->DataSpacing[0] << " " << this->DataSpacing[1] << " "
     << this->DataSpacing[2] << "\n";
  os << indent << "DataOrigin: " << this->DataOrigin[0] << " " << this->DataOrigin[1] << " "
     << this->DataOrigin[2] << "\n";
  os << indent << "UseFileSpacing: " << this->UseFileSpacing << "\n";
  os << indent << "InputMode: " << this->GetInputModeAsString() << "\n";
  os << indent << "NumberOfSlices: " << this->GetNumberOfSlices() << "\n";
  os << indent << "NumberOfFileChannels: " << this->GetNumberOfFileChannels() << "\n";
  os << indent << "FileFormatName: " << this->GetFileFormatName() << "\n";
}
