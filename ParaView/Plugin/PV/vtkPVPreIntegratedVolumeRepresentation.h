// ParaView representation "Pre-integrated Volume": ParaView's image volume representation
// drawing with vtkPreIntegratedVolumeMapper. Owns the mapper's settings and the global
// (all-ranks) scalar range its table is built over; knows nothing of the mapper's passes.
/**
 * @class   vtkPVPreIntegratedVolumeRepresentation
 * @brief   vtkImageVolumeRepresentation with vtkPreIntegratedVolumeMapper.
 *
 * Everything but the mapper is ParaView's "Volume" representation: data delivery, the
 * outline LOD, ordered compositing of the ranks' images (IceT, back to front by piece
 * bounds), the colour map, opacity function, unit distance, shading and blend mode. A
 * multi-component array is drawn as ParaView draws it with vtkSmartVolumeMapper: with
 * "Map Scalars" on and "Multi Components Mapping" off, by the colour map's vector mode
 * (its magnitude, or one component); else as dependent components (IndependentComponents
 * off, set by vtkImageVolumeRepresentation; vector mode COMPONENT 0): LA and RGBA.
 *
 * In parallel each rank draws its own piece. So that the pieces meet without seams:
 * - the table is built over the scalar range of the whole dataset (a reduction over the
 *   ranks in RequestData), not over the local piece's; dependent components take every
 *   component's whole range through the mapper's GetComponentRanges();
 * - the mapper's slices lie on the world-anchored lattice (WorldSliceLattice), so every
 *   rank cuts its piece with the planes a serial render would use.
 *
 * Diagnostic: with the environment variable PREINTEGRATION_PV_TABLE_LOG set to a
 * directory, every rank appends a line per table it computes (range, size, slab length,
 * a hash of the values, its piece's extent) to table-rank<r>.txt there.
 */
#ifndef vtkPVPreIntegratedVolumeRepresentation_h
#define vtkPVPreIntegratedVolumeRepresentation_h

#include "vtkImageVolumeRepresentation.h"
#include "vtkPVPreIntegrationModule.h" // For export macro

class vtkPreIntegratedVolumeMapper;

class VTKPVPREINTEGRATION_EXPORT vtkPVPreIntegratedVolumeRepresentation
  : public vtkImageVolumeRepresentation
{
public:
  static vtkPVPreIntegratedVolumeRepresentation* New();
  vtkTypeMacro(vtkPVPreIntegratedVolumeRepresentation, vtkImageVolumeRepresentation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Forwarded to vtkPreIntegratedVolumeMapper (see its header).
  void SetPreIntegrationClassificationMode(int mode);
  void SetPreIntegrationSampleDistance(double distance);
  void SetPreIntegrationSamplesPerSlab(int samples);
  void SetPreIntegrationSkipEmptySpace(int skip);
  void SetPreIntegrationInteractiveLOD(int lod);
  /// MaximumGraphicsMemory (the budget of one texture) in MiB; 0: automatic.
  void SetPreIntegrationMaximumGraphicsMemory(double mib);
  /// MaxMemoryInBytes (the resident budget; bricks beyond it are streamed) in MiB; 0: the
  /// video memory the context reports.
  void SetPreIntegrationMaxMemory(double mib);
  ///@}

  ///@{
  /// Read back after a render (this process's mapper; information-only properties).
  int GetPreIntegrationLastNumberOfSlices();
  double GetPreIntegrationEffectiveSampleDistance();
  int GetPreIntegrationNumberOfVolumeBricks();
  int GetPreIntegrationLastNumberOfBrickUploads();
  ///@}

  /// The range the table is built over: the dataset's, over all ranks, of what the
  /// mapper draws (the component, or the magnitude, that the colour map's vector mode
  /// selects; ParaView's rule, vtkImageVolumeRepresentation::UpdateMapperParameters).
  vtkGetVector2Macro(GlobalScalarRange, double);

protected:
  vtkPVPreIntegratedVolumeRepresentation();
  ~vtkPVPreIntegratedVolumeRepresentation() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  void UpdateMapperParameters() override;

  vtkPreIntegratedVolumeMapper* GetPreIntegratedMapper();
  // Appends the table just computed to PREINTEGRATION_PV_TABLE_LOG (see above).
  void LogTable();

  double GlobalScalarRange[2] = { 0.0, -1.0 };
  // The dataset's range of each component (up to 4) and of the magnitude (last), and the
  // array's number of components, over all ranks (RequestData).
  static constexpr int MaximumComponents = 4;
  double GlobalRanges[MaximumComponents + 1][2] = {};
  int NumberOfComponents = 0;
  int LocalExtent[6] = { 0, -1, 0, -1, 0, -1 };

private:
  vtkPVPreIntegratedVolumeRepresentation(const vtkPVPreIntegratedVolumeRepresentation&) = delete;
  void operator=(const vtkPVPreIntegratedVolumeRepresentation&) = delete;
};

#endif
