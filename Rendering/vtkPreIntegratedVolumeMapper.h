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
 * cropping with VTK_CROP_SUBVOLUME flags. Not supported (warned once and ignored): other
 * cropping flags, blend modes other than composite, shading and gradient opacity.
 * Refused with an error: no input, no scalars, more than one component, NaN or infinite
 * scalars, dimensions over GL_MAX_3D_TEXTURE_SIZE, OpenGL older than 3.2.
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
  static vtkPreIntegratedVolumeMapper* New();
  vtkTypeMacro(vtkPreIntegratedVolumeMapper, vtkVolumeMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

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
  vtkSetClampMacro(ClassificationMode, int, PreIntegrated, PostClassification);
  vtkGetMacro(ClassificationMode, int);
  void SetClassificationModeToPreIntegrated() { this->SetClassificationMode(PreIntegrated); }
  void SetClassificationModeToPostClassification()
  {
    this->SetClassificationMode(PostClassification);
  }
  const char* GetClassificationModeAsString();
  ///@}

  ///@{
  /**
   * Distance between slices in world units. <= 0 (the default) is automatic: the
   * smallest voxel spacing in world units (one slice per voxel).
   */
  vtkSetMacro(SampleDistance, double);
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
  vtkSetMacro(AutoAdjustSampleDistances, vtkTypeBool);
  vtkGetMacro(AutoAdjustSampleDistances, vtkTypeBool);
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
  vtkSetMacro(PromoteEightBitScalars, vtkTypeBool);
  vtkGetMacro(PromoteEightBitScalars, vtkTypeBool);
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
  vtkSetMacro(SkipEmptySpace, vtkTypeBool);
  vtkGetMacro(SkipEmptySpace, vtkTypeBool);
  vtkBooleanMacro(SkipEmptySpace, vtkTypeBool);
  double GetLastSkippedBrickFraction() { return this->LastSkippedBrickFraction; }
  ///@}

  ///@{
  /**
   * Back-sample reuse (default on; pre-integrated mode, where the context has
   * GL_EXT_shader_framebuffer_fetch, as Mesa's llvmpipe does): the back scalar of a slab
   * is the front scalar of the slab drawn just before at the same pixel, kept in a
   * second float attachment, so most fragments read the volume texture once instead of
   * twice. Same picture. GetLastReusedBackSamples() tells whether the last render did.
   */
  vtkSetMacro(ReuseBackSamples, vtkTypeBool);
  vtkGetMacro(ReuseBackSamples, vtkTypeBool);
  vtkBooleanMacro(ReuseBackSamples, vtkTypeBool);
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
  vtkSetClampMacro(SamplesPerSlab, int, 1, 8);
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
  vtkGetMacro(VolumeUploadCount, int);
  vtkGetMacro(TableUploadCount, int);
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
   * the vertex buffers.
   */
  vtkIdType GetVolumeTextureMemorySize();
  vtkIdType GetTableTextureMemorySize();
  vtkIdType GetOtherGraphicsMemorySize();
  ///@}

  ///@{
  /**
   * When on, the mapper checks glGetError after drawing, reports errors with
   * vtkErrorMacro and counts them. Also turned on by the environment variable
   * PREINTEGRATION_CHECK_GL_ERRORS=1. Default off (glGetError stalls some drivers).
   */
  vtkSetMacro(CheckGLErrors, vtkTypeBool);
  vtkGetMacro(CheckGLErrors, vtkTypeBool);
  vtkBooleanMacro(CheckGLErrors, vtkTypeBool);
  vtkGetMacro(GLErrorCount, int);
  ///@}

  void Render(vtkRenderer* ren, vtkVolume* vol) override;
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
