/**
 * @class   vtkPreIntegrationSlicer
 * @brief   CPU geometry of view-aligned slices through a box (private helper).
 *
 * Works in eye coordinates (camera at the origin looking down -z). The box is given by
 * its 8 corners, corner c = x + 2y + 4z for the bits of its index-space position, so any
 * affine image of an axis-aligned box (a parallelepiped) is fine.
 *
 * Slices are the planes z = zTop - (m + 1/2) d, m = 0, 1, ..., where zTop is the box's
 * largest eye z: the lattice is anchored half a slab behind the nearest corner so no slice
 * is coplanar with it. Each plane is intersected with the box (a convex polygon of at most
 * 6 vertices) and emitted as a triangle fan, farthest slice first. Planes at or in front
 * of zCut (just behind the camera's near plane) are skipped.
 *
 * The entry surface covers what the slices leave out in front of the first slice each ray
 * meets: the box faces that face the camera, clipped to z < zCut, plus the box's cross
 * section at zCut when the near plane cuts the box (camera inside). Both are built from
 * the same edge intersections, so they share edges exactly and rasterize without overlap.
 *
 * CPU only: knows no OpenGL, no volume data and no transfer function.
 */
#ifndef vtkPreIntegrationSlicer_h
#define vtkPreIntegrationSlicer_h

#include <array>
#include <vector>

class vtkPreIntegrationSlicer
{
public:
  /**
   * Intersects the plane z = zPlane with the box. Writes the vertices (at most 6 for a
   * proper box; room for 12 in degenerate cases), in order around the polygon, and
   * returns their number (0 when the plane misses the box).
   */
  static int SliceBox(const double corners[8][3], double zPlane, double poly[12][3]);

  /**
   * Appends the triangles of every slice (xyz floats, 3 vertices per triangle) to out,
   * farthest first. Returns the number of non-empty slices. zTop receives the eye z of
   * the nearest corner (the lattice anchor). planes, when given, receives per non-empty
   * slice {m, first vertex, vertex count} (the plane's index m, vertices counted from
   * the start of out).
   */
  static int BuildSlices(const double corners[8][3], double d, double zCut,
    std::vector<float>& out, double& zTop, std::vector<std::array<int, 3>>* planes = nullptr);

  /**
   * Like BuildSlices for several boxes (bricks; 24 doubles = 8 corners each) that tile
   * part of a box whose nearest corner is at zTop (the lattice anchor, so the planes are
   * those of BuildSlices on the whole box). Each plane's polygons are emitted together,
   * farthest plane first. Returns the number of planes that met a brick; planes as for
   * BuildSlices.
   */
  static int BuildBrickSlices(const std::vector<std::array<double, 24>>& bricks, double zTop,
    double d, double zCut, std::vector<float>& out,
    std::vector<std::array<int, 3>>* planes = nullptr);

  /**
   * Appends the triangles of the entry surface (see class description) to out.
   * perspective tells whether the eye is at the origin (else it looks along -z from
   * infinity). Returns the number of vertices appended.
   */
  static int BuildEntry(
    const double corners[8][3], bool perspective, double zCut, std::vector<float>& out);

  /**
   * Appends the triangles of the exit surface: the box faces that face away from the
   * camera, clipped to z < zCut. Returns the number of vertices appended.
   */
  static int BuildExit(
    const double corners[8][3], bool perspective, double zCut, std::vector<float>& out);

  /**
   * Eye z range [zMin, zMax] of the corners.
   */
  static void ZRange(const double corners[8][3], double& zMin, double& zMax);
};

#endif
// VTK-HeaderTest-Exclude: vtkPreIntegrationSlicer.h
