// vtkPreIntegrationSlabPasses: the frame's slice, entry and exit geometry, its vertex
// buffer and arrays, and the front-to-back passes that draw it (with early ray
// termination's masks between runs of slices). Knows nothing of the vtkVolumeProperty,
// of how the empty-space bounds were drawn, nor of window lifetimes.
#include "vtkPreIntegrationSlabPasses.h"

#include "vtkMatrix4x4.h"
#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkPreIntegrationAbandon.h"
#include "vtkPreIntegrationAccumulationBuffer.h"
#include "vtkPreIntegrationFrame.h"
#include "vtkPreIntegrationMultiVolume.h"
#include "vtkPreIntegrationShading.h"
#include "vtkPreIntegrationSlicer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtkPreIntegrationGL.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <string>

//------------------------------------------------------------------------------
vtkPreIntegrationSlabPasses::vtkPreIntegrationSlabPasses()
{
  this->NewBuffers();
}

//------------------------------------------------------------------------------
vtkPreIntegrationSlabPasses::~vtkPreIntegrationSlabPasses() = default;

//------------------------------------------------------------------------------
void vtkPreIntegrationSlabPasses::NewBuffers()
{
  this->VBO = vtkSmartPointer<vtkOpenGLBufferObject>::New();
  this->SliceVAO = vtkSmartPointer<vtkOpenGLVertexArrayObject>::New();
  this->EntryVAO = vtkSmartPointer<vtkOpenGLVertexArrayObject>::New();
  this->ExitVAO = vtkSmartPointer<vtkOpenGLVertexArrayObject>::New();
  this->Programs[0] = this->Programs[1] = this->Programs[2] = nullptr;
}

//------------------------------------------------------------------------------
void vtkPreIntegrationSlabPasses::Release(vtkWindow* win)
{
  this->Shaders.Release(win);
  this->VBO->ReleaseGraphicsResources();
  this->SliceVAO->ReleaseGraphicsResources();
  this->EntryVAO->ReleaseGraphicsResources();
  this->ExitVAO->ReleaseGraphicsResources();
  this->Programs[0] = this->Programs[1] = this->Programs[2] = nullptr;
}

//------------------------------------------------------------------------------
void vtkPreIntegrationSlabPasses::Drop()
{
  for (vtkObject* o : std::initializer_list<vtkObject*>{
         this->VBO, this->SliceVAO, this->EntryVAO, this->ExitVAO })
  {
    vtkPreIntegrationAbandon(o);
  }
  this->Shaders.Drop();
  this->NewBuffers();
}

//------------------------------------------------------------------------------
size_t vtkPreIntegrationSlabPasses::GetMemorySize() const
{
  return sizeof(float) * (this->VBO->GetHandle() ? this->Vertices.size() : 0);
}

//------------------------------------------------------------------------------
vtkPreIntegrationSlabPasses::Geometry vtkPreIntegrationSlabPasses::Build(
  const vtkPreIntegrationFrame& frame, bool skip, const double subLo[3], const double subHi[3],
  bool reuse)
{
  Geometry g;
  this->Vertices.clear();
  this->Planes.clear();
  double zMin = 0.0, zTop = 0.0;
  vtkPreIntegrationSlicer::ZRange(frame.Corners, zMin, zTop);
  if (frame.WorldLattice)
  {
    // The first lattice point zO + j d at or in front of the nearest corner: the planes
    // zTop - (m + 1/2) d are then the world's, whatever part of the volume this box is.
    const double zO = frame.WorldOriginZ;
    zTop = zO + std::ceil((zTop - zO) / frame.Distance) * frame.Distance;
  }
  int slices = 0;
  if (skip)
  {
    // The sub-box on the whole box's plane lattice (anchored at its nearest corner).
    this->SubBox.resize(1);
    for (int c = 0; c < 8; ++c)
    {
      const double p[4] = { (c & 1) ? subHi[0] : subLo[0], (c & 2) ? subHi[1] : subLo[1],
        (c & 4) ? subHi[2] : subLo[2], 1.0 };
      double e[4];
      frame.IndexToEye->MultiplyPoint(p, e);
      for (int k = 0; k < 3; ++k)
      {
        this->SubBox[0][3 * c + k] = e[k] / e[3];
      }
    }
    slices = vtkPreIntegrationSlicer::BuildBrickSlices(
      this->SubBox, zTop, frame.Distance, frame.ZCut, this->Vertices, &this->Planes);
  }
  else if (frame.WorldLattice)
  {
    // The whole box as the one brick, sliced on the anchor above.
    this->SubBox.resize(1);
    std::copy(&frame.Corners[0][0], &frame.Corners[0][0] + 24, this->SubBox[0].begin());
    slices = vtkPreIntegrationSlicer::BuildBrickSlices(
      this->SubBox, zTop, frame.Distance, frame.ZCut, this->Vertices, &this->Planes);
  }
  else
  {
    slices = vtkPreIntegrationSlicer::BuildSlices(
      frame.Corners, frame.Distance, frame.ZCut, this->Vertices, zTop, &this->Planes);
  }
  // Nearest first (the slicer gives the farthest first): slabs are composited front to
  // back, so that early ray termination can stop the pixels that became opaque.
  std::vector<float> sorted(this->Vertices.size());
  size_t at = 0;
  std::reverse(this->Planes.begin(), this->Planes.end());
  for (auto& plane : this->Planes)
  {
    std::copy_n(this->Vertices.begin() + 3 * plane[1], 3 * plane[2], sorted.begin() + at);
    plane[1] = static_cast<int>(at / 3);
    at += 3 * static_cast<size_t>(plane[2]);
  }
  this->Vertices.swap(sorted);
  this->BoundSlices(frame);
  g.Slices = slices;
  g.ZTop = zTop;
  g.SliceVerts = static_cast<int>(this->Vertices.size() / 3);
  g.EntryVerts = vtkPreIntegrationSlicer::BuildEntry(
    frame.Corners, frame.Perspective, frame.ZCut, this->Vertices);
  g.ExitVerts = reuse ? vtkPreIntegrationSlicer::BuildExit(
                         frame.Corners, frame.Perspective, frame.ZCut, this->Vertices)
                     : 0;
  return g;
}

//------------------------------------------------------------------------------
void vtkPreIntegrationSlabPasses::BoundSlices(const vtkPreIntegrationFrame& frame)
{
  // The slices' vertices (eye coordinates, all in front of the near plane) projected:
  // early ray termination's masks need not cover the pixels that no slice reaches.
  const float* m = frame.Projection; // column-major
  double lo[2] = { 1.0, 1.0 }, hi[2] = { -1.0, -1.0 };
  for (size_t v = 0; v + 2 < this->Vertices.size(); v += 3)
  {
    const double x = this->Vertices[v], y = this->Vertices[v + 1], z = this->Vertices[v + 2];
    const double w = m[3] * x + m[7] * y + m[11] * z + m[15];
    if (w <= 0.0)
    {
      lo[0] = lo[1] = -1.0; // (not expected) the whole viewport
      hi[0] = hi[1] = 1.0;
      break;
    }
    for (int k = 0; k < 2; ++k)
    {
      const double c = (m[k] * x + m[4 + k] * y + m[8 + k] * z + m[12 + k]) / w;
      lo[k] = std::min(lo[k], c);
      hi[k] = std::max(hi[k], c);
    }
  }
  this->SliceRect[0] = lo[0];
  this->SliceRect[1] = lo[1];
  this->SliceRect[2] = hi[0];
  this->SliceRect[3] = hi[1];
}

//------------------------------------------------------------------------------
bool vtkPreIntegrationSlabPasses::Upload()
{
  return this->VBO->Upload(this->Vertices, vtkOpenGLBufferObject::ArrayBuffer);
}

//------------------------------------------------------------------------------
void vtkPreIntegrationSlabPasses::Draw(vtkObject* owner, vtkOpenGLRenderWindow* win,
  const vtkPreIntegrationFrame& frame, const Geometry& g, const Parameters& p)
{
  // Front to back: the entry slabs, the slices, the exit slabs (reuse only).
  using Shaders = vtkPreIntegrationSlabShaders;
  this->TerminationPasses = 0;
  for (const int pass : { Shaders::EntryPass, Shaders::SlicePass, Shaders::ExitPass })
  {
    const int first = pass == Shaders::SlicePass
      ? 0
      : (pass == Shaders::EntryPass ? g.SliceVerts : g.SliceVerts + g.EntryVerts);
    const int count = pass == Shaders::SlicePass
      ? g.SliceVerts
      : (pass == Shaders::EntryPass ? g.EntryVerts : g.ExitVerts);
    if (count == 0)
    {
      continue;
    }
    if (!this->DrawPass(owner, win, frame, g.ZTop, p, pass, first, count))
    {
      break;
    }
  }
}

//------------------------------------------------------------------------------
bool vtkPreIntegrationSlabPasses::IsLit(const Parameters& p)
{
  // vtkPreIntegrationShading::Prepare is active only in the modes that are lit.
  return p.Shading != nullptr;
}

//------------------------------------------------------------------------------
bool vtkPreIntegrationSlabPasses::DrawPass(vtkObject* owner, vtkOpenGLRenderWindow* win,
  const vtkPreIntegrationFrame& frame, double zTop, const Parameters& p, int pass, int first,
  int count)
{
  using Shaders = vtkPreIntegrationSlabShaders;
  vtkOpenGLState* state = win->GetState();
  const bool slicePass = pass == Shaders::SlicePass;
  const bool tested = slicePass && (p.Skip || p.Terminate);
  Shaders::Variant variant;
  variant.Pass = pass;
  variant.PreIntegrated = p.PreIntegrated;
  variant.Reuse = p.Reuse;
  variant.SamplesPerSlab = p.SamplesPerSlab;
  variant.Nearest = p.Nearest && p.PreIntegrated;
  variant.Components = p.Components;
  variant.Dependent = p.Dependent;
  variant.Mask = p.MaskTexture != nullptr;
  variant.LabelMap = p.LabelTables != nullptr;
  variant.LabelGradientOpacity = p.LabelTables && p.LabelGradientOpacity;
  variant.SmoothLabels = p.SmoothLabels;
  variant.SmoothMask = p.SmoothMask && variant.LabelMap;
  variant.EarlyTests = tested;
  variant.BlendMode = p.BlendMode;
  variant.IsoValues = static_cast<int>(p.IsoValues.size());
  variant.Cropping = frame.CroppingMask != 0;
  if (p.MultiVolume)
  {
    p.MultiVolume->Configure(variant);
  }
  // The blend modes other than composite and isosurface are unlit (as VTK's maximum,
  // minimum, average and additive modes); the isosurface is lit where the property shades
  // and has a gradient opacity, without front table (see IsLit).
  if (IsLit(p))
  {
    p.Shading->Configure(variant);
    variant.FrontTable = p.BlendMode == 0 && p.FrontTexture != nullptr;
  }
  const std::string vs = Shaders::Vertex(variant, frame);
  const std::string fs = Shaders::Fragment(variant, frame);
  if (p.Reuse)
  {
    // The reusing slice and entry passes blend in their shader and keep their back
    // samples; the exit pass blends.
    const bool keeps = pass != Shaders::ExitPass;
    if (keeps)
    {
      state->vtkglDisable(GL_BLEND);
    }
    else
    {
      state->vtkglEnable(GL_BLEND);
    }
    p.Accumulation->DrawToBoth(keeps);
  }
  // Only the slices are bounded and terminated; the entry and exit slabs are one layer
  // each.
  if (slicePass)
  {
    SetSliceTests(win, p);
  }
  else
  {
    state->vtkglDisable(GL_DEPTH_TEST);
    state->vtkglDisable(GL_STENCIL_TEST);
  }
  if (p.SelectByDepth) // (no bounds, no termination in the blend modes)
  {
    state->vtkglEnable(GL_DEPTH_TEST);
    state->vtkglDepthFunc(GL_LESS);
    state->vtkglDepthMask(GL_TRUE);
  }
  // Our own bounded cache, not the window's (which keeps every variant it compiled).
  vtkShaderProgram* program = this->Shaders.Ready(win, vs, fs);
  if (!program)
  {
    vtkErrorWithObjectMacro(owner, "Could not compile the volume shaders.");
    return false;
  }
  vtkOpenGLVertexArrayObject* vao = pass == Shaders::SlicePass
    ? this->SliceVAO
    : (pass == Shaders::EntryPass ? this->EntryVAO : this->ExitVAO);
  // (weak: a program evicted and deleted is never taken for a new one at its address)
  vtkWeakPointer<vtkShaderProgram>& lastProgram = this->Programs[pass];
  if (lastProgram != program)
  {
    vao->ShaderProgramChanged(); // another variant: rebind the attribute
    lastProgram = program;
  }
  vao->Bind();
  if (!vao->AddAttributeArray(
        program, this->VBO, "vertexEC", 0, 3 * sizeof(float), VTK_FLOAT, 3, false))
  {
    vtkErrorWithObjectMacro(owner, "Could not bind the slice vertices.");
    vao->Release();
    return false;
  }
  SetPassUniforms(program, frame, zTop, p, pass);
  bool ok = true;
  if (slicePass && (p.NearBound || p.Terminate))
  {
    ok = this->DrawSlices(owner, win, p, program, vao);
  }
  else
  {
    glDrawArrays(GL_TRIANGLES, first, count);
  }
  vao->Release();
  return ok;
}

//------------------------------------------------------------------------------
void vtkPreIntegrationSlabPasses::SetSliceTests(vtkOpenGLRenderWindow* win, const Parameters& p)
{
  vtkOpenGLState* state = win->GetState();
  if (p.Skip && p.FarBound)
  {
    state->vtkglEnable(GL_DEPTH_TEST);
    state->vtkglDepthFunc(GL_LEQUAL);
  }
  else
  {
    state->vtkglDisable(GL_DEPTH_TEST);
  }
  // The stencil holds the near bound's group (255: no visible brick) and 255 where early
  // ray termination found the pixel opaque; DrawSlices sets the reference per run.
  if ((p.Skip && p.NearBound) || p.Terminate)
  {
    state->vtkglEnable(GL_STENCIL_TEST);
    state->vtkglStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    state->vtkglStencilMask(0);
  }
  else
  {
    state->vtkglDisable(GL_STENCIL_TEST);
  }
}

//------------------------------------------------------------------------------
bool vtkPreIntegrationSlabPasses::DrawSlices(vtkObject* owner, vtkOpenGLRenderWindow* win,
  const Parameters& p, vtkShaderProgram* program, vtkOpenGLVertexArrayObject* vao)
{
  // Runs of slices: one near-bound group each (the stencil test lets group g through where
  // the near bound's group is <= g; without the near bound the reference 254 lets every
  // pixel through but the terminated ones), and with early ray termination at most
  // TerminationInterval slices, after which the opaque pixels are marked (stencil 255).
  // Opacity only grows front to back: a marked pixel stays opaque, and its later slabs
  // would change it by less than 1 - threshold of their colour.
  vtkOpenGLState* state = win->GetState();
  const bool nearBound = p.Skip && p.NearBound;
  const int groupSize = std::max(p.GroupSize, 1);
  const int interval = p.Terminate ? std::max(p.TerminationInterval, 1) : 0;
  int sinceMask = 0;
  for (size_t i = 0; i < this->Planes.size();)
  {
    const int g = nearBound ? this->Planes[i][0] / groupSize : 254;
    const int start = this->Planes[i][1];
    int end = start;
    for (; i < this->Planes.size() && (!nearBound || this->Planes[i][0] / groupSize == g) &&
         (interval == 0 || sinceMask < interval);
         ++i, ++sinceMask)
    {
      end = this->Planes[i][1] + this->Planes[i][2];
    }
    state->vtkglStencilFunc(GL_GEQUAL, std::min(g, 254), 0xFF);
    glDrawArrays(GL_TRIANGLES, start, end - start);
    if (interval > 0 && sinceMask >= interval && i < this->Planes.size())
    {
      if (!this->MarkOpaque(owner, win, p, program, vao, false))
      {
        return false;
      }
      ++this->TerminationPasses;
      sinceMask = 0;
    }
  }
  // The pixels that ended, counted (the mapper rests the masks where almost none do).
  return interval == 0 || !p.CountMarks || this->MarkOpaque(owner, win, p, program, vao, true);
}

//------------------------------------------------------------------------------
bool vtkPreIntegrationSlabPasses::MarkOpaque(vtkObject* owner, vtkOpenGLRenderWindow* win,
  const Parameters& p, vtkShaderProgram* program, vtkOpenGLVertexArrayObject* vao, bool count)
{
  std::string error;
  if (!p.Accumulation->MarkOpaque(
        win, p.TerminationThreshold, p.TerminationFetch, this->SliceRect, error, count))
  {
    vtkErrorWithObjectMacro(owner, "Cannot terminate rays: " << error << ".");
    return false;
  }
  // The slices' program, vertex array and tests again.
  win->GetShaderCache()->ReadyShaderProgram(program);
  vao->Bind();
  SetSliceTests(win, p);
  return true;
}

//------------------------------------------------------------------------------
void vtkPreIntegrationSlabPasses::SetPassUniforms(vtkShaderProgram* program,
  const vtkPreIntegrationFrame& frame, double zTop, const Parameters& p, int pass)
{
  using Shaders = vtkPreIntegrationSlabShaders;
  const float depthToEye[2] = { static_cast<float>(frame.DepthA),
    static_cast<float>(frame.DepthB) };
  const float viewportOrigin[2] = { 0.0f, 0.0f }; // the float target is the viewport
  const int numClip = static_cast<int>(frame.ClipPlanes.size() / 4);
  program->SetUniformMatrix4x4("projection", const_cast<float*>(frame.Projection));
  program->SetUniformMatrix4x4("eyeToTexture", const_cast<float*>(frame.EyeToTexture));
  program->SetUniformf("sampleDistance", static_cast<float>(frame.Distance));
  if (p.MultiVolume)
  {
    p.MultiVolume->SetUniforms(program);
  }
  else
  {
    program->SetUniformi("volumeTex", p.VolumeTexture->GetTextureUnit());
    program->SetUniformi("tableTex", p.TableTexture->GetTextureUnit());
  }
  if (frame.UseDepth)
  {
    program->SetUniformi("depthTex", p.DepthTexture->GetTextureUnit());
  }
  if (p.MaskTexture)
  {
    program->SetUniformi("maskTex", p.MaskTexture->GetTextureUnit());
  }
  if (p.LabelTables)
  {
    program->SetUniformi("labelTableTex", p.LabelTables->GetTextureUnit());
    if (p.LabelGradientOpacity)
    {
      program->SetUniformi("labelGradientOpacityTex", p.LabelGradientOpacity->GetTextureUnit());
    }
  }
  if (p.SmoothLabels)
  {
    const float size[3] = { static_cast<float>(p.VolumeSize[0]),
      static_cast<float>(p.VolumeSize[1]), static_cast<float>(p.VolumeSize[2]) };
    program->SetUniform3f("volumeSize", size);
  }
  program->SetUniform2f("scalarScaleBias", p.ScalarScaleBias);
  if (p.Components > 1)
  {
    static const char* const tables[3] = { "tableTex1", "tableTex2", "tableTex3" };
    for (int k = 1; k < p.Components; ++k)
    {
      program->SetUniformi(tables[k - 1], p.ComponentTables[k - 1]->GetTextureUnit());
    }
    program->SetUniform4f("componentScale", p.ComponentScale);
    program->SetUniform4f("componentBias", p.ComponentBias);
    program->SetUniform4f("componentWeight2", p.ComponentWeight2);
  }
  if (p.Dependent > 0)
  {
    program->SetUniform4f("componentScale", p.ComponentScale);
    program->SetUniform4f("componentBias", p.ComponentBias);
    if (p.FractionTexture)
    {
      program->SetUniformi("fractionTex", p.FractionTexture->GetTextureUnit());
    }
    if (p.ColorTable)
    {
      program->SetUniformi("colorTex", p.ColorTable->GetTextureUnit());
    }
  }
  program->SetUniform3f("boxLo", frame.BoxLo);
  program->SetUniform3f("boxHi", frame.BoxHi);
  program->SetUniform2f("viewportOrigin", viewportOrigin);
  program->SetUniform2f("depthToEye", depthToEye);
  program->SetUniformf("sliceTop", static_cast<float>(zTop));
  if (pass == Shaders::ExitPass)
  {
    program->SetUniformf("boxEpsilon", 1e-5f);
  }
  if (pass == Shaders::EntryPass && frame.Owned)
  {
    program->SetUniform3f("ownLo", frame.OwnLo);
    program->SetUniform3f("ownHi", frame.OwnHi);
  }
  if (IsLit(p)) // the blend modes but the shaded isosurface are unlit (see DrawPass)
  {
    p.Shading->SetUniforms(program);
    if (p.FrontTexture && p.BlendMode == 0)
    {
      program->SetUniformi("frontTex", p.FrontTexture->GetTextureUnit());
    }
  }
  if (numClip > 0)
  {
    program->SetUniform4fv("clipPlanes", numClip, frame.ClipPlanes.data());
  }
  if (p.BlendMode > 0)
  {
    program->SetUniformi("blendTex", p.BlendTexture->GetTextureUnit());
    program->SetUniformf("blendTexSize", 4096.0f); // vtkPreIntegrationBlendModes::TextureSize
    if (p.Components > 1 || p.Dependent > 0)
    {
      program->SetUniform4f("componentFactor", p.ComponentFactor);
      program->SetUniform4f("averageLow", p.AverageLow);
      program->SetUniform4f("averageHigh", p.AverageHigh);
    }
    else
    {
      program->SetUniform2f("averageRange", p.AverageRange);
      program->SetUniformf("additiveScale", p.AdditiveScale);
    }
    if (!p.IsoValues.empty())
    {
      program->SetUniform1fv(
        "isoValues", static_cast<int>(p.IsoValues.size()), p.IsoValues.data());
    }
  }
  if (frame.CroppingMask != 0)
  {
    program->SetUniform3f("cropLo", frame.CropLo);
    program->SetUniform3f("cropHi", frame.CropHi);
    program->SetUniformi("croppingMask", frame.CroppingMask);
  }
}
