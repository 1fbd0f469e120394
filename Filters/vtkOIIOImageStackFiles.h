/**
 * @class   vtkOIIOImageStackFiles
 * @brief   Finds the slice files of vtkOIIOImageStackReader (private helper).
 *
 * Owns the first step of RequestInformation: the explicit list, the printf-style pattern
 * over a range, or a directory listed in natural order (a single file is a multi-image
 * file). It sets vtkOIIOImageStackInfo::Mode and Files, and NumberOfSlices except for a
 * multi-image file, whose subimages vtkOIIOImageStackProbe counts. It asks OpenImageIO
 * only for the extensions it reads: it knows no header, no pixel and no rendering.
 */
#ifndef vtkOIIOImageStackFiles_h
#define vtkOIIOImageStackFiles_h

#include "vtkOIIOImageStackInternals.h"

#include <string>

class vtkStringArray;

class vtkOIIOImageStackFiles
{
public:
  /**
   * Fills info from the first input that is set, by precedence: names (an array or
   * nullptr), pattern with range, name. Returns false with error set when the input
   * yields no slice list (Mode may already be set then). warning receives what was
   * ignored, or stays empty.
   */
  static bool Find(vtkStringArray* names, const char* pattern, const int range[2],
    const char* name, vtkOIIOImageStackInfo& info, std::string& warning,
    vtkOIIOImageStackError& error);

  /// See vtkOIIOImageStackReader::NaturalCompare.
  static int NaturalCompare(const char* a, const char* b);

private:
  static bool FromNames(vtkStringArray* names, vtkOIIOImageStackInfo& info,
    vtkOIIOImageStackError& error);
  static bool FromPattern(const char* pattern, const int range[2], vtkOIIOImageStackInfo& info,
    vtkOIIOImageStackError& error);
  static bool FromName(const char* name, vtkOIIOImageStackInfo& info,
    vtkOIIOImageStackError& error);
  static bool FromDirectory(const char* name, vtkOIIOImageStackInfo& info,
    vtkOIIOImageStackError& error);
};

#endif
// VTK-HeaderTest-Exclude: vtkOIIOImageStackFiles.h
