/**
 * @class   vtkOIIOImageStackSlices
 * @brief   Reads the pixels of vtkOIIOImageStackReader's slices (private helper).
 *
 * Owns RequestData's reading: for every slice of the update extent it opens the slice
 * (or seeks the subimage), checks its header against the first slice's, reads only the
 * file rows and channels needed, and converts them into the output (row flip, luminance
 * or channel choice). It knows where the slices are from vtkOIIOImageStackInfo, not how
 * they were found, and knows no rendering.
 */
#ifndef vtkOIIOImageStackSlices_h
#define vtkOIIOImageStackSlices_h

#include "vtkOIIOImageStackInternals.h"

class vtkAlgorithm;
class vtkImageData;

class vtkOIIOImageStackSlices
{
public:
  /**
   * Reads the extent ext (within the whole extent) of info's slices into output, already
   * allocated for ext. component and lowerLeft are the reader's Component and
   * FileLowerLeft; reader receives one progress update per slice and is asked whether to
   * abort (then output is emptied and the read counts as done). Returns false with error
   * set when a slice is missing, mismatching or unreadable.
   */
  static bool Read(const vtkOIIOImageStackInfo& info, int component, bool lowerLeft,
    vtkImageData* output, const int ext[6], vtkAlgorithm* reader, vtkOIIOImageStackError& error);
};

#endif
// VTK-HeaderTest-Exclude: vtkOIIOImageStackSlices.h
