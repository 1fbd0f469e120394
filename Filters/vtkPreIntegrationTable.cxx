// vtkPreIntegrationTable: the filter's settings, the pipeline passes, the checks of its
// inputs and the output's geometry and field data. The integration itself lives in
// vtkPreIntegrationTableInternals.h (sampling and the three integrators). The table math
// knows no OpenGL.
#include "vtkPreIntegrationTable.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkVolumeProperty.h"

#include "vtkPreIntegrationTableInternals.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

vtkStandardNewMacro(vtkPreIntegrationTable);
vtkCxxSetObjectMacro(vtkPreIntegrationTable, VolumeProperty, vtkVolumeProperty);

vtkPreIntegrationTable::vtkPreIntegrationTable()
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(1);
}

vtkPreIntegrationTable::~vtkPreIntegrationTable()
{
  this->SetVolumeProperty(nullptr);
}

const char* vtkPreIntegrationTable::GetMethodAsString(int method)
{
  switch (method)
  {
    case Exact:
      return "Exact";
    case IntegralFunctions:
      return "IntegralFunctions";
    case BruteForce:
      return "BruteForce";
    default:
      return "Unknown";
  }
}

const char* vtkPreIntegrationTable::GetMethodAsString()
{
  return vtkPreIntegrationTable::GetMethodAsString(this->Method);
}

int vtkPreIntegrationTable::GetEffectiveTableSize()
{
  if (this->TableSize != 0)
  {
    return this->TableSize;
  }
  // With an input, also 8-bit: its interpolated scalars fall between the grey values.
  return this->InputScalarType == -1 ? 256 : 512;
}

vtkMTimeType vtkPreIntegrationTable::GetMTime()
{
  vtkMTimeType mtime = this->Superclass::GetMTime();
  if (this->VolumeProperty)
  {
    mtime = std::max(mtime, this->VolumeProperty->GetMTime());
  }
  return mtime;
}

int vtkPreIntegrationTable::FillInputPortInformation(int port, vtkInformation* info)
{
  this->Superclass::FillInputPortInformation(port, info);
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

int vtkPreIntegrationTable::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->InputScalarType = -1;
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  if (inInfo)
  {
    vtkInformation* scalarInfo = vtkDataObject::GetActiveFieldInformation(
      inInfo, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
    if (scalarInfo && scalarInfo->Has(vtkDataObject::FIELD_ARRAY_TYPE()))
    {
      this->InputScalarType = scalarInfo->Get(vtkDataObject::FIELD_ARRAY_TYPE());
    }
  }
  // An invalid size still gets a (1-point) extent so that RequestData runs and reports it.
  const int n = std::min(std::max(this->GetEffectiveTableSize(), 1), MaximumTableSize);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  int extent[6] = { 0, n - 1, 0, n - 1, 0, 0 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  // Geometry is final here only for an explicit range; RequestData sets it on the data.
  const bool explicitRange = !inInfo || !this->UseInputScalarRange;
  const double lo = explicitRange ? this->ScalarRange[0] : 0.0;
  const double delta =
    explicitRange && n > 1 ? (this->ScalarRange[1] - this->ScalarRange[0]) / (n - 1) : 1.0;
  outInfo->Set(vtkDataObject::ORIGIN(), lo, lo, 0.0);
  outInfo->Set(vtkDataObject::SPACING(), delta, delta, 1.0);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_FLOAT, 4);
  return 1;
}

int vtkPreIntegrationTable::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // The whole input is needed for its scalar range.
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  if (inInfo)
  {
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
      inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
  }
  return 1;
}

bool vtkPreIntegrationTable::ComputeScalarRange(vtkImageData* input, double range[2])
{
  if (!input || !this->UseInputScalarRange)
  {
    range[0] = this->ScalarRange[0];
    range[1] = this->ScalarRange[1];
    if (!std::isfinite(range[0]) || !std::isfinite(range[1]))
    {
      vtkErrorMacro("ScalarRange [" << range[0] << ", " << range[1] << "] is not finite.");
      return false;
    }
    if (range[0] >= range[1])
    {
      vtkErrorMacro(
        "ScalarRange [" << range[0] << ", " << range[1] << "] is empty: need lo < hi.");
      return false;
    }
    return true;
  }
  vtkDataArray* scalars = input->GetPointData()->GetScalars();
  if (!scalars)
  {
    vtkErrorMacro("The input has no point scalars.");
    return false;
  }
  scalars->GetRange(range, 0); // skips NaN values
  if (std::isnan(range[0]) || std::isnan(range[1]) || range[0] > range[1])
  {
    vtkErrorMacro("The input scalars '" << (scalars->GetName() ? scalars->GetName() : "")
                                        << "' have no finite values (all NaN or empty).");
    return false;
  }
  if (!std::isfinite(range[0]) || !std::isfinite(range[1]))
  {
    vtkErrorMacro("The input scalars' range [" << range[0] << ", " << range[1]
                                               << "] is not finite.");
    return false;
  }
  if (range[0] == range[1])
  {
    // A constant volume: a table around its value, so that it still renders.
    const double w = std::max(0.5, 1e-3 * std::abs(range[0]));
    range[0] -= w;
    range[1] += w;
    vtkDebugMacro("Constant input scalars: table range widened to [" << range[0] << ", "
                                                                      << range[1] << "].");
  }
  return true;
}

int vtkPreIntegrationTable::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  output->Initialize();
  // Errors return 1 with an empty output: the failure is reported once, by this filter.

  if (!this->VolumeProperty)
  {
    vtkErrorMacro("No volume property set.");
    return 1;
  }
  const int n = this->GetEffectiveTableSize();
  if (n < MinimumTableSize || n > MaximumTableSize)
  {
    vtkErrorMacro("TableSize " << n << " is out of range [" << MinimumTableSize << ", "
                               << MaximumTableSize << "].");
    return 1;
  }
  const double d = this->SampleDistance;
  if (!std::isfinite(d) || d <= 0.0)
  {
    vtkErrorMacro("SampleDistance must be finite and > 0, got " << d << ".");
    return 1;
  }
  double range[2];
  if (!this->ComputeScalarRange(vtkImageData::GetData(inputVector[0], 0), range))
  {
    return 1;
  }
  // The bins must be representable: hi - lo finite, lo + delta > lo.
  const double delta = (range[1] - range[0]) / (n - 1);
  if (!std::isfinite(delta) || !(delta > 0.0) || !(range[0] + delta > range[0]))
  {
    std::ostringstream r; // vtkErrorMacro's stream takes no manipulators
    r << std::setprecision(17) << "[" << range[0] << ", " << range[1] << "]";
    vtkErrorMacro("ScalarRange " << r.str() << " is too "
                                 << (std::isfinite(delta) ? "narrow" : "wide") << " for " << n
                                 << " entries.");
    return 1;
  }

  vtkPreIntegrationTableInternals::SampledTransferFunction tf;
  const std::string problem =
    tf.Build(this->VolumeProperty, range[0], range[1], n, this->TransparencyFloor);
  if (!problem.empty())
  {
    vtkErrorMacro("Invalid volume property: " << problem << ".");
    return 1;
  }

  vtkFloatArray* table = this->TableArray(0, n, "PreIntegration");
  if (!table)
  {
    vtkErrorMacro("Could not allocate a table of " << n << " x " << n << " RGBA floats.");
    return 1;
  }
  float* out = table->GetPointer(0);
  vtkFloatArray* frontTable = nullptr;
  float* front = nullptr;
  if (this->ComputeFrontWeighted)
  {
    frontTable = this->TableArray(1, n, vtkPreIntegrationTable::GetFrontWeightedArrayName());
    if (!frontTable)
    {
      vtkErrorMacro("Could not allocate a front-weighted table of " << n << " x " << n
                                                                    << " RGBA floats.");
      return 1;
    }
    front = frontTable->GetPointer(0);
  }

  this->UpdateProgress(0.0);
  auto progress = [this](double p) {
    this->UpdateProgress(p);
    return !this->GetAbortExecute();
  };
  bool done = false;
  switch (this->Method)
  {
    case IntegralFunctions:
      done = vtkPreIntegrationTableInternals::ComputeIntegralFunctions(tf, d, out, front, progress);
      break;
    case BruteForce:
      done = vtkPreIntegrationTableInternals::ComputeBruteForce(tf, d, out, front, progress);
      break;
    default:
      done = vtkPreIntegrationTableInternals::ComputeExact(tf, d, out, front, progress);
      break;
  }
  if (!done)
  {
    return 1; // aborted: leave the output empty
  }

  output->SetExtent(0, n - 1, 0, n - 1, 0, 0);
  output->SetOrigin(range[0], range[0], 0.0);
  output->SetSpacing(delta, delta, 1.0);
  table->Modified();
  output->GetPointData()->SetScalars(table);
  if (front)
  {
    frontTable->Modified();
    output->GetPointData()->AddArray(frontTable);
  }

  vtkFieldData* fd = output->GetFieldData();
  vtkNew<vtkDoubleArray> fdD;
  fdD->SetName("SampleDistance");
  fdD->InsertNextValue(d);
  fd->AddArray(fdD);
  vtkNew<vtkDoubleArray> fdR;
  fdR->SetName("ScalarRange");
  fdR->InsertNextValue(range[0]);
  fdR->InsertNextValue(range[1]);
  fd->AddArray(fdR);
  vtkNew<vtkDoubleArray> fdU;
  fdU->SetName("ScalarOpacityUnitDistance");
  fdU->InsertNextValue(this->VolumeProperty->GetScalarOpacityUnitDistance(0));
  fd->AddArray(fdU);
  vtkNew<vtkStringArray> fdM;
  fdM->SetName("Method");
  fdM->InsertNextValue(this->GetMethodAsString());
  fd->AddArray(fdM);
  return 1;
}

void vtkPreIntegrationTable::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "VolumeProperty: " << this->VolumeProperty << "\n";
  os << indent << "SampleDistance: " << this->SampleDistance << "\n";
  os << indent << "TableSize: " << this->TableSize << "\n";
  os << indent << "ScalarRange: " << this->ScalarRange[0] << ", " << this->ScalarRange[1]
     << "\n";
  os << indent << "UseInputScalarRange: " << this->UseInputScalarRange << "\n";
  os << indent << "Method: " << this->GetMethodAsString() << "\n";
  os << indent << "ComputeFrontWeighted: " << this->ComputeFrontWeighted << "\n";
  os << indent << "TransparencyFloor: " << this->TransparencyFloor << "\n";
}

//------------------------------------------------------------------------------
vtkFloatArray* vtkPreIntegrationTable::TableArray(int slot, int n, const char* name)
{
  vtkSmartPointer<vtkFloatArray>& a = this->Arrays[slot];
  const vtkIdType count = static_cast<vtkIdType>(n) * n;
  if (!a || a->GetReferenceCount() != 1 || a->GetNumberOfComponents() != 4 ||
    a->GetNumberOfTuples() != count)
  {
    a = vtkSmartPointer<vtkFloatArray>::New();
    a->SetNumberOfComponents(4);
    a->SetNumberOfTuples(count);
  }
  a->SetName(name);
  if (a->GetNumberOfTuples() != count || !a->GetPointer(0))
  {
    a = nullptr;
  }
  return a;
}
