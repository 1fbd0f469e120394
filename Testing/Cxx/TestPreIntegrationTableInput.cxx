// The input port, the automatic table size, the constant-volume rule, the output's
// geometry and field data, progress events and abort.
#include "PreIntegrationTestUtilities.h"

#include "vtkCallbackCommand.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkImageExtractComponents.h"
#include "vtkStringArray.h"
#include "vtkTestErrorObserver.h"

#include <limits>
#include <string>

namespace
{
vtkSmartPointer<vtkImageData> Ramp(int type, double a, double b)
{
  auto volume = vtkSmartPointer<vtkImageData>::New();
  volume->SetDimensions(5, 4, 3);
  volume->AllocateScalars(type, 1);
  vtkDataArray* s = volume->GetPointData()->GetScalars();
  const vtkIdType n = s->GetNumberOfTuples();
  for (vtkIdType i = 0; i < n; ++i)
  {
    s->SetComponent(i, 0, a + (b - a) * i / (n - 1));
  }
  return volume;
}

struct Progress
{
  int Events = 0;
  double Last = -1.0;
  bool Decreased = false;
  bool Abort = false;
};

void OnProgress(vtkObject* caller, unsigned long, void* clientData, void* callData)
{
  auto* p = static_cast<Progress*>(clientData);
  const double v = *static_cast<double*>(callData);
  p->Decreased = p->Decreased || v < p->Last;
  p->Last = v;
  ++p->Events;
  if (p->Abort && v > 0.0)
  {
    static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
  }
}

double FieldValue(vtkImageData* image, const char* name, int i = 0)
{
  auto* a = vtkDoubleArray::SafeDownCast(image->GetFieldData()->GetArray(name));
  return a ? a->GetValue(i) : std::numeric_limits<double>::quiet_NaN();
}
}

int TestPreIntegrationTableInput(int, char*[])
{
  int failures = 0;
  auto fail = [&](const std::string& what) {
    std::cerr << "FAILED: " << what << "\n";
    ++failures;
  };
  vtkNew<vtkVolumeProperty> property;
  preint_test::MakeSpikyProperty(property, 0, 255, 256, 0);
  property->SetScalarOpacityUnitDistance(0.75);
  vtkNew<vtkPreIntegrationTable> table;
  table->SetVolumeProperty(property);
  table->SetSampleDistance(2.0);

  // Automatic size: 256 without input, 512 with one (8-bit scalars too).
  table->UpdateInformation();
  if (table->GetEffectiveTableSize() != 256)
  {
    fail("no input: effective size " + std::to_string(table->GetEffectiveTableSize()));
  }
  const struct
  {
    int Type;
    int Size;
  } types[] = { { VTK_UNSIGNED_CHAR, 512 }, { VTK_SIGNED_CHAR, 512 }, { VTK_SHORT, 512 },
    { VTK_UNSIGNED_SHORT, 512 }, { VTK_FLOAT, 512 }, { VTK_DOUBLE, 512 } };
  for (const auto& t : types)
  {
    table->SetInputData(Ramp(t.Type, 10, 100));
    table->Update();
    int dims[3];
    table->GetOutput()->GetDimensions(dims);
    if (table->GetEffectiveTableSize() != t.Size || dims[0] != t.Size || dims[1] != t.Size ||
      dims[2] != 1)
    {
      fail(std::string("automatic size for ") + vtkImageScalarTypeNameMacro(t.Type) + ": " +
        std::to_string(dims[0]));
    }
  }
  table->SetTableSize(300);
  table->Update();
  if (table->GetOutput()->GetDimensions()[0] != 300 || table->GetEffectiveTableSize() != 300)
  {
    fail("explicit TableSize 300 not used");
  }

  // The input's range, geometry and field data.
  table->SetTableSize(64);
  table->SetInputData(Ramp(VTK_SHORT, -20, 180));
  table->Update();
  vtkImageData* out = table->GetOutput();
  const double delta = 200.0 / 63;
  if (std::abs(out->GetOrigin()[0] + 20) > 1e-12 || std::abs(out->GetOrigin()[1] + 20) > 1e-12 ||
    std::abs(out->GetSpacing()[0] - delta) > 1e-12 || std::abs(out->GetSpacing()[1] - delta) > 1e-12)
  {
    fail("origin/spacing do not follow the input range [-20, 180]");
  }
  if (FieldValue(out, "ScalarRange", 0) != -20 || FieldValue(out, "ScalarRange", 1) != 180 ||
    FieldValue(out, "SampleDistance") != 2.0 || FieldValue(out, "ScalarOpacityUnitDistance") != 0.75)
  {
    fail("field data ScalarRange / SampleDistance / ScalarOpacityUnitDistance");
  }
  auto* method = vtkStringArray::SafeDownCast(out->GetFieldData()->GetAbstractArray("Method"));
  if (!method || method->GetValue(0) != "Exact" || std::string(table->GetMethodAsString()) != "Exact")
  {
    fail("field data Method");
  }
  if (!out->GetPointData()->GetScalars() ||
    std::string(out->GetPointData()->GetScalars()->GetName()) != "PreIntegration" ||
    out->GetPointData()->GetScalars()->GetNumberOfComponents() != 4 ||
    out->GetPointData()->GetScalars()->GetDataType() != VTK_FLOAT)
  {
    fail("active scalars are not the 4-component float 'PreIntegration'");
  }
  // Off: the explicit range wins, also for downstream filters' geometry.
  table->UseInputScalarRangeOff();
  table->SetScalarRange(0, 126);
  vtkNew<vtkImageExtractComponents> extract;
  extract->SetInputConnection(table->GetOutputPort());
  extract->SetComponents(3);
  extract->Update();
  if (std::abs(extract->GetOutput()->GetSpacing()[0] - 2.0) > 1e-12 ||
    extract->GetOutput()->GetOrigin()[0] != 0.0 || FieldValue(table->GetOutput(), "ScalarRange", 1) != 126)
  {
    fail("UseInputScalarRangeOff: geometry downstream is not that of [0, 126]");
  }
  table->UseInputScalarRangeOn();

  // A constant volume: the range is widened to [v - 0.5, v + 0.5] and the table is valid;
  // its diagonal at the centre value is the opacity-corrected alpha.
  for (double v : { 42.0, 4000.0 })
  {
    vtkNew<vtkTest::ErrorObserver> errors;
    table->AddObserver(vtkCommand::ErrorEvent, errors);
    table->SetTableSize(65); // odd: the centre is a table value
    table->SetInputData(Ramp(VTK_FLOAT, v, v));
    table->Update();
    const double w = std::max(0.5, 1e-3 * v);
    out = table->GetOutput();
    const double alphaU = property->GetScalarOpacity()->GetValue(v);
    const double expected = 1.0 - std::pow(1.0 - alphaU, 2.0 / 0.75);
    auto* a = vtkFloatArray::SafeDownCast(out->GetPointData()->GetScalars());
    const double got = a ? a->GetComponent(32 * 65 + 32, 3) : -1.0;
    if (errors->GetError() || FieldValue(out, "ScalarRange", 0) != v - w ||
      FieldValue(out, "ScalarRange", 1) != v + w || std::abs(got - expected) > 1e-5)
    {
      fail("constant volume " + std::to_string(v) + ": range " +
        std::to_string(FieldValue(out, "ScalarRange", 0)) + " .. " +
        std::to_string(FieldValue(out, "ScalarRange", 1)) + ", centre alpha " +
        std::to_string(got) + " expected " + std::to_string(expected));
    }
    table->RemoveObserver(errors);
  }
  // NaN voxels among finite ones: the finite range is used.
  {
    auto volume = Ramp(VTK_FLOAT, 0, 50);
    volume->GetPointData()->GetScalars()->SetComponent(3, 0, std::numeric_limits<double>::quiet_NaN());
    table->SetInputData(volume);
    table->Update();
    if (FieldValue(table->GetOutput(), "ScalarRange", 0) != 0 ||
      FieldValue(table->GetOutput(), "ScalarRange", 1) != 50)
    {
      fail("NaN voxels: range is not that of the finite values");
    }
  }

  // Progress: monotone events ending at 1; several for a big table.
  table->SetInputData(nullptr);
  table->SetTableSize(1024);
  Progress progress;
  vtkNew<vtkCallbackCommand> cb;
  cb->SetCallback(OnProgress);
  cb->SetClientData(&progress);
  table->AddObserver(vtkCommand::ProgressEvent, cb);
  for (int m = vtkPreIntegrationTable::Exact; m <= vtkPreIntegrationTable::IntegralFunctions; ++m)
  {
    progress = Progress();
    table->SetMethod(m);
    table->Update();
    if (progress.Events < 4 || progress.Last != 1.0 || progress.Decreased)
    {
      fail(std::string(table->GetMethodAsString()) + ": " + std::to_string(progress.Events) +
        " progress events, last " + std::to_string(progress.Last));
    }
  }
  // Abort from a progress observer: an empty output.
  progress = Progress();
  progress.Abort = true;
  table->SetMethodToExact();
  table->SetSampleDistance(3.0);
  table->Update();
  if (table->GetOutput()->GetNumberOfPoints() != 0)
  {
    fail("abort: the output is not empty");
  }
  return failures ? 1 : 0;
}
