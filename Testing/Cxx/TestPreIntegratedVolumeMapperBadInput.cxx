// What the mapper cannot render is refused with an error, draws nothing, raises no OpenGL
// error and does not crash; what it can render with a conversion is warned about; it
// recovers when given good input again.
#include "PreIntegrationMapperTestUtilities.h"

#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageCast.h"
#include "vtkIntArray.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkTextureObject.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnsignedShortArray.h"

#include <limits>

namespace
{
using namespace preint_test;

vtkSmartPointer<vtkImageData> Image(int nx, int ny, int nz, vtkDataArray* scalars)
{
  auto img = vtkSmartPointer<vtkImageData>::New();
  img->SetDimensions(nx, ny, nz);
  if (scalars)
  {
    img->GetPointData()->SetScalars(scalars);
  }
  return img;
}

// Renders img (nullptr: no input) and checks for an error (or a warning) and the image.
void Case(const std::string& name, vtkImageData* img, bool expectError, bool expectWarning,
  bool expectDrawn, vtkVolumeProperty* prop = nullptr,
  void (*setup)(vtkPreIntegratedVolumeMapper*) = nullptr)
{
  vtkNew<vtkPreIntegratedVolumeMapper> m;
  m->CheckGLErrorsOn();
  m->GetPreIntegrationTable()->SetTableSize(256); // fast with any integrator
  if (img)
  {
    m->SetInputData(img);
  }
  if (setup)
  {
    setup(m);
  }
  EventCounter events;
  events.Watch(m);
  vtkSmartPointer<vtkVolumeProperty> p = prop ? prop : SmoothProperty(0.0, 255.0, 0.6).Get();
  Scene s(m, p, 100);
  if (img)
  {
    // Reset the camera on the data (the renderer ignores props with invalid bounds).
    s.Renderer->ResetCamera(img->GetBounds());
  }
  const std::vector<unsigned char> pixels = Grab(s.Window);
  std::cout << name << ": errors " << events.Errors << ", warnings " << events.Warnings
            << ", lit pixels " << Lit(pixels) << (events.Last.empty() ? "" : "\n  last: ")
            << events.Last << "\n";
  Check((events.Errors > 0) == expectError, name + ": error reported as expected");
  Check((events.Warnings > 0) == expectWarning, name + ": warning as expected");
  Check((Lit(pixels) > 0) == expectDrawn, name + ": drawn as expected");
  Check(m->GetGLErrorCount() == 0, name + ": no OpenGL error");
}
}

int TestPreIntegratedVolumeMapperBadInput(int, char*[])
{
  // No input at all. (A renderer does not even call a volume mapper without input: its
  // bounds are invalid. Called directly, it refuses.)
  {
    vtkNew<vtkPreIntegratedVolumeMapper> m;
    EventCounter events;
    events.Watch(m);
    vtkNew<vtkRenderWindow> win;
    vtkNew<vtkRenderer> ren;
    win->SetSize(50, 50);
    win->AddRenderer(ren);
    win->Render();
    vtkNew<vtkVolume> vol;
    vol->SetMapper(m);
    vol->SetProperty(SmoothProperty(0.0, 255.0));
    m->Render(ren, vol);
    Check(events.Errors == 1, "no input: error reported");
  }

  // An image without scalars.
  Case("no scalars", Image(8, 8, 8, nullptr), true, false, false);

  // Five components (VTK's mappers take 1 to 4; 2 to 4 are rendered:
  // TestMapperComponents*.py).
  {
    vtkNew<vtkUnsignedCharArray> five;
    five->SetNumberOfComponents(5);
    five->SetNumberOfTuples(8 * 8 * 8);
    five->Fill(100);
    Case("5 components", Image(8, 8, 8, five), true, false, false);
  }

  // NaN and infinity in float scalars.
  for (float bad : { std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity() })
  {
    vtkSmartPointer<vtkImageData> img = Wavelet(VTK_FLOAT, 16);
    auto* f = vtkFloatArray::SafeDownCast(img->GetPointData()->GetScalars());
    f->SetValue(100, bad);
    f->Modified();
    Case(std::isnan(bad) ? "NaN scalars" : "infinite scalars", img, true, false, false,
      SmoothProperty(37.0, 277.0, 0.6));
  }

  // Larger than GL_MAX_3D_TEXTURE_SIZE along x: rendered in bricks (once refused).
  {
    vtkNew<vtkRenderWindow> probe;
    probe->SetSize(10, 10);
    probe->Render();
    const int maxSize =
      vtkTextureObject::GetMaximumTextureSize3D(vtkOpenGLRenderWindow::SafeDownCast(probe));
    std::cout << "GL_MAX_3D_TEXTURE_SIZE " << maxSize << "\n";
    Check(maxSize >= 256, "a 3D texture size limit is reported");
    vtkNew<vtkUnsignedCharArray> wide;
    wide->SetNumberOfTuples(static_cast<vtkIdType>(maxSize + 1) * 2 * 2);
    wide->Fill(200);
    Case("larger than GL_MAX_3D_TEXTURE_SIZE (bricks)", Image(maxSize + 1, 2, 2, wide), false,
      false, true);
  }

  // A graphics memory budget smaller than any brick, a brick size below 8 voxels + ghosts.
  Case("budget too small for one brick", Wavelet(VTK_UNSIGNED_CHAR, 16), true, false, false,
    nullptr, [](vtkPreIntegratedVolumeMapper* m) { m->SetMaximumGraphicsMemory(100); });
  Case("brick size too small", Wavelet(VTK_UNSIGNED_CHAR, 16), true, false, false, nullptr,
    [](vtkPreIntegratedVolumeMapper* m) { m->SetMaximumBrickSize(4); });

  // A transfer function without points.
  {
    vtkNew<vtkVolumeProperty> empty;
    vtkNew<vtkPiecewiseFunction> none;
    empty->SetScalarOpacity(none);
    Case("empty opacity function", Wavelet(VTK_UNSIGNED_CHAR, 16), true, false, false, empty);
  }

  // Scalars selected by a name that does not exist.
  Case("missing named array", Wavelet(VTK_UNSIGNED_CHAR, 16), true, false, false, nullptr,
    [](vtkPreIntegratedVolumeMapper* m) {
      m->SetScalarModeToUsePointFieldData();
      m->SelectScalarArray("no such array");
    });

  // An empty extent.
  {
    auto img = vtkSmartPointer<vtkImageData>::New();
    img->SetExtent(0, -1, 0, -1, 0, -1);
    vtkNew<vtkUnsignedCharArray> none;
    img->GetPointData()->SetScalars(none);
    Case("empty extent", img, true, false, false);
  }

  // Renderable: one voxel thick (a slab one spacing thick is drawn).
  {
    vtkNew<vtkUnsignedCharArray> flat;
    flat->SetNumberOfTuples(32 * 32);
    for (vtkIdType i = 0; i < 32 * 32; ++i)
    {
      flat->SetValue(i, static_cast<unsigned char>(i % 32 * 8));
    }
    Case("one voxel thick", Image(32, 32, 1, flat), false, false, true);
  }

  // Renderable with a warning: types OpenGL does not take are converted to float.
  for (int type : { VTK_INT, VTK_DOUBLE, VTK_UNSIGNED_INT })
  {
    vtkNew<vtkImageCast> cast;
    cast->SetInputData(Wavelet(VTK_UNSIGNED_CHAR, 16));
    cast->SetOutputScalarType(type);
    cast->Update();
    Case(std::string("type ") + vtkImageScalarTypeNameMacro(type), cast->GetOutput(), false,
      true, true);
  }

  // Renderable: cell scalars.
  {
    vtkNew<vtkUnsignedCharArray> cells;
    cells->SetNumberOfTuples(15 * 15 * 15);
    for (vtkIdType i = 0; i < cells->GetNumberOfTuples(); ++i)
    {
      cells->SetValue(i, static_cast<unsigned char>((i * 37) % 256));
    }
    auto img = Image(16, 16, 16, nullptr);
    img->GetCellData()->SetScalars(cells);
    Case("cell scalars", img, false, false, true);
  }

  // Not in an OpenGL render window: a renderer without a window.
  {
    vtkNew<vtkPreIntegratedVolumeMapper> m;
    m->SetInputData(Wavelet(VTK_UNSIGNED_CHAR, 16));
    EventCounter events;
    events.Watch(m);
    vtkNew<vtkRenderer> ren;
    vtkNew<vtkVolume> vol;
    vol->SetMapper(m);
    vol->SetProperty(SmoothProperty(0.0, 255.0));
    m->Render(ren, vol);
    Check(events.Errors == 1, "no window: error reported");
  }

  // Recovery: a mapper that refused bad input renders good input.
  {
    vtkNew<vtkPreIntegratedVolumeMapper> m;
    m->CheckGLErrorsOn();
    vtkSmartPointer<vtkImageData> bad = Wavelet(VTK_FLOAT, 16);
    vtkFloatArray::SafeDownCast(bad->GetPointData()->GetScalars())
      ->SetValue(5, std::numeric_limits<float>::quiet_NaN());
    m->SetInputData(bad);
    m->GetPreIntegrationTable()->SetTableSize(256);
    EventCounter events;
    events.Watch(m);
    Scene s(m, SmoothProperty(37.0, 277.0, 0.6), 100);
    const std::vector<unsigned char> none = Grab(s.Window);
    m->SetInputData(Wavelet(VTK_FLOAT, 16));
    const std::vector<unsigned char> some = Grab(s.Window);
    Check(events.Errors == 1 && Lit(none) == 0 && Lit(some) > 100,
      "recovers after bad input: " + events.Last);
    Check(m->GetGLErrorCount() == 0, "recovery: no OpenGL error");
  }
  return Failures() != 0;
}
