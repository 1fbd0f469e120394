/**
 * @class   vtkPreIntegrationSlabPasses
 * @brief   The slab passes of vtkPreIntegratedVolumeMapper: the slice geometry of a
 *          frame and its draw into the accumulation target (private helper).
 *
 * Owns the frame's CPU geometry (the slices, the entry surface and, with back-sample
 * reuse, the exit surface, in one vertex buffer; the slices' plane list), its GL vertex
 * buffer, the three passes' vertex arrays and their compiled shader variants (at most a
 * capacity of them: vtkPreIntegrationShaderPrograms). Draw runs the passes front to back (entry,
 * slices, exit), each with its shader variant (vtkPreIntegrationSlabShaders), its
 * blending and, for bounded slices, the depth/stencil test against the empty-space
 * bounds; with early ray termination, every few slices the accumulation target marks
 * its opaque pixels in the stencil, which the next slices test before their shader.
 *
 * Knows nothing of the vtkVolumeProperty (the table texture and its scale/bias come in
 * ready), nothing of how the bounds were drawn, and nothing of the window's lifetime
 * (the mapper calls Release or Drop in the right context).
 */
#ifndef vtkPreIntegrationSlabPasses_h
#define vtkPreIntegrationSlabPasses_h

#include "vtkPreIntegrationShaderPrograms.h"
#include "vtkPreIntegrationSlabShaders.h"
#include "vtkShaderProgram.h" // vtkWeakPointer<vtkShaderProgram> compares
#include "vtkSmartPointer.h"
#include "vtkWeakPointer.h"

#include <array>
#include <vector>

class vtkObject;
class vtkOpenGLBufferObject;
class vtkOpenGLRenderWindow;
class vtkOpenGLVertexArrayObject;
class vtkPreIntegrationAccumulationBuffer;
class vtkPreIntegrationMultiVolume;
class vtkPreIntegrationShading;
class vtkTextureObject;
class vtkWindow;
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
   * the sub-box [subLo, subHi] (index coordinates) on the whole box's plane lattice,
   * nearest first; the entry surface; with reuse the exit surface.
   */
  Geometry Build(const vtkPreIntegrationFrame& frame, bool skip, const double subLo[3],
    const double subHi[3], bool reuse);

  /** The slices built, nearest first, {m, first vertex, vertex count} each. */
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
    vtkTextureObject* MaskTexture = nullptr;   // active, with a mask only
    vtkTextureObject* LabelTables = nullptr;   // active, with a label map (its layers)
    vtkTextureObject* LabelGradientOpacity = nullptr; // active, its labels' G (lit only)
    float ScalarScaleBias[2] = { 1.0f, 0.0f }; // texel value -> table coordinate
    bool PreIntegrated = true;
    bool Reuse = false;
    bool Skip = false;      // the slices are bounded by the empty-space bounds
    bool NearBound = false; // in the stencil attachment
    bool FarBound = false;  // in the depth attachment
    int GroupSize = 1;      // slices per stencil group
    bool Terminate = false; // early ray termination (a depth/stencil attachment is bound)
    int TerminationInterval = 8; // slices between two masks of the opaque pixels
    float TerminationThreshold = 1.0f; // the accumulated opacity of a done pixel
    bool TerminationFetch = false;     // the masks read the target by framebuffer fetch
    bool CountMarks = false; // one more mask after the slices counts the opaque pixels
    int SamplesPerSlab = 1;
    bool Nearest = false; // nearest interpolation (piecewise-constant slabs)
    bool SmoothLabels = false; // the label of the largest trilinear weight (volumeSize)
    bool SmoothMask = false;   // the same of a label map's layers
    int VolumeSize[3] = { 1, 1, 1 };
    // Independent components mixed (vtkPreIntegrationComponents): how many (1: none),
    // the tables of the second to fourth (active), the channels' table coordinates and
    // the weights squared.
    int Components = 1;
    vtkTextureObject* ComponentTables[3] = { nullptr, nullptr, nullptr };
    float ComponentScale[4] = { 1.0f, 1.0f, 1.0f, 1.0f };
    float ComponentBias[4] = { 0.0f, 0.0f, 0.0f, 0.0f };
    float ComponentWeight2[4] = { 1.0f, 1.0f, 1.0f, 1.0f };
    // Dependent components (2: LA, 4: RGBA; 0: none): the opacity table's front-weighted
    // fractions (pre-integrated) and LA's colour table (active).
    int Dependent = 0;
    vtkTextureObject* FractionTexture = nullptr;
    vtkTextureObject* ColorTable = nullptr;
    vtkPreIntegrationAccumulationBuffer* Accumulation = nullptr; // begun
    // Blend modes other than composite (vtkPreIntegrationBlendModes).
    int BlendMode = 0;
    vtkTextureObject* BlendTexture = nullptr; // active, blend modes only
    float AverageRange[2] = { 0.0f, 1.0f };   // normalized scalars
    float AdditiveScale = 1.0f;               // d / ScalarOpacityUnitDistance
    std::vector<float> IsoValues;             // isosurface: normalized, ascending
    // Several components (Components > 1): each channel's factor (additive w d / u,
    // average w) and average range as its normalized scalar; ComponentScale / Bias are
    // then the channels' normalized scalars.
    float ComponentFactor[4] = { 1.0f, 1.0f, 1.0f, 1.0f };
    float AverageLow[4] = { 0.0f, 0.0f, 0.0f, 0.0f };
    float AverageHigh[4] = { 1.0f, 1.0f, 1.0f, 1.0f };
    bool SelectByDepth = false; // the depth test GL_LESS keeps a sample (dependent MIP)
    const vtkPreIntegrationShading* Shading = nullptr; // shaded variants (textures active)
    // A vtkMultiVolume's ports (textures active; then no VolumeTexture nor TableTexture).
    const vtkPreIntegrationMultiVolume* MultiVolume = nullptr;
  };

  /**
   * Draws the passes front to back: the entry slabs, the slices, the exit slabs (reuse
   * only). The caller has blending on (premultiplied, front to back), depth and stencil
   * tests off, and restores the GL state afterwards. Errors are reported on owner (and
   * end the draw).
   */
  void Draw(vtkObject* owner, vtkOpenGLRenderWindow* win, const vtkPreIntegrationFrame& frame,
    const Geometry& geometry, const Parameters& p);

  /** How many masks of opaque pixels the last Draw made (early ray termination). */
  int GetLastTerminationPasses() const { return this->TerminationPasses; }

  /** Bytes of the uploaded vertex buffer. */
  size_t GetMemorySize() const;

  /** The compiled variants (at most GetShaders().GetCapacity()). */
  vtkPreIntegrationShaderPrograms& GetShaders() { return this->Shaders; }
  const vtkPreIntegrationShaderPrograms& GetShaders() const { return this->Shaders; }

  /** Frees the GL objects (win's context is current). */
  void Release(vtkWindow* win);
  /** Forgets the GL objects without a GL call (see vtkPreIntegrationAbandon). */
  void Drop();

private:
  vtkPreIntegrationSlabPasses(const vtkPreIntegrationSlabPasses&) = delete;
  void operator=(const vtkPreIntegrationSlabPasses&) = delete;

  void NewBuffers();
  // One pass over the vertices [first, first + count); false after an error.
  bool DrawPass(vtkObject* owner, vtkOpenGLRenderWindow* win, const vtkPreIntegrationFrame& frame,
    double zTop, const Parameters& p, int pass, int first, int count);
  // The slice pass's draws (program and vertex array bound): runs of slices of one
  // near-bound group and, with early ray termination, of at most TerminationInterval
  // slices, each run but the last followed by a mask of the opaque pixels. False after
  // an error.
  bool DrawSlices(vtkObject* owner, vtkOpenGLRenderWindow* win, const Parameters& p,
    vtkShaderProgram* program, vtkOpenGLVertexArrayObject* vao);
  // One termination mask over SliceRect (with count, the counting one), then the slices'
  // program, vertex array and tests again; errors reported on owner.
  bool MarkOpaque(vtkObject* owner, vtkOpenGLRenderWindow* win, const Parameters& p,
    vtkShaderProgram* program, vtkOpenGLVertexArrayObject* vao, bool count);
  // SliceRect from the slices' vertices (Build).
  void BoundSlices(const vtkPreIntegrationFrame& frame);
  // The slice pass's depth and stencil tests (set again after each mask).
  static void SetSliceTests(vtkOpenGLRenderWindow* win, const Parameters& p);
  // Whether the passes get shading's code and uniforms: composite with shading or gradient
  // opacity, the isosurface with ShadeOn (lit, as VTK 9.1's); the other blend modes are unlit.
  static bool IsLit(const Parameters& p);
  // The uniforms of one pass's program: the frame's, the mode's, shading's, the blend mode's.
  static void SetPassUniforms(vtkShaderProgram* program, const vtkPreIntegrationFrame& frame,
    double zTop, const Parameters& p, int pass);

  std::vector<std::array<double, 24>> SubBox; // the part of the box sliced, eye space
  std::vector<std::array<int, 3>> Planes;     // per slice: m, first vertex, vertex count
  std::vector<float> Vertices;
  int TerminationPasses = 0;
  double SliceRect[4] = { -1.0, -1.0, 1.0, 1.0 }; // the slices' bounds, NDC (x, y lo; hi)

  vtkSmartPointer<vtkOpenGLBufferObject> VBO;
  vtkSmartPointer<vtkOpenGLVertexArrayObject> SliceVAO;
  vtkSmartPointer<vtkOpenGLVertexArrayObject> EntryVAO;
  vtkSmartPointer<vtkOpenGLVertexArrayObject> ExitVAO;
  vtkWeakPointer<vtkShaderProgram> Programs[3]; // of the VAOs' set up
  vtkPreIntegrationShaderPrograms Shaders;       // the variants compiled, bounded
};

#endif
// VTK-HeaderTest-Exclude: vtkPreIntegrationSlabPasses.h
