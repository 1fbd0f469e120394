/**
 * @class   vtkPreIntegratedVolumeMapper
 * @brief   Volume rendering by view-aligned 3D-texture slices with pre-integrated
 *          transfer functions (OpenGL 3.2 core).
 *
 * A drop-in vtkVolumeMapper for vtkImageData with one scalar component: it reads the same
 * vtkVolumeProperty as vtkGPUVolumeRayCastMapper / vtkSmartVolumeMapper (component 0
 * colour and scalar opacity, ScalarOpacityUnitDistance, interpolation type) and renders
 * composite (emission-absorption) volumes.
 *
 * The scalars are uploaded once as a 3D texture in their own type (uchar, char, ushort,
 * short, float; other types are converted to float with a warning). Each frame, planes
 * perpendicular to the view direction, SampleDistance apart, are intersected with the
 * volume's box on the CPU and drawn back to front with premultiplied blending. Each
 * fragment is a slab from its slice to the next plane along the viewing ray, shortened at
 * the volume's boundary, at opaque geometry (the depth buffer is copied to a texture) and
 * at clipping planes. PreIntegrated mode classifies a slab by the 2D table of
 * vtkPreIntegrationTable at (front scalar, back scalar); PostClassification mode looks up
 * the opacity-corrected 1D transfer function (the table's diagonal) at the front scalar,
 * as VTK's ray caster classifies samples. A second pass over the box's camera-facing
 * faces (and the near plane's cross section when the camera is inside) adds the slab in
 * front of the first slice.
 *
 * Supported: point and cell scalars (ScalarMode / SelectScalarArray as for any volume
 * mapper), origin, spacing, extents not starting at 0, the image's direction matrix, the
 * vtkVolume's matrix, perspective and parallel cameras, the camera inside the volume,
 * opaque geometry, several volumes in one renderer (drawn in the renderer's order: add
 * overlapping volumes back to front), clipping planes (AddClippingPlane, up to 6) and
 * cropping with VTK_CROP_SUBVOLUME flags, shading (ShadeOn, component 0's material, the
 * renderer's lights and TwoSidedLighting: VTK 9.1's headlight exactly, other light sets
 * by Blinn-Phong in eye space) and gradient opacity, in both modes (pre-integrated:
 * interpolated pre-integrated lighting with the front-weighted table). Not supported
 * (warned once and ignored): other cropping flags, blend modes other than composite.
 * Refused with an error: no input, no scalars, more than one component, NaN or infinite
 * scalars, dimensions over GL_MAX_3D_TEXTURE_SIZE, OpenGL older than 3.2.
 *
 * Modes: ClassificationMode PreIntegrated (default) or PostClassification; optional
 * per-frame helpers that leave the picture unchanged: empty-space skipping
 * (SkipEmptySpace) and back-sample reuse (ReuseBackSamples); AutoAdjustSampleDistances
 * for interactive renders; SamplesPerSlab for pre-integrated sub-slabs.
 *
 * Limits: the whole volume is one 3D texture (no bricking of the upload, so its size is
 * bounded by GL_MAX_3D_TEXTURE_SIZE and graphics memory); at most 16384 slices per frame
 * (the spacing is raised beyond, with a warning); at most 6 clipping planes; empty-space
 * bounds need GL_ARB_shader_stencil_export and GL_ARB_shader_image_load_store, back-sample
 * reuse GL_EXT_shader_framebuffer_fetch (each is skipped without them). The GL objects live
 * in one render window at a time: moving the mapper to another window releases them in
 * the first one.
 *
 * The implementation is split by job into private classes (see
 * vtkPreIntegratedVolumeMapperInternals.h): frame set-up, slicing
 * (vtkPreIntegrationSlicer), empty space (vtkPreIntegrationEmptySpace), the slab passes
 * (vtkPreIntegrationSlabPasses, vtkPreIntegrationSlabShaders), the textures and the float
 * target, and the GL resources' lifetime.
 */
#ifndef vtkPreIntegratedVolumeMapper_h
#define vtkPreIntegratedVolumeMapper_h

#include "vtkPreIntegrationModule.h" // For export macro
#include "vtkVolumeMapper.h"

#include <memory> // For std::unique_ptr

class vtkImageData;
class vtkPreIntegrationTable;
class vtkRenderer;
class vtkVolume;
class vtkWindow;

class VTKPREINTEGRATION_EXPORT vtkPreIntegratedVolumeMapper : public vtkVolumeMapper
{
public:
  /// Creates a mapper with the defaults listed with each setting.
  static vtkPreIntegratedVolumeMapper* New();
  /// Standard VTK type information (GetClassName, IsA, SafeDownCast, Superclass).
  vtkTypeMacro(vtkPreIntegratedVolumeMapper, vtkVolumeMapper);
  /// Prints the settings, the last render's statistics and the graphics memory held.
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The values of ClassificationMode.
  enum ClassificationModes
  {
    PreIntegrated = 0,
    PostClassification = 1
  };

  ///@{
  /**
   * PreIntegrated (default): slabs classified by the 2D pre-integration table.
   * PostClassification: one lookup per slice of the opacity-corrected 1D transfer
   * function (the paper's baseline, and how VTK's ray caster classifies).
   */
  /// Sets the classification mode (clamped to PreIntegrated or PostClassification).
  vtkSetClampMacro(ClassificationMode, int, PreIntegrated, PostClassification);
  /// The classification mode (default PreIntegrated).
  vtkGetMacro(ClassificationMode, int);
  /// Sets the classification mode to PreIntegrated.
  void SetClassificationModeToPreIntegrated() { this->SetClassificationMode(PreIntegrated); }
  /// Sets the classification mode to PostClassification.
  void SetClassificationModeToPostClassification()
  {
    this->SetClassificationMode(PostClassification);
  }
  /// "PreIntegrated" or "PostClassification".
  const char* GetClassificationModeAsString();
  ///@}

  ///@{
  /**
   * Distance between slices in world units. <= 0 (the default) is automatic: the
   * smallest voxel spacing in world units (one slice per voxel).
   */
  /// Sets the slice spacing in world units (<= 0: automatic).
  vtkSetMacro(SampleDistance, double);
  /// The slice spacing set (default 0: automatic).
  vtkGetMacro(SampleDistance, double);
  ///@}

  /**
   * The slice spacing used by the last render (after the automatic choice and
   * AutoAdjustSampleDistances); 0 before the first render.
   */
  double GetEffectiveSampleDistance() { return this->EffectiveSampleDistance; }

  ///@{
  /**
   * When on, interactive renders (the volume's allocated render time below one second,
   * i.e. the render window's DesiredUpdateRate above 1, as set by interactors while the
   * user moves the camera) use 2, 4 or 8 times the sample distance, chosen from the
   * measured GPU time of earlier frames to fit the allocated time; still renders use the
   * full quality. The table follows the spacing in use (one cached table per spacing).
   * Default off, as in vtkGPUVolumeRayCastMapper.
   */
  /// Turns the interactive spacing adjustment on or off.
  vtkSetMacro(AutoAdjustSampleDistances, vtkTypeBool);
  /// Whether the interactive spacing adjustment is on (default off).
  vtkGetMacro(AutoAdjustSampleDistances, vtkTypeBool);
  /// AutoAdjustSampleDistancesOn() / AutoAdjustSampleDistancesOff().
  vtkBooleanMacro(AutoAdjustSampleDistances, vtkTypeBool);
  ///@}

  ///@{
  /**
   * When on (default), 8-bit scalars are uploaded as a 16-bit texture holding the same
   * normalised values, so that trilinear interpolation yields fractions of a scalar unit:
   * Mesa's llvmpipe filters 8-bit textures only to whole units, which visibly caps the
   * quality of sharp transfer functions. Costs twice the texture memory (2 bytes/voxel)
   * for 8-bit data. Off: 8-bit textures (1 byte/voxel).
   */
  /// Turns the 16-bit upload of 8-bit scalars on or off.
  vtkSetMacro(PromoteEightBitScalars, vtkTypeBool);
  /// Whether the 16-bit upload of 8-bit scalars is on (default on).
  vtkGetMacro(PromoteEightBitScalars, vtkTypeBool);
  /// PromoteEightBitScalarsOn() / PromoteEightBitScalarsOff().
  vtkBooleanMacro(PromoteEightBitScalars, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Empty-space skipping (default on): the volume is cut into at most 32 x 32 x 32 bricks
   * with the [min, max] of their scalars; bricks where the scalar opacity is zero (and
   * not next to a brick where it is not) are not sliced, when that leaves out more than
   * 15 % of them. The picture is the same; only fewer fragments are drawn.
   * GetLastSkippedBrickFraction() tells the fraction left out by the last render.
   */
  /// Turns empty-space skipping on or off.
  vtkSetMacro(SkipEmptySpace, vtkTypeBool);
  /// Whether empty-space skipping is on (default on).
  vtkGetMacro(SkipEmptySpace, vtkTypeBool);
  /// SkipEmptySpaceOn() / SkipEmptySpaceOff().
  vtkBooleanMacro(SkipEmptySpace, vtkTypeBool);
  /// The fraction of bricks the last render left out (0 when it skipped none).
  double GetLastSkippedBrickFraction() { return this->LastSkippedBrickFraction; }
  ///@}

  ///@{
  /**
   * Back-sample reuse (default on; pre-integrated mode, where the context has
   * GL_EXT_shader_framebuffer_fetch, as Mesa's llvmpipe does): the back scalar of a slab
   * is the front scalar of the slab drawn just before at the same pixel, kept in a
   * second float attachment, so most fragments read the volume texture once instead of
   * twice. Same picture. GetLastReusedBackSamples() tells whether the last render did.
   * Not used when shaded or with a gradient opacity (the back gradient is fetched).
   */
  /// Turns back-sample reuse on or off.
  vtkSetMacro(ReuseBackSamples, vtkTypeBool);
  /// Whether back-sample reuse is on (default on).
  vtkGetMacro(ReuseBackSamples, vtkTypeBool);
  /// ReuseBackSamplesOn() / ReuseBackSamplesOff().
  vtkBooleanMacro(ReuseBackSamples, vtkTypeBool);
  /// Whether the last render reused back samples.
  bool GetLastReusedBackSamples() { return this->LastReusedBackSamples; }
  ///@}

  ///@{
  /**
   * Pre-integrated mode: the number of pre-integrated sub-slabs per slab (default 1).
   * With k > 1 each fragment also reads the scalar at k - 1 points inside its slab and
   * composites k lookups of a table made for d / k, so the scalar is taken as linear
   * over d / k instead of d: the quality of k times as many slices (pre-integration
   * assumes the scalar linear between two samples, which trilinear data is not), at
   * the fragment cost of k - 1 more 3D and k - 1 more 2D fetches, with the slices,
   * rasterisation and blending of d. Ignored in PostClassification mode.
   */
  /// Sets the number of pre-integrated sub-slabs per slab (clamped to [1, 8]).
  vtkSetClampMacro(SamplesPerSlab, int, 1, 8);
  /// The number of pre-integrated sub-slabs per slab (default 1).
  vtkGetMacro(SamplesPerSlab, int);
  ///@}

  /**
   * The internal table filter (its input is a two-value image carrying the data's type
   * and scalar range). Its settings (Method, TableSize, ...) are honoured; its output is
   * the last table computed.
   */
  vtkPreIntegrationTable* GetPreIntegrationTable();

  ///@{
  /**
   * Test observability: how many times the volume texture and a table texture were
   * uploaded, and how many slices the last render drew.
   */
  /// How many times the volume texture was uploaded.
  vtkGetMacro(VolumeUploadCount, int);
  /// How many times a table texture was uploaded.
  vtkGetMacro(TableUploadCount, int);
  /// How many slices the last render drew (0 when it drew none).
  int GetLastNumberOfSlices() { return this->LastNumberOfSlices; }
  ///@}

  ///@{
  /**
   * Bytes the mapper holds in graphics memory (after a render; 0 after
   * ReleaseGraphicsResources): the volume texture (1, 2 or 4 bytes per voxel: 2 for 8-bit
   * data with PromoteEightBitScalars), the table textures (16 N^2 bytes per cached
   * spacing, 16 N for post-classification), and the rest: the float render target (16
   * bytes per viewport pixel, 8 more with back-sample reuse, 4 more with empty-space
   * skipping), the opaque-depth copy (8 bytes per pixel, with opaque geometry only) and
   * the vertex buffers. The gradient texture (6 bytes per voxel: three half floats) is
   * made only when the property shades or has a gradient opacity, and reported apart.
   */
  /// Bytes of the volume texture.
  vtkIdType GetVolumeTextureMemorySize();
  /// Bytes of the cached table textures.
  vtkIdType GetTableTextureMemorySize();
  /// Bytes of the float target, the opaque-depth copy and the vertex buffers.
  vtkIdType GetOtherGraphicsMemorySize();
  /// Bytes of the gradient texture (shading and gradient opacity; 0 when none is made).
  vtkIdType GetGradientTextureMemorySize();
  /// How many times the gradient texture was computed and uploaded (a data change).
  int GetGradientTextureUploadCount();
  ///@}

  ///@{
  /**
   * When on, the mapper checks glGetError after drawing, reports errors with
   * vtkErrorMacro and counts them. Also turned on by the environment variable
   * PREINTEGRATION_CHECK_GL_ERRORS=1. Default off (glGetError stalls some drivers).
   */
  /// Turns the glGetError check after drawing on or off.
  vtkSetMacro(CheckGLErrors, vtkTypeBool);
  /// Whether the glGetError check after drawing is on (default off).
  vtkGetMacro(CheckGLErrors, vtkTypeBool);
  /// CheckGLErrorsOn() / CheckGLErrorsOff().
  vtkBooleanMacro(CheckGLErrors, vtkTypeBool);
  /// How many OpenGL errors the check has reported.
  vtkGetMacro(GLErrorCount, int);
  ///@}

  /**
   * Renders the volume into the renderer (called by VTK during the renderer's volume
   * pass; the render window's context must be an OpenGL 3.2 or later one).
   */
  void Render(vtkRenderer* ren, vtkVolume* vol) override;
  /**
   * Frees the mapper's GL objects if they live in window (its context is made current);
   * a call for another window does nothing, so that its objects are not deleted there.
   * Also called when the window the objects live in is deleted.
   */
  void ReleaseGraphicsResources(vtkWindow* window) override;

protected:
  vtkPreIntegratedVolumeMapper();
  ~vtkPreIntegratedVolumeMapper() override;

  int ClassificationMode = PreIntegrated;
  double SampleDistance = 0.0;
  double EffectiveSampleDistance = 0.0;
  vtkTypeBool AutoAdjustSampleDistances = 0;
  vtkTypeBool CheckGLErrors = 0;
  vtkTypeBool PromoteEightBitScalars = 1;
  vtkTypeBool SkipEmptySpace = 1;
  vtkTypeBool ReuseBackSamples = 1;
  int SamplesPerSlab = 1;
  bool LastReusedBackSamples = false;
  double LastSkippedBrickFraction = 0.0;
  int VolumeUploadCount = 0;
  int TableUploadCount = 0;
  int LastNumberOfSlices = 0;
  int GLErrorCount = 0;

private:
  vtkPreIntegratedVolumeMapper(const vtkPreIntegratedVolumeMapper&) = delete;
  void operator=(const vtkPreIntegratedVolumeMapper&) = delete;

  class vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
