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
 * The measure is lazy: a brick's delta is at most its range (each difference above is
 * at most twice it), so a brick whose range times slope is under the threshold is never
 * read, and the others are read a row of bricks at a time, the largest bound first,
 * until one exceeds the threshold (a new time step under a sharp function reads a few
 * rows of bricks, not the volume). Deltas read are kept until the next Build.
 *
 * Knows nothing of GL; reads the bricks' layout and ranges from vtkPreIntegrationBricks.
 */
#ifndef vtkPreIntegrationSampling_h
#define vtkPreIntegrationSampling_h

#include "vtkSmartPointer.h"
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
   * Takes scalars for the bricks' delta (see the class comment; size[3] tuples, x
   * fastest, one component, as the bricks were built from), read lazily by
   * SamplesPerVoxel. Data that are not one contiguous component of a numeric type get no
   * measure (two samples per voxel).
   */
  void Build(vtkDataArray* scalars, const int size[3], const vtkPreIntegrationBricks& bricks);

  /** Forgets the measure and the scalars (two samples per voxel until the next Build). */
  void Clear();

  /**
   * 1 or 2: the samples per voxel the functions need on the built data (cached until a
   * function, the range or the data change); range: the data's [lo, hi].
   */
  int SamplesPerVoxel(vtkPiecewiseFunction* opacity, vtkColorTransferFunction* color,
    const double range[2], const vtkPreIntegrationBricks& bricks);

  /**
   * The last SamplesPerVoxel's r over the bricks it has read (0 before): when it gave
   * two samples per voxel, over the threshold; when one, at most it (as is every unread
   * brick's bound).
   */
  double GetLastRatio() const { return this->Ratio; }

  /** The fraction of bricks whose delta has been read since the last Build. */
  double GetMeasuredFraction() const;

  /** The threshold on r for one sample per voxel. */
  static constexpr double MaximumRatio = 0.06;

private:
  // The deltas of the bricks in rows (bz * Count[1] + by) of bricks, into Delta.
  bool MeasureRows(const std::vector<int>& rows, const vtkPreIntegrationBricks& bricks);

  vtkSmartPointer<vtkDataArray> Scalars; // what Build took (null: no measure)
  int Size[3] = { 0, 0, 0 };
  std::vector<float> Delta; // per brick, in scalar units (< 0: not read yet)
  std::vector<char> RowRead; // per row of bricks: read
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
