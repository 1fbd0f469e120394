// The blend modes maximum, minimum, average and additive intensity agree with VTK's ray
// caster at sample distance 0.1 (float data), in both classification modes, also with
// opaque geometry (rays end at its depth), a clipping plane and the camera inside; each
// differs from composite; the average's scalar range and the additive clamp act;
// SamplesPerSlab refines the maximum; the slice blend mode is refused with one warning (rendered composite).
#include "PreIntegrationMapperTestUtilities.h"

#include "vtkPlane.h"

#include <algorithm>
#include <cstdio>
#include <functional>

namespace
{
using namespace preint_test;
const int Size = 128;

struct Case
{
  const char* Name;
  int BlendMode;
  double MinPSNR[2]; // pre-integrated, post-classification
};

std::vector<unsigned char> Render(vtkVolumeMapper* m, vtkVolumeProperty* prop, int blend,
  const std::function<void(Scene&)>& setup)
{
  m->SetBlendMode(blend);
  Scene s(m, prop, Size);
  if (setup)
  {
    setup(s);
  }
  return Grab(s.Window);
}

void Compare(const std::string& name, vtkImageData* img, vtkVolumeProperty* prop, int blend,
  const double minPSNR[2], const std::function<void(vtkVolumeMapper*)>& configure,
  const std::function<void(Scene&)>& setup, std::vector<unsigned char>* preFrame = nullptr)
{
  auto vtkMapper = RayCaster(FloatCopy(img), 0.1);
  configure(vtkMapper);
  const std::vector<unsigned char> ref = Render(vtkMapper, prop, blend, setup);
  for (int mode = 0; mode < 2; ++mode)
  {
    auto ours = Ours(img, mode);
    configure(ours);
    EventCounter events;
    events.Watch(ours);
    const std::vector<unsigned char> frame = Render(ours, prop, blend, setup);
    const double p = PSNR(frame, ref);
    std::printf("%-36s %-4s PSNR vs ray caster %.2f dB (limit %.0f), lit %d / %d\n",
      name.c_str(), mode ? "post" : "pre", p, minPSNR[mode], Lit(frame, 4), Lit(ref, 4));
    Check(p > minPSNR[mode], name + (mode ? " post" : " pre") + ": agrees with the ray caster");
    Check(Lit(frame, 4) > 500, name + ": something is drawn");
    Check(events.Errors == 0 && events.Warnings == 0, name + ": no error or warning");
    Check(ours->GetGLErrorCount() == 0, name + ": no OpenGL error");
    if (mode == 0 && preFrame)
    {
      *preFrame = frame;
    }
  }
}
}

int TestPreIntegratedVolumeMapperBlendModes(int, char*[])
{
  vtkSmartPointer<vtkImageData> img = Wavelet(VTK_FLOAT);
  double range[2];
  img->GetScalarRange(range);
  vtkSmartPointer<vtkVolumeProperty> prop = SmoothProperty(range[0], range[1], 0.8);
  const auto none = [](vtkVolumeMapper*) {};

  // Limits: a few dB under the measured PSNRs (docs/mapper.md, "Blend modes and cropping").
  const Case cases[] = {
    { "maximum intensity", vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND, { 50.0, 50.0 } },
    { "minimum intensity", vtkVolumeMapper::MINIMUM_INTENSITY_BLEND, { 50.0, 45.0 } },
    { "average intensity", vtkVolumeMapper::AVERAGE_INTENSITY_BLEND, { 50.0, 45.0 } },
  };
  const std::vector<unsigned char> composite =
    Render(Ours(img), prop, vtkVolumeMapper::COMPOSITE_BLEND, nullptr);
  for (const Case& c : cases)
  {
    std::vector<unsigned char> frame;
    Compare(c.Name, img, prop, c.BlendMode, c.MinPSNR, none, nullptr, &frame);
    Check(PSNR(frame, composite) < 30.0, std::string(c.Name) + ": differs from composite");
  }

  // The average counts only the scalars in AverageIPScalarRange (the range's silhouette is
  // a discontinuity of the picture: a ray that grazes it gets a grey or nothing).
  const double avgLimits[2] = { 44.0, 44.0 };
  const double lo = range[0] + 0.4 * (range[1] - range[0]);
  Compare("average intensity, scalar range", img, prop, vtkVolumeMapper::AVERAGE_INTENSITY_BLEND,
    avgLimits, [lo, range](vtkVolumeMapper* m) { m->SetAverageIPScalarRange(lo, range[1]); },
    nullptr);

  // Additive: a faint property (the sum stays under 1), then a dense one (the clamp at 1).
  vtkSmartPointer<vtkVolumeProperty> faint = SmoothProperty(range[0], range[1], 0.01);
  std::vector<unsigned char> below, saturated;
  const double addLimits[2] = { 45.0, 35.0 };
  Compare("additive", img, faint, vtkVolumeMapper::ADDITIVE_BLEND, addLimits, none, nullptr,
    &below);
  const int brightest = *std::max_element(below.begin(), below.end());
  std::printf("additive, faint: brightest %d\n", brightest);
  Check(brightest < 250 && brightest > 60, "additive: under the clamp");
  Check(PSNR(below, composite) < 30.0, "additive: differs from composite");
  vtkSmartPointer<vtkVolumeProperty> dense = SmoothProperty(range[0], range[1], 0.8);
  dense->SetScalarOpacityUnitDistance(0.1);
  Compare("additive, clamped", img, dense, vtkVolumeMapper::ADDITIVE_BLEND, addLimits, none,
    nullptr, &saturated);
  Check(*std::max_element(saturated.begin(), saturated.end()) == 255, "additive clamps at 1");

  // Rays end at opaque geometry; the camera inside the volume.
  // (Post-classification takes the front sample of each slab, as VTK's ray caster at the
  // same spacing would: it misses the last stretch before the exit, where the wavelet is
  // lowest, hence the lower limit of the minimum from inside.)
  const double mipLimits[2] = { 45.0, 45.0 };
  const double insideLimits[2] = { 45.0, 35.0 };
  Compare("maximum intensity, opaque sphere", img, prop,
    vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND, mipLimits, none,
    [](Scene& s) { AddOpaqueSphere(s.Renderer, 0.0, 0.0, 0.0, 14.0); });
  const auto clip = [](vtkVolumeMapper* m) {
    vtkNew<vtkPlane> plane;
    plane->SetOrigin(0.0, 0.0, 0.0);
    plane->SetNormal(1.0, 1.0, 0.3);
    m->AddClippingPlane(plane);
  };
  Compare("maximum intensity, clipping plane", img, prop,
    vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND, mipLimits, clip, nullptr);
  Compare("average intensity, clipping plane", img, prop,
    vtkVolumeMapper::AVERAGE_INTENSITY_BLEND, avgLimits, clip, nullptr);
  Compare("minimum intensity, camera inside", img, prop,
    vtkVolumeMapper::MINIMUM_INTENSITY_BLEND, insideLimits, none,
    [](Scene& s) { PlaceCameraInside(s.Renderer); });
  Compare("additive, camera inside", img, faint, vtkVolumeMapper::ADDITIVE_BLEND, addLimits,
    none, [](Scene& s) { PlaceCameraInside(s.Renderer); });

  // SamplesPerSlab splits each slab in the blend modes too: on a sharp TF the maximum
  // missed between two samples shrinks (measured 38.8 -> 44.5 dB with 2 sub-slabs).
  {
    vtkSmartPointer<vtkVolumeProperty> sharp = SharpProperty(range[0], range[1]);
    auto rc = RayCaster(FloatCopy(img), 0.1);
    const std::vector<unsigned char> ref =
      Render(rc, sharp, vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND, nullptr);
    double p[2];
    for (int k = 1; k <= 2; ++k)
    {
      auto m = Ours(img);
      m->SetSamplesPerSlab(k); // at one slice per voxel: k samples 1 / k apart
      m->SetSampleDistance(1.0 / k);
      p[k - 1] = PSNR(Render(m, sharp, vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND, nullptr), ref);
      Check(m->GetGLErrorCount() == 0, "samples per slab: no OpenGL error");
    }
    std::printf("maximum intensity, sharp TF: %.2f dB, 2 samples per slab %.2f dB\n", p[0], p[1]);
    Check(p[0] > 36.0 && p[1] > p[0] + 3.0, "maximum intensity: SamplesPerSlab 2 is closer");
  }

  // The blend modes' texture (4096 x 2 RGBA32F) is counted and released.
  {
    auto m = Ours(img);
    m->SetBlendModeToMaximumIntensity();
    Scene s(m, prop, 64);
    Grab(s.Window);
    const vtkIdType held = m->GetOtherGraphicsMemorySize();
    m->ReleaseGraphicsResources(s.Window);
    std::printf("maximum intensity: other graphics memory %lld bytes, %lld after release\n",
      static_cast<long long>(held), static_cast<long long>(m->GetOtherGraphicsMemorySize()));
    Check(held >= 4096 * 2 * 16, "the blend texture is counted");
    Check(m->GetOtherGraphicsMemorySize() == 0, "released");
  }

  // The slice blend mode is not supported: one warning, the composite picture.
  {
    auto m = Ours(img);
    EventCounter events;
    events.Watch(m);
    const std::vector<unsigned char> slice =
      Render(m, prop, vtkVolumeMapper::SLICE_BLEND, nullptr);
    Render(m, prop, vtkVolumeMapper::SLICE_BLEND, nullptr);
    Check(events.Warnings == 1 && events.Errors == 0, "slice blend: one warning");
    Check(events.Last.find("SLICE_BLEND") != std::string::npos, "slice blend: named");
    Check(PSNR(slice, composite) > 60.0, "slice blend: rendered composite");
  }
  return Failures() != 0;
}
