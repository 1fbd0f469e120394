// Every bad input: an error naming the problem (caught by an ErrorEvent observer), an empty
// output, no crash; fixing the problem gives a table again.
#include "PreIntegrationTestUtilities.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkTestErrorObserver.h"

#include <functional>
#include <limits>
#include <string>

namespace
{
struct Case
{
  const char* Name;
  const char* Message; // expected part of the error text
  std::function<void(vtkPreIntegrationTable*)> Break;
};

vtkSmartPointer<vtkVolumeProperty> GoodProperty()
{
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0, 0.0);
  opacity->AddPoint(255, 0.5);
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0, 1, 1, 1);
  property->SetScalarOpacity(opacity);
  property->SetColor(color);
  return property;
}

vtkSmartPointer<vtkImageData> Volume(int type, double value0, double value1)
{
  auto volume = vtkSmartPointer<vtkImageData>::New();
  volume->SetDimensions(3, 3, 3);
  volume->AllocateScalars(type, 1);
  vtkDataArray* s = volume->GetPointData()->GetScalars();
  for (vtkIdType i = 0; i < s->GetNumberOfTuples(); ++i)
  {
    s->SetComponent(i, 0, i % 2 ? value1 : value0);
  }
  return volume;
}
}

int TestPreIntegrationTableErrors(int, char*[])
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const Case cases[] = {
    { "no property", "No volume property", [](vtkPreIntegrationTable* t) { t->SetVolumeProperty(nullptr); } },
    { "empty opacity", "scalar opacity transfer function has no points",
      [](vtkPreIntegrationTable* t) {
        vtkNew<vtkPiecewiseFunction> empty;
        t->GetVolumeProperty()->SetScalarOpacity(empty);
      } },
    { "empty colour", "color transfer function has no points",
      [](vtkPreIntegrationTable* t) {
        vtkNew<vtkColorTransferFunction> empty;
        t->GetVolumeProperty()->SetColor(empty);
      } },
    { "empty gray", "gray transfer function has no points",
      [](vtkPreIntegrationTable* t) {
        vtkNew<vtkPiecewiseFunction> empty;
        t->GetVolumeProperty()->SetColor(empty);
      } },
    { "unit distance 0", "ScalarOpacityUnitDistance",
      [](vtkPreIntegrationTable* t) { t->GetVolumeProperty()->SetScalarOpacityUnitDistance(0.0); } },
    { "unit distance NaN", "ScalarOpacityUnitDistance",
      [nan](vtkPreIntegrationTable* t) { t->GetVolumeProperty()->SetScalarOpacityUnitDistance(nan); } },
    { "N = 1", "TableSize 1 is out of range", [](vtkPreIntegrationTable* t) { t->SetTableSize(1); } },
    { "N = -3", "TableSize -3 is out of range", [](vtkPreIntegrationTable* t) { t->SetTableSize(-3); } },
    { "N = 8193", "TableSize 8193 is out of range", [](vtkPreIntegrationTable* t) { t->SetTableSize(8193); } },
    { "d = 0", "SampleDistance must be finite and > 0", [](vtkPreIntegrationTable* t) { t->SetSampleDistance(0.0); } },
    { "d < 0", "SampleDistance must be finite and > 0", [](vtkPreIntegrationTable* t) { t->SetSampleDistance(-1.0); } },
    { "d NaN", "SampleDistance must be finite and > 0", [nan](vtkPreIntegrationTable* t) { t->SetSampleDistance(nan); } },
    { "d inf", "SampleDistance must be finite and > 0", [inf](vtkPreIntegrationTable* t) { t->SetSampleDistance(inf); } },
    { "lo = hi", "need lo < hi", [](vtkPreIntegrationTable* t) { t->SetScalarRange(5, 5); } },
    { "lo > hi", "need lo < hi", [](vtkPreIntegrationTable* t) { t->SetScalarRange(10, 0); } },
    { "range NaN", "is not finite", [nan](vtkPreIntegrationTable* t) { t->SetScalarRange(nan, 1); } },
    { "range inf", "is not finite", [inf](vtkPreIntegrationTable* t) { t->SetScalarRange(0, inf); } },
    { "range too narrow", "too narrow",
      [](vtkPreIntegrationTable* t) {
        t->SetScalarRange(1.0, 1.0 + 1e-15);
        t->SetTableSize(8192);
      } },
    { "range too wide", "too wide",
      [](vtkPreIntegrationTable* t) { t->SetScalarRange(-1e308, 1e308); } },
    { "input without scalars", "no point scalars",
      [](vtkPreIntegrationTable* t) {
        vtkNew<vtkImageData> empty;
        empty->SetDimensions(2, 2, 2);
        t->SetInputData(empty);
      } },
    { "input scalars all NaN", "no finite values",
      [nan](vtkPreIntegrationTable* t) { t->SetInputData(Volume(VTK_FLOAT, nan, nan)); } },
    { "input scalars with inf", "is not finite",
      [inf](vtkPreIntegrationTable* t) { t->SetInputData(Volume(VTK_DOUBLE, 1.0, inf)); } },
  };

  int failures = 0;
  for (const Case& c : cases)
  {
    vtkNew<vtkPreIntegrationTable> table;
    table->SetVolumeProperty(GoodProperty());
    table->SetTableSize(16);
    vtkNew<vtkTest::ErrorObserver> errors;
    table->AddObserver(vtkCommand::ErrorEvent, errors);
    table->AddObserver(vtkCommand::WarningEvent, errors);
    c.Break(table);
    table->Update();
    const bool fired = errors->GetError() != 0;
    const std::string message = errors->GetErrorMessage();
    const vtkIdType points = table->GetOutput()->GetNumberOfPoints();
    if (!fired || message.find(c.Message) == std::string::npos || points != 0 ||
      table->GetOutput()->GetPointData()->GetScalars() != nullptr)
    {
      std::cerr << "FAILED: " << c.Name << ": error " << fired << " message '" << message
                << "' (expected '" << c.Message << "'), " << points << " output points\n";
      ++failures;
    }
    else
    {
      std::cout << c.Name << ": " << message.substr(message.rfind("): ") + 3);
    }
    // Repair: a fresh good setup executes without errors and gives a table.
    errors->Clear();
    table->SetInputData(nullptr);
    table->SetVolumeProperty(GoodProperty());
    table->SetTableSize(16);
    table->SetSampleDistance(1.0);
    table->SetScalarRange(0, 255);
    table->Update();
    if (errors->GetError() || table->GetOutput()->GetNumberOfPoints() != 256)
    {
      std::cerr << "FAILED: " << c.Name << ": no table after repairing the input\n";
      ++failures;
    }
  }
  return failures ? 1 : 0;
}
