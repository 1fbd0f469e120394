// Back-sample reuse (GL_EXT_shader_framebuffer_fetch: a slab's back sample is the front
// sample the slice behind it left at the same pixel; cut slabs in an exit pass) gives the
// same picture as reading the volume twice: perspective, parallel, camera inside, opaque
// geometry crossing the volume, a rotated volume, skipped empty space. Clipping planes
// turn it off.
#include "PreIntegrationMapperTestUtilities.h"

#include "vtkPlane.h"

#include <cstdio>
#include <functional>

int TestPreIntegratedVolumeMapperReuse(int, char*[])
{
  using namespace preint_test;
  vtkSmartPointer<vtkImageData> img = Wavelet(VTK_UNSIGNED_CHAR);
  vtkSmartPointer<vtkVolumeProperty> sharp = SharpProperty(0.0, 255.0);

  const std::vector<std::pair<std::string, std::function<void(Scene&)>>> cases = {
    { "perspective", [](Scene&) {} },
    { "parallel", [](Scene& s) { s.Renderer->GetActiveCamera()->ParallelProjectionOn(); } },
    { "camera inside", [](Scene& s) { PlaceCameraInside(s.Renderer); } },
    { "opaque sphere", [](Scene& s) { AddOpaqueSphere(s.Renderer, 5.0, 0.0, 3.0, 16.0); } },
    { "rotated volume",
      [](Scene& s) {
        s.Volume->SetOrientation(20.0, 35.0, 10.0);
        s.Renderer->ResetCamera();
      } },
  };

  bool used = false;
  for (const auto& c : cases)
  {
    std::vector<unsigned char> frames[2];
    for (int reuse = 0; reuse < 2; ++reuse)
    {
      auto m = Ours(img);
      m->SetReuseBackSamples(reuse);
      Scene s(m, sharp, 140);
      c.second(s);
      frames[reuse] = Grab(s.Window);
      Check(!m->GetLastReusedBackSamples() || reuse, c.first + ": no reuse when off");
      used = used || m->GetLastReusedBackSamples();
      Check(m->GetGLErrorCount() == 0, c.first + ": no OpenGL error");
    }
    const double p = PSNR(frames[0], frames[1]);
    std::printf("%-16s PSNR with vs without reuse %.2f dB, lit %d\n", c.first.c_str(), p,
      Lit(frames[1], 4));
    Check(p > 60.0, c.first + ": the same picture with and without reuse");
    Check(Lit(frames[1], 4) > 1000, c.first + ": the volume is drawn");
  }
  std::printf("back samples reused: %s\n", used ? "yes" : "no (GL_EXT_shader_framebuffer_fetch "
                                                          "missing: only the fallback tested)");

  // Clipping planes cut slabs anywhere: no reuse.
  {
    auto m = Ours(img);
    vtkNew<vtkPlane> plane;
    plane->SetNormal(1.0, 0.0, 0.0);
    m->AddClippingPlane(plane);
    Scene s(m, sharp, 64);
    s.Window->Render();
    Check(!m->GetLastReusedBackSamples(), "no reuse with clipping planes");
  }
  // Post-classification reads one sample per slab anyway.
  {
    auto m = Ours(img, vtkPreIntegratedVolumeMapper::PostClassification);
    Scene s(m, sharp, 64);
    s.Window->Render();
    Check(!m->GetLastReusedBackSamples(), "no reuse in post-classification");
  }
  return Failures() != 0;
}
