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
#include "vtkPreIntegrationMultiVolumeBricks.h"
#include "vtkPreIntegrationMultiVolumeChannels.h"
#include "vtkPreIntegrationMultiVolumeFS.h"
#include "vtkPreIntegrationShading.h"
#include "vtkPreIntegrationShadingFS.h"
#include "vtkPreIntegrationTable.h"
#include "vtkPreIntegrationTableTextures.h"
#include "vtkPreIntegrationVolumeBricks.h"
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
}

//------------------------------------------------------------------------------
void vtkPreIntegrationMultiVolume::IndexToWorld(const Port& p, vtkMatrix4x4* out)
{
  vtkMatrix4x4::Multiply4x4(p.Volume->GetMatrix(), p.Image->GetIndexToPhysicalMatrix(), out);
}

//------------------------------------------------------------------------------
void vtkPreIntegrationMultiVolume::IndexBox(
  const Port& p, double lo[3], double hi[3], double offset[3])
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

struct vtkPreIntegrationMultiVolume::State
{
  vtkPreIntegrationVolumeTexture Volume;
  vtkNew<vtkPreIntegrationTable> Table;
  vtkNew<vtkImageData> RangeProxy; // two points [lo, hi] in the texture's type
  vtkPreIntegrationTableTextures Tables;
  vtkPreIntegrationShading Shading; // in the port's own frame
  // A port in bricks (vtkPreIntegrationMultiVolumeBricks): its bricks' textures and
  // gradients, the plan's key, a shading per brick (its texture frame and gradients).
  vtkPreIntegrationVolumeBricks Bricks;
  std::vector<long long> BrickKey;
  int BrickCount = 1;
  std::vector<std::unique_ptr<vtkPreIntegrationShading>> BrickShading;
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
    this->ReleaseBricks(win);
    this->Entry = nullptr;
    this->UploadedArray = nullptr;
  }
  void ReleaseBricks(vtkWindow* win)
  {
    this->Bricks.ReleaseGraphicsResources(win);
    for (auto& s : this->BrickShading)
    {
      s->ReleaseGraphicsResources(win);
    }
    this->BrickShading.clear();
  }
  void Drop()
  {
    this->Volume.Drop();
    this->Tables.Drop();
    this->Shading.Drop();
    this->Bricks.Drop();
    for (auto& s : this->BrickShading)
    {
      s->Drop();
    }
    this->BrickShading.clear();
    this->Entry = nullptr;
    this->UploadedArray = nullptr;
  }
  // The shading of entry p (its brick's, or the port's).
  vtkPreIntegrationShading& ShadingOf(const vtkPreIntegrationMultiVolume::Port& p)
  {
    return p.Brick < 0 ? this->Shading : *this->BrickShading[p.Brick];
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
  return this->PlanBricks(self, win, error);
}

//------------------------------------------------------------------------------
bool vtkPreIntegrationMultiVolume::PlanBricks(
  vtkPreIntegratedVolumeMapper* self, vtkOpenGLRenderWindow* win, std::string& error)
{
  // A port beyond the per-axis limit is an entry per brick; a plan that changed frees the
  // bricks of the last one (and the port's own texture when it is now in bricks).
  const int glMax = vtkTextureObject::GetMaximumTextureSize3D(win);
  int maxAxis = glMax > 0 ? glMax : 2048;
  maxAxis = self->GetMaximumBrickSize() > 0 ? std::min(maxAxis, self->GetMaximumBrickSize())
                                            : maxAxis;
  const bool promote = self->GetPromoteEightBitScalars() != 0;
  std::vector<Port> entries;
  for (const Port& p : this->Ports)
  {
    State& s = *this->States[p.Index];
    const int texelBytes =
      vtkPreIntegrationVolumeBricks::TexelBytes(p.Scalars->GetDataType(), promote);
    bool changed = false;
    const int count = vtkPreIntegrationMultiVolumeBricks::Plan(
      p, maxAxis, texelBytes, s.Bricks, s.BrickKey, changed, error);
    if (count == 0)
    {
      error = "port " + std::to_string(p.Index) + ": " + error;
      return false;
    }
    if (changed)
    {
      s.ReleaseBricks(win);
      if (count > 1)
      {
        s.Volume.ReleaseGraphicsResources(win); // (and its gradient: the bricks have theirs)
        s.Shading.ReleaseGraphicsResources(win);
      }
      s.UploadedArray = nullptr; // (uploaded again, in the new plan)
    }
    s.BrickCount = count;
    while (count > 1 && static_cast<int>(s.BrickShading.size()) < count)
    {
      s.BrickShading.emplace_back(new vtkPreIntegrationShading);
    }
    vtkPreIntegrationMultiVolumeBricks::Expand(p, count, s.Bricks, entries);
  }
  this->Ports.swap(entries);
  return true;
}

//------------------------------------------------------------------------------
bool vtkPreIntegrationMultiVolume::Update(vtkOpenGLRenderWindow* win, bool promote,
  vtkPreIntegrationTable* proto, double distance, int& uploads, int& tableUploads,
  std::string& error)
{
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
    if (p.Brick >= 0)
    {
      if (p.Brick == 0 && !this->UploadBricks(win, p, s, promote, uploads, error))
      {
        return false;
      }
    }
    else if (packed)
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
    const double scale = packed ? s.Range[1] - s.Range[0]
      : p.Brick >= 0            ? s.Bricks.GetValueScale()
                                : s.Volume.GetValueScale();
    const double offset = packed ? s.Range[0] : 0.0;
    p.ScaleBias[0] = static_cast<float>(scale * (n - 1) / (n * width));
    p.ScaleBias[1] =
      static_cast<float>((offset - s.Entry->Range[0]) * (n - 1) / (n * width) + 0.5 / n);
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkPreIntegrationMultiVolume::UploadBricks(vtkOpenGLRenderWindow* win, const Port& p,
  State& s, bool promote, int& uploads, std::string& error)
{
  // (a brick's texel reads what the port's one texture would: the whole port's range and
  // value scale, vtkPreIntegrationVolumeBricks)
  if (s.Bricks.GetNumberOfBricks() == s.BrickCount && s.UploadedArray == p.Scalars &&
    p.Scalars->GetMTime() <= s.UploadTime.GetMTime() && s.UploadedPromoted == promote)
  {
    return true;
  }
  s.Bricks.ReleaseGraphicsResources(win);
  bool converted = false;
  if (!s.Bricks.Upload(win, p.Scalars, promote, error, converted))
  {
    error = "port " + std::to_string(p.Index) + ": " + error;
    return false;
  }
  s.UploadedArray = p.Scalars;
  s.UploadedPromoted = promote;
  s.UploadTime.Modified();
  vtkPreIntegrationTableTextures::UpdateRangeProxy(
    s.RangeProxy, s.Bricks.GetScalarRange(), s.Bricks.GetScalarType());
  std::copy(s.Bricks.GetScalarRange(), s.Bricks.GetScalarRange() + 2, s.Range);
  uploads += s.BrickCount;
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
    vtkPreIntegrationMultiVolumeBricks::TextureFrame(p, indexToTex, p.BoxLo, p.BoxHi);
    vtkMatrix4x4::Multiply4x4(worldToIndex, unionTexToWorld, unionToIndex);
    vtkMatrix4x4::Multiply4x4(indexToTex, unionToIndex, unionToTex);
    vtkPreIntegrationToColumnMajor(unionToTex, p.ToTexture);
  }
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkPreIntegrationMultiVolume::VolumeTexture(int i) const
{
  const Port& p = this->Ports[i];
  const State& s = *this->States.at(p.Index);
  if (p.Brick >= 0)
  {
    return s.Bricks.GetTexture(p.Brick);
  }
  const vtkPreIntegrationVolumeTexture* packed = this->Channels->GetTexture(i);
  return packed ? packed->GetTexture() : s.Volume.GetTexture();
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
    s.Entry->Texture->Activate(); // (a port's bricks share its table)
    if (p.Shade || p.GradientOpacity)
    {
      s.ShadingOf(p).Activate();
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
    s.ShadingOf(p).Deactivate();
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
    State& s = *this->States.at(p.Index);
    const std::string k = std::to_string(i);
    program->SetUniformi(("mvVolumeTex" + k).c_str(), this->VolumeTexture(i)->GetTextureUnit());
    program->SetUniformi(("mvTableTex" + k).c_str(), s.Entry->Texture->GetTextureUnit());
    std::copy(p.ToTexture, p.ToTexture + 16, toTex.begin() + 16 * i);
    std::copy(p.BoxLo, p.BoxLo + 3, lo.begin() + 3 * i);
    std::copy(p.BoxHi, p.BoxHi + 3, hi.begin() + 3 * i);
    std::copy(p.ScaleBias, p.ScaleBias + 2, sb.begin() + 2 * i);
    if (p.Shade || p.GradientOpacity)
    {
      s.ShadingOf(p).SetUniforms(program, "_" + k);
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
    vtkPreIntegrationMultiVolumeBricks::TextureFrame(p, indexToTex, own.BoxLo, own.BoxHi);
    vtkMatrix4x4::Invert(indexToEye, eyeToIndex);
    vtkMatrix4x4::Multiply4x4(indexToTex, eyeToIndex, eyeToTex);
    vtkPreIntegrationToColumnMajor(eyeToTex, own.EyeToTexture);
    const vtkPreIntegrationInputInfo info = vtkPreIntegrationMultiVolumeBricks::InputInfo(p);
    // A brick: its texture frame, the bricks' gradient textures (as the single volume's).
    vtkPreIntegrationShading& shading = s.ShadingOf(p);
    if (!shading.Prepare(owner, win, ren, info, own, s.Range, error, p.Brick < 0) ||
      (p.Brick >= 0 && !this->SetBrickShading(win, p, s, own, error)))
    {
      error = "port " + std::to_string(p.Index) + ": " + error;
      return false;
    }
    p.Shade = shading.GetShade();
    p.GradientOpacity = shading.GetGradientOpacity();
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkPreIntegrationMultiVolume::SetBrickShading(vtkOpenGLRenderWindow* win, const Port& p,
  State& s, const vtkPreIntegrationFrame& own, std::string& error)
{
  vtkPreIntegrationShading& shading = s.ShadingOf(p);
  if (!shading.IsActive())
  {
    return true;
  }
  double spacing[3];
  p.Image->GetSpacing(spacing);
  const bool textures = shading.UsesGradientTexture();
  if (textures && !s.Bricks.UpdateGradients(win, p.Scalars, spacing, s.Range, error))
  {
    return false;
  }
  shading.SetBrick(own, textures ? s.Bricks.GetGradientTexture(p.Brick) : nullptr, nullptr);
  int size[3];
  vtkPreIntegrationMultiVolumeBricks::TexelCount(p, size);
  shading.SetNearestTexels(size);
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
      this->States.at(p.Index)->ShadingOf(p).Configure(lit);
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
    // (samplers: each entry declares its own, a port's bricks too)
    units += 2 + (p.Shade || p.GradientOpacity ? 1 : 0) + (p.GradientOpacity ? 1 : 0);
  }
  return units;
}

//------------------------------------------------------------------------------
vtkIdType vtkPreIntegrationMultiVolume::GetVolumeMemorySize() const
{
  vtkIdType bytes = 0;
  for (const auto& it : this->States)
  {
    bytes += it.second->Volume.GetMemorySize() + it.second->Bricks.GetMemorySize();
  }
  return bytes + this->Channels->GetMemorySize();
}

//------------------------------------------------------------------------------
vtkIdType vtkPreIntegrationMultiVolume::GetGradientMemorySize() const
{
  vtkIdType bytes = 0;
  for (const auto& it : this->States)
  {
    bytes += it.second->Shading.GetGradientMemorySize() +
      it.second->Bricks.GetGradientMemorySize();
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
