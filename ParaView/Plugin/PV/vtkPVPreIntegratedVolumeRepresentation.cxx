// vtkPVPreIntegratedVolumeRepresentation: the mapper swap, the settings forwarded to it,
// the global scalar range (an all-reduce over the ranks) and the table log.
#include "vtkPVPreIntegratedVolumeRepresentation.h"

#include "vtkCallbackCommand.h"
#include "vtkColorTransferFunction.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPreIntegratedVolumeMapper.h"
#include "vtkPreIntegrationComponentRanges.h"
#include "vtkPreIntegrationTable.h"
#include "vtkSmartPointer.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <limits>
#include <string>

vtkStandardNewMacro(vtkPVPreIntegratedVolumeRepresentation);

//------------------------------------------------------------------------------
vtkPVPreIntegratedVolumeRepresentation::vtkPVPreIntegratedVolumeRepresentation()
{
  vtkNew<vtkPreIntegratedVolumeMapper> mapper;
  // The same planes in every rank (and as in a serial render); see the class comment.
  mapper->WorldSliceLatticeOn();
  this->VolumeMapper = mapper;
  if (std::getenv("PREINTEGRATION_PV_TABLE_LOG"))
  {
    vtkNew<vtkCallbackCommand> log;
    log->SetClientData(this);
    log->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
      static_cast<vtkPVPreIntegratedVolumeRepresentation*>(self)->LogTable();
    });
    mapper->GetPreIntegrationTable()->AddObserver(vtkCommand::EndEvent, log);
  }
}

//------------------------------------------------------------------------------
vtkPVPreIntegratedVolumeRepresentation::~vtkPVPreIntegratedVolumeRepresentation() = default;

//------------------------------------------------------------------------------
vtkPreIntegratedVolumeMapper* vtkPVPreIntegratedVolumeRepresentation::GetPreIntegratedMapper()
{
  return vtkPreIntegratedVolumeMapper::SafeDownCast(this->VolumeMapper);
}

//------------------------------------------------------------------------------
void vtkPVPreIntegratedVolumeRepresentation::SetPreIntegrationClassificationMode(int mode)
{
  this->GetPreIntegratedMapper()->SetClassificationMode(mode);
  this->Modified();
}

void vtkPVPreIntegratedVolumeRepresentation::SetPreIntegrationSampleDistance(double distance)
{
  this->GetPreIntegratedMapper()->SetSampleDistance(distance);
  this->Modified();
}

void vtkPVPreIntegratedVolumeRepresentation::SetPreIntegrationSamplesPerSlab(int samples)
{
  this->GetPreIntegratedMapper()->SetSamplesPerSlab(samples);
  this->Modified();
}

void vtkPVPreIntegratedVolumeRepresentation::SetPreIntegrationSkipEmptySpace(int skip)
{
  this->GetPreIntegratedMapper()->SetSkipEmptySpace(skip);
  this->Modified();
}

void vtkPVPreIntegratedVolumeRepresentation::SetPreIntegrationInteractiveLOD(int lod)
{
  this->GetPreIntegratedMapper()->SetAutoAdjustSampleDistances(lod);
  this->Modified();
}

void vtkPVPreIntegratedVolumeRepresentation::SetPreIntegrationMaximumGraphicsMemory(double mib)
{
  this->GetPreIntegratedMapper()->SetMaximumGraphicsMemory(
    static_cast<vtkIdType>(std::max(mib, 0.0) * 1024.0 * 1024.0));
  this->Modified();
}

void vtkPVPreIntegratedVolumeRepresentation::SetPreIntegrationMaxMemory(double mib)
{
  this->GetPreIntegratedMapper()->SetMaxMemoryInBytes(
    static_cast<vtkIdType>(std::max(mib, 0.0) * 1024.0 * 1024.0));
  this->Modified();
}

int vtkPVPreIntegratedVolumeRepresentation::GetPreIntegrationNumberOfVolumeBricks()
{
  return this->GetPreIntegratedMapper()->GetNumberOfVolumeBricks();
}

int vtkPVPreIntegratedVolumeRepresentation::GetPreIntegrationLastNumberOfBrickUploads()
{
  return this->GetPreIntegratedMapper()->GetLastNumberOfBrickUploads();
}

int vtkPVPreIntegratedVolumeRepresentation::GetPreIntegrationLastNumberOfSlices()
{
  return this->GetPreIntegratedMapper()->GetLastNumberOfSlices();
}

double vtkPVPreIntegratedVolumeRepresentation::GetPreIntegrationEffectiveSampleDistance()
{
  return this->GetPreIntegratedMapper()->GetEffectiveSampleDistance();
}

//------------------------------------------------------------------------------
int vtkPVPreIntegratedVolumeRepresentation::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (!this->Superclass::RequestData(request, inputVector, outputVector))
  {
    return 0;
  }
  // This piece's ranges of the coloured array (each component's and the magnitude's:
  // which one the mapper draws depends on the colour map's vector mode, read at render
  // time), then the whole dataset's: every rank runs RequestData for the same update, so
  // the reduction is collective (a fixed count: a rank without data does not know the
  // array). A rank without data contributes nothing.
  constexpr int count = MaximumComponents + 1;
  double lows[count + 1], highs[count];
  std::fill(lows, lows + count, std::numeric_limits<double>::max());
  std::fill(highs, highs + count, std::numeric_limits<double>::lowest());
  lows[count] = 0.0; // (minus) the number of components
  vtkImageData* image = vtkImageData::GetData(inputVector[0], 0);
  vtkDataArray* scalars = image ? this->GetInputArrayToProcess(0, inputVector) : nullptr;
  if (image)
  {
    image->GetExtent(this->LocalExtent);
  }
  if (scalars && scalars->GetNumberOfTuples() > 0)
  {
    const int n = std::min(scalars->GetNumberOfComponents(), MaximumComponents);
    double r[2];
    for (int c = 0; c < n; ++c)
    {
      scalars->GetFiniteRange(r, c);
      lows[c] = r[0];
      highs[c] = r[1];
    }
    scalars->GetFiniteRange(r, -1); // the magnitude
    lows[MaximumComponents] = r[0];
    highs[MaximumComponents] = r[1];
    lows[count] = -n;
  }
  double lo[count + 1], hi[count];
  std::copy(lows, lows + count + 1, lo);
  std::copy(highs, highs + count, hi);
  if (vtkMultiProcessController* c = vtkMultiProcessController::GetGlobalController())
  {
    if (c->GetNumberOfProcesses() > 1)
    {
      c->AllReduce(lows, lo, count + 1, vtkCommunicator::MIN_OP);
      c->AllReduce(highs, hi, count, vtkCommunicator::MAX_OP);
    }
  }
  for (int k = 0; k < count; ++k)
  {
    this->GlobalRanges[k][0] = lo[k];
    this->GlobalRanges[k][1] = hi[k];
  }
  this->NumberOfComponents = static_cast<int>(-lo[count]);
  return 1;
}

//------------------------------------------------------------------------------
void vtkPVPreIntegratedVolumeRepresentation::UpdateMapperParameters()
{
  this->Superclass::UpdateMapperParameters();
  vtkPreIntegratedVolumeMapper* mapper = this->GetPreIntegratedMapper();
  // The vector mode as ParaView gives vtkSmartVolumeMapper (vtkImageVolumeRepresentation::
  // UpdateMapperParameters): the colour map's with independent components, else
  // component 0 (dependent components).
  int range = 0; // which of GlobalRanges the table spans
  if (this->Property &&
    this->Property->GetTransferFunctionMode() == vtkVolumeProperty::TF_1D)
  {
    const bool independent = this->Property->GetIndependentComponents() != 0;
    vtkColorTransferFunction* ctf = this->Property->GetRGBTransferFunction(0);
    const bool magnitude = independent && ctf->GetVectorMode() == vtkScalarsToColors::MAGNITUDE;
    const int component =
      independent ? std::min(std::max(ctf->GetVectorComponent(), 0), MaximumComponents - 1) : 0;
    mapper->SetVectorMode(magnitude ? vtkPreIntegratedVolumeMapper::MAGNITUDE
                                    : vtkPreIntegratedVolumeMapper::COMPONENT);
    mapper->SetVectorComponent(component);
    if (this->NumberOfComponents > 1)
    {
      // (dependent: the range of the opacity's component, the last)
      range = magnitude ? MaximumComponents
        : independent   ? component
                        : this->NumberOfComponents - 1;
    }
  }
  // Several channels (dependent LA and RGBA; mixed independent components, which
  // ParaView 5.11 never asks for) take each component's range from these: the whole
  // dataset's, as the one-scalar table below, so that every rank draws with the same
  // normalisation and tables (a serial render: the data's own ranges, the same).
  vtkPreIntegrationComponentRanges* ranges = mapper->GetComponentRanges();
  for (int k = 0; k < MaximumComponents; ++k)
  {
    const double* r = this->GlobalRanges[k];
    const bool known = k < this->NumberOfComponents && r[1] >= r[0];
    ranges->SetRange(k, known ? r[0] : 1.0, known ? r[1] : 0.0);
  }
  std::copy(this->GlobalRanges[range], this->GlobalRanges[range] + 2, this->GlobalScalarRange);
  vtkPreIntegrationTable* table = mapper->GetPreIntegrationTable();
  const double lo = this->GlobalScalarRange[0], hi = this->GlobalScalarRange[1];
  if (hi >= lo)
  {
    // A constant dataset gets the table's own margin around its value, as in the mapper.
    const double w = hi > lo ? 0.0 : std::max(0.5, 1e-3 * std::abs(lo));
    table->UseInputScalarRangeOff();
    table->SetScalarRange(lo - w, hi + w);
  }
  else
  {
    table->UseInputScalarRangeOn(); // no data anywhere: nothing is drawn
  }
}

//------------------------------------------------------------------------------
void vtkPVPreIntegratedVolumeRepresentation::LogTable()
{
  const char* dir = std::getenv("PREINTEGRATION_PV_TABLE_LOG");
  vtkPreIntegrationTable* table = this->GetPreIntegratedMapper()->GetPreIntegrationTable();
  vtkImageData* out = table->GetOutput();
  vtkFloatArray* values =
    vtkFloatArray::SafeDownCast(out ? out->GetPointData()->GetScalars() : nullptr);
  if (!dir || !values)
  {
    return;
  }
  // FNV-1a over the bytes of the values: equal tables, equal hashes.
  std::uint64_t hash = 1469598103934665603ull;
  const auto* bytes = reinterpret_cast<const unsigned char*>(values->GetPointer(0));
  const vtkIdType n = values->GetNumberOfValues() * static_cast<vtkIdType>(sizeof(float));
  for (vtkIdType i = 0; i < n; ++i)
  {
    hash = (hash ^ bytes[i]) * 1099511628211ull;
  }
  vtkMultiProcessController* c = vtkMultiProcessController::GetGlobalController();
  const int rank = c ? c->GetLocalProcessId() : 0;
  std::ofstream log(std::string(dir) + "/table-rank" + std::to_string(rank) + ".txt", std::ios::app);
  double range[2];
  table->GetScalarRange(range);
  log << std::setprecision(17) << "range " << range[0] << " " << range[1] << " size "
      << out->GetDimensions()[0] << " distance " << table->GetSampleDistance() << " hash "
      << std::hex << hash << std::dec << " extent";
  for (int k = 0; k < 6; ++k)
  {
    log << " " << this->LocalExtent[k];
  }
  log << "\n";
}

//------------------------------------------------------------------------------
void vtkPVPreIntegratedVolumeRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfComponents: " << this->NumberOfComponents << "\n";
  os << indent << "GlobalScalarRange: " << this->GlobalScalarRange[0] << ", "
     << this->GlobalScalarRange[1] << "\n";
}
