/**
 * @class   vtkPreIntegrationComponentRanges
 * @brief   Scalar ranges per component that replace the data's where
 *          vtkPreIntegratedVolumeMapper renders several channels.
 *
 * With several channels (mixed independent components, dependent LA and RGBA) the mapper
 * builds each channel's texture normalisation and table over that component's range,
 * by default the finite range of the data it is given, as VTK's mappers do. A renderer
 * that draws a volume in pieces (ParaView in parallel: one piece per rank) must give
 * every piece the whole dataset's ranges, or the pieces' tables differ and seams appear:
 * SetRange(k, lo, hi) replaces component k's data range by [lo, hi] (of the array's
 * component k, whichever channel renders it). A range that is not set (or lo > hi, or
 * not finite) leaves the data's. The one-component paths (one scalar, a vector mode)
 * take their range from the mapper's table instead (vtkPreIntegrationTable::
 * SetScalarRange with UseInputScalarRangeOff). Values outside a set range are clamped to
 * it. Owned by the mapper: vtkPreIntegratedVolumeMapper::GetComponentRanges().
 */
#ifndef vtkPreIntegrationComponentRanges_h
#define vtkPreIntegrationComponentRanges_h

#include "vtkObject.h"
#include "vtkPreIntegrationModule.h" // For export macro

class vtkDataArray;

class VTKPREINTEGRATION_EXPORT vtkPreIntegrationComponentRanges : public vtkObject
{
public:
  static vtkPreIntegrationComponentRanges* New();
  vtkTypeMacro(vtkPreIntegrationComponentRanges, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  static constexpr int MaximumComponents = 4;

  /// Component k's range (k in [0, 3]); lo > hi, or a value not finite: the data's again.
  void SetRange(int k, double lo, double hi);
  /// Whether component k has a range set.
  bool HasRange(int k) const;
  /// Component k's range set ([1, 0] where none is).
  void GetRange(int k, double range[2]) const;
  /// Every component takes the data's range again.
  void RemoveAllRanges();

  /**
   * The range component of scalars renders over: the one set for it, else the data's
   * finite range.
   */
  void GetEffectiveRange(vtkDataArray* scalars, int component, double range[2]) const;

protected:
  vtkPreIntegrationComponentRanges() = default;
  ~vtkPreIntegrationComponentRanges() override = default;

private:
  vtkPreIntegrationComponentRanges(const vtkPreIntegrationComponentRanges&) = delete;
  void operator=(const vtkPreIntegrationComponentRanges&) = delete;

  double Ranges[MaximumComponents][2] = { { 1, 0 }, { 1, 0 }, { 1, 0 }, { 1, 0 } };
};

#endif
