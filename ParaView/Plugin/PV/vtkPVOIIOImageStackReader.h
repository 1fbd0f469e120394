// The image-stack reader for ParaView's server manager: vtkOIIOImageStackReader with the
// file list as AddFileName/ClearFileNames (what a repeatable string property calls).
// Owns nothing but that adapter; the reading is vtkOIIOImageStackReader's.
/**
 * @class   vtkPVOIIOImageStackReader
 * @brief   vtkOIIOImageStackReader with a file list ParaView's proxies can set.
 */
#ifndef vtkPVOIIOImageStackReader_h
#define vtkPVOIIOImageStackReader_h

#include "vtkNew.h"                    // For vtkNew
#include "vtkOIIOImageStackReader.h"
#include "vtkPVPreIntegrationModule.h" // For export macro

class vtkStringArray;

class VTKPVPREINTEGRATION_EXPORT vtkPVOIIOImageStackReader : public vtkOIIOImageStackReader
{
public:
  static vtkPVOIIOImageStackReader* New();
  vtkTypeMacro(vtkPVOIIOImageStackReader, vtkOIIOImageStackReader);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The explicit file list (SetFileNames of the base class); an empty list unsets it,
  /// so that FilePattern or FileName apply.
  void AddFileName(const char* name);
  void ClearFileNames();
  ///@}

protected:
  vtkPVOIIOImageStackReader();
  ~vtkPVOIIOImageStackReader() override;

private:
  vtkPVOIIOImageStackReader(const vtkPVOIIOImageStackReader&) = delete;
  void operator=(const vtkPVOIIOImageStackReader&) = delete;

  vtkNew<vtkStringArray> List;
};

#endif
