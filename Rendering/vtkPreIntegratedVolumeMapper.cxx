#include "vtkPreIntegratedVolumeMapper.h"

#include "vtkPreIntegratedVolumeMapperFS.h"
#include "vtkPreIntegratedVolumeMapperVS.h"
#include "vtkPreIntegrationDepthCopy.h"
#include "vtkPreIntegrationSlicer.h"
#include "vtkPreIntegrationTable.h"
#include "vtkPreIntegrationVolumeTexture.h"

#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLCamera.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"
#include "vtkTimerLog.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWeakPointer.h"
#include "vtk_glew.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <set>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkPreIntegratedVolumeMapper);

namespace
{
constexpr int MaximumClippingPlanes = 6;
constexpr int MaximumLODLevel = 3;    // interactive spacing up to 2^3 times the full one
constexpr long MaximumSlices = 16384; // beyond this the spacing is raised (with a warning)

// Column-major float copy of a (row-major) vtkMatrix4x4 for glUniformMatrix4fv.
void ToColumnMajor(vtkMatrix4x4* m, float out[16])
{
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      out[c * 4 + r] = static_cast<float>(m->GetElement(r, c));
    }
  }
}

// The settings of the table filter other than SampleDistance: a cached table is valid
// while they are unchanged.
struct TableKey
{
  vtkVolumeProperty* Property = nullptr;
  vtkMTimeType PropertyMTime = 0;
  vtkMTimeType ProxyMTime = 0;
  int Method = 0;
  int TableSize = 0;
  vtkTypeBool UseInputRange = 0;
  double Range[2] = { 0, 0 };
  bool operator==(const TableKey& o) const
  {
    return Property == o.Property && PropertyMTime == o.PropertyMTime &&
      ProxyMTime == o.ProxyMTime && Method == o.Method && TableSize == o.TableSize &&
      UseInputRange == o.UseInputRange && Range[0] == o.Range[0] && Range[1] == o.Range[1];
  }
};

struct TableEntry
{
  TableKey Key;
  double Distance = 0.0;
  int Mode = 0;
  int Size = 0;              // N
  double Range[2] = { 0, 1 }; // scalar range covered by the table
  vtkSmartPointer<vtkTextureObject> Texture;
};
}

class vtkPreIntegratedVolumeMapper::vtkInternals
{
public:
  vtkNew<vtkPreIntegrationTable> Table;
  vtkNew<vtkImageData> RangeProxy; // two points [lo, hi] in the texture's type
  vtkPreIntegrationVolumeTexture Volume;
  vtkPreIntegrationDepthCopy Depth;
  vtkWeakPointer<vtkOpenGLRenderWindow> Window; // the context holding our GL objects

  // What the volume texture holds.
  vtkDataArray* UploadedArray = nullptr;
  int UploadedDims[3] = { 0, 0, 0 };
  vtkTimeStamp UploadTime;

  std::vector<TableEntry> Tables;

  vtkNew<vtkOpenGLBufferObject> VBO;
  vtkNew<vtkOpenGLVertexArrayObject> SliceVAO;
  vtkNew<vtkOpenGLVertexArrayObject> EntryVAO;
  std::vector<float> Vertices;

  // AutoAdjustSampleDistances: measured full-quality frame time (seconds) and level.
  double FullQualitySeconds = -1.0;
  int Level = 0;

  std::set<std::string> Warned;

  void WarnOnce(vtkPreIntegratedVolumeMapper* self, const std::string& msg)
  {
    if (this->Warned.insert(msg).second)
    {
      vtkWarningWithObjectMacro(self, << msg);
    }
  }

  void ReleaseTables(vtkWindow* w)
  {
    for (auto& t : this->Tables)
    {
      t.Texture->ReleaseGraphicsResources(w);
    }
    this->Tables.clear();
  }

  void Release(vtkWindow* w)
  {
    this->Volume.ReleaseGraphicsResources(w);
    this->Depth.ReleaseGraphicsResources(w);
    this->ReleaseTables(w);
    this->VBO->ReleaseGraphicsResources();
    this->SliceVAO->ReleaseGraphicsResources();
    this->EntryVAO->ReleaseGraphicsResources();
    this->UploadedArray = nullptr;
    this->UploadedDims[0] = this->UploadedDims[1] = this->UploadedDims[2] = 0;
  }

  static std::string ShaderSource(const char* source, bool slicePass, bool perspective,
    bool preIntegrated, int clipPlanes)
  {
    std::ostringstream defs;
    if (slicePass)
    {
      defs << "#define SLICE_PASS\n";
    }
    if (perspective)
    {
      defs << "#define PERSPECTIVE\n";
    }
    if (preIntegrated)
    {
      defs << "#define PREINTEGRATED\n";
    }
    defs << "#define NUMBER_OF_CLIP_PLANES " << clipPlanes << "\n";
    std::string s = source;
    vtkShaderProgram::Substitute(s, "//VTK::PreIntegration::Defines", defs.str());
    return s;
  }
};

//------------------------------------------------------------------------------
vtkPreIntegratedVolumeMapper::vtkPreIntegratedVolumeMapper()
  : Internals(new vtkInternals)
{
  const char* env = std::getenv("PREINTEGRATION_CHECK_GL_ERRORS");
  this->CheckGLErrors = env && *env && std::string(env) != "0";
  this->Internals->Table->SetInputData(this->Internals->RangeProxy);
}

//------------------------------------------------------------------------------
vtkPreIntegratedVolumeMapper::~vtkPreIntegratedVolumeMapper()
{
  // GL objects must be freed in their context; the window normally did it already
  // (vtkRenderWindow::Finalize releases every prop's resources).
  if (this->Internals->Window)
  {
    this->ReleaseGraphicsResources(this->Internals->Window);
  }
}

//------------------------------------------------------------------------------
const char* vtkPreIntegratedVolumeMapper::GetClassificationModeAsString()
{
  return this->ClassificationMode == PreIntegrated ? "PreIntegrated" : "PostClassification";
}

//------------------------------------------------------------------------------
vtkPreIntegrationTable* vtkPreIntegratedVolumeMapper::GetPreIntegrationTable()
{
  return this->Internals->Table;
}

//------------------------------------------------------------------------------
void vtkPreIntegratedVolumeMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  vtkOpenGLRenderWindow* glWin = vtkOpenGLRenderWindow::SafeDownCast(window);
  if (glWin)
  {
    glWin->MakeCurrent();
  }
  this->Internals->Release(window);
  // The shader programs belong to the window's shader cache, which frees them.
  if (window == this->Internals->Window)
  {
    this->Internals->Window = nullptr;
  }
}

//------------------------------------------------------------------------------
void vtkPreIntegratedVolumeMapper::Render(vtkRenderer* ren, vtkVolume* vol)
{
  vtkInternals& in = *this->Internals;
  this->LastNumberOfSlices = 0;

  // --- Context --------------------------------------------------------------
  vtkOpenGLRenderWindow* win =
    ren ? vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow()) : nullptr;
  if (!win || !vol)
  {
    vtkErrorMacro("vtkPreIntegratedVolumeMapper needs a renderer in a vtkOpenGLRenderWindow.");
    return;
  }
  int major = 0, minor = 0;
  win->GetOpenGLVersion(major, minor);
  if (major * 10 + minor < 32)
  {
    vtkErrorMacro("vtkPreIntegratedVolumeMapper needs OpenGL 3.2 or later; the context has "
      << major << "." << minor << ".");
    return;
  }
  if (in.Window != win)
  {
    if (in.Window)
    {
      // Moved to another window: free everything in the old context first.
      this->ReleaseGraphicsResources(in.Window);
      win->MakeCurrent();
    }
    in.Release(win); // drop stale handles from a window that is gone
    in.Window = win;
  }

  // --- Input ----------------------------------------------------------------
  if (this->GetNumberOfInputConnections(0) < 1)
  {
    vtkErrorMacro("No input: call SetInputConnection or SetInputData first.");
    return;
  }
  this->GetInputAlgorithm()->Update();
  vtkImageData* input = vtkImageData::SafeDownCast(this->GetInput());
  if (!input)
  {
    vtkErrorMacro("The input is not a vtkImageData.");
    return;
  }
  int cellFlag = 0;
  vtkDataArray* scalars = vtkAbstractMapper::GetScalars(input, this->ScalarMode,
    this->ArrayAccessMode, this->ArrayId, this->ArrayName, cellFlag);
  if (!scalars || (cellFlag != 0 && cellFlag != 1))
  {
    vtkErrorMacro("The input has no scalars to render (point or cell data).");
    return;
  }
  if (scalars->GetNumberOfComponents() != 1)
  {
    vtkErrorMacro("Only single-component scalars are supported; the array '"
      << (scalars->GetName() ? scalars->GetName() : "") << "' has "
      << scalars->GetNumberOfComponents() << " components (extract one, e.g. with "
      << "vtkImageExtractComponents).");
    return;
  }
  int extent[6];
  input->GetExtent(extent);
  int texDims[3];
  for (int k = 0; k < 3; ++k)
  {
    const int n = extent[2 * k + 1] - extent[2 * k] + 1;
    texDims[k] = cellFlag ? std::max(n - 1, 1) : n;
    if (n < 1)
    {
      vtkErrorMacro("The input is empty.");
      return;
    }
  }
  if (scalars->GetNumberOfTuples() !=
    static_cast<vtkIdType>(texDims[0]) * texDims[1] * texDims[2])
  {
    vtkErrorMacro("The scalars do not match the image extent.");
    return;
  }
  const int maxSize = vtkTextureObject::GetMaximumTextureSize3D(win);
  if (maxSize > 0 && (texDims[0] > maxSize || texDims[1] > maxSize || texDims[2] > maxSize))
  {
    vtkErrorMacro("The volume (" << texDims[0] << " x " << texDims[1] << " x " << texDims[2]
                                 << ") exceeds GL_MAX_3D_TEXTURE_SIZE (" << maxSize
                                 << "); resample it (e.g. vtkImageResample).");
    return;
  }
  vtkVolumeProperty* property = vol->GetProperty();
  if (!property || !property->GetScalarOpacity(0) || property->GetScalarOpacity(0)->GetSize() == 0)
  {
    vtkErrorMacro("The volume property has no scalar opacity transfer function.");
    return;
  }
  if (this->BlendMode != vtkVolumeMapper::COMPOSITE_BLEND)
  {
    in.WarnOnce(this, "Only the composite blend mode is supported; rendering composite.");
  }
  if (property->GetShade(0))
  {
    in.WarnOnce(this, "Shading is not supported and is ignored.");
  }
  if (property->HasGradientOpacity(0) && !property->GetDisableGradientOpacity(0))
  {
    in.WarnOnce(this, "Gradient opacity is not supported and is ignored.");
  }

  win->MakeCurrent();
  if (this->CheckGLErrors)
  {
    while (glGetError() != GL_NO_ERROR)
    {
    }
  }

  // --- Volume texture: uploaded when the scalars or their layout change ------------
  const bool sameVolume = in.Volume.GetTexture() && in.Volume.GetTexture()->GetHandle() &&
    in.UploadedArray == scalars && scalars->GetMTime() <= in.UploadTime.GetMTime() &&
    std::equal(texDims, texDims + 3, in.UploadedDims);
  if (!sameVolume)
  {
    std::string error;
    bool converted = false;
    in.UploadedArray = nullptr;
    if (!in.Volume.Upload(win, scalars, texDims, error, converted))
    {
      vtkErrorMacro("Cannot render the volume: " << error << ".");
      return;
    }
    if (converted)
    {
      vtkWarningMacro("Scalars of type " << scalars->GetDataTypeAsString()
                                         << " are converted to float for rendering.");
    }
    ++this->VolumeUploadCount;
    in.UploadedArray = scalars;
    std::copy(texDims, texDims + 3, in.UploadedDims);
    in.UploadTime.Modified();

    // The table filter sees the data's type and range through a two-point image.
    const double* r = in.Volume.GetScalarRange();
    const bool flat = !(r[1] > r[0]);
    const int proxyType = flat ? VTK_FLOAT : in.Volume.GetTextureScalarType();
    vtkSmartPointer<vtkDataArray> pr;
    pr.TakeReference(vtkDataArray::CreateDataArray(proxyType));
    pr->SetNumberOfTuples(2);
    pr->SetTuple1(0, flat ? r[0] - 0.5 : r[0]);
    pr->SetTuple1(1, flat ? r[1] + 0.5 : r[1]);
    in.RangeProxy->SetDimensions(2, 1, 1);
    in.RangeProxy->GetPointData()->SetScalars(pr);
    in.RangeProxy->Modified();
  }

  // --- Geometry: index space -> world -> eye ------------------------------------
  vtkNew<vtkMatrix4x4> indexToWorld;
  vtkMatrix4x4::Multiply4x4(vol->GetMatrix(), input->GetIndexToPhysicalMatrix(), indexToWorld);

  vtkMatrix4x4 *wcvcT = nullptr, *vcdcT = nullptr, *wcdcT = nullptr;
  vtkMatrix3x3* normT = nullptr;
  vtkCamera* cam = ren->GetActiveCamera();
  vtkOpenGLCamera* glCam = vtkOpenGLCamera::SafeDownCast(cam);
  vtkNew<vtkMatrix4x4> worldToEye, eyeToClip;
  if (glCam)
  {
    // The matrices VTK draws the opaque geometry with (stored transposed for OpenGL).
    glCam->GetKeyMatrices(ren, wcvcT, normT, vcdcT, wcdcT);
    vtkMatrix4x4::Transpose(wcvcT, worldToEye);
    vtkMatrix4x4::Transpose(vcdcT, eyeToClip);
  }
  else
  {
    worldToEye->DeepCopy(cam->GetModelViewTransformMatrix());
    eyeToClip->DeepCopy(cam->GetProjectionTransformMatrix(ren->GetTiledAspectRatio(), -1, 1));
  }
  const bool perspective = !cam->GetParallelProjection();
  vtkNew<vtkMatrix4x4> indexToEye;
  vtkMatrix4x4::Multiply4x4(worldToEye, indexToWorld, indexToEye);

  // Sample distance: automatic = the smallest voxel edge in world units.
  double baseDistance = this->SampleDistance;
  if (!(baseDistance > 0.0))
  {
    baseDistance = VTK_DOUBLE_MAX;
    for (int k = 0; k < 3; ++k)
    {
      if (extent[2 * k + 1] > extent[2 * k])
      {
        const double len = std::sqrt(indexToWorld->GetElement(0, k) * indexToWorld->GetElement(0, k) +
          indexToWorld->GetElement(1, k) * indexToWorld->GetElement(1, k) +
          indexToWorld->GetElement(2, k) * indexToWorld->GetElement(2, k));
        if (len > 0.0)
        {
          baseDistance = std::min(baseDistance, len);
        }
      }
    }
    if (baseDistance == VTK_DOUBLE_MAX)
    {
      baseDistance = 1.0;
    }
  }

  // The box (index space): the points' extent, or the cells'; a one-sample-thick axis
  // gets a slab one voxel thick around it. Texture coordinate = (i - e0 + o) / n.
  double boxLo[3], boxHi[3], tcOffset[3];
  for (int k = 0; k < 3; ++k)
  {
    const int e0 = extent[2 * k], e1 = extent[2 * k + 1];
    if (e1 > e0)
    {
      boxLo[k] = e0;
      boxHi[k] = e1;
      tcOffset[k] = cellFlag ? 0.0 : 0.5;
    }
    else
    {
      boxLo[k] = e0 - 0.5;
      boxHi[k] = e0 + 0.5;
      tcOffset[k] = 0.5;
    }
  }
  if (this->Cropping)
  {
    if (this->CroppingRegionFlags != VTK_CROP_SUBVOLUME)
    {
      in.WarnOnce(this, "Only the VTK_CROP_SUBVOLUME cropping flags are supported; other "
                        "cropping region flags are ignored.");
    }
    else
    {
      // Cropping planes are in data (physical) coordinates; map their corners to index
      // space. Exact for axis-aligned direction matrices.
      vtkMatrix3x3* dir = input->GetDirectionMatrix();
      bool axisAligned = true;
      for (int r = 0; r < 3; ++r)
      {
        int nonZero = 0;
        for (int c = 0; c < 3; ++c)
        {
          nonZero += dir->GetElement(r, c) != 0.0;
        }
        axisAligned = axisAligned && nonZero == 1;
      }
      if (!axisAligned)
      {
        in.WarnOnce(this, "Cropping is ignored for images with a rotated direction matrix.");
      }
      else
      {
        const double* p = this->CroppingRegionPlanes;
        double a[3], b[3];
        input->TransformPhysicalPointToContinuousIndex(p[0], p[2], p[4], a);
        input->TransformPhysicalPointToContinuousIndex(p[1], p[3], p[5], b);
        for (int k = 0; k < 3; ++k)
        {
          boxLo[k] = std::max(boxLo[k], std::min(a[k], b[k]));
          boxHi[k] = std::min(boxHi[k], std::max(a[k], b[k]));
        }
      }
    }
  }
  if (!(boxHi[0] > boxLo[0] && boxHi[1] > boxLo[1] && boxHi[2] > boxLo[2]))
  {
    return; // cropped away
  }

  double corners[8][3];
  for (int c = 0; c < 8; ++c)
  {
    const double p[4] = { (c & 1) ? boxHi[0] : boxLo[0], (c & 2) ? boxHi[1] : boxLo[1],
      (c & 4) ? boxHi[2] : boxLo[2], 1.0 };
    double e[4];
    indexToEye->MultiplyPoint(p, e);
    for (int k = 0; k < 3; ++k)
    {
      corners[c][k] = e[k] / e[3];
    }
  }

  // Eye z of the near and far planes (window depth 0 and 1).
  const double A = eyeToClip->GetElement(2, 2);
  const double B = eyeToClip->GetElement(2, 3);
  double zNear, zFar;
  if (perspective)
  {
    zNear = B / (1.0 - A);
    zFar = -B / (1.0 + A);
  }
  else
  {
    zNear = (-1.0 - B) / A;
    zFar = (1.0 - B) / A;
  }
  // Just behind the near plane, so that the near cross section is not clipped.
  const double zCut = zNear - std::max(1e-3 * std::abs(zNear - zFar), 1e-6 * std::abs(zNear));

  // --- Level of detail (AutoAdjustSampleDistances) ------------------------------
  int level = 0;
  if (this->AutoAdjustSampleDistances && vol->GetAllocatedRenderTime() < 1.0 &&
    in.FullQualitySeconds > 0.0)
  {
    const double allowed = vol->GetAllocatedRenderTime();
    while (level < MaximumLODLevel && in.FullQualitySeconds / (1 << level) > allowed)
    {
      ++level;
    }
  }
  double d = baseDistance * (1 << level);
  {
    double zMin, zMax;
    vtkPreIntegrationSlicer::ZRange(corners, zMin, zMax);
    if ((zMax - zMin) / d > MaximumSlices)
    {
      d = (zMax - zMin) / MaximumSlices;
      in.WarnOnce(this, "The sample distance gives too many slices; it is raised.");
    }
  }
  this->EffectiveSampleDistance = d;

  // --- Table texture ----------------------------------------------------------
  vtkPreIntegrationTable* table = in.Table;
  if (table->GetVolumeProperty() != property)
  {
    table->SetVolumeProperty(property);
  }
  TableKey key;
  key.Property = property;
  key.PropertyMTime = property->GetMTime();
  key.ProxyMTime = in.RangeProxy->GetMTime();
  key.Method = table->GetMethod();
  key.TableSize = table->GetTableSize();
  key.UseInputRange = table->GetUseInputScalarRange();
  table->GetScalarRange(key.Range);
  const int mode = this->ClassificationMode;
  // Drop tables made for other transfer functions or ranges.
  for (auto it = in.Tables.begin(); it != in.Tables.end();)
  {
    if (!(it->Key == key))
    {
      it->Texture->ReleaseGraphicsResources(win);
      it = in.Tables.erase(it);
    }
    else
    {
      ++it;
    }
  }
  TableEntry* entry = nullptr;
  for (auto& t : in.Tables)
  {
    if (t.Mode == mode && t.Distance == d && t.Texture->GetHandle())
    {
      entry = &t;
    }
  }
  if (!entry)
  {
    table->SetSampleDistance(d);
    table->Update();
    vtkImageData* out = table->GetOutput();
    vtkFloatArray* values =
      out ? vtkFloatArray::SafeDownCast(out->GetPointData()->GetScalars()) : nullptr;
    int tdims[3] = { 0, 0, 0 };
    if (out)
    {
      out->GetDimensions(tdims);
    }
    if (!values || values->GetNumberOfComponents() != 4 || tdims[0] < 2 ||
      tdims[0] != tdims[1])
    {
      vtkErrorMacro("The pre-integration table could not be computed.");
      return;
    }
    const int n = tdims[0];
    TableEntry t;
    t.Key = key;
    t.Distance = d;
    t.Mode = mode;
    t.Size = n;
    t.Range[0] = out->GetOrigin()[0];
    t.Range[1] = out->GetOrigin()[0] + out->GetSpacing()[0] * (n - 1);
    t.Texture = vtkSmartPointer<vtkTextureObject>::New();
    t.Texture->SetContext(win);
    t.Texture->SetWrapS(vtkTextureObject::ClampToEdge);
    t.Texture->SetWrapT(vtkTextureObject::ClampToEdge);
    t.Texture->SetMinificationFilter(vtkTextureObject::Linear);
    t.Texture->SetMagnificationFilter(vtkTextureObject::Linear);
    t.Texture->SetInternalFormat(GL_RGBA32F);
    t.Texture->SetFormat(GL_RGBA);
    t.Texture->SetDataType(GL_FLOAT);
    bool ok;
    if (mode == PreIntegrated)
    {
      ok = t.Texture->Create2DFromRaw(n, n, 4, VTK_FLOAT, values->GetPointer(0));
    }
    else
    {
      // Post-classification uses the table's diagonal: the slab of constant scalar,
      // VTK's opacity-corrected transfer function.
      std::vector<float> diag(4 * static_cast<size_t>(n));
      for (int i = 0; i < n; ++i)
      {
        const float* e = values->GetPointer(4 * (static_cast<vtkIdType>(i) * n + i));
        std::copy(e, e + 4, diag.data() + 4 * i);
      }
      ok = t.Texture->Create2DFromRaw(n, 1, 4, VTK_FLOAT, diag.data());
    }
    if (!ok)
    {
      vtkErrorMacro("Could not create the table texture.");
      return;
    }
    ++this->TableUploadCount;
    in.Tables.push_back(t);
    entry = &in.Tables.back();
  }

  // --- Slice and entry geometry ---------------------------------------------------
  in.Vertices.clear();
  double zTop = 0.0;
  const int slices = vtkPreIntegrationSlicer::BuildSlices(corners, d, zCut, in.Vertices, zTop);
  const int sliceVerts = static_cast<int>(in.Vertices.size() / 3);
  const int entryVerts =
    vtkPreIntegrationSlicer::BuildEntry(corners, perspective, zCut, in.Vertices);
  if (sliceVerts + entryVerts == 0)
  {
    return; // behind the camera or outside the clipping range
  }

  // Clipping planes, world -> texture coordinates (a plane is kept where >= 0).
  vtkNew<vtkMatrix4x4> indexToTex;
  for (int k = 0; k < 3; ++k)
  {
    indexToTex->SetElement(k, k, 1.0 / texDims[k]);
    indexToTex->SetElement(k, 3, (tcOffset[k] - extent[2 * k]) / texDims[k]);
  }
  vtkNew<vtkMatrix4x4> texToIndex, texToWorld;
  vtkMatrix4x4::Invert(indexToTex, texToIndex);
  vtkMatrix4x4::Multiply4x4(indexToWorld, texToIndex, texToWorld);
  std::vector<float> clipPlanes;
  if (this->ClippingPlanes)
  {
    const int np = this->ClippingPlanes->GetNumberOfItems();
    if (np > MaximumClippingPlanes)
    {
      in.WarnOnce(this, "Only the first 6 clipping planes are used.");
    }
    for (int i = 0; i < std::min(np, MaximumClippingPlanes); ++i)
    {
      vtkPlane* plane = this->ClippingPlanes->GetItem(i);
      double n[3], o[3];
      plane->GetNormal(n);
      plane->GetOrigin(o);
      const double pw[4] = { n[0], n[1], n[2], -vtkMath::Dot(n, o) };
      // plane_tex = texToWorld^T * plane_world
      for (int c = 0; c < 4; ++c)
      {
        double s = 0.0;
        for (int r = 0; r < 4; ++r)
        {
          s += texToWorld->GetElement(r, c) * pw[r];
        }
        clipPlanes.push_back(static_cast<float>(s));
      }
    }
  }
  const int numClip = static_cast<int>(clipPlanes.size() / 4);

  vtkNew<vtkMatrix4x4> eyeToTex;
  {
    vtkNew<vtkMatrix4x4> eyeToIndex;
    vtkMatrix4x4::Invert(indexToEye, eyeToIndex);
    vtkMatrix4x4::Multiply4x4(indexToTex, eyeToIndex, eyeToTex);
  }
  float projection[16], eyeToTexture[16];
  ToColumnMajor(eyeToClip, projection);
  ToColumnMajor(eyeToTex, eyeToTexture);
  const float texBoxLo[3] = { static_cast<float>((boxLo[0] - extent[0] + tcOffset[0]) / texDims[0]),
    static_cast<float>((boxLo[1] - extent[2] + tcOffset[1]) / texDims[1]),
    static_cast<float>((boxLo[2] - extent[4] + tcOffset[2]) / texDims[2]) };
  const float texBoxHi[3] = { static_cast<float>((boxHi[0] - extent[0] + tcOffset[0]) / texDims[0]),
    static_cast<float>((boxHi[1] - extent[2] + tcOffset[1]) / texDims[1]),
    static_cast<float>((boxHi[2] - extent[4] + tcOffset[2]) / texDims[2]) };
  // Table coordinate of a texel value v: ((v * scale - lo) / (hi - lo)) (N-1)/N + 0.5/N.
  const double n = entry->Size;
  const double width = entry->Range[1] - entry->Range[0];
  const float scaleBias[2] = { static_cast<float>(
                                 in.Volume.GetValueScale() * (n - 1) / (n * width)),
    static_cast<float>(-entry->Range[0] * (n - 1) / (n * width) + 0.5 / n) };
  const float depthToEye[2] = { static_cast<float>(A), static_cast<float>(B) };

  int vpW, vpH, vpX, vpY;
  ren->GetTiledSizeAndOrigin(&vpW, &vpH, &vpX, &vpY);
  const float viewportOrigin[2] = { static_cast<float>(vpX), static_cast<float>(vpY) };

  // --- Draw ---------------------------------------------------------------------
  const bool timing = this->AutoAdjustSampleDistances != 0;
  vtkNew<vtkTimerLog> timer;
  if (timing)
  {
    glFinish(); // time our draw only
    timer->StartTimer();
  }

  std::string error;
  if (!in.Depth.Capture(win, vpX, vpY, vpW, vpH, error))
  {
    vtkErrorMacro("Cannot read the depth buffer: " << error << ".");
    return;
  }
  if (!in.VBO->Upload(in.Vertices, vtkOpenGLBufferObject::ArrayBuffer))
  {
    vtkErrorMacro("Could not upload the slice geometry.");
    return;
  }

  vtkOpenGLState* state = win->GetState();
  vtkOpenGLState::ScopedglEnableDisable blendSaver(state, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable depthTestSaver(state, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable cullSaver(state, GL_CULL_FACE);
  vtkOpenGLState::ScopedglBlendFuncSeparate blendFuncSaver(state);
  vtkOpenGLState::ScopedglDepthMask depthMaskSaver(state);
  vtkOpenGLState::ScopedglDepthFunc depthFuncSaver(state);
  state->vtkglEnable(GL_BLEND);
  state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  state->vtkglEnable(GL_DEPTH_TEST);
  state->vtkglDepthFunc(GL_LEQUAL);
  state->vtkglDepthMask(GL_FALSE);
  state->vtkglDisable(GL_CULL_FACE);

  vtkTextureObject* volumeTex = in.Volume.GetTexture();
  const int filter = property->GetInterpolationType() == VTK_NEAREST_INTERPOLATION
    ? vtkTextureObject::Nearest
    : vtkTextureObject::Linear;
  volumeTex->SetMinificationFilter(filter);
  volumeTex->SetMagnificationFilter(filter);
  volumeTex->Activate();
  entry->Texture->Activate();
  in.Depth.GetTexture()->Activate();

  const bool preIntegrated = mode == PreIntegrated;
  for (int pass = 0; pass < 2; ++pass)
  {
    const bool slicePass = pass == 0;
    const int first = slicePass ? 0 : sliceVerts;
    const int count = slicePass ? sliceVerts : entryVerts;
    if (count == 0)
    {
      continue;
    }
    const std::string vs = vtkInternals::ShaderSource(
      vtkPreIntegratedVolumeMapperVS, slicePass, perspective, preIntegrated, numClip);
    const std::string fs = vtkInternals::ShaderSource(
      vtkPreIntegratedVolumeMapperFS, slicePass, perspective, preIntegrated, numClip);
    vtkShaderProgram* program =
      win->GetShaderCache()->ReadyShaderProgram(vs.c_str(), fs.c_str(), "");
    if (!program)
    {
      vtkErrorMacro("Could not compile the volume shaders.");
      break;
    }
    vtkOpenGLVertexArrayObject* vao = slicePass ? in.SliceVAO.Get() : in.EntryVAO.Get();
    vao->Bind();
    if (!vao->AddAttributeArray(
          program, in.VBO, "vertexEC", 0, 3 * sizeof(float), VTK_FLOAT, 3, false))
    {
      vtkErrorMacro("Could not bind the slice vertices.");
      vao->Release();
      break;
    }
    program->SetUniformMatrix4x4("projection", projection);
    program->SetUniformMatrix4x4("eyeToTexture", eyeToTexture);
    program->SetUniformf("sampleDistance", static_cast<float>(d));
    program->SetUniformi("volumeTex", volumeTex->GetTextureUnit());
    program->SetUniformi("tableTex", entry->Texture->GetTextureUnit());
    program->SetUniformi("depthTex", in.Depth.GetTexture()->GetTextureUnit());
    program->SetUniform2f("scalarScaleBias", scaleBias);
    program->SetUniform3f("boxLo", texBoxLo);
    program->SetUniform3f("boxHi", texBoxHi);
    program->SetUniform2f("viewportOrigin", viewportOrigin);
    program->SetUniform2f("depthToEye", depthToEye);
    if (!slicePass)
    {
      program->SetUniformf("sliceTop", static_cast<float>(zTop));
    }
    if (numClip > 0)
    {
      program->SetUniform4fv("clipPlanes", numClip, clipPlanes.data());
    }
    glDrawArrays(GL_TRIANGLES, first, count);
    vao->Release();
  }

  in.Depth.GetTexture()->Deactivate();
  entry->Texture->Deactivate();
  volumeTex->Deactivate();
  this->LastNumberOfSlices = slices;

  if (timing)
  {
    glFinish();
    timer->StopTimer();
    const double seconds = timer->GetElapsedTime() * (1 << level);
    // Smooth the estimate of the full-quality time (frames vary with the view).
    in.FullQualitySeconds =
      in.FullQualitySeconds > 0.0 ? 0.5 * (in.FullQualitySeconds + seconds) : seconds;
  }

  if (this->CheckGLErrors)
  {
    for (GLenum e = glGetError(); e != GL_NO_ERROR; e = glGetError())
    {
      ++this->GLErrorCount;
      vtkErrorMacro("OpenGL error 0x" << std::hex << e << std::dec << " while rendering.");
    }
  }
}

//------------------------------------------------------------------------------
void vtkPreIntegratedVolumeMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ClassificationMode: " << this->GetClassificationModeAsString() << "\n";
  os << indent << "SampleDistance: " << this->SampleDistance << "\n";
  os << indent << "EffectiveSampleDistance: " << this->EffectiveSampleDistance << "\n";
  os << indent << "AutoAdjustSampleDistances: " << this->AutoAdjustSampleDistances << "\n";
  os << indent << "CheckGLErrors: " << this->CheckGLErrors << "\n";
  os << indent << "VolumeUploadCount: " << this->VolumeUploadCount << "\n";
  os << indent << "TableUploadCount: " << this->TableUploadCount << "\n";
  os << indent << "LastNumberOfSlices: " << this->LastNumberOfSlices << "\n";
  os << indent << "GLErrorCount: " << this->GLErrorCount << "\n";
  os << indent << "PreIntegrationTable: " << this->Internals->Table.Get() << "\n";
}
