// vtkPreIntegrationComponentRanges: per-component scalar ranges that replace the data's
// for the mapper's multi-channel paths (a renderer's global ranges over pieces).
#include "vtkPreIntegrationComponentRanges.h"

#include "vtkDataArray.h"
#include "vtkObjectFactory.h"

#include <cmath>

vtkStandardNewMacro(vtkPreIntegrationComponentRanges);

//------------------------------------------------------------------------------
void vtkPreIntegrationComponentRanges::SetRange(int k, double lo, double hi)
{
  if (k < 0 || k >= MaximumComponents)
  {
    vtkErrorMacro("SetRange: component " << k << " is not in [0, 3].");
    return;
  }
  if (!(std::isfinite(lo) && std::isfinite(hi) && lo <= hi))
  {
    lo = 1.0;
    hi = 0.0;
  }
  if (this->Ranges[k][0] != lo || this->Ranges[k][1] != hi)
  {
    this->Ranges[k][0] = lo;
    this->Ranges[k][1] = hi;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
bool vtkPreIntegrationComponentRanges::HasRange(int k) const
{
  return k >= 0 && k < MaximumComponents && this->Ranges[k][0] <= this->Ranges[k][1];
}

//------------------------------------------------------------------------------
void vtkPreIntegrationComponentRanges::GetRange(int k, double range[2]) const
{
  const bool set = this->HasRange(k);
  range[0] = set ? this->Ranges[k][0] : 1.0;
  range[1] = set ? this->Ranges[k][1] : 0.0;
}

//------------------------------------------------------------------------------
void vtkPreIntegrationComponentRanges::RemoveAllRanges()
{
  for (int k = 0; k < MaximumComponents; ++k)
  {
    this->SetRange(k, 1.0, 0.0);
  }
}

//------------------------------------------------------------------------------
void vtkPreIntegrationComponentRanges::GetEffectiveRange(
  vtkDataArray* scalars, int component, double range[2]) const
{
  if (this->HasRange(component))
  {
    this->GetRange(component, range);
    return;
  }
  scalars->GetFiniteRange(range, component);
}

//------------------------------------------------------------------------------
void vtkPreIntegrationComponentRanges::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  for (int k = 0; k < MaximumComponents; ++k)
  {
    os << indent << "Range " << k << ": ";
    if (this->HasRange(k))
    {
      os << this->Ranges[k][0] << ", " << this->Ranges[k][1] << "\n";
    }
    else
    {
      os << "(the data's)\n";
    }
  }
}
