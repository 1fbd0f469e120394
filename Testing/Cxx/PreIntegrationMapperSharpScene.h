// The scene of the two regression-image tests (one per classification mode): an 8-bit
// vtkRTAnalyticSource volume with a sharp two-spike transfer function at one slice per
// voxel, checked against VTK's ray caster at sample distance 0.1 (on a float copy of the
// same values, so that its 8-bit texture filtering does not limit it) and against the
// other mode. The sampling is set explicitly (1 voxel, 1 sample per slab: the defaults
// before issue 12), so that the baselines pin that path; the defaults are tested
// numerically (TestMapperQuality.py, TestMapperDefaults.py, TestPresetQuality.py).
#ifndef PreIntegrationMapperSharpScene_h
#define PreIntegrationMapperSharpScene_h

#include "PreIntegrationMapperTestUtilities.h"

#include "vtkImageCast.h"
#include "vtkRegressionTestImage.h"
#include "vtkTesting.h"

#include <cstdio>

inline int RunSharpScene(int argc, char* argv[], int mode)
{
  using namespace preint_test;
  const int size = 200;
  vtkSmartPointer<vtkImageData> img = Wavelet(VTK_UNSIGNED_CHAR);
  vtkNew<vtkImageCast> toFloat;
  toFloat->SetInputData(img);
  toFloat->SetOutputScalarTypeToFloat();
  toFloat->Update();
  vtkSmartPointer<vtkVolumeProperty> prop = SharpProperty(0.0, 255.0);

  // VTK's ray caster, finely sampled: the reference.
  std::vector<unsigned char> ref;
  {
    auto rc = RayCaster(toFloat->GetOutput(), 0.1);
    Scene s(rc, prop, size);
    ref = Grab(s.Window);
  }
  // The other classification mode of ours, same slices.
  std::vector<unsigned char> other;
  {
    auto m = OursOneSlicePerVoxel(img, 1 - mode);
    Scene s(m, prop, size);
    other = Grab(s.Window);
  }

  auto mapper = OursOneSlicePerVoxel(img, mode);
  EventCounter events;
  events.Watch(mapper);
  Scene s(mapper, prop, size);
  const std::vector<unsigned char> img8 = Grab(s.Window);
  const double p = PSNR(img8, ref);
  const double pOther = PSNR(other, ref);
  std::printf("mode %s: PSNR vs ray caster d=0.1: %.2f dB (other mode %.2f dB), %d slices, "
              "mean %.2f (reference %.2f)\n",
    mapper->GetClassificationModeAsString(), p, pOther, mapper->GetLastNumberOfSlices(),
    Mean(img8), Mean(ref));

  Check(events.Errors == 0 && events.Warnings == 0, "no error or warning: " + events.Last);
  Check(mapper->GetGLErrorCount() == 0, "no OpenGL error");
  Check(mapper->GetEffectiveSampleDistance() == 1.0, "the set sample distance, 1 voxel");
  // The box's depth along the view is between 64 and 64 sqrt(3) voxels.
  Check(mapper->GetLastNumberOfSlices() >= 63 && mapper->GetLastNumberOfSlices() <= 111,
    "one slice per voxel");
  // The corners of the window lie outside the volume's projection: background only.
  Check(RegionSum(img8, size, 0, 12, 0, 12) == 0 && RegionSum(img8, size, 188, 200, 188, 200) == 0,
    "corners are background");
  Check(Lit(img8, 8) > size * size / 8, "the volume covers a good part of the window");
  if (mode == vtkPreIntegratedVolumeMapper::PreIntegrated)
  {
    // One slice per voxel on +-2-unit spikes: close to the fine ray caster, clearly
    // better than post-classification at the same slices (which shows rings).
    Check(p > 34.0, "pre-integrated close to the ray caster at d=0.1");
    Check(p > pOther + 8.0, "pre-integrated better than post-classification by > 8 dB");
  }
  else
  {
    Check(p < 30.0, "post-classification at one slice per voxel shows its rings");
    Check(pOther > p + 8.0, "pre-integrated better than post-classification by > 8 dB");
  }

  const int retVal = vtkRegressionTestImage(s.Window);
  Check(retVal != vtkTesting::FAILED, "regression image");
  return Failures() != 0;
}

#endif
