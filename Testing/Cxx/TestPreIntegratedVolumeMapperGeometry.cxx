// Geometry: the slices follow the image's origin, spacing and extent, the vtkVolume's
// matrix, parallel and perspective cameras, a camera inside the volume, two volumes. On a
// smooth transfer function the mapper (both modes) must agree with VTK's ray caster at
// sample distance 0.1.
#include "PreIntegrationMapperRayCasterComparison.h"

#include "vtkCellData.h"
#include "vtkFloatArray.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkTransform.h"

#include <cstdio>
#include <functional>

using namespace preint_test;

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

  Compare("camera inside", img, prop, [](Scene& s) { PlaceCameraInside(s.Renderer); }, 40.0,
    glErrors);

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
