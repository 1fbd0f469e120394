/**
 * @class   vtkPreIntegrationSlabShaders
 * @brief   The GLSL of vtkPreIntegratedVolumeMapper's slab passes, composed per variant
 *          from the .glsl pieces (private helper).
 *
 * The vertex shader is one file; the fragment shader is a common part
 * (vtkPreIntegratedVolumeMapperFS.glsl) into which the pieces a variant adds are
 * inserted at its PreIntegration tags: the classification (pre-integrated or
 * post-classification, or a blend mode's slab), the clipping planes, the cropping
 * regions, the empty-space early tests and the exit pass's main, and when shaded (or
 * with a gradient opacity) the shading piece and the shaded classification. Both get the
 * variant's defines. The composed text differs from one big
 * file with every piece under #ifdef only in comments and blank lines: the arithmetic
 * reaching the driver is the same.
 *
 * Knows no OpenGL state and no transfer-function math: strings only.
 */
#ifndef vtkPreIntegrationSlabShaders_h
#define vtkPreIntegrationSlabShaders_h

#include <string>
#include <vector>

struct vtkPreIntegrationFrame;

class vtkPreIntegrationSlabShaders
{
public:
  enum Pass
  {
    SlicePass = 0,
    EntryPass = 1,
    ExitPass = 2
  };

  /** What selects a variant (besides the frame's projection, depth use and planes). */
  struct Variant
  {
    int Pass = SlicePass;
    bool PreIntegrated = true;
    bool Reuse = false;      // back-sample reuse (REUSE_BACK_SAMPLES, entry: REUSE_ENTRY)
    int SamplesPerSlab = 1;  // pre-integrated sub-slabs
    bool Nearest = false;    // NEAREST: piecewise-constant (sub-)slabs (pre-integrated)
    int Components = 1;      // COMPONENTS: visible independent components mixed (2-4)
    int Dependent = 0;       // DEPENDENT: dependent components, 2 (LA) or 4 (RGBA)
    bool Mask = false;       // MASK: a binary mask (maskTex)
    bool LabelMap = false;   // LABEL_MAP (with MASK): maskTex holds label-table layers
    bool LabelGradientOpacity = false; // LABEL_GRADIENT_OPACITY: the layers' G (lit)
    bool SmoothLabels = false; // SMOOTH_LABELS: scalarAt picks the label (volumeSize)
    bool SmoothMask = false;   // SMOOTH_MASK (with LABEL_MAP): labelAt picks the layer
    bool EarlyTests = false; // slice pass with the empty-space bounds or termination
    int BlendMode = 0;       // vtkPreIntegrationBlendModes::Mode (0: composite)
    int IsoValues = 0;       // isosurface mode: the number of iso-values
    bool Cropping = false;   // a cropping region mask (CROPPING)
    bool Shade = false;           // SHADE: lit samples
    bool GradientOpacity = false; // GRADIENT_OPACITY
    int LightModel = 0;           // 0 no light on, 1 VTK's headlight, 2 eye-space lights
    int NumberOfLights = 1;
    bool TwoSided = true;
    bool NearestGradient = false; // NEAREST_GRADIENT: VTK's nearest differences, in the shader
    bool FrontTable = false; // FRONT_TABLE: the front-weighted fractions (shaded, pre-int.)
    int Volumes = 0;         // MULTI_VOLUME: a vtkMultiVolume's ports (0: one volume)
    int VolumeShade = 0;           // the ports shaded (bit i: port i; the lights above)
    int VolumeGradientOpacity = 0; // the ports with a gradient opacity
    // Ports packed as channels of one texture (vtkPreIntegrationMultiVolumeChannels): per
    // port, the port whose texture and coordinates it reads (itself when not packed) and
    // its channel; empty: none packed.
    std::vector<int> VolumeSource;
    std::vector<int> VolumeChannel;
  };

  static std::string Vertex(const Variant& v, const vtkPreIntegrationFrame& frame);
  static std::string Fragment(const Variant& v, const vtkPreIntegrationFrame& frame);

private:
  // source with its defines block filled in for the variant.
  static std::string WithDefines(
    const char* source, const Variant& v, const vtkPreIntegrationFrame& frame);
};

#endif
// VTK-HeaderTest-Exclude: vtkPreIntegrationSlabShaders.h
