// vtkPreIntegrationAccumulationBuffer: the float render target the slabs are blended
// into (and its reuse / depth-stencil attachments), the stencil mask of its opaque pixels
// and its composite over the framebuffer. Knows nothing of slices, slabs or transfer
// functions.
#include "vtkPreIntegrationAccumulationBuffer.h"

#include "vtkOpenGLFramebufferObject.h"
#include "vtkPreIntegrationAbandon.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkPreIntegrationCompositeFS.h"
#include "vtkPreIntegrationTerminationFS.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtkPreIntegrationGL.h"

#include <algorithm>
#include <cmath>

vtkPreIntegrationAccumulationBuffer::vtkPreIntegrationAccumulationBuffer() = default;

vtkPreIntegrationAccumulationBuffer::~vtkPreIntegrationAccumulationBuffer() = default;

bool vtkPreIntegrationAccumulationBuffer::Begin(vtkOpenGLRenderWindow* window, int w, int h,
  bool previous, bool depthStencil, std::string& error, int clearStencil)
{
  vtkOpenGLState* state = window->GetState();
  if (!this->Framebuffer || w != this->Size[0] || h != this->Size[1] ||
    previous != (this->Previous != nullptr) || depthStencil != (this->DepthStencil != nullptr))
  {
    this->ReleaseGraphicsResources(window);
    this->Color = vtkSmartPointer<vtkTextureObject>::New();
    this->Color->SetContext(window);
    this->Color->SetWrapS(vtkTextureObject::ClampToEdge);
    this->Color->SetWrapT(vtkTextureObject::ClampToEdge);
    this->Color->SetMinificationFilter(vtkTextureObject::Nearest);
    this->Color->SetMagnificationFilter(vtkTextureObject::Nearest);
    this->Color->SetInternalFormat(GL_RGBA32F);
    this->Color->SetFormat(GL_RGBA);
    this->Color->SetDataType(GL_FLOAT);
    if (!this->Color->Allocate2D(w, h, 4, VTK_FLOAT))
    {
      error = "could not allocate the float accumulation texture";
      this->ReleaseGraphicsResources(window);
      return false;
    }
    if (previous)
    {
      this->Previous = vtkSmartPointer<vtkTextureObject>::New();
      this->Previous->SetContext(window);
      this->Previous->SetMinificationFilter(vtkTextureObject::Nearest);
      this->Previous->SetMagnificationFilter(vtkTextureObject::Nearest);
      this->Previous->SetInternalFormat(GL_RG32F);
      this->Previous->SetFormat(GL_RG);
      this->Previous->SetDataType(GL_FLOAT);
      if (!this->Previous->Allocate2D(w, h, 2, VTK_FLOAT))
      {
        error = "could not allocate the sample reuse texture";
        this->ReleaseGraphicsResources(window);
        return false;
      }
    }
    if (depthStencil)
    {
      this->DepthStencil = vtkSmartPointer<vtkTextureObject>::New();
      this->DepthStencil->SetContext(window);
      this->DepthStencil->SetMinificationFilter(vtkTextureObject::Nearest);
      this->DepthStencil->SetMagnificationFilter(vtkTextureObject::Nearest);
      if (!this->DepthStencil->AllocateDepthStencil(w, h))
      {
        error = "could not allocate the depth/stencil texture";
        this->ReleaseGraphicsResources(window);
        return false;
      }
    }
    this->Framebuffer = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
    this->Framebuffer->SetContext(window);
    state->PushFramebufferBindings();
    this->Framebuffer->Bind(GL_FRAMEBUFFER);
    this->Framebuffer->AddColorAttachment(0, this->Color);
    if (previous)
    {
      this->Framebuffer->AddColorAttachment(1, this->Previous);
    }
    if (depthStencil)
    {
      // (vtkOpenGLFramebufferObject attaches depth textures to the depth point only)
      glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_TEXTURE_2D,
        this->DepthStencil->GetHandle(), 0);
    }
    const bool complete = this->Framebuffer->CheckFrameBufferStatus(GL_FRAMEBUFFER) != 0;
    state->PopFramebufferBindings();
    if (!complete)
    {
      error = "the float accumulation framebuffer is incomplete";
      this->ReleaseGraphicsResources(window);
      return false;
    }
    this->Size[0] = w;
    this->Size[1] = h;
  }
  state->PushFramebufferBindings();
  this->Framebuffer->Bind(GL_FRAMEBUFFER);
  state->vtkglViewport(0, 0, w, h);
  state->vtkglScissor(0, 0, w, h);
  if (previous)
  {
    const GLfloat black[4] = { 0.0f, 0.0f, 0.0f, 0.0f };
    const GLfloat none[4] = { 0.0f, -10.0f, 0.0f, 0.0f };
    this->Framebuffer->ActivateDrawBuffers(2);
    glClearBufferfv(GL_COLOR, 0, black);
    glClearBufferfv(GL_COLOR, 1, none);
  }
  else
  {
    this->Framebuffer->ActivateDrawBuffer(0);
    state->vtkglClearColor(0.0, 0.0, 0.0, 0.0);
    state->vtkglClear(GL_COLOR_BUFFER_BIT);
  }
  if (depthStencil)
  {
    state->vtkglDepthMask(GL_TRUE);
    state->vtkglStencilMask(0xFF);
    glClearBufferfi(GL_DEPTH_STENCIL, 0, 1.0f, clearStencil);
  }
  return true;
}

bool vtkPreIntegrationAccumulationBuffer::MarkOpaque(vtkOpenGLRenderWindow* window,
  float threshold, bool fetch, const double rect[4], std::string& error, bool count)
{
  if (this->MaskFetch != fetch)
  {
    for (auto& quad : this->MaskQuads)
    {
      if (quad)
      {
        quad->ReleaseGraphicsResources(window);
        quad.reset();
      }
    }
    this->MaskFetch = fetch;
  }
  std::unique_ptr<vtkOpenGLQuadHelper>& mask = this->MaskQuads[count ? 1 : 0];
  if (!mask)
  {
    std::string fs = vtkPreIntegrationTerminationFS;
    vtkShaderProgram::Substitute(fs, "//VTK::PreIntegration::Defines",
      std::string(fetch ? "#define FETCH\n" : "") + (count ? "#define COUNT\n" : ""));
    mask.reset(new vtkOpenGLQuadHelper(window, nullptr, fs.c_str(), ""));
  }
  if (!mask->Program)
  {
    error = "could not compile the early ray termination shader";
    return false;
  }
  vtkOpenGLState* state = window->GetState();
  // The stencil is written by the depth test's failure (depth test NEVER, "depth fail"
  // op REPLACE): the depth attachment is left alone and the mask's fragments are not
  // counted as samples passed, so an occlusion query around a frame counts the slabs'
  // fragments only (TestPreIntegratedVolumeMapperTermination).
  state->vtkglColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  state->vtkglEnable(GL_DEPTH_TEST);
  state->vtkglDepthFunc(GL_NEVER);
  state->vtkglEnable(GL_STENCIL_TEST);
  state->vtkglStencilFunc(GL_ALWAYS, 255, 0xFF);
  state->vtkglStencilOp(GL_KEEP, GL_REPLACE, GL_KEEP);
  state->vtkglStencilMask(0xFF);
  // Only where slices are drawn (a pixel of margin for the rasterization's rounding).
  int box[4];
  for (int k = 0; k < 2; ++k)
  {
    const double n = this->Size[k];
    box[k] = std::max(0, static_cast<int>(std::floor(0.5 * (rect[k] + 1.0) * n)) - 1);
    box[k + 2] = std::min(this->Size[k],
      static_cast<int>(std::ceil(0.5 * (rect[k + 2] + 1.0) * n)) + 1);
  }
  if (box[2] <= box[0] || box[3] <= box[1])
  {
    return true; // no slice on screen
  }
  if (count && !this->Marks && !this->ResetMarks(window))
  {
    error = "could not allocate the termination counter";
    return false;
  }
  state->vtkglEnable(GL_SCISSOR_TEST);
  state->vtkglScissor(box[0], box[1], box[2] - box[0], box[3] - box[1]);
  window->GetShaderCache()->ReadyShaderProgram(mask->Program);
  mask->Program->SetUniformf("threshold", threshold);
  if (count)
  {
    // Image unit 0 is free while the mask draws (the slab shaders use none).
    glBindImageTexture(0, this->Marks->GetHandle(), 0, GL_FALSE, 0, GL_READ_WRITE, GL_R32UI);
    mask->Program->SetUniformi("marked", 0);
    // The shader counts the pixels whose coordinates are multiples of 8.
    this->MarkArea = static_cast<double>((box[2] + 7) / 8 - (box[0] + 7) / 8) *
      ((box[3] + 7) / 8 - (box[1] + 7) / 8);
  }
  if (fetch)
  {
    mask->Render(); // reads the target in place
  }
  else
  {
    // The colour texture is the target being drawn to: what the slices wrote before must
    // be visible to this draw's reads (llvmpipe: this waits for its queued triangles).
    if (glTextureBarrier)
    {
      glTextureBarrier();
    }
    else
    {
      glTextureBarrierNV();
    }
    this->Color->Activate();
    mask->Program->SetUniformi("accumulation", this->Color->GetTextureUnit());
    mask->Render();
    this->Color->Deactivate();
  }
  if (count)
  {
    glBindImageTexture(0, 0, 0, GL_FALSE, 0, GL_READ_WRITE, GL_R32UI);
  }
  state->vtkglScissor(0, 0, this->Size[0], this->Size[1]);
  state->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  state->vtkglStencilMask(0);
  return true;
}

void vtkPreIntegrationAccumulationBuffer::Abort(vtkOpenGLRenderWindow* window)
{
  window->GetState()->PopFramebufferBindings();
}

void vtkPreIntegrationAccumulationBuffer::DrawToBoth(bool both)
{
  if (both && this->Previous)
  {
    this->Framebuffer->ActivateDrawBuffers(2);
  }
  else
  {
    this->Framebuffer->ActivateDrawBuffer(0);
  }
}

bool vtkPreIntegrationAccumulationBuffer::End(
  vtkOpenGLRenderWindow* window, int x, int y, int w, int h, std::string& error)
{
  vtkOpenGLState* state = window->GetState();
  state->PopFramebufferBindings();
  state->vtkglViewport(x, y, w, h);
  state->vtkglScissor(x, y, w, h);
  if (!this->Quad)
  {
    this->Quad.reset(
      new vtkOpenGLQuadHelper(window, nullptr, vtkPreIntegrationCompositeFS, ""));
  }
  if (!this->Quad->Program)
  {
    error = "could not compile the compositing shader";
    return false;
  }
  window->GetShaderCache()->ReadyShaderProgram(this->Quad->Program);
  this->Color->Activate();
  this->Quad->Program->SetUniformi("accumulation", this->Color->GetTextureUnit());
  this->Quad->Program->SetUniformf("colorScale", this->Scale);
  this->Quad->Program->SetUniformf("colorBias", this->Bias);
  this->Quad->Render();
  this->Color->Deactivate();
  return true;
}

void vtkPreIntegrationAccumulationBuffer::Finish(
  vtkOpenGLRenderWindow* window, int x, int y, int w, int h)
{
  vtkOpenGLState* state = window->GetState();
  state->PopFramebufferBindings();
  state->vtkglViewport(x, y, w, h);
  state->vtkglScissor(x, y, w, h);
}

void vtkPreIntegrationAccumulationBuffer::Drop()
{
  // The quad's vertex array would be deleted in the current context: kept, like the rest.
  this->Quad.release(); // NOLINT(bugprone-unused-return-value): a deliberate leak
  for (auto& quad : this->MaskQuads)
  {
    quad.release(); // NOLINT(bugprone-unused-return-value): likewise
  }
  vtkPreIntegrationAbandon(this->Framebuffer);
  this->Framebuffer = nullptr;
  this->Color = nullptr;
  this->Previous = nullptr;
  this->DepthStencil = nullptr;
  this->Marks = nullptr;
  this->Size[0] = this->Size[1] = 0;
}

void vtkPreIntegrationAccumulationBuffer::ReleaseGraphicsResources(vtkWindow* window)
{
  if (this->Quad)
  {
    this->Quad->ReleaseGraphicsResources(window);
    this->Quad.reset();
  }
  for (auto& quad : this->MaskQuads)
  {
    if (quad)
    {
      quad->ReleaseGraphicsResources(window);
      quad.reset();
    }
  }
  if (this->Framebuffer)
  {
    this->Framebuffer->ReleaseGraphicsResources(window);
    this->Framebuffer = nullptr;
  }
  if (this->Color)
  {
    this->Color->ReleaseGraphicsResources(window);
    this->Color = nullptr;
  }
  if (this->Previous)
  {
    this->Previous->ReleaseGraphicsResources(window);
    this->Previous = nullptr;
  }
  if (this->DepthStencil)
  {
    this->DepthStencil->ReleaseGraphicsResources(window);
    this->DepthStencil = nullptr;
  }
  if (this->Marks)
  {
    this->Marks->ReleaseGraphicsResources(window);
    this->Marks = nullptr;
  }
  this->Size[0] = this->Size[1] = 0;
}

bool vtkPreIntegrationAccumulationBuffer::ResetMarks(vtkOpenGLRenderWindow* window)
{
  const unsigned int zero = 0;
  this->MarkArea = 0.0;
  if (!this->Marks)
  {
    this->Marks = vtkSmartPointer<vtkTextureObject>::New();
    this->Marks->SetContext(window);
    this->Marks->SetMinificationFilter(vtkTextureObject::Nearest);
    this->Marks->SetMagnificationFilter(vtkTextureObject::Nearest);
    this->Marks->SetInternalFormat(GL_R32UI);
    this->Marks->SetFormat(GL_RED_INTEGER);
    this->Marks->SetDataType(GL_UNSIGNED_INT);
    if (!this->Marks->Create2DFromRaw(1, 1, 1, VTK_UNSIGNED_INT, const_cast<unsigned int*>(&zero)))
    {
      this->Marks = nullptr;
      return false;
    }
    return true;
  }
  this->Marks->Activate(); // (a unit of its own: Bind would take the active one's)
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RED_INTEGER, GL_UNSIGNED_INT, &zero);
  this->Marks->Deactivate();
  return true;
}

double vtkPreIntegrationAccumulationBuffer::ReadMarks()
{
  if (!this->Marks || this->MarkArea <= 0.0)
  {
    return -1.0;
  }
  // The masks' image stores must be visible to the read.
  glMemoryBarrier(GL_TEXTURE_UPDATE_BARRIER_BIT);
  unsigned int value = 0;
  this->Marks->Activate();
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RED_INTEGER, GL_UNSIGNED_INT, &value);
  this->Marks->Deactivate();
  return value / this->MarkArea;
}

vtkIdType vtkPreIntegrationAccumulationBuffer::GetMemorySize() const
{
  const vtkIdType pixels = static_cast<vtkIdType>(this->Size[0]) * this->Size[1];
  return pixels * ((this->Color ? 16 : 0) + (this->Previous ? 8 : 0) + (this->DepthStencil ? 4 : 0));
}
