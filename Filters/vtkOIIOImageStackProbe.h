/**
 * @class   vtkOIIOImageStackProbe
 * @brief   Reads and checks the image headers of vtkOIIOImageStackReader (private helper).
 *
 * Owns the OpenImageIO side of the metadata: opening a file's header, the first slice's
 * size, channels and pixel type, the OIIO <-> VTK pixel type mapping, the subimage count
 * of a multi-image file, the x/y spacing from the file's resolution, and the check that a
 * later slice matches the first. It reads no pixels and knows no rendering.
 */
#ifndef vtkOIIOImageStackProbe_h
#define vtkOIIOImageStackProbe_h

#include "vtkOIIOImageStackInternals.h"

#include <OpenImageIO/imageio.h>

#include <memory>
#include <string>

class vtkOIIOImageStackProbe
{
public:
  /**
   * Reads the header of info's first slice (for a multi-image file every subimage's,
   * counting them into NumberOfSlices) into info. component is the reader's Component;
   * spacing is DataSpacing, replaced in x and y by the file's resolution when
   * useFileSpacing. Returns false with error set when the header is unusable.
   */
  static bool ReadFirstHeader(vtkOIIOImageStackInfo& info, int component, bool useFileSpacing,
    const double spacing[3], vtkOIIOImageStackError& error);

  /// Empty when a slice's header matches info's first slice, else the reason.
  static std::string Mismatch(const vtkOIIOImageStackInfo& info, const OIIO::ImageSpec& spec);

  /**
   * Opens a file's header, or returns nullptr with why and the vtkErrorCode. Stored
   * (unassociated) alpha stays as stored.
   */
  static std::unique_ptr<OIIO::ImageInput> Open(
    const std::string& file, std::string& why, unsigned long& code);

  /// The VTK scalar type of an OIIO pixel type (half: float), VTK_VOID when there is none.
  static int VTKTypeOf(OIIO::TypeDesc t);

  /// The OIIO pixel type that reads into VTK scalar type vtkType.
  static OIIO::TypeDesc TypeDescOf(int vtkType);

private:
  static void ReadSpacing(vtkOIIOImageStackInfo& info, const OIIO::ImageSpec& spec,
    bool useFileSpacing, const double spacing[3]);
};

#endif
// VTK-HeaderTest-Exclude: vtkOIIOImageStackProbe.h
