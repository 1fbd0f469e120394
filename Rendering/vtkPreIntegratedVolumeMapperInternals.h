/**
 * @file    vtkPreIntegratedVolumeMapperInternals.h
 * @brief   The declaration of vtkPreIntegratedVolumeMapper::vtkInternals (private header),
 *          shared by the mapper's source files.
 *
 * vtkInternals holds the mapper's state between renders: the helper objects, each owning
 * one job (the volume texture, the table textures, the opaque-depth copy, the
 * accumulation target, the empty-space bounds, the slab passes), the window the GL
 * objects live in, and what was uploaded. Its member functions are defined by job:
 * - vtkPreIntegratedVolumeMapperFrame.cxx: input validation, volume upload and the
 *   per-frame set-up (matrices, box, cropping, clipping planes, viewport);
 *   the shading set-up is vtkPreIntegrationShading's (called from Render);
 * - vtkPreIntegratedVolumeMapperSampling.cxx: the frame's sample distance (automatic
 *   samples per voxel, level of detail) and samples per slab;
 * - vtkPreIntegratedVolumeMapperDraw.cxx: one frame's draw (empty space, slicing, GL
 *   state, the passes, brick by brick for a volume in bricks, the composite);
 * - vtkPreIntegratedVolumeMapperResources.cxx: the GL objects' lifetime (release, drop,
 *   the window's DeleteEvent) and the context's extensions.
 * Only the mapper's source files include it.
 */
#ifndef vtkPreIntegratedVolumeMapperInternals_h
#define vtkPreIntegratedVolumeMapperInternals_h

#include "vtkPreIntegratedVolumeMapper.h"

#include "vtkCallbackCommand.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPreIntegrationAccumulationBuffer.h"
#include "vtkPreIntegrationBlendModes.h"
#include "vtkPreIntegrationComponentRanges.h"
#include "vtkPreIntegrationComponentTables.h"
#include "vtkPreIntegrationComponents.h"
#include "vtkPreIntegrationDepthCopy.h"
#include "vtkPreIntegrationEmptySpace.h"
#include "vtkPreIntegrationSampling.h"
#include "vtkPreIntegrationFrame.h"
#include "vtkPreIntegrationLabelMap.h"
#include "vtkPreIntegrationMask.h"
#include "vtkPreIntegrationMultiVolume.h"
#include "vtkPreIntegrationMultiVolumeBounds.h"
#include "vtkPreIntegrationMultiVolumeSpace.h"
#include "vtkPreIntegrationShading.h"
#include "vtkPreIntegrationSlabPasses.h"
#include "vtkPreIntegrationTable.h"
#include "vtkPreIntegrationTableTextures.h"
#include "vtkPreIntegrationVolumeBricks.h"
#include "vtkPreIntegrationVolumeTexture.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h" // vtkPreIntegrationDepthCopy::GetTexture converts
#include "vtkTimeStamp.h"
#include "vtkWeakPointer.h"

#include <functional>
#include <set>
#include <string>
#include <vector>

class vtkDataArray;
class vtkMultiVolume;

class vtkPreIntegratedVolumeMapper::vtkInternals
{
public:
  vtkNew<vtkPreIntegrationTable> Table;
  vtkNew<vtkPreIntegrationComponentRanges> ComponentRanges; // GetComponentRanges
  vtkNew<vtkImageData> RangeProxy; // two points [lo, hi] in the texture's type
  vtkPreIntegrationVolumeTexture Volume; // the volume in one texture, or
  vtkPreIntegrationVolumeBricks Bricks;  // cut into bricks (then Volume holds none)
  vtkPreIntegrationTableTextures Tables;
  vtkPreIntegrationDepthCopy Depth;
  vtkPreIntegrationAccumulationBuffer Accumulation;
  vtkPreIntegrationEmptySpace EmptySpace; // the bricks and the ray bounds
  vtkPreIntegrationSampling Sampling;     // the automatic samples per voxel
  vtkPreIntegrationSlabPasses Slabs;      // the slice geometry and its passes
  vtkPreIntegrationBlendModes Blend;      // maximum, minimum, average, additive
  vtkPreIntegrationShading Shading;       // gradient texture, gradient opacity, lights
  vtkPreIntegrationComponents Components; // a multi-component input as one scalar
  vtkPreIntegrationComponentTables ComponentTables; // mixed components' tables
  vtkPreIntegrationMask Mask;                       // a mask input's texture
  vtkPreIntegrationLabelMap LabelMap; // a label map's tables (LabelTables: this frame's)
  vtkTextureObject* LabelTables = nullptr;
  vtkTextureObject* LabelGradients = nullptr; // its labels' gradient opacities, this frame's
  // A label map's textures for this frame: every label's table over the main table's
  // range and size (layer 0 the main's), and the labels' gradient opacities; false with
  // error. Without a label map, none.
  bool UpdateLabelTextures(vtkOpenGLRenderWindow* win, vtkPreIntegrationTable* table,
    const vtkPreIntegrationInputInfo& info, const vtkPreIntegrationTableTextures::Entry& main,
    int mode, double distance, int& uploads, std::string& error);
  vtkPreIntegrationMultiVolume Multi;               // a vtkMultiVolume's ports
  vtkPreIntegrationMultiVolumeSpace MultiSpace;     // ... and their visible bricks
  vtkPreIntegrationMultiVolumeBounds MultiBounds;   // ... their per-pixel ray bounds
  int MultiLevel = 0; // the level of detail of its last frame
  vtkWeakPointer<vtkOpenGLRenderWindow> Window; // the context holding our GL objects
  bool HasGLObjects = false;                    // made in Window since the last release
  vtkSmartPointer<vtkCallbackCommand> WindowObserver; // DeleteEvent of Window
  unsigned long WindowObserverTag = 0;

  // What the volume texture holds.
  vtkDataArray* UploadedArray = nullptr;
  int UploadedChannels = 0; // mixed components: the bit of each channel's component
  int UploadedSize[3] = { 0, 0, 0 };
  int UploadedExtent[6] = { 0, 0, 0, 0, 0, 0 };
  bool UploadedPromoted = false;
  int UploadedMaxAxis = 0;        // the per-axis texel limit of the plan uploaded
  vtkIdType UploadedMaxBytes = 0; // and its budget per texture
  vtkIdType UploadedResident = 0; // and the resident budget
  vtkTimeStamp UploadTime;
  // The budget per texture when MaximumGraphicsMemory is 0 (asked once per window; 0:
  // not asked yet).
  vtkIdType AutomaticMaxBytes = 0;
  vtkIdType ReportedVideoMemory = 0; // bytes the context reports (0: none)
  vtkIdType QueryGraphicsMemory();
  // The resident budget (MaxMemoryInBytes x MaxMemoryFraction, or the reported video
  // memory times the fraction; 0: no limit).
  vtkIdType ResidentBudget(vtkPreIntegratedVolumeMapper* self);

  // Whether the volume is drawn in bricks; the texel value scale and scalar range of the
  // uploaded volume, one texture or bricks.
  bool IsBricked() const { return this->Bricks.GetNumberOfBricks() > 0; }
  double GetValueScale() const
  {
    return this->IsBricked() ? this->Bricks.GetValueScale() : this->Volume.GetValueScale();
  }
  const double* GetScalarRange() const
  {
    return this->IsBricked() ? this->Bricks.GetScalarRange() : this->Volume.GetScalarRange();
  }
  // Several channels: the texture that knows their ranges (a brick's: the whole volume's).
  const vtkPreIntegrationVolumeTexture& ChannelTexture() const
  {
    return this->IsBricked() ? this->Bricks.GetBrickTexture(0) : this->Volume;
  }
  const double* GetComponentRange(int k) const
  {
    return this->ChannelTexture().GetComponentRange(k);
  }

  // AutoAdjustSampleDistances: estimated full-quality draw time in seconds.
  double FullQualitySeconds = -1.0;

  std::set<std::string> Warned;

  void WarnOnce(vtkPreIntegratedVolumeMapper* self, const std::string& msg)
  {
    if (this->Warned.insert(msg).second)
    {
      vtkWarningWithObjectMacro(self, << msg);
    }
  }

  // --- Resources (vtkPreIntegratedVolumeMapperResources.cxx) ---

  // Makes win the window of our GL objects (releasing them in the old one) and watches it.
  void Attach(vtkPreIntegratedVolumeMapper* self, vtkOpenGLRenderWindow* win);
  // Frees every GL object in w's context (current).
  void Release(vtkWindow* w);
  // Frees what only a single volume draws with (its textures, tables, masks, shading,
  // empty-space surface): the vtkMultiVolume path keeps one path's GL objects at a time.
  void ReleaseSingleVolume(vtkWindow* w);
  // Forgets every GL object without a GL call: their window's context is gone.
  void Drop();
  // Watches win's DeleteEvent (releases there, its context still alive).
  void Watch(vtkPreIntegratedVolumeMapper* self, vtkOpenGLRenderWindow* win);
  void Unwatch();
  // Bytes of the accumulation target, the depth copy and the vertex buffers.
  vtkIdType GetOtherMemorySize() const;

  // Whether the context offers what the back-sample reuse needs, and what the
  // empty-space bounds need (asked once per window).
  // And what early ray termination needs (early fragment tests; framebuffer fetch or a
  // texture barrier).
  int FramebufferFetch = -1;
  int StencilExport = -1;
  int Termination = -1;
  void QueryExtensions();
  bool SupportsFramebufferFetch();
  bool SupportsBounds();
  bool SupportsTermination();
  // Early ray termination rests where almost no ray ends: after a frame in which fewer
  // than TerminationMinimumOpaque of the sliced pixels became opaque, the next
  // TerminationRestFrames frames draw no masks (TerminationWanted); a change of the
  // mapper, property or data cuts a rest to TerminationRestAfterChange frames.
  static constexpr int TerminationRestFrames = 7;
  static constexpr int TerminationRestAfterChange = 3;
  static constexpr int SamplesPerTerminationMask = 8; // automatic EarlyRayTerminationInterval
  static constexpr double TerminationMinimumOpaque = 0.02;
  int TerminationRest = 0;         // frames left to rest
  bool TerminationPending = false; // the last frame counted its opaque pixels, unread
  vtkMTimeType TerminationKey = 0; // the mapper's, property's and data's MTime then
  // The shading's textures for brick i (its gradient per channel, where textures).
  void SetBrickGradients(const vtkPreIntegrationFrame& brick, int i, bool textures);
  // Whether the per-pixel ray bounds pay for a frame of slices (saving: the estimate of the
  // samples they leave out, asked only when the slices are enough), and which can be drawn.
  static void ChooseRayBounds(const vtkPreIntegrationFrame& frame, int slices,
    const std::function<double()>& saving, bool& nearBound, bool& farBound);
  bool TerminationWanted(vtkPreIntegratedVolumeMapper* self, vtkOpenGLRenderWindow* win,
    const vtkPreIntegrationInputInfo& info);

  // --- Frame set-up (vtkPreIntegratedVolumeMapperFrame.cxx) ---

  bool ValidateInput(vtkPreIntegratedVolumeMapper* self, vtkOpenGLRenderWindow* win,
    vtkVolume* vol, vtkPreIntegrationInputInfo& info);
  bool UpdateVolume(vtkPreIntegratedVolumeMapper* self, vtkOpenGLRenderWindow* win,
    const vtkPreIntegrationInputInfo& info);
  // The table filter's range input after an upload (the volume's type and range).
  bool UpdateRange();
  // The mask's texture (released without a mask); false with error.
  // The mask's rules (an error where it cannot be applied); info.Mask, info.LabelMap.
  bool ValidateMask(
    vtkPreIntegratedVolumeMapper* self, vtkVolume* vol, vtkPreIntegrationInputInfo& info);
  bool UpdateMask(vtkPreIntegratedVolumeMapper* self, vtkOpenGLRenderWindow* win,
    const vtkPreIntegrationInputInfo& info);
  // The shading's set-up (vtkPreIntegrationShading::Prepare), with a gradient texture per
  // brick for a volume in bricks; false with error on failure.
  bool PrepareShading(vtkPreIntegratedVolumeMapper* self, vtkOpenGLRenderWindow* win,
    vtkRenderer* ren, const vtkPreIntegrationInputInfo& info,
    const vtkPreIntegrationFrame& frame, std::string& error);
  // The frame's matrices, box, spacing, clipping planes and viewport; false when the box
  // is cropped away.
  bool SetupFrame(vtkPreIntegratedVolumeMapper* self, vtkRenderer* ren, vtkVolume* vol,
    const vtkPreIntegrationInputInfo& info, vtkPreIntegrationFrame& frame);

  // --- vtkMultiVolume (vtkPreIntegratedVolumeMapperMultiVolume.cxx) ---

  // Validates, uploads, sets up and draws mv's ports in one pass of the union box's slabs.
  void RenderMultiVolume(vtkPreIntegratedVolumeMapper* self, vtkOpenGLRenderWindow* win,
    vtkRenderer* ren, vtkMultiVolume* mv);

  // --- Draw (vtkPreIntegratedVolumeMapperDraw.cxx) ---

  void Draw(vtkPreIntegratedVolumeMapper* self, vtkOpenGLRenderWindow* win,
    const vtkPreIntegrationInputInfo& info, const vtkPreIntegrationFrame& frame,
    const vtkPreIntegrationTableTextures::Entry& table);

private:
  // Draw's second half: the GL state, the accumulation target, the bounds, the passes and
  // the composite (the state is restored on return).
  void DrawSlabs(vtkPreIntegratedVolumeMapper* self, vtkOpenGLRenderWindow* win,
    const vtkPreIntegrationInputInfo& info, const vtkPreIntegrationFrame& frame,
    const vtkPreIntegrationTableTextures::Entry& table,
    const vtkPreIntegrationSlabPasses::Geometry& geometry, bool skip, bool reuse,
    bool nearBound, bool farBound, bool terminate);
  // DrawSlabs' texture units: bound before the passes (returns the front-weighted table
  // where the shading uses it), released after.
  vtkTextureObject* ActivateTextures(vtkPreIntegratedVolumeMapper* self,
    const vtkPreIntegrationInputInfo& info, const vtkPreIntegrationFrame& frame,
    const vtkPreIntegrationTableTextures::Entry& table, vtkTextureObject* volume);
  // The bricks in order (front to back: Bricks.Order), each with its frame, geometry and
  // texture (the passes' parameters p otherwise set); the slices drawn, -1 after an error.
  int DrawBricks(vtkPreIntegratedVolumeMapper* self, vtkOpenGLRenderWindow* win,
    const vtkPreIntegrationInputInfo& info, const vtkPreIntegrationFrame& frame,
    const std::vector<int>& order, vtkPreIntegrationSlabPasses::Parameters& p);
  void DeactivateTextures(const vtkPreIntegrationFrame& frame,
    const vtkPreIntegrationTableTextures::Entry& table,
    const vtkPreIntegrationSlabPasses::Parameters& p);

  // Empty-space skipping's sub-box for the bricks (index coordinates), when it applies.
  bool BrickSubBox = false;
  double BrickSubLo[3], BrickSubHi[3];

  // The blend modes' scalar range (VTK's normalized scalar) and the passes' parameters.
  double BlendScalarRange[2] = { 0.0, 1.0 };
  const double* BlendRange();
  // Empty-space skipping's channels (one scalar's, mixed or dependent components'); their
  // count.
  int SkipChannels(const vtkPreIntegrationInputInfo& info,
    const vtkPreIntegrationTableTextures::Entry& table, vtkPreIntegrationEmptySpace::Channel* out);
  // Mixed components: their tables (activated), table coordinates and weights.
  void SetComponentParameters(
    const vtkPreIntegrationInputInfo& info, vtkPreIntegrationSlabPasses::Parameters& p);
  void SetBlendParameters(vtkPreIntegratedVolumeMapper* self,
    const vtkPreIntegrationInputInfo& info, const vtkPreIntegrationFrame& frame,
    vtkPreIntegrationSlabPasses::Parameters& p);

  // SetupFrame's steps. The matrices: index -> world, world -> eye -> clip.
  void SetupMatrices(vtkRenderer* ren, vtkVolume* vol, const vtkPreIntegrationInputInfo& info,
    vtkPreIntegrationFrame& frame, vtkMatrix4x4* indexToWorld, vtkMatrix4x4* eyeToClip);
  // The (cropped) box and index -> texture; false when cropped away.
  bool SetupBox(vtkPreIntegratedVolumeMapper* self, const vtkPreIntegrationInputInfo& info,
    vtkPreIntegrationFrame& frame, vtkMatrix4x4* indexToTex);
  // Cropping: VTK_CROP_SUBVOLUME crops the box's index range; any other region mask
  // sets the frame's cropping mask and planes (the shader's region test).
  void Crop(vtkPreIntegratedVolumeMapper* self, const vtkPreIntegrationInputInfo& info,
    vtkPreIntegrationFrame& frame, double boxLo[3], double boxHi[3]);
  // The sample distance, samples per slab and slice spacing (automatic, level of detail,
  // slice cap).
  void SetupSpacing(vtkPreIntegratedVolumeMapper* self, vtkVolume* vol,
    const vtkPreIntegrationInputInfo& info, vtkMatrix4x4* indexToWorld,
    vtkPreIntegrationFrame& frame);
  // The level of detail of this render: its spacing is 2^level times the full one.
  int LevelOfDetail(vtkPreIntegratedVolumeMapper* self, vtkVolume* vol);
  // The automatic samples per voxel (1 or 2, vtkPreIntegrationSampling) for this input.
  int AutomaticSamplesPerVoxel(
    vtkPreIntegratedVolumeMapper* self, const vtkPreIntegrationInputInfo& info);
  // Automatic SamplesPerSlab at sample distance d: 8, 4, 2 or 1.
  int AutomaticSamplesPerSlab(
    vtkPreIntegratedVolumeMapper* self, const vtkPreIntegrationFrame& frame, double d);
  // The largest automatic SamplesPerSlab (8, 4 or 2) leaving at least 64 slices for that
  // many samples along the view, else 1 (the single volume's and the vtkMultiVolume's).
  static int SamplesPerSlabFor(double samples);
  // frame's sample distance d, k samples per slab and slice spacing k d; d raised (warned
  // once) where the box's depth would take more than 16384 slices.
  void SetSpacing(vtkPreIntegratedVolumeMapper* self, double d, int k, vtkPreIntegrationFrame& frame);
  // The clipping planes in texture coordinates.
  void SetupClipPlanes(
    vtkPreIntegratedVolumeMapper* self, vtkMatrix4x4* texToWorld, vtkPreIntegrationFrame& frame);
  // Viewport and whether opaque geometry may have written depth.
  static void SetupViewport(vtkRenderer* ren, vtkPreIntegrationFrame& frame);
  // The camera's world -> eye and eye -> clip (as VTK draws opaque geometry), and the
  // frame's projection and depth terms from them.
  static void CameraMatrices(vtkRenderer* ren, vtkMatrix4x4* worldToEye, vtkMatrix4x4* eyeToClip,
    vtkPreIntegrationFrame& frame);
  // RenderMultiVolume's frame (the union box, its spacing) and draw.
  bool SetupMultiFrame(vtkPreIntegratedVolumeMapper* self, vtkRenderer* ren, vtkVolume* vol,
    vtkPreIntegrationFrame& frame);
  void DrawMultiVolume(vtkPreIntegratedVolumeMapper* self, vtkOpenGLRenderWindow* win,
    const vtkPreIntegrationFrame& frame);
};

#endif
// VTK-HeaderTest-Exclude: vtkPreIntegratedVolumeMapperInternals.h
