/**
 * @class   vtkPreIntegrationDepthCopy
 * @brief   Copies the current framebuffer's depth in a viewport to a texture (private).
 *
 * Opaque geometry is drawn before volumes; the slices read its depth to shorten the slab
 * that crosses a surface. The copy is a glBlitFramebuffer into a depth texture of the same
 * format as the source (a blit also resolves a multisampled framebuffer), as VTK's GPU
 * ray caster does.
 *
 * Knows nothing of the volume, the slices or the transfer function.
 */
#ifndef vtkPreIntegrationDepthCopy_h
#define vtkPreIntegrationDepthCopy_h

#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <string>

class vtkOpenGLFramebufferObject;
class vtkOpenGLRenderWindow;
class vtkTextureObject;
class vtkWindow;

class vtkPreIntegrationDepthCopy
{
public:
  vtkPreIntegrationDepthCopy();
  ~vtkPreIntegrationDepthCopy();

  /**
   * Copies the depth of the viewport (x, y, w, h) of the framebuffer bound for reading.
   * Returns false and sets error on failure.
   */
  bool Capture(vtkOpenGLRenderWindow* window, int x, int y, int w, int h, std::string& error);

  vtkTextureObject* GetTexture() const { return this->Depth; }

  void ReleaseGraphicsResources(vtkWindow* window);
  /** Forgets everything without a GL call (the window is gone; see vtkPreIntegrationAbandon). */
  void Drop();

  /** Bytes of the copy (depth and its colour companion, 4 bytes per pixel each). */
  vtkIdType GetMemorySize() const
  {
    return 8 * static_cast<vtkIdType>(this->Size[0]) * this->Size[1]; // 0 when released
  }

private:
  vtkPreIntegrationDepthCopy(const vtkPreIntegrationDepthCopy&) = delete;
  void operator=(const vtkPreIntegrationDepthCopy&) = delete;

  vtkSmartPointer<vtkTextureObject> Depth;
  vtkSmartPointer<vtkTextureObject> Color; // a complete framebuffer needs a colour buffer
  vtkSmartPointer<vtkOpenGLFramebufferObject> Framebuffer;
  int Size[2] = { 0, 0 };
  int Format = -1; // vtkTextureObject depth format, or -2 for depth-stencil
};

#endif
// VTK-HeaderTest-Exclude: vtkPreIntegrationDepthCopy.h
