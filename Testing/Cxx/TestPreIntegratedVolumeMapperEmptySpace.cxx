// Empty-space skipping leaves out bricks that are transparent for the transfer function
// and changes nothing in the picture: on a transfer function that leaves most of the
// volume transparent the images with and without skipping are the same (both modes,
// perspective and parallel, camera inside, cropped, clipped, with opaque geometry).
#include "PreIntegrationMapperTestUtilities.h"

#include "vtkImageCast.h"
#include "vtkImageGaussianSource.h"
#include "vtkPlane.h"

#include <cstdio>
#include <functional>

namespace
{
using namespace preint_test;

// An 8-bit Gaussian blob off the centre of a 64^3 volume.
vtkSmartPointer<vtkImageData> Blob()
{
  vtkNew<vtkImageGaussianSource> blob;
  blob->SetWholeExtent(-32, 31, -32, 31, -32, 31);
  blob->SetCenter(8.0, -5.0, 3.0);
  blob->SetMaximum(255.0);
  blob->SetStandardDeviation(11.0);
  vtkNew<vtkImageCast> cast;
  cast->SetInputConnection(blob->GetOutputPort());
  cast->SetOutputScalarTypeToUnsignedChar();
  cast->Update();
  return cast->GetOutput();
}

// A single narrow spike high in the range: a shell around the blob's centre, so most
// bricks hold no value near it.
vtkSmartPointer<vtkVolumeProperty> Spike()
{
  auto prop = vtkSmartPointer<vtkVolumeProperty>::New();
  vtkNew<vtkPiecewiseFunction> otf;
  otf->AddPoint(0.0, 0.0);
  otf->AddPoint(176.0, 0.0);
  otf->AddPoint(180.0, 0.9);
  otf->AddPoint(184.0, 0.0);
  otf->AddPoint(255.0, 0.0);
  vtkNew<vtkColorTransferFunction> ctf;
  ctf->AddRGBPoint(0.0, 0.2, 0.4, 1.0);
  ctf->AddRGBPoint(255.0, 1.0, 0.7, 0.3);
  prop->SetScalarOpacity(otf);
  prop->SetColor(ctf);
  prop->SetInterpolationTypeToLinear();
  return prop;
}
}

int TestPreIntegratedVolumeMapperEmptySpace(int, char*[])
{
  vtkSmartPointer<vtkImageData> img = Blob();
  vtkSmartPointer<vtkVolumeProperty> prop = Spike();

  const std::vector<std::pair<std::string, std::function<void(Scene&, vtkVolumeMapper*)>>>
    cases = {
      { "perspective", [](Scene&, vtkVolumeMapper*) {} },
      { "parallel",
        [](Scene& s, vtkVolumeMapper*) { s.Renderer->GetActiveCamera()->ParallelProjectionOn(); } },
      { "camera inside",
        [](Scene& s, vtkVolumeMapper*) {
          vtkCamera* cam = s.Renderer->GetActiveCamera();
          cam->SetFocalPoint(8.0, -5.0, 3.0);
          cam->SetPosition(10.0, 0.0, 14.0);
          cam->SetViewAngle(60.0);
          cam->SetClippingRange(0.5, 200.0);
        } },
      { "cropped and clipped",
        [](Scene&, vtkVolumeMapper* m) {
          m->CroppingOn();
          m->SetCroppingRegionPlanes(-20.0, 25.0, -30.0, 31.0, -32.0, 15.0);
          vtkNew<vtkPlane> plane;
          plane->SetOrigin(8.0, -5.0, 3.0);
          plane->SetNormal(1.0, 0.4, 0.2);
          m->AddClippingPlane(plane);
        } },
      { "opaque sphere",
        [](Scene& s, vtkVolumeMapper*) { AddOpaqueSphere(s.Renderer, 8.0, -5.0, 3.0, 7.0); } },
    };

  for (const auto& c : cases)
  {
    for (int mode = 0; mode < 2; ++mode)
    {
      std::vector<unsigned char> frames[2];
      double skipped[2] = { 0.0, 0.0 };
      int slices[2] = { 0, 0 };
      for (int skip = 0; skip < 2; ++skip)
      {
        auto m = Ours(img, mode);
        m->SetSkipEmptySpace(skip);
        Scene s(m, prop, 140);
        c.second(s, m);
        frames[skip] = Grab(s.Window);
        skipped[skip] = m->GetLastSkippedBrickFraction();
        slices[skip] = m->GetLastNumberOfSlices();
        Check(m->GetGLErrorCount() == 0, c.first + ": no OpenGL error");
      }
      const double p = PSNR(frames[0], frames[1]);
      std::printf("%-20s %-4s skipped %.0f %% of the bricks, PSNR with vs without %.2f dB, "
                  "slices %d / %d, lit %d\n",
        c.first.c_str(), mode ? "post" : "pre", 100.0 * skipped[1], p, slices[1], slices[0],
        Lit(frames[0], 4));
      Check(skipped[0] == 0.0, c.first + ": nothing skipped when off");
      Check(skipped[1] > 0.3, c.first + ": a good part of the bricks is skipped");
      Check(p > 55.0, c.first + ": the same picture with and without skipping");
      Check(Lit(frames[1], 4) > 200, c.first + ": something is drawn");
    }
  }

  // A transfer function without transparent scalars: nothing to skip.
  {
    auto m = Ours(Wavelet(VTK_UNSIGNED_CHAR));
    Scene s(m, SmoothProperty(0.0, 255.0), 100);
    s.Window->Render();
    Check(m->GetLastSkippedBrickFraction() == 0.0, "an opaque-everywhere TF skips nothing");
  }
  return Failures() != 0;
}
