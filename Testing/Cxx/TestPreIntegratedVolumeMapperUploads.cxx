// The volume texture is uploaded once and again only when the scalars change; a table
// texture only when the transfer functions, the mode or the spacing need a new one.
#include "PreIntegrationMapperTestUtilities.h"

#include "vtkDataArray.h"
#include "vtkUnsignedCharArray.h"

#include <sstream>

int TestPreIntegratedVolumeMapperUploads(int, char*[])
{
  using namespace preint_test;
  vtkSmartPointer<vtkImageData> img = Wavelet(VTK_UNSIGNED_CHAR);
  vtkSmartPointer<vtkVolumeProperty> prop = SmoothProperty(0.0, 255.0);
  auto m = Ours(img);
  Scene s(m, prop, 120);

  auto expect = [&](int volume, int table, const std::string& when) {
    std::ostringstream what;
    what << when << ": uploads volume " << m->GetVolumeUploadCount() << " (expected " << volume
         << "), table " << m->GetTableUploadCount() << " (expected " << table << ")";
    std::cout << what.str() << "\n";
    Check(m->GetVolumeUploadCount() == volume && m->GetTableUploadCount() == table, what.str());
  };

  expect(0, 0, "before rendering");
  s.Window->Render();
  s.Window->Render();
  s.Window->Render();
  expect(1, 1, "three renders");
  s.Renderer->GetActiveCamera()->Azimuth(25.0);
  s.Window->Render();
  expect(1, 1, "camera moved");

  // Transfer functions: a new table, never a new volume.
  prop->GetScalarOpacity()->AddPoint(128.0, 0.05);
  s.Window->Render();
  expect(1, 2, "opacity function modified");
  prop->GetRGBTransferFunction()->AddRGBPoint(100.0, 0.0, 1.0, 0.0);
  s.Window->Render();
  expect(1, 3, "colour function modified");
  prop->SetScalarOpacityUnitDistance(2.0);
  s.Window->Render();
  expect(1, 4, "unit distance modified");

  // Modes and spacings are cached side by side.
  m->SetClassificationModeToPostClassification();
  s.Window->Render();
  expect(1, 5, "post-classification");
  m->SetClassificationModeToPreIntegrated();
  s.Window->Render();
  expect(1, 5, "back to pre-integrated (cached)");
  m->SetSampleDistance(0.25);
  s.Window->Render();
  expect(1, 6, "sample distance 0.25");
  Check(m->GetEffectiveSampleDistance() == 0.25, "the set sample distance is used");
  Check(m->GetPreIntegrationTable()->GetSampleDistance() == 0.25, "the table follows it");
  m->SetSampleDistance(0.0);
  s.Window->Render();
  expect(1, 6, "automatic sample distance again (cached)");

  // New values in the same range: the volume only; the image changes. (The distance is
  // set from here: the automatic one follows the data's smoothness, vtkPreIntegrationSampling,
  // and the flat lower half below makes a step that takes two samples per voxel, so a
  // table for that distance.)
  m->SetSampleDistance(m->GetEffectiveSampleDistance());
  s.Renderer->GetActiveCamera()->Azimuth(-25.0);
  const std::vector<unsigned char> before = Grab(s.Window);
  auto* scalars = vtkUnsignedCharArray::SafeDownCast(img->GetPointData()->GetScalars());
  const vtkIdType half = scalars->GetNumberOfValues() / 2;
  unsigned char lo = 255, hi = 0;
  for (vtkIdType i = 0; i < scalars->GetNumberOfValues(); ++i)
  {
    lo = std::min(lo, scalars->GetValue(i));
    hi = std::max(hi, scalars->GetValue(i));
  }
  for (vtkIdType i = 0; i < half; ++i)
  {
    scalars->SetValue(i, lo); // the lower half (in z) becomes transparent
  }
  scalars->Modified();
  const std::vector<unsigned char> after = Grab(s.Window);
  expect(2, 6, "scalars modified (same range)");
  Check(Mean(after) < 0.8 * Mean(before), "the new scalars are rendered");

  // A new range: a new table as well.
  for (vtkIdType i = 0; i < scalars->GetNumberOfValues(); ++i)
  {
    if (scalars->GetValue(i) == hi)
    {
      scalars->SetValue(i, static_cast<unsigned char>(hi - 1));
    }
  }
  scalars->Modified();
  s.Window->Render();
  expect(3, 7, "scalars modified (new range)");

  // A new input object.
  m->SetInputData(Wavelet(VTK_UNSIGNED_CHAR));
  s.Window->Render();
  expect(4, 8, "new input");
  m->PromoteEightBitScalarsOff();
  s.Window->Render();
  expect(5, 8, "8-bit texture");
  s.Window->Render();
  s.Window->Render();
  expect(5, 8, "two more renders");
  Check(m->GetGLErrorCount() == 0, "no OpenGL error");
  return Failures() != 0;
}
