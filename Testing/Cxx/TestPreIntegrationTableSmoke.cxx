// Smoke test: the table has the documented layout and its diagonal equals VTK's
// opacity-corrected opacity at transfer-function nodes.
#include "vtkColorTransferFunction.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPreIntegrationTable.h"
#include "vtkVolumeProperty.h"

#include <cmath>
#include <iostream>

int TestPreIntegrationTableSmoke(int, char*[])
{
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0, 0.0);
  opacity->AddPoint(255, 0.5);
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0, 1, 0, 0);
  color->AddRGBPoint(255, 0, 0, 1);
  vtkNew<vtkVolumeProperty> property;
  property->SetScalarOpacity(opacity);
  property->SetColor(color);

  vtkNew<vtkPreIntegrationTable> table;
  table->SetVolumeProperty(property);
  table->SetSampleDistance(2.0);
  table->Update();
  vtkImageData* out = table->GetOutput();
  int dims[3];
  out->GetDimensions(dims);
  if (dims[0] != 256 || dims[1] != 256 || dims[2] != 1)
  {
    std::cerr << "unexpected dimensions " << dims[0] << " " << dims[1] << " " << dims[2] << "\n";
    return 1;
  }
  auto* a = vtkFloatArray::SafeDownCast(out->GetPointData()->GetArray("PreIntegration"));
  if (!a || a->GetNumberOfComponents() != 4 || out->GetPointData()->GetScalars() != a)
  {
    std::cerr << "missing PreIntegration scalars\n";
    return 1;
  }
  const int i = 255;
  const double expected = 1.0 - std::pow(1.0 - 0.5, 2.0);
  const double got = a->GetComponent(static_cast<vtkIdType>(i) * 256 + i, 3);
  if (std::abs(got - expected) > 1e-5)
  {
    std::cerr << "diagonal alpha " << got << " expected " << expected << "\n";
    return 1;
  }
  return 0;
}
