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
  const double range[2], std::string& error)
{
  if (this->Texture && this->Texture->GetHandle() && this->Property == prop &&
    this->PropertyMTime == prop->GetMTime() && this->Range[0] == range[0] &&
    this->Range[1] == range[1])
  {
    return true;
  }
  // Row 0: colour and scalar opacity at s_i = i / (N - 1) of the range, as VTK's ray
  // caster looks them up (uncorrected: VTK corrects the opacity for composite only).
  // Row 1: G(s_i), the integral of a(s) s over [0, s_i] (trapezoids in double), and a s.
  const int n = TextureSize;
  std::vector<double> opacity(n), rgb(3 * n);
  prop->GetScalarOpacity(0)->GetTable(range[0], range[1], n, opacity.data());
  if (prop->GetColorChannels(0) == 1)
  {
    std::vector<double> gray(n);
    prop->GetGrayTransferFunction(0)->GetTable(range[0], range[1], n, gray.data());
    for (int i = 0; i < n; ++i)
    {
      rgb[3 * i] = rgb[3 * i + 1] = rgb[3 * i + 2] = gray[i];
    }
  }
  else
  {
    prop->GetRGBTransferFunction(0)->GetTable(range[0], range[1], n, rgb.data());
  }
  std::vector<float> texels(8 * static_cast<size_t>(n), 0.0f);
  double integral = 0.0, previous = 0.0;
  for (int i = 0; i < n; ++i)
  {
    const double s = static_cast<double>(i) / (n - 1);
    const double as = opacity[i] * s;
    integral += i > 0 ? 0.5 * (previous + as) / (n - 1) : 0.0;
    previous = as;
    float* row0 = &texels[4 * static_cast<size_t>(i)];
    float* row1 = &texels[4 * static_cast<size_t>(n + i)];
    row0[0] = static_cast<float>(rgb[3 * i]);
    row0[1] = static_cast<float>(rgb[3 * i + 1]);
    row0[2] = static_cast<float>(rgb[3 * i + 2]);
    row0[3] = static_cast<float>(opacity[i]);
    row1[0] = static_cast<float>(integral);
    row1[1] = static_cast<float>(as);
  }
  if (!this->Texture)
  {
    this->Texture = vtkSmartPointer<vtkTextureObject>::New();
  }
  this->Texture->SetContext(window);
  this->Texture->SetWrapS(vtkTextureObject::ClampToEdge);
  this->Texture->SetWrapT(vtkTextureObject::ClampToEdge);
  this->Texture->SetMinificationFilter(vtkTextureObject::Linear);
  this->Texture->SetMagnificationFilter(vtkTextureObject::Linear);
  this->Texture->SetInternalFormat(GL_RGBA32F);
  this->Texture->SetFormat(GL_RGBA);
  this->Texture->SetDataType(GL_FLOAT);
  if (!this->Texture->Create2DFromRaw(n, 2, 4, VTK_FLOAT, texels.data()))
  {
    error = "could not upload the blend modes' transfer-function texture";
    this->Property = nullptr;
    return false;
  }
  this->Property = prop;
  this->PropertyMTime = prop->GetMTime();
  this->Range[0] = range[0];
  this->Range[1] = range[1];
  return true;
}

//------------------------------------------------------------------------------
void vtkPreIntegrationBlendModes::SetBlending(vtkOpenGLState* state, int mode)
{
  if (mode == IsoSurface)
  {
    return; // the composite mode's premultiplied "over", set by the caller
  }
  state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE, GL_ONE, GL_ONE);
  state->vtkglBlendEquation(mode == Maximum || mode == Minimum ? GL_MAX : GL_FUNC_ADD);
}

//------------------------------------------------------------------------------
bool vtkPreIntegrationBlendModes::Resolve(vtkOpenGLRenderWindow* window,
  vtkTextureObject* accumulation, int mode, std::string& error)
{
  vtkOpenGLState* state = window->GetState();
  state->vtkglBlendEquation(GL_FUNC_ADD);
  state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  std::unique_ptr<vtkOpenGLQuadHelper>& quad = this->Quads[mode];
  if (!quad)
  {
    std::string fs = vtkPreIntegrationBlendResolveFS;
    vtkShaderProgram::Substitute(
      fs, "//VTK::PreIntegration::Defines", "#define BLEND_MODE " + std::to_string(mode) + "\n");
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
  return this->Texture && this->Texture->GetHandle() ? 2 * TextureSize * 16 : 0;
}
