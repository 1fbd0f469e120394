/**
 * @file    vtkPreIntegrationLabelMap.h
 * @brief   vtkPreIntegratedVolumeMapper's label-map mask (private helper): one
 *          pre-integration table per label with functions of its own, as the layers of
 *          one 2D texture (stacked along t), layer 0 the unlabelled voxels' (the main
 *          functions).
 *
 * VTK 9.1's GPU ray caster with MaskType LabelMapMaskType (vtkVolumeShaderComposer.h,
 * CompositeMaskImplementation; vtkOpenGLVolumeMaskTransferFunction2D.cxx) reads the mask
 * with nearest interpolation; where it is 0 the sample has the main functions, where it is
 * label k > 0 label k's colour and scalar opacity (vtkVolumeProperty::SetLabelColor,
 * SetLabelScalarOpacity; a label without one of them takes the main one), and with
 * MaskBlendFactor f < 1 the sample is (1 - f) main + f label (colour and opacity, not
 * premultiplied); f = 0 ignores the mask. Here each label with functions of its own gets
 * a proxy property with those functions and the main unit distance (the label's opacity
 * is taken per ScalarOpacityUnitDistance, as every other opacity: VTK 9.1 applies it
 * uncorrected per sample, so its picture changes with the sample distance); with f < 1
 * the colour (1 - f) c_main + f c_label and the extinctions blended as VTK's blend of the
 * samples' opacities tends to for short steps, functions of the scalar that are
 * pre-integrated exactly;
 * and its table; the mask texture holds each voxel's layer (vtkPreIntegrationMask), so
 * any label value works. At most MaximumLabels labels. Knows no transfer-function math
 * (the table filter has it) and nothing of the slices.
 */
#ifndef vtkPreIntegrationLabelMap_h
#define vtkPreIntegrationLabelMap_h

#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <map>
#include <string>
#include <vector>

class vtkOpenGLRenderWindow;
class vtkPiecewiseFunction;
class vtkPreIntegrationTable;
class vtkTextureObject;
class vtkVolumeProperty;
class vtkWindow;

class vtkPreIntegrationLabelMap
{
public:
  /** Labels with functions of their own (VTK has no limit but the texture height). */
  static constexpr int MaximumLabels = 63;

  vtkPreIntegrationLabelMap();
  ~vtkPreIntegrationLabelMap();

  /**
   * Reads labels' functions (their property, main's functions for the unlabelled voxels
   * and the labels' missing ones, blend = MaskBlendFactor): the layer of each label. False
   * with error for a label function without points, a label below 1, or more than
   * MaximumLabels labels.
   */
  bool Prepare(vtkVolumeProperty* labels, vtkVolumeProperty* main, double blend,
    std::string& error);
  /** Label value -> layer (1, 2, ...; a value not listed is layer 0), after Prepare. */
  const std::map<int, int>& GetLayers() const { return this->Layers; }
  /**
   * The layer of the nonzero mask values without functions of their own (0: the
   * unlabelled one). VTK 9.1 draws them with the main functions but as labelled voxels:
   * without the main gradient opacity (a label's G of ones). Where the main property has
   * a gradient opacity that is a layer of its own, the last: the main table, that G.
   */
  int GetOtherLayer() const { return this->OtherLayer; }
  /** Layers with the unlabelled one (1 + labels, + 1 with an other layer). */
  int GetNumberOfLayers() const
  {
    return 1 + static_cast<int>(this->Layers.size()) + (this->OtherLayer > 0 ? 1 : 0);
  }
  /**
   * An opacity at least every layer's at each scalar (their maximum at the union of
   * their nodes: above it between them), for empty-space skipping; after Prepare.
   */
  vtkPiecewiseFunction* GetVisibleOpacity() const;

  /**
   * The N x (N layers) texture (N x layers in post-classification, mode 1) of the
   * tables for slab length distance with settings' method, size and transparency floor,
   * over range with n entries a side (the main table's); cached. uploads counts the
   * tables computed. nullptr with error.
   */
  vtkTextureObject* Update(vtkOpenGLRenderWindow* window, vtkPreIntegrationTable* settings,
    int mode, double distance, const double range[2], int n, int& uploads,
    std::string& error);

  /** Whether a label has a gradient opacity of its own (after Prepare). */
  bool HasGradientOpacity() const { return this->GradientOpacities; }

  /**
   * The labels' gradient opacities as VTK 9.1 applies them (its in_labelMapGradientOpacity:
   * a labelled voxel takes its label's, and not the main one): row k of a 1024 x layers
   * texture is layer k's factor G over the gradient magnitude [0, R / 4] (R the width of
   * range, the data's, as the main gradient opacity's), f G_label + (1 - f) G_main with
   * f the MaskBlendFactor, G_label the label's function (1 without one), G_main the main
   * property's effective gradient opacity (1 without one); row 0 ones (the unlabelled
   * voxels take the main G). Cached (after Prepare); nullptr with error.
   */
  vtkTextureObject* UpdateGradientOpacity(
    vtkOpenGLRenderWindow* window, const double range[2], std::string& error);

  /** Bytes of the textures. */
  vtkIdType GetMemorySize() const;
  void ReleaseGraphicsResources(vtkWindow* window);
  /** Forgets the textures without a GL call (their window is gone). */
  void Drop();

private:
  vtkPreIntegrationLabelMap(const vtkPreIntegrationLabelMap&) = delete;
  void operator=(const vtkPreIntegrationLabelMap&) = delete;
  struct Layer;
  struct Entry;

  std::map<int, int> Layers;
  int OtherLayer = 0;
  vtkSmartPointer<vtkPiecewiseFunction> Visible;
  std::vector<Layer*> Tables;   // layer 0 first
  std::vector<vtkMTimeType> Key; // what the proxies were made from
  std::vector<Entry*> Entries;  // textures per (mode, distance)
  bool GradientOpacities = false;
  int Generation = 0; // of Key
  // What the gradient opacity texture is made of (Prepare): each layer's label function
  // (layer 0 and labels without one: nullptr), the main one (nullptr: none), the blend.
  std::vector<vtkSmartPointer<vtkPiecewiseFunction>> LayerGradients;
  vtkSmartPointer<vtkPiecewiseFunction> MainGradient;
  double Blend = 1.0;
  std::vector<bool> LayerScaled; // G scales the layer's extinction (its table's floor)
  vtkSmartPointer<vtkTextureObject> GradientTexture;
  int GradientGeneration = -1; // of the texture
  double GradientRange[2] = { 0.0, 0.0 };
};

#endif
// VTK-HeaderTest-Exclude: vtkPreIntegrationLabelMap.h
