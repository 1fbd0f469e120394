// The scene of the two shaded regression-image tests (one per classification mode): the
// float vtkRTAnalyticSource volume, a sharp two-spike transfer function, ShadeOn (ka 0.2,
// kd 0.7, ks 0.3, p 20) under the renderer's automatic headlight, one slice per voxel;
// checked against VTK's shaded ray caster at sample distance 0.1 (fine) and 1 (the same
// sampling), against the same scene unshaded and against the other mode.
#ifndef PreIntegrationMapperShadedScene_h
#define PreIntegrationMapperShadedScene_h

#include "PreIntegrationMapperTestUtilities.h"

#include "vtkRegressionTestImage.h"
#include "vtkTesting.h"

#include <cstdio>

inline void ShadeProperty(vtkVolumeProperty* prop)
{
  prop->ShadeOn();
  prop->SetAmbient(0.2);
  prop->SetDiffuse(0.7);
  prop->SetSpecular(0.3);
  prop->SetSpecularPower(20.0);
}

inline int RunShadedScene(int argc, char* argv[], int mode)
{
  using namespace preint_test;
  const int size = 200;
  vtkSmartPointer<vtkImageData> img = Wavelet(VTK_FLOAT);
  vtkSmartPointer<vtkVolumeProperty> prop = SharpProperty(37.0, 277.0);
  vtkSmartPointer<vtkVolumeProperty> flat = SharpProperty(37.0, 277.0);
  ShadeProperty(prop);

  std::vector<unsigned char> fine, same, unshaded, other;
  {
    Scene s(RayCaster(img, 0.1), prop, size);
    fine = Grab(s.Window);
  }
  {
    Scene s(RayCaster(img, 1.0), prop, size);
    same = Grab(s.Window);
  }
  {
    Scene s(OursOneSlicePerVoxel(img, mode), flat, size);
    unshaded = Grab(s.Window);
  }
  {
    Scene s(OursOneSlicePerVoxel(img, 1 - mode), prop, size);
    other = Grab(s.Window);
  }

  auto mapper = OursOneSlicePerVoxel(img, mode);
  EventCounter events;
  events.Watch(mapper);
  Scene s(mapper, prop, size);
  const std::vector<unsigned char> img8 = Grab(s.Window);
  const double pFine = PSNR(img8, fine);
  const double pSame = PSNR(img8, same);
  const double pVtk = PSNR(same, fine);
  const double pOther = PSNR(other, fine);
  const double pUnshaded = PSNR(img8, unshaded);
  std::printf("shaded %s: PSNR vs shaded ray caster d=0.1 %.2f dB (ray caster d=1: %.2f, other "
              "mode %.2f), vs ray caster d=1 %.2f, vs ours unshaded %.2f; mean %.2f "
              "(reference %.2f); gradient texture %lld bytes\n",
    mapper->GetClassificationModeAsString(), pFine, pVtk, pOther, pSame, pUnshaded, Mean(img8),
    Mean(fine), static_cast<long long>(mapper->GetGradientTextureMemorySize()));

  Check(events.Errors == 0 && events.Warnings == 0,
    "no error or warning (no 'not supported'): " + events.Last);
  Check(mapper->GetGLErrorCount() == 0, "no OpenGL error");
  Check(mapper->GetGradientTextureMemorySize() == 6 * 64 * 64 * 64, "gradient texture made");
  Check(RegionSum(img8, size, 0, 12, 0, 12) == 0, "corners are background");
  Check(Lit(img8, 8) > size * size / 8, "the volume covers a good part of the window");
  Check(pUnshaded < 30.0, "shading changes the picture");
  if (mode == vtkPreIntegratedVolumeMapper::PreIntegrated)
  {
    Check(pFine > 34.0, "pre-integrated shaded close to the fine shaded ray caster");
    Check(pFine > pOther + 8.0, "pre-integrated better than post-classification by > 8 dB");
  }
  else
  {
    // Per-sample shading as VTK's ray caster (whose samples lie elsewhere along the
    // rays: pSame is printed only): as far from the fine ray caster as VTK at d=1.
    Check(std::abs(pFine - pVtk) < 1.5, "as far from the fine ray caster as VTK at d=1");
    Check(pOther > pFine + 8.0, "pre-integrated better than post-classification by > 8 dB");
  }
  const int retVal = vtkRegressionTestImage(s.Window);
  Check(retVal != vtkTesting::FAILED, "regression image");
  return Failures() != 0;
}

#endif
