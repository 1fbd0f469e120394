#include "vtkPreIntegrationAccumulationBuffer.h"

#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkPreIntegrationCompositeFS.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

vtkPreIntegrationAccumulationBuffer::vtkPreIntegrationAccumulationBuffer() = default;

vtkPreIntegrationAccumulationBuffer::~vtkPreIntegrationAccumulationBuffer() = default;

bool vtkPreIntegrationAccumulationBuffer::Begin(
  vtkOpenGLRenderWindow* window, int w, int h, std::string& error)
{
  vtkOpenGLState* state = window->GetState();
  if (!this->Framebuffer || w != this->Size[0] || h != this->Size[1])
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
    this->Framebuffer = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
    this->Framebuffer->SetContext(window);
    state->PushFramebufferBindings();
    this->Framebuffer->Bind(GL_FRAMEBUFFER);
    this->Framebuffer->AddColorAttachment(0, this->Color);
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
  this->Framebuffer->ActivateDrawBuffer(0);
  state->vtkglViewport(0, 0, w, h);
  state->vtkglScissor(0, 0, w, h);
  state->vtkglClearColor(0.0, 0.0, 0.0, 0.0);
  state->vtkglClear(GL_COLOR_BUFFER_BIT);
  return true;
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
  this->Quad->Render();
  this->Color->Deactivate();
  return true;
}

void vtkPreIntegrationAccumulationBuffer::ReleaseGraphicsResources(vtkWindow* window)
{
  if (this->Quad)
  {
    this->Quad->ReleaseGraphicsResources(window);
    this->Quad.reset();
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
  this->Size[0] = this->Size[1] = 0;
}
