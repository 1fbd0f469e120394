/**
 * @file    vtkPreIntegrationComponents.h
 * @brief   vtkPreIntegratedVolumeMapper's components unit (private helper): what of a
 *          multi-component input the slab passes render, as one scalar and one property.
 *
 * VTK's mappers take scalars of 1 to 4 components: independent components (each its own
 * functions over its own range, mixed per sample by the component weights; VTK 9.1's rule
 * in shared/MULTICOMPONENT.md section 1), dependent ones (LA, RGBA) and
 * vtkSmartVolumeMapper's vector modes. The slab passes render one scalar with the
 * functions of property slot 0. Resolve turns an input into that wherever the result is
 * VTK's (exact in the limit of small steps, which pre-integration computes per slab):
 * - one component: as it is (VectorMode COMPONENT and MAGNITUDE change nothing, as in
 *   vtkSmartVolumeMapper);
 * - VectorMode MAGNITUDE: |v| of every tuple (float, whatever the input type);
 * - VectorMode COMPONENT k: component k with slot 0's colour, opacity and gradient
 *   opacity and slot k's unit distance and material (vtkSmartVolumeMapper copies slot 0's
 *   functions into slot k and makes the weights one-hot);
 * - independent components of which exactly one, i, has a weight w > 0: component i with
 *   its own functions, material and gradient opacity, the unit distance u_i w and the
 *   colour w^2 c_i (VTK's mixing of a lone component: extinction tau / w, colour w^2 c).
 * Several visible independent components are mixed (Mixed): the input is rendered as
 * it is, each visible component with the proxy property of a lone component
 * (GetComponentProperty), and the slabs mix them by VTK's rule
 * (vtkPreIntegrationComponentsFS.glsl). Dependent components (IndependentComponents
 * off) with 2 (LA) or 4 (RGBA) components are Dependent: the input is rendered as it is,
 * with a proxy for the opacity table (slot 0's opacity over the last component's range,
 * the last slot's unit distance, white) and, for LA, one for the colour table (slot 0's
 * colour over component 0's range) (vtkPreIntegrationDependentFS.glsl). Dependent 3
 * components and more than 4 are refused with the reason. Knows no OpenGL; the derived array and the proxy properties
 * are the only state, remade only when their sources change.
 */
#ifndef vtkPreIntegrationComponents_h
#define vtkPreIntegrationComponents_h

#include "vtkNew.h"
#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <string>

class vtkColorTransferFunction;
class vtkDataArray;
class vtkPiecewiseFunction;
class vtkVolumeProperty;
struct vtkPreIntegrationInputInfo;

/// What lights one channel of a multi-channel input (vtkPreIntegrationShading): whose
/// gradient, in which units, with which material and gradient opacity.
struct vtkPreIntegrationShadingChannel
{
  int Component = 0; // the component of the input's scalars whose gradient it is
  double GradientRange[2] = { 0.0, 1.0 }; // the gradient in units of a quarter of its width
  vtkVolumeProperty* Property = nullptr;  // slot 0: the material and gradient opacity
  double OpacityRange[2] = { 0.0, 1.0 };  // the gradient opacity over a quarter of its width
  double ColorScale = 1.0; // its table's colour scale (a lone component's w^2): the lit bound
};

class vtkPreIntegrationComponents
{
public:
  vtkPreIntegrationComponents();
  ~vtkPreIntegrationComponents();

  enum Result
  {
    Render,  // info's scalars and property are what to render
    Nothing, // valid, but no component is visible (every weight 0): draw nothing
    Refused, // error says why
    Mixed,   // several visible independent components: info.Components says which
    Dependent // dependent LA or RGBA: info.Dependent
  };
  /**
   * Replaces info.Scalars and info.Property with what the passes render (unchanged for a
   * one-component input without a vector mode to apply). In blendMode (a
   * vtkPreIntegrationBlendModes mode) other than composite a lone component's weight w
   * scales its opacity (VTK 9.1's maximum, minimum, average and sum are weighted
   * linearly), not its unit distance and colour; in the isosurface mode several visible
   * components render the one of the largest weight alone (VTK 9.1), unweighted.
   */
  Result Resolve(int vectorMode, int vectorComponent, vtkPreIntegrationInputInfo& info,
    std::string& error, int blendMode = 0);
  /**
   * Whether Resolve would render scalars with this property (IsRenderSupported): no
   * array is made.
   */
  static bool IsSupported(
    int vectorMode, int vectorComponent, vtkDataArray* scalars, vtkVolumeProperty* prop);

  /// The component rendered (-1: all of a one-component input, -2: the magnitude,
  /// -3: several, mixed).
  int GetRenderedComponent() const { return this->Rendered; }
  /// The rendered scalar's colour scale (a lone component of weight w: w^2, else 1): VTK
  /// bounds its lit colour by it (shared/MULTICOMPONENT.md 1.2).
  double GetColorScale() const { return this->ColorScale; }
  /// After Mixed: the k-th visible component's property (its functions in slot 0, unit
  /// distance u w, colour w^2 c), for its table. After Dependent: 0 the opacity table's,
  /// 1 the colour table's (LA).
  vtkVolumeProperty* GetComponentProperty(int k) { return this->Views[k].Proxy; }
  /**
   * After Mixed or Dependent: what lights each channel, by VTK 9.1's rules
   * (shared/MULTICOMPONENT.md 1.3, 2.1, 2.2). Mixed: each visible component its own
   * gradient over its own range, its own material and gradient opacity (the component's
   * own, not VTK's product: docs/decisions.md), one channel per visible component.
   * Dependent: one channel, component 0's gradient (VTK 9.1's, not the one its header
   * names; RGBA built against VTK 9.4 or later: the alpha's, as that VTK's ray caster),
   * slot 0's material and gradient opacity, the opacity over the last component's range;
   * LA's gradient over component 0's range, RGBA's in VTK's raw units (GL's
   * normalisation of the type; the larger types per component). ranges[k]: the range of
   * the volume texture's channel k. Returns the number of channels.
   */
  int GetShadingChannels(const vtkPreIntegrationInputInfo& info, const double (*ranges)[2],
    vtkPreIntegrationShadingChannel* out);
  /// Bytes of the derived one-component array (0 when the input is rendered as it is).
  vtkIdType GetMemorySize() const;
  /// Frees the derived array (the next Resolve remakes it).
  void Release();

private:
  // Which component (>= 0) or the magnitude (-2) of source, with whose functions.
  struct Choice
  {
    int Component = -1;   // -1: the input as it is; -2: the magnitude
    int FunctionSlot = 0; // the property slot of the colour, opacity, gradient opacity
    double Weight = 1.0;  // unit distance x w, colour x w^2
    bool White = false;   // the colour white (a dependent opacity table)
    bool Flat = false;    // the opacity constant (a dependent LA colour table)
    double OpacityScale = 1.0; // the opacity x this (a lone component in a blend mode)
  };
  static Result Choose(int vectorMode, int vectorComponent, vtkDataArray* scalars,
    vtkVolumeProperty* prop, Choice& choice, std::string& error);
  vtkDataArray* Derive(vtkDataArray* source, int component);

  // One component's proxy property: its slot's functions in slot 0, the w^2-scaled
  // colour (only while a weight below 1 is rendered).
  struct View
  {
    vtkNew<vtkVolumeProperty> Proxy;
    vtkSmartPointer<vtkColorTransferFunction> Color;
    vtkSmartPointer<vtkPiecewiseFunction> Gray;
    void* ScaledSource = nullptr;
    vtkMTimeType ScaledSourceMTime = 0;
    double ScaledBy = 1.0;
    void Sync(vtkVolumeProperty* prop, const Choice& choice, vtkPreIntegrationComponents* owner);
    vtkColorTransferFunction* ScaledColor(vtkColorTransferFunction* f, double scale);
    vtkPiecewiseFunction* ScaledGray(vtkPiecewiseFunction* f, double scale);
    vtkSmartPointer<vtkPiecewiseFunction> Opacity; // OpacityScale's copy
    void* OpacitySource = nullptr;
    vtkMTimeType OpacitySourceMTime = 0;
    double OpacityBy = 1.0;
    vtkPiecewiseFunction* ScaledOpacity(vtkPiecewiseFunction* f, double scale);
    void Release();
  };

  vtkSmartPointer<vtkDataArray> Derived;
  vtkDataArray* DerivedSource = nullptr;
  vtkMTimeType DerivedSourceMTime = 0;
  int DerivedComponent = -1;
  int Rendered = -1;
  double ColorScale = 1.0;
  View Views[4]; // [0]: a lone component's; Mixed: each visible component's
  vtkNew<vtkColorTransferFunction> White; // the dependent opacity table's colour
  vtkNew<vtkPiecewiseFunction> Flat;      // the dependent LA colour table's opacity
};

#endif
// VTK-HeaderTest-Exclude: vtkPreIntegrationComponents.h
