// vtkPreIntegrationComponents: which one scalar and which property slot 0 the slab passes
// render for a multi-component input (see the header for the rules); the derived array
// (one component, or the magnitude) and the proxy property that carries the chosen
// slot's functions. Knows no OpenGL and nothing of the passes.
#include "vtkPreIntegrationComponents.h"

#include "vtkArrayDispatch.h"
#include "vtkColorTransferFunction.h"
#include "vtkContourValues.h"
#include "vtkDataArray.h"
#include "vtkDataArrayRange.h"
#include "vtkFloatArray.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPreIntegratedVolumeMapper.h"
#include "vtkPreIntegrationFrame.h"
#include "vtkSMPTools.h"
#include "vtkVersionMacros.h" // For VTK_VERSION_CHECK (the RGBA gradient)
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>

namespace
{
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 4, 0)
constexpr int RGBAGradientComponent = 3; // VTK 9.4: RGBA lit by its alpha's gradient
#else
constexpr int RGBAGradientComponent = 0; // VTK 9.1-9.3: by its red's
#endif

// |v| of every tuple, in parallel.
struct MagnitudeWorker
{
  template <typename ArrayT>
  void operator()(ArrayT* in, vtkFloatArray* out)
  {
    const auto tuples = vtk::DataArrayTupleRange(in);
    float* dst = out->GetPointer(0);
    vtkSMPTools::For(0, tuples.size(),
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType t = begin; t < end; ++t)
        {
          double sum = 0.0;
          for (const auto v : tuples[t])
          {
            sum += static_cast<double>(v) * static_cast<double>(v);
          }
          dst[t] = static_cast<float>(std::sqrt(sum));
        }
      });
  }
};

// The slot whose functions are used where a weight is not 0 (-1: none, -2: several).
int VisibleComponent(vtkVolumeProperty* prop, int n)
{
  int visible = -1;
  for (int i = 0; i < n; ++i)
  {
    if (prop->GetComponentWeight(i) > 0.0)
    {
      visible = visible == -1 ? i : -2;
    }
  }
  return visible;
}

void CopyIsoValues(vtkContourValues* from, vtkContourValues* to)
{
  const int n = from->GetNumberOfContours();
  bool same = to->GetNumberOfContours() == n;
  for (int i = 0; same && i < n; ++i)
  {
    same = to->GetValue(i) == from->GetValue(i);
  }
  if (!same)
  {
    to->SetNumberOfContours(n);
    for (int i = 0; i < n; ++i)
    {
      to->SetValue(i, from->GetValue(i));
    }
  }
}
}

//------------------------------------------------------------------------------
vtkPreIntegrationComponents::vtkPreIntegrationComponents()
{
  this->White->AddRGBPoint(0.0, 1.0, 1.0, 1.0);
  this->Flat->AddPoint(0.0, 0.5);
}
vtkPreIntegrationComponents::~vtkPreIntegrationComponents() = default;

//------------------------------------------------------------------------------
vtkPreIntegrationComponents::Result vtkPreIntegrationComponents::Choose(int vectorMode,
  int vectorComponent, vtkDataArray* scalars, vtkVolumeProperty* prop, Choice& choice,
  std::string& error)
{
  const int n = scalars->GetNumberOfComponents();
  choice = Choice();
  if (n == 1)
  {
    return Render; // the vector modes change nothing (vtkSmartVolumeMapper's rule)
  }
  if (n > 4)
  {
    error = "the scalars have " + std::to_string(n) +
      " components; VTK's volume mappers take 1 to 4 (extract some with "
      "vtkImageExtractComponents)";
    return Refused;
  }
  if (vectorMode == vtkPreIntegratedVolumeMapper::MAGNITUDE)
  {
    choice.Component = -2;
    return Render;
  }
  if (!prop->GetIndependentComponents())
  {
    if (n == 3)
    {
      error = "if IndependentComponents is Off in the volume property, the data must have "
              "either 2 or 4 component scalars (VTK's rule); this array has 3";
      return Refused;
    }
    return Dependent; // (vtkSmartVolumeMapper's COMPONENT mode renders them too)
  }
  if (vectorMode == vtkPreIntegratedVolumeMapper::COMPONENT)
  {
    if (vectorComponent >= n)
    {
      error = "VectorComponent is " + std::to_string(vectorComponent) + " but the scalars have " +
        std::to_string(n) + " components";
      return Refused;
    }
    choice.Component = vectorComponent;
    choice.FunctionSlot = 0;
    return Render;
  }
  const int visible = VisibleComponent(prop, n);
  if (visible == -1)
  {
    return Nothing;
  }
  if (visible == -2)
  {
    choice.Component = -3;
    return Mixed;
  }
  choice.Component = visible;
  choice.FunctionSlot = visible;
  choice.Weight = prop->GetComponentWeight(visible);
  return Render;
}

//------------------------------------------------------------------------------
bool vtkPreIntegrationComponents::IsSupported(
  int vectorMode, int vectorComponent, vtkDataArray* scalars, vtkVolumeProperty* prop)
{
  if (!scalars)
  {
    return false;
  }
  if (!prop)
  {
    return scalars->GetNumberOfComponents() == 1;
  }
  Choice choice;
  std::string error;
  return Choose(vectorMode, vectorComponent, scalars, prop, choice, error) != Refused;
}

//------------------------------------------------------------------------------
vtkPreIntegrationComponents::Result vtkPreIntegrationComponents::Resolve(int vectorMode,
  int vectorComponent, vtkPreIntegrationInputInfo& info, std::string& error, int blendMode)
{
  Choice choice;
  Result result = Choose(vectorMode, vectorComponent, info.Scalars, info.Property, choice, error);
  // VTK 9.1's isosurface of independent components: the component of the largest weight
  // (the first on ties) alone, unweighted. (Its iso-values are normalized over component
  // 0's range there; here they are the component's own values: docs/decisions.md.)
  const int isoSurface = 5; // vtkPreIntegrationBlendModes::IsoSurface
  if (result == Mixed && blendMode == isoSurface)
  {
    int best = 0;
    for (int i = 1; i < info.Scalars->GetNumberOfComponents(); ++i)
    {
      best = info.Property->GetComponentWeight(i) > info.Property->GetComponentWeight(best)
        ? i
        : best;
    }
    choice.Component = choice.FunctionSlot = best;
    result = Render;
  }
  // In the other blend modes VTK 9.1 weighs a component's opacity linearly.
  if (result == Render && choice.Component >= 0 && blendMode > 0)
  {
    choice.OpacityScale = blendMode == isoSurface ? 1.0 : choice.Weight;
    choice.Weight = 1.0;
  }
  this->Rendered = choice.Component;
  this->ColorScale = result == Render ? choice.Weight * choice.Weight : 1.0;
  info.Components = 1;
  info.Dependent = 0;
  if (result == Dependent)
  {
    // The opacity: slot 0's function over the last component's range, the last slot's
    // unit distance (VTK's rule, MULTICOMPONENT.md section 2); LA's colour: slot 0's.
    this->Release();
    const int n = info.Scalars->GetNumberOfComponents();
    Choice opacity;
    opacity.Component = n - 1;
    opacity.White = true;
    this->Views[0].Sync(info.Property, opacity, this);
    if (n == 2)
    {
      Choice color;
      color.Component = 0;
      color.Flat = true;
      this->Views[1].Sync(info.Property, color, this);
    }
    info.Dependent = n;
    return Dependent;
  }
  if (result == Mixed)
  {
    // Each visible component's table is a lone component's (tau / w, w^2 c).
    this->Release();
    int k = 0;
    for (int i = 0; i < info.Scalars->GetNumberOfComponents(); ++i)
    {
      const double w = info.Property->GetComponentWeight(i);
      if (w > 0.0)
      {
        Choice c;
        c.Component = c.FunctionSlot = i;
        c.Weight = w;
        this->Views[k].Sync(info.Property, c, this);
        info.ComponentIndices[k] = i;
        info.ComponentWeights[k] = w;
        ++k;
      }
    }
    info.Components = k;
    return Mixed;
  }
  if (result != Render || choice.Component == -1)
  {
    this->Release(); // nothing derived is needed
    return result;
  }
  info.Scalars = this->Derive(info.Scalars, choice.Component);
  if (choice.Component >= 0)
  {
    this->Views[0].Sync(info.Property, choice, this);
    info.Property = this->Views[0].Proxy;
  }
  return Render;
}

//------------------------------------------------------------------------------
int vtkPreIntegrationComponents::GetShadingChannels(const vtkPreIntegrationInputInfo& info,
  const double (*ranges)[2], vtkPreIntegrationShadingChannel* out)
{
  if (info.IsMixed())
  {
    // Channel k is the k-th visible component; its proxy has its material and its own
    // gradient opacity in slot 0.
    for (int k = 0; k < info.Components; ++k)
    {
      vtkPreIntegrationShadingChannel& c = out[k];
      c.Component = info.ComponentIndices[k];
      std::copy(ranges[k], ranges[k] + 2, c.GradientRange);
      std::copy(ranges[k], ranges[k] + 2, c.OpacityRange);
      c.Property = this->Views[k].Proxy;
    }
    return info.Components;
  }
  const int last = info.Dependent - 1;
  vtkPreIntegrationShadingChannel& c = out[0];
  // LA: component 0's gradient. RGBA: component 0's up to VTK 9.3, the alpha's from 9.4
  // (its computeColor calls computeLighting(..., 3, ...)), as the ray caster built with.
  c.Component = info.Dependent == 4 ? RGBAGradientComponent : 0;
  c.Property = info.Property;
  std::copy(ranges[last], ranges[last] + 2, c.OpacityRange);
  std::copy(ranges[c.Component], ranges[c.Component] + 2, c.GradientRange);
  if (info.Dependent == 4)
  {
    // VTK differentiates the raw texel values and divides by a quarter: data units per
    // raw unit (vtkPreIntegrationVolumeTexture::UploadRGBA's normalisation).
    double unit = ranges[c.Component][1] - ranges[c.Component][0];
    switch (info.Scalars->GetDataType())
    {
      case VTK_UNSIGNED_CHAR:
        unit = 255.0;
        break;
      case VTK_SIGNED_CHAR:
        unit = 127.0;
        break;
      case VTK_SHORT:
        unit = 32767.0;
        break;
      case VTK_UNSIGNED_SHORT:
        unit = 65535.0;
        break;
      case VTK_FLOAT:
        unit = 1.0;
        break;
      default:
        break;
    }
    c.GradientRange[0] = 0.0;
    c.GradientRange[1] = unit;
  }
  return 1;
}

//------------------------------------------------------------------------------
vtkDataArray* vtkPreIntegrationComponents::Derive(vtkDataArray* source, int component)
{
  if (this->Derived && this->DerivedSource == source &&
    this->DerivedSourceMTime == source->GetMTime() && this->DerivedComponent == component)
  {
    return this->Derived;
  }
  const vtkIdType tuples = source->GetNumberOfTuples();
  const std::string name = source->GetName() ? source->GetName() : "scalars";
  if (component == -2)
  {
    vtkNew<vtkFloatArray> magnitude;
    magnitude->SetNumberOfTuples(tuples);
    MagnitudeWorker worker;
    if (!vtkArrayDispatch::Dispatch::Execute(source, worker, magnitude.Get()))
    {
      worker(source, magnitude.Get()); // vtkDataArray's generic API
    }
    magnitude->SetName((name + "_Magnitude").c_str());
    this->Derived = magnitude;
  }
  else
  {
    this->Derived.TakeReference(vtkDataArray::CreateDataArray(source->GetDataType()));
    this->Derived->SetNumberOfComponents(1);
    this->Derived->SetNumberOfTuples(tuples);
    this->Derived->CopyComponent(0, source, component);
    this->Derived->SetName((name + "_" + std::to_string(component)).c_str());
  }
  this->DerivedSource = source;
  this->DerivedSourceMTime = source->GetMTime();
  this->DerivedComponent = component;
  return this->Derived;
}

//------------------------------------------------------------------------------
void vtkPreIntegrationComponents::View::Sync(
  vtkVolumeProperty* prop, const Choice& choice, vtkPreIntegrationComponents* owner)
{
  // Each setter modifies the proxy only on a change: its MTime (the table's, the caches'
  // key) moves when the user's slot does.
  vtkVolumeProperty* p = this->Proxy;
  const int f = choice.FunctionSlot;
  const int m = choice.Component; // the material and unit distance slot
  const double w = choice.Weight;
  p->SetIndependentComponents(1);
  p->SetInterpolationType(prop->GetInterpolationType());
  p->SetShade(0, prop->GetShade(0)); // Shade(0) shades every component (VTK's rule)
  p->SetAmbient(0, prop->GetAmbient(m));
  p->SetDiffuse(0, prop->GetDiffuse(m));
  // The specular term is added to the colour (w^2 c here): VTK weighs a lone component's
  // lit sample by w a = w^2 alpha (alpha = the extinction tau / w's), specular included.
  p->SetSpecular(0, prop->GetSpecular(m) * w * w);
  p->SetSpecularPower(0, prop->GetSpecularPower(m));
  p->SetScalarOpacityUnitDistance(0, prop->GetScalarOpacityUnitDistance(m) * w);
  p->SetScalarOpacity(0,
    choice.Flat ? owner->Flat.Get()
                : this->ScaledOpacity(prop->GetScalarOpacity(f), choice.OpacityScale));
  if (choice.White)
  {
    p->SetColor(0, owner->White.Get());
  }
  else if (prop->GetColorChannels(f) == 1)
  {
    p->SetColor(0, this->ScaledGray(prop->GetGrayTransferFunction(f), w * w));
  }
  else
  {
    p->SetColor(0, this->ScaledColor(prop->GetRGBTransferFunction(f), w * w));
  }
  // The chosen slot's own gradient opacity (not VTK's product over every slot and weight,
  // which makes any zero weight render nothing: docs/mapper.md "Components").
  const bool go = prop->HasGradientOpacity(f) && !prop->GetDisableGradientOpacity(f);
  p->SetGradientOpacity(0, go ? prop->GetStoredGradientOpacity(f) : nullptr);
  CopyIsoValues(prop->GetIsoSurfaceValues(), p->GetIsoSurfaceValues());
}

//------------------------------------------------------------------------------
vtkColorTransferFunction* vtkPreIntegrationComponents::View::ScaledColor(
  vtkColorTransferFunction* f, double scale)
{
  if (scale == 1.0)
  {
    this->Color = nullptr;
    return f;
  }
  if (this->Color && this->ScaledSource == f && this->ScaledSourceMTime == f->GetMTime() &&
    this->ScaledBy == scale)
  {
    return this->Color;
  }
  this->Color = vtkSmartPointer<vtkColorTransferFunction>::New();
  this->Color->SetClamping(f->GetClamping());
  double range[2];
  f->GetRange(range);
  if (f->GetColorSpace() == VTK_CTF_RGB)
  {
    // Linear in RGB: scaling the nodes scales every value between them exactly.
    this->Color->DeepCopy(f);
    double node[6];
    for (int i = 0; i < this->Color->GetSize(); ++i)
    {
      this->Color->GetNodeValue(i, node);
      node[1] *= scale;
      node[2] *= scale;
      node[3] *= scale;
      this->Color->SetNodeValue(i, node);
    }
  }
  else
  {
    // Other colour spaces interpolate nonlinearly: the scaled function sampled densely
    // (the nodes and 1024 steps), linear in RGB between the samples.
    double node[6], rgb[3];
    auto add = [&](double x)
    {
      f->GetColor(x, rgb);
      this->Color->AddRGBPoint(x, scale * rgb[0], scale * rgb[1], scale * rgb[2]);
    };
    for (int i = 0; i < f->GetSize(); ++i)
    {
      f->GetNodeValue(i, node);
      add(node[0]);
    }
    for (int k = 0; k <= 1024; ++k)
    {
      add(range[0] + (range[1] - range[0]) * k / 1024.0);
    }
  }
  this->ScaledSource = f;
  this->ScaledSourceMTime = f->GetMTime();
  this->ScaledBy = scale;
  this->Gray = nullptr;
  return this->Color;
}

//------------------------------------------------------------------------------
vtkPiecewiseFunction* vtkPreIntegrationComponents::View::ScaledGray(
  vtkPiecewiseFunction* f, double scale)
{
  if (scale == 1.0)
  {
    this->Gray = nullptr;
    return f;
  }
  if (this->Gray && this->ScaledSource == f && this->ScaledSourceMTime == f->GetMTime() &&
    this->ScaledBy == scale)
  {
    return this->Gray;
  }
  this->Gray = vtkSmartPointer<vtkPiecewiseFunction>::New();
  this->Gray->DeepCopy(f);
  double node[4];
  for (int i = 0; i < this->Gray->GetSize(); ++i)
  {
    this->Gray->GetNodeValue(i, node);
    node[1] *= scale;
    this->Gray->SetNodeValue(i, node);
  }
  this->ScaledSource = f;
  this->ScaledSourceMTime = f->GetMTime();
  this->ScaledBy = scale;
  this->Color = nullptr;
  return this->Gray;
}

//------------------------------------------------------------------------------
vtkPiecewiseFunction* vtkPreIntegrationComponents::View::ScaledOpacity(
  vtkPiecewiseFunction* f, double scale)
{
  if (scale == 1.0)
  {
    this->Opacity = nullptr;
    return f;
  }
  if (!this->Opacity || this->OpacitySource != f || this->OpacitySourceMTime != f->GetMTime() ||
    this->OpacityBy != scale)
  {
    this->Opacity = vtkSmartPointer<vtkPiecewiseFunction>::New();
    this->Opacity->DeepCopy(f); // (linear between the nodes: scaling them is exact)
    double node[4];
    for (int i = 0; i < this->Opacity->GetSize(); ++i)
    {
      this->Opacity->GetNodeValue(i, node);
      node[1] *= scale;
      this->Opacity->SetNodeValue(i, node);
    }
    this->OpacitySource = f;
    this->OpacitySourceMTime = f->GetMTime();
    this->OpacityBy = scale;
  }
  return this->Opacity;
}

//------------------------------------------------------------------------------
vtkIdType vtkPreIntegrationComponents::GetMemorySize() const
{
  return this->Derived ? static_cast<vtkIdType>(this->Derived->GetActualMemorySize()) * 1024 : 0;
}

//------------------------------------------------------------------------------
void vtkPreIntegrationComponents::Release()
{
  this->Derived = nullptr;
  this->DerivedSource = nullptr;
  this->DerivedSourceMTime = 0;
  this->DerivedComponent = -1;
}

//------------------------------------------------------------------------------
void vtkPreIntegrationComponents::View::Release()
{
  this->Opacity = nullptr;
  this->OpacitySource = nullptr;
  this->Color = nullptr;
  this->Gray = nullptr;
  this->ScaledSource = nullptr;
}
