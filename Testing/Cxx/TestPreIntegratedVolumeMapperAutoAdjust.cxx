// Sample distances: the automatic one is half the smallest voxel edge in world units; an
// explicit one is used as given; AutoAdjustSampleDistances uses 2, 4 or 8 times the
// distance while the render window asks for interactive rates and the full one otherwise,
// and the table follows the distance in use. One sample per slab here (slices = samples);
// the automatic samples per slab: TestMapperDefaults.py.
#include "PreIntegrationMapperTestUtilities.h"

#include <cstdio>

int TestPreIntegratedVolumeMapperAutoAdjust(int, char*[])
{
  using namespace preint_test;
  vtkSmartPointer<vtkImageData> img = Wavelet(VTK_UNSIGNED_CHAR);
  img->SetSpacing(0.8, 0.5, 1.25);
  vtkSmartPointer<vtkVolumeProperty> prop = SharpProperty(0.0, 255.0);
  auto m = Ours(img);
  Scene s(m, prop, 160);
  vtkPreIntegrationTable* table = m->GetPreIntegrationTable();

  s.Window->Render();
  Check(m->GetEffectiveSampleDistance() == 0.25, "automatic: half the smallest spacing");
  Check(table->GetSampleDistance() == 0.25, "the table is made for it");
  Check(m->GetEffectiveSliceSpacing() == 0.25 * m->GetLastSamplesPerSlab(),
    "slices are the samples per slab apart");
  m->SetSamplesPerSlab(1);
  s.Window->Render();
  Check(m->GetLastSamplesPerSlab() == 1 && m->GetEffectiveSliceSpacing() == 0.25,
    "one sample per slab: slices one sample apart");
  const int fullSlices = m->GetLastNumberOfSlices();

  s.Volume->SetScale(2.0, 2.0, 2.0);
  s.Renderer->ResetCamera();
  s.Window->Render();
  Check(m->GetEffectiveSampleDistance() == 0.5, "automatic: in world units (scaled volume)");
  Check(std::abs(m->GetLastNumberOfSlices() - fullSlices) <= 2, "same slices per voxel");
  s.Volume->SetScale(1.0, 1.0, 1.0);
  s.Renderer->ResetCamera();

  m->SetSampleDistance(0.125);
  s.Window->Render();
  Check(m->GetEffectiveSampleDistance() == 0.125, "explicit sample distance");
  Check(std::abs(m->GetLastNumberOfSlices() - 2 * fullSlices) <= 2, "twice the slices");
  m->SetSampleDistance(0.0);

  // Interactive: the window asks for 1000 frames per second; no render fits, so the
  // coarsest level (8 times the spacing) is used once a frame has been timed.
  m->AutoAdjustSampleDistancesOn();
  s.Window->Render(); // still: timed at full quality
  Check(m->GetEffectiveSampleDistance() == 0.25, "still render: full quality");
  s.Window->SetDesiredUpdateRate(1000.0);
  s.Window->Render();
  std::printf("interactive: spacing %g, %d slices (still %d)\n",
    m->GetEffectiveSampleDistance(), m->GetLastNumberOfSlices(), fullSlices);
  Check(m->GetEffectiveSampleDistance() == 2.0, "interactive: 8 times the distance");
  Check(m->GetLastNumberOfSlices() <= fullSlices / 8 + 2, "interactive: fewer slices");
  Check(table->GetSampleDistance() == 2.0, "the table follows the interactive distance");
  const int uploads = m->GetTableUploadCount();

  // Still again: full quality, the cached full-quality table (no new upload).
  s.Window->SetDesiredUpdateRate(0.0001);
  s.Window->Render();
  Check(m->GetEffectiveSampleDistance() == 0.25, "still again: full quality");
  Check(m->GetLastNumberOfSlices() == fullSlices, "still again: all slices");
  Check(m->GetTableUploadCount() == uploads, "the full-quality table was cached");

  // A rate the full render meets leaves the full quality.
  s.Window->SetDesiredUpdateRate(0.01); // 100 s per frame
  s.Window->Render();
  Check(m->GetEffectiveSampleDistance() == 0.25, "a generous frame rate keeps full quality");

  // Off: the interactive rate is ignored.
  m->AutoAdjustSampleDistancesOff();
  s.Window->SetDesiredUpdateRate(1000.0);
  s.Window->Render();
  Check(m->GetEffectiveSampleDistance() == 0.25, "off: full quality at any rate");
  Check(m->GetGLErrorCount() == 0, "no OpenGL error");
  return Failures() != 0;
}
