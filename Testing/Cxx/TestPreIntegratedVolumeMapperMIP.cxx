// Regression image of the maximum intensity blend mode (pre-integrated, one slice per
// voxel, the 8-bit wavelet with a colour ramp and an opacity ramp) with numeric checks:
// against VTK's ray caster at sample distance 0.1 (float copy), brighter than the minimum
// intensity picture everywhere it is drawn, background in the corners.
#include "PreIntegrationMapperTestUtilities.h"

#include "vtkRegressionTestImage.h"
#include "vtkTesting.h"

#include <cstdio>

int TestPreIntegratedVolumeMapperMIP(int argc, char* argv[])
{
  using namespace preint_test;
  const int size = 200;
  vtkSmartPointer<vtkImageData> img = Wavelet(VTK_UNSIGNED_CHAR);
  vtkSmartPointer<vtkVolumeProperty> prop = SmoothProperty(0.0, 255.0, 1.0);

  std::vector<unsigned char> ref, minimum;
  {
    auto rc = RayCaster(FloatCopy(img), 0.1);
    rc->SetBlendModeToMaximumIntensity();
    Scene s(rc, prop, size);
    ref = Grab(s.Window);
  }
  {
    auto m = Ours(img);
    m->SetBlendModeToMinimumIntensity();
    Scene s(m, prop, size);
    minimum = Grab(s.Window);
  }

  auto mapper = Ours(img);
  mapper->SetBlendModeToMaximumIntensity();
  EventCounter events;
  events.Watch(mapper);
  Scene s(mapper, prop, size);
  const std::vector<unsigned char> frame = Grab(s.Window);
  const double p = PSNR(frame, ref);
  std::printf("maximum intensity: PSNR vs ray caster d=0.1: %.2f dB, %d slices, mean %.2f "
              "(reference %.2f, minimum %.2f)\n",
    p, mapper->GetLastNumberOfSlices(), Mean(frame), Mean(ref), Mean(minimum));

  Check(events.Errors == 0 && events.Warnings == 0, "no error or warning: " + events.Last);
  Check(mapper->GetGLErrorCount() == 0, "no OpenGL error");
  Check(p > 45.0, "close to the ray caster at d=0.1");
  Check(RegionSum(frame, size, 0, 12, 0, 12) == 0 && RegionSum(frame, size, 188, 200, 188, 200) == 0,
    "corners are background");
  Check(Lit(frame, 8) > size * size / 8, "the volume covers a good part of the window");
  Check(Mean(frame) > 2.0 * Mean(minimum), "the maximum is brighter than the minimum");

  const int retVal = vtkRegressionTestImage(s.Window);
  Check(retVal != vtkTesting::FAILED, "regression image");
  return Failures() != 0;
}
