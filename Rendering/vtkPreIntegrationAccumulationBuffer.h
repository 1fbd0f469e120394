/**
 * @class   vtkPreIntegrationAccumulationBuffer
 * @brief   Float render target the slices are blended into (private helper).
 *
 * A slice contributes little (a few 1/1000 of intensity at one slice per voxel on a
 * smooth transfer function). Blended one by one into VTK's 8-bit framebuffer, each
 * contribution would be rounded to 1/255: a bias that grows with the number of slices.
 * The slices are therefore composited front to back (the "under" operator, so that
 * early ray termination can stop opaque pixels) into an RGBA32F texture of the
 * viewport's size, cleared to transparent black, and the result is composited once over
 * the framebuffer ("over" is associative, so this equals blending each slice there).
 * MarkOpaque turns the pixels that have become opaque into a stencil mask.
 *
 * Knows nothing of slices, slabs or transfer functions: only the target, its mask of
 * opaque pixels and its composite.
 */
#ifndef vtkPreIntegrationAccumulationBuffer_h
#define vtkPreIntegrationAccumulationBuffer_h

#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <memory>
#include <string>

class vtkOpenGLFramebufferObject;
class vtkOpenGLQuadHelper;
class vtkOpenGLRenderWindow;
class vtkTextureObject;
class vtkWindow;

class vtkPreIntegrationAccumulationBuffer
{
public:
  vtkPreIntegrationAccumulationBuffer();
  ~vtkPreIntegrationAccumulationBuffer();

  /**
   * Binds the w x h float target (allocated or resized as needed), sets the viewport
   * and scissor to it and clears it. With previous, a second RG32F attachment is bound
   * too (both drawn to) and cleared to (0, -10): the front samples kept for reuse by
   * the next slice. With depthStencil, a depth/stencil attachment (24/8 bits) is bound
   * too, cleared to depth 1 and stencil clearStencil (255 under the empty-space near
   * bound, which writes its groups there; 0 for early ray termination alone). The caller
   * saves and restores viewport, scissor, clear colour, depth and stencil state.
   * Returns false and sets error on failure (nothing is bound then).
   */
  bool Begin(vtkOpenGLRenderWindow* window, int w, int h, bool previous, bool depthStencil,
    std::string& error, int clearStencil = 255);

  /**
   * Early ray termination's mask (target begun, with its depth/stencil attachment): sets
   * the stencil to 255 where the accumulated opacity is at least threshold, with colour
   * writes off and the depth test failing every fragment (the stencil is its "depth
   * fail" op: no depth written, no sample counted as passed); the caller sets the slices'
   * state again afterwards (program, vertex array, depth and stencil tests). With fetch
   * (GL_EXT_shader_framebuffer_fetch) the target's alpha is read in place, otherwise
   * sampled after a glTextureBarrier (which makes llvmpipe finish the queued slices).
   * Only the pixels of rect (normalized device coordinates: x, y low; x, y high; a pixel
   * of margin added) are drawn, with the scissor test; the scissor is the whole target
   * again afterwards. With count, the marked pixels are counted (ResetMarks, ReadMarks).
   * Returns false and sets error when the shader fails.
   */
  bool MarkOpaque(vtkOpenGLRenderWindow* window, float threshold, bool fetch,
    const double rect[4], std::string& error, bool count = false);

  /**
   * The termination counter: a MarkOpaque with count adds 1 per pixel it marks on the
   * grid of one pixel in 8 x 8 (and keeps the grid's size in its rectangle). ResetMarks
   * sets it to 0 (allocating it: a 1 x 1 R32UI texture; false when that fails);
   * ReadMarks returns the count over that grid (the fraction of its pixels found
   * opaque), -1 when nothing was counted since the reset (or the counter was released
   * with the target). The read waits for the masks drawn.
   */
  bool ResetMarks(vtkOpenGLRenderWindow* window);
  double ReadMarks();

  /** Rebinds the framebuffers bound before Begin, without compositing (after an error). */
  void Abort(vtkOpenGLRenderWindow* window);

  /** Draw to both attachments (true) or to the colour one only. */
  void DrawToBoth(bool both);

  /**
   * Rebinds the framebuffers bound before Begin, sets the viewport (x, y, w, h) and
   * composites the target over them with premultiplied blending. The caller has blending
   * enabled with (GL_ONE, GL_ONE_MINUS_SRC_ALPHA) and the depth test disabled.
   */
  bool End(vtkOpenGLRenderWindow* window, int x, int y, int w, int h, std::string& error);

  /**
   * Rebinds the framebuffers bound before Begin and sets the viewport (x, y, w, h)
   * without compositing: the caller resolves GetColorTexture() itself (the blend modes).
   */
  void Finish(vtkOpenGLRenderWindow* window, int x, int y, int w, int h);
  vtkTextureObject* GetColorTexture() const { return this->Color; }

  /**
   * The colour correction End applies to the premultiplied colour: rgb' = rgb scale +
   * bias alpha (the mapper's FinalColorWindow / Level, as VTK's ray caster applies them).
   * Default 1, 0: none.
   */
  void SetColorCorrection(float scale, float bias)
  {
    this->Scale = scale;
    this->Bias = bias;
  }

  void ReleaseGraphicsResources(vtkWindow* window);
  /** Forgets everything without a GL call (the window is gone; see vtkPreIntegrationAbandon). */
  void Drop();

  /** Bytes of the textures held (colour, previous samples, depth/stencil). */
  vtkIdType GetMemorySize() const;

private:
  vtkPreIntegrationAccumulationBuffer(const vtkPreIntegrationAccumulationBuffer&) = delete;
  void operator=(const vtkPreIntegrationAccumulationBuffer&) = delete;

  vtkSmartPointer<vtkTextureObject> Color;
  vtkSmartPointer<vtkTextureObject> Previous;
  vtkSmartPointer<vtkTextureObject> DepthStencil;
  vtkSmartPointer<vtkTextureObject> Marks; // the termination counter (ResetMarks)
  double MarkArea = 0.0;                   // grid pixels the counting mask covered
  vtkSmartPointer<vtkOpenGLFramebufferObject> Framebuffer;
  std::unique_ptr<vtkOpenGLQuadHelper> Quad;
  std::unique_ptr<vtkOpenGLQuadHelper> MaskQuads[2]; // MarkOpaque's: plain, counting
  bool MaskFetch = false; // MaskQuads read by framebuffer fetch
  int Size[2] = { 0, 0 };
  float Scale = 1.0f;
  float Bias = 0.0f;
};

#endif
// VTK-HeaderTest-Exclude: vtkPreIntegrationAccumulationBuffer.h
