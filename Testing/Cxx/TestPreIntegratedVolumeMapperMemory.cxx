// Graphics memory held by the mapper (GetVolumeTextureMemorySize & co.): the volume
// texture is the scalars in their own type (8-bit promoted to 16-bit by default, float as
// 4 bytes), no RGBA copy; the tables are 16 N^2 bytes (16 N in post-classification); the
// rest is the float render target (16 + 8 bytes per pixel with back-sample reuse, + 4
// with empty-space skipping) and small buffers; everything is 0 after
// ReleaseGraphicsResources. Also: a default gradient-opacity function (constant 1, made
// by VTK's mappers when they query the property) is not warned about and makes no
// gradient texture; a real one makes it (6 bytes per voxel), released with the rest.
#include "PreIntegrationMapperTestUtilities.h"

#include "vtkFixedPointVolumeRayCastMapper.h"

#include <cstdio>

using namespace preint_test;

int TestPreIntegratedVolumeMapperMemory(int, char*[])
{
  const int size = 120;
  const vtkIdType voxels = 64 * 64 * 64;
  const vtkIdType pixels = static_cast<vtkIdType>(size) * size;
  struct Case
  {
    int Type;
    int Mode;
    bool Promote;
    vtkIdType BytesPerVoxel;
  };
  const Case cases[] = { { VTK_UNSIGNED_CHAR, 0, true, 2 }, { VTK_UNSIGNED_CHAR, 0, false, 1 },
    { VTK_UNSIGNED_CHAR, 1, true, 2 }, { VTK_SHORT, 0, true, 2 }, { VTK_FLOAT, 0, true, 4 } };
  for (const Case& c : cases)
  {
    vtkSmartPointer<vtkImageData> img = Wavelet(c.Type);
    auto m = Ours(img, c.Mode);
    m->SetPromoteEightBitScalars(c.Promote);
    double range[2];
    img->GetScalarRange(range);
    Scene s(m, SharpProperty(range[0], range[1]), size);
    s.Window->Render();
    const vtkIdType n = m->GetPreIntegrationTable()->GetEffectiveTableSize();
    const vtkIdType volume = m->GetVolumeTextureMemorySize();
    const vtkIdType table = m->GetTableTextureMemorySize();
    const vtkIdType other = m->GetOtherGraphicsMemorySize();
    std::printf("%-14s %-4s promote %d: volume %lld, table %lld (N = %lld), other %lld bytes\n",
      img->GetScalarTypeAsString(), c.Mode ? "post" : "pre", c.Promote ? 1 : 0,
      static_cast<long long>(volume), static_cast<long long>(table), static_cast<long long>(n),
      static_cast<long long>(other));
    Check(volume == c.BytesPerVoxel * voxels, "volume texture = voxels x bytes per voxel");
    Check(table == 16 * n * (c.Mode == 0 ? n : 1), "one table texture of 16 bytes per entry");
    const vtkIdType target = pixels * (16 + (c.Mode == 0 ? 8 : 0));
    Check(other >= target && other <= target + 4 * pixels + 4 * 1024 * 1024,
      "the rest: the float target (+ reuse + depth/stencil) and small buffers");
    m->ReleaseGraphicsResources(s.Window);
    Check(m->GetVolumeTextureMemorySize() == 0 && m->GetTableTextureMemorySize() == 0 &&
        m->GetOtherGraphicsMemorySize() == 0,
      "nothing held after ReleaseGraphicsResources");
  }

  // A second spacing adds a table; post-classification's is one row.
  {
    vtkSmartPointer<vtkImageData> img = Wavelet(VTK_UNSIGNED_CHAR);
    auto m = Ours(img, 0);
    Scene s(m, SharpProperty(0.0, 255.0), size);
    s.Window->Render();
    const vtkIdType one = m->GetTableTextureMemorySize();
    m->SetSampleDistance(0.25); // the automatic one is 0.5
    s.Window->Render();
    Check(m->GetTableTextureMemorySize() == 2 * one, "a table per cached spacing");
  }

  // The property after VTK's fixed-point ray caster rendered it (which creates a default
  // gradient-opacity function): no gradient-opacity warning.
  {
    vtkSmartPointer<vtkImageData> img = Wavelet(VTK_UNSIGNED_CHAR);
    vtkSmartPointer<vtkVolumeProperty> prop = SmoothProperty(0.0, 255.0);
    vtkNew<vtkFixedPointVolumeRayCastMapper> fixed;
    fixed->SetInputData(img);
    {
      Scene s(fixed, prop, 60);
      s.Window->Render();
    }
    Check(prop->HasGradientOpacity(0) != 0, "VTK made a default gradient-opacity function");
    auto m = Ours(img, 0);
    EventCounter events;
    events.Watch(m);
    Scene s(m, prop, 60);
    s.Window->Render();
    Check(events.Warnings == 0, "no warning for a constant-1 gradient opacity: " + events.Last);
    Check(m->GetGradientTextureMemorySize() == 0, "constant-1 gradient opacity: no gradient");
    vtkNew<vtkPiecewiseFunction> g;
    g->AddPoint(0.0, 0.0);
    g->AddPoint(10.0, 1.0);
    prop->SetGradientOpacity(g);
    s.Window->Render();
    // A real one is rendered (no "not supported" warning any more), with a gradient texture
    // of three half floats per voxel, freed with the rest.
    Check(events.Warnings == 0, "a real gradient opacity is rendered, not warned about");
    Check(m->GetGradientTextureMemorySize() == 6 * 64 * 64 * 64, "gradient texture bytes");
    m->ReleaseGraphicsResources(s.Window);
    Check(m->GetGradientTextureMemorySize() == 0, "gradient texture released");
  }
  return Failures() != 0;
}
