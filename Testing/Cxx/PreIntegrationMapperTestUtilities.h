// Shared helpers of the vtkPreIntegratedVolumeMapper tests: scenes, transfer functions,
// frame capture, PSNR, an error observer and a failure counter.
#ifndef PreIntegrationMapperTestUtilities_h
#define PreIntegrationMapperTestUtilities_h

#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkCommand.h"
#include "vtkFloatArray.h"
#include "vtkGPUVolumeRayCastMapper.h"
#include "vtkImageData.h"
#include "vtkImageShiftScale.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPreIntegratedVolumeMapper.h"
#include "vtkPreIntegrationTable.h"
#include "vtkRTAnalyticSource.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"

#include <cmath>
#include <iostream>
#include <string>
#include <vector>

namespace preint_test
{
// Counts failed checks; a test returns Failures() != 0.
inline int& Failures()
{
  static int failures = 0;
  return failures;
}

inline bool Check(bool ok, const std::string& what)
{
  if (!ok)
  {
    std::cerr << "FAILED: " << what << "\n";
    ++Failures();
  }
  return ok;
}

// The distance to the centre of a 65^3 float grid centred at the origin (spacing 1): the
// isosurface tests' sphere, whose iso-value r is a sphere of radius r.
inline vtkSmartPointer<vtkImageData> SphereDistance()
{
  auto img = vtkSmartPointer<vtkImageData>::New();
  img->SetExtent(0, 64, 0, 64, 0, 64);
  img->SetOrigin(-32.0, -32.0, -32.0);
  img->AllocateScalars(VTK_FLOAT, 1);
  auto* p = static_cast<float*>(img->GetScalarPointer());
  for (int k = 0; k <= 64; ++k)
  {
    for (int j = 0; j <= 64; ++j)
    {
      for (int i = 0; i <= 64; ++i)
      {
        *p++ = static_cast<float>(std::sqrt(double((i - 32) * (i - 32) + (j - 32) * (j - 32) +
          (k - 32) * (k - 32))));
      }
    }
  }
  return img;
}

// vtkRTAnalyticSource on [-n/2, n/2 - 1]^3 (values ~37..277), as float, or shifted and
// scaled into unsigned char (0..255) / other types by vtkImageShiftScale.
inline vtkSmartPointer<vtkImageData> Wavelet(int type = VTK_FLOAT, int n = 64)
{
  vtkNew<vtkRTAnalyticSource> src;
  src->SetWholeExtent(-n / 2, n / 2 - 1, -n / 2, n / 2 - 1, -n / 2, n / 2 - 1);
  src->Update();
  vtkSmartPointer<vtkImageData> img = src->GetOutput();
  if (type != VTK_FLOAT)
  {
    vtkNew<vtkImageShiftScale> ss;
    ss->SetInputData(img);
    ss->SetShift(-37.0);
    ss->SetScale(255.0 / 240.0);
    ss->ClampOverflowOn();
    ss->SetOutputScalarType(type);
    ss->Update();
    img = ss->GetOutput();
  }
  return img;
}

// Narrow opacity spikes (+-w scalar units) at two values: rings at one sample per voxel.
inline vtkSmartPointer<vtkVolumeProperty> SharpProperty(
  double lo, double hi, double w = 2.0, double peak = 0.8)
{
  auto prop = vtkSmartPointer<vtkVolumeProperty>::New();
  vtkNew<vtkPiecewiseFunction> otf;
  vtkNew<vtkColorTransferFunction> ctf;
  const double s1 = lo + 0.45 * (hi - lo), s2 = lo + 0.62 * (hi - lo);
  otf->AddPoint(lo, 0.0);
  otf->AddPoint(s1 - w, 0.0);
  otf->AddPoint(s1, 0.5 * peak);
  otf->AddPoint(s1 + w, 0.0);
  otf->AddPoint(s2 - w, 0.0);
  otf->AddPoint(s2, peak);
  otf->AddPoint(s2 + w, 0.0);
  otf->AddPoint(hi, 0.0);
  ctf->AddRGBPoint(lo, 0.2, 0.4, 1.0);
  ctf->AddRGBPoint(s1, 0.3, 0.9, 0.5);
  ctf->AddRGBPoint(s2, 1.0, 0.6, 0.2);
  ctf->AddRGBPoint(hi, 1.0, 1.0, 1.0);
  prop->SetScalarOpacity(otf);
  prop->SetColor(ctf);
  prop->SetInterpolationTypeToLinear();
  return prop;
}

// A linear opacity ramp: no rings, so slicing and ray casting agree closely.
inline vtkSmartPointer<vtkVolumeProperty> SmoothProperty(double lo, double hi, double peak = 0.3)
{
  auto prop = vtkSmartPointer<vtkVolumeProperty>::New();
  vtkNew<vtkPiecewiseFunction> otf;
  vtkNew<vtkColorTransferFunction> ctf;
  otf->AddPoint(lo, 0.0);
  otf->AddPoint(hi, peak);
  ctf->AddRGBPoint(lo, 0.1, 0.3, 1.0);
  ctf->AddRGBPoint(0.5 * (lo + hi), 1.0, 0.6, 0.2);
  ctf->AddRGBPoint(hi, 1.0, 1.0, 1.0);
  prop->SetScalarOpacity(otf);
  prop->SetColor(ctf);
  prop->SetInterpolationTypeToLinear();
  return prop;
}

// One volume in one renderer in one window, camera reset and turned a little.
struct Scene
{
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkVolume> Volume;

  Scene(vtkAbstractVolumeMapper* mapper, vtkVolumeProperty* prop, int size = 200,
    double azimuth = 30.0, double elevation = 20.0)
  {
    this->Volume->SetMapper(mapper);
    this->Volume->SetProperty(prop);
    this->Renderer->AddVolume(this->Volume);
    this->Renderer->SetBackground(0.0, 0.0, 0.0);
    this->Window->SetSize(size, size);
    this->Window->SetMultiSamples(0);
    this->Window->AddRenderer(this->Renderer);
    this->Renderer->ResetCamera();
    this->Renderer->GetActiveCamera()->Azimuth(azimuth);
    this->Renderer->GetActiveCamera()->Elevation(elevation);
    this->Renderer->ResetCameraClippingRange();
  }
};

// The back buffer's RGB bytes after a render.
inline std::vector<unsigned char> Grab(vtkRenderWindow* win, bool render = true)
{
  if (render)
  {
    win->Render();
  }
  vtkNew<vtkWindowToImageFilter> w2i;
  w2i->SetInput(win);
  w2i->SetInputBufferTypeToRGB();
  w2i->ReadFrontBufferOff();
  w2i->ShouldRerenderOff();
  w2i->Update();
  auto* a = vtkUnsignedCharArray::SafeDownCast(w2i->GetOutput()->GetPointData()->GetScalars());
  return std::vector<unsigned char>(a->GetPointer(0), a->GetPointer(0) + a->GetNumberOfValues());
}

inline double PSNR(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b)
{
  if (a.size() != b.size() || a.empty())
  {
    return -1.0;
  }
  double mse = 0.0;
  for (size_t i = 0; i < a.size(); ++i)
  {
    const double d = static_cast<double>(a[i]) - b[i];
    mse += d * d;
  }
  mse /= a.size();
  return mse > 0.0 ? 10.0 * std::log10(255.0 * 255.0 / mse) : 99.0;
}

inline double Mean(const std::vector<unsigned char>& a)
{
  double s = 0.0;
  for (unsigned char v : a)
  {
    s += v;
  }
  return a.empty() ? 0.0 : s / a.size();
}

// Pixels (of a w-wide RGB image) where any channel exceeds threshold.
inline int Lit(const std::vector<unsigned char>& a, int threshold = 0)
{
  int n = 0;
  for (size_t i = 0; i + 2 < a.size(); i += 3)
  {
    n += (a[i] > threshold || a[i + 1] > threshold || a[i + 2] > threshold) ? 1 : 0;
  }
  return n;
}

// Sum of RGB over the pixel rectangle [x0, x1) x [y0, y1) of a w-wide image.
inline double RegionSum(const std::vector<unsigned char>& a, int w, int x0, int x1, int y0, int y1)
{
  double s = 0.0;
  for (int y = y0; y < y1; ++y)
  {
    for (int x = x0; x < x1; ++x)
    {
      for (int c = 0; c < 3; ++c)
      {
        s += a[3 * (static_cast<size_t>(y) * w + x) + c];
      }
    }
  }
  return s;
}

// vtkGPUVolumeRayCastMapper at a fixed sample distance (no jitter, no auto-adjust).
inline vtkSmartPointer<vtkGPUVolumeRayCastMapper> RayCaster(vtkImageData* img, double d)
{
  auto m = vtkSmartPointer<vtkGPUVolumeRayCastMapper>::New();
  m->SetInputData(img);
  m->AutoAdjustSampleDistancesOff();
  m->SetSampleDistance(d);
  m->UseJitteringOff();
  return m;
}

inline vtkSmartPointer<vtkPreIntegratedVolumeMapper> Ours(vtkImageData* img, int mode = 0)
{
  auto m = vtkSmartPointer<vtkPreIntegratedVolumeMapper>::New();
  m->SetInputData(img);
  m->SetClassificationMode(mode);
  m->CheckGLErrorsOn();
  return m;
}

// Ours at one sample per voxel (the smallest spacing) and one per slab: one slice per
// voxel, the defaults before issue 12 (the regression scenes pin that path).
inline vtkSmartPointer<vtkPreIntegratedVolumeMapper> OursOneSlicePerVoxel(
  vtkImageData* img, int mode = 0)
{
  auto m = Ours(img, mode);
  double s[3];
  img->GetSpacing(s);
  m->SetSampleDistance(std::min(s[0], std::min(s[1], s[2])));
  m->SetSamplesPerSlab(1);
  return m;
}

// A copy of the image with float scalars (same values): VTK's ray caster on llvmpipe
// filters 8-bit textures only to whole scalar units, so references use float data.
inline vtkSmartPointer<vtkImageData> FloatCopy(vtkImageData* img)
{
  auto f = vtkSmartPointer<vtkImageData>::New();
  f->DeepCopy(img);
  vtkNew<vtkFloatArray> values;
  values->DeepCopy(img->GetPointData()->GetScalars());
  f->GetPointData()->SetScalars(values);
  return f;
}

// An opaque sphere added to the renderer (returned for its property).
inline vtkActor* AddOpaqueSphere(
  vtkRenderer* ren, double x, double y, double z, double radius, int resolution = 32)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(x, y, z);
  sphere->SetRadius(radius);
  sphere->SetThetaResolution(resolution);
  sphere->SetPhiResolution(resolution);
  vtkNew<vtkPolyDataMapper> pm;
  pm->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(pm);
  ren->AddActor(actor);
  return actor;
}

// The camera inside the (64^3 wavelet's) volume, looking at its centre.
inline void PlaceCameraInside(vtkRenderer* ren)
{
  vtkCamera* cam = ren->GetActiveCamera();
  cam->SetFocalPoint(0.0, 0.0, 0.0);
  cam->SetPosition(4.0, 6.0, 10.0);
  cam->SetViewAngle(60.0);
  cam->SetClippingRange(0.5, 200.0);
}

// Counts the error and warning events of an object.
struct EventCounter
{
  int Errors = 0;
  int Warnings = 0;
  std::string Last;
  vtkNew<vtkCallbackCommand> Callback;

  EventCounter()
  {
    this->Callback->SetClientData(this);
    this->Callback->SetCallback(
      [](vtkObject*, unsigned long event, void* client, void* data) {
        auto* self = static_cast<EventCounter*>(client);
        (event == vtkCommand::ErrorEvent ? self->Errors : self->Warnings)++;
        self->Last = data ? static_cast<const char*>(data) : "";
      });
  }
  void Watch(vtkObject* o)
  {
    o->AddObserver(vtkCommand::ErrorEvent, this->Callback);
    o->AddObserver(vtkCommand::WarningEvent, this->Callback);
  }
  void Reset()
  {
    this->Errors = this->Warnings = 0;
    this->Last.clear();
  }
};
}

#endif
