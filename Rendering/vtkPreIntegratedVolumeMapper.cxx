#include "vtkPreIntegratedVolumeMapper.h"

#include "vtkPreIntegratedVolumeMapperFS.h"
#include "vtkPreIntegratedVolumeMapperVS.h"
#include "vtkPreIntegrationAbandon.h"
#include "vtkPreIntegrationAccumulationBuffer.h"
#include "vtkPreIntegrationBoundsFS.h"
#include "vtkPreIntegrationBoundsVS.h"
#include "vtkPreIntegrationBricks.h"
#include "vtkPreIntegrationDepthCopy.h"
#include "vtkPreIntegrationSlicer.h"
#include "vtkPreIntegrationTable.h"
#include "vtkPreIntegrationTableTextures.h"
#include "vtkPreIntegrationVolumeTexture.h"

#include "vtkActor2D.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLCamera.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"
#include "vtkPointData.h"
#include "vtkPropCollection.h"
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
#include <initializer_list>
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

// Column-major float copy of a (row-major) vtkMatrix4x4, for glUniformMatrix4fv.
void ToColumnMajor(const vtkMatrix4x4* m, float out[16])
{
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      out[c * 4 + r] = static_cast<float>(m->GetElement(r, c));
    }
  }
}

// Saves the stencil function, operations and write mask, restores them on destruction
// (vtkOpenGLState has no scoped saver for them).
class StencilSaver
{
public:
  StencilSaver(vtkOpenGLState* state, bool active)
    : State(active ? state : nullptr)
  {
    if (this->State)
    {
      glGetIntegerv(GL_STENCIL_FUNC, &this->Values[0]);
      glGetIntegerv(GL_STENCIL_REF, &this->Values[1]);
      glGetIntegerv(GL_STENCIL_VALUE_MASK, &this->Values[2]);
      glGetIntegerv(GL_STENCIL_FAIL, &this->Values[3]);
      glGetIntegerv(GL_STENCIL_PASS_DEPTH_FAIL, &this->Values[4]);
      glGetIntegerv(GL_STENCIL_PASS_DEPTH_PASS, &this->Values[5]);
      glGetIntegerv(GL_STENCIL_WRITEMASK, &this->Values[6]);
    }
  }
  ~StencilSaver()
  {
    if (this->State)
    {
      const GLint* v = this->Values;
      this->State->vtkglStencilFunc(v[0], v[1], static_cast<unsigned int>(v[2]));
      this->State->vtkglStencilOp(v[3], v[4], v[5]);
      this->State->vtkglStencilMask(static_cast<unsigned int>(v[6]));
    }
  }

private:
  vtkOpenGLState* State;
  GLint Values[7] = { 0, 0, 0, 0, 0, 0, 0 };
};

// Whether the property's gradient opacity would change the picture: VTK's own mappers
// create a default one (constant 1) when they query it, so only a function with some
// value other than 1 counts.
bool HasEffectiveGradientOpacity(vtkVolumeProperty* prop)
{
  if (!prop->HasGradientOpacity(0) || prop->GetDisableGradientOpacity(0))
  {
    return false;
  }
  vtkPiecewiseFunction* f = prop->GetStoredGradientOpacity(0);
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

// The validated input of a render.
struct InputInfo
{
  vtkImageData* Image = nullptr;
  vtkDataArray* Scalars = nullptr;
  bool Cells = false;
  int Extent[6] = { 0, 0, 0, 0, 0, 0 };
  int TextureSize[3] = { 0, 0, 0 };
  vtkVolumeProperty* Property = nullptr;
};

// Everything a frame's draw needs, computed on the CPU.
struct Frame
{
  bool Perspective = true;
  double Corners[8][3];  // the box's corners in eye coordinates
  double ZCut = 0.0;     // eye z just behind the near plane
  double ZFar = 0.0;     // eye z of the far plane
  double DepthA = 0.0;   // projection terms: window depth -> eye z
  double DepthB = 0.0;
  double Distance = 1.0; // slice spacing (eye = world units)
  int Level = 0;         // Distance = 2^Level times the full-quality spacing
  float Projection[16];
  float EyeToTexture[16];
  float BoxLo[3];
  float BoxHi[3];
  std::vector<float> ClipPlanes; // 4 floats per plane, texture coordinates
  int Viewport[4] = { 0, 0, 0, 0 }; // x, y, w, h
  bool UseDepth = true;             // opaque geometry may be in the depth buffer
  double BoxLoIndex[3];             // the (cropped) box in index coordinates
  double BoxHiIndex[3];
  vtkNew<vtkMatrix4x4> IndexToEye;
};
}

class vtkPreIntegratedVolumeMapper::vtkInternals
{
public:
  vtkNew<vtkPreIntegrationTable> Table;
  vtkNew<vtkImageData> RangeProxy; // two points [lo, hi] in the texture's type
  vtkPreIntegrationVolumeTexture Volume;
  vtkPreIntegrationTableTextures Tables;
  vtkPreIntegrationDepthCopy Depth;
  vtkPreIntegrationAccumulationBuffer Accumulation;
  vtkPreIntegrationBricks Bricks;
  std::vector<std::array<double, 24>> SubBox; // the part of the box sliced, eye space
  std::vector<std::array<int, 3>> Planes;     // per slice: m, first vertex, vertex count
  vtkWeakPointer<vtkOpenGLRenderWindow> Window; // the context holding our GL objects
  bool HasGLObjects = false;                    // made in Window since the last release
  vtkSmartPointer<vtkCallbackCommand> WindowObserver; // DeleteEvent of Window
  unsigned long WindowObserverTag = 0;

  // What the volume texture holds.
  vtkDataArray* UploadedArray = nullptr;
  int UploadedSize[3] = { 0, 0, 0 };
  bool UploadedPromoted = false;
  vtkTimeStamp UploadTime;

  vtkSmartPointer<vtkOpenGLBufferObject> VBO;
  vtkSmartPointer<vtkOpenGLVertexArrayObject> SliceVAO;
  vtkSmartPointer<vtkOpenGLVertexArrayObject> EntryVAO;
  vtkSmartPointer<vtkOpenGLVertexArrayObject> ExitVAO;
  vtkShaderProgram* Programs[3] = { nullptr, nullptr, nullptr }; // of the VAOs' set up
  std::vector<float> Vertices;

  // Empty-space bounds: the visible bricks' boundary surface (index coordinates), uploaded
  // when the visible set or the box changes.
  vtkSmartPointer<vtkOpenGLBufferObject> SurfaceVBO;
  vtkSmartPointer<vtkOpenGLVertexArrayObject> SurfaceVAO;
  vtkShaderProgram* SurfaceProgram = nullptr; // the VAO's set up
  std::vector<float> SurfaceVertices;
  std::array<double, 12> SurfaceKey; // e0, box lo, box hi the surface was built for
  bool SurfaceUploaded = false;

  // AutoAdjustSampleDistances: estimated full-quality draw time in seconds.
  double FullQualitySeconds = -1.0;

  std::set<std::string> Warned;

  void WarnOnce(vtkPreIntegratedVolumeMapper* self, const std::string& msg)
  {
    if (this->Warned.insert(msg).second)
    {
      vtkWarningWithObjectMacro(self, << msg);
    }
  }

  vtkInternals() { this->NewBuffers(); }

  // Fresh vertex buffers and arrays.
  void NewBuffers()
  {
    this->VBO = vtkSmartPointer<vtkOpenGLBufferObject>::New();
    this->SliceVAO = vtkSmartPointer<vtkOpenGLVertexArrayObject>::New();
    this->EntryVAO = vtkSmartPointer<vtkOpenGLVertexArrayObject>::New();
    this->ExitVAO = vtkSmartPointer<vtkOpenGLVertexArrayObject>::New();
    this->Programs[0] = this->Programs[1] = this->Programs[2] = nullptr;
    this->SurfaceVBO = vtkSmartPointer<vtkOpenGLBufferObject>::New();
    this->SurfaceVAO = vtkSmartPointer<vtkOpenGLVertexArrayObject>::New();
    this->SurfaceProgram = nullptr;
    this->SurfaceUploaded = false;
  }

  void Release(vtkWindow* w)
  {
    this->Volume.ReleaseGraphicsResources(w);
    this->Depth.ReleaseGraphicsResources(w);
    this->Accumulation.ReleaseGraphicsResources(w);
    this->Tables.ReleaseGraphicsResources(w);
    this->VBO->ReleaseGraphicsResources();
    this->SliceVAO->ReleaseGraphicsResources();
    this->EntryVAO->ReleaseGraphicsResources();
    this->ExitVAO->ReleaseGraphicsResources();
    this->Programs[0] = this->Programs[1] = this->Programs[2] = nullptr;
    this->SurfaceVBO->ReleaseGraphicsResources();
    this->SurfaceVAO->ReleaseGraphicsResources();
    this->SurfaceProgram = nullptr;
    this->SurfaceUploaded = false;
    this->FramebufferFetch = -1;
    this->StencilExport = -1;
    this->UploadedArray = nullptr;
    this->HasGLObjects = false;
  }

  // Forgets every GL object without a GL call: their window's context is gone (and their
  // names with it, which by now may be another window's). The wrappers that would delete
  // names in the current context anyway are kept forever (vtkPreIntegrationAbandon).
  void Drop()
  {
    this->Volume.Drop();
    this->Tables.Drop();
    this->Depth.Drop();
    this->Accumulation.Drop();
    for (vtkObject* o : std::initializer_list<vtkObject*>{ this->VBO, this->SliceVAO,
           this->EntryVAO, this->ExitVAO, this->SurfaceVBO, this->SurfaceVAO })
    {
      vtkPreIntegrationAbandon(o);
    }
    this->NewBuffers();
    this->FramebufferFetch = -1;
    this->StencilExport = -1;
    this->UploadedArray = nullptr;
    this->HasGLObjects = false;
  }

  // The window our GL objects live in is watched: when it is about to be deleted (its
  // context still alive) they are released there, even if this mapper is not in any of
  // its renderers any more (vtkRenderWindow::Finalize releases only the props it holds).
  void Watch(vtkPreIntegratedVolumeMapper* self, vtkOpenGLRenderWindow* win)
  {
    this->WindowObserver = vtkSmartPointer<vtkCallbackCommand>::New();
    this->WindowObserver->SetClientData(self);
    this->WindowObserver->SetCallback(
      [](vtkObject* caller, unsigned long, void* clientData, void*)
      {
        static_cast<vtkPreIntegratedVolumeMapper*>(clientData)->ReleaseGraphicsResources(
          static_cast<vtkWindow*>(caller));
      });
    this->WindowObserverTag = win->AddObserver(vtkCommand::DeleteEvent, this->WindowObserver);
  }

  void Unwatch()
  {
    if (this->Window && this->WindowObserver)
    {
      this->Window->RemoveObserver(this->WindowObserverTag);
    }
    this->WindowObserver = nullptr;
  }

  bool ValidateInput(vtkPreIntegratedVolumeMapper* self, vtkOpenGLRenderWindow* win,
    vtkVolume* vol, InputInfo& info);
  bool UpdateVolume(vtkPreIntegratedVolumeMapper* self, vtkOpenGLRenderWindow* win,
    const InputInfo& info);
  bool SetupFrame(vtkPreIntegratedVolumeMapper* self, vtkRenderer* ren, vtkVolume* vol,
    const InputInfo& info, Frame& frame);
  void Draw(vtkPreIntegratedVolumeMapper* self, vtkOpenGLRenderWindow* win,
    const InputInfo& info, const Frame& frame,
    const vtkPreIntegrationTableTextures::Entry& table);
  // The empty-space bounds into the depth/stencil attachment (bound and cleared).
  bool DrawBounds(vtkPreIntegratedVolumeMapper* self, vtkOpenGLRenderWindow* win,
    const Frame& frame, double zTop, bool nearBound, bool farBound);
  int GroupSize = 1; // slices per stencil group

  // Whether the context offers what the back-sample reuse needs, and what the
  // empty-space bounds need (asked once per window).
  int FramebufferFetch = -1;
  int StencilExport = -1;
  void QueryExtensions()
  {
    bool fetch = false, location = false, stencil = false, early = false;
    GLint n = 0;
    glGetIntegerv(GL_NUM_EXTENSIONS, &n);
    for (GLint i = 0; i < n; ++i)
    {
      const char* e = reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, i));
      const std::string name = e ? e : "";
      fetch = fetch || name == "GL_EXT_shader_framebuffer_fetch";
      location = location || name == "GL_ARB_explicit_attrib_location";
      stencil = stencil || name == "GL_ARB_shader_stencil_export";
      early = early || name == "GL_ARB_shader_image_load_store";
    }
    this->FramebufferFetch = fetch && location ? 1 : 0;
    this->StencilExport = stencil && early ? 1 : 0;
  }
  bool SupportsFramebufferFetch()
  {
    if (this->FramebufferFetch < 0)
    {
      this->QueryExtensions();
    }
    return this->FramebufferFetch == 1;
  }
  bool SupportsBounds()
  {
    if (this->StencilExport < 0)
    {
      this->QueryExtensions();
    }
    return this->StencilExport == 1;
  }

  enum Pass
  {
    SlicePass = 0,
    EntryPass = 1,
    ExitPass = 2
  };

  static std::string ShaderSource(const char* source, int pass, const Frame& frame,
    bool preIntegrated, bool reuse, int samplesPerSlab, bool earlyTests = false)
  {
    std::ostringstream defs;
    defs << "#define SAMPLES_PER_SLAB " << (preIntegrated ? samplesPerSlab : 1) << "\n";
    if (earlyTests && pass == SlicePass)
    {
      defs << "#define EARLY_TESTS\n";
    }
    if (reuse && pass == SlicePass)
    {
      defs << "#define REUSE_BACK_SAMPLES\n";
    }
    if (pass == SlicePass)
    {
      defs << "#define SLICE_PASS\n";
    }
    if (pass == ExitPass)
    {
      defs << "#define EXIT_PASS\n";
    }
    if (frame.Perspective)
    {
      defs << "#define PERSPECTIVE\n";
    }
    if (preIntegrated)
    {
      defs << "#define PREINTEGRATED\n";
    }
    if (frame.UseDepth)
    {
      defs << "#define OPAQUE_DEPTH\n";
    }
    defs << "#define NUMBER_OF_CLIP_PLANES " << frame.ClipPlanes.size() / 4 << "\n";
    std::string s = source;
    vtkShaderProgram::Substitute(s, "//VTK::PreIntegration::Defines", defs.str());
    return s;
  }
};

//------------------------------------------------------------------------------
bool vtkPreIntegratedVolumeMapper::vtkInternals::ValidateInput(
  vtkPreIntegratedVolumeMapper* self, vtkOpenGLRenderWindow* win, vtkVolume* vol, InputInfo& info)
{
  if (self->GetNumberOfInputConnections(0) < 1)
  {
    vtkErrorWithObjectMacro(self, "No input: call SetInputConnection or SetInputData first.");
    return false;
  }
  self->GetInputAlgorithm()->Update();
  info.Image = vtkImageData::SafeDownCast(self->GetInput());
  if (!info.Image)
  {
    vtkErrorWithObjectMacro(self, "The input is not a vtkImageData.");
    return false;
  }
  int cellFlag = 0;
  info.Scalars = vtkAbstractMapper::GetScalars(info.Image, self->ScalarMode,
    self->ArrayAccessMode, self->ArrayId, self->ArrayName, cellFlag);
  if (!info.Scalars || (cellFlag != 0 && cellFlag != 1))
  {
    vtkErrorWithObjectMacro(self, "The input has no scalars to render (point or cell data).");
    return false;
  }
  info.Cells = cellFlag == 1;
  if (info.Scalars->GetNumberOfComponents() != 1)
  {
    vtkErrorWithObjectMacro(self,
      "Only single-component scalars are supported; the array '"
        << (info.Scalars->GetName() ? info.Scalars->GetName() : "") << "' has "
        << info.Scalars->GetNumberOfComponents()
        << " components (extract one, e.g. with vtkImageExtractComponents).");
    return false;
  }
  info.Image->GetExtent(info.Extent);
  for (int k = 0; k < 3; ++k)
  {
    const int n = info.Extent[2 * k + 1] - info.Extent[2 * k] + 1;
    if (n < 1)
    {
      vtkErrorWithObjectMacro(self, "The input is empty.");
      return false;
    }
    info.TextureSize[k] = info.Cells ? std::max(n - 1, 1) : n;
  }
  const vtkIdType count =
    static_cast<vtkIdType>(info.TextureSize[0]) * info.TextureSize[1] * info.TextureSize[2];
  if (info.Scalars->GetNumberOfTuples() != count)
  {
    vtkErrorWithObjectMacro(self, "The scalars do not match the image extent.");
    return false;
  }
  const int maxSize = vtkTextureObject::GetMaximumTextureSize3D(win);
  if (maxSize > 0 &&
    *std::max_element(info.TextureSize, info.TextureSize + 3) > maxSize)
  {
    vtkErrorWithObjectMacro(self,
      "The volume (" << info.TextureSize[0] << " x " << info.TextureSize[1] << " x "
                     << info.TextureSize[2] << ") exceeds GL_MAX_3D_TEXTURE_SIZE (" << maxSize
                     << "); resample it (e.g. with vtkImageResample).");
    return false;
  }
  info.Property = vol->GetProperty();
  vtkPiecewiseFunction* opacity = info.Property->GetScalarOpacity(0);
  if (!opacity || opacity->GetSize() == 0)
  {
    vtkErrorWithObjectMacro(self, "The volume property has no scalar opacity points.");
    return false;
  }
  if (self->BlendMode != vtkVolumeMapper::COMPOSITE_BLEND)
  {
    this->WarnOnce(self, "Only the composite blend mode is supported; rendering composite.");
  }
  if (info.Property->GetShade(0))
  {
    this->WarnOnce(self, "Shading is not supported and is ignored.");
  }
  if (HasEffectiveGradientOpacity(info.Property))
  {
    this->WarnOnce(self, "Gradient opacity is not supported and is ignored.");
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkPreIntegratedVolumeMapper::vtkInternals::UpdateVolume(
  vtkPreIntegratedVolumeMapper* self, vtkOpenGLRenderWindow* win, const InputInfo& info)
{
  if (this->Volume.GetTexture() && this->Volume.GetTexture()->GetHandle() &&
    this->UploadedArray == info.Scalars &&
    info.Scalars->GetMTime() <= this->UploadTime.GetMTime() &&
    std::equal(info.TextureSize, info.TextureSize + 3, this->UploadedSize) &&
    this->UploadedPromoted == (self->PromoteEightBitScalars != 0))
  {
    return true;
  }
  std::string error;
  bool converted = false;
  this->UploadedArray = nullptr;
  if (!this->Volume.Upload(win, info.Scalars, info.TextureSize,
        self->PromoteEightBitScalars != 0, error, converted))
  {
    vtkErrorWithObjectMacro(self, "Cannot render the volume: " << error << ".");
    return false;
  }
  if (converted)
  {
    vtkWarningWithObjectMacro(self,
      "Scalars of type " << info.Scalars->GetDataTypeAsString()
                         << " are converted to float for rendering.");
  }
  ++self->VolumeUploadCount;
  this->Bricks.Build(info.Scalars, info.TextureSize, info.Cells);
  this->UploadedArray = info.Scalars;
  std::copy(info.TextureSize, info.TextureSize + 3, this->UploadedSize);
  this->UploadedPromoted = self->PromoteEightBitScalars != 0;
  this->UploadTime.Modified();

  // The table filter sees the data's type and range through a two-point image, changed
  // only when they change (new values in the same range keep the tables).
  const double* r = this->Volume.GetScalarRange();
  const bool flat = !(r[1] > r[0]);
  const int type = flat ? VTK_FLOAT : this->Volume.GetScalarType();
  const double lo = flat ? r[0] - 0.5 : r[0];
  const double hi = flat ? r[1] + 0.5 : r[1];
  vtkDataArray* old = this->RangeProxy->GetPointData()->GetScalars();
  if (!old || old->GetDataType() != type || old->GetTuple1(0) != lo || old->GetTuple1(1) != hi)
  {
    vtkSmartPointer<vtkDataArray> values;
    values.TakeReference(vtkDataArray::CreateDataArray(type));
    values->SetNumberOfTuples(2);
    values->SetTuple1(0, lo);
    values->SetTuple1(1, hi);
    this->RangeProxy->SetDimensions(2, 1, 1);
    this->RangeProxy->GetPointData()->SetScalars(values);
    this->RangeProxy->Modified();
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkPreIntegratedVolumeMapper::vtkInternals::SetupFrame(vtkPreIntegratedVolumeMapper* self,
  vtkRenderer* ren, vtkVolume* vol, const InputInfo& info, Frame& frame)
{
  vtkImageData* image = info.Image;
  const int* extent = info.Extent;
  const int* size = info.TextureSize;

  // Index space -> world -> eye, with the matrices VTK draws opaque geometry with.
  vtkMatrix4x4* volumeMatrix = vol->GetMatrix();
  vtkNew<vtkMatrix4x4> indexToWorld, worldToEye, eyeToClip, indexToEye;
  vtkMatrix4x4::Multiply4x4(volumeMatrix, image->GetIndexToPhysicalMatrix(), indexToWorld);
  vtkCamera* cam = ren->GetActiveCamera();
  if (vtkOpenGLCamera* glCam = vtkOpenGLCamera::SafeDownCast(cam))
  {
    vtkMatrix4x4 *wcvc, *vcdc, *wcdc;
    vtkMatrix3x3* normal;
    glCam->GetKeyMatrices(ren, wcvc, normal, vcdc, wcdc); // stored transposed for OpenGL
    vtkMatrix4x4::Transpose(wcvc, worldToEye);
    vtkMatrix4x4::Transpose(vcdc, eyeToClip);
  }
  else
  {
    worldToEye->DeepCopy(cam->GetModelViewTransformMatrix());
    eyeToClip->DeepCopy(cam->GetProjectionTransformMatrix(ren->GetTiledAspectRatio(), -1, 1));
  }
  vtkMatrix4x4::Multiply4x4(worldToEye, indexToWorld, indexToEye);
  frame.IndexToEye->DeepCopy(indexToEye);
  frame.Perspective = !cam->GetParallelProjection();

  // The box in index space: the points' extent, or the cells'; an axis one sample thick
  // gets a slab one voxel thick around it. Texture coordinate = (i - e0 + o) / n.
  double boxLo[3], boxHi[3], offset[3];
  for (int k = 0; k < 3; ++k)
  {
    const int e0 = extent[2 * k], e1 = extent[2 * k + 1];
    const bool thick = e1 > e0;
    boxLo[k] = thick ? e0 : e0 - 0.5;
    boxHi[k] = thick ? e1 : e0 + 0.5;
    offset[k] = (thick && info.Cells) ? 0.0 : 0.5;
  }
  if (self->Cropping)
  {
    if (self->CroppingRegionFlags != VTK_CROP_SUBVOLUME)
    {
      this->WarnOnce(self, "Only VTK_CROP_SUBVOLUME cropping is supported; other cropping "
                           "region flags are ignored.");
    }
    else
    {
      // Cropping planes are in data (physical) coordinates: exact in index space for
      // axis-aligned direction matrices.
      vtkMatrix3x3* dir = image->GetDirectionMatrix();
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
        this->WarnOnce(self, "Cropping is ignored for images with a rotated direction matrix.");
      }
      else
      {
        const double* p = self->CroppingRegionPlanes;
        double a[3], b[3];
        image->TransformPhysicalPointToContinuousIndex(p[0], p[2], p[4], a);
        image->TransformPhysicalPointToContinuousIndex(p[1], p[3], p[5], b);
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
    return false; // cropped away
  }
  std::copy(boxLo, boxLo + 3, frame.BoxLoIndex);
  std::copy(boxHi, boxHi + 3, frame.BoxHiIndex);
  vtkNew<vtkMatrix4x4> indexToTex;
  for (int k = 0; k < 3; ++k)
  {
    indexToTex->SetElement(k, k, 1.0 / size[k]);
    indexToTex->SetElement(k, 3, (offset[k] - extent[2 * k]) / size[k]);
    frame.BoxLo[k] = static_cast<float>((boxLo[k] - extent[2 * k] + offset[k]) / size[k]);
    frame.BoxHi[k] = static_cast<float>((boxHi[k] - extent[2 * k] + offset[k]) / size[k]);
  }
  for (int c = 0; c < 8; ++c)
  {
    const double p[4] = { (c & 1) ? boxHi[0] : boxLo[0], (c & 2) ? boxHi[1] : boxLo[1],
      (c & 4) ? boxHi[2] : boxLo[2], 1.0 };
    double e[4];
    indexToEye->MultiplyPoint(p, e);
    for (int k = 0; k < 3; ++k)
    {
      frame.Corners[c][k] = e[k] / e[3];
    }
  }

  // Eye z of the near and far planes; window depth -> eye z terms.
  const double A = eyeToClip->GetElement(2, 2);
  const double B = eyeToClip->GetElement(2, 3);
  const double zNear = frame.Perspective ? B / (1.0 - A) : (-1.0 - B) / A;
  const double zFar = frame.Perspective ? -B / (1.0 + A) : (1.0 - B) / A;
  frame.DepthA = A;
  frame.DepthB = B;
  frame.ZFar = zFar;
  // Just behind the near plane, so that the near cross section is not clipped.
  frame.ZCut = zNear - std::max(1e-3 * std::abs(zNear - zFar), 1e-6 * std::abs(zNear));

  // Slice spacing: automatic = the smallest voxel edge in world units; interactive renders
  // may use 2, 4 or 8 times that (AutoAdjustSampleDistances).
  double d = self->SampleDistance;
  if (!(d > 0.0))
  {
    d = VTK_DOUBLE_MAX;
    for (int k = 0; k < 3; ++k)
    {
      if (extent[2 * k + 1] > extent[2 * k])
      {
        const double col[3] = { indexToWorld->GetElement(0, k), indexToWorld->GetElement(1, k),
          indexToWorld->GetElement(2, k) };
        const double len = vtkMath::Norm(col);
        d = len > 0.0 ? std::min(d, len) : d;
      }
    }
    d = d == VTK_DOUBLE_MAX ? 1.0 : d;
  }
  int level = 0;
  if (self->AutoAdjustSampleDistances && vol->GetAllocatedRenderTime() < 1.0 &&
    this->FullQualitySeconds > 0.0)
  {
    while (level < MaximumLODLevel &&
      this->FullQualitySeconds / (1 << level) > vol->GetAllocatedRenderTime())
    {
      ++level;
    }
  }
  d *= (1 << level);
  frame.Level = level;
  double zMin, zMax;
  vtkPreIntegrationSlicer::ZRange(frame.Corners, zMin, zMax);
  if ((zMax - zMin) / d > MaximumSlices)
  {
    d = (zMax - zMin) / MaximumSlices;
    this->WarnOnce(self, "The sample distance gives too many slices; it is raised.");
  }
  frame.Distance = d;

  vtkNew<vtkMatrix4x4> texToIndex, texToWorld;
  vtkMatrix4x4::Invert(indexToTex, texToIndex);
  vtkMatrix4x4::Multiply4x4(indexToWorld, texToIndex, texToWorld);

  // Clipping planes, world -> texture coordinates (kept where >= 0):
  // plane_tex = texToWorld^T plane_world.
  frame.ClipPlanes.clear();
  if (self->ClippingPlanes)
  {
    const int np = self->ClippingPlanes->GetNumberOfItems();
    if (np > MaximumClippingPlanes)
    {
      this->WarnOnce(self, "Only the first 6 clipping planes are used.");
    }
    for (int i = 0; i < std::min(np, MaximumClippingPlanes); ++i)
    {
      vtkPlane* plane = self->ClippingPlanes->GetItem(i);
      double n[3], o[3];
      plane->GetNormal(n);
      plane->GetOrigin(o);
      const double pw[4] = { n[0], n[1], n[2], -vtkMath::Dot(n, o) };
      for (int c = 0; c < 4; ++c)
      {
        double sum = 0.0;
        for (int r = 0; r < 4; ++r)
        {
          sum += texToWorld->GetElement(r, c) * pw[r];
        }
        frame.ClipPlanes.push_back(static_cast<float>(sum));
      }
    }
  }

  vtkNew<vtkMatrix4x4> eyeToIndex, eyeToTex;
  vtkMatrix4x4::Invert(indexToEye, eyeToIndex);
  vtkMatrix4x4::Multiply4x4(indexToTex, eyeToIndex, eyeToTex);
  ToColumnMajor(eyeToClip, frame.Projection);
  ToColumnMajor(eyeToTex, frame.EyeToTexture);
  ren->GetTiledSizeAndOrigin(
    &frame.Viewport[2], &frame.Viewport[3], &frame.Viewport[0], &frame.Viewport[1]);

  // Only other props can have written depth (volumes do not): without any, the depth
  // copy and its per-fragment lookup are skipped.
  frame.UseDepth = ren->GetPreserveDepthBuffer() != 0;
  vtkCollectionSimpleIterator it;
  vtkPropCollection* props = ren->GetViewProps();
  props->InitTraversal(it);
  for (vtkProp* p = props->GetNextProp(it); p && !frame.UseDepth; p = props->GetNextProp(it))
  {
    frame.UseDepth = p->GetVisibility() && !vtkVolume::SafeDownCast(p) &&
      !vtkActor2D::SafeDownCast(p);
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkPreIntegratedVolumeMapper::vtkInternals::Draw(vtkPreIntegratedVolumeMapper* self,
  vtkOpenGLRenderWindow* win, const InputInfo& info, const Frame& frame,
  const vtkPreIntegrationTableTextures::Entry& table)
{
  // Empty-space skipping (see vtkPreIntegrationBricks): when a good part of the bricks is
  // invisible, only the sub-box around the visible ones is sliced, and per pixel only the
  // slices between the nearest and the farthest visible brick on the pixel's ray are
  // shaded (a depth/stencil test, early, rejects the others before the shader runs).
  self->LastSkippedBrickFraction = 0.0;
  bool skip = false;
  double subLo[3], subHi[3];
  const int e0[3] = { info.Extent[0], info.Extent[2], info.Extent[4] };
  const bool thin[3] = { info.Extent[1] == info.Extent[0], info.Extent[3] == info.Extent[2],
    info.Extent[5] == info.Extent[4] };
  if (self->SkipEmptySpace && this->Bricks.GetNumberOfBricks() > 1 && this->SupportsBounds())
  {
    const double bin = (table.Range[1] - table.Range[0]) / (table.Size - 1);
    const double visible = this->Bricks.Classify(info.Property->GetScalarOpacity(0), bin);
    double vb[6];
    if (visible < 0.85)
    {
      self->LastSkippedBrickFraction = 1.0 - visible;
      if (!this->Bricks.GetVisibleBounds(vb))
      {
        self->LastNumberOfSlices = 0;
        return; // everything is transparent
      }
      skip = true;
      // The sub-box: the visible bricks and a margin of one slab (in voxels), so that every
      // slice the bounds let through is drawn.
      const double* m = frame.IndexToEye->GetData();
      double minLen = VTK_DOUBLE_MAX;
      for (int k = 0; k < 3; ++k)
      {
        if (!thin[k])
        {
          const double len = std::sqrt(m[k] * m[k] + m[4 + k] * m[4 + k] + m[8 + k] * m[8 + k]);
          minLen = len > 0.0 ? std::min(minLen, len) : minLen;
        }
      }
      const double margin = minLen < VTK_DOUBLE_MAX ? std::ceil(frame.Distance / minLen) + 1.0 : 1.0;
      for (int k = 0; k < 3; ++k)
      {
        subLo[k] = thin[k] ? frame.BoxLoIndex[k]
                           : std::max(frame.BoxLoIndex[k], e0[k] + vb[2 * k] - margin);
        subHi[k] = thin[k] ? frame.BoxHiIndex[k]
                           : std::min(frame.BoxHiIndex[k], e0[k] + vb[2 * k + 1] + margin);
        if (!(subHi[k] > subLo[k]))
        {
          self->LastNumberOfSlices = 0;
          return; // the visible bricks are cropped away
        }
      }
      // The boundary surface, rebuilt when the visible set or the box changes.
      std::array<double, 12> key;
      for (int k = 0; k < 3; ++k)
      {
        key[k] = e0[k];
        key[3 + k] = frame.BoxLoIndex[k];
        key[6 + k] = frame.BoxHiIndex[k];
        key[9 + k] = thin[k];
      }
      if (this->Bricks.TakeChanged() || key != this->SurfaceKey || !this->SurfaceUploaded)
      {
        this->SurfaceVertices.clear();
        this->Bricks.BuildSurface(
          e0, thin, frame.BoxLoIndex, frame.BoxHiIndex, this->SurfaceVertices);
        this->SurfaceKey = key;
        this->SurfaceUploaded =
          this->SurfaceVBO->Upload(this->SurfaceVertices, vtkOpenGLBufferObject::ArrayBuffer);
        if (!this->SurfaceUploaded)
        {
          vtkErrorWithObjectMacro(self, "Could not upload the empty-space geometry.");
          return;
        }
      }
    }
  }

  this->Vertices.clear();
  this->Planes.clear();
  double zMin = 0.0, zTop = 0.0;
  vtkPreIntegrationSlicer::ZRange(frame.Corners, zMin, zTop);
  int slices = 0;
  if (skip)
  {
    // The sub-box on the whole box's plane lattice (anchored at its nearest corner).
    this->SubBox.resize(1);
    for (int c = 0; c < 8; ++c)
    {
      const double p[4] = { (c & 1) ? subHi[0] : subLo[0], (c & 2) ? subHi[1] : subLo[1],
        (c & 4) ? subHi[2] : subLo[2], 1.0 };
      double e[4];
      frame.IndexToEye->MultiplyPoint(p, e);
      for (int k = 0; k < 3; ++k)
      {
        this->SubBox[0][3 * c + k] = e[k] / e[3];
      }
    }
    slices = vtkPreIntegrationSlicer::BuildBrickSlices(
      this->SubBox, zTop, frame.Distance, frame.ZCut, this->Vertices, &this->Planes);
  }
  else
  {
    slices = vtkPreIntegrationSlicer::BuildSlices(
      frame.Corners, frame.Distance, frame.ZCut, this->Vertices, zTop, &this->Planes);
  }
  const int sliceVerts = static_cast<int>(this->Vertices.size() / 3);
  const int entryVerts = vtkPreIntegrationSlicer::BuildEntry(
    frame.Corners, frame.Perspective, frame.ZCut, this->Vertices);
  // Back-sample reuse leaves the slabs cut by the box or opaque geometry to an exit pass
  // (clipping planes cut slabs anywhere: no reuse with them).
  const bool preIntegrated = self->ClassificationMode == PreIntegrated;
  const bool reuse = preIntegrated && self->ReuseBackSamples && frame.ClipPlanes.empty() &&
    this->SupportsFramebufferFetch();
  self->LastReusedBackSamples = reuse;
  const int exitVerts = reuse
    ? vtkPreIntegrationSlicer::BuildExit(frame.Corners, frame.Perspective, frame.ZCut, this->Vertices)
    : 0;
  if (sliceVerts + entryVerts == 0)
  {
    return; // behind the camera
  }

  // Which bounds apply: the near one when the near plane does not cut the surface (its
  // nearest point is then in front of the camera), the far one when the far plane does
  // not (the volume's corners tell, the surface lies inside the box).
  // With few slices the two bound passes over the brick surface (its overdraw) cost more
  // than the fragments they save: below 48 slices only the sub-box is sliced (measured
  // on the 128^3 CT scene at 256 x 256, 85 % of its bricks empty: 22 slices 6.0 ms
  // without the bounds vs 7.2 with, 86 slices 13.8 vs 11.3).
  constexpr int minimumSlicesForRayBounds = 48;
  bool nearBound = false, farBound = false;
  if (skip && slices >= minimumSlicesForRayBounds)
  {
    nearBound = farBound = true;
    for (int c = 0; c < 8; ++c)
    {
      nearBound = nearBound && frame.Corners[c][2] < frame.ZCut;
      farBound = farBound && frame.Corners[c][2] > frame.ZFar;
    }
  }

  std::string error;
  if (frame.UseDepth &&
    !this->Depth.Capture(
      win, frame.Viewport[0], frame.Viewport[1], frame.Viewport[2], frame.Viewport[3], error))
  {
    vtkErrorWithObjectMacro(self, "Cannot read the depth buffer: " << error << ".");
    return;
  }
  if (!this->VBO->Upload(this->Vertices, vtkOpenGLBufferObject::ArrayBuffer))
  {
    vtkErrorWithObjectMacro(self, "Could not upload the slice geometry.");
    return;
  }

  // Premultiplied back-to-front blending into the float target, without depth test: the
  // shader ends each slab at the opaque depth (a slab behind it gets length 0). Every
  // state change is restored when the savers go out of scope.
  vtkOpenGLState* state = win->GetState();
  vtkOpenGLState::ScopedglEnableDisable blendSaver(state, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable depthTestSaver(state, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable stencilTestSaver(state, GL_STENCIL_TEST);
  vtkOpenGLState::ScopedglEnableDisable cullSaver(state, GL_CULL_FACE);
  vtkOpenGLState::ScopedglEnableDisable scissorTestSaver(state, GL_SCISSOR_TEST);
  vtkOpenGLState::ScopedglBlendFuncSeparate blendFuncSaver(state);
  vtkOpenGLState::ScopedglDepthMask depthMaskSaver(state);
  vtkOpenGLState::ScopedglDepthFunc depthFuncSaver(state);
  vtkOpenGLState::ScopedglColorMask colorMaskSaver(state);
  vtkOpenGLState::ScopedglViewport viewportSaver(state);
  vtkOpenGLState::ScopedglScissor scissorSaver(state);
  vtkOpenGLState::ScopedglClearColor clearColorSaver(state);
  StencilSaver stencilSaver(state, skip);
  state->vtkglEnable(GL_BLEND);
  state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  state->vtkglDisable(GL_DEPTH_TEST);
  state->vtkglDisable(GL_STENCIL_TEST);
  state->vtkglDepthMask(GL_FALSE);
  state->vtkglDisable(GL_CULL_FACE);
  if (!this->Accumulation.Begin(win, frame.Viewport[2], frame.Viewport[3], reuse, skip, error))
  {
    vtkErrorWithObjectMacro(self, "Cannot render the volume: " << error << ".");
    return;
  }
  if (skip && !this->DrawBounds(self, win, frame, zTop, nearBound, farBound))
  {
    this->Accumulation.Abort(win);
    return;
  }

  vtkTextureObject* volumeTex = this->Volume.GetTexture();
  const int filter = info.Property->GetInterpolationType() == VTK_NEAREST_INTERPOLATION
    ? vtkTextureObject::Nearest
    : vtkTextureObject::Linear;
  volumeTex->SetMinificationFilter(filter);
  volumeTex->SetMagnificationFilter(filter);
  volumeTex->Activate();
  table.Texture->Activate();
  if (frame.UseDepth)
  {
    this->Depth.GetTexture()->Activate();
  }

  // Table coordinate of a texel value v: ((v * scale - lo) / (hi - lo)) (N-1)/N + 0.5/N.
  const double n = table.Size;
  const double width = table.Range[1] - table.Range[0];
  const float scaleBias[2] = {
    static_cast<float>(this->Volume.GetValueScale() * (n - 1) / (n * width)),
    static_cast<float>(-table.Range[0] * (n - 1) / (n * width) + 0.5 / n)
  };
  const float depthToEye[2] = { static_cast<float>(frame.DepthA),
    static_cast<float>(frame.DepthB) };
  const float viewportOrigin[2] = { 0.0f, 0.0f }; // the float target is the viewport
  const int numClip = static_cast<int>(frame.ClipPlanes.size() / 4);
  const int groupSize = this->GroupSize;

  // Back to front: the exit slabs (reuse only), the slices, the entry slabs.
  for (const int pass : { ExitPass, SlicePass, EntryPass })
  {
    const bool slicePass = pass == SlicePass;
    const int first = pass == SlicePass ? 0 : (pass == EntryPass ? sliceVerts : sliceVerts + entryVerts);
    const int count = pass == SlicePass ? sliceVerts : (pass == EntryPass ? entryVerts : exitVerts);
    if (count == 0)
    {
      continue;
    }
    const bool tested = slicePass && skip;
    const std::string vs =
      ShaderSource(vtkPreIntegratedVolumeMapperVS, pass, frame, preIntegrated, reuse,
        self->SamplesPerSlab, tested);
    const std::string fs =
      ShaderSource(vtkPreIntegratedVolumeMapperFS, pass, frame, preIntegrated, reuse,
        self->SamplesPerSlab, tested);
    if (reuse)
    {
      // The reusing slice pass blends in its shader and keeps its front samples.
      if (slicePass)
      {
        state->vtkglDisable(GL_BLEND);
      }
      else
      {
        state->vtkglEnable(GL_BLEND);
      }
      this->Accumulation.DrawToBoth(slicePass);
    }
    // Only the slices are bounded; the entry and exit slabs are one layer each.
    if (tested && farBound)
    {
      state->vtkglEnable(GL_DEPTH_TEST);
      state->vtkglDepthFunc(GL_LEQUAL);
    }
    else
    {
      state->vtkglDisable(GL_DEPTH_TEST);
    }
    if (tested && nearBound)
    {
      state->vtkglEnable(GL_STENCIL_TEST);
      state->vtkglStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
      state->vtkglStencilMask(0);
    }
    else
    {
      state->vtkglDisable(GL_STENCIL_TEST);
    }
    vtkShaderProgram* program =
      win->GetShaderCache()->ReadyShaderProgram(vs.c_str(), fs.c_str(), "");
    if (!program)
    {
      vtkErrorWithObjectMacro(self, "Could not compile the volume shaders.");
      break;
    }
    vtkOpenGLVertexArrayObject* vao = pass == SlicePass
      ? this->SliceVAO
      : (pass == EntryPass ? this->EntryVAO : this->ExitVAO);
    vtkShaderProgram*& lastProgram = this->Programs[pass];
    if (lastProgram != program)
    {
      vao->ShaderProgramChanged(); // another variant: rebind the attribute
      lastProgram = program;
    }
    vao->Bind();
    if (!vao->AddAttributeArray(
          program, this->VBO, "vertexEC", 0, 3 * sizeof(float), VTK_FLOAT, 3, false))
    {
      vtkErrorWithObjectMacro(self, "Could not bind the slice vertices.");
      vao->Release();
      break;
    }
    program->SetUniformMatrix4x4("projection", const_cast<float*>(frame.Projection));
    program->SetUniformMatrix4x4("eyeToTexture", const_cast<float*>(frame.EyeToTexture));
    program->SetUniformf("sampleDistance", static_cast<float>(frame.Distance));
    program->SetUniformi("volumeTex", volumeTex->GetTextureUnit());
    program->SetUniformi("tableTex", table.Texture->GetTextureUnit());
    if (frame.UseDepth)
    {
      program->SetUniformi("depthTex", this->Depth.GetTexture()->GetTextureUnit());
    }
    program->SetUniform2f("scalarScaleBias", scaleBias);
    program->SetUniform3f("boxLo", frame.BoxLo);
    program->SetUniform3f("boxHi", frame.BoxHi);
    program->SetUniform2f("viewportOrigin", viewportOrigin);
    program->SetUniform2f("depthToEye", depthToEye);
    program->SetUniformf("sliceTop", static_cast<float>(zTop));
    if (pass == ExitPass)
    {
      program->SetUniformf("boxEpsilon", 1e-5f);
    }
    if (numClip > 0)
    {
      program->SetUniform4fv("clipPlanes", numClip, frame.ClipPlanes.data());
    }
    if (tested && nearBound)
    {
      // One draw per group of slices: the stencil test lets group g through where the
      // near bound's group is <= g.
      for (size_t i = 0; i < this->Planes.size();)
      {
        const int g = this->Planes[i][0] / groupSize;
        const int start = this->Planes[i][1];
        int end = start;
        for (; i < this->Planes.size() && this->Planes[i][0] / groupSize == g; ++i)
        {
          end = this->Planes[i][1] + this->Planes[i][2];
        }
        state->vtkglStencilFunc(GL_GEQUAL, std::min(g, 254), 0xFF);
        glDrawArrays(GL_TRIANGLES, start, end - start);
      }
    }
    else
    {
      glDrawArrays(GL_TRIANGLES, first, count);
    }
    vao->Release();
  }

  if (frame.UseDepth)
  {
    this->Depth.GetTexture()->Deactivate();
  }
  table.Texture->Deactivate();
  volumeTex->Deactivate();
  state->vtkglDisable(GL_DEPTH_TEST);
  state->vtkglDisable(GL_STENCIL_TEST);
  state->vtkglEnable(GL_BLEND); // the composite blends (the reusing pass did not)
  if (!this->Accumulation.End(win, frame.Viewport[0], frame.Viewport[1], frame.Viewport[2],
        frame.Viewport[3], error))
  {
    vtkErrorWithObjectMacro(self, "Cannot composite the volume: " << error << ".");
    return;
  }
  self->LastNumberOfSlices = slices;
}

//------------------------------------------------------------------------------
bool vtkPreIntegratedVolumeMapper::vtkInternals::DrawBounds(vtkPreIntegratedVolumeMapper* self,
  vtkOpenGLRenderWindow* win, const Frame& frame, double zTop, bool nearBound, bool farBound)
{
  // Stencil groups: slice m is in group m / GroupSize, at most 255 groups (8 bits; 255
  // itself marks pixels whose ray meets no visible brick).
  int mMax = 0;
  for (const auto& p : this->Planes)
  {
    mMax = std::max(mMax, p[0]);
  }
  this->GroupSize = std::max(1, (mMax + 254) / 254);
  const int count = static_cast<int>(this->SurfaceVertices.size() / 3);
  vtkOpenGLState* state = win->GetState();
  state->vtkglColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  state->vtkglDepthMask(GL_TRUE);
  state->vtkglEnable(GL_DEPTH_TEST);
  float indexToEye[16];
  ToColumnMajor(frame.IndexToEye, indexToEye);
  const float depthAB[2] = { static_cast<float>(frame.DepthA), static_cast<float>(frame.DepthB) };
  bool ok = true;
  for (const bool nearPass : { true, false })
  {
    if (!nearPass)
    {
      // The far bound: cleared to 0 (nothing), or to 1 (everything) without one.
      const float clearDepth = farBound ? 0.0f : 1.0f;
      glClearBufferfv(GL_DEPTH, 0, &clearDepth);
    }
    if ((nearPass && !nearBound) || (!nearPass && !farBound) || count == 0)
    {
      continue;
    }
    if (nearPass)
    {
      state->vtkglDepthFunc(GL_LESS);
      state->vtkglEnable(GL_STENCIL_TEST);
      state->vtkglStencilFunc(GL_ALWAYS, 0, 0xFF);
      state->vtkglStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
      state->vtkglStencilMask(0xFF);
    }
    else
    {
      state->vtkglDepthFunc(GL_GREATER);
      state->vtkglDisable(GL_STENCIL_TEST);
    }
    std::string defs = nearPass ? "#define NEAR_BOUND\n" : "";
    if (frame.Perspective)
    {
      defs += "#define PERSPECTIVE\n";
    }
    std::string fs = vtkPreIntegrationBoundsFS;
    vtkShaderProgram::Substitute(fs, "//VTK::PreIntegration::Defines", defs);
    vtkShaderProgram* program =
      win->GetShaderCache()->ReadyShaderProgram(vtkPreIntegrationBoundsVS, fs.c_str(), "");
    if (!program)
    {
      vtkErrorWithObjectMacro(self, "Could not compile the empty-space shaders.");
      ok = false;
      break;
    }
    if (this->SurfaceProgram != program)
    {
      this->SurfaceVAO->ShaderProgramChanged();
      this->SurfaceProgram = program;
    }
    this->SurfaceVAO->Bind();
    if (!this->SurfaceVAO->AddAttributeArray(
          program, this->SurfaceVBO, "vertexIC", 0, 3 * sizeof(float), VTK_FLOAT, 3, false))
    {
      vtkErrorWithObjectMacro(self, "Could not bind the empty-space geometry.");
      this->SurfaceVAO->Release();
      ok = false;
      break;
    }
    program->SetUniformMatrix4x4("indexToEye", indexToEye);
    program->SetUniformMatrix4x4("projection", const_cast<float*>(frame.Projection));
    program->SetUniformf("sliceTop", static_cast<float>(zTop));
    program->SetUniformf("sampleDistance", static_cast<float>(frame.Distance));
    program->SetUniformf("groupSize", static_cast<float>(this->GroupSize));
    program->SetUniform2f("depthAB", depthAB);
    glDrawArrays(GL_TRIANGLES, 0, count);
    this->SurfaceVAO->Release();
  }
  state->vtkglDepthMask(GL_FALSE);
  state->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  state->vtkglDisable(GL_DEPTH_TEST);
  state->vtkglDisable(GL_STENCIL_TEST);
  return ok;
}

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
  // GL objects must be freed in their context: the window's DeleteEvent or Finalize
  // normally did it already; never delete them in whatever context is current.
  if (this->Internals->Window)
  {
    this->ReleaseGraphicsResources(this->Internals->Window);
  }
  else if (this->Internals->HasGLObjects)
  {
    this->Internals->Drop();
  }
  this->Internals->Unwatch();
}

//------------------------------------------------------------------------------
const char* vtkPreIntegratedVolumeMapper::GetClassificationModeAsString()
{
  return this->ClassificationMode == PreIntegrated ? "PreIntegrated" : "PostClassification";
}

//------------------------------------------------------------------------------
vtkIdType vtkPreIntegratedVolumeMapper::GetVolumeTextureMemorySize()
{
  return this->Internals->Volume.GetMemorySize();
}

//------------------------------------------------------------------------------
vtkIdType vtkPreIntegratedVolumeMapper::GetTableTextureMemorySize()
{
  return this->Internals->Tables.GetMemorySize();
}

//------------------------------------------------------------------------------
vtkIdType vtkPreIntegratedVolumeMapper::GetOtherGraphicsMemorySize()
{
  const vtkInternals& in = *this->Internals;
  const vtkIdType buffers = static_cast<vtkIdType>(sizeof(float)) *
    ((in.VBO->GetHandle() ? in.Vertices.size() : 0) +
      (in.SurfaceUploaded ? in.SurfaceVertices.size() : 0));
  return in.Accumulation.GetMemorySize() + in.Depth.GetMemorySize() + buffers;
}

//------------------------------------------------------------------------------
vtkPreIntegrationTable* vtkPreIntegratedVolumeMapper::GetPreIntegrationTable()
{
  return this->Internals->Table;
}

//------------------------------------------------------------------------------
void vtkPreIntegratedVolumeMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  vtkInternals& in = *this->Internals;
  vtkOpenGLRenderWindow* glWin = vtkOpenGLRenderWindow::SafeDownCast(window);
  if (!glWin || (in.Window && glWin != in.Window))
  {
    return; // our objects live in another window: deleting them here would hit its names
  }
  glWin->MakeCurrent();
  if (glWin->IsCurrent())
  {
    // The shader programs belong to the window's shader cache, which frees them.
    in.Release(window);
  }
  else if (in.HasGLObjects)
  {
    in.Drop(); // the context is already gone (Finalize without us)
  }
  in.Unwatch();
  in.Window = nullptr;
}

//------------------------------------------------------------------------------
void vtkPreIntegratedVolumeMapper::Render(vtkRenderer* ren, vtkVolume* vol)
{
  vtkInternals& in = *this->Internals;
  this->LastNumberOfSlices = 0;

  vtkOpenGLRenderWindow* win =
    ren ? vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow()) : nullptr;
  if (!win || !vol || !vol->GetProperty())
  {
    vtkErrorMacro("vtkPreIntegratedVolumeMapper needs a vtkVolume with a property, in a "
                  "renderer of a vtkOpenGLRenderWindow.");
    return;
  }
  win->MakeCurrent();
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
    else if (in.HasGLObjects)
    {
      in.Drop(); // the window died without releasing us (its DeleteEvent unobserved)
    }
    in.WindowObserver = nullptr; // it went with the old window
    in.Window = win;
    in.HasGLObjects = true;
    in.Watch(this, win);
  }

  InputInfo info;
  if (!in.ValidateInput(this, win, vol, info))
  {
    return;
  }
  if (this->CheckGLErrors)
  {
    while (glGetError() != GL_NO_ERROR)
    {
    }
  }
  if (!in.UpdateVolume(this, win, info))
  {
    return;
  }
  Frame frame;
  if (!in.SetupFrame(this, ren, vol, info, frame))
  {
    return;
  }
  this->EffectiveSampleDistance = frame.Distance;

  vtkPreIntegrationTable* table = in.Table;
  if (table->GetVolumeProperty() != info.Property)
  {
    table->SetVolumeProperty(info.Property);
  }
  bool uploaded = false;
  std::string error;
  // Pre-integrated sub-slabs: the table is made for their length d / k.
  const double tableDistance = this->ClassificationMode == PreIntegrated
    ? frame.Distance / this->SamplesPerSlab
    : frame.Distance;
  const vtkPreIntegrationTableTextures::Entry* entry = in.Tables.Get(
    win, table, this->ClassificationMode, tableDistance, uploaded, error);
  if (!entry)
  {
    vtkErrorMacro("Cannot classify the volume: " << error << ".");
    return;
  }
  this->TableUploadCount += uploaded ? 1 : 0;

  const bool timing = this->AutoAdjustSampleDistances != 0;
  vtkNew<vtkTimerLog> timer;
  if (timing)
  {
    glFinish(); // time our draw only (llvmpipe and GPUs both work asynchronously)
    timer->StartTimer();
  }
  in.Draw(this, win, info, frame, *entry);
  if (timing)
  {
    glFinish();
    timer->StopTimer();
    // The draw time scales with the number of slices: estimate the full-quality time,
    // smoothed since it varies with the view.
    const double full = timer->GetElapsedTime() * (1 << frame.Level);
    in.FullQualitySeconds =
      in.FullQualitySeconds > 0.0 ? 0.5 * (in.FullQualitySeconds + full) : full;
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
  os << indent << "PromoteEightBitScalars: " << this->PromoteEightBitScalars << "\n";
  os << indent << "SkipEmptySpace: " << this->SkipEmptySpace << "\n";
  os << indent << "ReuseBackSamples: " << this->ReuseBackSamples << "\n";
  os << indent << "SamplesPerSlab: " << this->SamplesPerSlab << "\n";
  os << indent << "LastSkippedBrickFraction: " << this->LastSkippedBrickFraction << "\n";
  os << indent << "VolumeUploadCount: " << this->VolumeUploadCount << "\n";
  os << indent << "TableUploadCount: " << this->TableUploadCount << "\n";
  os << indent << "LastNumberOfSlices: " << this->LastNumberOfSlices << "\n";
  os << indent << "GLErrorCount: " << this->GLErrorCount << "\n";
  os << indent << "GraphicsMemory (volume, tables, other): "
     << this->Internals->Volume.GetMemorySize() << ", "
     << this->Internals->Tables.GetMemorySize() << ", " << this->GetOtherGraphicsMemorySize()
     << " bytes\n";
  os << indent << "PreIntegrationTable: " << this->Internals->Table.Get() << "\n";
}
