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
 * Several independent components (the visible ones as the channels of the volume
 * texture) are blended per channel as VTK 9.1 blends them (its per-component maximum,
 * minimum, average and sum; vtkPreIntegrationBlendComponentsFS.glsl): the texture then
 * holds two rows per component (its slot's functions over its range), and the resolve
 * mixes the channels by the component weights.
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
    std::string& error)
  {
    const int slot = 0;
    return this->Update(window, prop, &slot, &range, 1, error);
  }
  /**
   * The same for count (1 to 4) channels: channel k with slot slots[k]'s functions over
   * ranges[k]; rows 2k and 2k + 1 of the texture.
   */
  bool Update(vtkOpenGLRenderWindow* window, vtkVolumeProperty* prop, const int* slots,
    const double* const* ranges, int count, std::string& error);
  vtkTextureObject* GetTexture() const { return this->Texture; }

  /** Whether mode's target is composited as the composite mode's (no resolve pass). */
  static bool IsComposited(int mode) { return mode == Composite || mode == IsoSurface; }

  /**
   * Sets the passes' blending for mode (the caller restores the blend function and
   * enables blending again); dependent RGBA's maximum and minimum blend nothing; the
   * composite and isosurface modes keep the caller's "over".
   */
  static void SetBlending(vtkOpenGLState* state, int mode, bool dependent = false);

  /**
   * Resolves accumulation (the viewport's float target, its framebuffer unbound) for mode
   * over the current framebuffer and viewport, and restores GL_FUNC_ADD premultiplied
   * blending. The caller has blending enabled and the depth test disabled.
   */
  bool Resolve(vtkOpenGLRenderWindow* window, vtkTextureObject* accumulation, int mode,
    std::string& error);

  /**
   * Several channels (Update with count > 1): VTK 9.1's rule per channel, mixed with the
   * component weights (maximum and minimum: sum of w_k (c_k a_k, a_k); average: sum of
   * w_k times channel k's mean; additive: the weighted sum, made by the slabs).
   */
  bool Resolve(vtkOpenGLRenderWindow* window, vtkTextureObject* accumulation, int mode,
    const float weights[4], std::string& error);

  /**
   * Whether mode can blend count channels with the average range [lo, hi] (data units)
   * over the channels' data ranges (the isosurface of several components is one
   * component's: vtkPreIntegrationComponents): the average of 3 or 4 channels keeps one sample
   * count for all (the target has 4 floats), so every channel's range must lie in it.
   * Otherwise error says why.
   */
  static bool CanBlendChannels(int mode, int count, const double averageRange[2],
    const double* const* ranges, std::string& error);

  /**
   * A channel's VTK normalized scalar from its texel value u = (v - lo) / (hi - lo)
   * over its data range [lo, hi] (flat: +-0.5 around it, as for one component): s =
   * u scale + bias; blendRange gets the range the texture row spans.
   */
  static void ChannelCoordinates(
    const double dataRange[2], double blendRange[2], float& scale, float& bias);

  /** What the passes and the resolve of several channels take (UpdateChannels). */
  struct Channels
  {
    int Count = 0;
    float Scale[4] = { 1.0f, 1.0f, 1.0f, 1.0f }; // texel -> normalized scalar s_k
    float Bias[4] = { 0.0f, 0.0f, 0.0f, 0.0f };
    float Factor[4] = { 1.0f, 1.0f, 1.0f, 1.0f }; // additive: w_k d / u_k; else w_k
    float AverageLow[4] = { 0.0f, 0.0f, 0.0f, 0.0f }; // AverageIPScalarRange as s_k
    float AverageHigh[4] = { 1.0f, 1.0f, 1.0f, 1.0f };
    float Weights[4] = { 0.0f, 0.0f, 0.0f, 0.0f }; // w_k
    double IsoScale = 1.0; // dependent: an iso-value v as the red channel's v s + b (VTK 9.1)
    double IsoBias = 0.0;
  };
  /**
   * Several channels: channel k is component components[k] (its slot's functions, unit
   * distance and weights[k]) over dataRanges[k]; the texture made for them and the
   * passes' parameters (GetChannels) for mode, the sample distance and the average range.
   */
  bool UpdateChannels(vtkOpenGLRenderWindow* window, vtkVolumeProperty* prop, int mode,
    int count, const int* components, const double* weights, const double* const* dataRanges,
    const double averageRange[2], double distance, std::string& error);
  const Channels& GetChannels() const { return this->ChannelState; }

  /**
   * Dependent RGBA or LA (components 4 or 2; VTK 9.1's rules): slot 0's functions over
   * the last component's range alphaRange (at RGBA's clamped raw alpha, LA's normalized
   * component 1), the red channel's (LA: component 0's) intensity over component 0's
   * range redRange for the average range, the additive factor d / u_last; LA's colour:
   * slot 0's over redRange (the second row pair).
   */
  bool UpdateDependent(vtkOpenGLRenderWindow* window, vtkVolumeProperty* prop, int mode,
    int components, const double alphaRange[2], const double redRange[2],
    const double averageRange[2], double distance, std::string& error);
  /** Dependent RGBA's maximum and minimum keep one whole sample: the depth test selects. */
  static bool SelectsByDepth(int mode, bool dependent)
  {
    return dependent && (mode == Maximum || mode == Minimum);
  }
  bool ResolveDependent(vtkOpenGLRenderWindow* window, vtkTextureObject* accumulation, int mode,
    int components, std::string& error);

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
  double Ranges[4][2] = {};
  int Slots[4] = { 0, 0, 0, 0 };
  int Count = 0; // channels in the texture
  Channels ChannelState;
  bool Resolve(vtkOpenGLRenderWindow* window, vtkTextureObject* accumulation, int mode,
    int count, const float* weights, std::string& error);
  std::map<int, std::unique_ptr<vtkOpenGLQuadHelper>> Quads; // per mode and channels
};

#endif
// VTK-HeaderTest-Exclude: vtkPreIntegrationBlendModes.h
