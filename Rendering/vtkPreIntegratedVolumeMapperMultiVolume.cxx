// vtkPreIntegratedVolumeMapper with a vtkMultiVolume (members of its vtkInternals): the
// ports validated and uploaded (vtkPreIntegrationMultiVolume), the frame of the union of
// their boxes (matrices, spacing, clipping planes, viewport), and its draw: one lattice of
// slabs through the union box, every port's volume in each slab (the shader piece
// vtkPreIntegrationMultiVolumeFS.glsl), composited front to back into the float target
// with early ray termination and opaque depth as for one volume, each port lit in its own
// frame. What VTK 9.1's multi-volume ray cast does not do (other blend modes) or this one
// does not yet (cropping, masks, bricks, empty-space skipping) is warned once or refused.
#include "vtkPreIntegratedVolumeMapperInternals.h"

#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkMultiVolume.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkPreIntegrationGL.h"
#include "vtkPreIntegrationShading.h"
#include "vtkPreIntegrationSlicer.h"
#include "vtkPreIntegrationStencilSaver.h"
#include "vtkRenderer.h"
#include "vtkTextureObject.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <string>

//------------------------------------------------------------------------------
void vtkPreIntegratedVolumeMapper::vtkInternals::RenderMultiVolume(
  vtkPreIntegratedVolumeMapper* self, vtkOpenGLRenderWindow* win, vtkRenderer* ren,
  vtkMultiVolume* mv)
{
  std::string error;
  vtkPreIntegrationMultiVolume::Selection sel;
  sel.ScalarMode = self->ScalarMode;
  sel.ArrayAccessMode = self->ArrayAccessMode;
  sel.ArrayId = self->ArrayId;
  sel.ArrayName = self->ArrayName;
  if (!this->Multi.Validate(self, win, mv, self->Ports, sel, error))
  {
    vtkErrorWithObjectMacro(self, "Cannot render the vtkMultiVolume: " << error << ".");
    return;
  }
  // VTK 9.1 composites several inputs only; what is not done for them yet is said once.
  if (self->BlendMode != vtkVolumeMapper::COMPOSITE_BLEND)
  {
    this->WarnOnce(self, "A vtkMultiVolume is rendered in the composite blend mode only (as "
                         "VTK 9.1's GPU ray caster does); rendering composite.");
  }
  if (self->ClassificationMode != PreIntegrated)
  {
    this->WarnOnce(self, "A vtkMultiVolume is rendered pre-integrated only; "
                         "PostClassification is not applied to it.");
  }
  if (self->SlabLighting == FrontWeightedLighting)
  {
    this->WarnOnce(self, "A vtkMultiVolume's ports are lit with AveragedLighting "
                         "(FrontWeightedLighting is not applied to several ports).");
  }
  if (self->Cropping || self->MaskInput)
  {
    this->WarnOnce(self, "Cropping and masks are not applied to a vtkMultiVolume (VTK 9.1's "
                         "ray caster applies neither to several inputs).");
  }
  // One path's textures at a time: the single volume's are freed (memory stays bounded as
  // ports come and go; Render frees these when it draws one volume).
  this->ReleaseSingleVolume(win);
  vtkPreIntegrationFrame frame;
  if (!this->SetupMultiFrame(self, ren, mv, frame))
  {
    return;
  }
  int uploads = 0, tableUploads = 0;
  const bool ok = this->Multi.Update(win, self->PromoteEightBitScalars != 0, this->Table,
    frame.SampleDistance, uploads, tableUploads, error);
  self->VolumeUploadCount += uploads;
  self->TableUploadCount += tableUploads;
  if (!ok)
  {
    vtkErrorWithObjectMacro(self, "Cannot render the vtkMultiVolume: " << error << ".");
    return;
  }
  this->MultiSpace.Update(this->Multi.GetPorts());
  // Each port lit in its own frame (its gradients, material, gradient opacity; the
  // renderer's lights), then the texture units all of it needs.
  if (!this->Multi.PrepareShading(self, win, ren, frame, error))
  {
    vtkErrorWithObjectMacro(self, "Cannot shade the vtkMultiVolume: " << error << ".");
    return;
  }
  GLint units = 0;
  glGetIntegerv(GL_MAX_TEXTURE_IMAGE_UNITS, &units);
  if (this->Multi.TextureUnits() + 2 > units)
  {
    vtkErrorWithObjectMacro(self, "Cannot render the vtkMultiVolume: its "
        << this->Multi.GetPorts().size() << " ports (a port in bricks: one per brick) need "
        << this->Multi.TextureUnits() + 2 << " texture units, the context has " << units
        << ".");
    return;
  }
  self->LastUsedRenderMode = GPURenderMode;
  self->EffectiveSampleDistance = frame.SampleDistance;
  self->EffectiveSliceSpacing = frame.Distance;
  self->LastSamplesPerSlab = frame.SamplesPerSlab;
  this->DrawMultiVolume(self, win, frame);
}

//------------------------------------------------------------------------------
bool vtkPreIntegratedVolumeMapper::vtkInternals::SetupMultiFrame(
  vtkPreIntegratedVolumeMapper* self, vtkRenderer* ren, vtkVolume* vol,
  vtkPreIntegrationFrame& frame)
{
  // The frame's index space is the union box's texture space [0, 1]^3.
  double b[6];
  this->Multi.GetWorldBounds(b);
  vtkNew<vtkMatrix4x4> texToWorld, worldToEye, eyeToClip, texToEye, eyeToTex;
  for (int k = 0; k < 3; ++k)
  {
    texToWorld->SetElement(k, k, std::max(b[2 * k + 1] - b[2 * k], 1e-12));
    texToWorld->SetElement(k, 3, b[2 * k]);
  }
  this->Multi.SetMatrices(texToWorld);
  CameraMatrices(ren, worldToEye, eyeToClip, frame);
  vtkMatrix4x4::Multiply4x4(worldToEye, texToWorld, texToEye);
  frame.IndexToEye->DeepCopy(texToEye);
  frame.WorldLattice = self->GetWorldSliceLattice() != 0;
  for (int k = 0; k < 3; ++k)
  {
    frame.BoxLoIndex[k] = frame.BoxLo[k] = 0.0f;
    frame.BoxHiIndex[k] = frame.BoxHi[k] = 1.0f;
  }
  for (int c = 0; c < 8; ++c)
  {
    const double p[4] = { (c & 1) ? 1.0 : 0.0, (c & 2) ? 1.0 : 0.0, (c & 4) ? 1.0 : 0.0, 1.0 };
    double e[4];
    texToEye->MultiplyPoint(p, e);
    for (int k = 0; k < 3; ++k)
    {
      frame.Corners[c][k] = e[k] / e[3];
    }
  }

  // The spacing: SampleDistance (or VTK's spacing-adjusted one of port 0's image), else
  // half the smallest voxel of all ports; the level of detail and the automatic samples
  // per slab as for one volume, on the union box's depth.
  const auto& ports = this->Multi.GetPorts();
  double d = self->GetRequestedSampleDistance(ports.front().Image);
  if (!(d > 0.0))
  {
    const double voxel = this->Multi.GetSmallestVoxel();
    d = voxel > 0.0 ? 0.5 * voxel : 0.5;
  }
  const int level = this->LevelOfDetail(self, vol);
  d *= (1 << level);
  frame.Level = level;
  this->MultiLevel = level;
  double zMin, zMax;
  vtkPreIntegrationSlicer::ZRange(frame.Corners, zMin, zMax);
  const int k = self->SamplesPerSlab > 0 ? self->SamplesPerSlab
                                         : SamplesPerSlabFor((zMax - zMin) / d);
  this->SetSpacing(self, d, k, frame);

  this->SetupClipPlanes(self, texToWorld, frame);
  vtkMatrix4x4::Invert(texToEye, eyeToTex);
  vtkPreIntegrationToColumnMajor(eyeToTex, frame.EyeToTexture);
  SetupViewport(ren, frame);
  return true;
}

//------------------------------------------------------------------------------
void vtkPreIntegratedVolumeMapper::vtkInternals::DrawMultiVolume(
  vtkPreIntegratedVolumeMapper* self, vtkOpenGLRenderWindow* win,
  const vtkPreIntegrationFrame& frame)
{
  self->LastSkippedBrickFraction = 0.0;
  self->LastRayBounds = false;
  self->LastEarlyRayTermination = false;
  self->LastNumberOfTerminationPasses = 0;
  self->LastReusedBackSamples = false;
  self->LastNumberOfSlices = 0;
  // Empty-space skipping: only the box of the ports' visible bricks is sliced, with a
  // margin of two slabs (vtkPreIntegrationMultiVolumeSpace), on the union box's lattice.
  double subLo[3] = { 0.0, 0.0, 0.0 }, subHi[3] = { 1.0, 1.0, 1.0 };
  bool skip = false;
  if (self->SkipEmptySpace)
  {
    double skipped = 0.0;
    const vtkPreIntegrationMultiVolumeSpace::Result r = this->MultiSpace.VisibleBox(
      this->Multi.GetPorts(), this->Multi.GetUnionTexToWorld(), 2.0 * frame.Distance, subLo,
      subHi, skipped);
    self->LastSkippedBrickFraction = skipped;
    if (r == vtkPreIntegrationMultiVolumeSpace::Nothing)
    {
      return; // every port is transparent
    }
    skip = r == vtkPreIntegrationMultiVolumeSpace::Skip;
  }
  const vtkPreIntegrationSlabPasses::Geometry geometry =
    this->Slabs.Build(frame, skip, subLo, subHi, false);
  if (geometry.SliceVerts + geometry.EntryVerts == 0)
  {
    return; // behind the camera
  }
  // Per-pixel ray bounds over every port's visible bricks (vtkPreIntegrationMultiVolumeBounds),
  // where they save enough, as for one volume.
  bool nearBound = false, farBound = false;
  if (skip)
  {
    ChooseRayBounds(frame, geometry.Slices, [this, &frame] {
      return this->MultiSpace.RayBoundSaving(
        this->Multi.GetPorts(), this->Multi.GetUnionTexToWorld(), frame.IndexToEye);
    }, nearBound, farBound);
  }
  self->LastRayBounds = nearBound || farBound;
  // Early ray termination's rest follows the mapper, port 0's property and data.
  const auto& first = this->Multi.GetPorts().front();
  vtkPreIntegrationInputInfo info;
  info.Image = first.Image;
  info.Property = first.Property;
  const bool terminate = self->EarlyRayTermination && this->SupportsTermination() &&
    this->TerminationWanted(self, win, info);
  std::string error;
  if (frame.UseDepth &&
    !this->Depth.Capture(
      win, frame.Viewport[0], frame.Viewport[1], frame.Viewport[2], frame.Viewport[3], error))
  {
    vtkErrorWithObjectMacro(self, "Cannot read the depth buffer: " << error << ".");
    return;
  }
  if (!this->Slabs.Upload())
  {
    vtkErrorWithObjectMacro(self, "Could not upload the slice geometry.");
    return;
  }
  // The GL state as DrawSlabs sets it (restored when the savers go out of scope).
  vtkOpenGLState* state = win->GetState();
  vtkPreIntegrationDrawStateSaver saver(state, terminate || self->LastRayBounds);
  state->vtkglEnable(GL_BLEND);
  state->vtkglBlendFuncSeparate(GL_ONE_MINUS_DST_ALPHA, GL_ONE, GL_ONE_MINUS_DST_ALPHA, GL_ONE);
  state->vtkglDisable(GL_DEPTH_TEST);
  state->vtkglDisable(GL_STENCIL_TEST);
  state->vtkglDepthMask(GL_FALSE);
  state->vtkglDisable(GL_CULL_FACE);
  if (!this->Accumulation.Begin(win, frame.Viewport[2], frame.Viewport[3], false,
        terminate || self->LastRayBounds, error, nearBound ? 255 : 0))
  {
    vtkErrorWithObjectMacro(self, "Cannot render the vtkMultiVolume: " << error << ".");
    return;
  }
  if (self->LastRayBounds &&
    !this->MultiBounds.Draw(self, win, frame, this->Multi.GetPorts(), this->MultiSpace,
      this->Multi.GetUnionTexToWorld(), this->Slabs.GetPlanes(), geometry.ZTop, nearBound,
      farBound))
  {
    this->Accumulation.Abort(win);
    return;
  }
  this->Multi.Activate();
  if (frame.UseDepth)
  {
    this->Depth.GetTexture()->Activate();
  }
  vtkPreIntegrationSlabPasses::Parameters p;
  p.DepthTexture = frame.UseDepth ? this->Depth.GetTexture() : nullptr;
  p.MultiVolume = &this->Multi;
  p.PreIntegrated = true;
  p.Skip = self->LastRayBounds; // (the slice pass tests the bounds)
  p.NearBound = nearBound;
  p.FarBound = farBound;
  p.GroupSize = this->MultiBounds.GetGroupSize();
  p.Terminate = terminate;
  p.TerminationInterval = self->EarlyRayTerminationInterval > 0
    ? self->EarlyRayTerminationInterval
    : std::max(1, SamplesPerTerminationMask / frame.SamplesPerSlab);
  p.TerminationThreshold = static_cast<float>(self->EarlyRayTerminationThreshold);
  p.TerminationFetch = terminate && this->SupportsFramebufferFetch();
  p.CountMarks = terminate && this->TerminationPending;
  p.SamplesPerSlab = frame.SamplesPerSlab;
  p.Accumulation = &this->Accumulation;
  this->Slabs.Draw(self, win, frame, geometry, p);
  self->LastNumberOfTerminationPasses = this->Slabs.GetLastTerminationPasses();
  self->LastEarlyRayTermination = terminate;
  if (frame.UseDepth)
  {
    this->Depth.GetTexture()->Deactivate();
  }
  this->Multi.Deactivate();
  state->vtkglDisable(GL_DEPTH_TEST);
  state->vtkglDisable(GL_STENCIL_TEST);
  state->vtkglEnable(GL_BLEND);
  state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  if (!this->Accumulation.End(
        win, frame.Viewport[0], frame.Viewport[1], frame.Viewport[2], frame.Viewport[3], error))
  {
    vtkErrorWithObjectMacro(self, "Cannot composite the vtkMultiVolume: " << error << ".");
    return;
  }
  self->LastNumberOfSlices = geometry.Slices;
}
