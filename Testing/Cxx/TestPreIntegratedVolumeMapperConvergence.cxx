// One slice per voxel against four slices per voxel of the same mapper: on a smooth
// transfer function both modes are already converged; on a sharp one pre-integration is
// much closer to its fine image than post-classification is to its own (whose rings move
// with the slices).
#include "PreIntegrationMapperTestUtilities.h"

#include <cstdio>

int TestPreIntegratedVolumeMapperConvergence(int, char*[])
{
  using namespace preint_test;
  vtkSmartPointer<vtkImageData> img = Wavelet(VTK_UNSIGNED_CHAR);
  auto render = [&](vtkVolumeProperty* prop, int mode, double d) {
    auto m = Ours(img, mode);
    m->SetSampleDistance(d);
    Scene s(m, prop, 160);
    std::vector<unsigned char> frame = Grab(s.Window);
    Check(m->GetGLErrorCount() == 0, "no OpenGL error");
    return frame;
  };
  double p[2][2]; // [smooth, sharp][pre, post]
  for (int sharp = 0; sharp < 2; ++sharp)
  {
    vtkSmartPointer<vtkVolumeProperty> prop =
      sharp ? SharpProperty(0.0, 255.0) : SmoothProperty(0.0, 255.0);
    for (int mode = 0; mode < 2; ++mode)
    {
      p[sharp][mode] = PSNR(render(prop, mode, 1.0), render(prop, mode, 0.25));
      std::printf("%s TF, %s: 1 vs 4 slices per voxel %.2f dB\n", sharp ? "sharp" : "smooth",
        mode ? "post-classification" : "pre-integrated", p[sharp][mode]);
    }
  }
  Check(p[0][0] > 50.0 && p[0][1] > 40.0, "smooth TF: one slice per voxel is converged");
  Check(p[1][0] > 35.0, "sharp TF: pre-integrated at one slice per voxel is close to 4");
  Check(p[1][0] > p[1][1] + 8.0, "sharp TF: post-classification is far from its fine image");
  return Failures() != 0;
}
