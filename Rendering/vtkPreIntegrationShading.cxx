// vtkPreIntegrationShading: the shaded passes' inputs besides the slabs: the gradient
// texture and the gradient opacity table (made only when used), the material and the
// renderer's lights in eye space, and their uniforms. Knows nothing of the slices, the
// table textures or the window's lifetime.
#include "vtkPreIntegrationShading.h"

#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPreIntegrationBlendModes.h"
#include "vtkPreIntegrationFrame.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtkVolumeProperty.h"
#include "vtkPreIntegrationGL.h"

#include <algorithm>
#include <cmath>

namespace
{

void Append3(std::vector<float>& v, const double x[3], double scale = 1.0)
{
  for (int k = 0; k < 3; ++k)
  {
    v.push_back(static_cast<float>(x[k] * scale));
  }
}
}

vtkPreIntegrationShading::vtkPreIntegrationShading() = default;

vtkPreIntegrationShading::~vtkPreIntegrationShading() = default;

//------------------------------------------------------------------------------
bool vtkPreIntegrationShading::HasEffectiveGradientOpacity(vtkVolumeProperty* prop)
{
  if (!prop->HasGradientOpacity(0) || prop->GetDisableGradientOpacity(0))
  {
    return false;
  }
  return ChangesOpacity(prop->GetStoredGradientOpacity(0));
}

//------------------------------------------------------------------------------
bool vtkPreIntegrationShading::ChangesOpacity(vtkPiecewiseFunction* f)
{
  if (!f)
  {
    return false;
  }
  double node[4];
  for (int i = 0; i < f->GetSize(); ++i)
  {
    f->GetNodeValue(i, node);
    if (node[1] != 1.0)
    {
      return true;
    }
  }
  return false;
}

//------------------------------------------------------------------------------
bool vtkPreIntegrationShading::Prepare(vtkObject* owner, vtkOpenGLRenderWindow* win,
  vtkRenderer* ren, const vtkPreIntegrationInputInfo& info, const vtkPreIntegrationFrame& frame,
  const double dataRange[2], std::string& error, bool gradient, double colorScale)
{
  vtkPreIntegrationShadingChannel scalar;
  scalar.ColorScale = colorScale;
  scalar.Component = 0;
  scalar.Property = info.Property;
  std::copy(dataRange, dataRange + 2, scalar.GradientRange);
  std::copy(dataRange, dataRange + 2, scalar.OpacityRange);
  return this->Prepare(owner, win, ren, info, frame, &scalar, 1, error, gradient);
}

//------------------------------------------------------------------------------
bool vtkPreIntegrationShading::Prepare(vtkObject* owner, vtkOpenGLRenderWindow* win,
  vtkRenderer* ren, const vtkPreIntegrationInputInfo& info, const vtkPreIntegrationFrame& frame,
  const vtkPreIntegrationShadingChannel* channels, int n, std::string& error, bool gradient)
{
  vtkVolumeProperty* prop = info.Property;
  n = std::max(1, std::min(n, 4));
  this->Channels = n;
  this->BrickGradient = nullptr;
  std::fill(this->BrickChannelGradients, this->BrickChannelGradients + 3, nullptr);
  // Which blend modes are lit is decided here, once: the composite mode and the
  // isosurface's hits are shaded and weighted by the gradient opacity (as VTK 9.1's); the
  // other modes are unlit and without gradient opacity (VTK's average and additive ignore
  // it; its maximum and minimum take it at the ray's exit: warned, see
  // WarnAboutCompatibility).
  const bool lit = info.BlendMode == vtkPreIntegrationBlendModes::Composite ||
    info.BlendMode == vtkPreIntegrationBlendModes::IsoSurface;
  // Shade(0) shades every channel (VTK's rule); a channel's gradient opacity is its own.
  this->Shade = lit && prop->GetShade(0) != 0;
  // Nearest interpolation: VTK differentiates nearest texel values, so the gradient is the
  // texel's own central difference (the texture read unfiltered), not interpolated.
  this->NearestGradient = prop->GetInterpolationType() == VTK_NEAREST_INTERPOLATION;
  this->Occupancy = info.SmoothLabels;
  // A label map's gradient opacities need the gradient (its G per layer; the main rows
  // are ones where the main property has none).
  this->GradientOpacity = lit && info.LabelGradientOpacity;
  for (int k = 0; k < n; ++k)
  {
    this->GradientOpacity =
      this->GradientOpacity || (lit && HasEffectiveGradientOpacity(channels[k].Property));
  }
  if (!this->IsActive())
  {
    return true;
  }
  double spacing[3];
  info.Image->GetSpacing(spacing);
  // The gradient texture's per-axis factors (vtkPreIntegrationGradientTexture) for the
  // gradients the shader computes: h_k = n_k / (n_k - 1) and a / (2 s_k). Smooth labels:
  // the occupancy gradient of the sample's label in those units for a scalar that is the
  // data range R where the label is, 0 elsewhere (so the gradient opacity sees a boundary
  // as a jump of R whatever the labels' values): 2 h_k a / s_k times the occupancy's.
  const double mean = (spacing[0] + spacing[1] + spacing[2]) / 3.0;
  for (int k = 0; k < 3; ++k)
  {
    const int d = info.TextureSize[k];
    this->NearestH[k] = d > 1 ? d / (d - 1.0) : 0.0;
    this->NearestAxisScale[k] = d > 1 ? static_cast<float>(0.5 * mean / spacing[k]) : 0.0f;
    this->OccupancyScale[k] = static_cast<float>(4.0 * this->NearestH[k]) *
      this->NearestAxisScale[k];
  }
  this->PrepareNearestRule(info, channels, n);
  gradient = gradient && !this->Occupancy && !this->NearestRule;
  if (!gradient)
  {
    // (bricks' own gradient textures, or the shader's: none of the whole volume is kept)
    this->Gradient.ReleaseGraphicsResources(win);
    for (auto& g : this->ChannelGradients)
    {
      g.ReleaseGraphicsResources(win);
    }
  }
  for (int k = 0; gradient && k < n; ++k)
  {
    vtkPreIntegrationGradientTexture& g = k == 0 ? this->Gradient : this->ChannelGradients[k - 1];
    if (!g.Update(win, info.Scalars, info.TextureSize, spacing, channels[k].GradientRange, error,
          channels[k].Component))
    {
      return false;
    }
  }
  for (int k = n; k < 4; ++k)
  {
    this->ChannelGradients[k - 1].ReleaseGraphicsResources(win); // (no longer a channel)
  }
  if (this->GradientOpacity && !this->UpdateGradientOpacity(win, channels, error))
  {
    return false;
  }

  // Gradient (index frame scaled by the spacing) -> eye: a covector, so the inverse
  // transpose of index -> eye, times the spacing.
  vtkNew<vtkMatrix4x4> eyeToIndex;
  vtkMatrix4x4::Invert(frame.IndexToEye, eyeToIndex);
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      // (A^-T)(r, c) = (A^-1)(c, r); column-major for GLSL.
      this->GradientToEye[c * 3 + r] =
        static_cast<float>(eyeToIndex->GetElement(c, r) * spacing[c]);
    }
  }
  this->EntryZMax = static_cast<float>(frame.ZCut);
  vtkNew<vtkMatrix4x4> eyeToDataset;
  vtkMatrix4x4::Multiply4x4(info.Image->GetIndexToPhysicalMatrix(), eyeToIndex, eyeToDataset);
  vtkPreIntegrationToColumnMajor(eyeToDataset, this->EyeToDataset);
  this->EyeToDatasetMatrix->DeepCopy(eyeToDataset);
  this->SetTextureFrame(frame);
  for (int r = 0; r < 3; ++r)
  {
    this->CameraDataset[r] = static_cast<float>(eyeToDataset->GetElement(r, 3));
  }

  for (int k = 0; k < n; ++k)
  {
    vtkVolumeProperty* m = channels[k].Property;
    float* to = this->ChannelMaterials + 4 * k;
    to[0] = static_cast<float>(m->GetAmbient(0));
    to[1] = static_cast<float>(m->GetDiffuse(0));
    to[2] = static_cast<float>(m->GetSpecular(0));
    to[3] = static_cast<float>(m->GetSpecularPower(0));
    this->ChannelRows[k] = (k + 0.5f) / n;
  }
  std::copy(this->ChannelMaterials, this->ChannelMaterials + 4, this->Material);
  this->LitClamp = static_cast<float>(channels[0].ColorScale);
  this->TwoSided = ren->GetTwoSidedLighting() != 0;
  double worldToEye[16];
  vtkMatrix4x4::DeepCopy(worldToEye, ren->GetActiveCamera()->GetModelViewTransformMatrix());
  this->CollectLights(owner, ren, worldToEye);
  return true;
}

//------------------------------------------------------------------------------
void vtkPreIntegrationShading::AllowNearestRule(const double* scales)
{
  this->NearestAllowed = scales != nullptr;
  if (scales)
  {
    std::copy(scales, scales + 4, this->ChannelScales);
  }
}

//------------------------------------------------------------------------------
void vtkPreIntegrationShading::PrepareNearestRule(const vtkPreIntegrationInputInfo& info,
  const vtkPreIntegrationShadingChannel* channels, int n)
{
  // VTK 9.1: g_k = (F(p + h_k) - F(p - h_k)) / 2 a / s_k of the nearest texels, over a
  // quarter of the channel's range (vtkPreIntegrationGradientTexture's units).
  this->NearestRule = this->NearestAllowed && this->NearestGradient && !this->Occupancy;
  if (!this->NearestRule)
  {
    return;
  }
  for (int k = 0; k < n; ++k) // (NearestH, NearestAxisScale: Prepare's)
  {
    // Mixed: the k-th visible component is channel k; dependent: its component's channel.
    const int c = info.IsMixed() ? k : (info.Dependent > 0 ? channels[k].Component : 0);
    const double width = channels[k].GradientRange[1] - channels[k].GradientRange[0];
    this->NearestChannel[k] = c;
    this->NearestChannelScale[k] =
      static_cast<float>(this->ChannelScales[c] / (width > 0.0 ? 0.25 * width : 1.0));
  }
  this->SetNearestTexels(info.TextureSize); // (Prepare releases the gradient textures)
}

//------------------------------------------------------------------------------
void vtkPreIntegrationShading::SetNearestTexels(const int texels[3])
{
  for (int k = 0; k < 3; ++k)
  {
    this->NearestStep[k] = static_cast<float>(this->NearestH[k] / std::max(texels[k], 1));
  }
}

//------------------------------------------------------------------------------
void vtkPreIntegrationShading::SetTextureFrame(const vtkPreIntegrationFrame& frame)
{
  vtkNew<vtkMatrix4x4> eyeToTex;
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      eyeToTex->SetElement(r, c, frame.EyeToTexture[c * 4 + r]);
    }
  }
  eyeToTex->Invert();
  vtkPreIntegrationToColumnMajor(eyeToTex, this->TextureToEye);
  // The headlight per fragment (perspective): texture -> dataset in one product, and the
  // camera's dataset position, rather than two matrix products and a third for the eye.
  vtkNew<vtkMatrix4x4> textureToDataset;
  vtkMatrix4x4::Multiply4x4(this->EyeToDatasetMatrix, eyeToTex, textureToDataset);
  vtkPreIntegrationToColumnMajor(textureToDataset, this->TextureToDataset);
}

//------------------------------------------------------------------------------
void vtkPreIntegrationShading::SetBrick(const vtkPreIntegrationFrame& brick,
  vtkTextureObject* gradient, vtkTextureObject* const* channels)
{
  this->SetTextureFrame(brick);
  this->BrickGradient = gradient;
  for (int k = 0; k < 3; ++k)
  {
    this->BrickChannelGradients[k] = channels && k + 1 < this->Channels ? channels[k] : nullptr;
  }
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkPreIntegrationShading::GetChannelGradientTexture(int k) const
{
  return this->BrickChannelGradients[k - 1] ? this->BrickChannelGradients[k - 1]
                                            : this->ChannelGradients[k - 1].GetTexture();
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkPreIntegrationShading::GetGradientTexture() const
{
  return this->BrickGradient ? this->BrickGradient : this->Gradient.GetTexture();
}

//------------------------------------------------------------------------------
void vtkPreIntegrationShading::CollectLights(
  vtkObject* owner, vtkRenderer* ren, const double worldToEye[16])
{
  for (std::vector<float>* v : { &this->Diffuse, &this->Specular, &this->Direction,
         &this->Position, &this->Attenuation, &this->Spot, &this->SpotAxis })
  {
    v->clear();
  }
  std::vector<vtkLight*> on;
  vtkCollectionSimpleIterator it;
  vtkLightCollection* lights = ren->GetLights();
  lights->InitTraversal(it);
  for (vtkLight* l = lights->GetNextLight(it); l; l = lights->GetNextLight(it))
  {
    if (l->GetSwitch())
    {
      on.push_back(l);
    }
  }
  if (on.size() > static_cast<size_t>(MaximumLights))
  {
    vtkWarningWithObjectMacro(owner, "Only the first " << MaximumLights
                                                        << " lights that are on are used.");
    on.resize(MaximumLights);
  }
  this->NumberOfLights = static_cast<int>(on.size());
  // VTK 9.1's headlight path: the renderer's automatic light alone.
  this->LightModel = on.empty()
    ? 0
    : ((on.size() == 1 && on[0]->GetIntensity() == 1.0 && on[0]->LightTypeIsHeadlight() &&
         !on[0]->GetPositional())
          ? 1
          : 2);
  this->Ambient[0] = this->Ambient[1] = this->Ambient[2] = 0.0f;
  for (vtkLight* l : on)
  {
    const double intensity = l->GetIntensity();
    for (int k = 0; k < 3; ++k)
    {
      this->Ambient[k] += static_cast<float>(l->GetAmbientColor()[k] * intensity);
    }
    Append3(this->Diffuse, l->GetDiffuseColor(), intensity);
    Append3(this->Specular, l->GetSpecularColor(), intensity);
    double pos[4] = { 0, 0, 0, 1 }, fp[4] = { 0, 0, 0, 1 }, pe[4], fe[4];
    l->GetTransformedPosition(pos);
    l->GetTransformedFocalPoint(fp);
    vtkMatrix4x4::MultiplyPoint(worldToEye, pos, pe);
    vtkMatrix4x4::MultiplyPoint(worldToEye, fp, fe);
    double axis[3] = { fe[0] - pe[0], fe[1] - pe[1], fe[2] - pe[2] }; // light -> focus
    vtkMath::Normalize(axis);
    const double toLight[3] = { -axis[0], -axis[1], -axis[2] };
    Append3(this->Direction, toLight);
    Append3(this->Position, pe);
    Append3(this->Attenuation, l->GetAttenuationValues());
    Append3(this->SpotAxis, axis);
    const bool spot = l->GetPositional() && l->GetConeAngle() <= 90.0; // as VTK 9.1
    const double spotValues[3] = { l->GetPositional() ? 1.0 : 0.0,
      spot ? std::cos(vtkMath::RadiansFromDegrees(l->GetConeAngle())) : -2.0,
      spot ? l->GetExponent() : 0.0 };
    Append3(this->Spot, spotValues);
  }
}

//------------------------------------------------------------------------------
bool vtkPreIntegrationShading::UpdateGradientOpacity(vtkOpenGLRenderWindow* win,
  const vtkPreIntegrationShadingChannel* channels, std::string& error)
{
  const int n = this->Channels;
  std::vector<GradientOpacityRow> rows;
  for (int k = 0; k < n; ++k)
  {
    vtkVolumeProperty* prop = channels[k].Property;
    const double* range = channels[k].OpacityRange;
    const double width = range[1] - range[0];
    const double top = 0.25 * (width > 0.0 ? width : 4.0);
    const bool has = HasEffectiveGradientOpacity(prop);
    vtkPiecewiseFunction* f = has ? prop->GetStoredGradientOpacity(0) : nullptr;
    rows.push_back({ has ? prop : nullptr, f ? std::max(f->GetMTime(), prop->GetMTime()) : 0,
      has ? top : 0.0 });
  }
  if (this->GradientOpacityTexture && this->GradientOpacityTexture->GetHandle() &&
    rows == this->GradientOpacityRows)
  {
    return true;
  }
  std::vector<float> values(static_cast<size_t>(GradientOpacityTableSize) * n, 1.0f);
  for (int k = 0; k < n; ++k)
  {
    if (rows[k].Property)
    {
      channels[k].Property->GetStoredGradientOpacity(0)->GetTable(0.0, rows[k].Top,
        GradientOpacityTableSize, values.data() + static_cast<size_t>(k) * GradientOpacityTableSize);
    }
  }
  if (!this->GradientOpacityTexture)
  {
    this->GradientOpacityTexture = vtkSmartPointer<vtkTextureObject>::New();
  }
  vtkTextureObject* t = this->GradientOpacityTexture;
  t->SetContext(win);
  t->ResetFormatAndType();
  t->SetWrapS(vtkTextureObject::ClampToEdge);
  t->SetWrapT(vtkTextureObject::ClampToEdge);
  t->SetMinificationFilter(vtkTextureObject::Linear);
  t->SetMagnificationFilter(vtkTextureObject::Linear);
  t->SetInternalFormat(GL_R32F);
  t->SetFormat(GL_RED);
  t->SetDataType(GL_FLOAT);
  if (!t->Create2DFromRaw(GradientOpacityTableSize, n, 1, VTK_FLOAT, values.data()))
  {
    error = "could not create the gradient opacity texture";
    t->ReleaseGraphicsResources(win);
    this->GradientOpacityRows.clear();
    return false;
  }
  this->GradientOpacityRows = rows;
  return true;
}

//------------------------------------------------------------------------------
void vtkPreIntegrationShading::Configure(vtkPreIntegrationSlabShaders::Variant& v) const
{
  v.Shade = this->Shade;
  v.GradientOpacity = this->GradientOpacity;
  v.LightModel = this->LightModel;
  v.NumberOfLights = this->NumberOfLights;
  v.TwoSided = this->TwoSided;
  v.NearestGradient = this->NearestRule;
}

//------------------------------------------------------------------------------
void vtkPreIntegrationShading::Activate()
{
  this->Deactivate();
  // (gradients in the shader: no texture)
  const bool textures = !this->Occupancy && !this->NearestRule;
  this->ActiveGradient = textures ? this->GetGradientTexture() : nullptr;
  const int filter = this->NearestGradient ? vtkTextureObject::Nearest : vtkTextureObject::Linear;
  for (int k = textures ? 0 : this->Channels; k < this->Channels; ++k)
  {
    vtkTextureObject* t = k == 0 ? this->ActiveGradient : this->GetChannelGradientTexture(k);
    t->SetMinificationFilter(filter); // (sent when it is bound)
    t->SetMagnificationFilter(filter);
    t->Activate();
    if (k > 0)
    {
      this->ActiveChannelGradients[k - 1] = t;
    }
  }
  this->ActiveChannels = textures ? this->Channels - 1 : 0;
  if (this->GradientOpacity)
  {
    this->GradientOpacityTexture->Activate();
    this->ActiveGradientOpacity = true;
  }
}

//------------------------------------------------------------------------------
void vtkPreIntegrationShading::Deactivate()
{
  // Only what Activate activated, once: a streamed brick's gradient texture may be
  // deleted after its deactivation (vtkPreIntegrationVolumeBricks::MakeResident).
  if (this->ActiveGradientOpacity)
  {
    this->GradientOpacityTexture->Deactivate();
    this->ActiveGradientOpacity = false;
  }
  if (this->ActiveGradient)
  {
    this->ActiveGradient->Deactivate();
    this->ActiveGradient = nullptr;
  }
  for (int k = 0; k < this->ActiveChannels; ++k)
  {
    this->ActiveChannelGradients[k]->Deactivate();
    this->ActiveChannelGradients[k] = nullptr;
  }
  this->ActiveChannels = 0;
}

//------------------------------------------------------------------------------
void vtkPreIntegrationShading::SetUniforms(
  vtkShaderProgram* program, const std::string& suffix) const
{
  // (suffix: a vtkMultiVolume port's copy of the piece, vtkPreIntegrationMultiVolume)
  auto name = [&suffix](const char* n) { return n + suffix; };
  if (this->Occupancy)
  {
    program->SetUniform3f("occupancyScale", this->OccupancyScale);
  }
  else if (this->NearestRule)
  {
    program->SetUniform3f("nearestStep", this->NearestStep);
    program->SetUniform3f("nearestAxisScale", this->NearestAxisScale);
    program->SetUniform4f("nearestChannelScale", this->NearestChannelScale);
    program->SetUniform1iv("nearestChannel", 4, this->NearestChannel);
  }
  else
  {
    program->SetUniformi(
      name("gradientTex").c_str(), this->GetGradientTexture()->GetTextureUnit());
  }
  program->SetUniformMatrix3x3(
    name("gradientToEye").c_str(), const_cast<float*>(this->GradientToEye));
  program->SetUniformMatrix4x4(
    name("textureToEye").c_str(), const_cast<float*>(this->TextureToEye));
  program->SetUniformf(name("entryZMax").c_str(), this->EntryZMax); // parallel projection only
  program->SetUniformMatrix4x4(
    name("eyeToDataset").c_str(), const_cast<float*>(this->EyeToDataset));
  program->SetUniformMatrix4x4(
    name("textureToDataset").c_str(), const_cast<float*>(this->TextureToDataset));
  program->SetUniform3f(name("cameraDataset").c_str(), this->CameraDataset);
  program->SetUniformf(name("litClamp").c_str(), this->LitClamp);
  if (this->Channels > 1)
  {
    // Mixed components (vtkPreIntegrationComponentsShadedFS.glsl).
    static const char* const names[3] = { "gradientTex1", "gradientTex2", "gradientTex3" };
    for (int k = 1; k < this->Channels && !this->NearestRule; ++k)
    {
      program->SetUniformi(names[k - 1], this->GetChannelGradientTexture(k)->GetTextureUnit());
    }
    program->SetUniform4f("componentGradientOpacityRow", this->ChannelRows);
    if (this->Shade)
    {
      program->SetUniform4fv("componentMaterial", this->Channels, this->ChannelMaterials);
    }
  }
  if (this->GradientOpacity)
  {
    const float n = GradientOpacityTableSize;
    const float scaleBias[2] = { (n - 1.0f) / n, 0.5f / n };
    program->SetUniformi(
      name("gradientOpacityTex").c_str(), this->GradientOpacityTexture->GetTextureUnit());
    program->SetUniform2f(name("gradientOpacityScaleBias").c_str(), scaleBias);
  }
  if (!this->Shade)
  {
    return;
  }
  program->SetUniform4f(name("material").c_str(), this->Material);
  const int n = this->NumberOfLights;
  if (this->LightModel > 0)
  {
    program->SetUniform3fv(name("lightDiffuse").c_str(), n, this->Diffuse.data());
    program->SetUniform3fv(name("lightSpecular").c_str(), n, this->Specular.data());
  }
  if (this->LightModel == 2)
  {
    program->SetUniform3f(name("lightAmbient").c_str(), this->Ambient);
    program->SetUniform3fv(name("lightDirection").c_str(), n, this->Direction.data());
    program->SetUniform3fv(name("lightPosition").c_str(), n, this->Position.data());
    program->SetUniform3fv(name("lightAttenuation").c_str(), n, this->Attenuation.data());
    program->SetUniform3fv(name("lightSpot").c_str(), n, this->Spot.data());
    program->SetUniform3fv(name("lightSpotAxis").c_str(), n, this->SpotAxis.data());
  }
}

//------------------------------------------------------------------------------
vtkIdType vtkPreIntegrationShading::GetTableMemorySize() const
{
  return this->GradientOpacityTexture && this->GradientOpacityTexture->GetHandle()
    ? 4 * GradientOpacityTableSize * static_cast<vtkIdType>(this->GradientOpacityRows.size())
    : 0;
}

//------------------------------------------------------------------------------
vtkIdType vtkPreIntegrationShading::GetGradientMemorySize() const
{
  vtkIdType bytes = this->Gradient.GetMemorySize();
  for (const auto& g : this->ChannelGradients)
  {
    bytes += g.GetMemorySize();
  }
  return bytes;
}

//------------------------------------------------------------------------------
int vtkPreIntegrationShading::GetGradientUploadCount() const
{
  int count = this->Gradient.GetUploadCount();
  for (const auto& g : this->ChannelGradients)
  {
    count += g.GetUploadCount();
  }
  return count;
}

//------------------------------------------------------------------------------
void vtkPreIntegrationShading::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Gradient.ReleaseGraphicsResources(window);
  for (auto& g : this->ChannelGradients)
  {
    g.ReleaseGraphicsResources(window);
  }
  if (this->GradientOpacityTexture)
  {
    this->GradientOpacityTexture->ReleaseGraphicsResources(window);
  }
  this->GradientOpacityRows.clear();
  this->ActiveGradient = nullptr; // (released textures are inactive)
  this->ActiveChannels = 0;
  this->ActiveGradientOpacity = false;
}

//------------------------------------------------------------------------------
void vtkPreIntegrationShading::Drop()
{
  this->Gradient.Drop();
  for (auto& g : this->ChannelGradients)
  {
    g.Drop();
  }
  this->GradientOpacityTexture = nullptr;
  this->GradientOpacityRows.clear();
  this->ActiveGradient = nullptr;
  this->ActiveChannels = 0;
  this->ActiveGradientOpacity = false;
}
