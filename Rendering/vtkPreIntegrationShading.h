/**
 * @class   vtkPreIntegrationShading
 * @brief   What vtkPreIntegratedVolumeMapper's shaded passes need besides the slabs: the
 *          gradient texture, the gradient opacity table and the lights (private helper).
 *
 * Per frame, Prepare reads the property (ShadeOn, component 0's Ambient, Diffuse, Specular,
 * SpecularPower, a stored gradient opacity that changes something), the renderer's lights
 * and TwoSidedLighting, and the frame's matrices; it (re)makes the gradient texture
 * (vtkPreIntegrationGradientTexture, only when shading or gradient opacity is on) and the
 * gradient opacity texture (G over [0, 0.25 R], R the data range, as VTK 9.1). The light
 * model follows VTK 9.1: none on (black), the renderer's automatic headlight alone (VTK's
 * own formulas, model 1), any other set (up to MaximumLights, Blinn-Phong in eye space,
 * model 2, as the reference's "corrected" model; VTK 9.1's own formulas for such sets
 * have mistakes, not reproduced).
 * Several channels (mixed independent components, dependent LA / RGBA; the channels'
 * rules are vtkPreIntegrationComponents::GetShadingChannels'): a gradient texture per
 * channel (its component's), a material per channel and a gradient opacity table with a
 * row per channel (ones where a channel has none).
 * Two cases compute the gradient in the shader instead of a gradient texture: smooth
 * labels (the occupancy gradient of the sample's label) and, where AllowNearestRule was
 * called, nearest interpolation (VTK's differences of the nearest texels at +-n/(n-1)).
 * Configure puts the choices in a shader variant, SetUniforms sets the program's uniforms.
 *
 * Knows nothing of the slices, the table textures or the window's lifetime.
 */
#ifndef vtkPreIntegrationShading_h
#define vtkPreIntegrationShading_h

#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPreIntegrationComponents.h"
#include "vtkPreIntegrationGradientTexture.h"
#include "vtkPreIntegrationSlabShaders.h"
#include "vtkSmartPointer.h"
#include "vtkTimeStamp.h"

#include <string>
#include <vector>

class vtkObject;
class vtkOpenGLRenderWindow;
class vtkPiecewiseFunction;
class vtkRenderer;
class vtkShaderProgram;
class vtkTextureObject;
class vtkVolumeProperty;
class vtkWindow;
struct vtkPreIntegrationFrame;
struct vtkPreIntegrationInputInfo;

class vtkPreIntegrationShading
{
public:
  static constexpr int MaximumLights = 8;

  vtkPreIntegrationShading();
  ~vtkPreIntegrationShading();

  /**
   * Whether the property's gradient opacity changes the picture. Only a stored function,
   * enabled, with a value other than 1 counts: vtkVolumeProperty::GetGradientOpacity
   * creates a default function (constant 1) and must not be used to ask.
   */
  static bool HasEffectiveGradientOpacity(vtkVolumeProperty* property);
  /** Whether a gradient opacity function f has a node value other than 1 (nullptr: no). */
  static bool ChangesOpacity(vtkPiecewiseFunction* f);

  /** Entries of a gradient opacity table row (as VTK's 1D tables: >= 1024 texels). */
  static constexpr int GradientOpacityTableSize = 1024;

  /**
   * Reads the frame's shading set-up and makes the textures it needs; dataRange is the
   * finite scalar range of the data; colorScale the scale of the colour in its table (a
   * lone component's w^2), which bounds the lit colour. False with error on failure.
   * Warnings (too many lights) go to owner.
   */
  bool Prepare(vtkObject* owner, vtkOpenGLRenderWindow* win, vtkRenderer* ren,
    const vtkPreIntegrationInputInfo& info, const vtkPreIntegrationFrame& frame,
    const double dataRange[2], std::string& error, bool gradient = true,
    double colorScale = 1.0);
  /**
   * The same for n channels (1 to 4; channels[0] is the one a single scalar has):
   * shading by info.Property's Shade(0), each channel's gradient, material and gradient
   * opacity as channels[k] says.
   */
  bool Prepare(vtkObject* owner, vtkOpenGLRenderWindow* win, vtkRenderer* ren,
    const vtkPreIntegrationInputInfo& info, const vtkPreIntegrationFrame& frame,
    const vtkPreIntegrationShadingChannel* channels, int n, std::string& error,
    bool gradient = true);
  /**
   * A volume in bricks (Prepare without gradient): the brick's frame (its texture
   * coordinates) and gradient texture for the passes that follow; nullptr: the volume's.
   * Several channels: channels[k - 1] the brick's gradient texture of channel k.
   */
  void SetBrick(const vtkPreIntegrationFrame& brick, vtkTextureObject* gradient,
    vtkTextureObject* const* channels = nullptr);

  /**
   * Smooth labels (info.SmoothLabels) are lit by the occupancy gradient of the label each
   * sample takes, computed in the shader (occupancyGradient): no gradient texture.
   */
  bool UsesGradientTexture() const
  {
    return this->IsActive() && !this->Occupancy && !this->NearestRule;
  }
  /**
   * Nearest interpolation as VTK 9.1 differentiates it: the nearest texels at +-h_k = n_k /
   * (n_k - 1) texels along each axis, read in the shader (nearestGradients), not a gradient
   * texture (whose texel-centred differences differ within h_k - 1 of a texel's faces).
   * For the next Prepare: scales[c] the data units per texel unit of the volume texture's
   * channel c (vtkPreIntegrationVolumeTexture::GetChannelScale); nullptr (the default, a
   * vtkMultiVolume port's): gradient textures as for linear interpolation.
   */
  void AllowNearestRule(const double* scales);
  /** The texels per axis of the texture drawn next (a brick's; Prepare: the volume's). */
  void SetNearestTexels(const int texels[3]);

  /** Whether the frame is shaded or has a gradient opacity (after Prepare). */
  bool IsActive() const { return this->Shade || this->GradientOpacity; }
  bool GetShade() const { return this->Shade; }
  bool GetGradientOpacity() const { return this->GradientOpacity; }

  /** The shader variant's shading choices. */
  void Configure(vtkPreIntegrationSlabShaders::Variant& v) const;
  /** Activates the textures / deactivates those activated (again: nothing). */
  void Activate();
  void Deactivate();
  /** The uniforms of the shading piece (the textures active). */
  void SetUniforms(vtkShaderProgram* program, const std::string& suffix = std::string()) const;

  /** Bytes of the gradient texture; of the gradient opacity texture. */
  vtkIdType GetGradientMemorySize() const;
  vtkIdType GetTableMemorySize() const;
  /** How many times a gradient was computed and uploaded. */
  int GetGradientUploadCount() const;
  /** The channels lit by the last Prepare (1 for one scalar). */
  int GetNumberOfChannels() const { return this->Channels; }

  void ReleaseGraphicsResources(vtkWindow* window);
  void Drop();

private:
  vtkPreIntegrationShading(const vtkPreIntegrationShading&) = delete;
  void operator=(const vtkPreIntegrationShading&) = delete;

  // The gradient opacity texture, a row per channel (G of its property's slot 0 over a
  // quarter of its OpacityRange, or ones), remade when a function or a range changes.
  bool UpdateGradientOpacity(vtkOpenGLRenderWindow* win,
    const vtkPreIntegrationShadingChannel* channels, std::string& error);
  // NearestRule and its uniforms for the frame (Prepare, after the channels are known).
  void PrepareNearestRule(
    const vtkPreIntegrationInputInfo& info, const vtkPreIntegrationShadingChannel* channels, int n);
  // TextureToEye and TextureToDataset for frame's texture coordinates (EyeToDataset set).
  void SetTextureFrame(const vtkPreIntegrationFrame& frame);
  // The renderer's lights in eye space (worldToEye: row-major 4x4).
  void CollectLights(vtkObject* owner, vtkRenderer* ren, const double worldToEye[16]);

  vtkPreIntegrationGradientTexture Gradient; // channel 0's (the scalar's)
  vtkPreIntegrationGradientTexture ChannelGradients[3]; // channels 1 to 3
  int Channels = 1;
  float ChannelMaterials[16]; // ka, kd, ks, power per channel
  float ChannelRows[4];       // each channel's row of the gradient opacity texture
  vtkTextureObject* BrickGradient = nullptr; // SetBrick's, instead of Gradient's
  vtkTextureObject* BrickChannelGradients[3] = { nullptr, nullptr, nullptr }; // and these
  vtkTextureObject* ActiveChannelGradients[3] = { nullptr, nullptr, nullptr };
  // Channel k's (1 to 3) gradient texture: the brick's, or the volume's.
  vtkTextureObject* GetChannelGradientTexture(int k) const;
  vtkTextureObject* ActiveGradient = nullptr; // what Activate activated (until Deactivate)
  int ActiveChannels = 0;                      // ChannelGradients activated
  bool ActiveGradientOpacity = false;
  vtkTextureObject* GetGradientTexture() const;
  vtkSmartPointer<vtkTextureObject> GradientOpacityTexture;
  struct GradientOpacityRow // what a row of the texture was made from
  {
    vtkVolumeProperty* Property;
    vtkMTimeType MTime;
    double Top;
    bool operator==(const GradientOpacityRow& o) const
    {
      return this->Property == o.Property && this->MTime == o.MTime && this->Top == o.Top;
    }
  };
  std::vector<GradientOpacityRow> GradientOpacityRows; // (empty: no texture to reuse)

  bool Shade = false;
  bool NearestGradient = false; // nearest interpolation (NearestRule, else textures unfiltered)
  bool Occupancy = false;       // smooth labels: the shader's occupancy gradient instead
  bool NearestAllowed = false;  // AllowNearestRule's
  bool NearestRule = false;     // nearest interpolation: VTK's differences in the shader
  double ChannelScales[4] = { 1, 1, 1, 1 };
  double NearestH[3] = { 1, 1, 1 };      // h_k (0: an axis one texel thick)
  float NearestStep[3] = { 0, 0, 0 };    // h_k / texels_k
  float NearestAxisScale[3] = { 0, 0, 0 }; // a / (2 s_k)
  float NearestChannelScale[4] = { 1, 1, 1, 1 }; // lit channel k: data per texel / Scale
  int NearestChannel[4] = { 0, 1, 2, 3 };        // lit channel k's texture channel
  float OccupancyScale[3] = { 0, 0, 0 }; // 2 h_k a / s_k (occupancyGradient's units)
  bool GradientOpacity = false;
  bool TwoSided = true;
  int LightModel = 0;
  int NumberOfLights = 0;
  float Material[4] = { 0, 0, 0, 1 };
  float LitClamp = 1.0f; // channel 0's ColorScale
  float GradientToEye[9];
  float TextureToEye[16];
  float EntryZMax = 0.0f; // the frame's ZCut
  float EyeToDataset[16]; // eye -> the image's physical frame (before the volume matrix)
  vtkNew<vtkMatrix4x4> EyeToDatasetMatrix; // the same
  float TextureToDataset[16]; // texture -> the same frame
  float CameraDataset[3];      // the camera in that frame
  float Ambient[3] = { 0, 0, 0 }; // the lights' ambient colours x intensity, summed
  std::vector<float> Diffuse, Specular, Direction, Position, Attenuation, Spot, SpotAxis;
};

#endif
// VTK-HeaderTest-Exclude: vtkPreIntegrationShading.h
