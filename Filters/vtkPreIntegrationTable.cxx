#include "vtkPreIntegrationTable.h"

#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkPreIntegrationTable);
vtkCxxSetObjectMacro(vtkPreIntegrationTable, VolumeProperty, vtkVolumeProperty);

// BOOTSTRAP IMPLEMENTATION: parameter handling and a fine-quadrature integrator so that
// dependent work can start. The Exact / IntegralFunctions methods, SMP and progress are
// to be implemented (issue 2).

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
  switch (this->InputScalarType)
  {
    case -1:
    case VTK_CHAR:
    case VTK_SIGNED_CHAR:
    case VTK_UNSIGNED_CHAR:
      return 256;
    default:
      return 1024;
  }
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
  int n = std::max(this->GetEffectiveTableSize(), 1);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  int extent[6] = { 0, n - 1, 0, n - 1, 0, 0 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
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

int vtkPreIntegrationTable::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  output->Initialize();

  if (!this->VolumeProperty)
  {
    vtkErrorMacro("No volume property set.");
    return 0;
  }
  vtkPiecewiseFunction* opacity = this->VolumeProperty->GetScalarOpacity(0);
  if (!opacity || opacity->GetSize() == 0)
  {
    vtkErrorMacro("The scalar opacity transfer function has no points.");
    return 0;
  }
  const int n = this->GetEffectiveTableSize();
  if (n < 2 || n > 8192)
  {
    vtkErrorMacro("TableSize " << n << " is out of range [2, 8192].");
    return 0;
  }
  const double d = this->SampleDistance;
  if (!std::isfinite(d) || d <= 0.0)
  {
    vtkErrorMacro("SampleDistance must be finite and > 0, got " << d << ".");
    return 0;
  }

  double range[2] = { this->ScalarRange[0], this->ScalarRange[1] };
  vtkImageData* input = vtkImageData::GetData(inputVector[0], 0);
  if (input && this->UseInputScalarRange)
  {
    vtkDataArray* scalars = input->GetPointData()->GetScalars();
    if (!scalars)
    {
      vtkErrorMacro("The input has no point scalars.");
      return 0;
    }
    scalars->GetRange(range, 0);
  }
  if (!std::isfinite(range[0]) || !std::isfinite(range[1]) || range[0] >= range[1])
  {
    vtkErrorMacro("Invalid scalar range [" << range[0] << ", " << range[1] << "].");
    return 0;
  }

  const double u = this->VolumeProperty->GetScalarOpacityUnitDistance(0);
  std::vector<double> rgb(3 * static_cast<size_t>(n));
  std::vector<double> alphaU(n);
  if (this->VolumeProperty->GetColorChannels(0) == 3)
  {
    this->VolumeProperty->GetRGBTransferFunction(0)->GetTable(range[0], range[1], n, rgb.data());
  }
  else
  {
    std::vector<double> gray(n);
    this->VolumeProperty->GetGrayTransferFunction(0)->GetTable(range[0], range[1], n, gray.data());
    for (int i = 0; i < n; ++i)
    {
      rgb[3 * i] = rgb[3 * i + 1] = rgb[3 * i + 2] = gray[i];
    }
  }
  opacity->GetTable(range[0], range[1], n, alphaU.data());
  std::vector<double> tau(n);
  for (int i = 0; i < n; ++i)
  {
    const double a = std::min(std::max(alphaU[i], 0.0), 1.0 - 1e-7);
    tau[i] = -std::log(1.0 - a) / u;
  }

  output->SetExtent(0, n - 1, 0, n - 1, 0, 0);
  const double delta = (range[1] - range[0]) / (n - 1);
  output->SetOrigin(range[0], range[0], 0.0);
  output->SetSpacing(delta, delta, 1.0);
  vtkNew<vtkFloatArray> table;
  table->SetName("PreIntegration");
  table->SetNumberOfComponents(4);
  table->SetNumberOfTuples(static_cast<vtkIdType>(n) * n);
  float* out = table->GetPointer(0);

  // Rectangle-rule compositing of linearly interpolated samples (bootstrap only).
  auto sample = [&](double x, double* c) {
    const int i0 = std::min(static_cast<int>(x), n - 2);
    const double t = x - i0;
    for (int k = 0; k < 3; ++k)
    {
      c[k] = (1 - t) * rgb[3 * i0 + k] + t * rgb[3 * (i0 + 1) + k];
    }
    c[3] = (1 - t) * tau[i0] + t * tau[i0 + 1];
  };
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const int m = 8 * std::max(1, std::abs(j - i));
      const double h = d / m;
      double acc[3] = { 0, 0, 0 };
      double trans = 1.0;
      for (int k = 0; k < m; ++k)
      {
        double c[4];
        sample(i + (j - i) * (k + 0.5) / m, c);
        const double a = 1.0 - std::exp(-c[3] * h);
        for (int q = 0; q < 3; ++q)
        {
          acc[q] += trans * a * c[q];
        }
        trans *= 1.0 - a;
      }
      float* e = out + 4 * (static_cast<size_t>(j) * n + i);
      e[0] = static_cast<float>(acc[0]);
      e[1] = static_cast<float>(acc[1]);
      e[2] = static_cast<float>(acc[2]);
      e[3] = static_cast<float>(1.0 - trans);
    }
  }
  output->GetPointData()->SetScalars(table);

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
  fdU->InsertNextValue(u);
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
}
