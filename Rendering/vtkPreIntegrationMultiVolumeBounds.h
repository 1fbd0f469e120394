/**
 * @class   vtkPreIntegrationMultiVolumeBounds
 * @brief   Per-pixel ray bounds of vtkPreIntegratedVolumeMapper's vtkMultiVolume (private
 *          helper): the nearest and farthest visible brick of any port on each ray.
 *
 * Each port's visible bricks (vtkPreIntegrationMultiVolumeSpace's, classified by its own
 * scalar opacity) give a boundary surface in the port's index coordinates, drawn with the
 * port's own matrix into the accumulation target's depth/stencil attachment by the single
 * volume's passes (vtkPreIntegrationEmptySpace::DrawSurfaces): the near pass keeps the
 * nearest point of any port's surface, the far pass the farthest, so the slice pass shades
 * only the slabs between them on each pixel. A port's slabs outside its visible bricks are
 * transparent, and the ports' media add: so the picture does not change.
 *
 * Owns a vertex buffer and array per port (uploaded when the port's visible set changes,
 * freed when the port leaves); knows nothing of the slab shaders.
 */
#ifndef vtkPreIntegrationMultiVolumeBounds_h
#define vtkPreIntegrationMultiVolumeBounds_h

#include "vtkPreIntegrationMultiVolume.h"
#include "vtkSmartPointer.h"

#include <array>
#include <map>
#include <vector>

class vtkMatrix4x4;
class vtkObject;
class vtkOpenGLBufferObject;
class vtkOpenGLRenderWindow;
class vtkOpenGLVertexArrayObject;
class vtkPreIntegrationMultiVolumeSpace;
class vtkShaderProgram;
struct vtkPreIntegrationFrame;

class vtkPreIntegrationMultiVolumeBounds
{
public:
  vtkPreIntegrationMultiVolumeBounds();
  ~vtkPreIntegrationMultiVolumeBounds();

  /**
   * Draws the bounds of the ports' visible bricks (space: after its VisibleBox this frame)
   * into the bound, cleared depth/stencil attachment, for the union frame frame
   * (unionTexToWorld: its texture -> world matrix), the slices planes and lattice anchor
   * zTop (as vtkPreIntegrationEmptySpace::DrawBounds). False (reported on owner) when a
   * surface cannot be uploaded or the shaders fail.
   */
  bool Draw(vtkObject* owner, vtkOpenGLRenderWindow* win, const vtkPreIntegrationFrame& frame,
    const std::vector<vtkPreIntegrationMultiVolume::Port>& ports,
    vtkPreIntegrationMultiVolumeSpace& space, vtkMatrix4x4* unionTexToWorld,
    const std::vector<std::array<int, 3>>& planes, double zTop, bool nearBound, bool farBound);
  /** Slices per stencil group, as set by the last Draw. */
  int GetGroupSize() const { return this->GroupSize; }
  /** Bytes of the uploaded surfaces. */
  size_t GetMemorySize() const;

  /** Frees the GL objects (their context is current) / forgets them without a GL call. */
  void Release();
  void Drop();

private:
  vtkPreIntegrationMultiVolumeBounds(const vtkPreIntegrationMultiVolumeBounds&) = delete;
  void operator=(const vtkPreIntegrationMultiVolumeBounds&) = delete;

  struct Entry
  {
    vtkSmartPointer<vtkOpenGLBufferObject> VBO;
    vtkSmartPointer<vtkOpenGLVertexArrayObject> VAO;
    vtkShaderProgram* Program = nullptr;
    std::vector<float> Vertices;
    bool Uploaded = false;
  };
  std::map<int, Entry> Ports; // by input port
  int GroupSize = 1;
};

#endif
// VTK-HeaderTest-Exclude: vtkPreIntegrationMultiVolumeBounds.h
