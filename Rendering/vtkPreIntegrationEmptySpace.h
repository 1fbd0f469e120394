/**
 * @class   vtkPreIntegrationEmptySpace
 * @brief   Empty-space skipping of vtkPreIntegratedVolumeMapper: which part of the box is
 *          sliced, and the per-pixel ray bounds (private helper).
 *
 * Owns the bricks (vtkPreIntegrationBricks) and, per frame, the decision built on them:
 * when a good part of the bricks is invisible for the transfer function, only the
 * sub-box around the visible ones is sliced (Prepare), and per pixel only the slices
 * between the nearest and the farthest visible brick on the pixel's ray are shaded: the
 * visible bricks' boundary surface is drawn into the accumulation target's depth/stencil
 * attachment (DrawBounds), which the slice pass then tests, early, before its shader.
 * Owns the surface's GL buffer, vertex array and the stencil group size.
 *
 * Knows nothing of the vtkVolumeProperty beyond the scalar opacity it is handed, nothing
 * of the slab shaders and nothing of the window's lifetime (the mapper calls Release or
 * Drop in the right context).
 */
#ifndef vtkPreIntegrationEmptySpace_h
#define vtkPreIntegrationEmptySpace_h

#include "vtkPreIntegrationBricks.h"
#include "vtkSmartPointer.h"

#include <array>
#include <vector>

class vtkDataArray;
class vtkObject;
class vtkOpenGLBufferObject;
class vtkOpenGLRenderWindow;
class vtkOpenGLVertexArrayObject;
class vtkPiecewiseFunction;
class vtkShaderProgram;
struct vtkPreIntegrationFrame;

class vtkPreIntegrationEmptySpace
{
public:
  vtkPreIntegrationEmptySpace();
  ~vtkPreIntegrationEmptySpace();

  /** The bricks of a new volume texture (see vtkPreIntegrationBricks::Build). */
  void BuildBricks(vtkDataArray* scalars, const int size[3], bool cells,
    const int* components = nullptr, int count = 1)
  {
    this->Bricks.Build(scalars, size, cells, components, count);
  }
  using Channel = vtkPreIntegrationBricks::Channel;
  int GetNumberOfBricks() const { return this->Bricks.GetNumberOfBricks(); }
  const vtkPreIntegrationBricks& GetBricks() const { return this->Bricks; }

  enum Result
  {
    NoSkipping, // slice the whole box
    Skip,       // slice the sub-box; the surface is uploaded
    Nothing,    // nothing visible: draw nothing
    Error       // the surface could not be uploaded (reported)
  };

  /**
   * Classifies the bricks for the scalar opacity (bin: one table bin in scalar units)
   * and, when more than 15 % are invisible, computes the sub-box to slice (index
   * coordinates, a margin of two slabs around the visible bricks) and uploads the
   * boundary surface when the visible set or the box changed. skippedFraction receives
   * the fraction of bricks left out (0 when not skipping). Errors are reported on owner.
   */
  Result Prepare(vtkObject* owner, vtkPiecewiseFunction* opacity, double bin,
    const int extent[6], const vtkPreIntegrationFrame& frame, double& skippedFraction,
    double subLo[3], double subHi[3])
  {
    Channel c;
    c.Opacity = opacity;
    c.Bin = bin;
    return this->Prepare(owner, &c, 1, extent, frame, skippedFraction, subLo, subHi);
  }
  /** Prepare for the channels of bricks built from several components. */
  Result Prepare(vtkObject* owner, const Channel* channels, int count, const int extent[6],
    const vtkPreIntegrationFrame& frame, double& skippedFraction, double subLo[3],
    double subHi[3]);

  /**
   * The fraction of the sub-box's samples that the ray bounds would leave out for this
   * frame's view (vtkPreIntegrationBricks::GetRayBoundSaving): on dense data, where the
   * invisible bricks lie scattered between visible ones, next to nothing, and the bound
   * passes then cost more than they save.
   */
  double RayBoundSaving(const vtkPreIntegrationFrame& frame) const;

  /**
   * Draws the bounds into the depth/stencil attachment (bound and cleared): with
   * nearBound the stencil receives the group (slice index / GetGroupSize()) of the
   * nearest visible surface point, with farBound the depth the farthest one's. planes
   * are the slices to be drawn ({m, first vertex, count}), zTop the lattice anchor.
   * Returns false (reported on owner) when the shaders fail.
   */
  bool DrawBounds(vtkObject* owner, vtkOpenGLRenderWindow* win,
    const vtkPreIntegrationFrame& frame, const std::vector<std::array<int, 3>>& planes,
    double zTop, bool nearBound, bool farBound);

  /** Slices per stencil group, as set by the last DrawBounds. */
  int GetGroupSize() const { return this->GroupSize; }

  /** One boundary surface to draw: its buffers, their program, vertices, index -> eye. */
  struct Surface
  {
    vtkOpenGLBufferObject* VBO = nullptr;
    vtkOpenGLVertexArrayObject* VAO = nullptr;
    vtkShaderProgram** Program = nullptr; // the VAO's set up (updated)
    int Count = 0;
    float IndexToEye[16];
  };
  /** The slices per stencil group for the slices to be drawn (planes, as DrawBounds'). */
  static int GroupSizeFor(const std::vector<std::array<int, 3>>& planes);
  /**
   * DrawBounds' two passes over n surfaces at once (several volumes' visible bricks: the
   * nearest and the farthest point of any of them), groupSize slices per stencil group.
   */
  static bool DrawSurfaces(vtkObject* owner, vtkOpenGLRenderWindow* win,
    const vtkPreIntegrationFrame& frame, Surface* surfaces, int n, double zTop, int groupSize,
    bool nearBound, bool farBound);

  /** Bytes of the uploaded surface. */
  size_t GetMemorySize() const;

  /** Frees the GL objects (their context is current). */
  void Release();
  /** Forgets the GL objects without a GL call (see vtkPreIntegrationAbandon). */
  void Drop();

private:
  vtkPreIntegrationEmptySpace(const vtkPreIntegrationEmptySpace&) = delete;
  void operator=(const vtkPreIntegrationEmptySpace&) = delete;

  void NewBuffers();

  vtkPreIntegrationBricks Bricks;
  int GroupSize = 1; // slices per stencil group

  // The visible bricks' boundary surface (index coordinates), uploaded when the visible
  // set or the box changes.
  vtkSmartPointer<vtkOpenGLBufferObject> SurfaceVBO;
  vtkSmartPointer<vtkOpenGLVertexArrayObject> SurfaceVAO;
  vtkShaderProgram* SurfaceProgram = nullptr; // the VAO's set up
  std::vector<float> SurfaceVertices;
  std::array<double, 12> SurfaceKey; // e0, box lo, box hi the surface was built for
  bool SurfaceUploaded = false;
  bool SurfaceStale = true; // the key changed since the surface was built (DrawBounds builds)
};

#endif
// VTK-HeaderTest-Exclude: vtkPreIntegrationEmptySpace.h
