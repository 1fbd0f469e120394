/**
 * @class   vtkPreIntegrationBricks
 * @brief   Empty-space skipping: bricks of the volume where every slab is transparent
 *          (private helper).
 *
 * The image's box is cut into bricks along the index axes (at most 32 per axis, at least
 * 4 voxels each). A brick records the [min, max] of the scalars any sample inside it can
 * interpolate (its voxels and a one-voxel margin). For a transfer function, a brick is
 * invisible when the scalar opacity is zero on [min - w, max + w], w one table bin (so
 * that no table entry a slab in the brick reads, bilinear interpolation included, is
 * non-zero).
 *
 * A slab (a segment of a ray) whose points all lie in invisible bricks is transparent:
 * the trilinear scalar is continuous along it, so every scalar between its end values is
 * taken somewhere on it, inside some brick's range. The mapper therefore needs, per
 * pixel, only the part of its ray between the first and the last visible brick it
 * meets: the nearest and farthest points of the boundary surface of the visible bricks'
 * union (BuildSurface), drawn into a depth/stencil buffer. The surface is made of whole
 * brick faces sharing their corners exactly, so it rasterises without cracks.
 *
 * CPU only: knows no OpenGL, and of the vtkVolumeProperty only the opacity it is handed.
 */
#ifndef vtkPreIntegrationBricks_h
#define vtkPreIntegrationBricks_h

#include "vtkType.h"

#include <array>
#include <cstddef>
#include <vector>

class vtkDataArray;
class vtkPiecewiseFunction;

class vtkPreIntegrationBricks
{
public:
  /**
   * Brick min/max of the listed components (nullptr: component 0) of scalars, size[3]
   * tuples (x fastest): point values (cells false) on the index range [0, n - 1], or cell
   * values on [0, n] (cell c spans [c, c + 1]), relative to the extent's start. Bricks
   * cut that range at multiples of the brick size.
   */
  void Build(vtkDataArray* scalars, const int size[3], bool cells,
    const int* components = nullptr, int count = 1);

  /**
   * How one built component is classified: its opacity function, evaluated at
   * Offset + Scale * clamp(v, Low, High) for a data value v (the identity by default),
   * and the table bin width in the function's units.
   */
  struct Channel
  {
    vtkPiecewiseFunction* Opacity = nullptr;
    double Bin = 0.0;
    double Scale = 1.0;
    double Offset = 0.0;
    double Low = -VTK_DOUBLE_MAX;
    double High = VTK_DOUBLE_MAX;
  };

  /**
   * Marks the visible bricks, those where a channel's opacity is not 0 (only when a
   * function, a setting or the bricks changed since the last call); returns the fraction
   * of bricks that are visible (1 when there are no bricks). One channel per built
   * component.
   */
  double Classify(const Channel* channels, int count);
  /** Classify for one component with its function and bin width. */
  double Classify(vtkPiecewiseFunction* opacity, double binWidth)
  {
    Channel c;
    c.Opacity = opacity;
    c.Bin = binWidth;
    return this->Classify(&c, 1);
  }

  /** Whether Classify changed the visible set since the last call of this function. */
  bool TakeChanged()
  {
    const bool c = this->Changed;
    this->Changed = false;
    return c;
  }

  int GetNumberOfBricks() const { return this->Count[0] * this->Count[1] * this->Count[2]; }
  int GetNumberOfVisibleBricks() const { return this->NumberOfVisible; }
  const int* GetBrickSize() const { return this->BrickSize; }
  const int* GetCount() const { return this->Count; }
  /** The range of brick i's first built component (index x + Count[0] (y + Count[1] z)). */
  double GetMin(int i) const { return this->Min[static_cast<std::size_t>(i) * this->Channels]; }
  double GetMax(int i) const { return this->Max[static_cast<std::size_t>(i) * this->Channels]; }

  /**
   * The bounding box of the visible bricks (kept by Build and Classify), index
   * coordinates relative to the extent's start ({x0, x1, y0, y1, z0, z1}); false when no
   * brick is visible.
   */
  bool GetVisibleBounds(double bounds[6]) const;

  /**
   * The fraction of the visible box's brick steps that per-pixel ray bounds (the nearest
   * and the farthest visible brick on a ray) would leave out, for rays along dir (in index
   * units): along each axis, the bricks of each column of the visible box outside its
   * first and last visible brick, weighted by how many bricks a ray crosses along that
   * axis. 0 when nothing is visible or everything between the ends is (dense data).
   */
  double GetRayBoundSaving(const double dir[3]) const;

  /**
   * Appends the triangles (xyz floats, 3 vertices each) of the boundary surface of the
   * union of the visible bricks, in index coordinates: brick faces offset by the extent's
   * start e0[3]; an axis one sample thick (thin[k]) spans [lo[k], hi[k]]. Returns the
   * number of vertices appended.
   */
  int BuildSurface(const int e0[3], const bool thin[3], const double lo[3], const double hi[3],
    std::vector<float>& out) const;

private:
  void ComputeAxisSaving();
  bool Visible(int x, int y, int z) const
  {
    return x >= 0 && y >= 0 && z >= 0 && x < this->Count[0] && y < this->Count[1] &&
      z < this->Count[2] && this->VisibleFlags[x + this->Count[0] * (y + this->Count[1] * z)];
  }

  int BrickSize[3] = { 1, 1, 1 };
  int Count[3] = { 0, 0, 0 };
  int Length[3] = { 0, 0, 0 }; // index range [0, Length] per axis
  int Channels = 1;
  std::vector<double> Min, Max; // [brick * Channels + channel]
  std::vector<char> VisibleFlags;
  int NumberOfVisible = 0;
  int VisibleLo[3] = { 0, 0, 0 }; // brick index box of the visible bricks (empty: hi < 0)
  int VisibleHi[3] = { -1, -1, -1 };
  double AxisSaving[3] = { 0.0, 0.0, 0.0 }; // GetRayBoundSaving along each axis
  bool Changed = true;
  // What the visible set was classified for.
  std::vector<Channel> ClassifiedChannels;
  std::vector<vtkMTimeType> ClassifiedMTimes;
  bool Classified = false;
};

#endif
// VTK-HeaderTest-Exclude: vtkPreIntegrationBricks.h
