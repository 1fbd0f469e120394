// vtkPreIntegratedVolumeMapper with a vtkMultiVolume of two ports from C++ (issue 18): the
// scene of a VTK 9.1 application with the mapper swapped in renders against VTK's ray caster
// on the same vtkMultiVolume (the Python test has the analytic checks); another blend mode
// is warned once and rendered composite; two components on a port are refused (nothing
// drawn, no GL error); ReleaseGraphicsResources frees both ports' textures.
#include "PreIntegrationMapperTestUtilities.h"

#include "vtkMultiVolume.h"

namespace
{
using namespace preint_test;

// Two volumes of the wavelet, the second smaller, rotated and moved, on ports 0 and 1.
struct MultiScene
{
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkMultiVolume> Multi;
  vtkNew<vtkVolume> Volumes[2];

  MultiScene(vtkGPUVolumeRayCastMapper* mapper, vtkImageData* a, vtkImageData* b)
  {
    mapper->SetInputDataObject(0, a);
    mapper->SetInputDataObject(1, b);
    this->Volumes[0]->SetProperty(SmoothProperty(37.0, 277.0, 0.3));
    this->Volumes[1]->SetProperty(SmoothProperty(37.0, 277.0, 0.6));
    this->Volumes[1]->RotateZ(30.0);
    this->Volumes[1]->SetPosition(6.0, -4.0, 3.0);
    this->Multi->SetMapper(mapper);
    this->Multi->SetVolume(this->Volumes[0], 0);
    this->Multi->SetVolume(this->Volumes[1], 1);
    this->Renderer->AddVolume(this->Multi);
    this->Renderer->SetBackground(0.0, 0.0, 0.0);
    this->Window->SetSize(120, 120);
    this->Window->SetMultiSamples(0);
    this->Window->AddRenderer(this->Renderer);
    this->Renderer->ResetCamera();
    this->Renderer->GetActiveCamera()->Azimuth(30.0);
    this->Renderer->GetActiveCamera()->Elevation(20.0);
    this->Renderer->ResetCameraClippingRange();
  }
};
}

int TestPreIntegratedVolumeMapperMultiVolume(int, char*[])
{
  vtkSmartPointer<vtkImageData> a = Wavelet(VTK_FLOAT, 32);
  vtkSmartPointer<vtkImageData> b = Wavelet(VTK_FLOAT, 20);
  b->SetSpacing(0.7, 0.7, 0.7);

  vtkNew<vtkPreIntegratedVolumeMapper> ours;
  ours->CheckGLErrorsOn();
  Check(ours->IsA("vtkGPUVolumeRayCastMapper"), "a vtkGPUVolumeRayCastMapper");
  MultiScene s(ours, a, b);
  EventCounter events;
  events.Watch(ours);
  const std::vector<unsigned char> mine = Grab(s.Window);
  auto vtkMapper = RayCaster(a, 0.05);
  MultiScene v(vtkMapper, a, b);
  v.Renderer->SetActiveCamera(s.Renderer->GetActiveCamera());
  const std::vector<unsigned char> theirs = Grab(v.Window);
  const double psnr = PSNR(mine, theirs);
  std::cout << "vs VTK's ray caster (d = 0.05) on the same vtkMultiVolume: " << psnr << " dB, "
            << ours->GetLastNumberOfSlices() << " slices\n";
  Check(Lit(mine) > 1000 && Lit(theirs) > 1000, "both pictures drawn");
  Check(psnr > 40.0, "against VTK's ray caster > 40 dB");
  Check(events.Errors == 0 && events.Warnings == 0, "no error, no warning");
  Check(ours->GetVolumeTextureMemorySize() ==
      static_cast<vtkIdType>(4 * (32 * 32 * 32 + 20 * 20 * 20)),
    "one float texture per port");

  // Maximum intensity: warned once, rendered composite (VTK 9.1 composites several inputs).
  ours->SetBlendModeToMaximumIntensity();
  const std::vector<unsigned char> mip = Grab(s.Window);
  Grab(s.Window);
  Check(events.Warnings == 1 && PSNR(mip, mine) >= 99.0,
    "another blend mode: one warning, the composite picture");
  ours->SetBlendModeToComposite();

  // Two components on port 1: refused, nothing drawn.
  vtkNew<vtkFloatArray> two;
  two->SetNumberOfComponents(2);
  two->SetNumberOfTuples(20 * 20 * 20);
  two->Fill(100.0);
  vtkNew<vtkImageData> bad;
  bad->SetDimensions(20, 20, 20);
  bad->GetPointData()->SetScalars(two);
  ours->SetInputDataObject(1, bad);
  events.Reset();
  const std::vector<unsigned char> refused = Grab(s.Window);
  std::cout << "two components: " << events.Last << "\n";
  Check(events.Errors == 1 && Lit(refused) == 0, "two components on a port: refused");
  ours->SetInputDataObject(1, b);
  Check(PSNR(Grab(s.Window), mine) >= 99.0, "good input again: the same picture");
  Check(ours->GetGLErrorCount() == 0, "no OpenGL error");
  ours->ReleaseGraphicsResources(s.Window);
  Check(ours->GetVolumeTextureMemorySize() == 0 && ours->GetTableTextureMemorySize() == 0,
    "ReleaseGraphicsResources frees both ports' textures");
  return Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
