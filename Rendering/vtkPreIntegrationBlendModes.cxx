// vtkPreIntegrationBlendModes: the maximum, minimum, average and additive intensity
// modes' transfer-function texture, blend state and resolve pass. Knows nothing of
// slices, the slabs' geometry or the pre-integration table.
#include "vtkPreIntegrationBlendModes.h"

#include "vtkColorTransferFunction.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPreIntegrationAbandon.h"
#include "vtkPreIntegrationBlendResolveFS.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtkVolumeMapper.h"
#include "vtkVolumeProperty.h"
#include "vtkPreIntegrationGL.h"

#include <vector>

//------------------------------------------------------------------------------
vtkPreIntegrationBlendModes::vtkPreIntegrationBlendModes() = default;

//------------------------------------------------------------------------------
vtkPreIntegrationBlendModes::~vtkPreIntegrationBlendModes() = default;

//------------------------------------------------------------------------------
int vtkPreIntegrationBlendModes::FromVTK(int vtkBlendMode)
{
  switch (vtkBlendMode)
  {
    case vtkVolumeMapper::COMPOSITE_BLEND:
      return Composite;
    case vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND:
      return Maximum;
    case vtkVolumeMapper::MINIMUM_INTENSITY_BLEND:
      return Minimum;
    case vtkVolumeMapper::AVERAGE_INTENSITY_BLEND:
      return Average;
    case vtkVolumeMapper::ADDITIVE_BLEND:
      return Additive;
    case vtkVolumeMapper::ISOSURFACE_BLEND:
      return IsoSurface;
    default:
      return -1;
  }
}

//------------------------------------------------------------------------------
bool vtkPreIntegrationBlendModes::Update(vtkOpenGLRenderWindow* window, vtkVolumeProperty* prop,
  const int* slots, const double* const* ranges, int count, std::string& error)
{
  bool same = this->Texture && this->Texture->GetHandle() && this->Property == prop &&
    this->PropertyMTime == prop->GetMTime() && this->Count == count;
  for (int k = 0; same && k < count; ++k)
  {
    same = this->Slots[k] == slots[k] && this->Ranges[k][0] == ranges[k][0] &&
      this->Ranges[k][1] == ranges[k][1];
  }
  if (same)
  {
    return true;
  }
  // Per channel k, row 2k: colour and scalar opacity at s_i = i / (N - 1) of the range, as
  // VTK's ray caster looks them up (uncorrected: VTK corrects the opacity for composite
  // only). Row 2k + 1: G(s_i), the integral of a(s) s over [0, s_i] (trapezoids in
  // double), a s, the integral of a over [0, s_i] and a.
  const int n = TextureSize;
  std::vector<float> texels(8 * static_cast<size_t>(n) * count, 0.0f);
  std::vector<double> opacity(n), rgb(3 * n);
  for (int k = 0; k < count; ++k)
  {
    const int slot = slots[k];
    const double* range = ranges[k];
    prop->GetScalarOpacity(slot)->GetTable(range[0], range[1], n, opacity.data());
    if (prop->GetColorChannels(slot) == 1)
    {
      std::vector<double> gray(n);
      prop->GetGrayTransferFunction(slot)->GetTable(range[0], range[1], n, gray.data());
      for (int i = 0; i < n; ++i)
      {
        rgb[3 * i] = rgb[3 * i + 1] = rgb[3 * i + 2] = gray[i];
      }
    }
    else
    {
      prop->GetRGBTransferFunction(slot)->GetTable(range[0], range[1], n, rgb.data());
    }
    double integral = 0.0, previous = 0.0, area = 0.0;
    for (int i = 0; i < n; ++i)
    {
      const double s = static_cast<double>(i) / (n - 1);
      const double as = opacity[i] * s;
      integral += i > 0 ? 0.5 * (previous + as) / (n - 1) : 0.0;
      area += i > 0 ? 0.5 * (opacity[i - 1] + opacity[i]) / (n - 1) : 0.0;
      previous = as;
      float* row0 = &texels[4 * static_cast<size_t>((2 * k) * n + i)];
      float* row1 = &texels[4 * static_cast<size_t>((2 * k + 1) * n + i)];
      row0[0] = static_cast<float>(rgb[3 * i]);
      row0[1] = static_cast<float>(rgb[3 * i + 1]);
      row0[2] = static_cast<float>(rgb[3 * i + 2]);
      row0[3] = static_cast<float>(opacity[i]);
      row1[0] = static_cast<float>(integral);
      row1[1] = static_cast<float>(as);
      row1[2] = static_cast<float>(area); // the integral of a over [0, s_i]
      row1[3] = static_cast<float>(opacity[i]);
    }
  }
  if (!this->Texture)
  {
    this->Texture = vtkSmartPointer<vtkTextureObject>::New();
  }
  this->Texture->SetContext(window);
  this->Texture->SetWrapS(vtkTextureObject::ClampToEdge);
  this->Texture->SetWrapT(vtkTextureObject::ClampToEdge);
  // Linear along s; rows are read at their centres (no mixing of two channels' rows).
  this->Texture->SetMinificationFilter(vtkTextureObject::Linear);
  this->Texture->SetMagnificationFilter(vtkTextureObject::Linear);
  this->Texture->SetInternalFormat(GL_RGBA32F);
  this->Texture->SetFormat(GL_RGBA);
  this->Texture->SetDataType(GL_FLOAT);
  if (!this->Texture->Create2DFromRaw(n, 2 * count, 4, VTK_FLOAT, texels.data()))
  {
    error = "could not upload the blend modes' transfer-function texture";
    this->Property = nullptr;
    return false;
  }
  this->Property = prop;
  this->PropertyMTime = prop->GetMTime();
  this->Count = count;
  for (int k = 0; k < count; ++k)
  {
    this->Slots[k] = slots[k];
    this->Ranges[k][0] = ranges[k][0];
    this->Ranges[k][1] = ranges[k][1];
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkPreIntegrationBlendModes::CanBlendChannels(int mode, int count,
  const double averageRange[2], const double* const* ranges, std::string& error)
{
  for (int k = 0; mode == Average && count > 2 && k < count; ++k)
  {
    if (ranges[k][0] < averageRange[0] || ranges[k][1] > averageRange[1])
    {
      error = "the average intensity of 3 or 4 visible components is blended with one "
              "sample count for all of them: AverageIPScalarRange must contain every "
              "visible component's range (it does for 2 components, and with the default "
              "range)";
      return false;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkPreIntegrationBlendModes::ChannelCoordinates(
  const double dataRange[2], double blendRange[2], float& scale, float& bias)
{
  const bool flat = !(dataRange[1] > dataRange[0]);
  blendRange[0] = flat ? dataRange[0] - 0.5 : dataRange[0];
  blendRange[1] = flat ? dataRange[1] + 0.5 : dataRange[1];
  const double width = blendRange[1] - blendRange[0];
  scale = static_cast<float>((dataRange[1] - dataRange[0]) / width);
  bias = static_cast<float>((dataRange[0] - blendRange[0]) / width);
}

//------------------------------------------------------------------------------
bool vtkPreIntegrationBlendModes::UpdateChannels(vtkOpenGLRenderWindow* window,
  vtkVolumeProperty* prop, int mode, int count, const int* components, const double* weights,
  const double* const* dataRanges, const double averageRange[2], double distance,
  std::string& error)
{
  Channels& c = this->ChannelState;
  c.Count = count;
  double blendRanges[4][2];
  const double* ranges[4];
  for (int k = 0; k < count; ++k)
  {
    ChannelCoordinates(dataRanges[k], blendRanges[k], c.Scale[k], c.Bias[k]);
    ranges[k] = blendRanges[k];
    const double width = blendRanges[k][1] - blendRanges[k][0];
    c.AverageLow[k] = static_cast<float>((averageRange[0] - blendRanges[k][0]) / width);
    c.AverageHigh[k] = static_cast<float>((averageRange[1] - blendRanges[k][0]) / width);
    c.Weights[k] = static_cast<float>(weights[k]);
    // VTK's additive mode scales each component's opacity by d / its unit distance.
    const double unit = prop->GetScalarOpacityUnitDistance(components[k]);
    c.Factor[k] = static_cast<float>(
      mode == Additive ? weights[k] * (unit > 0.0 ? distance / unit : distance) : weights[k]);
  }
  return this->Update(window, prop, components, ranges, count, error);
}

//------------------------------------------------------------------------------
bool vtkPreIntegrationBlendModes::UpdateDependent(vtkOpenGLRenderWindow* window,
  vtkVolumeProperty* prop, int mode, int components, const double alphaRange[2],
  const double redRange[2], const double averageRange[2], double distance, std::string& error)
{
  // Row pair 0: slot 0's functions over the last component's range, looked up at the
  // clamped raw alpha (RGBA) or component 1's normalized value (LA); the red channel's
  // (LA: component 0's) intensity over component 0's range (VTK 9.1). LA: row pair 1,
  // slot 0's colour over component 0's range.
  Channels& c = this->ChannelState;
  c = Channels();
  c.Count = components == 2 ? 2 : 1;
  c.Weights[0] = 1.0f;
  double alpha[2], red[2];
  float unusedScale, unusedBias;
  ChannelCoordinates(alphaRange, alpha, unusedScale, unusedBias);
  ChannelCoordinates(redRange, red, unusedScale, unusedBias);
  c.AverageLow[0] = static_cast<float>((averageRange[0] - red[0]) / (red[1] - red[0]));
  c.AverageHigh[0] = static_cast<float>((averageRange[1] - red[0]) / (red[1] - red[0]));
  c.IsoScale = 1.0 / (red[1] - red[0]);
  c.IsoBias = -red[0] / (red[1] - red[0]);
  const double unit = prop->GetScalarOpacityUnitDistance(components - 1);
  c.Factor[0] =
    static_cast<float>(mode == Additive ? (unit > 0.0 ? distance / unit : distance) : 1.0);
  const int slots[2] = { 0, 0 };
  const double* ranges[2] = { alpha, red };
  return this->Update(window, prop, slots, ranges, c.Count, error);
}

//------------------------------------------------------------------------------
void vtkPreIntegrationBlendModes::SetBlending(vtkOpenGLState* state, int mode, bool dependent)
{
  if (mode == IsoSurface || mode == Composite)
  {
    return; // the composite mode's premultiplied "over", set by the caller
  }
  if (dependent && (mode == Maximum || mode == Minimum))
  {
    state->vtkglDisable(GL_BLEND); // the depth test selects (SelectsByDepth)
    return;
  }
  state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE, GL_ONE, GL_ONE);
  state->vtkglBlendEquation(mode == Maximum || mode == Minimum ? GL_MAX : GL_FUNC_ADD);
}

//------------------------------------------------------------------------------
bool vtkPreIntegrationBlendModes::Resolve(vtkOpenGLRenderWindow* window,
  vtkTextureObject* accumulation, int mode, std::string& error)
{
  return this->Resolve(window, accumulation, mode, 1, nullptr, error);
}

//------------------------------------------------------------------------------
bool vtkPreIntegrationBlendModes::Resolve(vtkOpenGLRenderWindow* window,
  vtkTextureObject* accumulation, int mode, const float weights[4], std::string& error)
{
  return this->Resolve(window, accumulation, mode, this->Count, weights, error);
}

//------------------------------------------------------------------------------
bool vtkPreIntegrationBlendModes::ResolveDependent(vtkOpenGLRenderWindow* window,
  vtkTextureObject* accumulation, int mode, int components, std::string& error)
{
  return this->Resolve(window, accumulation, mode, -components, nullptr, error);
}

//------------------------------------------------------------------------------
bool vtkPreIntegrationBlendModes::Resolve(vtkOpenGLRenderWindow* window,
  vtkTextureObject* accumulation, int mode, int count, const float* weights, std::string& error)
{
  vtkOpenGLState* state = window->GetState();
  state->vtkglBlendEquation(GL_FUNC_ADD);
  state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  // (count -4: dependent RGBA, -2: LA)
  std::unique_ptr<vtkOpenGLQuadHelper>& quad = this->Quads[16 * mode + count + 4];
  if (!quad)
  {
    std::string fs = vtkPreIntegrationBlendResolveFS;
    std::string defines = "#define BLEND_MODE " + std::to_string(mode) + "\n";
    if (count > 1)
    {
      defines += "#define COMPONENTS " + std::to_string(count) + "\n";
    }
    if (count < 0)
    {
      defines += "#define DEPENDENT " + std::to_string(-count) + "\n";
    }
    vtkShaderProgram::Substitute(fs, "//VTK::PreIntegration::Defines", defines);
    quad.reset(new vtkOpenGLQuadHelper(window, nullptr, fs.c_str(), ""));
  }
  if (!quad->Program)
  {
    error = "could not compile the blend modes' resolve shader";
    return false;
  }
  window->GetShaderCache()->ReadyShaderProgram(quad->Program);
  accumulation->Activate();
  this->Texture->Activate();
  quad->Program->SetUniformi("accumulation", accumulation->GetTextureUnit());
  quad->Program->SetUniformi("blendTex", this->Texture->GetTextureUnit());
  quad->Program->SetUniformf("blendTexSize", static_cast<float>(TextureSize));
  if (count > 1)
  {
    quad->Program->SetUniform4f("componentWeight", weights);
  }
  quad->Render();
  this->Texture->Deactivate();
  accumulation->Deactivate();
  return true;
}

//------------------------------------------------------------------------------
void vtkPreIntegrationBlendModes::ReleaseGraphicsResources(vtkWindow* window)
{
  for (auto& q : this->Quads)
  {
    q.second->ReleaseGraphicsResources(window);
  }
  this->Quads.clear();
  if (this->Texture)
  {
    this->Texture->ReleaseGraphicsResources(window);
    this->Texture = nullptr;
  }
  this->Property = nullptr;
}

//------------------------------------------------------------------------------
void vtkPreIntegrationBlendModes::Drop()
{
  for (auto& q : this->Quads)
  {
    q.second.release(); // NOLINT(bugprone-unused-return-value): a deliberate leak
  }
  this->Quads.clear();
  vtkPreIntegrationAbandon(this->Texture);
  this->Texture = nullptr;
  this->Property = nullptr;
}

//------------------------------------------------------------------------------
vtkIdType vtkPreIntegrationBlendModes::GetMemorySize() const
{
  return this->Texture && this->Texture->GetHandle() ? 2 * this->Count * TextureSize * 16 : 0;
}
