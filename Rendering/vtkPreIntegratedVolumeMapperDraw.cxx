// vtkPreIntegratedVolumeMapper's draw of one frame (vtkInternals::Draw): decides the
// empty-space skipping and the back-sample reuse, has the slices built, captures the
// opaque depth, saves and sets the GL state, begins the accumulation target, has the
// bounds and the slab passes drawn (a volume in bricks: brick by brick, front to back),
// and composites the result. The order of things only:
// knows no geometry, no shader text and no transfer-function math.
#include "vtkPreIntegratedVolumeMapperInternals.h"

#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkTextureObject.h"
#include "vtkContourValues.h"
#include "vtkImageData.h"
#include "vtkDataArray.h"
#include "vtkVolumeProperty.h"
#include "vtkPreIntegrationGL.h"
#include "vtkPreIntegrationStencilSaver.h"

#include <algorithm>
#include <string>

namespace
{
constexpr int MaximumIsoValues = 32; // isosurface mode (ValidateInput warns beyond)

// The blend modes' texture for what info renders: one scalar over range, several
// independent channels (each over its data range), or dependent RGBA.
bool UpdateBlend(vtkPreIntegrationBlendModes& blend, vtkOpenGLRenderWindow* win,
  const vtkPreIntegrationInputInfo& info, const vtkPreIntegrationVolumeTexture& volume,
  const double* range, const double* averageRange, double distance, std::string& error)
{
  if (info.Dependent > 0)
  {
    return blend.UpdateDependent(win, info.Property, info.BlendMode, info.Dependent,
      volume.GetComponentRange(info.Dependent - 1), volume.GetComponentRange(0), averageRange,
      distance, error);
  }
  if (!info.IsMixed())
  {
    return blend.Update(win, info.Property, range, error);
  }
  const double* ranges[4] = { nullptr, nullptr, nullptr, nullptr };
  for (int k = 0; k < info.Components; ++k)
  {
    ranges[k] = volume.GetComponentRange(k); // (channel k's data range)
  }
  return blend.UpdateChannels(win, info.Property, info.BlendMode, info.Components,
    info.ComponentIndices, info.ComponentWeights, ranges, averageRange, distance, error);
}

bool ResolveBlend(vtkPreIntegrationBlendModes& blend, vtkOpenGLRenderWindow* win,
  const vtkPreIntegrationInputInfo& info, vtkTextureObject* accumulation, std::string& error)
{
  return info.IsMixed() ? blend.Resolve(
                            win, accumulation, info.BlendMode, blend.GetChannels().Weights, error)
    : info.Dependent > 0
    ? blend.ResolveDependent(win, accumulation, info.BlendMode, info.Dependent, error)
                         : blend.Resolve(win, accumulation, info.BlendMode, error);
}
}

//------------------------------------------------------------------------------
void vtkPreIntegratedVolumeMapper::vtkInternals::Draw(vtkPreIntegratedVolumeMapper* self,
  vtkOpenGLRenderWindow* win, const vtkPreIntegrationInputInfo& info,
  const vtkPreIntegrationFrame& frame, const vtkPreIntegrationTableTextures::Entry& table)
{
  // Empty-space skipping (see vtkPreIntegrationEmptySpace): when a good part of the bricks
  // is invisible, only the sub-box around the visible ones is sliced, and per pixel only
  // the slices between the nearest and the farthest visible brick on the pixel's ray are
  // shaded (a depth/stencil test, early, rejects the others before the shader runs).
  self->LastSkippedBrickFraction = 0.0;
  self->LastRayBounds = false;
  self->LastEarlyRayTermination = false;
  self->LastNumberOfTerminationPasses = 0;
  bool skip = false;
  double subLo[3], subHi[3];
  // A volume in bricks (vtkPreIntegrationVolumeBricks) is drawn brick by brick, without
  // back-sample reuse; continuous bricks (see DrawBricks) on the whole box's slice
  // lattice, so the ray bounds apply to them as to one texture, the others get only the
  // sub-box.
  const bool bricked = this->IsBricked();
  const bool continuous = bricked && this->Bricks.Continuous(frame);
  this->BrickSubBox = false;
  // (Composite only: the bricks are skipped by their opacity, while a maximum or minimum
  // shows the extreme scalar whatever its opacity, and an average counts every sample.)
  if (self->SkipEmptySpace && info.BlendMode == vtkPreIntegrationBlendModes::Composite &&
    this->EmptySpace.GetNumberOfBricks() > 1 && (bricked || this->SupportsBounds()))
  {
    vtkPreIntegrationEmptySpace::Channel channels[4];
    const int count = this->SkipChannels(info, table, channels);
    double skipped = 0.0;
    const vtkPreIntegrationEmptySpace::Result r = this->EmptySpace.Prepare(
      self, channels, count, info.Extent, frame, skipped, subLo, subHi);
    self->LastSkippedBrickFraction = skipped;
    if (r == vtkPreIntegrationEmptySpace::Nothing)
    {
      self->LastNumberOfSlices = 0;
      return; // everything is transparent, or the visible bricks are cropped away
    }
    if (r == vtkPreIntegrationEmptySpace::Error)
    {
      return;
    }
    skip = (!bricked || continuous) && r == vtkPreIntegrationEmptySpace::Skip;
    this->BrickSubBox = bricked && r == vtkPreIntegrationEmptySpace::Skip;
    std::copy(subLo, subLo + 3, this->BrickSubLo);
    std::copy(subHi, subHi + 3, this->BrickSubHi);
  }

  // Back-sample reuse leaves the slabs cut by the box or opaque geometry to an exit pass
  // (clipping planes cut slabs anywhere: no reuse with them).
  const bool preIntegrated = self->ClassificationMode == PreIntegrated;
  // Nor with the blend modes or cropping masks (the reusing pass composites in its shader),
  // nor when shaded: the back sample's gradient would have to be kept too, more than the
  // second attachment holds (docs/mapper.md, "Shading and gradient opacity").
  const bool reuse = !bricked && preIntegrated && self->ReuseBackSamples &&
    frame.ClipPlanes.empty() &&
    info.BlendMode == vtkPreIntegrationBlendModes::Composite && frame.CroppingMask == 0 &&
    !this->Shading.IsActive() && !info.IsMultiChannel() && !info.Mask &&
    this->SupportsFramebufferFetch();
  self->LastReusedBackSamples = reuse;
  vtkPreIntegrationSlabPasses::Geometry geometry;
  if (!bricked || skip)
  {
    // (Bricks: the whole sub-box's slices, for the bounds' groups; each brick is built
    // and uploaded in DrawBricks.)
    geometry = this->Slabs.Build(frame, skip, subLo, subHi, reuse);
  }
  if (!bricked && geometry.SliceVerts + geometry.EntryVerts == 0)
  {
    return; // behind the camera
  }

  bool nearBound = false, farBound = false;
  if (skip)
  {
    ChooseRayBounds(frame, geometry.Slices, [this, &frame] {
      return this->EmptySpace.RayBoundSaving(frame);
    }, nearBound, farBound);
  }
  self->LastRayBounds = nearBound || farBound;

  // Early ray termination: where slabs are composited ("over"; not the modes that take a
  // maximum, minimum or sum, whose rays are never done).
  const bool terminate = self->EarlyRayTermination &&
    vtkPreIntegrationBlendModes::IsComposited(info.BlendMode) && this->SupportsTermination() &&
    this->TerminationWanted(self, win, info);

  std::string error;
  if (frame.UseDepth &&
    !this->Depth.Capture(
      win, frame.Viewport[0], frame.Viewport[1], frame.Viewport[2], frame.Viewport[3], error))
  {
    vtkErrorWithObjectMacro(self, "Cannot read the depth buffer: " << error << ".");
    return;
  }
  if (!bricked && !this->Slabs.Upload())
  {
    vtkErrorWithObjectMacro(self, "Could not upload the slice geometry.");
    return;
  }

  this->DrawSlabs(
    self, win, info, frame, table, geometry, skip, reuse, nearBound, farBound, terminate);
}

//------------------------------------------------------------------------------
void vtkPreIntegratedVolumeMapper::vtkInternals::ChooseRayBounds(
  const vtkPreIntegrationFrame& frame, int slices, const std::function<double()>& saving,
  bool& nearBound, bool& farBound)
{
  // Which bounds apply: the near one when the near plane does not cut the surface (its
  // nearest point is then in front of the camera), the far one when the far plane does
  // not (the volume's corners tell, the surface lies inside the box).
  // With few samples along a ray the two bound passes over the brick surface (its
  // overdraw) cost more than the fragments they save: below 48 samples (slices times
  // samples per slab: a fragment of k samples saves k) only the sub-box is sliced
  // (measured on the 128^3 CT scene, 85 % of its bricks empty: at 256 x 256 and one
  // sample per slab 22 slices 6.0 ms without the bounds vs 7.2 with, 86 slices 13.8 vs
  // 11.3; at 512 x 512, 8 per slab, 23 slices 44.4 ms without, 24.6 with).
  // Nor where they would leave out little: on dense data the invisible bricks lie
  // scattered between visible ones and the bounds cut almost nothing (the 192^3 dense
  // field, 22 % of its bricks invisible, an estimated 3 % saved: 146 ms a frame with the
  // bounds, 125 without, 384 x 384; the chest CT, 17 % estimated: 270 ms with, 299
  // without on the smooth TF, equal on the sharp one; 128^3 CT, 73 %: 63 vs 150).
  constexpr int minimumSamplesForRayBounds = 48;
  constexpr double minimumRayBoundSaving = 0.1;
  nearBound = farBound = false;
  if (slices * std::max(1, frame.SamplesPerSlab) < minimumSamplesForRayBounds ||
    saving() < minimumRayBoundSaving)
  {
    return;
  }
  nearBound = farBound = true;
  for (int c = 0; c < 8; ++c)
  {
    nearBound = nearBound && frame.Corners[c][2] < frame.ZCut;
    farBound = farBound && frame.Corners[c][2] > frame.ZFar;
  }
}

//------------------------------------------------------------------------------
void vtkPreIntegratedVolumeMapper::vtkInternals::DrawSlabs(vtkPreIntegratedVolumeMapper* self,
  vtkOpenGLRenderWindow* win, const vtkPreIntegrationInputInfo& info,
  const vtkPreIntegrationFrame& frame, const vtkPreIntegrationTableTextures::Entry& table,
  const vtkPreIntegrationSlabPasses::Geometry& geometry, bool skip, bool reuse, bool nearBound,
  bool farBound, bool terminate)
{
  std::string error;
  // Premultiplied front-to-back blending ("under": dst += (1 - dst.a) src) into the float
  // target, without depth test: the shader ends each slab at the opaque depth (a slab
  // behind it gets length 0). Every state change is restored when the savers go out of
  // scope.
  vtkOpenGLState* state = win->GetState();
  vtkPreIntegrationDrawStateSaver saver(state, skip || terminate);
  state->vtkglEnable(GL_BLEND);
  state->vtkglBlendFuncSeparate(
    GL_ONE_MINUS_DST_ALPHA, GL_ONE, GL_ONE_MINUS_DST_ALPHA, GL_ONE);
  state->vtkglDisable(GL_DEPTH_TEST);
  state->vtkglDisable(GL_STENCIL_TEST);
  state->vtkglDepthMask(GL_FALSE);
  state->vtkglDisable(GL_CULL_FACE);
  const int blendMode = info.BlendMode;
  if (blendMode != vtkPreIntegrationBlendModes::Composite &&
    !UpdateBlend(this->Blend, win, info, this->ChannelTexture(), this->BlendRange(),
      self->GetAverageIPScalarRange(), frame.Distance, error))
  {
    vtkErrorWithObjectMacro(self, "Cannot render the volume: " << error << ".");
    return;
  }
  // The stencil: 255 (no visible brick) where the near bound draws no group, 0 (not
  // terminated) without it.
  const bool select = vtkPreIntegrationBlendModes::SelectsByDepth(blendMode, info.Dependent > 0);
  if (!this->Accumulation.Begin(win, frame.Viewport[2], frame.Viewport[3], reuse,
        skip || terminate || select, error, nearBound ? 255 : 0))
  {
    vtkErrorWithObjectMacro(self, "Cannot render the volume: " << error << ".");
    return;
  }
  vtkPreIntegrationBlendModes::SetBlending(state, blendMode, info.Dependent > 0);
  if (skip &&
    !this->EmptySpace.DrawBounds(
      self, win, frame, this->Slabs.GetPlanes(), geometry.ZTop, nearBound, farBound))
  {
    this->Accumulation.Abort(win);
    return;
  }

  vtkTextureObject* volumeTex = this->IsBricked() ? nullptr : this->Volume.GetTexture();
  // Bricks: their front-to-back order, once per frame (DrawBricks draws them in it).
  const std::vector<int> order = volumeTex ? std::vector<int>() : this->Bricks.Order(frame);
  if (!volumeTex && this->Shading.UsesGradientTexture())
  {
    // A brick's gradient to activate until DrawBricks sets each (streaming: the first
    // drawn, made resident).
    const int first = order.empty() ? 0 : order.front();
    if (!this->Bricks.MakeResident(win, first, info.Scalars, true, error))
    {
      vtkErrorWithObjectMacro(self, "Cannot render the volume: " << error << ".");
      this->Accumulation.Abort(win);
      return;
    }
    this->SetBrickGradients(frame, first, true); // (then each)
  }
  vtkTextureObject* front = this->ActivateTextures(self, info, frame, table, volumeTex);
  vtkPreIntegrationSlabPasses::Parameters p;
  p.VolumeTexture = volumeTex;
  p.TableTexture = table.Texture;
  p.DepthTexture = frame.UseDepth ? this->Depth.GetTexture() : nullptr;
  // (activated; bricks: each brick's, DrawBricks activates it)
  p.MaskTexture = info.Mask && volumeTex ? this->Mask.GetTexture() : nullptr;
  p.LabelTables = info.LabelMap ? this->LabelTables : nullptr;  // (activated)
  // (activated)
  p.LabelGradientOpacity = info.LabelGradientOpacity ? this->LabelGradients : nullptr;
  // Table coordinate of a texel value v: ((v * scale - lo) / (hi - lo)) (N-1)/N + 0.5/N.
  const double n = table.Size, width = table.Range[1] - table.Range[0];
  p.ScalarScaleBias[0] = static_cast<float>(this->GetValueScale() * (n - 1) / (n * width));
  p.ScalarScaleBias[1] = static_cast<float>(-table.Range[0] * (n - 1) / (n * width) + 0.5 / n);
  if (info.IsMultiChannel())
  {
    this->SetComponentParameters(info, p);
  }
  if (blendMode != vtkPreIntegrationBlendModes::Composite)
  {
    this->SetBlendParameters(self, info, frame, p);
  }
  p.PreIntegrated = self->ClassificationMode == PreIntegrated;
  p.Reuse = reuse;
  p.Skip = skip;
  p.NearBound = nearBound;
  p.FarBound = farBound;
  p.GroupSize = this->EmptySpace.GetGroupSize();
  p.Terminate = terminate;
  // Automatic: a mask every 8 samples along the ray (8 slices of one sample, as measured
  // for issue 12; with thicker slabs the masks are relatively cheaper).
  p.TerminationInterval = self->EarlyRayTerminationInterval > 0
    ? self->EarlyRayTerminationInterval
    : std::max(1, SamplesPerTerminationMask / frame.SamplesPerSlab);
  p.TerminationThreshold = static_cast<float>(self->EarlyRayTerminationThreshold);
  p.TerminationFetch = terminate && this->SupportsFramebufferFetch();
  p.CountMarks = terminate && this->TerminationPending;
  p.SamplesPerSlab = frame.SamplesPerSlab;
  // Nearest interpolation: the scalar along a ray is piecewise constant (the slabs are
  // looked up as two homogeneous halves, never through the values between).
  p.Nearest = p.SmoothLabels = info.SmoothLabels; // (labels: piecewise constant too)
  p.SmoothMask = info.SmoothMask;
  p.Nearest = p.Nearest || info.Property->GetInterpolationType() == VTK_NEAREST_INTERPOLATION;
  std::copy(info.TextureSize, info.TextureSize + 3, p.VolumeSize);
  p.Accumulation = &this->Accumulation;
  p.Shading = this->Shading.IsActive() ? &this->Shading : nullptr;
  p.FrontTexture = front;
  int slices = geometry.Slices;
  if (volumeTex)
  {
    this->Slabs.Draw(self, win, frame, geometry, p);
    self->LastNumberOfTerminationPasses = this->Slabs.GetLastTerminationPasses();
  }
  else if ((slices = this->DrawBricks(self, win, info, frame, order, p)) < 0)
  {
    this->DeactivateTextures(frame, table, p);
    this->Accumulation.Abort(win);
    return;
  }
  self->LastEarlyRayTermination = terminate;

  this->DeactivateTextures(frame, table, p);
  state->vtkglDisable(GL_DEPTH_TEST);
  state->vtkglDisable(GL_STENCIL_TEST);
  state->vtkglEnable(GL_BLEND); // the composite blends "over" (the reusing pass did not)
  state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  const bool ended = vtkPreIntegrationBlendModes::IsComposited(blendMode)
    ? this->Accumulation.End(
        win, frame.Viewport[0], frame.Viewport[1], frame.Viewport[2], frame.Viewport[3], error)
    : (this->Accumulation.Finish(
         win, frame.Viewport[0], frame.Viewport[1], frame.Viewport[2], frame.Viewport[3]),
        ResolveBlend(this->Blend, win, info, this->Accumulation.GetColorTexture(), error));
  if (!ended)
  {
    vtkErrorWithObjectMacro(self, "Cannot composite the volume: " << error << ".");
    return;
  }
  self->LastNumberOfSlices = slices;
}

//------------------------------------------------------------------------------
int vtkPreIntegratedVolumeMapper::vtkInternals::DrawBricks(vtkPreIntegratedVolumeMapper* self,
  vtkOpenGLRenderWindow* win, const vtkPreIntegrationInputInfo& info,
  const vtkPreIntegrationFrame& frame, const std::vector<int>& order,
  vtkPreIntegrationSlabPasses::Parameters& p)
{
  // Front to back (order) into the one accumulation target (composited once, at the end): each
  // brick's slices and entry slabs, clamped to its box, on the world lattice, so that a
  // slab cut by a brick boundary is the same slab split in two. The stencil marks of
  // early ray termination persist: the bricks behind opaque pixels are not shaded.
  const int filter = info.Property->GetInterpolationType() == VTK_NEAREST_INTERPOLATION
    ? vtkTextureObject::Nearest
    : vtkTextureObject::Linear;
  // Continuous (the slabs reach at most the bricks' ghost texels): each brick draws the
  // slabs whose front it holds, the same slabs as one texture. Otherwise (slabs longer
  // than 7 voxels: very coarse slices) the slabs are cut at the brick boundaries.
  const bool continuous = this->Bricks.Continuous(frame); // (as Draw decided)
  self->LastContinuousBricks = continuous;
  vtkPreIntegrationFrame brick;
  double lo[3], hi[3];
  int slices = 0, passes = 0;
  std::string error;
  for (const int i : order)
  {
    if (!this->Bricks.MakeFrame(frame, i, continuous, brick, lo, hi))
    {
      continue; // cropped away
    }
    bool empty = false; // its part of empty-space skipping's sub-box
    for (int k = 0; k < 3 && this->BrickSubBox; ++k)
    {
      lo[k] = std::max(lo[k], this->BrickSubLo[k]);
      hi[k] = std::min(hi[k], this->BrickSubHi[k]);
      empty = empty || !(hi[k] > lo[k]);
    }
    if (empty)
    {
      continue; // invisible (its entry slabs too: two slabs or more from a visible brick)
    }
    const vtkPreIntegrationSlabPasses::Geometry g =
      this->Slabs.Build(brick, continuous, lo, hi, false);
    if (g.SliceVerts + g.EntryVerts == 0)
    {
      continue; // behind the camera
    }
    if (!this->Slabs.Upload())
    {
      vtkErrorWithObjectMacro(self, "Could not upload the slice geometry.");
      return -1;
    }
    if (p.Shading)
    {
      // Before MakeResident: streaming may delete the last brick's gradient texture.
      this->Shading.Deactivate();
    }
    const bool gradients = p.Shading && this->Shading.UsesGradientTexture();
    if (!this->Bricks.MakeResident(win, i, info.Scalars, gradients, error))
    {
      vtkErrorWithObjectMacro(self, "Cannot render the volume: " << error << ".");
      return -1;
    }
    vtkTextureObject* texture = this->Bricks.GetTexture(i);
    texture->SetMinificationFilter(filter);
    texture->SetMagnificationFilter(filter);
    texture->Activate();
    if (p.Shading) // the brick's gradient texture and texture coordinates
    {
      this->SetBrickGradients(brick, i, gradients);
      this->Shading.Activate();
    }
    if (info.Mask) // the brick's part of the mask, the brick's texture coordinates
    {
      if (!this->Mask.MakeResident(win, i, error))
      {
        vtkErrorWithObjectMacro(self, "Cannot render the mask: " << error << ".");
        texture->Deactivate();
        return -1;
      }
      p.MaskTexture = this->Mask.GetTexture(i);
      p.MaskTexture->Activate();
    }
    int texels[6]; // (smooth labels pick among the brick texture's texels)
    this->Bricks.GetBrickTexels(i, texels);
    for (int k = 0; k < 3; ++k)
    {
      p.VolumeSize[k] = texels[2 * k + 1] - texels[2 * k] + 1;
    }
    p.VolumeTexture = texture;
    this->Slabs.Draw(self, win, brick, g, p);
    texture->Deactivate();
    p.VolumeTexture = nullptr;
    if (p.MaskTexture)
    {
      p.MaskTexture->Deactivate();
      p.MaskTexture = nullptr;
    }
    slices += g.Slices;
    passes += this->Slabs.GetLastTerminationPasses();
  }
  self->LastNumberOfTerminationPasses = passes;
  return slices;
}

//------------------------------------------------------------------------------
void vtkPreIntegratedVolumeMapper::vtkInternals::SetBrickGradients(
  const vtkPreIntegrationFrame& brick, int i, bool textures)
{
  // Brick i's gradient textures, one per lit channel (textures: none where the shader
  // computes the gradients: smooth labels, nearest interpolation), and its texels.
  vtkTextureObject* channels[3] = { nullptr, nullptr, nullptr };
  for (int k = 1; textures && k < this->Shading.GetNumberOfChannels(); ++k)
  {
    channels[k - 1] = this->Bricks.GetGradientTexture(i, k);
  }
  this->Shading.SetBrick(brick, textures ? this->Bricks.GetGradientTexture(i) : nullptr, channels);
  int texels[6];
  this->Bricks.GetBrickTexels(i, texels);
  const int size[3] = { texels[1] - texels[0] + 1, texels[3] - texels[2] + 1,
    texels[5] - texels[4] + 1 };
  this->Shading.SetNearestTexels(size);
}

//------------------------------------------------------------------------------
bool vtkPreIntegratedVolumeMapper::vtkInternals::TerminationWanted(
  vtkPreIntegratedVolumeMapper* self, vtkOpenGLRenderWindow* win,
  const vtkPreIntegrationInputInfo& info)
{
  // The last mask of a frame counts the pixels that ended (read a frame later, when its
  // work is done). Where fewer than TerminationMinimumOpaque of the slices' pixels did,
  // the masks and the stencil test cost more than they save: the next
  // TerminationRestFrames frames go without them (the same picture, within what the
  // threshold leaves out), then it is tried again; a change of the mapper, the property
  // (its transfer functions) or the data cuts the rest to TerminationRestAfterChange
  // frames. (Not to none: under a change every frame, a time series or an animated
  // function, every frame would draw the masks where they save nothing.) The camera's
  // changes wait for the try.
  const vtkMTimeType key = std::max(
    { self->GetMTime(), info.Property->GetMTime(), info.Image->GetMTime() });
  if (key != this->TerminationKey)
  {
    this->TerminationKey = key;
    this->TerminationRest = std::min(this->TerminationRest, TerminationRestAfterChange);
  }
  if (this->TerminationPending)
  {
    this->TerminationPending = false;
    const double opaque = this->Accumulation.ReadMarks();
    if (opaque >= 0.0 && opaque < TerminationMinimumOpaque)
    {
      this->TerminationRest = TerminationRestFrames;
    }
  }
  if (this->TerminationRest > 0)
  {
    --this->TerminationRest;
    return false;
  }
  this->TerminationPending = this->Accumulation.ResetMarks(win);
  return true;
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkPreIntegratedVolumeMapper::vtkInternals::ActivateTextures(
  vtkPreIntegratedVolumeMapper* self, const vtkPreIntegrationInputInfo& info,
  const vtkPreIntegrationFrame& frame, const vtkPreIntegrationTableTextures::Entry& table,
  vtkTextureObject* volumeTex)
{
  const int filter = info.Property->GetInterpolationType() == VTK_NEAREST_INTERPOLATION
    ? vtkTextureObject::Nearest
    : vtkTextureObject::Linear;
  if (volumeTex) // (bricks: DrawBricks activates each)
  {
    volumeTex->SetMinificationFilter(filter);
    volumeTex->SetMagnificationFilter(filter);
    volumeTex->Activate();
  }
  table.Texture->Activate();
  if (frame.UseDepth)
  {
    this->Depth.GetTexture()->Activate();
  }
  if (info.Mask && volumeTex)
  {
    this->Mask.GetTexture()->Activate();
  }
  if (info.LabelMap)
  {
    this->LabelTables->Activate();
  }
  if (info.LabelGradientOpacity)
  {
    this->LabelGradients->Activate();
  }
  vtkTextureObject* front = nullptr;
  if (this->Shading.IsActive())
  {
    this->Shading.Activate();
    // A cached entry keeps its front table when the lighting weights change.
    // (Several channels weigh their ends 1/2 each, or by the dependent colours' fractions.)
    front = this->Shading.GetShade() && !info.IsMultiChannel() &&
        self->GetSlabLighting() == vtkPreIntegratedVolumeMapper::FrontWeightedLighting
      ? table.FrontTexture.Get()
      : nullptr;
    if (front)
    {
      front->Activate();
    }
  }
  return front;
}

//------------------------------------------------------------------------------
void vtkPreIntegratedVolumeMapper::vtkInternals::DeactivateTextures(
  const vtkPreIntegrationFrame& frame, const vtkPreIntegrationTableTextures::Entry& table,
  const vtkPreIntegrationSlabPasses::Parameters& p)
{
  if (p.FrontTexture)
  {
    p.FrontTexture->Deactivate();
  }
  if (p.Shading)
  {
    this->Shading.Deactivate();
  }
  if (frame.UseDepth)
  {
    this->Depth.GetTexture()->Deactivate();
  }
  if (p.BlendTexture)
  {
    p.BlendTexture->Deactivate();
  }
  table.Texture->Deactivate();
  for (int k = 1; k < p.Components; ++k)
  {
    p.ComponentTables[k - 1]->Deactivate();
  }
  for (vtkTextureObject* t :
    { p.FractionTexture, p.ColorTable, p.MaskTexture, p.LabelTables, p.LabelGradientOpacity })
  {
    if (t)
    {
      t->Deactivate();
    }
  }
  if (p.VolumeTexture)
  {
    p.VolumeTexture->Deactivate();
  }
}

//------------------------------------------------------------------------------
int vtkPreIntegratedVolumeMapper::vtkInternals::SkipChannels(const vtkPreIntegrationInputInfo& info,
  const vtkPreIntegrationTableTextures::Entry& table, vtkPreIntegrationEmptySpace::Channel* out)
{
  // A brick is invisible where every channel's opacity is 0 over its range (widened by a
  // table bin): one scalar's, the mixed components', a dependent input's opacity channel.
  auto bin = [](const vtkPreIntegrationTableTextures::Entry* e)
  { return (e->Range[1] - e->Range[0]) / (e->Size - 1); };
  if (!info.IsMultiChannel())
  {
    // (a label map: above every label's opacity)
    out[0].Opacity = info.LabelMap ? this->LabelMap.GetVisibleOpacity()
                                   : info.Property->GetScalarOpacity(0);
    out[0].Bin = bin(&table);
    return 1;
  }
  const int count = info.IsMixed() ? info.Components : 1;
  for (int k = 0; k < count; ++k)
  {
    out[k].Opacity = this->Components.GetComponentProperty(k)->GetScalarOpacity(0);
    out[k].Bin = bin(this->ComponentTables.GetEntry(k));
  }
  if (info.Dependent == 4)
  {
    // RGBA: the opacity at lo + clamp(raw) (hi - lo), raw the texel value of the data
    // value v (vtkPreIntegrationVolumeTexture::UploadRGBA).
    const double* r = this->GetComponentRange(3);
    const double w = r[1] - r[0];
    vtkPreIntegrationEmptySpace::Channel& c = out[0];
    c.Offset = r[0];
    switch (info.Scalars->GetDataType())
    {
      case VTK_UNSIGNED_CHAR:
        c.Scale = w / 255.0;
        break;
      case VTK_UNSIGNED_SHORT:
        c.Scale = w / 65535.0;
        break;
      case VTK_SIGNED_CHAR:
        c.Scale = w / 127.0;
        c.Low = 0.0;
        c.High = 127.0;
        break;
      case VTK_SHORT:
        c.Scale = w / 32767.0;
        c.Low = 0.0;
        c.High = 32767.0;
        break;
      case VTK_FLOAT:
        c.Scale = w;
        c.Low = 0.0;
        c.High = 1.0;
        break;
      default: // normalised per component: the data value itself
        c.Offset = 0.0;
    }
  }
  return count;
}

//------------------------------------------------------------------------------
void vtkPreIntegratedVolumeMapper::vtkInternals::SetComponentParameters(
  const vtkPreIntegrationInputInfo& info, vtkPreIntegrationSlabPasses::Parameters& p)
{
  // Channel k holds u = (v - lo) / (hi - lo) of its component; its table coordinate is
  // ((lo + u (hi - lo)) - R0) (N-1) / (N W) + 0.5 / N over the table's range [R0, R0 + W].
  auto coordinates = [&](int channel, const vtkPreIntegrationTableTextures::Entry* e)
  {
    const double* r = this->GetComponentRange(channel);
    const double n = e->Size;
    const double f = (n - 1) / (n * (e->Range[1] - e->Range[0]));
    p.ComponentScale[channel] = static_cast<float>((r[1] - r[0]) * f);
    p.ComponentBias[channel] = static_cast<float>((r[0] - e->Range[0]) * f + 0.5 / n);
  };
  p.Dependent = info.Dependent;
  if (info.Dependent > 0)
  {
    // LA: channel 0 the colour table's coordinate, 1 the opacity table's. RGBA: the raw
    // alpha, clamped, is the opacity table's coordinate over its range (VTK's rule); the
    // raw colours are the colours.
    const vtkPreIntegrationTableTextures::Entry* opacity = this->ComponentTables.GetEntry(0);
    const double n = opacity->Size;
    if (info.Dependent == 2)
    {
      const vtkPreIntegrationTableTextures::Entry* color = this->ComponentTables.GetEntry(1);
      coordinates(0, color);
      coordinates(1, opacity);
      p.ColorTable = color->Texture;
      p.ColorTable->Activate();
    }
    else
    {
      p.ComponentScale[3] = static_cast<float>((n - 1) / n);
      p.ComponentBias[3] = static_cast<float>(0.5 / n);
    }
    p.FractionTexture = opacity->FrontTexture; // (pre-integrated)
    if (p.FractionTexture)
    {
      p.FractionTexture->Activate();
    }
    return;
  }
  p.Components = info.Components;
  for (int k = 0; k < info.Components; ++k)
  {
    const vtkPreIntegrationTableTextures::Entry* e = this->ComponentTables.GetEntry(k);
    coordinates(k, e);
    const double w = info.ComponentWeights[k];
    p.ComponentWeight2[k] = static_cast<float>(w * w);
    if (k > 0)
    {
      p.ComponentTables[k - 1] = e->Texture;
      e->Texture->Activate();
    }
  }
}

//------------------------------------------------------------------------------
const double* vtkPreIntegratedVolumeMapper::vtkInternals::BlendRange()
{
  // VTK's normalized scalar: 0 .. 1 over the data's range (a flat volume: +-0.5 around it).
  const double* r = this->GetScalarRange();
  const bool flat = !(r[1] > r[0]);
  this->BlendScalarRange[0] = flat ? r[0] - 0.5 : r[0];
  this->BlendScalarRange[1] = flat ? r[1] + 0.5 : r[1];
  return this->BlendScalarRange;
}

//------------------------------------------------------------------------------
namespace
{
// The isosurface mode's iso-values as the shader's scalar (v scale + bias), sorted (VTK's
// ray caster sorts them too); none in the other modes.
void SetIsoValues(const vtkPreIntegrationInputInfo& info, double scale, double bias,
  vtkPreIntegrationSlabPasses::Parameters& p)
{
  p.IsoValues.clear();
  if (info.BlendMode == vtkPreIntegrationBlendModes::IsoSurface)
  {
    vtkContourValues* values = info.Property->GetIsoSurfaceValues();
    for (int i = 0; i < std::min(values->GetNumberOfContours(), MaximumIsoValues); ++i)
    {
      p.IsoValues.push_back(static_cast<float>(values->GetValue(i) * scale + bias));
    }
    std::sort(p.IsoValues.begin(), p.IsoValues.end());
  }
}
}

//------------------------------------------------------------------------------
void vtkPreIntegratedVolumeMapper::vtkInternals::SetBlendParameters(
  vtkPreIntegratedVolumeMapper* self, const vtkPreIntegrationInputInfo& info,
  const vtkPreIntegrationFrame& frame, vtkPreIntegrationSlabPasses::Parameters& p)
{
  // The slabs see VTK's normalized scalar s = (v * scale - lo) / (hi - lo).
  const double* r = this->BlendScalarRange;
  const double width = r[1] - r[0];
  p.ScalarScaleBias[0] = static_cast<float>(this->GetValueScale() / width);
  p.ScalarScaleBias[1] = static_cast<float>(-r[0] / width);
  p.BlendMode = info.BlendMode;
  p.BlendTexture = this->Blend.GetTexture();
  p.BlendTexture->Activate();
  p.SelectByDepth = vtkPreIntegrationBlendModes::SelectsByDepth(p.BlendMode, info.Dependent > 0);
  if (info.IsMultiChannel()) // per channel (vtkPreIntegrationBlendModes::UpdateChannels)
  {
    const vtkPreIntegrationBlendModes::Channels& c = this->Blend.GetChannels();
    std::copy(c.Scale, c.Scale + 4, p.ComponentScale);
    std::copy(c.Bias, c.Bias + 4, p.ComponentBias);
    std::copy(c.Factor, c.Factor + 4, p.ComponentFactor);
    std::copy(c.AverageLow, c.AverageLow + 4, p.AverageLow);
    std::copy(c.AverageHigh, c.AverageHigh + 4, p.AverageHigh);
    SetIsoValues(info, c.IsoScale, c.IsoBias, p);
    return;
  }
  const double* avg = self->AverageIPScalarRange;
  p.AverageRange[0] = static_cast<float>((avg[0] - r[0]) / width);
  p.AverageRange[1] = static_cast<float>((avg[1] - r[0]) / width);
  // VTK's additive mode scales the opacity by sample distance / unit distance per sample.
  const double unit = info.Property->GetScalarOpacityUnitDistance(0);
  p.AdditiveScale = static_cast<float>(unit > 0.0 ? frame.Distance / unit : frame.Distance);
  SetIsoValues(info, 1.0 / width, -r[0] / width, p);
}
