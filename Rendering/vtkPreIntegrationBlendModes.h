/**
 * @class   vtkPreIntegrationBlendModes
 * @brief   vtkPreIntegratedVolumeMapper's blend modes other than composite: maximum,
 *          minimum, average and additive intensity, isosurface (private helper).
 *
 * These modes combine the slabs with an order-free operation, so each slab writes its
 * contribution to the float accumulation target with GL_MAX (maximum, minimum) or
 * GL_FUNC_ADD (average, additive) blending (vtkPreIntegrationBlendFS.glsl), and a resolve
 * pass classifies the result and composites it over the framebuffer as VTK 9.1's ray
 * caster ends its rays (vtkPreIntegrationBlendResolveFS.glsl). The isosurface mode
 * composites its hits back to front like the composite mode (and its target is
 * composited the same way). Owns the transfer-function
 * texture these modes read (colour and uncorrected scalar opacity, and the running
 * integral of opacity x scalar), the resolve shaders and the blend state of the passes.
 *
 * Knows nothing of slices, slabs' geometry, the pre-integration table or the composite
 * mode; the accumulation target comes in ready.
 */
#ifndef vtkPreIntegrationBlendModes_h
#define vtkPreIntegrationBlendModes_h

#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <map>
#include <memory>
#include <string>

class vtkOpenGLQuadHelper;
class vtkOpenGLRenderWindow;
class vtkOpenGLState;
class vtkTextureObject;
class vtkVolumeProperty;
class vtkWindow;

class vtkPreIntegrationBlendModes
{
public:
  enum Mode
  {
    Composite = 0,
    Maximum = 1,
    Minimum = 2,
    Average = 3,
    Additive = 4,
    IsoSurface = 5
  };

  vtkPreIntegrationBlendModes();
  ~vtkPreIntegrationBlendModes();

  /** The Mode of a vtkVolumeMapper blend mode; -1 when it is not one of these. */
  static int FromVTK(int vtkBlendMode);

  /** Samples of the transfer-function texture. */
  static constexpr int TextureSize = 4096;

  /**
   * The transfer-function texture for prop's component 0 over the data range
   * [range[0], range[1]] (VTK's normalized scalar 0..1): made or remade when they changed.
   */
  bool Update(vtkOpenGLRenderWindow* window, vtkVolumeProperty* prop, const double range[2],
    std::string& error);
  vtkTextureObject* GetTexture() const { return this->Texture; }

  /** Whether mode's target is composited as the composite mode's (no resolve pass). */
  static bool IsComposited(int mode) { return mode == Composite || mode == IsoSurface; }

  /** Sets the passes' blending for mode (the caller restores the blend function). */
  static void SetBlending(vtkOpenGLState* state, int mode);

  /**
   * Resolves accumulation (the viewport's float target, its framebuffer unbound) for mode
   * over the current framebuffer and viewport, and restores GL_FUNC_ADD premultiplied
   * blending. The caller has blending enabled and the depth test disabled.
   */
  bool Resolve(vtkOpenGLRenderWindow* window, vtkTextureObject* accumulation, int mode,
    std::string& error);

  void ReleaseGraphicsResources(vtkWindow* window);
  /** Forgets everything without a GL call (the window is gone). */
  void Drop();
  vtkIdType GetMemorySize() const;

private:
  vtkPreIntegrationBlendModes(const vtkPreIntegrationBlendModes&) = delete;
  void operator=(const vtkPreIntegrationBlendModes&) = delete;

  vtkSmartPointer<vtkTextureObject> Texture;
  vtkVolumeProperty* Property = nullptr;
  vtkMTimeType PropertyMTime = 0;
  double Range[2] = { 0.0, 0.0 };
  std::map<int, std::unique_ptr<vtkOpenGLQuadHelper>> Quads; // per mode
};

#endif
// VTK-HeaderTest-Exclude: vtkPreIntegrationBlendModes.h
