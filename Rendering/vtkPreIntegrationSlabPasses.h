/**
 * @class   vtkPreIntegrationSlabPasses
 * @brief   The slab passes of vtkPreIntegratedVolumeMapper: the slice geometry of a
 *          frame and its draw into the accumulation target (private helper).
 *
 * Owns the frame's CPU geometry (the slices, the entry surface and, with back-sample
 * reuse, the exit surface, in one vertex buffer; the slices' plane list), its GL vertex
 * buffer and the three passes' vertex arrays. Draw runs the passes back to front (exit,
 * slices, entry), each with its shader variant (vtkPreIntegrationSlabShaders), its
 * blending and, for bounded slices, the depth/stencil test against the empty-space
 * bounds.
 *
 * Knows nothing of the vtkVolumeProperty (the table texture and its scale/bias come in
 * ready), nothing of how the bounds were drawn, and nothing of the window's lifetime
 * (the mapper calls Release or Drop in the right context).
 */
#ifndef vtkPreIntegrationSlabPasses_h
#define vtkPreIntegrationSlabPasses_h

#include "vtkPreIntegrationSlabShaders.h"
#include "vtkSmartPointer.h"

#include <array>
#include <vector>

class vtkObject;
class vtkOpenGLBufferObject;
class vtkOpenGLRenderWindow;
class vtkOpenGLVertexArrayObject;
class vtkPreIntegrationAccumulationBuffer;
class vtkPreIntegrationShading;
class vtkShaderProgram;
class vtkTextureObject;
struct vtkPreIntegrationFrame;

class vtkPreIntegrationSlabPasses
{
public:
  vtkPreIntegrationSlabPasses();
  ~vtkPreIntegrationSlabPasses();

  /** The vertex ranges of the frame's geometry. */
  struct Geometry
  {
    int Slices = 0;     // non-empty slices
    int SliceVerts = 0; // first the slices,
    int EntryVerts = 0; // then the entry surface,
    int ExitVerts = 0;  // then the exit surface (reuse only)
    double ZTop = 0.0;  // the slice lattice's anchor (eye z)
  };

  /**
   * Builds the frame's geometry on the CPU: the slices of the whole box, or with skip of
   * the sub-box [subLo, subHi] (index coordinates) on the whole box's plane lattice; the
   * entry surface; with reuse the exit surface.
   */
  Geometry Build(const vtkPreIntegrationFrame& frame, bool skip, const double subLo[3],
    const double subHi[3], bool reuse);

  /** The slices built, {m, first vertex, vertex count} each. */
  const std::vector<std::array<int, 3>>& GetPlanes() const { return this->Planes; }

  /** Uploads the geometry built; false on failure. */
  bool Upload();

  /** What the passes draw with, besides the frame and the geometry. */
  struct Parameters
  {
    vtkTextureObject* VolumeTexture = nullptr; // active
    vtkTextureObject* TableTexture = nullptr;  // active
    vtkTextureObject* FrontTexture = nullptr;  // active, shaded pre-integrated only
    vtkTextureObject* DepthTexture = nullptr;  // active, with frame.UseDepth only
    float ScalarScaleBias[2] = { 1.0f, 0.0f }; // texel value -> table coordinate
    bool PreIntegrated = true;
    bool Reuse = false;
    bool Skip = false;      // the slices are bounded by the empty-space bounds
    bool NearBound = false; // in the stencil attachment
    bool FarBound = false;  // in the depth attachment
    int GroupSize = 1;      // slices per stencil group
    int SamplesPerSlab = 1;
    vtkPreIntegrationAccumulationBuffer* Accumulation = nullptr; // begun
    // Blend modes other than composite (vtkPreIntegrationBlendModes).
    int BlendMode = 0;
    vtkTextureObject* BlendTexture = nullptr; // active, blend modes only
    float AverageRange[2] = { 0.0f, 1.0f };   // normalized scalars
    float AdditiveScale = 1.0f;               // d / ScalarOpacityUnitDistance
    std::vector<float> IsoValues;             // isosurface: normalized, ascending
    const vtkPreIntegrationShading* Shading = nullptr; // shaded variants (textures active)
  };

  /**
   * Draws the passes back to front: the exit slabs (reuse only), the slices, the entry
   * slabs. The caller has blending on (premultiplied), depth and stencil tests off, and
   * restores the GL state afterwards. Errors are reported on owner (and end the draw).
   */
  void Draw(vtkObject* owner, vtkOpenGLRenderWindow* win, const vtkPreIntegrationFrame& frame,
    const Geometry& geometry, const Parameters& p);

  /** Bytes of the uploaded vertex buffer. */
  size_t GetMemorySize() const;

  /** Frees the GL objects (their context is current). */
  void Release();
  /** Forgets the GL objects without a GL call (see vtkPreIntegrationAbandon). */
  void Drop();

private:
  vtkPreIntegrationSlabPasses(const vtkPreIntegrationSlabPasses&) = delete;
  void operator=(const vtkPreIntegrationSlabPasses&) = delete;

  void NewBuffers();
  // One pass over the vertices [first, first + count); false after an error.
  bool DrawPass(vtkObject* owner, vtkOpenGLRenderWindow* win, const vtkPreIntegrationFrame& frame,
    double zTop, const Parameters& p, int pass, int first, int count);
  // Whether the passes get shading's code and uniforms: composite with shading or gradient
  // opacity, the isosurface with ShadeOn (lit, as VTK 9.1's); the other blend modes are unlit.
  static bool IsLit(const Parameters& p);
  // The uniforms of one pass's program: the frame's, the mode's, shading's, the blend mode's.
  static void SetPassUniforms(vtkShaderProgram* program, const vtkPreIntegrationFrame& frame,
    double zTop, const Parameters& p, int pass);

  std::vector<std::array<double, 24>> SubBox; // the part of the box sliced, eye space
  std::vector<std::array<int, 3>> Planes;     // per slice: m, first vertex, vertex count
  std::vector<float> Vertices;

  vtkSmartPointer<vtkOpenGLBufferObject> VBO;
  vtkSmartPointer<vtkOpenGLVertexArrayObject> SliceVAO;
  vtkSmartPointer<vtkOpenGLVertexArrayObject> EntryVAO;
  vtkSmartPointer<vtkOpenGLVertexArrayObject> ExitVAO;
  vtkShaderProgram* Programs[3] = { nullptr, nullptr, nullptr }; // of the VAOs' set up
};

#endif
// VTK-HeaderTest-Exclude: vtkPreIntegrationSlabPasses.h
