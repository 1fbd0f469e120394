// ParaView filter "PreIntegration Table": vtkPreIntegrationTable fed by ParaView's colour
// map and opacity function proxies, made once for the whole (distributed) dataset. Owns
// the parallel part (piece requests, the range reduction, which rank outputs the table);
// the table math is vtkPreIntegrationTable's.
/**
 * @class   vtkPVPreIntegrationTable
 * @brief   vtkPreIntegrationTable for ParaView, parallel-aware.
 *
 * The volume property is built here from a vtkColorTransferFunction (the colour map),
 * a vtkPiecewiseFunction (the opacity function) and ScalarOpacityUnitDistance.
 *
 * In parallel each rank reads only its piece of the input (the base class would request
 * the whole extent on every rank), the pieces' scalar ranges are reduced over the ranks
 * (UseInputScalarRange), and piece 0 alone outputs the table: the other ranks output an
 * empty image, so the pipeline holds one table and ParaView counts N x N points.
 * The table equals vtkPreIntegrationTable's on the whole input.
 */
#ifndef vtkPVPreIntegrationTable_h
#define vtkPVPreIntegrationTable_h

#include "vtkNew.h"                    // For vtkNew
#include "vtkPVPreIntegrationModule.h" // For export macro
#include "vtkPreIntegrationTable.h"

class vtkColorTransferFunction;
class vtkImageData;
class vtkPiecewiseFunction;
class vtkVolumeProperty;

class VTKPVPREINTEGRATION_EXPORT vtkPVPreIntegrationTable : public vtkPreIntegrationTable
{
public:
  static vtkPVPreIntegrationTable* New();
  vtkTypeMacro(vtkPVPreIntegrationTable, vtkPreIntegrationTable);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The transfer functions and unit distance of the table's volume property.
  void SetColorTransferFunction(vtkColorTransferFunction* ctf);
  void SetScalarOpacityFunction(vtkPiecewiseFunction* pwf);
  void SetScalarOpacityUnitDistance(double distance);
  ///@}

protected:
  vtkPVPreIntegrationTable();
  ~vtkPVPreIntegrationTable() override;

  int RequestUpdateExtent(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  vtkNew<vtkVolumeProperty> Property;
  // The table itself, on a two-point image of the input's type and the global range.
  vtkNew<vtkPreIntegrationTable> Worker;
  vtkNew<vtkImageData> RangeImage;

private:
  vtkPVPreIntegrationTable(const vtkPVPreIntegrationTable&) = delete;
  void operator=(const vtkPVPreIntegrationTable&) = delete;
};

#endif
