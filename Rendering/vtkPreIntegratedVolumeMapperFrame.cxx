// vtkPreIntegratedVolumeMapper's frame set-up (members of its vtkInternals): the input's
// validation, the volume texture's upload (one texture, or the volume's bricks when it
// exceeds a texture's limits; the empty-space bricks and the table filter's range input
// made with it), and the per-frame vtkPreIntegrationFrame: matrices, the cropped
// box (or, for cropping masks other than the sub-volume, the cropping regions), the
// clipping planes, the viewport (the spacing: vtkPreIntegratedVolumeMapperSampling.cxx). CPU only apart from the
// upload; knows no transfer-function math and nothing of the passes that use the frame.
#include "vtkPreIntegratedVolumeMapperInternals.h"

#include "vtkActor2D.h"
#include "vtkCamera.h"
#include "vtkContourValues.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkMath.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkOpenGLCamera.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"
#include "vtkPointData.h"
#include "vtkPreIntegrationBlendModes.h"
#include "vtkPreIntegrationSlicer.h"
#include "vtkPropCollection.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTextureObject.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace
{
constexpr int MaximumClippingPlanes = 6;

// Whether several channels can be rendered in the mapper's blend mode (not composite).
bool CanBlendComponents(
  vtkPreIntegratedVolumeMapper* self, const vtkPreIntegrationInputInfo& info, std::string& why)
{
  const int mode = vtkPreIntegrationBlendModes::FromVTK(self->GetBlendMode());
  if (info.Dependent > 0)
  {
    return true; // LA and RGBA in every mode (vtkPreIntegrationBlendDependentFS.glsl)
  }
  double ranges[4][2];
  const double* r[4];
  for (int k = 0; k < info.Components; ++k)
  {
    self->GetComponentRanges()->GetEffectiveRange(
      info.Scalars, info.ComponentIndices[k], ranges[k]);
    r[k] = ranges[k];
  }
  return vtkPreIntegrationBlendModes::CanBlendChannels(
    mode, info.Components, self->GetAverageIPScalarRange(), r, why);
}
}

//------------------------------------------------------------------------------
bool vtkPreIntegratedVolumeMapper::vtkInternals::ValidateInput(vtkPreIntegratedVolumeMapper* self,
  vtkOpenGLRenderWindow* win, vtkVolume* vol, vtkPreIntegrationInputInfo& info)
{
  if (self->GetNumberOfInputConnections(0) < 1)
  {
    vtkErrorWithObjectMacro(self, "No input: call SetInputConnection or SetInputData first.");
    return false;
  }
  self->GetInputAlgorithm()->Update();
  info.Image = vtkImageData::SafeDownCast(self->GetInput());
  if (!info.Image)
  {
    vtkErrorWithObjectMacro(self, "The input is not a vtkImageData.");
    return false;
  }
  int cellFlag = 0;
  info.Scalars = vtkAbstractMapper::GetScalars(info.Image, self->ScalarMode,
    self->ArrayAccessMode, self->ArrayId, self->ArrayName, cellFlag);
  if (!info.Scalars || (cellFlag != 0 && cellFlag != 1))
  {
    vtkErrorWithObjectMacro(self, "The input has no scalars to render (point or cell data).");
    return false;
  }
  info.Cells = cellFlag == 1;
  info.Image->GetExtent(info.Extent);
  for (int k = 0; k < 3; ++k)
  {
    const int n = info.Extent[2 * k + 1] - info.Extent[2 * k] + 1;
    if (n < 1)
    {
      vtkErrorWithObjectMacro(self, "The input is empty.");
      return false;
    }
    info.TextureSize[k] = info.Cells ? std::max(n - 1, 1) : n;
  }
  const vtkIdType count =
    static_cast<vtkIdType>(info.TextureSize[0]) * info.TextureSize[1] * info.TextureSize[2];
  if (info.Scalars->GetNumberOfTuples() != count)
  {
    vtkErrorWithObjectMacro(self, "The scalars do not match the image extent.");
    return false;
  }
  // A volume beyond GL_MAX_3D_TEXTURE_SIZE or the memory budget is cut into bricks
  // (UpdateVolume).
  info.Property = vol->GetProperty();
  // Multi-component scalars and the vector modes: one scalar and one property slot.
  std::string why;
  switch (this->Components.Resolve(self->VectorMode, self->VectorComponent, info, why,
    std::max(vtkPreIntegrationBlendModes::FromVTK(self->BlendMode), 0)))
  {
    case vtkPreIntegrationComponents::Refused:
      vtkErrorWithObjectMacro(self, "Cannot render the array '"
          << (info.Scalars->GetName() ? info.Scalars->GetName() : "") << "': " << why << ".");
      return false;
    case vtkPreIntegrationComponents::Nothing:
      return false; // every component weight is 0: nothing to draw, as in VTK
    case vtkPreIntegrationComponents::Mixed:
    case vtkPreIntegrationComponents::Dependent:
      if (self->BlendMode != vtkVolumeMapper::COMPOSITE_BLEND &&
        !CanBlendComponents(self, info, why))
      {
        vtkErrorWithObjectMacro(self, "Cannot render the array '"
            << (info.Scalars->GetName() ? info.Scalars->GetName() : "") << "': " << why
            << "; render one component (SetVectorMode(COMPONENT)) or the magnitude "
               "(SetVectorMode(MAGNITUDE)).");
        return false;
      }
      break;
    default:
      break;
  }
  if (!this->ValidateMask(self, vol, info))
  {
    return false;
  }
  if (self->SmoothLabels && info.IsMultiChannel())
  {
    vtkErrorWithObjectMacro(self, "Cannot render smooth labels of several components: labels "
                                  "are one component (SmoothLabelsOff, or SetVectorMode).");
    return false;
  }
  info.SmoothLabels = self->SmoothLabels && !info.LabelMap;
  info.SmoothMask = self->SmoothLabels && info.LabelMap;
  vtkPiecewiseFunction* opacity = info.Property->GetScalarOpacity(0);
  if (!opacity || opacity->GetSize() == 0)
  {
    vtkErrorWithObjectMacro(self, "The volume property has no scalar opacity points.");
    return false;
  }
  info.BlendMode = vtkPreIntegrationBlendModes::FromVTK(self->BlendMode);
  if (info.BlendMode < 0)
  {
    info.BlendMode = vtkPreIntegrationBlendModes::Composite;
    this->WarnOnce(self,
      std::string("The blend mode ") +
        (self->BlendMode == vtkVolumeMapper::SLICE_BLEND ? "SLICE_BLEND"
                                                          : std::to_string(self->BlendMode)) +
        " is not supported (composite, maximum, minimum, average and additive intensity and "
        "isosurface are); rendering composite.");
  }
  if (info.BlendMode == vtkPreIntegrationBlendModes::IsoSurface)
  {
    if (info.Property->GetIsoSurfaceValues()->GetNumberOfContours() > 32)
    {
      this->WarnOnce(self, "Only the first 32 iso-surface values are rendered.");
    }
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkPreIntegratedVolumeMapper::vtkInternals::UpdateVolume(vtkPreIntegratedVolumeMapper* self,
  vtkOpenGLRenderWindow* win, const vtkPreIntegrationInputInfo& info)
{
  // The limits a texture must fit: texels per axis, bytes (MaximumGraphicsMemory, or
  // what the context reports).
  const int glMaxAxis = vtkTextureObject::GetMaximumTextureSize3D(win);
  int maxAxis = glMaxAxis > 0 ? glMaxAxis : VTK_INT_MAX;
  maxAxis = self->MaximumBrickSize > 0 ? std::min(maxAxis, self->MaximumBrickSize) : maxAxis;
  const vtkIdType maxBytes =
    self->MaximumGraphicsMemory > 0 ? self->MaximumGraphicsMemory : this->QueryGraphicsMemory();
  self->EffectiveMaximumGraphicsMemory = maxBytes;
  const vtkIdType resident = this->ResidentBudget(self);
  self->EffectiveMaxMemoryInBytes = resident;
  const bool uploaded = this->IsBricked() ||
    (this->Volume.GetTexture() && this->Volume.GetTexture()->GetHandle());
  // Mixed components: which are the texture's channels (0: one scalar; dependent: 16 n).
  int channels = 16 * info.Dependent;
  for (int k = 0; info.IsMixed() && k < info.Components; ++k)
  {
    channels |= 1 << info.ComponentIndices[k];
  }
  if (uploaded && this->UploadedArray == info.Scalars && this->UploadedChannels == channels &&
    info.Scalars->GetMTime() <= this->UploadTime.GetMTime() &&
    (!info.IsMultiChannel() || this->ComponentRanges->GetMTime() <= this->UploadTime.GetMTime()) &&
    std::equal(info.TextureSize, info.TextureSize + 3, this->UploadedSize) &&
    this->UploadedPromoted == (self->PromoteEightBitScalars != 0) &&
    this->UploadedMaxAxis == maxAxis && this->UploadedMaxBytes == maxBytes &&
    this->UploadedResident == resident)
  {
    return true;
  }
  std::string error;
  bool converted = false;
  this->UploadedArray = nullptr;
  // Nothing of the last upload is kept: a failure below leaves no texture to draw (the
  // one texture of one component is written over in place where it has the new
  // input's size and format: Volume.Upload releases it otherwise, or on failure).
  this->Bricks.ReleaseGraphicsResources(win);
  const bool promote = self->PromoteEightBitScalars != 0;
  const int texelBytes = info.IsMultiChannel()
    ? vtkPreIntegrationVolumeTexture::ChannelBytes(info.Scalars->GetDataType(),
        info.Dependent == 4) * std::max(info.Components, info.Dependent)
    : vtkPreIntegrationVolumeBricks::TexelBytes(info.Scalars->GetDataType(), promote);
  // No texture larger than the resident budget, where bricks that small can be planned
  // (then streamed); else the plan of the texture budget, drawn over the resident one.
  int bricks = 0;
  if (resident > 0 && resident < maxBytes)
  {
    bricks = this->Bricks.Plan(info, maxAxis, resident, texelBytes, error); // (warned after)
  }
  if (bricks == 0)
  {
    bricks = this->Bricks.Plan(info, maxAxis, maxBytes, texelBytes, error);
  }
  if (bricks != 1 || info.IsMultiChannel() || info.Dependent > 0)
  {
    this->Volume.ReleaseGraphicsResources(win);
  }
  if (bricks == 0)
  {
    vtkErrorWithObjectMacro(self, "Cannot render the volume: " << error << ".");
    return false;
  }
  this->Bricks.SetResidentBudget(resident);
  // Several channels: one RG16 .. RGBA16 (RGBA: RGBA16 or RGBA32F) texture, or bricks of it.
  static const int la[2] = { 0, 1 };
  const vtkPreIntegrationComponentRanges* fixed = this->ComponentRanges;
  const int* which = info.IsMixed() ? info.ComponentIndices : la;
  const int n = info.IsMixed() ? info.Components : info.Dependent;
  const bool rgba = info.Dependent == 4;
  bool ok = true;
  if (info.IsMultiChannel())
  {
    ok = bricks > 1 ? this->Bricks.UploadChannels(win, info.Scalars, which, n, rgba, fixed, error)
      : rgba        ? this->Volume.UploadRGBA(win, info.Scalars, info.TextureSize, error, fixed)
                    : this->Volume.UploadComponents(
                 win, info.Scalars, info.TextureSize, which, n, error, fixed);
  }
  else
  {
    ok = bricks == 1
      ? this->Volume.Upload(win, info.Scalars, info.TextureSize, promote, error, converted)
      : this->Bricks.Upload(win, info.Scalars, promote, error, converted);
  }
  if (!ok)
  {
    vtkErrorWithObjectMacro(self, "Cannot render the volume: " << error << ".");
    return false;
  }
  if (converted)
  {
    vtkWarningWithObjectMacro(self,
      "Scalars of type " << info.Scalars->GetDataTypeAsString()
                         << " are converted to float for rendering.");
  }
  ++self->VolumeUploadCount;
  // The empty-space bricks of the components that make the opacity: the visible mixed
  // ones, a dependent input's last.
  const int last = info.Dependent - 1;
  this->EmptySpace.BuildBricks(info.Scalars, info.TextureSize, info.Cells,
    info.IsMixed() ? info.ComponentIndices : (info.Dependent > 0 ? &last : nullptr),
    info.IsMixed() ? info.Components : 1);
  if (info.IsMultiChannel() || info.Dependent > 0)
  {
    this->Sampling.Clear();
  }
  else
  {
    this->Sampling.Build(info.Scalars, info.TextureSize, this->EmptySpace.GetBricks());
  }
  this->UploadedArray = info.Scalars;
  this->UploadedChannels = channels;
  std::copy(info.TextureSize, info.TextureSize + 3, this->UploadedSize);
  std::copy(info.Extent, info.Extent + 6, this->UploadedExtent);
  this->UploadedPromoted = self->PromoteEightBitScalars != 0;
  this->UploadedMaxAxis = maxAxis;
  this->UploadedMaxBytes = maxBytes;
  this->UploadedResident = resident;
  this->UploadTime.Modified();
  return this->UpdateRange();
}

//------------------------------------------------------------------------------
bool vtkPreIntegratedVolumeMapper::vtkInternals::ValidateMask(
  vtkPreIntegratedVolumeMapper* self, vtkVolume* vol, vtkPreIntegrationInputInfo& info)
{
  // A label map with MaskBlendFactor 0 is ignored, as VTK ignores it (the main functions
  // everywhere).
  const bool labels = self->MaskType != vtkPreIntegratedVolumeMapper::BinaryMaskType;
  if (!self->MaskInput || (labels && self->MaskBlendFactor <= 0.0f))
  {
    return true;
  }
  // Masks on one scalar: binary in every mode (VTK 9.1 skips a masked sample in each:
  // BinaryMaskImplementation's g_skip guards ShadingSingleInput; the isosurface's hits are
  // kept where the mask is set, docs/decisions.md), label maps in the composite mode.
  // (SLICE_BLEND is rendered composite, with its warning.)
  const bool composite = vtkPreIntegrationBlendModes::FromVTK(self->BlendMode) <= 0;
  if (labels && !composite && !info.IsMultiChannel())
  {
    // VTK 9.1 classifies a label map in its composite code only (CompositeMaskImplementation
    // sets a colour the other modes overwrite or never read): in the other modes its picture
    // is the one without the mask (TestMapperMask), and so is ours.
    this->WarnOnce(self, "A label-map mask applies in the composite blend mode only (as in "
                         "VTK 9.1): it is ignored in the maximum, minimum, average, additive "
                         "and isosurface modes.");
    return true;
  }
  std::string why = info.IsMultiChannel() ? "masks on several components are not supported yet"
    : "";
  if (why.empty() && labels)
  {
    this->LabelMap.Prepare(vol->GetProperty(), info.Property, self->MaskBlendFactor, why);
  }
  if (!why.empty())
  {
    vtkErrorWithObjectMacro(self, "Cannot render the mask: " << why << ".");
    return false;
  }
  info.Mask = self->MaskInput;
  info.LabelMap = labels;
  info.LabelGradientOpacity = labels && this->LabelMap.HasGradientOpacity();
  return true;
}

//------------------------------------------------------------------------------
bool vtkPreIntegratedVolumeMapper::vtkInternals::UpdateMask(vtkPreIntegratedVolumeMapper* self,
  vtkOpenGLRenderWindow* win, const vtkPreIntegrationInputInfo& info)
{
  if (!info.LabelMap)
  {
    this->LabelMap.ReleaseGraphicsResources(win);
  }
  if (!info.Mask)
  {
    this->Mask.ReleaseGraphicsResources(win);
    return true;
  }
  // A volume in bricks: the mask cut into the same bricks, streamed with them (as many
  // of its texels resident as the volume's budget holds, a byte each).
  std::vector<vtkPreIntegrationMask::Box> bricks(this->Bricks.GetNumberOfBricks());
  for (size_t i = 0; i < bricks.size(); ++i)
  {
    this->Bricks.GetBrickTexels(static_cast<int>(i), bricks[i].data());
  }
  const vtkIdType budget = this->Bricks.GetResidentBudget() / this->Bricks.GetTexelBytes();
  std::string error;
  if (!this->Mask.Update(win, info.Mask, info.Cells, info.TextureSize,
        info.LabelMap ? &this->LabelMap.GetLayers() : nullptr, bricks, budget, error,
        info.LabelMap ? this->LabelMap.GetOtherLayer() : 0))
  {
    vtkErrorWithObjectMacro(self, "Cannot render the mask: " << error << ".");
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkPreIntegratedVolumeMapper::vtkInternals::UpdateLabelTextures(vtkOpenGLRenderWindow* win,
  vtkPreIntegrationTable* table, const vtkPreIntegrationInputInfo& info,
  const vtkPreIntegrationTableTextures::Entry& main, int mode, double distance, int& uploads,
  std::string& error)
{
  uploads = 0;
  this->LabelTables = info.LabelMap
    ? this->LabelMap.Update(win, table, mode, distance, main.Range, main.Size, uploads, error)
    : nullptr;
  this->LabelGradients = this->LabelTables && info.LabelGradientOpacity
    ? this->LabelMap.UpdateGradientOpacity(win, this->GetScalarRange(), error)
    : nullptr;
  return (!info.LabelMap || this->LabelTables) &&
    (!info.LabelGradientOpacity || this->LabelGradients);
}

//------------------------------------------------------------------------------
bool vtkPreIntegratedVolumeMapper::vtkInternals::UpdateRange()
{
  // The table filter sees the data's type and range through a two-point image, changed
  // only when they change (new values in the same range keep the tables).
  vtkPreIntegrationTableTextures::UpdateRangeProxy(this->RangeProxy, this->GetScalarRange(),
    this->IsBricked() ? this->Bricks.GetScalarType() : this->Volume.GetScalarType());
  return true;
}

//------------------------------------------------------------------------------
bool vtkPreIntegratedVolumeMapper::vtkInternals::PrepareShading(
  vtkPreIntegratedVolumeMapper* self, vtkOpenGLRenderWindow* win, vtkRenderer* ren,
  const vtkPreIntegrationInputInfo& info, const vtkPreIntegrationFrame& frame,
  std::string& error)
{
  // Nearest interpolation: VTK's differences of the nearest texels, in the shader.
  const double scales[4] = { this->ChannelTexture().GetChannelScale(0),
    this->ChannelTexture().GetChannelScale(1), this->ChannelTexture().GetChannelScale(2),
    this->ChannelTexture().GetChannelScale(3) };
  this->Shading.AllowNearestRule(scales);
  if (info.IsMultiChannel())
  {
    // Each channel's gradient, material and gradient opacity (the components unit's rules).
    double ranges[4][2];
    for (int k = 0; k < std::max(info.Components, info.Dependent); ++k)
    {
      const double* r = this->GetComponentRange(k);
      std::copy(r, r + 2, ranges[k]);
    }
    vtkPreIntegrationShadingChannel channels[4];
    const int n = this->Components.GetShadingChannels(info, ranges, channels);
    // (in bricks: a gradient texture per brick and channel)
    const bool bricked = this->IsBricked();
    if (!this->Shading.Prepare(self, win, ren, info, frame, channels, n, error, !bricked))
    {
      return false;
    }
    int components[4];
    double gradientRanges[4][2];
    for (int k = 0; k < n; ++k)
    {
      components[k] = channels[k].Component;
      std::copy(channels[k].GradientRange, channels[k].GradientRange + 2, gradientRanges[k]);
    }
    double spacing[3];
    info.Image->GetSpacing(spacing);
    return !bricked || !this->Shading.UsesGradientTexture() ||
      this->Bricks.UpdateGradients(
        win, info.Scalars, spacing, components, gradientRanges, n, error);
  }
  // A volume in bricks has a gradient texture per brick, not the volume's (smooth labels:
  // none, their occupancy gradient is the shader's).
  const bool bricked = this->IsBricked();
  if (!this->Shading.Prepare(self, win, ren, info, frame, this->GetScalarRange(), error, !bricked,
        this->Components.GetColorScale()))
  {
    return false;
  }
  double spacing[3];
  info.Image->GetSpacing(spacing);
  return !bricked || !this->Shading.UsesGradientTexture() ||
    this->Bricks.UpdateGradients(win, info.Scalars, spacing, this->GetScalarRange(), error);
}

//------------------------------------------------------------------------------
bool vtkPreIntegratedVolumeMapper::vtkInternals::SetupFrame(vtkPreIntegratedVolumeMapper* self,
  vtkRenderer* ren, vtkVolume* vol, const vtkPreIntegrationInputInfo& info,
  vtkPreIntegrationFrame& frame)
{
  vtkNew<vtkMatrix4x4> indexToWorld, eyeToClip, indexToTex;
  this->SetupMatrices(ren, vol, info, frame, indexToWorld, eyeToClip);
  frame.WorldLattice = self->GetWorldSliceLattice() != 0;
  if (!this->SetupBox(self, info, frame, indexToTex))
  {
    return false; // cropped away
  }

  this->SetupSpacing(self, vol, info, indexToWorld, frame);

  vtkNew<vtkMatrix4x4> texToIndex, texToWorld;
  vtkMatrix4x4::Invert(indexToTex, texToIndex);
  vtkMatrix4x4::Multiply4x4(indexToWorld, texToIndex, texToWorld);
  this->SetupClipPlanes(self, texToWorld, frame);

  vtkNew<vtkMatrix4x4> eyeToIndex, eyeToTex;
  vtkMatrix4x4::Invert(frame.IndexToEye, eyeToIndex);
  vtkMatrix4x4::Multiply4x4(indexToTex, eyeToIndex, eyeToTex);
  vtkPreIntegrationToColumnMajor(eyeToTex, frame.EyeToTexture);
  SetupViewport(ren, frame);
  return true;
}

//------------------------------------------------------------------------------
void vtkPreIntegratedVolumeMapper::vtkInternals::SetupMatrices(vtkRenderer* ren, vtkVolume* vol,
  const vtkPreIntegrationInputInfo& info, vtkPreIntegrationFrame& frame,
  vtkMatrix4x4* indexToWorld, vtkMatrix4x4* eyeToClip)
{
  // Index space -> world -> eye, with the matrices VTK draws opaque geometry with.
  vtkMatrix4x4* volumeMatrix = vol->GetMatrix();
  vtkNew<vtkMatrix4x4> worldToEye, indexToEye;
  vtkMatrix4x4::Multiply4x4(volumeMatrix, info.Image->GetIndexToPhysicalMatrix(), indexToWorld);
  CameraMatrices(ren, worldToEye, eyeToClip, frame);
  vtkMatrix4x4::Multiply4x4(worldToEye, indexToWorld, indexToEye);
  frame.IndexToEye->DeepCopy(indexToEye);
}

//------------------------------------------------------------------------------
void vtkPreIntegratedVolumeMapper::vtkInternals::CameraMatrices(vtkRenderer* ren,
  vtkMatrix4x4* worldToEye, vtkMatrix4x4* eyeToClip, vtkPreIntegrationFrame& frame)
{
  vtkCamera* cam = ren->GetActiveCamera();
  if (vtkOpenGLCamera* glCam = vtkOpenGLCamera::SafeDownCast(cam))
  {
    vtkMatrix4x4 *wcvc, *vcdc, *wcdc;
    vtkMatrix3x3* normal;
    glCam->GetKeyMatrices(ren, wcvc, normal, vcdc, wcdc); // stored transposed for OpenGL
    vtkMatrix4x4::Transpose(wcvc, worldToEye);
    vtkMatrix4x4::Transpose(vcdc, eyeToClip);
  }
  else
  {
    worldToEye->DeepCopy(cam->GetModelViewTransformMatrix());
    eyeToClip->DeepCopy(cam->GetProjectionTransformMatrix(ren->GetTiledAspectRatio(), -1, 1));
  }
  frame.Perspective = !cam->GetParallelProjection();
  frame.WorldOriginZ = worldToEye->GetElement(2, 3);
  vtkPreIntegrationToColumnMajor(eyeToClip, frame.Projection); // (the bricks' reach needs it)

  // Eye z of the near and far planes; window depth -> eye z terms.
  const double A = eyeToClip->GetElement(2, 2);
  const double B = eyeToClip->GetElement(2, 3);
  const double zNear = frame.Perspective ? B / (1.0 - A) : (-1.0 - B) / A;
  const double zFar = frame.Perspective ? -B / (1.0 + A) : (1.0 - B) / A;
  frame.DepthA = A;
  frame.DepthB = B;
  frame.ZFar = zFar;
  // Just behind the near plane, so that the near cross section is not clipped.
  frame.ZCut = zNear - std::max(1e-3 * std::abs(zNear - zFar), 1e-6 * std::abs(zNear));
}

//------------------------------------------------------------------------------
bool vtkPreIntegratedVolumeMapper::vtkInternals::SetupBox(vtkPreIntegratedVolumeMapper* self,
  const vtkPreIntegrationInputInfo& info, vtkPreIntegrationFrame& frame,
  vtkMatrix4x4* indexToTex)
{
  const int* extent = info.Extent;
  const int* size = info.TextureSize;
  // The box in index space: the points' extent, or the cells'; an axis one sample thick
  // gets a slab one voxel thick around it. Texture coordinate = (i - e0 + o) / n.
  double boxLo[3], boxHi[3], offset[3];
  for (int k = 0; k < 3; ++k)
  {
    const int e0 = extent[2 * k], e1 = extent[2 * k + 1];
    const bool thick = e1 > e0;
    boxLo[k] = thick ? e0 : e0 - 0.5;
    boxHi[k] = thick ? e1 : e0 + 0.5;
    offset[k] = (thick && info.Cells) ? 0.0 : 0.5;
  }
  if (self->Cropping)
  {
    this->Crop(self, info, frame, boxLo, boxHi);
  }
  if (!(boxHi[0] > boxLo[0] && boxHi[1] > boxLo[1] && boxHi[2] > boxLo[2]))
  {
    return false; // cropped away
  }
  std::copy(boxLo, boxLo + 3, frame.BoxLoIndex);
  std::copy(boxHi, boxHi + 3, frame.BoxHiIndex);
  for (int k = 0; k < 3; ++k)
  {
    indexToTex->SetElement(k, k, 1.0 / size[k]);
    indexToTex->SetElement(k, 3, (offset[k] - extent[2 * k]) / size[k]);
    frame.BoxLo[k] = static_cast<float>((boxLo[k] - extent[2 * k] + offset[k]) / size[k]);
    frame.BoxHi[k] = static_cast<float>((boxHi[k] - extent[2 * k] + offset[k]) / size[k]);
  }
  for (int c = 0; c < 8; ++c)
  {
    const double p[4] = { (c & 1) ? boxHi[0] : boxLo[0], (c & 2) ? boxHi[1] : boxLo[1],
      (c & 4) ? boxHi[2] : boxLo[2], 1.0 };
    double e[4];
    frame.IndexToEye->MultiplyPoint(p, e);
    for (int k = 0; k < 3; ++k)
    {
      frame.Corners[c][k] = e[k] / e[3];
    }
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkPreIntegratedVolumeMapper::vtkInternals::Crop(vtkPreIntegratedVolumeMapper* self,
  const vtkPreIntegrationInputInfo& info, vtkPreIntegrationFrame& frame, double boxLo[3],
  double boxHi[3])
{
  vtkImageData* image = info.Image;
  const int flags = self->CroppingRegionFlags & 0x7ffffff; // 27 regions
  if (flags == 0x7ffffff)
  {
    return; // every region kept
  }
  if (flags == 0)
  {
    boxHi[0] = boxLo[0]; // no region kept: cropped away
    return;
  }
  // Cropping planes are in data (physical) coordinates: exact in index space for
  // axis-aligned direction matrices.
  vtkMatrix3x3* dir = image->GetDirectionMatrix();
  bool axisAligned = true;
  for (int r = 0; r < 3; ++r)
  {
    int nonZero = 0;
    for (int c = 0; c < 3; ++c)
    {
      nonZero += dir->GetElement(r, c) != 0.0;
    }
    axisAligned = axisAligned && nonZero == 1;
  }
  if (!axisAligned)
  {
    this->WarnOnce(self, "Cropping is ignored for images with a rotated direction matrix.");
    return;
  }
  const double* p = self->CroppingRegionPlanes;
  double a[3], b[3];
  image->TransformPhysicalPointToContinuousIndex(p[0], p[2], p[4], a);
  image->TransformPhysicalPointToContinuousIndex(p[1], p[3], p[5], b);
  if (flags == VTK_CROP_SUBVOLUME)
  {
    // The sub-volume is a box: crop the box (no per-fragment test).
    for (int k = 0; k < 3; ++k)
    {
      boxLo[k] = std::max(boxLo[k], std::min(a[k], b[k]));
      boxHi[k] = std::min(boxHi[k], std::max(a[k], b[k]));
    }
    return;
  }
  // Any other mask: the region test in the shader, the planes in texture coordinates
  // (texture coordinate = (i - e0 + o) / n, as the box's in SetupBox).
  frame.CroppingMask = flags;
  for (int k = 0; k < 3; ++k)
  {
    const int e0 = info.Extent[2 * k], e1 = info.Extent[2 * k + 1];
    const double o = (e1 > e0 && info.Cells) ? 0.0 : 0.5;
    const double n = info.TextureSize[k];
    frame.CropLo[k] = static_cast<float>((std::min(a[k], b[k]) - e0 + o) / n);
    frame.CropHi[k] = static_cast<float>((std::max(a[k], b[k]) - e0 + o) / n);
  }
}

//------------------------------------------------------------------------------
void vtkPreIntegratedVolumeMapper::vtkInternals::SetupClipPlanes(
  vtkPreIntegratedVolumeMapper* self, vtkMatrix4x4* texToWorld, vtkPreIntegrationFrame& frame)
{
  // Clipping planes, world -> texture coordinates (kept where >= 0):
  // plane_tex = texToWorld^T plane_world.
  frame.ClipPlanes.clear();
  if (self->ClippingPlanes)
  {
    const int np = self->ClippingPlanes->GetNumberOfItems();
    if (np > MaximumClippingPlanes)
    {
      this->WarnOnce(self, "Only the first 6 clipping planes are used.");
    }
    for (int i = 0; i < std::min(np, MaximumClippingPlanes); ++i)
    {
      vtkPlane* plane = self->ClippingPlanes->GetItem(i);
      double n[3], o[3];
      plane->GetNormal(n);
      plane->GetOrigin(o);
      const double pw[4] = { n[0], n[1], n[2], -vtkMath::Dot(n, o) };
      for (int c = 0; c < 4; ++c)
      {
        double sum = 0.0;
        for (int r = 0; r < 4; ++r)
        {
          sum += texToWorld->GetElement(r, c) * pw[r];
        }
        frame.ClipPlanes.push_back(static_cast<float>(sum));
      }
    }
  }
}

//------------------------------------------------------------------------------
void vtkPreIntegratedVolumeMapper::vtkInternals::SetupViewport(
  vtkRenderer* ren, vtkPreIntegrationFrame& frame)
{
  ren->GetTiledSizeAndOrigin(
    &frame.Viewport[2], &frame.Viewport[3], &frame.Viewport[0], &frame.Viewport[1]);

  // Only other props can have written depth (volumes do not): without any, the depth
  // copy and its per-fragment lookup are skipped.
  frame.UseDepth = ren->GetPreserveDepthBuffer() != 0;
  vtkCollectionSimpleIterator it;
  vtkPropCollection* props = ren->GetViewProps();
  props->InitTraversal(it);
  for (vtkProp* p = props->GetNextProp(it); p && !frame.UseDepth; p = props->GetNextProp(it))
  {
    frame.UseDepth = p->GetVisibility() && !vtkVolume::SafeDownCast(p) &&
      !vtkActor2D::SafeDownCast(p);
  }
}
