// Geometry: the slices follow the image's origin, spacing and extent, the vtkVolume's
// matrix, parallel and perspective cameras, a camera inside the volume, two volumes. On a
// smooth transfer function the mapper (both modes) must agree with VTK's ray caster at
// sample distance 0.1.
#include "PreIntegrationMapperTestUtilities.h"

#include "vtkCellData.h"
#include "vtkFloatArray.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkTransform.h"

#include <cstdio>
#include <functional>

namespace
{
using namespace preint_test;
const int Size = 128;

// Renders img with mapper kind (0/1: ours in that mode, 2: VTK's ray caster at d=0.1)
// after setup(scene) and returns the frame.
std::vector<unsigned char> Render(vtkImageData* img, vtkVolumeProperty* prop, int kind,
  const std::function<void(Scene&)>& setup, int* slices = nullptr, int* glErrors = nullptr)
{
  vtkSmartPointer<vtkAbstractVolumeMapper> mapper;
  vtkSmartPointer<vtkPreIntegratedVolumeMapper> ours;
  if (kind == 2)
  {
    // Float copy: VTK's 8-bit texture filtering would limit the reference.
    vtkNew<vtkImageData> f;
    f->DeepCopy(img);
    vtkDataSetAttributes* attributes = f->GetPointData()->GetScalars()
      ? static_cast<vtkDataSetAttributes*>(f->GetPointData())
      : static_cast<vtkDataSetAttributes*>(f->GetCellData());
    vtkNew<vtkFloatArray> values;
    values->DeepCopy(attributes->GetScalars());
    values->SetName("float");
    attributes->SetScalars(values);
    mapper = RayCaster(f, 0.1);
  }
  else
  {
    ours = Ours(img, kind);
    mapper = ours;
  }
  Scene s(mapper, prop, Size);
  if (setup)
  {
    setup(s);
  }
  std::vector<unsigned char> frame = Grab(s.Window);
  if (ours && slices)
  {
    *slices = ours->GetLastNumberOfSlices();
  }
  if (ours && glErrors)
  {
    *glErrors += ours->GetGLErrorCount();
  }
  return frame;
}

void Compare(const std::string& name, vtkImageData* img, vtkVolumeProperty* prop,
  const std::function<void(Scene&)>& setup, double minPSNR, int& glErrors)
{
  const std::vector<unsigned char> ref = Render(img, prop, 2, setup);
  for (int mode = 0; mode < 2; ++mode)
  {
    int slices = 0;
    const std::vector<unsigned char> ours = Render(img, prop, mode, setup, &slices, &glErrors);
    const double p = PSNR(ours, ref);
    std::printf("%-34s %-4s PSNR vs ray caster %.2f dB (%d slices, lit %d / %d)\n",
      name.c_str(), mode ? "post" : "pre", p, slices, Lit(ours, 4), Lit(ref, 4));
    Check(p > minPSNR, name + (mode ? " post" : " pre") + ": agrees with the ray caster");
    Check(Lit(ours, 4) > 500, name + ": something is drawn");
  }
}
}

int TestPreIntegratedVolumeMapperGeometry(int, char*[])
{
  vtkSmartPointer<vtkImageData> img = Wavelet(VTK_UNSIGNED_CHAR);
  vtkSmartPointer<vtkVolumeProperty> prop = SmoothProperty(0.0, 255.0, 0.25);
  int glErrors = 0;

  Compare("default view", img, prop, nullptr, 45.0, glErrors);

  Compare("rotated + translated vtkVolume", img, prop,
    [](Scene& s) {
      s.Volume->SetOrientation(25.0, 40.0, 10.0);
      s.Volume->SetPosition(7.0, -4.0, 5.0);
      s.Renderer->ResetCamera();
      s.Renderer->ResetCameraClippingRange();
    },
    45.0, glErrors);

  {
    vtkNew<vtkImageData> moved;
    moved->DeepCopy(img);
    moved->SetOrigin(10.0, -5.0, 3.0);
    moved->SetSpacing(0.9, 1.2, 1.5);
    int e[6];
    img->GetExtent(e);
    moved->SetExtent(e[0] + 37, e[1] + 37, e[2] - 7, e[3] - 7, e[4] + 3, e[5] + 3);
    Compare("origin, spacing, extent", moved, prop,
      [](Scene& s) {
        s.Renderer->ResetCamera();
        s.Renderer->ResetCameraClippingRange();
      },
      45.0, glErrors);
  }

  Compare("parallel projection", img, prop,
    [](Scene& s) {
      s.Renderer->GetActiveCamera()->ParallelProjectionOn();
      s.Renderer->ResetCamera();
    },
    45.0, glErrors);

  Compare("camera inside", img, prop,
    [](Scene& s) {
      vtkCamera* cam = s.Renderer->GetActiveCamera();
      cam->SetFocalPoint(0.0, 0.0, 0.0);
      cam->SetPosition(4.0, 6.0, 10.0);
      cam->SetViewAngle(60.0);
      cam->SetClippingRange(0.5, 200.0);
    },
    40.0, glErrors);

  Compare("two volumes", img, prop,
    [](Scene& s) {
      vtkNew<vtkVolume> second;
      second->SetMapper(s.Volume->GetMapper());
      second->SetProperty(s.Volume->GetProperty());
      second->SetPosition(70.0, 10.0, -20.0);
      second->SetOrientation(0.0, 30.0, 0.0);
      s.Renderer->AddVolume(second);
      s.Renderer->ResetCamera();
      s.Renderer->ResetCameraClippingRange();
    },
    45.0, glErrors);

  Check(glErrors == 0, "no OpenGL error");
  return Failures() != 0;
}
