/**
 * @class   vtkPreIntegrationSampling
 * @brief   The automatic samples per voxel of vtkPreIntegratedVolumeMapper: one where the
 *          data are smooth enough for the transfer function, else two (private helper).
 *
 * Pre-integration takes the scalar as linear between two samples; trilinear data is
 * not, and where a transfer function is sharp that, not the slices, limits the picture:
 * two samples per voxel then gain 5-10 dB. On smooth data (a simulation's fields, a
 * smooth transfer function) the scalar between samples one voxel apart is linear to well
 * within what the function resolves, and the second sample per voxel doubles the frame
 * for nothing. Build measures, per empty-space brick, how far trilinear interpolation
 * strays from the chord between samples a voxel apart: delta = (|f_xy| + |f_xz| + |f_yz|)
 * / 8 + max(|f_xx|, |f_yy|, |f_zz|) / 8 from the cells' mixed and second differences (on
 * every other row and slice: about one read per texel). SamplesPerVoxel weighs it by the
 * transfer functions' steepest change over each visible brick's range (opacity slope,
 * plus colour slope times opacity, per scalar unit): r = max over bricks of delta times
 * that slope, the error a sample makes in opacity. One sample per voxel where r <= 0.06
 * (measured: the 128^3 dense field with two narrow spikes r = 0.047, 50.7 dB at one sample
 * per voxel against the float64 reference, 56.9 at two; the rt wavelet with narrow spikes
 * r = 0.39, 39.3 dB against 48.3; the phantoms and real CT with sharp functions 1.7-32).
 *
 * Knows nothing of GL; reads the bricks' layout and ranges from vtkPreIntegrationBricks.
 */
#ifndef vtkPreIntegrationSampling_h
#define vtkPreIntegrationSampling_h

#include "vtkType.h"

#include <vector>

class vtkColorTransferFunction;
class vtkDataArray;
class vtkPiecewiseFunction;
class vtkPreIntegrationBricks;

class vtkPreIntegrationSampling
{
public:
  /**
   * The bricks' delta (see the class comment) from component 0 of scalars (size[3]
   * tuples, x fastest, one component, as the bricks were built from). Data that are not
   * one contiguous component of a numeric type get no measure (two samples per voxel).
   */
  void Build(vtkDataArray* scalars, const int size[3], const vtkPreIntegrationBricks& bricks);

  /** Forgets the measure (two samples per voxel until the next Build). */
  void Clear() { this->Delta.clear(); }

  /**
   * 1 or 2: the samples per voxel the functions need on the built data (cached until a
   * function, the range or the data change); range: the data's [lo, hi].
   */
  int SamplesPerVoxel(vtkPiecewiseFunction* opacity, vtkColorTransferFunction* color,
    const double range[2], const vtkPreIntegrationBricks& bricks);

  /** The last SamplesPerVoxel's r (the error measure; 0 before). */
  double GetLastRatio() const { return this->Ratio; }

  /** The threshold on r for one sample per voxel. */
  static constexpr double MaximumRatio = 0.06;

private:
  std::vector<float> Delta; // per brick, in scalar units (empty: not measured)
  vtkMTimeType BuildTime = 0;
  // What the last SamplesPerVoxel was computed for.
  vtkPiecewiseFunction* Opacity = nullptr;
  vtkColorTransferFunction* Color = nullptr;
  vtkMTimeType OpacityTime = 0, ColorTime = 0, ResultBuild = 0;
  double Range[2] = { 0.0, 0.0 };
  double Ratio = 0.0;
  int Result = 2;
};

#endif
// VTK-HeaderTest-Exclude: vtkPreIntegrationSampling.h
