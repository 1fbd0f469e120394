/**
 * @class   vtkPreIntegrationMultiVolumeSpace
 * @brief   Empty-space skipping for vtkPreIntegratedVolumeMapper's vtkMultiVolume
 *          (private helper): the box holding every port's visible bricks.
 *
 * Each port's data get empty-space bricks (vtkPreIntegrationBricks: the [min, max] of
 * at most 32 x 32 x 32 bricks, rebuilt when its scalars change); each frame classifies
 * them by the port's scalar opacity, and the union of the ports' visible bricks, in
 * world space, with a margin, bounds the slices: the union box's slices are cut to it,
 * on the same lattice, so the picture does not change (every port is transparent
 * outside). The per-pixel ray bounds over every port's visible bricks are
 * vtkPreIntegrationMultiVolumeBounds' (GL), from the bricks kept here (GetBricks).
 *
 * CPU only; knows the ports (vtkPreIntegrationMultiVolume::Port) and nothing of GL.
 */
#ifndef vtkPreIntegrationMultiVolumeSpace_h
#define vtkPreIntegrationMultiVolumeSpace_h

#include "vtkPreIntegrationBricks.h"
#include "vtkPreIntegrationMultiVolume.h"
#include "vtkType.h"

#include <map>
#include <vector>

class vtkDataArray;
class vtkMatrix4x4;

class vtkPreIntegrationMultiVolumeSpace
{
public:
  /** Builds the bricks of the ports whose scalars changed; forgets the ports gone. */
  void Update(const std::vector<vtkPreIntegrationMultiVolume::Port>& ports);

  enum Result
  {
    Nothing,    // no port is visible
    NoSkipping, // the visible bricks leave out too little of the union box
    Skip        // slice lo..hi only
  };
  /**
   * The box, in the union box's texture coordinates (unionTexToWorld: its texture ->
   * world matrix), of every port's visible bricks with margin world units around them;
   * skipped: the fraction of the ports' bricks left out (0 unless Skip). Skip when the box
   * leaves out more than 15 % of the union box's volume, or more than 15 % of the bricks
   * are invisible (then the per-pixel ray bounds may leave them out).
   */
  Result VisibleBox(const std::vector<vtkPreIntegrationMultiVolume::Port>& ports,
    vtkMatrix4x4* unionTexToWorld, double margin, double lo[3], double hi[3],
    double& skipped);

  /** Forgets every port's bricks. */
  void Clear() { this->Ports.clear(); }

  /** Port port's bricks (classified by the last VisibleBox), nullptr when it has none. */
  const vtkPreIntegrationBricks* GetBricks(int port) const;
  /** Whether port's visible set or bricks changed since the last call (its surface is
   * then stale). */
  bool TakeSurfaceChanged(int port);
  /**
   * The fraction of the visible boxes' brick steps that per-pixel ray bounds would leave
   * out for the view (vtkPreIntegrationBricks::GetRayBoundSaving, the largest of the
   * ports'); unionTexToEye: the union box's texture -> eye matrix.
   */
  double RayBoundSaving(const std::vector<vtkPreIntegrationMultiVolume::Port>& ports,
    vtkMatrix4x4* unionTexToWorld, vtkMatrix4x4* unionTexToEye) const;

private:
  struct Entry
  {
    vtkPreIntegrationBricks Bricks;
    vtkDataArray* Array = nullptr;
    vtkMTimeType Time = 0;
    bool SurfaceChanged = true;
  };
  std::map<int, Entry> Ports; // by input port
};

#endif
// VTK-HeaderTest-Exclude: vtkPreIntegrationMultiVolumeSpace.h
