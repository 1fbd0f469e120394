// The isosurface blend mode shaded (ShadeOn, the renderer's headlight), as VTK 9.1's
// isosurface mode lights its hits with the composite mode's lighting at the gradient:
// - a sphere's distance field |p| (65^3 float, spacing 1, centred on 0), iso-value r = 20,
//   opaque colour c, ka 0.2, kd 0.6, ks 0.3, power 20, in a parallel view down -z: pixels
//   at the centre, at 0.8 r and at 0.95 r match ka c + kd (n.L) c + ks (n.L)^p (clamped),
//   n the sphere's normal at the analytic hit and L VTK 9.1's headlight (from the ray's
//   box entry to the camera), within 4/255; the brightness falls off from the centre;
//   the centre is ka c + kd c + ks;
// - against VTK's ray caster (isosurface, ShadeOn, sample distance 0.1 voxel) on the
//   same sphere in a turned perspective view, in both classification modes and with 2
//   samples per slab (PSNR limit
//   under the measured value, docs/mapper.md);
// - no warning (the isosurface is no longer drawn unshaded with one).
#include "PreIntegrationMapperTestUtilities.h"

#include "vtkContourValues.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace
{
using namespace preint_test;
const int Size = 200;
const double ParallelScale = 36.0;
const double Radius = 20.0;
const double Colour[3] = { 0.8, 0.6, 0.4 };
const double Ka = 0.2, Kd = 0.6, Ks = 0.3, Power = 20.0;

vtkSmartPointer<vtkVolumeProperty> LitProperty()
{
  auto prop = vtkSmartPointer<vtkVolumeProperty>::New();
  vtkNew<vtkPiecewiseFunction> otf;
  otf->AddPoint(0.0, 1.0);
  otf->AddPoint(60.0, 1.0);
  vtkNew<vtkColorTransferFunction> ctf;
  ctf->AddRGBPoint(0.0, Colour[0], Colour[1], Colour[2]);
  ctf->AddRGBPoint(60.0, Colour[0], Colour[1], Colour[2]);
  prop->SetScalarOpacity(otf);
  prop->SetColor(ctf);
  prop->SetInterpolationTypeToLinear();
  prop->GetIsoSurfaceValues()->SetValue(0, Radius);
  prop->ShadeOn();
  prop->SetAmbient(Ka);
  prop->SetDiffuse(Kd);
  prop->SetSpecular(Ks);
  prop->SetSpecularPower(Power);
  return prop;
}

// Parallel view down -z from z = 200 (the box's front face is z = 32).
std::vector<unsigned char> RenderParallel(vtkVolumeMapper* m, vtkVolumeProperty* prop)
{
  m->SetBlendModeToIsoSurface();
  Scene s(m, prop, Size, 0.0, 0.0);
  vtkCamera* cam = s.Renderer->GetActiveCamera();
  cam->ParallelProjectionOn();
  cam->SetFocalPoint(0.0, 0.0, 0.0);
  cam->SetPosition(0.0, 0.0, 200.0);
  cam->SetViewUp(0.0, 1.0, 0.0);
  cam->SetParallelScale(ParallelScale);
  cam->SetClippingRange(100.0, 300.0);
  return Grab(s.Window);
}

// VTK 9.1's headlit colour (bytes) of the sphere's hit at pixel (i, j) of the parallel view.
void Expected(int i, int j, double rgb[3])
{
  const double pixel = 2.0 * ParallelScale / Size;
  const double x = (i + 0.5 - 0.5 * Size) * pixel;
  const double y = (j + 0.5 - 0.5 * Size) * pixel;
  const double n[3] = { x / Radius, y / Radius,
    std::sqrt(std::max(Radius * Radius - x * x - y * y, 0.0)) / Radius };
  double l[3] = { -x, -y, 200.0 - 32.0 };
  const double len = std::sqrt(l[0] * l[0] + l[1] * l[1] + l[2] * l[2]);
  const double nL = std::abs(n[0] * l[0] + n[1] * l[1] + n[2] * l[2]) / len; // two-sided
  for (int c = 0; c < 3; ++c)
  {
    const double v = Ka * Colour[c] + Kd * nL * Colour[c] + Ks * std::pow(nL, Power);
    rgb[c] = 255.0 * std::min(std::max(v, 0.0), 1.0);
  }
}
}

int TestPreIntegratedVolumeMapperIsoSurfaceShaded(int, char*[])
{
  vtkSmartPointer<vtkImageData> sphere = SphereDistance();
  vtkSmartPointer<vtkVolumeProperty> prop = LitProperty();
  const double pixel = 2.0 * ParallelScale / Size;
  const int columns[3] = { Size / 2, Size / 2 + static_cast<int>(0.8 * Radius / pixel),
    Size / 2 + static_cast<int>(0.95 * Radius / pixel) };
  for (int mode = 0; mode < 2; ++mode)
  {
    auto m = Ours(sphere, mode);
    EventCounter events;
    events.Watch(m);
    const std::vector<unsigned char> f = RenderParallel(m, prop);
    double sums[3] = { 0.0, 0.0, 0.0 };
    for (int k = 0; k < 3; ++k)
    {
      double e[3];
      Expected(columns[k], Size / 2, e);
      const unsigned char* px = &f[3 * (static_cast<size_t>(Size / 2) * Size + columns[k])];
      double worst = 0.0;
      for (int c = 0; c < 3; ++c)
      {
        worst = std::max(worst, std::abs(px[c] - e[c]));
        sums[k] += px[c];
      }
      std::printf("%s, pixel %d: (%d %d %d), expected (%.1f %.1f %.1f)\n", mode ? "post" : "pre",
        columns[k], px[0], px[1], px[2], e[0], e[1], e[2]);
      Check(worst <= 4.0, "the hit's colour is VTK 9.1's headlit colour");
    }
    // The centre: n = L, ka c + kd c + ks.
    for (int c = 0; c < 3; ++c)
    {
      const double centre = 255.0 * std::min((Ka + Kd) * Colour[c] + Ks, 1.0);
      Check(std::abs(f[3 * (static_cast<size_t>(Size / 2) * Size + Size / 2) + c] - centre) <= 4.0,
        "the centre is ka c + kd c + ks");
    }
    Check(sums[0] > sums[1] + 60.0 && sums[1] > sums[2] + 60.0,
      "the brightness falls off from the centre toward the silhouette");
    Check(events.Errors == 0 && events.Warnings == 0, "no error or warning: " + events.Last);
    Check(m->GetGLErrorCount() == 0, "no OpenGL error");
  }

  // Against VTK's ray caster at d = 0.1 voxel, a turned perspective view.
  auto rc = RayCaster(sphere, 0.1);
  rc->SetBlendModeToIsoSurface();
  Scene rs(rc, prop, 128);
  rs.Renderer->GetActiveCamera()->Zoom(2.5); // the sphere fills about half the window
  const std::vector<unsigned char> ref = Grab(rs.Window);
  const double limit = 50.0; // measured 52.8 dB in both modes (docs/mapper.md)
  for (int mode = 0; mode < 3; ++mode) // 2: pre-integrated, 2 samples per slab
  {
    auto m = Ours(sphere, mode == 1);
    m->SetSamplesPerSlab(mode == 2 ? 2 : 1);
    m->SetBlendModeToIsoSurface();
    Scene s(m, prop, 128);
    s.Renderer->GetActiveCamera()->Zoom(2.5);
    const std::vector<unsigned char> frame = Grab(s.Window);
    const double p = PSNR(frame, ref);
    std::printf("shaded sphere, %s: PSNR vs ray caster %.2f dB (limit %.0f), %d pixels drawn "
                "(ray caster %d), mean %.2f (ray caster %.2f)\n",
      mode == 1 ? "post" : (mode ? "pre k=2" : "pre"), p, limit, Lit(frame, 4), Lit(ref, 4), Mean(frame), Mean(ref));
    Check(p > limit, "the shaded isosurface agrees with VTK's ray caster");
    Check(Lit(frame, 4) > 6000, "the shaded isosurface is drawn");
    Check(m->GetGLErrorCount() == 0, "no OpenGL error");
  }
  return Failures() != 0;
}
