// vtkPreIntegrationLabelMap: a label-map mask's tables, one per label with functions of
// its own (its proxy property: the label's functions, blended with the main ones by
// MaskBlendFactor), as the layers of one 2D texture (stacked). Knows no transfer-function math (the
// table filter has it) and nothing of the slices.
#include "vtkPreIntegrationLabelMap.h"

#include "vtkPreIntegrationShading.h"

#include "vtkColorTransferFunction.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPreIntegrationTable.h"
#include "vtkPreIntegrationTableTextures.h"
#include "vtkTextureObject.h"
#include "vtkVolumeProperty.h"
#include "vtkPreIntegrationGL.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <set>

namespace
{
constexpr int BlendSamples = 1024; // points of a blended function between its nodes' ends
// The table's TransparencyFloor where a gradient opacity scales a layer's extinction
// (docs/decisions.md "An opacity of exactly 1 under a gradient opacity"), and without.
constexpr double ScaledFloor = 1e-7;
constexpr double PlainFloor = 1e-30;

vtkMTimeType Bits(double v)
{
  std::uint64_t b = 0;
  std::memcpy(&b, &v, sizeof(b));
  return static_cast<vtkMTimeType>(b);
}

vtkMTimeType Address(const void* p)
{
  return static_cast<vtkMTimeType>(reinterpret_cast<std::uintptr_t>(p));
}

// The main colour at x (gray or RGB, as the property holds it).
void MainColor(vtkVolumeProperty* main, double x, double rgb[3])
{
  if (main->GetColorChannels(0) == 1)
  {
    rgb[0] = rgb[1] = rgb[2] = main->GetGrayTransferFunction(0)->GetValue(x);
  }
  else
  {
    main->GetRGBTransferFunction(0)->GetColor(x, rgb);
  }
}

// The x of the nodes of f (a vtkPiecewiseFunction or a vtkColorTransferFunction).
void AddNodes(vtkObject* f, std::set<double>& xs)
{
  double node[6];
  if (auto* p = vtkPiecewiseFunction::SafeDownCast(f))
  {
    for (int i = 0; i < p->GetSize(); ++i)
    {
      p->GetNodeValue(i, node);
      xs.insert(node[0]);
    }
  }
  else if (auto* c = vtkColorTransferFunction::SafeDownCast(f))
  {
    for (int i = 0; i < c->GetSize(); ++i)
    {
      c->GetNodeValue(i, node);
      xs.insert(node[0]);
    }
  }
}

// The abscissae of a blend of a and b: their nodes and BlendSamples between their ends.
std::vector<double> BlendPoints(vtkObject* a, vtkObject* b)
{
  std::set<double> xs;
  AddNodes(a, xs);
  AddNodes(b, xs);
  if (xs.size() > 1)
  {
    const double lo = *xs.begin();
    const double hi = *xs.rbegin();
    for (int i = 1; i < BlendSamples; ++i)
    {
      xs.insert(lo + (hi - lo) * i / BlendSamples);
    }
  }
  return std::vector<double>(xs.begin(), xs.end());
}

bool HasPoints(vtkObject* f)
{
  if (auto* p = vtkPiecewiseFunction::SafeDownCast(f))
  {
    return p->GetSize() > 0;
  }
  auto* c = vtkColorTransferFunction::SafeDownCast(f);
  return c && c->GetSize() > 0;
}

// A label's proxy property: its colour and scalar opacity (the main ones where it has
// none), blended with the main ones by blend = MaskBlendFactor, the main unit distance.
vtkSmartPointer<vtkVolumeProperty> LabelProperty(vtkVolumeProperty* main, vtkObject* mainColor,
  vtkColorTransferFunction* color, vtkPiecewiseFunction* opacity, double blend)
{
  vtkSmartPointer<vtkVolumeProperty> p = vtkSmartPointer<vtkVolumeProperty>::New();
  p->SetScalarOpacityUnitDistance(0, main->GetScalarOpacityUnitDistance(0));
  // f = 1: the label's functions as they are; else (1 - f) main + f label, per scalar.
  if (!color)
  {
    if (main->GetColorChannels(0) == 1)
    {
      p->SetColor(0, main->GetGrayTransferFunction(0));
    }
    else
    {
      p->SetColor(0, main->GetRGBTransferFunction(0));
    }
  }
  else if (blend >= 1.0)
  {
    p->SetColor(0, color);
  }
  else
  {
    vtkNew<vtkColorTransferFunction> mixed;
    for (double x : BlendPoints(mainColor, color))
    {
      double a[3], b[3];
      MainColor(main, x, a);
      color->GetColor(x, b);
      mixed->AddRGBPoint(x, (1.0 - blend) * a[0] + blend * b[0],
        (1.0 - blend) * a[1] + blend * b[1], (1.0 - blend) * a[2] + blend * b[2]);
    }
    p->SetColor(0, mixed);
  }
  vtkPiecewiseFunction* mainOpacity = main->GetScalarOpacity(0);
  if (!opacity)
  {
    p->SetScalarOpacity(0, mainOpacity);
  }
  else if (blend >= 1.0)
  {
    p->SetScalarOpacity(0, opacity);
  }
  else
  {
    vtkNew<vtkPiecewiseFunction> mixed;
    for (double x : BlendPoints(mainOpacity, opacity))
    {
      // VTK blends the samples' opacities, whose limit for short steps blends the
      // extinctions: (1 - a)^(1 - f) (1 - b)^f is transmitted per unit distance.
      const double a = std::min(std::max(mainOpacity->GetValue(x), 0.0), 1.0);
      const double b = std::min(std::max(opacity->GetValue(x), 0.0), 1.0);
      mixed->AddPoint(x, 1.0 - std::pow(1.0 - a, 1.0 - blend) * std::pow(1.0 - b, blend));
    }
    p->SetScalarOpacity(0, mixed);
  }
  return p;
}
}

// A layer: its proxy property and its table (input: two points, the table's range).
struct vtkPreIntegrationLabelMap::Layer
{
  vtkSmartPointer<vtkVolumeProperty> Property;
  vtkNew<vtkPreIntegrationTable> Table;
  vtkNew<vtkImageData> Input;
};

// The texture of every layer's table for one mode and slab length.
struct vtkPreIntegrationLabelMap::Entry
{
  vtkSmartPointer<vtkTextureObject> Texture;
  int Generation = -1;
  int Mode = 0;
  double Distance = 0.0;
  double Range[2] = { 0, 0 };
  int Size = 0;
  int Method = 0;
  vtkIdType Bytes = 0;
};

vtkPreIntegrationLabelMap::vtkPreIntegrationLabelMap() = default;

vtkPreIntegrationLabelMap::~vtkPreIntegrationLabelMap()
{
  this->Drop();
  for (Layer* l : this->Tables)
  {
    delete l;
  }
}

//------------------------------------------------------------------------------
bool vtkPreIntegrationLabelMap::Prepare(
  vtkVolumeProperty* labels, vtkVolumeProperty* main, double blend, std::string& error)
{
  const std::set<int> ids = labels->GetLabelMapLabels();
  if (static_cast<int>(ids.size()) > MaximumLabels)
  {
    error = std::to_string(ids.size()) + " labels have functions of their own; at most " +
      std::to_string(MaximumLabels) + " are supported (one pre-integration table each)";
    return false;
  }
  std::vector<vtkMTimeType> key = { Address(main), main->GetMTime(), Bits(blend) };
  vtkObject* mainColor = main->GetColorChannels(0) == 1
    ? static_cast<vtkObject*>(main->GetGrayTransferFunction(0))
    : static_cast<vtkObject*>(main->GetRGBTransferFunction(0));
  for (vtkObject* f : { mainColor, static_cast<vtkObject*>(main->GetScalarOpacity(0)) })
  {
    key.push_back(Address(f));
    key.push_back(f ? f->GetMTime() : 0);
  }
  bool gradient = false;
  for (int id : ids)
  {
    if (id < 1)
    {
      error = "label " + std::to_string(id) +
        " has functions of its own; labels are 1 and above (0 is the unlabelled voxels)";
      return false;
    }
    vtkObject* fs[3] = { labels->GetLabelColor(id), labels->GetLabelScalarOpacity(id),
      labels->GetLabelGradientOpacity(id) };
    const char* names[3] = { "colour", "scalar opacity", "gradient opacity" };
    key.push_back(static_cast<vtkMTimeType>(id));
    for (int k = 0; k < 3; ++k)
    {
      if (fs[k] && !HasPoints(fs[k]))
      {
        error = "the " + std::string(names[k]) + " function of label " + std::to_string(id) +
          " has no points";
        return false;
      }
      key.push_back(Address(fs[k]));
      key.push_back(fs[k] ? fs[k]->GetMTime() : 0);
    }
    gradient = gradient || fs[2];
  }
  // (f < 1 with a main G: every labelled layer's G is f G_label + (1 - f) G_main, not 1)
  const bool mainG = vtkPreIntegrationShading::HasEffectiveGradientOpacity(main);
  this->GradientOpacities = gradient || (mainG && blend < 1.0);
  if (key == this->Key)
  {
    return true;
  }
  this->Key = key;
  ++this->Generation;
  this->Layers.clear();
  // The other layer (unlisted nonzero values: the main functions, a label's G of ones)
  // differs from layer 0 only by the main gradient opacity.
  this->OtherLayer = mainG ? static_cast<int>(ids.size()) + 1 : 0;
  const size_t layers = ids.size() + (this->OtherLayer > 0 ? 2 : 1);
  while (this->Tables.size() < layers)
  {
    this->Tables.push_back(new Layer);
  }
  this->Tables[0]->Property = main;
  this->LayerGradients.assign(layers, nullptr);
  this->MainGradient = vtkPreIntegrationShading::HasEffectiveGradientOpacity(main)
    ? main->GetStoredGradientOpacity(0)
    : nullptr;
  this->Blend = blend;
  // A layer's extinction is scaled by G where its G is not 1 everywhere: f G_label +
  // (1 - f) G_main (UpdateGradientOpacity), layer 0 the main G.
  const double f = std::min(std::max(blend, 0.0), 1.0);
  this->LayerScaled.assign(layers, false);
  this->LayerScaled[0] = this->MainGradient != nullptr;
  int layer = 1;
  for (int id : ids)
  {
    this->LayerGradients[layer] = labels->GetLabelGradientOpacity(id);
    this->LayerScaled[layer] =
      (f > 0.0 && vtkPreIntegrationShading::ChangesOpacity(this->LayerGradients[layer])) ||
      (f < 1.0 && this->MainGradient != nullptr);
    this->Layers[id] = layer;
    vtkColorTransferFunction* color = labels->GetLabelColor(id);
    vtkPiecewiseFunction* opacity = labels->GetLabelScalarOpacity(id);
    Layer* l = this->Tables[layer++];
    if (!color && !opacity)
    {
      l->Property = main; // (a gradient opacity of its own only)
      continue;
    }
    l->Property = LabelProperty(main, mainColor, color, opacity, blend);
  }
  if (this->OtherLayer > 0)
  {
    this->Tables[this->OtherLayer]->Property = main; // its G: f + (1 - f) G_main
    this->LayerScaled[this->OtherLayer] = f < 1.0;
  }
  // The layers' maximum at the union of their nodes: each opacity is linear between
  // them, so the chord of their maximum (convex there) is above every one.
  std::set<double> xs;
  for (size_t k = 0; k < layers; ++k)
  {
    AddNodes(this->Tables[k]->Property->GetScalarOpacity(0), xs);
  }
  this->Visible = vtkSmartPointer<vtkPiecewiseFunction>::New();
  for (double x : xs)
  {
    double top = 0.0;
    for (size_t k = 0; k < layers; ++k)
    {
      top = std::max(top, this->Tables[k]->Property->GetScalarOpacity(0)->GetValue(x));
    }
    this->Visible->AddPoint(x, top);
  }
  return true;
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkPreIntegrationLabelMap::Update(vtkOpenGLRenderWindow* window,
  vtkPreIntegrationTable* settings, int mode, double distance, const double range[2], int n,
  int& uploads, std::string& error)
{
  uploads = 0;
  for (Entry* e : this->Entries)
  {
    if (e->Generation == this->Generation && e->Mode == mode && e->Distance == distance &&
      e->Range[0] == range[0] && e->Range[1] == range[1] && e->Size == n &&
      e->Method == settings->GetMethod() &&
      e->Texture->GetHandle())
    {
      return e->Texture;
    }
  }
  const int layers = this->GetNumberOfLayers();
  const int rows = mode == 0 ? n : 1;
  GLint most = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &most);
  if (rows * layers > most)
  {
    error = std::to_string(layers - 1) + " labels' tables of " + std::to_string(n) + " x " +
      std::to_string(rows) + " exceed the texture size limit (" + std::to_string(most) +
      " rows): fewer labels or a smaller SetTableSize";
    return nullptr;
  }
  const size_t layerFloats = 4 * static_cast<size_t>(n) * rows;
  std::vector<float> data(layerFloats * layers);
  for (int k = 0; k < layers; ++k)
  {
    Layer* l = this->Tables[k];
    vtkDataArray* old = l->Input->GetPointData()->GetScalars();
    if (!old || old->GetTuple1(0) != range[0] || old->GetTuple1(1) != range[1])
    {
      vtkNew<vtkFloatArray> values;
      values->SetNumberOfTuples(2);
      values->SetTuple1(0, range[0]);
      values->SetTuple1(1, range[1]);
      l->Input->SetDimensions(2, 1, 1);
      l->Input->GetPointData()->SetScalars(values);
      l->Input->Modified();
    }
    if (l->Table->GetInputDataObject(0, 0) != l->Input)
    {
      l->Table->SetInputData(l->Input);
    }
    if (l->Table->GetVolumeProperty() != l->Property)
    {
      l->Table->SetVolumeProperty(l->Property);
    }
    l->Table->SetMethod(settings->GetMethod());
    l->Table->SetTableSize(n);
    // The floor of an opacity of 1 where G scales the layer's extinction (as the main
    // table's, vtkPreIntegratedVolumeMapper), else none (an opacity of 1 opaque at once).
    l->Table->SetTransparencyFloor(mode == 0 && this->LayerScaled[k] ? ScaledFloor : PlainFloor);
    l->Table->UseInputScalarRangeOn();
    l->Table->SetComputeFrontWeighted(false);
    vtkPreIntegrationTableTextures::Entry made;
    std::vector<float> encoded;
    const vtkMTimeType before = l->Table->GetOutput()->GetMTime();
    if (!vtkPreIntegrationTableTextures::Encode(l->Table, mode, distance, encoded, made, error))
    {
      return nullptr;
    }
    uploads += l->Table->GetOutput()->GetMTime() != before ? 1 : 0;
    if (made.Size != n || encoded.size() != layerFloats)
    {
      error = "a label's pre-integration table is not the main table's size";
      return nullptr;
    }
    std::copy(encoded.begin(), encoded.end(), data.begin() + layerFloats * k);
  }
  Entry* e = nullptr;
  if (this->Entries.size() >= 4) // (the interactive and still spacings, both modes)
  {
    e = this->Entries.front();
    this->Entries.erase(this->Entries.begin());
  }
  else
  {
    e = new Entry;
    e->Texture = vtkSmartPointer<vtkTextureObject>::New();
  }
  vtkTextureObject* t = e->Texture;
  t->ReleaseGraphicsResources(window);
  t->SetContext(window);
  t->ResetFormatAndType();
  t->SetWrapS(vtkTextureObject::ClampToEdge);
  t->SetWrapT(vtkTextureObject::ClampToEdge);
  // The layers one above the other in a 2D texture (bilinear: 4 texels a lookup, where a
  // 3D texture's layers would cost 8): the table coordinates stay within half a texel of
  // a layer's edge rows, so no lookup mixes two layers.
  t->SetMinificationFilter(vtkTextureObject::Linear);
  t->SetMagnificationFilter(vtkTextureObject::Linear);
  t->SetInternalFormat(GL_RGBA32F);
  t->SetFormat(GL_RGBA);
  t->SetDataType(GL_FLOAT);
  if (!t->Create2DFromRaw(n, rows * layers, 4, VTK_FLOAT, data.data()))
  {
    error = "could not create the label tables' texture (out of GPU memory?)";
    t->ReleaseGraphicsResources(window);
    delete e;
    return nullptr;
  }
  e->Generation = this->Generation;
  e->Mode = mode;
  e->Distance = distance;
  e->Range[0] = range[0];
  e->Range[1] = range[1];
  e->Size = n;
  e->Method = settings->GetMethod();
  e->Bytes = static_cast<vtkIdType>(data.size() * sizeof(float));
  this->Entries.push_back(e);
  return t;
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkPreIntegrationLabelMap::UpdateGradientOpacity(
  vtkOpenGLRenderWindow* window, const double range[2], std::string& error)
{
  if (this->GradientTexture && this->GradientTexture->GetHandle() &&
    this->GradientGeneration == this->Generation && this->GradientRange[0] == range[0] &&
    this->GradientRange[1] == range[1])
  {
    return this->GradientTexture;
  }
  // As the main gradient opacity's table (vtkPreIntegrationShading): the same domain and
  // size, read at the same coordinate.
  constexpr int size = vtkPreIntegrationShading::GradientOpacityTableSize;
  const double width = range[1] - range[0];
  const double top = 0.25 * (width > 0.0 ? width : 4.0);
  const int layers = this->GetNumberOfLayers();
  std::vector<float> values(static_cast<size_t>(size) * layers, 1.0f);
  std::vector<float> label(size), mainG(size, 1.0f);
  if (this->MainGradient)
  {
    this->MainGradient->GetTable(0.0, top, size, mainG.data());
  }
  const double f = std::min(std::max(this->Blend, 0.0), 1.0);
  for (int k = 1; k < layers; ++k)
  {
    std::fill(label.begin(), label.end(), 1.0f);
    if (k < static_cast<int>(this->LayerGradients.size()) && this->LayerGradients[k])
    {
      this->LayerGradients[k]->GetTable(0.0, top, size, label.data());
    }
    float* row = values.data() + static_cast<size_t>(k) * size;
    for (int i = 0; i < size; ++i)
    {
      row[i] = static_cast<float>(f * label[i] + (1.0 - f) * mainG[i]);
    }
  }
  if (!this->GradientTexture)
  {
    this->GradientTexture = vtkSmartPointer<vtkTextureObject>::New();
  }
  vtkTextureObject* t = this->GradientTexture;
  t->ReleaseGraphicsResources(window);
  t->SetContext(window);
  t->ResetFormatAndType();
  t->SetWrapS(vtkTextureObject::ClampToEdge);
  t->SetWrapT(vtkTextureObject::ClampToEdge);
  t->SetMinificationFilter(vtkTextureObject::Linear); // (rows read at their centres)
  t->SetMagnificationFilter(vtkTextureObject::Linear);
  t->SetInternalFormat(GL_R32F);
  t->SetFormat(GL_RED);
  t->SetDataType(GL_FLOAT);
  if (!t->Create2DFromRaw(size, layers, 1, VTK_FLOAT, values.data()))
  {
    error = "could not create the labels' gradient opacity texture";
    t->ReleaseGraphicsResources(window);
    this->GradientGeneration = -1;
    return nullptr;
  }
  this->GradientGeneration = this->Generation;
  this->GradientRange[0] = range[0];
  this->GradientRange[1] = range[1];
  return t;
}

//------------------------------------------------------------------------------
vtkIdType vtkPreIntegrationLabelMap::GetMemorySize() const
{
  vtkIdType bytes = 0;
  if (this->GradientTexture && this->GradientTexture->GetHandle())
  {
    bytes += static_cast<vtkIdType>(sizeof(float)) *
      vtkPreIntegrationShading::GradientOpacityTableSize * this->GradientTexture->GetHeight();
  }
  for (const Entry* e : this->Entries)
  {
    bytes += e->Texture->GetHandle() ? e->Bytes : 0;
  }
  return bytes;
}

void vtkPreIntegrationLabelMap::ReleaseGraphicsResources(vtkWindow* window)
{
  if (this->GradientTexture)
  {
    this->GradientTexture->ReleaseGraphicsResources(window);
  }
  this->GradientGeneration = -1;
  for (Entry* e : this->Entries)
  {
    e->Texture->ReleaseGraphicsResources(window);
    delete e;
  }
  this->Entries.clear();
}

void vtkPreIntegrationLabelMap::Drop()
{
  this->GradientTexture = nullptr; // (vtkPreIntegrationAbandon: its window is gone)
  this->GradientGeneration = -1;
  for (Entry* e : this->Entries)
  {
    delete e;
  }
  this->Entries.clear();
}

vtkPiecewiseFunction* vtkPreIntegrationLabelMap::GetVisibleOpacity() const
{
  return this->Visible;
}
