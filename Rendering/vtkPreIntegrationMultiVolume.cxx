// vtkPreIntegrationMultiVolume: a vtkMultiVolume's ports for vtkPreIntegratedVolumeMapper
// (validation, one texture and one table per port, or one texture for up to four ports on
// one grid (vtkPreIntegrationMultiVolumeChannels), the matrices from the union box to
// each port's texture, the shader piece's text and uniforms). Knows nothing of the passes.
#include "vtkPreIntegrationMultiVolume.h"

#include "vtkAbstractMapper.h"
#include "vtkAlgorithm.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkMultiVolume.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPreIntegratedVolumeMapper.h"
#include "vtkPreIntegrationFrame.h"
#include "vtkPreIntegrationMultiVolumeChannels.h"
#include "vtkPreIntegrationMultiVolumeFS.h"
#include "vtkPreIntegrationShading.h"
#include "vtkPreIntegrationShadingFS.h"
#include "vtkPreIntegrationTable.h"
#include "vtkPreIntegrationTableTextures.h"
#include "vtkPreIntegrationVolumeTexture.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtkTimeStamp.h"
#include "vtkVolume.h"
#include "vtkVersionMacros.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <regex>
#include <sstream>

namespace
{
// The property a vtkVolume holds, without vtkVolume::GetProperty's side effect of making a
// default one (a volume without property is an error here).
struct VolumePropertyAccess : public vtkVolume
{
  static vtkVolumeProperty* Peek(vtkVolume* volume)
  {
    vtkVolumeProperty* vtkVolume::*member = &VolumePropertyAccess::Property;
    return volume->*member;
  }
};

// Index -> world of a port: the volume's matrix times the image's index -> physical.
void IndexToWorld(const vtkPreIntegrationMultiVolume::Port& p, vtkMatrix4x4* out)
{
  vtkMatrix4x4::Multiply4x4(p.Volume->GetMatrix(), p.Image->GetIndexToPhysicalMatrix(), out);
}

// The port's box in index space (as the single volume's, SetupBox) and the texture offset.
void IndexBox(const vtkPreIntegrationMultiVolume::Port& p, double lo[3], double hi[3],
  double offset[3])
{
  for (int k = 0; k < 3; ++k)
  {
    const int e0 = p.Extent[2 * k], e1 = p.Extent[2 * k + 1];
    const bool thick = e1 > e0;
    lo[k] = thick ? e0 : e0 - 0.5;
    hi[k] = thick ? e1 : e0 + 0.5;
    offset[k] = (thick && p.Cells) ? 0.0 : 0.5;
  }
}
}

struct vtkPreIntegrationMultiVolume::State
{
  vtkPreIntegrationVolumeTexture Volume;
  vtkNew<vtkPreIntegrationTable> Table;
  vtkNew<vtkImageData> RangeProxy; // two points [lo, hi] in the texture's type
  vtkPreIntegrationTableTextures Tables;
  vtkPreIntegrationShading Shading; // in the port's own frame
  const vtkPreIntegrationTableTextures::Entry* Entry = nullptr;
  vtkDataArray* UploadedArray = nullptr;
  double Range[2] = { 0.0, 1.0 }; // the values' range (its texture's, or its channel's)
  int UploadedSize[3] = { 0, 0, 0 };
  bool UploadedPromoted = false;
  vtkTimeStamp UploadTime;
  State() { this->Table->SetInputData(this->RangeProxy); }
  void Release(vtkWindow* win)
  {
    this->Volume.ReleaseGraphicsResources(win);
    this->Tables.ReleaseGraphicsResources(win);
    this->Shading.ReleaseGraphicsResources(win);
    this->Entry = nullptr;
    this->UploadedArray = nullptr;
  }
  void Drop()
  {
    this->Volume.Drop();
    this->Tables.Drop();
    this->Shading.Drop();
    this->Entry = nullptr;
    this->UploadedArray = nullptr;
  }
  // The table filter's range input: the texture's type and range (as the single volume's).
  void UpdateRange()
  {
    vtkPreIntegrationTableTextures::UpdateRangeProxy(
      this->RangeProxy, this->Volume.GetScalarRange(), this->Volume.GetScalarType());
  }
};

//------------------------------------------------------------------------------
vtkPreIntegrationMultiVolume::vtkPreIntegrationMultiVolume()
  : Channels(new vtkPreIntegrationMultiVolumeChannels)
{
}

//------------------------------------------------------------------------------
vtkPreIntegrationMultiVolume::~vtkPreIntegrationMultiVolume() = default;

//------------------------------------------------------------------------------
bool vtkPreIntegrationMultiVolume::Validate(vtkPreIntegratedVolumeMapper* self,
  vtkOpenGLRenderWindow* win, vtkMultiVolume* mv, const std::vector<int>& ports,
  const Selection& sel, std::string& error)
{
  this->Ports.clear();
  std::vector<int> sorted(ports);
  std::sort(sorted.begin(), sorted.end());
  sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
  // The state of ports no longer there is freed now (memory bounded as ports change).
  for (auto it = this->States.begin(); it != this->States.end();)
  {
    if (std::find(sorted.begin(), sorted.end(), it->first) == sorted.end())
    {
      it->second->Release(win);
      it = this->States.erase(it);
    }
    else
    {
      ++it;
    }
  }
  for (const int port : sorted)
  {
    std::ostringstream where;
    where << "port " << port << " of the vtkMultiVolume: ";
    Port p;
    p.Index = port;
    if (port >= self->GetNumberOfInputPorts() || self->GetNumberOfInputConnections(port) < 1)
    {
      error = where.str() + "no input connection";
      return false;
    }
    if (vtkAlgorithm* producer = self->GetInputAlgorithm(port, 0))
    {
      producer->Update();
    }
    p.Image = vtkImageData::SafeDownCast(self->GetInputDataObject(port, 0));
    if (!p.Image)
    {
      error = where.str() + "the input is not a vtkImageData";
      return false;
    }
    int cellFlag = 0;
    p.Scalars = vtkAbstractMapper::GetScalars(
      p.Image, sel.ScalarMode, sel.ArrayAccessMode, sel.ArrayId, sel.ArrayName, cellFlag);
    if (!p.Scalars || (cellFlag != 0 && cellFlag != 1))
    {
      error = where.str() + "the input has no scalars to render (point or cell data)";
      return false;
    }
    if (p.Scalars->GetNumberOfComponents() != 1)
    {
      error = where.str() + "the scalars have " +
        std::to_string(p.Scalars->GetNumberOfComponents()) +
        " components; a port of a vtkMultiVolume renders one (as in VTK 9.1)";
      return false;
    }
    p.Cells = cellFlag == 1;
    p.Image->GetExtent(p.Extent);
    vtkIdType count = 1;
    for (int k = 0; k < 3; ++k)
    {
      const int n = p.Extent[2 * k + 1] - p.Extent[2 * k] + 1;
      if (n < 1)
      {
        error = where.str() + "the input is empty";
        return false;
      }
      p.TextureSize[k] = p.Cells ? std::max(n - 1, 1) : n;
      count *= p.TextureSize[k];
    }
    if (p.Scalars->GetNumberOfTuples() != count)
    {
      error = where.str() + "the scalars do not match the image extent";
      return false;
    }
    p.Volume = mv->GetVolume(port);
    if (!p.Volume)
    {
      error = where.str() + "no vtkVolume is set on it (SetVolume(volume, port))";
      return false;
    }
    p.Property = VolumePropertyAccess::Peek(p.Volume);
    if (!p.Property)
    {
      error = where.str() + "its vtkVolume has no property (SetProperty)";
      return false;
    }
    vtkPiecewiseFunction* opacity = p.Property->GetScalarOpacity(0);
    if (!opacity || opacity->GetSize() == 0)
    {
      error = where.str() + "the volume property has no scalar opacity points";
      return false;
    }
    this->Ports.push_back(p);
    if (!this->States[port])
    {
      this->States[port].reset(new State);
    }
  }
  if (this->Ports.empty())
  {
    error = "the vtkMultiVolume's mapper has no input port connected";
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkPreIntegrationMultiVolume::Update(vtkOpenGLRenderWindow* win, bool promote,
  vtkPreIntegrationTable* proto, double distance, int& uploads, int& tableUploads,
  std::string& error)
{
  const int maxAxis = vtkTextureObject::GetMaximumTextureSize3D(win);
  for (const Port& p : this->Ports)
  {
    if (maxAxis > 0 && *std::max_element(p.TextureSize, p.TextureSize + 3) > maxAxis)
    {
      error = "the volume of port " + std::to_string(p.Index) +
        " exceeds the 3D texture size limit (" + std::to_string(maxAxis) +
        "); a vtkMultiVolume's volumes are not drawn in bricks yet";
      return false;
    }
  }
  // Same-grid ports packed as the channels of shared textures (one fetch for them all).
  if (!this->Channels->Update(win, this->Ports, uploads, error))
  {
    return false;
  }
  for (size_t i = 0; i < this->Ports.size(); ++i)
  {
    Port& p = this->Ports[i];
    State& s = *this->States[p.Index];
    const bool resident = s.Volume.GetTexture() && s.Volume.GetTexture()->GetHandle();
    vtkPreIntegrationVolumeTexture* packed = this->Channels->GetTexture(static_cast<int>(i));
    if (packed)
    {
      if (resident)
      {
        s.Volume.ReleaseGraphicsResources(win); // (its channel of the group's is read)
      }
      s.UploadedArray = nullptr;
      const double* r = packed->GetComponentRange(p.Channel);
      if (s.Range[0] != r[0] || s.Range[1] != r[1] ||
        s.RangeProxy->GetScalarType() != p.Scalars->GetDataType())
      {
        std::copy(r, r + 2, s.Range);
        vtkPreIntegrationTableTextures::UpdateRangeProxy(
          s.RangeProxy, s.Range, p.Scalars->GetDataType());
      }
    }
    else if (!resident || s.UploadedArray != p.Scalars ||
      p.Scalars->GetMTime() > s.UploadTime.GetMTime() ||
      !std::equal(p.TextureSize, p.TextureSize + 3, s.UploadedSize) ||
      s.UploadedPromoted != promote)
    {
      s.Release(win); // nothing of the last upload is kept
      bool converted = false;
      if (!s.Volume.Upload(win, p.Scalars, p.TextureSize, promote, error, converted))
      {
        error = "port " + std::to_string(p.Index) + ": " + error;
        return false;
      }
      s.UploadedArray = p.Scalars;
      std::copy(p.TextureSize, p.TextureSize + 3, s.UploadedSize);
      s.UploadedPromoted = promote;
      s.UploadTime.Modified();
      s.UpdateRange();
      std::copy(s.Volume.GetScalarRange(), s.Volume.GetScalarRange() + 2, s.Range);
      ++uploads;
    }
    // The table: this port's property, the mapper's table settings.
    vtkPreIntegrationTable* table = s.Table;
    if (table->GetVolumeProperty() != p.Property)
    {
      table->SetVolumeProperty(p.Property);
    }
    table->SetMethod(proto->GetMethod());
    table->SetTableSize(proto->GetTableSize());
    table->SetUseInputScalarRange(proto->GetUseInputScalarRange());
    table->SetScalarRange(proto->GetScalarRange());
    // (a gradient opacity scales the extinction: the single volume's floor, Render)
    table->SetTransparencyFloor(
      vtkPreIntegrationShading::HasEffectiveGradientOpacity(p.Property) ? 1e-7 : 1e-30);
    bool uploaded = false;
    s.Entry = s.Tables.Get(win, table, 0, distance, uploaded, error);
    if (!s.Entry)
    {
      error = "port " + std::to_string(p.Index) + ": " + error;
      return false;
    }
    tableUploads += uploaded ? 1 : 0;
    // Table coordinate of a texel value v: ((v * scale - lo) / (hi - lo)) (N-1)/N + 0.5/N.
    const double n = s.Entry->Size;
    const double width = s.Entry->Range[1] - s.Entry->Range[0];
    // (A packed channel c holds (v - lo) / (hi - lo) of its range [lo, hi]: v = lo + c (hi - lo).)
    const double scale = packed ? s.Range[1] - s.Range[0] : s.Volume.GetValueScale();
    const double offset = packed ? s.Range[0] : 0.0;
    p.ScaleBias[0] = static_cast<float>(scale * (n - 1) / (n * width));
    p.ScaleBias[1] =
      static_cast<float>((offset - s.Entry->Range[0]) * (n - 1) / (n * width) + 0.5 / n);
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkPreIntegrationMultiVolume::GetWorldBounds(double bounds[6]) const
{
  vtkMath::UninitializeBounds(bounds);
  bool first = true;
  for (const Port& p : this->Ports)
  {
    vtkNew<vtkMatrix4x4> indexToWorld;
    IndexToWorld(p, indexToWorld);
    double lo[3], hi[3], offset[3];
    IndexBox(p, lo, hi, offset);
    for (int c = 0; c < 8; ++c)
    {
      const double q[4] = { (c & 1) ? hi[0] : lo[0], (c & 2) ? hi[1] : lo[1],
        (c & 4) ? hi[2] : lo[2], 1.0 };
      double w[4];
      indexToWorld->MultiplyPoint(q, w);
      for (int k = 0; k < 3; ++k)
      {
        const double x = w[k] / w[3];
        bounds[2 * k] = first ? x : std::min(bounds[2 * k], x);
        bounds[2 * k + 1] = first ? x : std::max(bounds[2 * k + 1], x);
      }
      first = false;
    }
  }
}

//------------------------------------------------------------------------------
double vtkPreIntegrationMultiVolume::GetSmallestVoxel() const
{
  double d = 0.0;
  for (const Port& p : this->Ports)
  {
    vtkNew<vtkMatrix4x4> indexToWorld;
    IndexToWorld(p, indexToWorld);
    for (int k = 0; k < 3; ++k)
    {
      if (p.Extent[2 * k + 1] > p.Extent[2 * k])
      {
        const double col[3] = { indexToWorld->GetElement(0, k), indexToWorld->GetElement(1, k),
          indexToWorld->GetElement(2, k) };
        const double len = vtkMath::Norm(col);
        d = len > 0.0 && (d == 0.0 || len < d) ? len : d;
      }
    }
  }
  return d;
}

//------------------------------------------------------------------------------
void vtkPreIntegrationMultiVolume::SetMatrices(vtkMatrix4x4* unionTexToWorld)
{
  this->UnionTexToWorld->DeepCopy(unionTexToWorld);
  for (Port& p : this->Ports)
  {
    vtkNew<vtkMatrix4x4> indexToWorld, worldToIndex, indexToTex, unionToIndex, unionToTex;
    IndexToWorld(p, indexToWorld);
    vtkMatrix4x4::Invert(indexToWorld, worldToIndex);
    double lo[3], hi[3], offset[3];
    IndexBox(p, lo, hi, offset);
    for (int k = 0; k < 3; ++k)
    {
      const double n = p.TextureSize[k];
      const double e0 = p.Extent[2 * k];
      indexToTex->SetElement(k, k, 1.0 / n);
      indexToTex->SetElement(k, 3, (offset[k] - e0) / n);
      p.BoxLo[k] = static_cast<float>((lo[k] - e0 + offset[k]) / n);
      p.BoxHi[k] = static_cast<float>((hi[k] - e0 + offset[k]) / n);
    }
    vtkMatrix4x4::Multiply4x4(worldToIndex, unionTexToWorld, unionToIndex);
    vtkMatrix4x4::Multiply4x4(indexToTex, unionToIndex, unionToTex);
    vtkPreIntegrationToColumnMajor(unionToTex, p.ToTexture);
  }
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkPreIntegrationMultiVolume::VolumeTexture(int i) const
{
  const vtkPreIntegrationVolumeTexture* packed = this->Channels->GetTexture(i);
  return packed ? packed->GetTexture()
                : this->States.at(this->Ports[i].Index)->Volume.GetTexture();
}

//------------------------------------------------------------------------------
void vtkPreIntegrationMultiVolume::Activate()
{
  for (size_t i = 0; i < this->Ports.size(); ++i)
  {
    const Port& p = this->Ports[i];
    State& s = *this->States[p.Index];
    if (p.Source < 0 || p.Source == static_cast<int>(i)) // (a group's texture once)
    {
      vtkTextureObject* tex = this->VolumeTexture(static_cast<int>(i));
      const int filter = p.Property->GetInterpolationType() == VTK_NEAREST_INTERPOLATION
        ? vtkTextureObject::Nearest
        : vtkTextureObject::Linear;
      tex->SetMinificationFilter(filter);
      tex->SetMagnificationFilter(filter);
      tex->Activate();
    }
    s.Entry->Texture->Activate();
    if (p.Shade || p.GradientOpacity)
    {
      s.Shading.Activate();
    }
  }
}

//------------------------------------------------------------------------------
void vtkPreIntegrationMultiVolume::Deactivate()
{
  for (size_t i = 0; i < this->Ports.size(); ++i)
  {
    const Port& p = this->Ports[i];
    State& s = *this->States[p.Index];
    s.Shading.Deactivate();
    s.Entry->Texture->Deactivate();
    if (p.Source < 0 || p.Source == static_cast<int>(i))
    {
      this->VolumeTexture(static_cast<int>(i))->Deactivate();
    }
  }
}

//------------------------------------------------------------------------------
void vtkPreIntegrationMultiVolume::SetUniforms(vtkShaderProgram* program) const
{
  const int n = static_cast<int>(this->Ports.size());
  std::vector<float> toTex(16 * n), lo(3 * n), hi(3 * n), sb(2 * n);
  for (int i = 0; i < n; ++i)
  {
    const Port& p = this->Ports[i];
    const State& s = *this->States.at(p.Index);
    const std::string k = std::to_string(i);
    program->SetUniformi(("mvVolumeTex" + k).c_str(), this->VolumeTexture(i)->GetTextureUnit());
    program->SetUniformi(("mvTableTex" + k).c_str(), s.Entry->Texture->GetTextureUnit());
    std::copy(p.ToTexture, p.ToTexture + 16, toTex.begin() + 16 * i);
    std::copy(p.BoxLo, p.BoxLo + 3, lo.begin() + 3 * i);
    std::copy(p.BoxHi, p.BoxHi + 3, hi.begin() + 3 * i);
    std::copy(p.ScaleBias, p.ScaleBias + 2, sb.begin() + 2 * i);
    if (p.Shade || p.GradientOpacity)
    {
      s.Shading.SetUniforms(program, "_" + k);
    }
  }
  program->SetUniformMatrix4x4v("mvToTexture", n, toTex.data());
  program->SetUniform3fv("mvBoxLo", n, lo.data());
  program->SetUniform3fv("mvBoxHi", n, hi.data());
  program->SetUniform2fv("mvScaleBias", n, sb.data());
}

//------------------------------------------------------------------------------
bool vtkPreIntegrationMultiVolume::PrepareShading(vtkObject* owner, vtkOpenGLRenderWindow* win,
  vtkRenderer* ren, const vtkPreIntegrationFrame& frame, std::string& error)
{
  // world -> eye from the union frame (its index space is the union box's texture space).
  vtkNew<vtkMatrix4x4> texToWorldInv, worldToEye;
  vtkMatrix4x4::Invert(this->UnionTexToWorld, texToWorldInv);
  vtkMatrix4x4::Multiply4x4(frame.IndexToEye, texToWorldInv, worldToEye);
  for (Port& p : this->Ports)
  {
    State& s = *this->States[p.Index];
    // The port's own frame: its index space and texture coordinates.
    vtkPreIntegrationFrame own = frame;
    vtkNew<vtkMatrix4x4> indexToWorld, indexToEye, eyeToIndex, indexToTex, eyeToTex;
    IndexToWorld(p, indexToWorld);
    vtkMatrix4x4::Multiply4x4(worldToEye, indexToWorld, indexToEye);
    own.IndexToEye->DeepCopy(indexToEye);
    double lo[3], hi[3], offset[3];
    IndexBox(p, lo, hi, offset);
    for (int k = 0; k < 3; ++k)
    {
      indexToTex->SetElement(k, k, 1.0 / p.TextureSize[k]);
      indexToTex->SetElement(k, 3, (offset[k] - p.Extent[2 * k]) / p.TextureSize[k]);
      own.BoxLo[k] = p.BoxLo[k];
      own.BoxHi[k] = p.BoxHi[k];
    }
    vtkMatrix4x4::Invert(indexToEye, eyeToIndex);
    vtkMatrix4x4::Multiply4x4(indexToTex, eyeToIndex, eyeToTex);
    vtkPreIntegrationToColumnMajor(eyeToTex, own.EyeToTexture);
    vtkPreIntegrationInputInfo info;
    info.Image = p.Image;
    info.Scalars = p.Scalars;
    info.Cells = p.Cells;
    std::copy(p.Extent, p.Extent + 6, info.Extent);
    std::copy(p.TextureSize, p.TextureSize + 3, info.TextureSize);
    info.Property = p.Property;
    info.BlendMode = 0; // composite
    if (!s.Shading.Prepare(owner, win, ren, info, own, s.Range, error))
    {
      error = "port " + std::to_string(p.Index) + ": " + error;
      return false;
    }
    p.Shade = s.Shading.GetShade();
    p.GradientOpacity = s.Shading.GetGradientOpacity();
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkPreIntegrationMultiVolume::Configure(vtkPreIntegrationSlabShaders::Variant& v) const
{
  v.Volumes = static_cast<int>(this->Ports.size());
  v.VolumeShade = v.VolumeGradientOpacity = 0;
  for (int i = 0; i < v.Volumes; ++i)
  {
    const Port& p = this->Ports[i];
    if (p.Shade || p.GradientOpacity)
    {
      // The lights are the renderer's: the same for every port lit.
      vtkPreIntegrationSlabShaders::Variant lit;
      this->States.at(p.Index)->Shading.Configure(lit);
      v.LightModel = lit.LightModel;
      v.NumberOfLights = lit.NumberOfLights;
      v.TwoSided = lit.TwoSided;
    }
    v.VolumeShade |= p.Shade ? 1 << i : 0;
    v.VolumeGradientOpacity |= p.GradientOpacity ? 1 << i : 0;
  }
  // Packed ports (empty when none): each port's source port and channel.
  v.VolumeSource.clear();
  v.VolumeChannel.clear();
  const bool packed = std::any_of(
    this->Ports.begin(), this->Ports.end(), [](const Port& p) { return p.Source >= 0; });
  for (int i = 0; packed && i < v.Volumes; ++i)
  {
    const Port& p = this->Ports[i];
    v.VolumeSource.push_back(p.Source >= 0 ? p.Source : i);
    v.VolumeChannel.push_back(p.Channel);
  }
}

//------------------------------------------------------------------------------
int vtkPreIntegrationMultiVolume::TextureUnits() const
{
  int units = 0;
  for (const Port& p : this->Ports)
  {
    units += 2 + (p.Shade || p.GradientOpacity ? 1 : 0) + (p.GradientOpacity ? 1 : 0);
  }
  return units;
}

namespace
{
// The text between begin and end tags of the piece (tags removed from s).
std::string TakePart(std::string& s, const std::string& tag)
{
  const std::string begin = "//VTK::PreIntegration::MultiVolume::" + tag + "::Begin";
  const std::string end = "//VTK::PreIntegration::MultiVolume::" + tag + "::End";
  const size_t b = s.find(begin);
  const size_t e = s.find(end);
  std::string part = s.substr(b + begin.size(), e - b - begin.size());
  s = s.substr(0, b) + s.substr(e + end.size());
  return part;
}

std::string ForPort(std::string part, int i, int source, int channel)
{
  // @I@ the port, @T@ the port whose texture it reads, @C@ its channel there.
  const std::pair<const char*, std::string> tags[3] = { { "@I@", std::to_string(i) },
    { "@T@", std::to_string(source) }, { "@C@", std::string(1, "rgba"[channel & 3]) } };
  for (const auto& tag : tags)
  {
    for (size_t at = part.find(tag.first); at != std::string::npos; at = part.find(tag.first, at))
    {
      part.replace(at, 3, tag.second);
    }
  }
  return part;
}

// Port i's copy of the shading piece: its names suffixed _i, its box the port's, its
// SHADE and GRADIENT_OPACITY sections on or off for this port.
std::string ShadingForPort(int i, bool shade, bool gradientOpacity)
{
  std::string s = vtkPreIntegrationShadingFS;
  const std::string k = std::to_string(i);
  s = std::regex_replace(s, std::regex("#ifdef SHADE\\b"), shade ? "#if 1" : "#if 0");
  s = std::regex_replace(
    s, std::regex("#ifdef GRADIENT_OPACITY\\b"), gradientOpacity ? "#if 1" : "#if 0");
  s = std::regex_replace(s, std::regex("\\bboxLo\\b"), "mvBoxLo[" + k + "]");
  s = std::regex_replace(s, std::regex("\\bboxHi\\b"), "mvBoxHi[" + k + "]");
  static const char* const names = "gradientTex|gradientToEye|textureToEye|eyeToDataset|"
                                   "textureToDataset|cameraDataset|entryZMax|"
                                   "gradientOpacityTex|gradientOpacityScaleBias|material|"
                                   "lightDiffuse|lightSpecular|lightAmbient|lightDirection|"
                                   "lightPosition|lightAttenuation|lightSpot|lightSpotAxis|"
                                   "litClamp|shadeGradient|Lit|eyePosition|toDataset|headlightDirection|shadeAt";
  return std::regex_replace(s, std::regex(std::string("\\b(") + names + ")\\b"), "$1_" + k);
}
}

//------------------------------------------------------------------------------
std::string vtkPreIntegrationMultiVolume::Declarations(
  const vtkPreIntegrationSlabShaders::Variant& v)
{
  // The per-port part once per port (@I@ its index; the lit one with the port's copy of the
  // shading piece), and the calls of each port's mvAdd.
  std::string s = vtkPreIntegrationMultiVolumeFS;
  const std::string part = TakePart(s, "PerPort");
  const std::string litPart = TakePart(s, "PerPortLit");
  std::ostringstream defs;
  if (v.VolumeShade | v.VolumeGradientOpacity)
  {
    defs << "#define LIGHT_MODEL " << v.LightModel << "\n"
         << "#define NUMBER_OF_LIGHTS " << std::max(v.NumberOfLights, 1) << "\n";
    if (v.TwoSided)
    {
      defs << "#define TWO_SIDED\n";
    }
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 2, 0)
    defs << "#define PHONG_HEADLIGHT\n"; // as the single volume's (vtkPreIntegrationSlabShaders)
#endif
  }
  std::string parts, lights, start, calls;
  for (int i = 0; i < v.Volumes; ++i)
  {
    const std::string k = std::to_string(i);
    const bool shade = (v.VolumeShade >> i) & 1;
    const bool gradientOpacity = (v.VolumeGradientOpacity >> i) & 1;
    const bool lit = shade || gradientOpacity;
    // A packed port reads its group's first port's texture at its coordinates (the same
    // texture instruction: one fetch for the group) and its channel of it.
    const int channel = v.VolumeSource.empty() ? 0 : v.VolumeChannel[i];
    const int source = v.VolumeSource.empty() ? i : v.VolumeSource[i];
    parts += lit ? ShadingForPort(i, shade, gradientOpacity) + ForPort(litPart, i, source, channel)
                 : ForPort(part, i, source, channel);
    const std::string q = "q" + k, u = "u" + k, l = "l" + k;
    const std::string src = std::to_string(source);
    const std::string port = "a[" + src + "], d[" + src + "], r[" + src + "], ";
    const std::string light = lit ? "L" + k + ", " : "";
    start += "  float " + q + ", " + u + ";\n";
    if (lit)
    {
      lights += "  vec3 L" + k + " = headlightDirection_" + k + "(a[" + k + "], d[" + k + "]);\n";
      start += "  Lit_" + k + " " + l + ";\n";
    }
    start += "  mvStart" + k + "(" + port + light + q + ", " + u + (lit ? ", " + l : "") + ");\n";
    calls += "    mvAdd" + k + "(" + port + "s1, perT, " + light + q + ", " + u + ", " +
      (lit ? l + ", " : "") + "depth, colour);\n";
  }
  const std::string begin = "//VTK::PreIntegration::MultiVolume::Parts";
  s = defs.str() + s;
  vtkShaderProgram::Substitute(s, begin, parts);
  vtkShaderProgram::Substitute(s, "//VTK::PreIntegration::MultiVolume::Lights", lights);
  vtkShaderProgram::Substitute(s, "//VTK::PreIntegration::MultiVolume::Start", start);
  vtkShaderProgram::Substitute(s, "//VTK::PreIntegration::MultiVolume::Add", calls);
  return s;
}

//------------------------------------------------------------------------------
vtkIdType vtkPreIntegrationMultiVolume::GetVolumeMemorySize() const
{
  vtkIdType bytes = 0;
  for (const auto& it : this->States)
  {
    bytes += it.second->Volume.GetMemorySize();
  }
  return bytes + this->Channels->GetMemorySize();
}

//------------------------------------------------------------------------------
vtkIdType vtkPreIntegrationMultiVolume::GetGradientMemorySize() const
{
  vtkIdType bytes = 0;
  for (const auto& it : this->States)
  {
    bytes += it.second->Shading.GetGradientMemorySize();
  }
  return bytes;
}

//------------------------------------------------------------------------------
vtkIdType vtkPreIntegrationMultiVolume::GetTableMemorySize() const
{
  vtkIdType bytes = 0;
  for (const auto& it : this->States)
  {
    bytes += it.second->Tables.GetMemorySize();
  }
  return bytes;
}

//------------------------------------------------------------------------------
void vtkPreIntegrationMultiVolume::Release(vtkWindow* win)
{
  for (auto& it : this->States)
  {
    it.second->Release(win);
  }
  this->Channels->Release(win);
  this->States.clear();
  this->Ports.clear();
}

//------------------------------------------------------------------------------
void vtkPreIntegrationMultiVolume::Drop()
{
  for (auto& it : this->States)
  {
    it.second->Drop();
  }
  this->Channels->Drop();
  this->States.clear();
  this->Ports.clear();
}
