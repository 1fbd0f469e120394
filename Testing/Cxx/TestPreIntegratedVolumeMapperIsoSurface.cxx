// The isosurface blend mode (unshaded) against an analytic surface and VTK's ray caster,
// with a regression image:
// - a sphere's distance field |p| (65^3, spacing 1, centred on 0), iso-value r = 20, opaque
//   white: in a parallel view the hit surface's silhouette is a disc of radius r;
// - with an opaque plane z = h in front of the centre, rays end at the plane: the white
//   disc left is where the hit depth sqrt(r^2 - rho^2) is in front of h, radius
//   sqrt(r^2 - h^2) (the hit depth is checked against the analytic one);
// - two iso-values with partial opacities on the wavelet: each crossing composited front
//   to back with the iso-value's colour and uncorrected opacity, against VTK's ray caster
//   at sample distance 0.1, in both classification modes; a volume with no iso-value is
//   empty. The regression image is the sphere with the plane (pre-integrated).
#include "PreIntegrationMapperTestUtilities.h"

#include "vtkContourValues.h"
#include "vtkMath.h"
#include "vtkPlaneSource.h"
#include "vtkProperty.h"
#include "vtkRegressionTestImage.h"
#include "vtkTesting.h"

#include <cmath>
#include <cstdio>

namespace
{
using namespace preint_test;
const int Size = 200;
const double ParallelScale = 36.0; // world units from the centre to the window's top
const double Radius = 20.0;

// Parallel view down -z, the plane z = h (red, opaque) when h is given.
// With scene, the scene is kept there (the caller deletes it).
std::vector<unsigned char> Render(
  vtkVolumeMapper* m, vtkVolumeProperty* prop, bool plane, double h, Scene** scene = nullptr)
{
  m->SetBlendModeToIsoSurface();
  auto* s = new Scene(m, prop, Size, 0.0, 0.0);
  if (plane)
  {
    vtkNew<vtkPlaneSource> src;
    src->SetOrigin(-40.0, -40.0, h);
    src->SetPoint1(40.0, -40.0, h);
    src->SetPoint2(-40.0, 40.0, h);
    vtkNew<vtkPolyDataMapper> pm;
    pm->SetInputConnection(src->GetOutputPort());
    vtkNew<vtkActor> actor;
    actor->SetMapper(pm);
    actor->GetProperty()->SetColor(1.0, 0.0, 0.0);
    s->Renderer->AddActor(actor);
  }
  vtkCamera* cam = s->Renderer->GetActiveCamera();
  cam->ParallelProjectionOn();
  cam->SetFocalPoint(0.0, 0.0, 0.0);
  cam->SetPosition(0.0, 0.0, 200.0);
  cam->SetViewUp(0.0, 1.0, 0.0);
  cam->SetParallelScale(ParallelScale);
  cam->SetClippingRange(100.0, 300.0);
  std::vector<unsigned char> frame = Grab(s->Window);
  if (scene)
  {
    *scene = s;
  }
  else
  {
    delete s;
  }
  return frame;
}

// The radius in world units of the disc of white pixels (green > 128: not the red plane).
double WhiteRadius(const std::vector<unsigned char>& f)
{
  int count = 0;
  for (size_t i = 0; i + 2 < f.size(); i += 3)
  {
    count += f[i + 1] > 128 ? 1 : 0;
  }
  const double pixel = 2.0 * ParallelScale / Size;
  return std::sqrt(count / vtkMath::Pi()) * pixel;
}
}

int TestPreIntegratedVolumeMapperIsoSurface(int argc, char* argv[])
{
  vtkSmartPointer<vtkImageData> sphere = SphereDistance();
  vtkNew<vtkVolumeProperty> white;
  {
    vtkNew<vtkPiecewiseFunction> otf;
    otf->AddPoint(0.0, 1.0);
    otf->AddPoint(60.0, 1.0);
    vtkNew<vtkColorTransferFunction> ctf;
    ctf->AddRGBPoint(0.0, 1.0, 1.0, 1.0);
    ctf->AddRGBPoint(60.0, 1.0, 1.0, 1.0);
    white->SetScalarOpacity(otf);
    white->SetColor(ctf);
    white->SetInterpolationTypeToLinear();
    white->GetIsoSurfaceValues()->SetValue(0, Radius);
  }
  const double pixel = 2.0 * ParallelScale / Size;
  const double h = 12.0;
  for (int mode = 0; mode < 2; ++mode)
  {
    auto m = Ours(sphere, mode);
    EventCounter events;
    events.Watch(m);
    const double silhouette = WhiteRadius(Render(m, white, false, 0.0));
    const double cut = WhiteRadius(Render(m, white, true, h));
    const double expectedCut = std::sqrt(Radius * Radius - h * h);
    std::printf("%s: silhouette radius %.3f (analytic %.3f), behind the plane z = %g: %.3f "
                "(analytic %.3f); pixel %.3f\n",
      mode ? "post" : "pre", silhouette, Radius, h, cut, expectedCut, pixel);
    Check(std::abs(silhouette - Radius) < 0.5 * pixel, "the silhouette is the sphere's");
    Check(std::abs(cut - expectedCut) < 0.5 * pixel, "the hit depth is the sphere's");
    Check(events.Errors == 0 && events.Warnings == 0, "no error or warning: " + events.Last);
    Check(m->GetGLErrorCount() == 0, "no OpenGL error");
  }

  // No iso-value: nothing is drawn (as VTK's ray caster).
  {
    vtkNew<vtkVolumeProperty> none;
    none->DeepCopy(white);
    none->GetIsoSurfaceValues()->SetNumberOfContours(0);
    const std::vector<unsigned char> empty = Render(Ours(sphere), none, false, 0.0);
    Check(Lit(empty, 0) == 0, "no iso-value: nothing drawn");
  }

  // Two iso-values, partial opacities, on the wavelet: vs VTK's ray caster at d = 0.1.
  {
    vtkSmartPointer<vtkImageData> img = Wavelet(VTK_FLOAT);
    double range[2];
    img->GetScalarRange(range);
    vtkSmartPointer<vtkVolumeProperty> prop = SmoothProperty(range[0], range[1], 0.9);
    prop->GetScalarOpacity()->AddPoint(range[0], 0.2);
    prop->GetIsoSurfaceValues()->SetValue(0, range[0] + 0.55 * (range[1] - range[0]));
    prop->GetIsoSurfaceValues()->SetValue(1, range[0] + 0.7 * (range[1] - range[0]));
    auto rc = RayCaster(img, 0.1);
    rc->SetBlendModeToIsoSurface();
    Scene rs(rc, prop, 128);
    const std::vector<unsigned char> ref = Grab(rs.Window);
    // Limits: under the measured PSNRs (docs/mapper.md): a ray whose trilinear scalar dips
    // across an iso-value and back within one slab is missed by the linear slab.
    const double limits[2] = { 33.0, 38.0 }; // one slice per voxel, 0.25
    const double distances[2] = { 1.0, 0.25 };
    for (int mode = 0; mode < 2; ++mode)
    {
      for (int d = 0; d < 2; ++d)
      {
        auto m = Ours(img, mode);
        m->SetBlendModeToIsoSurface();
        m->SetSampleDistance(distances[d]);
        Scene s(m, prop, 128);
        const std::vector<unsigned char> frame = Grab(s.Window);
        const double p = PSNR(frame, ref);
        std::printf("wavelet, two iso-values, %s d=%g: PSNR vs ray caster %.2f dB (limit %.0f)\n",
          mode ? "post" : "pre", distances[d], p, limits[d]);
        Check(p > limits[d], "two iso-values: agrees with the ray caster");
        Check(Lit(frame, 4) > 1000, "two iso-values: drawn");
        Check(m->GetGLErrorCount() == 0, "no OpenGL error");
      }
    }
  }

  Scene* scene = nullptr;
  auto m = Ours(sphere);
  Render(m, white, true, h, &scene);
  const int retVal = vtkRegressionTestImage(scene->Window);
  delete scene;
  Check(retVal != vtkTesting::FAILED, "regression image");
  return Failures() != 0;
}
