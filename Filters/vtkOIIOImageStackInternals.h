// What the jobs of vtkOIIOImageStackReader share: what RequestInformation found (the slice
// list and the first slice's header) and how a job reports a failure. Private (not
// wrapped, not installed): OpenImageIO types may appear here, never in the public
// vtkOIIOImageStackReader.h. The reader knows no rendering.
//
// The jobs: vtkOIIOImageStackFiles finds the files, vtkOIIOImageStackProbe reads and
// checks their headers, vtkOIIOImageStackSlices reads the pixels. None of them reports
// anything itself: the reader turns a vtkOIIOImageStackError into its error code and
// vtkErrorMacro message, so every message still names vtkOIIOImageStackReader.
#ifndef vtkOIIOImageStackInternals_h
#define vtkOIIOImageStackInternals_h

#include "vtkErrorCode.h"
#include "vtkOIIOImageStackReader.h" // for the InputModes
#include "vtkType.h"

#include <OpenImageIO/typedesc.h>

#include <algorithm>
#include <cctype>
#include <sstream>
#include <string>
#include <vector>

/// A job's failure: the vtkErrorCode and the message the reader reports with it.
struct vtkOIIOImageStackError
{
  unsigned long Code = vtkErrorCode::NoError;
  std::string Message;

  /// Records the failure, the message streamed from parts; returns false (for the job to
  /// return it).
  template <typename... Parts>
  bool Fail(unsigned long code, const Parts&... parts)
  {
    std::ostringstream message;
    (message << ... << parts);
    this->Code = code;
    this->Message = message.str();
    return false;
  }
};

/// What the last RequestInformation found. Every slice must match the first one's header.
struct vtkOIIOImageStackInfo
{
  int Mode = vtkOIIOImageStackReader::NoInput;
  std::vector<std::string> Files; // one per slice, or the one multi-image file
  int NumberOfSlices = 0;
  // The first slice's header: every slice must match it.
  int Width = 0;
  int Height = 0;
  int Channels = 0;
  OIIO::TypeDesc::BASETYPE BaseType = OIIO::TypeDesc::UNKNOWN;
  int VTKType = VTK_VOID;
  std::string FormatName;
  bool SpacingFromFile = false;
  double Spacing[3] = { 1, 1, 1 };
  bool Valid = false;

  void Reset() { *this = vtkOIIOImageStackInfo(); }

  /// The file of slice k, or "file[subimage k]" for a multi-image file; empty out of range.
  std::string SliceName(int k) const
  {
    if (k < 0 || k >= this->NumberOfSlices)
    {
      return std::string();
    }
    if (this->Mode == vtkOIIOImageStackReader::MultiImageFileInput)
    {
      return this->Files[0] + "[subimage " + std::to_string(k) + "]";
    }
    return this->Files[k];
  }
};

/// s in lower case, for file extensions and metadata values.
inline std::string vtkOIIOImageStackLower(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

#endif
// VTK-HeaderTest-Exclude: vtkOIIOImageStackInternals.h
