// Equivalent scenes render alike: an image's direction matrix and the same rotation as
// the vtkVolume's matrix; a vtkVolume scale and the same image spacing (lengths and the
// opacity unit distance are world lengths); cell data (cells are the voxels) as VTK's ray
// caster renders it. Smooth transfer function, both classification modes.
#include "PreIntegrationMapperRayCasterComparison.h"

#include "vtkCellData.h"
#include "vtkFloatArray.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkTransform.h"

#include <cstdio>
#include <functional>

using namespace preint_test;

int TestPreIntegratedVolumeMapperEquivalences(int, char*[])
{
  vtkSmartPointer<vtkImageData> img = Wavelet(VTK_UNSIGNED_CHAR);
  vtkSmartPointer<vtkVolumeProperty> prop = SmoothProperty(0.0, 255.0, 0.25);
  int glErrors = 0;

  // The direction matrix is a rotation of the index axes: the same as a vtkVolume turned
  // alike, positioned at the origin.
  {
    vtkNew<vtkTransform> turn;
    turn->RotateWXYZ(35.0, 1.0, 2.0, 0.5);
    vtkNew<vtkMatrix3x3> dir;
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        dir->SetElement(r, c, turn->GetMatrix()->GetElement(r, c));
      }
    }
    vtkNew<vtkImageData> directed;
    directed->DeepCopy(img);
    directed->SetOrigin(3.0, 2.0, -1.0);
    directed->SetDirectionMatrix(dir);
    auto view = [](Scene& s) {
      vtkCamera* cam = s.Renderer->GetActiveCamera();
      cam->SetFocalPoint(3.0, 2.0, -1.0);
      cam->SetPosition(3.0 + 90.0, 2.0 + 120.0, -1.0 + 150.0);
      cam->SetViewUp(0.0, 1.0, 0.0);
      s.Renderer->ResetCameraClippingRange();
    };
    for (int mode = 0; mode < 2; ++mode)
    {
      const std::vector<unsigned char> a = Render(directed, prop, mode, view, nullptr, &glErrors);
      const std::vector<unsigned char> b = Render(img, prop, mode,
        [&](Scene& s) {
          vtkNew<vtkMatrix4x4> m;
          m->DeepCopy(turn->GetMatrix());
          m->SetElement(0, 3, 3.0);
          m->SetElement(1, 3, 2.0);
          m->SetElement(2, 3, -1.0);
          s.Volume->SetUserMatrix(m);
          view(s);
        },
        nullptr, &glErrors);
      const double p = PSNR(a, b);
      std::printf("direction matrix == vtkVolume matrix (mode %d): %.2f dB\n", mode, p);
      Check(p > 50.0 && Lit(a, 4) > 500, "direction matrix equals the same vtkVolume matrix");
    }
  }

  // A vtkVolume scale is the same as the image's spacing: lengths (and the opacity unit
  // distance) are world lengths.
  {
    vtkNew<vtkImageData> spaced;
    spaced->DeepCopy(img);
    spaced->SetSpacing(1.0, 1.5, 0.7);
    for (int mode = 0; mode < 2; ++mode)
    {
      const std::vector<unsigned char> a = Render(spaced, prop, mode, nullptr, nullptr, &glErrors);
      const std::vector<unsigned char> b = Render(img, prop, mode,
        [](Scene& s) {
          s.Volume->SetScale(1.0, 1.5, 0.7); // the view direction is kept
          s.Renderer->ResetCamera();
          s.Renderer->ResetCameraClippingRange();
        },
        nullptr, &glErrors);
      const double p = PSNR(a, b);
      std::printf("vtkVolume scale == spacing (mode %d): %.2f dB\n", mode, p);
      Check(p > 50.0 && Lit(a, 4) > 500, "a vtkVolume scale equals the same spacing");
    }
  }

  // Cell data: cells are the voxels (the box is the points' extent, a cell's value at its
  // centre), as VTK's ray caster renders them.
  {
    vtkNew<vtkImageData> cells;
    int e[6];
    img->GetExtent(e);
    cells->SetExtent(e[0], e[1] + 1, e[2], e[3] + 1, e[4], e[5] + 1);
    cells->SetOrigin(-0.5 + e[0] * 0.0, -0.5, -0.5);
    cells->GetCellData()->SetScalars(img->GetPointData()->GetScalars());
    Compare("cell data", cells, prop, nullptr, 40.0, glErrors);
  }

  Check(glErrors == 0, "no OpenGL error");
  return Failures() != 0;
}
