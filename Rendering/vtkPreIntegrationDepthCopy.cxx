// vtkPreIntegrationDepthCopy: the copy of the framebuffer's depth in a viewport to a
// texture, for the slabs to stop at opaque geometry. Knows nothing of the volume.
#include "vtkPreIntegrationDepthCopy.h"

#include "vtkPreIntegrationAbandon.h"

#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkTextureObject.h"
#include "vtkPreIntegrationGL.h"

namespace
{
// The vtkTextureObject depth format matching the read framebuffer's depth buffer (a blit
// needs equal depth formats), -2 for 24-bit depth with stencil, -1 when there is none.
int SourceDepthFormat()
{
  GLint readFB = 0;
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &readFB);
  const GLenum att = readFB ? GL_DEPTH_ATTACHMENT : GL_DEPTH;
  GLint objectType = GL_NONE;
  glGetFramebufferAttachmentParameteriv(
    GL_READ_FRAMEBUFFER, att, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &objectType);
  if (objectType == GL_NONE)
  {
    return -1;
  }
  GLint bits = 0, stencil = 0, type = GL_NONE;
  glGetFramebufferAttachmentParameteriv(
    GL_READ_FRAMEBUFFER, att, GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE, &bits);
  glGetFramebufferAttachmentParameteriv(
    GL_READ_FRAMEBUFFER, att, GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE, &stencil);
  glGetFramebufferAttachmentParameteriv(
    GL_READ_FRAMEBUFFER, att, GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE, &type);
  if (type == GL_FLOAT)
  {
    return vtkTextureObject::Float32;
  }
  switch (bits)
  {
    case 16:
      return vtkTextureObject::Fixed16;
    case 24:
      return stencil > 0 ? -2 : vtkTextureObject::Fixed24;
    case 32:
      return vtkTextureObject::Fixed32;
    default:
      return bits > 0 ? vtkTextureObject::Fixed24 : -1;
  }
}
}

vtkPreIntegrationDepthCopy::vtkPreIntegrationDepthCopy() = default;

vtkPreIntegrationDepthCopy::~vtkPreIntegrationDepthCopy() = default;

bool vtkPreIntegrationDepthCopy::Capture(
  vtkOpenGLRenderWindow* window, int x, int y, int w, int h, std::string& error)
{
  const int format = SourceDepthFormat();
  if (format == -1)
  {
    error = "the framebuffer has no depth buffer";
    return false;
  }
  vtkOpenGLState* state = window->GetState();
  if (!this->Framebuffer || format != this->Format || w != this->Size[0] || h != this->Size[1])
  {
    this->ReleaseGraphicsResources(window);
    this->Depth = vtkSmartPointer<vtkTextureObject>::New();
    this->Depth->SetContext(window);
    this->Depth->SetWrapS(vtkTextureObject::ClampToEdge);
    this->Depth->SetWrapT(vtkTextureObject::ClampToEdge);
    this->Depth->SetMinificationFilter(vtkTextureObject::Nearest);
    this->Depth->SetMagnificationFilter(vtkTextureObject::Nearest);
    const bool depthOk = format == -2 ? this->Depth->AllocateDepthStencil(w, h)
                                      : this->Depth->AllocateDepth(w, h, format);
    this->Color = vtkSmartPointer<vtkTextureObject>::New();
    this->Color->SetContext(window);
    const bool colorOk = this->Color->Allocate2D(w, h, 4, VTK_UNSIGNED_CHAR);
    if (!depthOk || !colorOk)
    {
      error = "could not allocate the depth copy textures";
      this->ReleaseGraphicsResources(window);
      return false;
    }
    this->Framebuffer = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
    this->Framebuffer->SetContext(window);
    state->PushDrawFramebufferBinding();
    this->Framebuffer->Bind(GL_DRAW_FRAMEBUFFER);
    this->Framebuffer->AddDepthAttachment(this->Depth);
    this->Framebuffer->AddColorAttachment(0, this->Color);
    state->PopDrawFramebufferBinding();
    this->Format = format;
    this->Size[0] = w;
    this->Size[1] = h;
  }

  state->PushDrawFramebufferBinding();
  this->Framebuffer->Bind(GL_DRAW_FRAMEBUFFER);
  state->vtkglBlitFramebuffer(x, y, x + w, y + h, 0, 0, w, h, GL_DEPTH_BUFFER_BIT, GL_NEAREST);
  state->PopDrawFramebufferBinding();
  return true;
}

void vtkPreIntegrationDepthCopy::Drop()
{
  vtkPreIntegrationAbandon(this->Framebuffer);
  this->Framebuffer = nullptr;
  this->Depth = nullptr;
  this->Color = nullptr;
  this->Size[0] = this->Size[1] = 0;
  this->Format = -1;
}

void vtkPreIntegrationDepthCopy::ReleaseGraphicsResources(vtkWindow* window)
{
  if (this->Framebuffer)
  {
    this->Framebuffer->ReleaseGraphicsResources(window);
    this->Framebuffer = nullptr;
  }
  if (this->Depth)
  {
    this->Depth->ReleaseGraphicsResources(window);
    this->Depth = nullptr;
  }
  if (this->Color)
  {
    this->Color->ReleaseGraphicsResources(window);
    this->Color = nullptr;
  }
  this->Size[0] = this->Size[1] = 0;
  this->Format = -1;
}
