// vtkPVPreIntegrationTable: piece requests, the global range, the one table of piece 0.
#include "vtkPVPreIntegrationTable.h"

#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkExtentTranslator.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkVolumeProperty.h"

#include <limits>

vtkStandardNewMacro(vtkPVPreIntegrationTable);

//------------------------------------------------------------------------------
vtkPVPreIntegrationTable::vtkPVPreIntegrationTable()
{
  this->SetVolumeProperty(this->Property);
  this->Property->SetInterpolationTypeToLinear();
  this->Worker->SetInputData(this->RangeImage);
}

vtkPVPreIntegrationTable::~vtkPVPreIntegrationTable() = default;

//------------------------------------------------------------------------------
void vtkPVPreIntegrationTable::SetColorTransferFunction(vtkColorTransferFunction* ctf)
{
  this->Property->SetColor(ctf);
  this->Modified();
}

void vtkPVPreIntegrationTable::SetScalarOpacityFunction(vtkPiecewiseFunction* pwf)
{
  this->Property->SetScalarOpacity(pwf);
  this->Modified();
}

void vtkPVPreIntegrationTable::SetScalarOpacityUnitDistance(double distance)
{
  this->Property->SetScalarOpacityUnitDistance(distance);
  this->Modified();
}

//------------------------------------------------------------------------------
int vtkPVPreIntegrationTable::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // This rank's piece of the input, not the whole extent: the range is reduced later.
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  if (!inInfo)
  {
    return 1;
  }
  using SDDP = vtkStreamingDemandDrivenPipeline;
  const int piece = outInfo->Has(SDDP::UPDATE_PIECE_NUMBER()) ? outInfo->Get(SDDP::UPDATE_PIECE_NUMBER()) : 0;
  const int pieces = outInfo->Has(SDDP::UPDATE_NUMBER_OF_PIECES()) ? outInfo->Get(SDDP::UPDATE_NUMBER_OF_PIECES()) : 1;
  int whole[6], extent[6];
  inInfo->Get(SDDP::WHOLE_EXTENT(), whole);
  vtkNew<vtkExtentTranslator> translator;
  translator->PieceToExtentThreadSafe(
    piece, pieces, 0, whole, extent, vtkExtentTranslator::BLOCK_MODE, 0);
  inInfo->Set(SDDP::UPDATE_PIECE_NUMBER(), piece);
  inInfo->Set(SDDP::UPDATE_NUMBER_OF_PIECES(), pieces);
  inInfo->Set(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
  inInfo->Set(SDDP::UPDATE_EXTENT(), extent, 6);
  return 1;
}

//------------------------------------------------------------------------------
int vtkPVPreIntegrationTable::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkImageData* output = vtkImageData::GetData(outInfo);
  vtkImageData* input = vtkImageData::GetData(inputVector[0], 0);
  using SDDP = vtkStreamingDemandDrivenPipeline;
  const int piece = outInfo->Has(SDDP::UPDATE_PIECE_NUMBER()) ? outInfo->Get(SDDP::UPDATE_PIECE_NUMBER()) : 0;

  // The piece's range of the active point scalars (component 0), then the dataset's.
  double local[2] = { std::numeric_limits<double>::max(), std::numeric_limits<double>::lowest() };
  vtkDataArray* scalars = input ? input->GetPointData()->GetScalars() : nullptr;
  if (scalars && scalars->GetNumberOfTuples() > 0)
  {
    scalars->GetFiniteRange(local, 0);
  }
  // The scalar type decides nothing but must be the same everywhere: the largest id seen.
  double type = scalars ? scalars->GetDataType() : -1.0;
  double global[2] = { local[0], local[1] }, globalType = type;
  vtkMultiProcessController* c = vtkMultiProcessController::GetGlobalController();
  if (c && c->GetNumberOfProcesses() > 1)
  {
    // Collective: every rank executes this filter for the same update.
    c->AllReduce(&local[0], &global[0], 1, vtkCommunicator::MIN_OP);
    c->AllReduce(&local[1], &global[1], 1, vtkCommunicator::MAX_OP);
    c->AllReduce(&type, &globalType, 1, vtkCommunicator::MAX_OP);
  }
  if (piece != 0)
  {
    output->Initialize(); // the table is produced once, by piece 0
    return 1;
  }
  if (this->UseInputScalarRange && input && globalType < 0)
  {
    vtkErrorMacro("The input has no point scalars.");
    output->Initialize();
    return 1;
  }

  // The worker sees the whole dataset's range through a two-point image of its type, so
  // it sizes and ranges the table as vtkPreIntegrationTable on the whole input would.
  if (globalType >= 0 && global[1] >= global[0])
  {
    vtkSmartPointer<vtkDataArray> values;
    values.TakeReference(vtkDataArray::CreateDataArray(static_cast<int>(globalType)));
    values->SetNumberOfTuples(2);
    values->SetTuple1(0, global[0]);
    values->SetTuple1(1, global[1]);
    this->RangeImage->SetDimensions(2, 1, 1);
    this->RangeImage->GetPointData()->SetScalars(values);
    this->RangeImage->Modified();
  }
  this->Worker->SetVolumeProperty(this->VolumeProperty);
  this->Worker->SetSampleDistance(this->SampleDistance);
  this->Worker->SetTableSize(this->TableSize);
  this->Worker->SetScalarRange(this->ScalarRange);
  this->Worker->SetUseInputScalarRange(this->UseInputScalarRange);
  this->Worker->SetMethod(this->Method);
  this->Worker->SetComputeFrontWeighted(this->ComputeFrontWeighted);
  this->Worker->Update();
  output->ShallowCopy(this->Worker->GetOutput());
  return 1;
}

//------------------------------------------------------------------------------
void vtkPVPreIntegrationTable::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
