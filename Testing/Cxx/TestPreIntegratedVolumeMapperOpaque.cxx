// Opaque geometry in the renderer hides and cuts the volume: an opaque sphere inside the
// volume and a plane through it. Regression image, plus: agreement with VTK's ray caster
// (which ends its rays at the depth buffer) at d=0.1; where the volume lies entirely
// behind an opaque polygon, the polygon's pixels are exactly as without the volume.
#include "PreIntegrationMapperTestUtilities.h"

#include "vtkActor.h"
#include "vtkPlaneSource.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRegressionTestImage.h"
#include "vtkTesting.h"

#include <cstdio>

namespace
{
using namespace preint_test;

void AddGeometry(vtkRenderer* ren, double planeZ)
{
  AddOpaqueSphere(ren, 4.0, -3.0, 2.0, 14.0, 48)->GetProperty()->SetColor(0.9, 0.9, 0.3);

  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-45.0, -45.0, planeZ);
  plane->SetPoint1(45.0, -45.0, planeZ + 20.0);
  plane->SetPoint2(-45.0, 10.0, planeZ);
  vtkNew<vtkPolyDataMapper> pm;
  pm->SetInputConnection(plane->GetOutputPort());
  vtkNew<vtkActor> pa;
  pa->SetMapper(pm);
  pa->GetProperty()->SetColor(0.3, 0.5, 0.9);
  ren->AddActor(pa);
}
}

int TestPreIntegratedVolumeMapperOpaque(int argc, char* argv[])
{
  const int size = 200;
  vtkSmartPointer<vtkImageData> img = Wavelet(VTK_UNSIGNED_CHAR);
  vtkSmartPointer<vtkVolumeProperty> prop = SmoothProperty(0.0, 255.0, 0.12);

  std::vector<unsigned char> ref, refPost;
  {
    auto rc = RayCaster(FloatCopy(img), 0.1);
    Scene s(rc, prop, size);
    AddGeometry(s.Renderer, -10.0);
    ref = Grab(s.Window);
  }
  std::vector<unsigned char> post;
  int glErrors = 0;
  {
    auto m = Ours(img, 1);
    Scene s(m, prop, size);
    AddGeometry(s.Renderer, -10.0);
    post = Grab(s.Window);
    glErrors += m->GetGLErrorCount();
  }

  // The volume entirely behind the plane (moved back): the plane's pixels stay exact.
  {
    auto m = Ours(img, 0);
    Scene s(m, prop, size, 0.0, 0.0); // looking down -z
    vtkNew<vtkRenderer> alone;
    s.Volume->SetPosition(0.0, 0.0, -200.0);
    vtkNew<vtkPlaneSource> plane;
    plane->SetOrigin(-20.0, -20.0, 0.0);
    plane->SetPoint1(20.0, -20.0, 0.0);
    plane->SetPoint2(-20.0, 20.0, 0.0);
    vtkNew<vtkPolyDataMapper> pm;
    pm->SetInputConnection(plane->GetOutputPort());
    vtkNew<vtkActor> pa;
    pa->SetMapper(pm);
    s.Renderer->AddActor(pa);
    s.Renderer->ResetCamera();
    const std::vector<unsigned char> both = Grab(s.Window);
    s.Volume->VisibilityOff();
    const std::vector<unsigned char> planeOnly = Grab(s.Window);
    // The plane's pixels: those lit without the volume (the background is black).
    double diff = 0.0;
    int planePixels = 0;
    for (size_t i = 0; i + 2 < planeOnly.size(); i += 3)
    {
      if (planeOnly[i] || planeOnly[i + 1] || planeOnly[i + 2])
      {
        ++planePixels;
        for (size_t c = 0; c < 3; ++c)
        {
          diff += std::abs(static_cast<int>(both[i + c]) - static_cast<int>(planeOnly[i + c]));
        }
      }
    }
    Check(planePixels > 1000, "the plane covers part of the window");
    std::printf("volume behind the polygon: sum |difference| %g, lit %d / %d\n", diff,
      Lit(both), Lit(planeOnly));
    Check(diff == 0.0, "a volume behind an opaque polygon does not show through it");
    Check(Lit(both) > Lit(planeOnly), "the volume shows around the polygon");
    glErrors += m->GetGLErrorCount();
  }

  auto m = Ours(img, 0);
  EventCounter events;
  events.Watch(m);
  Scene s(m, prop, size);
  AddGeometry(s.Renderer, -10.0);
  const std::vector<unsigned char> pre = Grab(s.Window);
  glErrors += m->GetGLErrorCount();
  const double p = PSNR(pre, ref), pPost = PSNR(post, ref);
  std::printf("opaque sphere and plane: PSNR vs ray caster d=0.1: pre %.2f dB, post %.2f dB\n", p,
    pPost);
  Check(p > 42.0, "pre-integrated agrees with the ray caster around opaque geometry");
  Check(pPost > 40.0, "post-classification agrees with the ray caster around opaque geometry");
  Check(events.Errors == 0 && events.Warnings == 0, "no error or warning: " + events.Last);
  Check(glErrors == 0, "no OpenGL error");

  const int retVal = vtkRegressionTestImage(s.Window);
  Check(retVal != vtkTesting::FAILED, "regression image");
  return Failures() != 0;
}
