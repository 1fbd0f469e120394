// Every scalar type renders the same values alike: unsigned char, signed char, unsigned
// short, short and float as textures of their own type (8-bit promoted to 16-bit by
// default), int and double converted to float. The transfer functions are mapped with
// the values. Also: nearest vs linear interpolation from the property.
#include "PreIntegrationMapperTestUtilities.h"

#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageShiftScale.h"

#include <cstdio>

namespace
{
using namespace preint_test;

// The property of SharpProperty(0, 255), with every node moved to a * s + b.
vtkSmartPointer<vtkVolumeProperty> Mapped(double a, double b, int interpolation)
{
  vtkSmartPointer<vtkVolumeProperty> base = SharpProperty(0.0, 255.0, 4.0);
  auto prop = vtkSmartPointer<vtkVolumeProperty>::New();
  vtkNew<vtkPiecewiseFunction> otf;
  vtkNew<vtkColorTransferFunction> ctf;
  vtkPiecewiseFunction* o = base->GetScalarOpacity();
  for (int i = 0; i < o->GetSize(); ++i)
  {
    double node[4];
    o->GetNodeValue(i, node);
    otf->AddPoint(a * node[0] + b, node[1]);
  }
  vtkColorTransferFunction* c = base->GetRGBTransferFunction();
  for (int i = 0; i < c->GetSize(); ++i)
  {
    double node[6];
    c->GetNodeValue(i, node);
    ctf->AddRGBPoint(a * node[0] + b, node[1], node[2], node[3]);
  }
  prop->SetScalarOpacity(otf);
  prop->SetColor(ctf);
  prop->SetInterpolationType(interpolation);
  return prop;
}

std::vector<unsigned char> Render(vtkImageData* img, vtkVolumeProperty* prop, bool promote,
  int* warnings, int* glErrors, double sampleDistance = 0.0)
{
  auto m = Ours(img);
  m->SetSampleDistance(sampleDistance);
  m->SetPromoteEightBitScalars(promote);
  m->GetPreIntegrationTable()->SetTableSize(256); // the same table for every type
  EventCounter events;
  events.Watch(m);
  Scene s(m, prop, 128);
  std::vector<unsigned char> frame = Grab(s.Window);
  *warnings += events.Warnings;
  *glErrors += m->GetGLErrorCount() + events.Errors;
  return frame;
}
}

int TestPreIntegratedVolumeMapperTypes(int, char*[])
{
  vtkSmartPointer<vtkImageData> u8 = Wavelet(VTK_UNSIGNED_CHAR);
  int glErrors = 0;
  int warnings = 0;
  // The reference: the 8-bit values as float.
  vtkNew<vtkImageShiftScale> toFloat;
  toFloat->SetInputData(u8);
  toFloat->SetOutputScalarTypeToFloat();
  toFloat->Update();
  const std::vector<unsigned char> ref =
    Render(toFloat->GetOutput(), Mapped(1.0, 0.0, VTK_LINEAR_INTERPOLATION), true, &warnings,
      &glErrors);
  Check(Lit(ref, 8) > 2000, "the reference shows the volume");
  Check(warnings == 0, "float: no warning");

  struct TypeCase
  {
    int Type;
    double Scale;
    double Shift; // value = Scale * (v + Shift)
    bool Converted;
  };
  const TypeCase cases[] = { { VTK_UNSIGNED_CHAR, 1.0, 0.0, false },
    { VTK_SIGNED_CHAR, 1.0, -128.0, false }, { VTK_UNSIGNED_SHORT, 257.0, 0.0, false },
    { VTK_SHORT, 200.0, -128.0, false }, { VTK_INT, 1000.0, -128.0, true },
    { VTK_DOUBLE, 0.01, 0.0, true } };
  for (const TypeCase& c : cases)
  {
    vtkNew<vtkImageShiftScale> ss;
    ss->SetInputData(u8);
    ss->SetShift(c.Shift);
    ss->SetScale(c.Scale);
    ss->SetOutputScalarType(c.Type);
    ss->Update();
    vtkImageData* img = ss->GetOutput();
    const double a = c.Scale, b = c.Scale * c.Shift;
    int w = 0;
    const std::vector<unsigned char> frame =
      Render(img, Mapped(a, b, VTK_LINEAR_INTERPOLATION), true, &w, &glErrors);
    const double p = PSNR(frame, ref);
    std::printf("%-16s PSNR vs float %.2f dB, warnings %d\n",
      img->GetPointData()->GetScalars()->GetDataTypeAsString(), p, w);
    Check(p > 45.0, std::string(vtkImageScalarTypeNameMacro(c.Type)) + ": same image as float");
    Check((w > 0) == c.Converted, "warned exactly when converted");
  }

  // 8-bit textures (no promotion): llvmpipe filters them to whole units, still close.
  {
    int w = 0;
    const std::vector<unsigned char> frame =
      Render(u8, Mapped(1.0, 0.0, VTK_LINEAR_INTERPOLATION), false, &w, &glErrors);
    const double p = PSNR(frame, ref);
    std::printf("8-bit texture     PSNR vs float %.2f dB\n", p);
    Check(p > 25.0 && Lit(frame, 8) > 2000, "8-bit texture renders the volume");
  }

  // Nearest interpolation: a 4^3 volume of distinct values seen large shows blocks. The
  // switch changes the picture as much as it does VTK's ray caster's, while both agree
  // with linear interpolation.
  {
    vtkNew<vtkImageData> tiny;
    tiny->SetDimensions(4, 4, 4);
    tiny->SetSpacing(10.0, 10.0, 10.0);
    vtkNew<vtkFloatArray> values;
    values->SetNumberOfTuples(64);
    for (vtkIdType i = 0; i < 64; ++i)
    {
      values->SetValue(i, static_cast<float>((i * 37) % 64) * 4.0f);
    }
    tiny->GetPointData()->SetScalars(values);
    vtkSmartPointer<vtkVolumeProperty> smooth = SmoothProperty(0.0, 255.0, 0.5);
    smooth->SetScalarOpacityUnitDistance(10.0);
    std::vector<unsigned char> frames[2][2]; // [ours, ray caster][linear, nearest]
    for (int nearest = 0; nearest < 2; ++nearest)
    {
      smooth->SetInterpolationType(nearest ? VTK_NEAREST_INTERPOLATION : VTK_LINEAR_INTERPOLATION);
      int w = 0;
      // 4 slices per (large) voxel: a slab's scalar is close to linear.
      frames[0][nearest] = Render(tiny, smooth, true, &w, &glErrors, 2.5);
      auto rc = RayCaster(tiny, 0.5);
      Scene s(rc, smooth, 128);
      frames[1][nearest] = Grab(s.Window);
    }
    const double oursSwitch = PSNR(frames[0][0], frames[0][1]);
    const double rcSwitch = PSNR(frames[1][0], frames[1][1]);
    const double linear = PSNR(frames[0][0], frames[1][0]);
    std::printf("nearest vs linear: ours %.2f dB, ray caster %.2f dB; linear ours vs ray "
                "caster %.2f dB\n",
      oursSwitch, rcSwitch, linear);
    Check(oursSwitch < linear - 8.0 && rcSwitch < linear - 8.0,
      "nearest interpolation changes the picture as it does the ray caster's");
    Check(linear > 40.0, "linear interpolation agrees with the ray caster");
  }
  Check(glErrors == 0, "no OpenGL or other error");
  return Failures() != 0;
}
