// A mapper that outlives its window must not delete GL names in another window.
//
// Two windows number their GL objects alike (1, 2, ...), so a mapper whose window is
// deleted while it is detached (vtkRenderWindow::Finalize releases only the props its
// renderers hold), and which is destroyed later while another window is current, would
// delete that window's objects of the same names: its frames then came out black (found
// by TestMapperQuality.py, whose scenes are freed by Python's garbage collector in any
// order). The mapper releases its objects on its window's DeleteEvent instead, and
// objects whose context is gone are never deleted in another one.
#include "PreIntegrationMapperTestUtilities.h"

#include <cstdio>
#include <memory>

using namespace preint_test;

int TestPreIntegratedVolumeMapperWindowLifetime(int, char*[])
{
  vtkSmartPointer<vtkImageData> img = Wavelet(VTK_UNSIGNED_CHAR);
  vtkSmartPointer<vtkVolumeProperty> prop = SharpProperty(0.0, 255.0);
  for (const bool skip : { false, true })
  {
    // Window A: a mapper renders there, is detached, then the window is deleted.
    auto old = Ours(img, 0);
    old->SetSkipEmptySpace(skip);
    auto a = std::make_unique<Scene>(old, prop, 120);
    a->Window->Render();
    a->Volume->SetMapper(nullptr);

    // Window B: two mappers, like a test that tries several settings in one window.
    auto first = Ours(img, 0);
    first->SetSkipEmptySpace(skip);
    Scene b(first, prop, 120);
    const std::vector<unsigned char> before = Grab(b.Window);
    Check(Lit(before, 8) > 500, "window B shows the volume");

    a.reset(); // deletes window A (old is still alive, detached)
    b.Window->MakeCurrent();
    old = nullptr; // destroys it while window B is current
    EventCounter events;
    auto second = Ours(img, 0);
    second->SetSkipEmptySpace(skip);
    events.Watch(second);
    b.Volume->SetMapper(second);
    const std::vector<unsigned char> after = Grab(b.Window);
    b.Volume->SetMapper(first);
    const std::vector<unsigned char> again = Grab(b.Window);
    const double p1 = PSNR(before, after), p2 = PSNR(before, again);
    std::printf("skip %d: second mapper vs first %.2f dB, first again %.2f dB, GL errors %d %d\n",
      skip ? 1 : 0, p1, p2, first->GetGLErrorCount(), second->GetGLErrorCount());
    Check(p1 > 60.0, "a new mapper in window B renders the same picture");
    Check(p2 > 60.0, "the first mapper of window B still renders its picture");
    Check(first->GetGLErrorCount() == 0 && second->GetGLErrorCount() == 0, "no GL error");
    Check(events.Errors == 0, "no error event: " + events.Last);
  }
  return Failures() != 0;
}
