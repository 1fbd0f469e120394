// Clipping planes (AddClippingPlane: the part on the normal's side is kept, slabs are
// cut at the plane) and cropping (VTK_CROP_SUBVOLUME) agree with VTK's ray caster; what
// is clipped away is empty; other cropping flags crop (no warning).
#include "PreIntegrationMapperTestUtilities.h"

#include "vtkPlane.h"

#include <cstdio>
#include <functional>

namespace
{
using namespace preint_test;
const int Size = 150;

// straight: looking down -z, x to the right; else an oblique view (no box face seen
// edge-on, where the two renderers may differ on a one-pixel line).
std::vector<unsigned char> Render(vtkVolumeMapper* m, vtkVolumeProperty* prop,
  const std::function<void(vtkVolumeMapper*)>& setup, bool straight = false)
{
  setup(m);
  Scene s(m, prop, Size, straight ? 0.0 : 30.0, straight ? 0.0 : 20.0);
  return Grab(s.Window);
}

void Compare(const std::string& name, vtkImageData* img, vtkVolumeProperty* prop,
  const std::function<void(vtkVolumeMapper*)>& setup, double minPSNR)
{
  const std::vector<unsigned char> ref = Render(RayCaster(FloatCopy(img), 0.1), prop, setup);
  for (int mode = 0; mode < 2; ++mode)
  {
    auto ours = Ours(img, mode);
    EventCounter events;
    events.Watch(ours);
    const std::vector<unsigned char> frame = Render(ours, prop, setup);
    const double p = PSNR(frame, ref);
    std::printf("%-28s %-4s PSNR vs ray caster %.2f dB, lit %d / %d\n", name.c_str(),
      mode ? "post" : "pre", p, Lit(frame, 4), Lit(ref, 4));
    Check(p > minPSNR, name + ": agrees with the ray caster");
    Check(events.Errors == 0 && events.Warnings == 0, name + ": no error or warning");
    Check(ours->GetGLErrorCount() == 0, name + ": no OpenGL error");
  }
}
}

int TestPreIntegratedVolumeMapperClipping(int, char*[])
{
  vtkSmartPointer<vtkImageData> img = Wavelet(VTK_UNSIGNED_CHAR);
  vtkSmartPointer<vtkVolumeProperty> prop = SmoothProperty(0.0, 255.0, 0.3);

  const std::vector<unsigned char> full = Render(Ours(img), prop, [](vtkVolumeMapper*) {});
  const std::vector<unsigned char> fullStraight =
    Render(Ours(img), prop, [](vtkVolumeMapper*) {}, true);

  // Keep x >= 2: the left part of the picture is empty.
  auto keepRight = [](vtkVolumeMapper* m) {
    vtkNew<vtkPlane> plane;
    plane->SetOrigin(2.0, 0.0, 0.0);
    plane->SetNormal(1.0, 0.0, 0.0);
    m->AddClippingPlane(plane);
  };
  Compare("one clipping plane", img, prop, keepRight, 40.0);
  const std::vector<unsigned char> half = Render(Ours(img), prop, keepRight, true);
  Check(RegionSum(half, Size, 0, Size * 45 / 100, 0, Size) == 0, "the clipped half is empty");
  Check(RegionSum(half, Size, Size * 60 / 100, Size, 0, Size) > 0.5 *
      RegionSum(fullStraight, Size, Size * 60 / 100, Size, 0, Size),
    "the kept half is drawn");

  Compare("two oblique clipping planes", img, prop,
    [](vtkVolumeMapper* m) {
      vtkNew<vtkPlane> a, b;
      a->SetOrigin(0.0, 0.0, 0.0);
      a->SetNormal(1.0, 1.0, 0.3);
      b->SetOrigin(0.0, -10.0, 5.0);
      b->SetNormal(-0.2, 1.0, -1.0);
      m->AddClippingPlane(a);
      m->AddClippingPlane(b);
    },
    40.0);

  auto subVolume = [](vtkVolumeMapper* m) {
    m->CroppingOn();
    m->SetCroppingRegionPlanes(-10.0, 20.0, -32.0, 31.0, -32.0, 5.0);
    m->SetCroppingRegionFlagsToSubVolume();
  };
  Compare("cropping (subvolume)", img, prop, subVolume, 40.0);
  const std::vector<unsigned char> cropped = Render(Ours(img), prop, subVolume, true);
  Check(RegionSum(cropped, Size, 0, Size * 30 / 100, 0, Size) == 0, "cropped away on the left");
  Check(Lit(cropped, 4) > 1000, "the subvolume is drawn");

  // Other cropping flags crop too (TestPreIntegratedVolumeMapperCropping compares each
  // with the ray caster): no warning, and the fence differs from the whole volume.
  {
    auto m = Ours(img);
    EventCounter events;
    events.Watch(m);
    const std::vector<unsigned char> fence = Render(m, prop, [](vtkVolumeMapper* v) {
      v->CroppingOn();
      v->SetCroppingRegionPlanes(-10.0, 20.0, -10.0, 10.0, -32.0, 5.0);
      v->SetCroppingRegionFlagsToFence();
    });
    Check(events.Warnings == 0 && events.Errors == 0, "fence cropping: no warning");
    std::printf("fence cropping vs uncropped: PSNR %.2f dB\n", PSNR(fence, full));
    Check(PSNR(fence, full) < 30.0, "fence cropping crops");
  }
  return Failures() != 0;
}
