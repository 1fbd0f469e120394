// ReleaseGraphicsResources frees the GL objects (the next render uploads again and gives
// the same image); the mapper moves between render windows; windows can be finalized
// before the mapper; no OpenGL error on the way.
#include "PreIntegrationMapperTestUtilities.h"

int TestPreIntegratedVolumeMapperResources(int, char*[])
{
  using namespace preint_test;
  vtkSmartPointer<vtkImageData> img = Wavelet(VTK_UNSIGNED_CHAR);
  vtkSmartPointer<vtkVolumeProperty> prop = SharpProperty(0.0, 255.0);
  auto m = Ours(img);
  EventCounter events;
  events.Watch(m);
  Scene s(m, prop, 150);
  const std::vector<unsigned char> first = Grab(s.Window);
  Check(Lit(first, 8) > 1000, "the volume is drawn");
  Check(m->GetVolumeUploadCount() == 1 && m->GetTableUploadCount() == 1, "one upload each");

  m->ReleaseGraphicsResources(s.Window);
  const std::vector<unsigned char> second = Grab(s.Window);
  Check(m->GetVolumeUploadCount() == 2 && m->GetTableUploadCount() == 2,
    "uploaded again after ReleaseGraphicsResources");
  Check(PSNR(first, second) > 60.0, "same image after ReleaseGraphicsResources");

  // The same vtkVolume (and mapper) shown in a second window with the same camera.
  {
    vtkNew<vtkRenderWindow> win2;
    vtkNew<vtkRenderer> ren2;
    win2->SetSize(150, 150);
    win2->SetMultiSamples(0);
    win2->AddRenderer(ren2);
    ren2->SetActiveCamera(s.Renderer->GetActiveCamera());
    ren2->AddVolume(s.Volume);
    const std::vector<unsigned char> other = Grab(win2);
    Check(m->GetVolumeUploadCount() == 3, "uploaded into the second window");
    Check(PSNR(first, other) > 60.0, "same image in the second window");
    const std::vector<unsigned char> back = Grab(s.Window);
    Check(m->GetVolumeUploadCount() == 4, "uploaded again into the first window");
    Check(PSNR(first, back) > 60.0, "same image back in the first window");
    win2->Render();
    win2->Finalize(); // releases the props' resources in its context
    ren2->RemoveVolume(s.Volume);
  }
  const std::vector<unsigned char> last = Grab(s.Window);
  Check(PSNR(first, last) > 60.0, "the first window still renders after the second closed");

  // Finalizing the window the mapper lives in, then rendering again, recreates it all.
  s.Window->Finalize();
  const std::vector<unsigned char> reopened = Grab(s.Window);
  Check(PSNR(first, reopened) > 60.0, "renders after its window was finalized");

  // A window destroyed while the volume is no longer in it (so the mapper was not told):
  // the next window starts afresh.
  {
    auto m2 = Ours(img);
    vtkNew<vtkVolume> vol;
    vol->SetMapper(m2);
    vol->SetProperty(prop);
    {
      vtkNew<vtkRenderWindow> gone;
      vtkNew<vtkRenderer> ren;
      gone->SetSize(150, 150);
      gone->SetMultiSamples(0);
      gone->AddRenderer(ren);
      ren->SetActiveCamera(s.Renderer->GetActiveCamera());
      ren->AddVolume(vol);
      gone->Render();
      ren->RemoveVolume(vol);
    }
    vtkNew<vtkRenderWindow> next;
    vtkNew<vtkRenderer> ren;
    next->SetSize(150, 150);
    next->SetMultiSamples(0);
    next->AddRenderer(ren);
    ren->SetActiveCamera(s.Renderer->GetActiveCamera());
    ren->AddVolume(vol);
    const std::vector<unsigned char> after = Grab(next);
    Check(PSNR(first, after) > 60.0, "renders in a new window after the old one died");
    Check(m2->GetVolumeUploadCount() == 2 && m2->GetGLErrorCount() == 0,
      "uploaded again, no OpenGL error");
    ren->RemoveVolume(vol);
  }

  Check(events.Errors == 0, "no error: " + events.Last);
  Check(m->GetGLErrorCount() == 0, "no OpenGL error");
  return Failures() != 0;
}
