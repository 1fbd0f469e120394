/**
 * @class   vtkPreIntegratedVolumeMapper
 * @brief   Volume rendering by view-aligned 3D-texture slices with pre-integrated
 *          transfer functions (OpenGL 3.2 core).
 *
 * A drop-in vtkVolumeMapper for vtkImageData: it reads the same vtkVolumeProperty as
 * vtkGPUVolumeRayCastMapper / vtkSmartVolumeMapper and takes the same scenes
 * (docs/mapper.md). The scalars are uploaded as a 3D texture in their own type; each frame,
 * planes perpendicular to the view direction (SamplesPerSlab samples of SampleDistance
 * apart, automatic by default: 2 samples per voxel) are intersected with the box on the
 * CPU and drawn front to back. Each fragment is a slab from its slice to the next plane,
 * shortened at the box, opaque geometry and clipping planes; PreIntegrated mode
 * classifies it by vtkPreIntegrationTable's 2D table at (front, back scalar),
 * PostClassification by the opacity-corrected transfer function at the front sample, as
 * VTK's ray caster does.
 *
 * Supported: point and cell scalars of 1-4 components (independent components mixed by
 * VTK 9.1's rule, dependent LA and RGBA, vtkSmartVolumeMapper's vector modes), binary
 * masks, label volumes (nearest or smooth boundaries), the image's and the vtkVolume's
 * matrices, perspective and parallel cameras, the camera inside, opaque geometry,
 * clipping planes (up to 6), cropping regions, the blend modes but slice, shading and
 * gradient opacity (the headlight as the VTK built against), early ray termination,
 * empty-space skipping, volumes beyond one texture in bricks (streamed beyond the
 * resident budget). What is refused or ignored, with an error or one warning, is in
 * docs/mapper.md "Supported, ignored, refused". Builds against VTK 9.1 to 9.7 (the API
 * differences guarded with VTK_VERSION_CHECK).
 *
 * The GL objects live in one render window at a time: moving the mapper to another window
 * releases them in the first. The implementation is split by job into private classes
 * (vtkPreIntegratedVolumeMapperInternals.h): frame set-up, slicing, components, masks,
 * empty space, the slab passes and their shaders, the textures, the float target, the GL
 * resources' lifetime.
 */
#ifndef vtkPreIntegratedVolumeMapper_h
#define vtkPreIntegratedVolumeMapper_h

#include "vtkPreIntegrationModule.h" // For export macro
#include "vtkVersionMacros.h"         // For VTK_VERSION_CHECK (RenderModes)
#include "vtkGPUVolumeRayCastMapper.h"

#include <memory> // For std::unique_ptr

class vtkContourValues;
class vtkImageData;
class vtkMultiVolume;
class vtkOpenGLRenderWindow;
class vtkPreIntegrationTable;
class vtkPreIntegrationComponentRanges;
class vtkRenderWindow;
class vtkRenderer;
class vtkVolume;
class vtkVolumeProperty;
class vtkWindow;

class VTKPREINTEGRATION_EXPORT vtkPreIntegratedVolumeMapper : public vtkGPUVolumeRayCastMapper
{
public:
  /// Creates a mapper with the defaults listed with each setting.
  static vtkPreIntegratedVolumeMapper* New();
  /// Standard VTK type information (GetClassName, IsA, SafeDownCast, Superclass).
  vtkTypeMacro(vtkPreIntegratedVolumeMapper, vtkGPUVolumeRayCastMapper);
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
   * Distance between samples along a ray in world units, as in VTK's ray casters. <= 0
   * (the default) is automatic: the smallest voxel spacing in world units over the
   * automatic samples per voxel, two, or one where the data are smooth enough for the
   * transfer functions that a second sample would not change the picture (one scalar
   * component, composite, unlit, linear interpolation, an RGB colour function; measured
   * per brick from the data's second differences against the functions' slopes:
   * docs/mapper.md "Sampling"). The slices lie SampleDistance x SamplesPerSlab apart (in
   * PostClassification mode every sample is a slice). With LockSampleDistanceToInputSpacing
   * VTK's spacing-adjusted distance is used instead.
   */
  /// (vtkGPUVolumeRayCastMapper's Set/GetSampleDistance; default 0 here: automatic.)
  ///@}

  /**
   * The distance between samples along a ray used by the last render (after the
   * automatic choice and AutoAdjustSampleDistances); 0 before the first render.
   */
  double GetEffectiveSampleDistance() { return this->EffectiveSampleDistance; }
  /**
   * The slice spacing of the last render: GetEffectiveSampleDistance() times
   * GetLastSamplesPerSlab(); 0 before the first render.
   */
  double GetEffectiveSliceSpacing() { return this->EffectiveSliceSpacing; }
  /** The samples per slab of the last render (1 in PostClassification mode). */
  int GetLastSamplesPerSlab() { return this->LastSamplesPerSlab; }

  ///@{
  /**
   * When on, interactive renders (the volume's allocated render time below one second,
   * i.e. the render window's DesiredUpdateRate above 1, as set by interactors while the
   * user moves the camera) use 2, 4 or 8 times the sample distance, chosen from the
   * measured GPU time of earlier frames to fit the allocated time; still renders use the
   * full quality. The table follows the spacing in use (one cached table per spacing).
   * Default off, as in vtkGPUVolumeRayCastMapper.
   */
  /// (vtkGPUVolumeRayCastMapper's AutoAdjustSampleDistances; default off here.)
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
   * 15 % of them, and each pixel's slices are bounded by the nearest and farthest visible
   * brick on its ray where that leaves out at least 10 % of the samples (not on dense
   * data, whose invisible bricks lie scattered between visible ones). The picture is the
   * same; only fewer fragments are drawn. GetLastSkippedBrickFraction() tells the
   * fraction left out by the last render, GetLastRayBounds() whether it bounded the rays.
   */
  /// Turns empty-space skipping on or off.
  vtkSetMacro(SkipEmptySpace, vtkTypeBool);
  /// Whether empty-space skipping is on (default on).
  vtkGetMacro(SkipEmptySpace, vtkTypeBool);
  /// SkipEmptySpaceOn() / SkipEmptySpaceOff().
  vtkBooleanMacro(SkipEmptySpace, vtkTypeBool);
  /// The fraction of bricks the last render left out (0 when it skipped none).
  double GetLastSkippedBrickFraction() { return this->LastSkippedBrickFraction; }
  /// Whether the last render bounded each pixel's slices by the visible bricks.
  bool GetLastRayBounds() { return this->LastRayBounds; }

  /// Smooth label boundaries for a label volume rendered directly (default off): at each
  /// sample the label of the largest trilinear weight of the 8 voxels around it, lit
  /// (ShadeOn, a gradient opacity) by that label's occupancy gradient (docs/mapper.md
  /// "Label volumes"). With a label-map mask, the mask's labels are picked so, and the
  /// input's scalars interpolated as the property says (docs/mapper.md "Masks").
  vtkSetMacro(SmoothLabels, vtkTypeBool);
  /// Whether label boundaries are smooth (default off).
  vtkGetMacro(SmoothLabels, vtkTypeBool);
  /// SmoothLabelsOn() / SmoothLabelsOff().
  vtkBooleanMacro(SmoothLabels, vtkTypeBool);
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
   * Where the slice planes are anchored (default off). Off: half a slab behind the box's
   * nearest corner, z = zTop - (m + 1/2) d. On: on the world origin along the view
   * direction, z = z0 - (k + 1/2) d for integers k, z0 the eye z of the world origin, so
   * that pieces of one volume rendered apart (ParaView's MPI ranks) are cut by the same
   * planes and a slab cut by a piece boundary is the same slab split in two.
   */
  /// Turns the world-anchored slice lattice on or off.
  vtkSetMacro(WorldSliceLattice, vtkTypeBool);
  /// Whether the slice lattice is anchored on the world origin (default off).
  vtkGetMacro(WorldSliceLattice, vtkTypeBool);
  /// WorldSliceLatticeOn() / WorldSliceLatticeOff().
  vtkBooleanMacro(WorldSliceLattice, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Early ray termination (default on; composite and isosurface blend modes, where the
   * context has early fragment tests and a texture barrier, as Mesa's llvmpipe has): the
   * slabs are composited front to back and, every EarlyRayTerminationInterval slices
   * (default 0, automatic: every 8 samples along the ray, i.e. 8 / SamplesPerSlab slices,
   * at least 1), a pass over the viewport marks the pixels whose accumulated opacity has
   * reached EarlyRayTerminationThreshold (default 1 - 1/1024; VTK's ray casters stop at
   * 1 - 1/255, which costs up to 0.2 dB on the quality tests) in a stencil that the
   * following slices test before their shader runs: an opaque pixel costs nothing more.
   * What is left out changes a pixel by less than 1 - threshold of its colour. Not in the
   * maximum, minimum, average and additive modes (no ray of theirs is ever done).
   * Where fewer than 2 % of the sliced pixels became opaque in a frame, the masks cost
   * more than they save: the next 7 frames go without them (the same picture), then it
   * is tried again, at once when the mapper, the property or the data change.
   * GetLastEarlyRayTermination() tells whether the last render terminated rays,
   * GetLastNumberOfTerminationPasses() how many masks it made.
   */
  /// Turns early ray termination on or off.
  vtkSetMacro(EarlyRayTermination, vtkTypeBool);
  /// Whether early ray termination is on (default on).
  vtkGetMacro(EarlyRayTermination, vtkTypeBool);
  /// EarlyRayTerminationOn() / EarlyRayTerminationOff().
  vtkBooleanMacro(EarlyRayTermination, vtkTypeBool);
  /// Sets the slices drawn between two masks of opaque pixels (clamped to [0, 1024]; 0:
  /// automatic, 8 samples' worth).
  vtkSetClampMacro(EarlyRayTerminationInterval, int, 0, 1024);
  /// The slices drawn between two masks of opaque pixels (default 0: automatic).
  vtkGetMacro(EarlyRayTerminationInterval, int);
  /// Sets the accumulated opacity at which a pixel is done (clamped to [0.5, 1]).
  vtkSetClampMacro(EarlyRayTerminationThreshold, double, 0.5, 1.0);
  /// The accumulated opacity at which a pixel is done (default 1 - 1/1024).
  vtkGetMacro(EarlyRayTerminationThreshold, double);
  /// Whether the last render terminated rays.
  bool GetLastEarlyRayTermination() { return this->LastEarlyRayTermination; }
  /// How many masks of opaque pixels the last render made.
  int GetLastNumberOfTerminationPasses() { return this->LastNumberOfTerminationPasses; }
  ///@}

  ///@{
  /**
   * Pre-integrated mode: the number of samples, i.e. pre-integrated sub-slabs, per slab;
   * 0 (the default) is automatic. A slab is then k samples long and each fragment reads
   * the scalar at its k - 1 inner samples too and composites k lookups of the table
   * made for SampleDistance: the same samples along the ray as k times as many slices
   * (the same picture, within 0.5 dB measured), with the slices, rasterisation and
   * blending of 1/k of them (0.53-0.81 of the time measured on llvmpipe). Automatic:
   * the largest k of 8, 4 and 2 that leaves at least 64 slices across the volume
   * (the whole extent's depth along the view), else 1 (docs/decisions.md). Ignored
   * (1) in PostClassification mode.
   */
  /// Sets the samples per slab (clamped to [0, 8]; 0: automatic).
  vtkSetClampMacro(SamplesPerSlab, int, 0, 8);
  /// The samples per slab set (default 0: automatic; GetLastSamplesPerSlab: used).
  vtkGetMacro(SamplesPerSlab, int);
  ///@}

  /// How a shaded pre-integrated (sub-)slab weighs the lighting at its two ends.
  enum SlabLightingType
  {
    AveragedLighting = 0,     ///< front and back 1/2 each (default)
    FrontWeightedLighting = 1 ///< interpolated pre-integrated lighting, front-weighted table
  };

  ///@{
  /**
   * Shaded pre-integrated mode: the lighting at a slab's front and back (VTK's model at
   * each end) weighs its pre-integrated colour either 1/2 each (AveragedLighting, the
   * default) or by the front-weighted table of Lum, Wilson & Ma 2004
   * (FrontWeightedLighting: the lighting taken as linear along the slab, a second table
   * computed beside the first and one more 2D fetch per sub-slab). Measured on the
   * shaded quality scenes, in the mapper and in a float64 emulation of both: at one slice
   * per voxel the averaged weights are 0.05-0.5 dB *better* on sharp transfer functions
   * and equal on smooth ones, at half a voxel and finer the two agree within 0.1 dB; the
   * averaged weights cost less (docs/quality.md). Ignored unshaded, post-classified and
   * in the blend modes other than composite.
   */
  vtkSetClampMacro(SlabLighting, int, AveragedLighting, FrontWeightedLighting);
  vtkGetMacro(SlabLighting, int);
  void SetSlabLightingToAveraged() { this->SetSlabLighting(AveragedLighting); }
  void SetSlabLightingToFrontWeighted() { this->SetSlabLighting(FrontWeightedLighting); }
  ///@}

  /**
   * The internal table filter (its input is a two-value image carrying the data's type
   * and scalar range). Its settings (Method, TableSize, ...) are honoured; its output is
   * the last table computed.
   */
  vtkPreIntegrationTable* GetPreIntegrationTable();
  /// Per-component ranges replacing the data's for several channels (ParaView: global).
  vtkPreIntegrationComponentRanges* GetComponentRanges();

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
  /// Bytes of the volume texture (of all its bricks when bricked).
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
  /// The slab passes' shader programs (one per combination of the settings in their code)
  /// are the mapper's: at most MaximumShaderPrograms (default 24, at least 1), the least
  /// recently used released beyond it (docs/mapper.md "Resources").
  void SetMaximumShaderPrograms(int n);
  int GetMaximumShaderPrograms();
  /// Programs kept now; how many were compiled (each evicted one compiled again counts).
  int GetNumberOfShaderPrograms();
  int GetShaderProgramCompileCount();
  ///@}

  ///@{
  /**
   * Volumes of any size. A volume whose texture would exceed GL_MAX_3D_TEXTURE_SIZE texels
   * along an axis (or MaximumBrickSize, when set), or MaximumGraphicsMemory bytes, is cut
   * into bricks, each its own texture with eight ghost layers of texels on its inner sides,
   * and drawn brick by brick, front to back, into one accumulation target (the same
   * picture: docs/mapper.md, "Volumes of any size"). MaximumGraphicsMemory is the budget
   * of one texture; 0 (the default) takes half the video memory the context reports
   * (GL_NVX_gpu_memory_info, GL_ATI_meminfo), else DefaultGraphicsMemory (512 MiB).
   * Bricks beyond the resident budget (MaxMemoryInBytes x MaxMemoryFraction, as VTK's
   * GPU ray caster reads them) are streamed: uploaded again when drawn, the most
   * recently drawn released first (GetLastNumberOfBrickUploads, GetLastResidentMemory).
   * A budget or size too small for a brick of MinimumBrickIntervals (8) voxels per cut
   * axis is an error (nothing drawn). Changing either re-plans and re-uploads. In bricks
   * the back-sample reuse is off (and the empty-space ray bounds where slabs are cut at
   * the bricks); shading has a gradient texture per brick, a mask a mask texture per
   * brick (streamed with the bricks: as many of its texels resident as the resident
   * budget holds volume texels, a byte each, beyond that budget). After a render,
   * GetNumberOfVolumeBricks() (1: one texture, 0: none) and per brick its texels as an
   * extent of the input (ghosts included) and its bytes.
   */
  static constexpr vtkIdType DefaultGraphicsMemory = vtkIdType(512) * 1024 * 1024;
  /// Sets the budget in bytes of one volume texture (0: automatic).
  vtkSetClampMacro(MaximumGraphicsMemory, vtkIdType, 0, VTK_ID_MAX);
  /// The budget of one volume texture (default 0: automatic).
  vtkGetMacro(MaximumGraphicsMemory, vtkIdType);
  /// The budget the last render used (MaximumGraphicsMemory or the automatic one).
  vtkGetMacro(EffectiveMaximumGraphicsMemory, vtkIdType);
  /// Sets the most texels per axis of a volume texture (0: GL_MAX_3D_TEXTURE_SIZE).
  vtkSetClampMacro(MaximumBrickSize, int, 0, VTK_INT_MAX);
  /// The most texels per axis of a volume texture (default 0: GL_MAX_3D_TEXTURE_SIZE).
  vtkGetMacro(MaximumBrickSize, int);
  /// How many textures the volume is in (1: not bricked; 0: none uploaded).
  int GetNumberOfVolumeBricks();
  /// Brick i's texels as an extent of the input's points (cells); false for no brick i.
  bool GetVolumeBrickExtent(int i, int extent[6]);
  /// Bytes of brick i's texture (0 for no brick i).
  vtkIdType GetVolumeBrickMemorySize(int i);
  /// Whether the last render in bricks drew the same slabs as one texture (its slabs
  /// reach at most 7 voxels, within the ghost texels), rather than cut at the bricks.
  bool GetLastContinuousBricks() { return this->LastContinuousBricks; }
  /// The resident budget of the last render (0: none): MaxMemoryInBytes x MaxMemoryFraction,
  /// or when unset the video memory the context reports times MaxMemoryFraction.
  vtkGetMacro(EffectiveMaxMemoryInBytes, vtkIdType);
  /// Brick textures (volume and mask) uploaded in the last render (0 once all are
  /// resident; streaming: more).
  vtkGetMacro(LastNumberOfBrickUploads, int);
  /// The most bytes of brick textures (volume and gradients) resident in the last render.
  vtkGetMacro(LastResidentMemory, vtkIdType);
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

  ///@{
  /**
   * @name Compatibility with vtkGPUVolumeRayCastMapper / vtkSmartVolumeMapper
   * The part of their API that scripts call, so that this mapper can replace them. Each
   * method has the same name and signature and does the corresponding thing, or is
   * accepted, kept (Get returns what was set, PrintSelf prints it) and has no effect
   * because it does not apply to slicing; where VTK's picture would change with the
   * value set, the first render warns once that it is not applied (never silently). The
   * boolean settings have VTK's On() / Off() forms. docs/mapper.md, "Compatibility with
   * VTK's mappers", lists every method.
   */

  /// The values of RequestedRenderMode and GetLastUsedRenderMode: vtkSmartVolumeMapper's,
  /// which VTK 9.4 renumbered (AnariRenderMode took 4).
  enum RenderModes
  {
    DefaultRenderMode = 0,
    RayCastRenderMode = 1,
    GPURenderMode = 2,
    OSPRayRenderMode = 3,
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 4, 0)
    AnariRenderMode = 4,
    UndefinedRenderMode = 5,
    InvalidRenderMode = 6
#else
    UndefinedRenderMode = 4,
    InvalidRenderMode = 5
#endif
  };
  /// The values of LowResMode (vtkSmartVolumeMapper's, VTK 9.3 on).
  enum LowResModeType { LowResModeDisabled = 0, LowResModeResample = 1 };
  /// The values of VectorMode (vtkSmartVolumeMapper's).
  enum VectorModeType { DISABLED = -1, MAGNITUDE = 0, COMPONENT = 1 };

  /**
   * 1 when this mapper can render with window and property: an OpenGL 3.2 (core) or later
   * context (a window not yet initialised is probed with SupportsOpenGL, untouched) and,
   * with an input (updated to know), scalars it renders with property and the vector
   * mode (docs/mapper.md "Components"). 0 otherwise. Shading, blend and gradient settings
   * never make it 0: what is not supported is warned at render time.
   */
  int IsRenderSupported(vtkRenderWindow* window, vtkVolumeProperty* property) override;

  /// vtkSmartVolumeMapper: sets the requested render mode (Default, RayCast, GPU, OSPRay or,
  /// VTK 9.4 on, Anari; other values are refused with an error). This mapper always renders
  /// with OpenGL: RayCast, OSPRay and Anari are warned once at render time, render as GPU.
  void SetRequestedRenderMode(int mode);
  /// Requests DefaultRenderMode.
  void SetRequestedRenderModeToDefault() { this->SetRequestedRenderMode(DefaultRenderMode); }
  /// Requests RayCastRenderMode (software in VTK; OpenGL here, with a warning).
  void SetRequestedRenderModeToRayCast() { this->SetRequestedRenderMode(RayCastRenderMode); }
  /// Requests GPURenderMode (what this mapper does).
  void SetRequestedRenderModeToGPU() { this->SetRequestedRenderMode(GPURenderMode); }
  /// Requests OSPRayRenderMode (OpenGL here, with a warning).
  void SetRequestedRenderModeToOSPRay() { this->SetRequestedRenderMode(OSPRayRenderMode); }
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 4, 0)
  /// Requests AnariRenderMode (OpenGL here, with a warning).
  void SetRequestedRenderModeToAnari() { this->SetRequestedRenderMode(AnariRenderMode); }
#endif
  /// The requested render mode (default DefaultRenderMode).
  vtkGetMacro(RequestedRenderMode, int);
  /// UndefinedRenderMode before the first render, GPURenderMode after a render that
  /// drew the volume, InvalidRenderMode after one that refused it (as vtkSmartVolumeMapper).
  int GetLastUsedRenderMode() { return this->LastUsedRenderMode; }

  /// vtkGPUVolumeRayCastMapper's settings, stored there: UseJittering (not applicable,
  /// a one-time warning), LockSampleDistanceToInputSpacing (the slice spacing is VTK's
  /// spacing-adjusted distance), Image/Minimum/MaximumImageSampleDistance (every pixel is
  /// drawn; a value other than 1 warns once), FinalColorWindow/Level (applied as VTK does:
  /// rgb' = rgb / W + (0.5 - L / W) alpha), MaxMemoryInBytes (the resident budget of the
  /// bricks, with MaxMemoryFraction; default 0 here: the memory the context reports) and
  /// ReportProgress (no effect).
  /// vtkOpenGLGPUVolumeRayCastMapper's texture partitions: kept, no effect (one texture).
  void SetPartitions(unsigned short x, unsigned short y, unsigned short z);
  /// The partitions set (default 1, 1, 1).
  vtkGetVector3Macro(Partitions, int);
  /// The image reduction of the last render: always 1, 1, 1 (every pixel is drawn).
  void GetReductionRatio(double ratio[3]) override;

  /// vtkSmartVolumeMapper: the interactive threshold. A render is interactive when the
  /// volume's allocated render time is below 1 / InteractiveUpdateRate seconds (default
  /// 1: below 1 s); AutoAdjustSampleDistances coarsens interactive renders only.
  vtkSetClampMacro(InteractiveUpdateRate, double, 1.0e-10, 1.0e10);
  /// The interactive update rate (default 1).
  vtkGetMacro(InteractiveUpdateRate, double);
  /// vtkSmartVolumeMapper: coarser sampling in interactive renders. Here the same as
  /// AutoAdjustSampleDistances (either turns the interactive slice spacing on). Default off.
  vtkSetClampMacro(InteractiveAdjustSampleDistances, vtkTypeBool, 0, 1);
  /// Whether the interactive adjustment was requested (default off).
  vtkGetMacro(InteractiveAdjustSampleDistances, vtkTypeBool);
  vtkBooleanMacro(InteractiveAdjustSampleDistances, vtkTypeBool);
  /// vtkSmartVolumeMapper's resampling filter interpolation (used when it downsamples the
  /// data): kept, no effect (never resampled). Default cubic, as in VTK. The volume
  /// property's InterpolationType is what samples the volume.
  vtkSetClampMacro(InterpolationMode, int, VTK_NEAREST_INTERPOLATION, VTK_CUBIC_INTERPOLATION);
  /// The interpolation mode set (default VTK_CUBIC_INTERPOLATION).
  vtkGetMacro(InterpolationMode, int);
  /// SetInterpolationMode(VTK_NEAREST_INTERPOLATION).
  void SetInterpolationModeToNearestNeighbor()
  {
    this->SetInterpolationMode(VTK_NEAREST_INTERPOLATION);
  }
  /// SetInterpolationMode(VTK_LINEAR_INTERPOLATION).
  void SetInterpolationModeToLinear() { this->SetInterpolationMode(VTK_LINEAR_INTERPOLATION); }
  /// SetInterpolationMode(VTK_CUBIC_INTERPOLATION).
  void SetInterpolationModeToCubic() { this->SetInterpolationMode(VTK_CUBIC_INTERPOLATION); }
  /// vtkSmartVolumeMapper: multi-component scalars as they are (DISABLED, the default),
  /// by magnitude (MAGNITUDE) or by one component (COMPONENT) as vtkSmartVolumeMapper
  /// renders them, the property unchanged (docs/mapper.md "Components").
  void SetVectorMode(int mode);
  /// The vector mode set (default DISABLED).
  vtkGetMacro(VectorMode, int);
  /// The component of COMPONENT mode (clamped to [0, 3]); see SetVectorMode.
  vtkSetClampMacro(VectorComponent, int, 0, 3);
  /// The vector component set (default 0).
  vtkGetMacro(VectorComponent, int);

  /// UseDepthPass (VTK's isosurface depth pass: not applicable, a one-time warning) and its
  /// contour values are vtkGPUVolumeRayCastMapper's (SetDepthPassContourValues its own from
  /// VTK 9.6; here before: keeps the object given).
#if VTK_VERSION_NUMBER < VTK_VERSION_CHECK(9, 6, 0)
  void SetDepthPassContourValues(vtkContourValues* values);
#endif

  /// vtkSmartVolumeMapper's LowResModeResample (VTK 9.3 on; resamples a volume beyond the
  /// memory budget): not applied, bricks draw it whole. Kept; Resample: a one-time warning.
  vtkSetClampMacro(LowResMode, int, LowResModeDisabled, LowResModeResample);
  /// The low-resolution mode set (default LowResModeDisabled).
  vtkGetMacro(LowResMode, int);

  /// RenderToImage (not supported: drawn into the window, a one-time warning),
  /// DepthImageScalarType and ClampDepthToBackface (no effect) are vtkGPUVolumeRayCastMapper's.
  /// RenderToImage's depth image: not supported; an error, and image is emptied.
  void GetDepthImage(vtkImageData* image) override;
  /// RenderToImage's colour image: not supported; an error, and image is emptied.
  void GetColorImage(vtkImageData* image) override;

  /// vtkGPUVolumeRayCastMapper's MaskInput, MaskType, MaskBlendFactor: BinaryMaskType, the
  /// volume invisible where the mask is 0 or below; LabelMapMaskType, each label's
  /// vtkVolumeProperty functions blended by MaskBlendFactor (nearest, of the volume's size:
  /// docs/mapper.md "Masks"). ColorRangeType and the other range types: SCALAR is what this
  /// mapper does; NATIVE warns once (it differs only where a function does not clamp
  /// outside its range). Transfer2DYAxisArray: no effect (no 2D transfer functions).


#if VTK_VERSION_NUMBER < VTK_VERSION_CHECK(9, 2, 0)
  /// VTK 9.2's GlobalIlluminationReach (no effect) and VolumetricScatteringBlending (not
  /// supported; above 0 shaded: a one-time warning), the base class's from 9.2.
  vtkSetClampMacro(GlobalIlluminationReach, float, 0.0f, 1.0f);
  vtkGetMacro(GlobalIlluminationReach, float);
  vtkSetClampMacro(VolumetricScatteringBlending, float, 0.0f, 2.0f);
  vtkGetMacro(VolumetricScatteringBlending, float);
#endif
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

  /// As vtkGPUVolumeRayCastMapper's (the port joins the inputs of a vtkMultiVolume), but a
  /// port set to nullptr leaves them (VTK 9.1 would dereference its missing data).
  void SetInputConnection(int port, vtkAlgorithmOutput* input) override;
  void SetInputConnection(vtkAlgorithmOutput* input) override
  {
    this->SetInputConnection(0, input);
  }

protected:
  vtkPreIntegratedVolumeMapper();
  ~vtkPreIntegratedVolumeMapper() override;

  int ClassificationMode = PreIntegrated;
  double EffectiveSampleDistance = 0.0;
  double EffectiveSliceSpacing = 0.0;
  int LastSamplesPerSlab = 0;
  vtkTypeBool CheckGLErrors = 0;
  vtkTypeBool PromoteEightBitScalars = 1;
  vtkTypeBool SkipEmptySpace = 1;
  vtkTypeBool SmoothLabels = 0;
  vtkTypeBool ReuseBackSamples = 1;
  vtkTypeBool WorldSliceLattice = 0;
  int SamplesPerSlab = 0;
  int SlabLighting = AveragedLighting;
  vtkTypeBool EarlyRayTermination = 1;
  int EarlyRayTerminationInterval = 0;
  double EarlyRayTerminationThreshold = 1.0 - 1.0 / 1024.0;
  bool LastEarlyRayTermination = false;
  int LastNumberOfTerminationPasses = 0;
  bool LastReusedBackSamples = false;
  double LastSkippedBrickFraction = 0.0;
  bool LastRayBounds = false;
  int VolumeUploadCount = 0;
  int TableUploadCount = 0;
  int LastNumberOfSlices = 0;
  int GLErrorCount = 0;
  vtkIdType MaximumGraphicsMemory = 0;
  vtkIdType EffectiveMaximumGraphicsMemory = 0;
  vtkIdType EffectiveMaxMemoryInBytes = 0;
  vtkIdType LastResidentMemory = 0;
  int LastNumberOfBrickUploads = 0;
  int MaximumBrickSize = 0;
  bool LastContinuousBricks = false;

  // Compatibility with vtkGPUVolumeRayCastMapper / vtkSmartVolumeMapper (implemented in
  // vtkPreIntegratedVolumeMapperCompatibility.cxx).
  int RequestedRenderMode = DefaultRenderMode;
  int LastUsedRenderMode = UndefinedRenderMode;
  int Partitions[3] = { 1, 1, 1 };
  double InteractiveUpdateRate = 1.0;
  vtkTypeBool InteractiveAdjustSampleDistances = 0;
  int InterpolationMode = VTK_CUBIC_INTERPOLATION;
  int VectorMode = DISABLED;
  int VectorComponent = 0;
  int LowResMode = LowResModeDisabled;
#if VTK_VERSION_NUMBER < VTK_VERSION_CHECK(9, 2, 0)
  float GlobalIlluminationReach = 0.0f;
  float VolumetricScatteringBlending = 0.0f;
#endif

  // Whether the level of detail applies (AutoAdjust or InteractiveAdjustSampleDistances),
  // and whether a render with this allocated time is an interactive one.
  bool AdjustsSampleDistances() const;
  bool IsInteractiveRender(double allocatedRenderTime) const;
  // The slice spacing requested before the automatic choice: SampleDistance, or VTK's
  // spacing-adjusted distance with LockSampleDistanceToInputSpacing.
  double GetRequestedSampleDistance(vtkImageData* image);
  // Render's compatibility checks: the one-time warnings of the settings above and of the
  // volume's shader replacements (before the draw); the memory note (after it).
  void WarnAboutCompatibility(vtkRenderer* ren, vtkVolume* vol);
  void WarnAboutMemory();
  // PrintSelf's part for the settings above.
  void PrintCompatibility(ostream& os, vtkIndent indent);

  // Render's part for a vtkMultiVolume of several ports (docs/mapper.md "Intersecting
  // volumes"); Render has made win current and attached.
  void RenderMultiVolume(vtkRenderer* ren, vtkOpenGLRenderWindow* win, vtkMultiVolume* multi);
  // With CheckGLErrors: the GL errors so far cleared (report false), or reported and counted.
  void CheckErrors(bool report);

  // vtkGPUVolumeRayCastMapper's ray-casting steps: not used (Render draws the slabs).
  void PreRender(vtkRenderer*, vtkVolume*, double[6], double[2], int, unsigned int) override {}
  void RenderBlock(vtkRenderer*, vtkVolume*, unsigned int) override {}
  void PostRender(vtkRenderer*, int) override {}

private:
  vtkPreIntegratedVolumeMapper(const vtkPreIntegratedVolumeMapper&) = delete;
  void operator=(const vtkPreIntegratedVolumeMapper&) = delete;

  class vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
