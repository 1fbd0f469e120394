// Builds a pre-integration table for a small transfer function, prints a few entries and
// checks the diagonal against VTK's opacity correction 1 - (1 - alpha)^(d/u).
#include "vtkColorTransferFunction.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPreIntegrationTable.h"
#include "vtkVolumeProperty.h"

#include <cmath>
#include <cstdio>

int main()
{
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0, 0.0);
  opacity->AddPoint(100, 0.0);
  opacity->AddPoint(128, 0.8);
  opacity->AddPoint(156, 0.0);
  opacity->AddPoint(255, 0.2);
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0, 0.0, 0.0, 1.0);
  color->AddRGBPoint(128, 1.0, 0.8, 0.2);
  color->AddRGBPoint(255, 1.0, 1.0, 1.0);
  vtkNew<vtkVolumeProperty> property;
  property->SetScalarOpacity(opacity);
  property->SetColor(color);

  vtkNew<vtkPreIntegrationTable> table;
  table->SetVolumeProperty(property);
  table->SetScalarRange(0, 255);
  table->SetSampleDistance(2.0); // slab length in world units
  table->Update();

  vtkImageData* image = table->GetOutput();
  auto* rgba = vtkFloatArray::SafeDownCast(image->GetPointData()->GetScalars());
  const int n = image->GetDimensions()[0];
  if (!rgba || n != table->GetEffectiveTableSize())
  {
    std::printf("no table\n");
    return 1;
  }
  std::printf("%s table %d x %d, range [%g, %g], d = %g\n", table->GetMethodAsString(), n, n,
    image->GetOrigin()[0], image->GetOrigin()[0] + (n - 1) * image->GetSpacing()[0],
    table->GetSampleDistance());
  int failures = 0;
  for (int i : { 0, 100, 128, 140, 255 })
  {
    const double s = image->GetOrigin()[0] + i * image->GetSpacing()[0];
    const double expected = 1.0 - std::pow(1.0 - opacity->GetValue(s), 2.0);
    float e[4];
    rgba->GetTypedTuple(static_cast<vtkIdType>(i) * n + i, e);
    std::printf("  sf = sb = %5.1f: rgba %.4f %.4f %.4f %.4f (VTK's corrected alpha %.4f)\n", s,
      e[0], e[1], e[2], e[3], expected);
    failures += std::abs(e[3] - expected) > 1e-5;
  }
  float up[4], down[4];
  rgba->GetTypedTuple(static_cast<vtkIdType>(200) * n + 50, up);   // sf = 50, sb = 200
  rgba->GetTypedTuple(static_cast<vtkIdType>(50) * n + 200, down); // sf = 200, sb = 50
  std::printf("  slab 50 -> 200: rgba %.4f %.4f %.4f %.4f; 200 -> 50: %.4f %.4f %.4f %.4f\n",
    up[0], up[1], up[2], up[3], down[0], down[1], down[2], down[3]);
  failures += std::abs(up[3] - down[3]) > 1e-6; // alpha is symmetric
  std::printf(failures ? "FAILED\n" : "ok\n");
  return failures ? 1 : 0;
}
