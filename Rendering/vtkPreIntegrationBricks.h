/**
 * @class   vtkPreIntegrationBricks
 * @brief   Empty-space skipping: bricks of the volume whose slabs are all transparent
 *          (private helper).
 *
 * The image's box is cut into at most 8 x 8 x 8 bricks along the index axes. A brick
 * records the [min, max] of the scalars any sample inside it can interpolate (its voxels
 * and a one-voxel margin). For a transfer function, a brick is invisible when the scalar
 * opacity is zero on [min - w, max + w], w one table bin (so that no table entry a slab
 * in the brick reads, bilinear interpolation included, is non-zero): every slab whose
 * scalars stay in that range is exactly transparent. A brick is drawn when it or one of
 * its 26 neighbours is visible: a slab (at most one brick long) ending in a visible brick
 * starts in a drawn one. Drawn bricks are sliced on the same plane lattice as the whole
 * box and share their faces exactly, so the picture is the same as without skipping.
 */
#ifndef vtkPreIntegrationBricks_h
#define vtkPreIntegrationBricks_h

#include <array>
#include <vector>

class vtkDataArray;
class vtkPiecewiseFunction;

class vtkPreIntegrationBricks
{
public:
  /**
   * Brick min/max of component 0 of scalars, size[3] values (x fastest): point values
   * (cells false) on the index range [0, n - 1], or cell values on [0, n] (cell c spans
   * [c, c + 1]), relative to the extent's start. Bricks cut that range at multiples of B.
   */
  void Build(vtkDataArray* scalars, const int size[3], bool cells);

  /**
   * Marks the bricks to draw for the opacity function and the table bin width; returns
   * the fraction of bricks drawn (1 when there are no bricks).
   */
  double Classify(vtkPiecewiseFunction* opacity, double binWidth);

  /**
   * The drawn bricks as index ranges {x0, x1, y0, y1, z0, z1} relative to the extent's
   * start (the caller offsets and clips them to its box).
   */
  const std::vector<std::array<int, 6>>& GetDrawnBricks() const { return this->Drawn; }

  int GetNumberOfBricks() const { return this->Count[0] * this->Count[1] * this->Count[2]; }

  /**
   * The eye-space corners (8 x 3, corner c = x + 2y + 4z) of the drawn bricks, offset by
   * the extent's start e0[3], clipped to the (cropped) box [lo, hi] in index coordinates
   * (an axis one sample thick, thin[k], takes the box's range), through indexToEye
   * (row-major 4x4).
   */
  void GetDrawnCorners(const int e0[3], const bool thin[3], const double lo[3],
    const double hi[3], const double indexToEye[16],
    std::vector<std::array<double, 24>>& corners) const;

private:
  int Size[3] = { 0, 0, 0 };
  int BrickSize[3] = { 1, 1, 1 };
  int Count[3] = { 0, 0, 0 };
  int Length[3] = { 0, 0, 0 }; // index range [0, Length] per axis
  std::vector<double> Min, Max;
  std::vector<std::array<int, 6>> Drawn;
};

#endif
// VTK-HeaderTest-Exclude: vtkPreIntegrationBricks.h
