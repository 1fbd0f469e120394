// Early ray termination: the same picture with it on and off (>= 50 dB) on an opaque
// scene, with perspective and parallel views, the camera inside, opaque geometry, a
// clipping plane, empty-space skipping, shading, cropping, post-classification, no
// back-sample reuse, sub-slabs and the isosurface mode; and the terminated fragments are
// really skipped: an occlusion query (GL_SAMPLES_PASSED) around the frame counts far fewer
// fragments with it on (the masks' fragments fail the depth test, so they are not counted:
// without termination, or with masks that the slices did not honour, the count would be
// the same as off's). On a transparent scene nothing terminates (the same pixels and
// fragment count), and the frame after the first rests (no masks: the first found no
// opaque pixel; TestMapperTerminationRest.py follows the rest over frames); the maximum, minimum, average and additive modes never terminate.
#include "PreIntegrationMapperTestUtilities.h"

#include "vtkContourValues.h"
#include "vtkPlane.h"
#include "vtkPreIntegrationGL.h"

#include <cstdio>
#include <functional>

namespace
{
using namespace preint_test;

// Opacity 0 below start (a fraction of [lo, hi]), rising to 1 a fifth of the range later:
// the wavelet's core is opaque within a few voxels.
vtkSmartPointer<vtkVolumeProperty> OpaqueProperty(double lo, double hi, double start)
{
  auto prop = vtkSmartPointer<vtkVolumeProperty>::New();
  vtkNew<vtkPiecewiseFunction> otf;
  vtkNew<vtkColorTransferFunction> ctf;
  const double a = lo + start * (hi - lo), b = a + 0.2 * (hi - lo);
  otf->AddPoint(lo, 0.0);
  otf->AddPoint(a, 0.0);
  otf->AddPoint(b, 1.0);
  otf->AddPoint(hi, 1.0);
  ctf->AddRGBPoint(lo, 0.2, 0.4, 1.0);
  ctf->AddRGBPoint(b, 1.0, 0.6, 0.2);
  ctf->AddRGBPoint(hi, 1.0, 1.0, 0.9);
  prop->SetScalarOpacity(otf);
  prop->SetColor(ctf);
  prop->SetInterpolationTypeToLinear();
  return prop;
}

struct Frame
{
  std::vector<unsigned char> Pixels;
  unsigned int Samples = 0; // fragments that passed every test, all passes of the frame
  bool Terminated = false;
  int Masks = 0;
  double Skipped = 0.0;
};

using Setup = std::function<void(Scene&, vtkPreIntegratedVolumeMapper*)>;

// One frame of img under prop, after a warm-up frame (shaders, textures), with early ray
// termination on or off.
Frame Render(vtkImageData* img, vtkVolumeProperty* prop, const Setup& setup, bool on,
  const std::string& what, int mode = vtkPreIntegratedVolumeMapper::PreIntegrated)
{
  auto m = Ours(img, mode);
  m->SetEarlyRayTermination(on);
  Scene s(m, prop, 160);
  setup(s, m);
  s.Window->Render();
  s.Window->MakeCurrent();
  GLuint query = 0;
  glGenQueries(1, &query);
  glBeginQuery(GL_SAMPLES_PASSED, query);
  s.Window->Render();
  glEndQuery(GL_SAMPLES_PASSED);
  Frame f;
  glGetQueryObjectuiv(query, GL_QUERY_RESULT, &f.Samples);
  glDeleteQueries(1, &query);
  f.Pixels = Grab(s.Window, false);
  f.Terminated = m->GetLastEarlyRayTermination();
  f.Masks = m->GetLastNumberOfTerminationPasses();
  f.Skipped = m->GetLastSkippedBrickFraction();
  Check(m->GetGLErrorCount() == 0, what + ": no OpenGL error");
  Check(!f.Terminated || on, what + ": no termination when off");
  return f;
}
}

int TestPreIntegratedVolumeMapperTermination(int, char*[])
{
  vtkSmartPointer<vtkImageData> img = Wavelet(VTK_UNSIGNED_CHAR);
  vtkSmartPointer<vtkVolumeProperty> opaque = OpaqueProperty(0.0, 255.0, 0.3);
  // Opacity only above the middle: the corners' bricks are empty (skipped).
  vtkSmartPointer<vtkVolumeProperty> cored = OpaqueProperty(0.0, 255.0, 0.5);
  vtkSmartPointer<vtkVolumeProperty> shaded = OpaqueProperty(0.0, 255.0, 0.3);
  shaded->ShadeOn();
  const int pre = vtkPreIntegratedVolumeMapper::PreIntegrated;
  const int post = vtkPreIntegratedVolumeMapper::PostClassification;

  struct Case
  {
    std::string Name;
    vtkVolumeProperty* Property;
    Setup Apply;
    int Mode;
  };
  const Setup none = [](Scene&, vtkPreIntegratedVolumeMapper*) {};
  const std::vector<Case> cases = {
    { "perspective", opaque, none, pre },
    { "parallel", opaque,
      [](Scene& s, vtkPreIntegratedVolumeMapper*) {
        s.Renderer->GetActiveCamera()->ParallelProjectionOn();
      },
      pre },
    { "camera inside", opaque,
      [](Scene& s, vtkPreIntegratedVolumeMapper*) { PlaceCameraInside(s.Renderer); }, pre },
    { "opaque sphere", opaque,
      [](Scene& s, vtkPreIntegratedVolumeMapper*) {
        AddOpaqueSphere(s.Renderer, 5.0, 0.0, 3.0, 16.0);
      },
      pre },
    { "clipping plane", opaque,
      [](Scene&, vtkPreIntegratedVolumeMapper* m) {
        vtkNew<vtkPlane> plane;
        plane->SetOrigin(3.0, 0.0, 0.0);
        plane->SetNormal(-1.0, 0.2, 0.1);
        m->AddClippingPlane(plane);
      },
      pre },
    { "empty space", cored, none, pre },
    { "shaded", shaded, none, pre },
    { "shaded post", shaded, none, post },
    { "cropping", opaque,
      [](Scene&, vtkPreIntegratedVolumeMapper* m) {
        m->CroppingOn();
        m->SetCroppingRegionPlanes(-20.0, 10.0, -15.0, 12.0, -10.0, 8.0);
        m->SetCroppingRegionFlagsToCross();
      },
      pre },
    { "post-classification", opaque, none, post },
    { "no reuse", opaque,
      [](Scene&, vtkPreIntegratedVolumeMapper* m) { m->ReuseBackSamplesOff(); }, pre },
    { "2 samples per slab", opaque,
      [](Scene&, vtkPreIntegratedVolumeMapper* m) { m->SetSamplesPerSlab(2); }, pre },
    { "isosurface", opaque,
      [](Scene& s, vtkPreIntegratedVolumeMapper* m) {
        m->SetBlendModeToIsoSurface();
        s.Volume->GetProperty()->GetIsoSurfaceValues()->SetValue(0, 150.0);
      },
      pre },
  };
  for (const Case& c : cases)
  {
    const Frame off = Render(img, c.Property, c.Apply, false, c.Name, c.Mode);
    const Frame on = Render(img, c.Property, c.Apply, true, c.Name, c.Mode);
    const double p = PSNR(off.Pixels, on.Pixels);
    const double ratio = off.Samples > 0 ? static_cast<double>(on.Samples) / off.Samples : 1.0;
    std::printf("%-20s on vs off %6.2f dB, fragments on / off %u / %u = %.2f, masks %d, "
                "skipped %.2f, lit %d\n",
      c.Name.c_str(), p, on.Samples, off.Samples, ratio, on.Masks, on.Skipped,
      Lit(on.Pixels, 4));
    Check(on.Terminated && on.Masks > 0, c.Name + ": rays terminated");
    Check(p >= 50.0, c.Name + ": the same picture with and without early ray termination");
    Check(Lit(on.Pixels, 4) > 1000, c.Name + ": the volume is drawn");
    // The opaque core hides most of the slices behind it: 0.25 to 0.63 of the fragments
    // are left (the fewer pixels reach opacity, the more), where skipping nothing gives 1.
    Check(ratio < 0.7, c.Name + ": far fewer fragments with early ray termination");
    if (c.Name == "empty space")
    {
      Check(on.Skipped > 0.0, "empty space: bricks skipped");
    }
  }

  // A transparent scene: no pixel reaches the threshold, so nothing changes; the warm-up
  // frame's last mask counted no opaque pixel, so the measured frame rests.
  {
    vtkSmartPointer<vtkVolumeProperty> faint = SmoothProperty(0.0, 255.0, 0.02);
    const Frame off = Render(img, faint, none, false, "transparent");
    const Frame on = Render(img, faint, none, true, "transparent");
    std::printf("transparent          fragments on / off %u / %u, masks %d\n", on.Samples,
      off.Samples, on.Masks);
    Check(!on.Terminated && on.Masks == 0, "transparent: termination rests (no masks)");
    Check(on.Pixels == off.Pixels, "transparent: the same pixels");
    Check(on.Samples == off.Samples, "transparent: the same fragments (the masks pass none)");
  }

  // Sums, maxima and minima are never done: no termination, the same pixels.
  const std::vector<std::pair<std::string, Setup>> unterminated = {
    { "maximum",
      [](Scene&, vtkPreIntegratedVolumeMapper* m) { m->SetBlendModeToMaximumIntensity(); } },
    { "minimum",
      [](Scene&, vtkPreIntegratedVolumeMapper* m) { m->SetBlendModeToMinimumIntensity(); } },
    { "average",
      [](Scene&, vtkPreIntegratedVolumeMapper* m) { m->SetBlendModeToAverageIntensity(); } },
    { "additive", [](Scene&, vtkPreIntegratedVolumeMapper* m) { m->SetBlendModeToAdditive(); } },
  };
  for (const auto& c : unterminated)
  {
    const Frame off = Render(img, opaque, c.second, false, c.first);
    const Frame on = Render(img, opaque, c.second, true, c.first);
    Check(!on.Terminated && on.Masks == 0, c.first + ": no termination");
    Check(on.Pixels == off.Pixels, c.first + ": the same pixels");
  }

  // A mask every slice stops more fragments than one every 64, for the same picture.
  {
    const Frame every = Render(img, opaque,
      [](Scene&, vtkPreIntegratedVolumeMapper* m) { m->SetEarlyRayTerminationInterval(1); },
      true, "interval 1");
    const Frame rare = Render(img, opaque,
      [](Scene&, vtkPreIntegratedVolumeMapper* m) { m->SetEarlyRayTerminationInterval(64); },
      true, "interval 64");
    std::printf("interval 1 / 64: fragments %u / %u, masks %d / %d, %.2f dB\n", every.Samples,
      rare.Samples, every.Masks, rare.Masks, PSNR(every.Pixels, rare.Pixels));
    Check(every.Samples < rare.Samples, "interval 1 stops more fragments than 64");
    Check(every.Masks > rare.Masks, "interval 1 makes more masks");
    Check(PSNR(every.Pixels, rare.Pixels) >= 50.0, "intervals 1 and 64: the same picture");
  }
  return Failures() != 0;
}
