// vtkPreIntegrationTableTextures: the transfer-function textures made from
// vtkPreIntegrationTable, cached per mode and slab length. Knows no transfer-function
// math (the table filter computes it) and nothing of the slices.
#include "vtkPreIntegrationTableTextures.h"

#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPointData.h"
#include "vtkPreIntegrationTable.h"
#include "vtkSMPTools.h"
#include "vtkTextureObject.h"
#include "vtkVolumeProperty.h"
#include "vtkPreIntegrationGL.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace
{
// An RGBA32F n x rows texture of data, linear, clamped; nullptr on failure. A spare
// texture of that size is written over in place instead (a new one costs llvmpipe an
// allocation whose pages the kernel zeroes: most of a transfer-function change's cost).
vtkSmartPointer<vtkTextureObject> MakeTexture(vtkOpenGLRenderWindow* window, int n, int rows,
  const float* data, std::vector<vtkSmartPointer<vtkTextureObject>>& spare)
{
  for (auto it = spare.begin(); it != spare.end(); ++it)
  {
    vtkTextureObject* s = *it;
    if (s->GetHandle() && s->GetContext() == window &&
      s->GetWidth() == static_cast<unsigned int>(n) &&
      s->GetHeight() == static_cast<unsigned int>(rows))
    {
      vtkSmartPointer<vtkTextureObject> t = s;
      spare.erase(it);
      t->Activate();
      glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, n, rows, GL_RGBA, GL_FLOAT, data);
      t->Deactivate();
      return t;
    }
  }
  auto t = vtkSmartPointer<vtkTextureObject>::New();
  t->SetContext(window);
  t->SetWrapS(vtkTextureObject::ClampToEdge);
  t->SetWrapT(vtkTextureObject::ClampToEdge);
  t->SetMinificationFilter(vtkTextureObject::Linear);
  t->SetMagnificationFilter(vtkTextureObject::Linear);
  t->SetInternalFormat(GL_RGBA32F);
  t->SetFormat(GL_RGBA);
  t->SetDataType(GL_FLOAT);
  if (!t->Create2DFromRaw(n, rows, 4, VTK_FLOAT, const_cast<float*>(data)))
  {
    t->ReleaseGraphicsResources(window);
    return nullptr;
  }
  return t;
}

// The front-weighted table (C_f, A_f) as fractions of (C, alpha): 1/2 where those are 0.
std::vector<float> FrontFractions(const float* table, const float* front, vtkIdType count)
{
  std::vector<float> out(4 * static_cast<size_t>(count));
  for (vtkIdType i = 0; i < 4 * count; ++i)
  {
    const double whole = table[i];
    out[i] = whole > 1e-12
      ? static_cast<float>(std::min(std::max(front[i] / whole, 0.0), 1.0))
      : 0.5f;
  }
  return out;
}
}

bool vtkPreIntegrationTableTextures::Key::operator==(const Key& o) const
{
  return this->Property == o.Property && this->PropertyMTime == o.PropertyMTime &&
    this->InputMTime == o.InputMTime && this->Method == o.Method &&
    this->TableSize == o.TableSize && this->UseInputRange == o.UseInputRange &&
    this->Range[0] == o.Range[0] && this->Range[1] == o.Range[1] && this->Floor == o.Floor;
}

vtkPreIntegrationTableTextures::vtkPreIntegrationTableTextures() = default;

vtkPreIntegrationTableTextures::~vtkPreIntegrationTableTextures() = default;

const vtkPreIntegrationTableTextures::Entry* vtkPreIntegrationTableTextures::Get(
  vtkOpenGLRenderWindow* window, vtkPreIntegrationTable* table, int mode, double distance,
  bool& uploaded, std::string& error, bool front)
{
  front = front && mode == 0;
  uploaded = false;
  Key key;
  key.Property = table->GetVolumeProperty();
  key.PropertyMTime = key.Property ? key.Property->GetMTime() : 0;
  vtkImageData* input = vtkImageData::SafeDownCast(table->GetInputDataObject(0, 0));
  key.InputMTime = input ? input->GetMTime() : 0;
  key.Method = table->GetMethod();
  key.TableSize = table->GetTableSize();
  key.UseInputRange = table->GetUseInputScalarRange();
  table->GetScalarRange(key.Range);
  key.Floor = table->GetTransparencyFloor();
  if (!(key == this->CurrentKey))
  {
    // (The textures become spares, written over by the new tables; the rest released.)
    for (Entry& old : this->Entries)
    {
      this->Spare.push_back(old.Texture);
      if (old.FrontTexture)
      {
        this->Spare.push_back(old.FrontTexture);
      }
    }
    this->Entries.clear();
    this->CurrentKey = key;
  }
  for (auto it = this->Entries.begin(); it != this->Entries.end(); ++it)
  {
    if (it->Mode == mode && it->Distance == distance && it->Texture->GetHandle())
    {
      if (!front || it->FrontTexture)
      {
        return &*it;
      }
      it->Texture->ReleaseGraphicsResources(window); // remade with its front table
      this->Entries.erase(it);
      break;
    }
  }

  table->SetComputeFrontWeighted(front);
  Entry e;
  std::vector<float>& encoded = this->Encoded;
  const bool ok = vtkPreIntegrationTableTextures::Encode(table, mode, distance, encoded, e, error);
  const Entry* made = ok ? this->Make(window, table, mode, e, uploaded, error, front) : nullptr;
  this->ReleaseSpares(window);
  return made;
}

const vtkPreIntegrationTableTextures::Entry* vtkPreIntegrationTableTextures::Make(
  vtkOpenGLRenderWindow* window, vtkPreIntegrationTable* table, int mode, Entry& e,
  bool& uploaded, std::string& error, bool front)
{
  const std::vector<float>& encoded = this->Encoded;
  const int n = e.Size;
  const vtkIdType count = mode == 0 ? static_cast<vtkIdType>(n) * n : n;
  vtkImageData* out = table->GetOutput();
  vtkFloatArray* values = vtkFloatArray::SafeDownCast(out->GetPointData()->GetScalars());
  e.Texture = MakeTexture(window, n, mode == 0 ? n : 1, encoded.data(), this->Spare);
  if (!e.Texture)
  {
    error = "could not create the table texture";
    return nullptr;
  }
  if (front)
  {
    vtkFloatArray* f = vtkFloatArray::SafeDownCast(
      out->GetPointData()->GetArray(vtkPreIntegrationTable::GetFrontWeightedArrayName()));
    if (!f || f->GetNumberOfComponents() != 4 || f->GetNumberOfTuples() != count)
    {
      error = "the front-weighted pre-integration table could not be computed";
      e.Texture->ReleaseGraphicsResources(window);
      return nullptr;
    }
    const std::vector<float> fractions =
      FrontFractions(values->GetPointer(0), f->GetPointer(0), count);
    e.FrontTexture = MakeTexture(window, n, n, fractions.data(), this->Spare);
    if (!e.FrontTexture)
    {
      error = "could not create the front-weighted table texture";
      e.Texture->ReleaseGraphicsResources(window);
      return nullptr;
    }
  }
  uploaded = true;
  if (this->Entries.size() >= 8) // a spacing sweep must not pile textures up
  {
    this->Entries.front().Texture->ReleaseGraphicsResources(window);
    if (this->Entries.front().FrontTexture)
    {
      this->Entries.front().FrontTexture->ReleaseGraphicsResources(window);
    }
    this->Entries.erase(this->Entries.begin());
  }
  this->Entries.push_back(e);
  return &this->Entries.back();
}

bool vtkPreIntegrationTableTextures::Encode(vtkPreIntegrationTable* table, int mode,
  double distance, std::vector<float>& encoded, Entry& e, std::string& error)
{
  table->SetSampleDistance(distance);
  table->Update();
  vtkImageData* out = table->GetOutput();
  vtkFloatArray* values =
    out ? vtkFloatArray::SafeDownCast(out->GetPointData()->GetScalars()) : nullptr;
  int dims[3] = { 0, 0, 0 };
  if (out)
  {
    out->GetDimensions(dims);
  }
  if (!values || values->GetNumberOfComponents() != 4 || dims[0] < 2 || dims[0] != dims[1])
  {
    error = "the pre-integration table could not be computed";
    return false;
  }
  const int n = dims[0];
  e.Mode = mode;
  e.Distance = distance;
  e.Size = n;
  e.Range[0] = out->GetOrigin()[0];
  e.Range[1] = out->GetOrigin()[0] + out->GetSpacing()[0] * (n - 1);
  // Each entry (C, alpha) of the table is stored as (C / alpha, -log2(1 - alpha)): the
  // slab's mean colour and optical depth. A slab l times as long then has opacity
  // 1 - exp2(-l depth) and colour (C / alpha) times that: one exp2 per fragment. With a
  // floor above the default (the mapper's gradient opacity) the depth is at most the
  // clamp's (alpha_u <= 1 - floor: floor^(d / u) is transmitted), which a float alpha
  // rounded to 1 (thick slabs) would lose; the default keeps its encoding (frames
  // without a gradient opacity unchanged).
  vtkVolumeProperty* prop = table->GetVolumeProperty();
  const double unit = prop ? prop->GetScalarOpacityUnitDistance(0) : 1.0;
  const double lowest = table->GetTransparencyFloor();
  const double maxDepth = lowest > 1e-30
    ? -std::log2(lowest) * distance / (unit > 0.0 ? unit : 1.0)
    : std::numeric_limits<double>::infinity();
  const vtkIdType count = mode == 0 ? static_cast<vtkIdType>(n) * n : n;
  encoded.resize(4 * static_cast<size_t>(count));
  const float* in = values->GetPointer(0);
  float* enc = encoded.data();
  // In parallel: a log2 per entry, 512^2 of them with each changed transfer function.
  vtkSMPTools::For(0, count, [in, enc, mode, n, maxDepth](vtkIdType i0, vtkIdType i1) {
    for (vtkIdType i = i0; i < i1; ++i)
    {
      // Post-classification uses the diagonal: slabs of constant scalar, VTK's
      // opacity-corrected transfer function.
      const float* v = in + 4 * (mode == 0 ? i : i * n + i);
      const double alpha = std::min(std::max(static_cast<double>(v[3]), 0.0), 1.0);
      const double mean = alpha > 0.0 ? 1.0 / alpha : 0.0;
      float* o = enc + 4 * i;
      o[0] = static_cast<float>(v[0] * mean);
      o[1] = static_cast<float>(v[1] * mean);
      o[2] = static_cast<float>(v[2] * mean);
      o[3] = static_cast<float>(std::min(-std::log2(std::max(1.0 - alpha, 1e-30)), maxDepth));
    }
  });
  return true;
}

void vtkPreIntegrationTableTextures::UpdateRangeProxy(
  vtkImageData* proxy, const double range[2], int dataType)
{
  const bool flat = !(range[1] > range[0]);
  const int type = flat ? VTK_FLOAT : dataType;
  const double lo = flat ? range[0] - 0.5 : range[0];
  const double hi = flat ? range[1] + 0.5 : range[1];
  vtkDataArray* old = proxy->GetPointData()->GetScalars();
  if (!old || old->GetDataType() != type || old->GetTuple1(0) != lo || old->GetTuple1(1) != hi)
  {
    vtkSmartPointer<vtkDataArray> values;
    values.TakeReference(vtkDataArray::CreateDataArray(type));
    values->SetNumberOfTuples(2);
    values->SetTuple1(0, lo);
    values->SetTuple1(1, hi);
    proxy->SetDimensions(2, 1, 1);
    proxy->GetPointData()->SetScalars(values);
    proxy->Modified();
  }
}

vtkIdType vtkPreIntegrationTableTextures::GetMemorySize() const
{
  vtkIdType bytes = 0;
  for (const Entry& e : this->Entries)
  {
    bytes += 16 * static_cast<vtkIdType>(e.Size) * (e.Mode == 0 ? e.Size : 1) *
      (e.FrontTexture ? 2 : 1);
  }
  return bytes;
}

void vtkPreIntegrationTableTextures::ReleaseGraphicsResources(vtkWindow* window)
{
  for (Entry& e : this->Entries)
  {
    e.Texture->ReleaseGraphicsResources(window);
    if (e.FrontTexture)
    {
      e.FrontTexture->ReleaseGraphicsResources(window);
    }
  }
  this->Entries.clear();
  this->ReleaseSpares(window);
  this->CurrentKey = Key();
}

void vtkPreIntegrationTableTextures::ReleaseSpares(vtkWindow* window)
{
  for (vtkTextureObject* t : this->Spare)
  {
    t->ReleaseGraphicsResources(window);
  }
  this->Spare.clear();
}
