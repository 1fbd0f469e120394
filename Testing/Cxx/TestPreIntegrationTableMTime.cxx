// MTime-correct pipeline: each input of the table re-executes it, nothing else does.
// A re-executed table reuses its array's memory only where nothing else holds the array:
// a table a caller kept stays as it was.
#include "PreIntegrationTestUtilities.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <vector>

namespace
{
struct Counter
{
  int Executions = 0;
};

void CountStart(vtkObject*, unsigned long, void* clientData, void*)
{
  static_cast<Counter*>(clientData)->Executions++;
}
}

int TestPreIntegrationTableMTime(int, char*[])
{
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0, 0.0);
  opacity->AddPoint(255, 0.8);
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0, 1, 0, 0);
  color->AddRGBPoint(255, 0, 0, 1);
  vtkNew<vtkVolumeProperty> property;
  property->SetScalarOpacity(opacity);
  property->SetColor(color);

  vtkNew<vtkPreIntegrationTable> table;
  table->SetVolumeProperty(property);
  table->SetTableSize(32);
  Counter counter;
  vtkNew<vtkCallbackCommand> cb;
  cb->SetCallback(CountStart);
  cb->SetClientData(&counter);
  table->AddObserver(vtkCommand::StartEvent, cb);

  int failures = 0;
  int expected = 0;
  auto check = [&](const char* what, bool reexecutes) {
    table->Update();
    expected += reexecutes ? 1 : 0;
    if (counter.Executions != expected)
    {
      std::cerr << "FAILED: after " << what << ": " << counter.Executions << " executions, expected "
                << expected << "\n";
      expected = counter.Executions;
      ++failures;
    }
  };

  check("the first Update", true);
  check("a second Update", false);
  vtkNew<vtkPiecewiseFunction> unrelated;
  unrelated->AddPoint(3, 0.5);
  table->GetMTime();
  table->GetEffectiveTableSize();
  check("modifying an unrelated function", false);

  opacity->AddPoint(128, 0.1);
  check("opacity->AddPoint", true);
  color->AddRGBPoint(128, 0, 1, 0);
  check("color->AddRGBPoint", true);
  property->SetScalarOpacityUnitDistance(2.0);
  check("SetScalarOpacityUnitDistance", true);
  table->SetSampleDistance(3.0);
  check("SetSampleDistance(3)", true);
  table->SetSampleDistance(3.0);
  check("SetSampleDistance(3) again", false);
  table->SetTableSize(48);
  check("SetTableSize", true);
  table->SetScalarRange(10, 200);
  check("SetScalarRange", true);
  table->SetMethodToIntegralFunctions();
  check("SetMethodToIntegralFunctions", true);
  table->SetMethodToExact();
  check("SetMethodToExact", true);
  table->ComputeFrontWeightedOn();
  check("ComputeFrontWeightedOn", true);
  if (!table->GetOutput()->GetPointData()->GetArray("PreIntegrationFront"))
  {
    std::cerr << "FAILED: no PreIntegrationFront array after ComputeFrontWeightedOn\n";
    ++failures;
  }
  table->SetComputeFrontWeighted(1);
  check("SetComputeFrontWeighted(1) again", false);
  table->ComputeFrontWeightedOff();
  check("ComputeFrontWeightedOff", true);
  if (table->GetOutput()->GetPointData()->GetArray("PreIntegrationFront"))
  {
    std::cerr << "FAILED: a PreIntegrationFront array after ComputeFrontWeightedOff\n";
    ++failures;
  }

  vtkNew<vtkPiecewiseFunction> gray;
  gray->AddPoint(0, 0.5);
  gray->AddPoint(255, 1.0);
  property->SetColor(gray);
  check("property->SetColor(gray)", true);
  gray->AddPoint(100, 0.0);
  check("gray->AddPoint", true);

  vtkNew<vtkVolumeProperty> other; // no colour function: VTK creates a default one
  other->SetScalarOpacity(opacity);
  table->SetVolumeProperty(other);
  check("SetVolumeProperty(other)", true);
  check("Update after the default colour function was created", false);

  // The input's range.
  vtkNew<vtkImageData> volume;
  volume->SetDimensions(4, 4, 4);
  volume->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  auto* s = vtkUnsignedCharArray::SafeDownCast(volume->GetPointData()->GetScalars());
  for (vtkIdType i = 0; i < s->GetNumberOfTuples(); ++i)
  {
    s->SetValue(i, static_cast<unsigned char>(20 + i));
  }
  table->SetInputData(volume);
  check("SetInputData", true);
  check("Update with the same input", false);
  s->SetValue(0, 5);
  s->Modified();
  volume->Modified();
  check("modifying the input scalars", true);
  double* range = vtkDoubleArray::SafeDownCast(
    table->GetOutput()->GetFieldData()->GetArray("ScalarRange"))->GetPointer(0);
  if (range[0] != 5.0 || range[1] != 20.0 + 63.0)
  {
    std::cerr << "FAILED: the table's range " << range[0] << ", " << range[1]
              << " is not the input's\n";
    ++failures;
  }
  table->UseInputScalarRangeOff();
  check("UseInputScalarRangeOff", true);

  // And the output follows: the field data holds the new d.
  table->SetSampleDistance(0.5);
  check("SetSampleDistance(0.5)", true);
  const double d = vtkDoubleArray::SafeDownCast(
    table->GetOutput()->GetFieldData()->GetArray("SampleDistance"))->GetValue(0);
  if (d != 0.5)
  {
    std::cerr << "FAILED: field data SampleDistance " << d << "\n";
    ++failures;
  }

  // Memory reuse: a new function's table is written into the last one's array when
  // nobody else holds it; a kept array is left alone (and its values unchanged).
  auto scalars = [&]() {
    return vtkFloatArray::SafeDownCast(table->GetOutput()->GetPointData()->GetScalars());
  };
  const float* before = scalars()->GetPointer(0);
  opacity->AddPoint(60, 0.3);
  check("opacity->AddPoint (reuse)", true);
  if (scalars()->GetPointer(0) != before)
  {
    std::cerr << "FAILED: a new table of the same size did not reuse the array\n";
    ++failures;
  }
  vtkSmartPointer<vtkFloatArray> kept = scalars();
  std::vector<float> copy(kept->GetPointer(0), kept->GetPointer(0) + 4 * kept->GetNumberOfTuples());
  opacity->AddPoint(90, 0.9);
  check("opacity->AddPoint (an array kept)", true);
  if (scalars() == kept.Get() || !std::equal(copy.begin(), copy.end(), kept->GetPointer(0)))
  {
    std::cerr << "FAILED: a kept table array was reused or changed\n";
    ++failures;
  }
  if (std::equal(copy.begin(), copy.end(), scalars()->GetPointer(0)))
  {
    std::cerr << "FAILED: the new function gave the same table\n";
    ++failures;
  }
  return failures ? 1 : 0;
}
