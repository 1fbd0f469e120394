// vtkPreIntegrationEmptySpace: the empty-space decision of a frame (sub-box to slice)
// and the ray-bound passes over the visible bricks' boundary surface. Knows nothing of
// the vtkVolumeProperty beyond the scalar opacity, nor of the slab shaders' arithmetic.
#include "vtkPreIntegrationEmptySpace.h"

#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkPreIntegrationAbandon.h"
#include "vtkPreIntegrationBoundsFS.h"
#include "vtkPreIntegrationBoundsVS.h"
#include "vtkPreIntegrationFrame.h"
#include "vtkShaderProgram.h"
#include "vtkType.h"
#include "vtkPreIntegrationGL.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <string>

//------------------------------------------------------------------------------
vtkPreIntegrationEmptySpace::vtkPreIntegrationEmptySpace()
{
  this->NewBuffers();
}

//------------------------------------------------------------------------------
vtkPreIntegrationEmptySpace::~vtkPreIntegrationEmptySpace() = default;

//------------------------------------------------------------------------------
void vtkPreIntegrationEmptySpace::NewBuffers()
{
  this->SurfaceVBO = vtkSmartPointer<vtkOpenGLBufferObject>::New();
  this->SurfaceVAO = vtkSmartPointer<vtkOpenGLVertexArrayObject>::New();
  this->SurfaceProgram = nullptr;
  this->SurfaceUploaded = false;
}

//------------------------------------------------------------------------------
void vtkPreIntegrationEmptySpace::Release()
{
  this->SurfaceVBO->ReleaseGraphicsResources();
  this->SurfaceVAO->ReleaseGraphicsResources();
  this->SurfaceProgram = nullptr;
  this->SurfaceUploaded = false;
}

//------------------------------------------------------------------------------
void vtkPreIntegrationEmptySpace::Drop()
{
  for (vtkObject* o : std::initializer_list<vtkObject*>{ this->SurfaceVBO, this->SurfaceVAO })
  {
    vtkPreIntegrationAbandon(o);
  }
  this->NewBuffers();
}

//------------------------------------------------------------------------------
size_t vtkPreIntegrationEmptySpace::GetMemorySize() const
{
  return sizeof(float) * (this->SurfaceUploaded ? this->SurfaceVertices.size() : 0);
}

//------------------------------------------------------------------------------
vtkPreIntegrationEmptySpace::Result vtkPreIntegrationEmptySpace::Prepare(vtkObject* owner,
  const Channel* channels, int count, const int extent[6], const vtkPreIntegrationFrame& frame,
  double& skippedFraction, double subLo[3], double subHi[3])
{
  const int e0[3] = { extent[0], extent[2], extent[4] };
  const bool thin[3] = { extent[1] == extent[0], extent[3] == extent[2],
    extent[5] == extent[4] };
  const double visible = this->Bricks.Classify(channels, count);
  double vb[6];
  if (!(visible < 0.85))
  {
    return NoSkipping;
  }
  skippedFraction = 1.0 - visible;
  if (!this->Bricks.GetVisibleBounds(vb))
  {
    return Nothing; // everything is transparent
  }
  // The sub-box: the visible bricks and a margin of two slabs (in voxels), so that every
  // slice the bounds let through is drawn, and the first slice drawn at a pixel (front to
  // back) is wholly transparent: with back-sample reuse it only hands on its back sample.
  const double* m = frame.IndexToEye->GetData();
  double minLen = VTK_DOUBLE_MAX;
  for (int k = 0; k < 3; ++k)
  {
    if (!thin[k])
    {
      const double len = std::sqrt(m[k] * m[k] + m[4 + k] * m[4 + k] + m[8 + k] * m[8 + k]);
      minLen = len > 0.0 ? std::min(minLen, len) : minLen;
    }
  }
  const double margin =
    minLen < VTK_DOUBLE_MAX ? std::ceil(2.0 * frame.Distance / minLen) + 1.0 : 1.0;
  for (int k = 0; k < 3; ++k)
  {
    subLo[k] = thin[k] ? frame.BoxLoIndex[k]
                       : std::max(frame.BoxLoIndex[k], e0[k] + vb[2 * k] - margin);
    subHi[k] = thin[k] ? frame.BoxHiIndex[k]
                       : std::min(frame.BoxHiIndex[k], e0[k] + vb[2 * k + 1] + margin);
    if (!(subHi[k] > subLo[k]))
    {
      return Nothing; // the visible bricks are cropped away
    }
  }
  // The boundary surface, rebuilt when the visible set or the box changes, by the first
  // DrawBounds after that (dense data, whose bounds are not drawn, never builds it).
  std::array<double, 12> key;
  for (int k = 0; k < 3; ++k)
  {
    key[k] = e0[k];
    key[3 + k] = frame.BoxLoIndex[k];
    key[6 + k] = frame.BoxHiIndex[k];
    key[9 + k] = thin[k];
  }
  if (this->Bricks.TakeChanged() || key != this->SurfaceKey)
  {
    this->SurfaceKey = key;
    this->SurfaceStale = true;
  }
  return Skip;
}

//------------------------------------------------------------------------------
double vtkPreIntegrationEmptySpace::RayBoundSaving(const vtkPreIntegrationFrame& frame) const
{
  // The view direction in index coordinates: the eye's z axis taken back through the
  // index-to-eye matrix (its 3 x 3 part; perspective rays are near enough to it).
  vtkNew<vtkMatrix4x4> eyeToIndex;
  vtkMatrix4x4::Invert(frame.IndexToEye, eyeToIndex);
  const double dir[3] = { eyeToIndex->GetElement(0, 2), eyeToIndex->GetElement(1, 2),
    eyeToIndex->GetElement(2, 2) };
  return this->Bricks.GetRayBoundSaving(dir);
}

//------------------------------------------------------------------------------
bool vtkPreIntegrationEmptySpace::DrawBounds(vtkObject* owner, vtkOpenGLRenderWindow* win,
  const vtkPreIntegrationFrame& frame, const std::vector<std::array<int, 3>>& planes,
  double zTop, bool nearBound, bool farBound)
{
  this->GroupSize = GroupSizeFor(planes);
  if ((nearBound || farBound) && (this->SurfaceStale || !this->SurfaceUploaded))
  {
    const std::array<double, 12>& key = this->SurfaceKey;
    const int e0[3] = { static_cast<int>(key[0]), static_cast<int>(key[1]),
      static_cast<int>(key[2]) };
    const bool thin[3] = { key[9] != 0.0, key[10] != 0.0, key[11] != 0.0 };
    this->SurfaceVertices.clear();
    this->Bricks.BuildSurface(e0, thin, key.data() + 3, key.data() + 6, this->SurfaceVertices);
    this->SurfaceUploaded =
      this->SurfaceVBO->Upload(this->SurfaceVertices, vtkOpenGLBufferObject::ArrayBuffer);
    this->SurfaceStale = false;
    if (!this->SurfaceUploaded)
    {
      vtkErrorWithObjectMacro(owner, "Could not upload the empty-space geometry.");
      return false;
    }
  }
  Surface surface;
  surface.VBO = this->SurfaceVBO;
  surface.VAO = this->SurfaceVAO;
  surface.Program = &this->SurfaceProgram;
  surface.Count = static_cast<int>(this->SurfaceVertices.size() / 3);
  vtkPreIntegrationToColumnMajor(frame.IndexToEye, surface.IndexToEye);
  return DrawSurfaces(owner, win, frame, &surface, 1, zTop, this->GroupSize, nearBound, farBound);
}

//------------------------------------------------------------------------------
int vtkPreIntegrationEmptySpace::GroupSizeFor(const std::vector<std::array<int, 3>>& planes)
{
  // Stencil groups: slice m is in group m / GroupSize, at most 255 groups (8 bits; 255
  // itself marks pixels whose ray meets no visible brick).
  int mMax = 0;
  for (const auto& p : planes)
  {
    mMax = std::max(mMax, p[0]);
  }
  return std::max(1, (mMax + 254) / 254);
}

//------------------------------------------------------------------------------
bool vtkPreIntegrationEmptySpace::DrawSurfaces(vtkObject* owner, vtkOpenGLRenderWindow* win,
  const vtkPreIntegrationFrame& frame, Surface* surfaces, int n, double zTop, int groupSize,
  bool nearBound, bool farBound)
{
  vtkOpenGLState* state = win->GetState();
  state->vtkglColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  state->vtkglDepthMask(GL_TRUE);
  state->vtkglEnable(GL_DEPTH_TEST);
  const float depthAB[2] = { static_cast<float>(frame.DepthA), static_cast<float>(frame.DepthB) };
  bool ok = true;
  for (const bool nearPass : { true, false })
  {
    if (!nearPass)
    {
      // The far bound: cleared to 0 (nothing), or to 1 (everything) without one.
      const float clearDepth = farBound ? 0.0f : 1.0f;
      glClearBufferfv(GL_DEPTH, 0, &clearDepth);
    }
    if ((nearPass && !nearBound) || (!nearPass && !farBound))
    {
      continue;
    }
    if (nearPass)
    {
      state->vtkglDepthFunc(GL_LESS);
      state->vtkglEnable(GL_STENCIL_TEST);
      state->vtkglStencilFunc(GL_ALWAYS, 0, 0xFF);
      state->vtkglStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
      state->vtkglStencilMask(0xFF);
    }
    else
    {
      state->vtkglDepthFunc(GL_GREATER);
      state->vtkglDisable(GL_STENCIL_TEST);
    }
    std::string defs = nearPass ? "#define NEAR_BOUND\n" : "";
    if (frame.Perspective)
    {
      defs += "#define PERSPECTIVE\n";
    }
    std::string fs = vtkPreIntegrationBoundsFS;
    vtkShaderProgram::Substitute(fs, "//VTK::PreIntegration::Defines", defs);
    vtkShaderProgram* program =
      win->GetShaderCache()->ReadyShaderProgram(vtkPreIntegrationBoundsVS, fs.c_str(), "");
    if (!program)
    {
      vtkErrorWithObjectMacro(owner, "Could not compile the empty-space shaders.");
      ok = false;
      break;
    }
    program->SetUniformMatrix4x4("projection", const_cast<float*>(frame.Projection));
    program->SetUniformf("sliceTop", static_cast<float>(zTop));
    program->SetUniformf("sampleDistance", static_cast<float>(frame.Distance));
    program->SetUniformf("groupSize", static_cast<float>(groupSize));
    program->SetUniform2f("depthAB", depthAB);
    // Every surface in each pass (the near bound the nearest of them, the far the farthest).
    for (int i = 0; ok && i < n; ++i)
    {
      Surface& s = surfaces[i];
      if (s.Count == 0)
      {
        continue;
      }
      if (*s.Program != program)
      {
        s.VAO->ShaderProgramChanged();
        *s.Program = program;
      }
      s.VAO->Bind();
      if (!s.VAO->AddAttributeArray(
            program, s.VBO, "vertexIC", 0, 3 * sizeof(float), VTK_FLOAT, 3, false))
      {
        vtkErrorWithObjectMacro(owner, "Could not bind the empty-space geometry.");
        s.VAO->Release();
        ok = false;
        break;
      }
      program->SetUniformMatrix4x4("indexToEye", s.IndexToEye);
      glDrawArrays(GL_TRIANGLES, 0, s.Count);
      s.VAO->Release();
    }
  }
  state->vtkglDepthMask(GL_FALSE);
  state->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  state->vtkglDisable(GL_DEPTH_TEST);
  state->vtkglDisable(GL_STENCIL_TEST);
  return ok;
}
