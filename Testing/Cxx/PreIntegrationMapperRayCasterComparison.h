// Shared by the geometry and equivalence tests: renders a scene with our mapper (both
// modes) or VTK's ray caster at sample distance 0.1 and compares them by PSNR.
#ifndef PreIntegrationMapperRayCasterComparison_h
#define PreIntegrationMapperRayCasterComparison_h

#include "PreIntegrationMapperTestUtilities.h"

#include "vtkCellData.h"
#include "vtkFloatArray.h"

#include <cstdio>
#include <functional>

namespace preint_test
{
const int Size = 128;


// Renders img with mapper kind (0/1: ours in that mode, 2: VTK's ray caster at d=0.1)
// after setup(scene) and returns the frame.
inline std::vector<unsigned char> Render(vtkImageData* img, vtkVolumeProperty* prop, int kind,
  const std::function<void(Scene&)>& setup, int* slices = nullptr, int* glErrors = nullptr)
{
  vtkSmartPointer<vtkAbstractVolumeMapper> mapper;
  vtkSmartPointer<vtkPreIntegratedVolumeMapper> ours;
  if (kind == 2)
  {
    // Float copy: VTK's 8-bit texture filtering would limit the reference.
    vtkNew<vtkImageData> f;
    f->DeepCopy(img);
    vtkDataSetAttributes* attributes = f->GetPointData()->GetScalars()
      ? static_cast<vtkDataSetAttributes*>(f->GetPointData())
      : static_cast<vtkDataSetAttributes*>(f->GetCellData());
    vtkNew<vtkFloatArray> values;
    values->DeepCopy(attributes->GetScalars());
    values->SetName("float");
    attributes->SetScalars(values);
    mapper = RayCaster(f, 0.1);
  }
  else
  {
    ours = Ours(img, kind);
    mapper = ours;
  }
  Scene s(mapper, prop, Size);
  if (setup)
  {
    setup(s);
  }
  std::vector<unsigned char> frame = Grab(s.Window);
  if (ours && slices)
  {
    *slices = ours->GetLastNumberOfSlices();
  }
  if (ours && glErrors)
  {
    *glErrors += ours->GetGLErrorCount();
  }
  return frame;
}

inline void Compare(const std::string& name, vtkImageData* img, vtkVolumeProperty* prop,
  const std::function<void(Scene&)>& setup, double minPSNR, int& glErrors)
{
  const std::vector<unsigned char> ref = Render(img, prop, 2, setup);
  for (int mode = 0; mode < 2; ++mode)
  {
    int slices = 0;
    const std::vector<unsigned char> ours = Render(img, prop, mode, setup, &slices, &glErrors);
    const double p = PSNR(ours, ref);
    std::printf("%-34s %-4s PSNR vs ray caster %.2f dB (%d slices, lit %d / %d)\n",
      name.c_str(), mode ? "post" : "pre", p, slices, Lit(ours, 4), Lit(ref, 4));
    Check(p > minPSNR, name + (mode ? " post" : " pre") + ": agrees with the ray caster");
    Check(Lit(ours, 4) > 500, name + ": something is drawn");
  }
}
}

#endif
