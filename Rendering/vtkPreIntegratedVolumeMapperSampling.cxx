// vtkPreIntegratedVolumeMapper's sampling (members of its vtkInternals): the frame's
// distance between samples along a ray (automatic: one or two samples per voxel, by
// vtkPreIntegrationSampling's measure), the level of detail of interactive renders and
// the automatic samples per slab. CPU only; knows nothing of the passes.
#include "vtkPreIntegratedVolumeMapperInternals.h"

#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkPreIntegrationBlendModes.h"
#include "vtkPreIntegrationSlicer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>

namespace
{
constexpr int MaximumLODLevel = 3;    // interactive spacing up to 2^3 times the full one
constexpr long MaximumSlices = 16384; // beyond this the spacing is raised (with a warning)
constexpr int MaximumAutomaticSamplesPerSlab = 8; // automatic SamplesPerSlab: 8, 4, 2 or 1
constexpr double MinimumAutomaticSlices = 64.0;   // ... the largest leaving this many slices
}

//------------------------------------------------------------------------------
void vtkPreIntegratedVolumeMapper::vtkInternals::SetupSpacing(vtkPreIntegratedVolumeMapper* self,
  vtkVolume* vol, const vtkPreIntegrationInputInfo& info, vtkMatrix4x4* indexToWorld,
  vtkPreIntegrationFrame& frame)
{
  // The distance between samples along a ray: automatic = the smallest voxel edge in
  // world units over AutomaticSamplesPerVoxel (two, or one on data smooth enough for the
  // transfer functions); interactive renders may use 2, 4 or 8 times it
  // (AutoAdjust/InteractiveAdjustSampleDistances).
  const int* extent = info.Extent;
  vtkImageData* image = vtkImageData::SafeDownCast(self->GetInput());
  double d = self->GetRequestedSampleDistance(image); // SampleDistance, or locked to spacing
  if (!(d > 0.0))
  {
    d = VTK_DOUBLE_MAX;
    for (int k = 0; k < 3; ++k)
    {
      if (extent[2 * k + 1] > extent[2 * k])
      {
        const double col[3] = { indexToWorld->GetElement(0, k), indexToWorld->GetElement(1, k),
          indexToWorld->GetElement(2, k) };
        const double len = vtkMath::Norm(col);
        d = len > 0.0 ? std::min(d, len) : d;
      }
    }
    const double perVoxel = this->AutomaticSamplesPerVoxel(self, info);
    d = (d == VTK_DOUBLE_MAX ? 1.0 : d) / perVoxel;
  }
  const int level = this->LevelOfDetail(self, vol);
  d *= (1 << level);
  frame.Level = level;
  int k = self->ClassificationMode != PreIntegrated ? 1
    : self->SamplesPerSlab > 0                      ? self->SamplesPerSlab
                                                    : AutomaticSamplesPerSlab(self, frame, d);
  // In bricks, an automatic k keeps the slabs within the ghost texels' reach, so that the
  // bricks draw the slabs of one texture (vtkPreIntegrationVolumeBricks::Continuous).
  while (self->SamplesPerSlab == 0 && k > 1 && this->IsBricked())
  {
    frame.Distance = k * d;
    if (this->Bricks.Continuous(frame))
    {
      break;
    }
    k /= 2;
  }
  this->SetSpacing(self, d, k, frame);
}

//------------------------------------------------------------------------------
void vtkPreIntegratedVolumeMapper::vtkInternals::SetSpacing(
  vtkPreIntegratedVolumeMapper* self, double d, int k, vtkPreIntegrationFrame& frame)
{
  double zMin, zMax;
  vtkPreIntegrationSlicer::ZRange(frame.Corners, zMin, zMax);
  if ((zMax - zMin) / (k * d) > MaximumSlices)
  {
    d = (zMax - zMin) / (k * MaximumSlices);
    this->WarnOnce(self, "The sample distance gives too many slices; it is raised.");
  }
  frame.SampleDistance = d;
  frame.SamplesPerSlab = k;
  frame.Distance = k * d;
}

//------------------------------------------------------------------------------
int vtkPreIntegratedVolumeMapper::vtkInternals::LevelOfDetail(
  vtkPreIntegratedVolumeMapper* self, vtkVolume* vol)
{
  // An interactive render (AutoAdjust/InteractiveAdjustSampleDistances) coarsens the
  // spacing by 2^level until the last full-quality frame's time fits the allotted time.
  int level = 0;
  if (self->AdjustsSampleDistances() &&
    self->IsInteractiveRender(vol->GetAllocatedRenderTime()) && this->FullQualitySeconds > 0.0)
  {
    while (level < MaximumLODLevel &&
      this->FullQualitySeconds / (1 << level) > vol->GetAllocatedRenderTime())
    {
      ++level;
    }
  }
  return level;
}

//------------------------------------------------------------------------------
int vtkPreIntegratedVolumeMapper::vtkInternals::AutomaticSamplesPerVoxel(
  vtkPreIntegratedVolumeMapper* self, const vtkPreIntegrationInputInfo& info)
{
  // One sample per voxel only for what the measure covers: one scalar component,
  // pre-integrated, composited, unlit, without a mask or label map (the lit colour, a
  // label's boundary or another blend changes along the ray in ways the scalar's
  // curvature does not tell); everything else keeps two.
  vtkVolumeProperty* prop = info.Property;
  if (self->ClassificationMode != PreIntegrated || info.IsMultiChannel() ||
    info.Dependent > 0 || info.BlendMode != vtkPreIntegrationBlendModes::Composite ||
    info.Mask || info.SmoothLabels || this->IsBricked() || prop->GetShade(0) ||
    vtkPreIntegrationShading::HasEffectiveGradientOpacity(prop) ||
    prop->GetInterpolationType() != VTK_LINEAR_INTERPOLATION || prop->GetColorChannels(0) != 3)
  {
    return 2; // (a grey colour function too: GetRGBTransferFunction would make one)
  }
  return this->Sampling.SamplesPerVoxel(prop->GetScalarOpacity(0),
    prop->GetRGBTransferFunction(0), this->GetScalarRange(), this->EmptySpace.GetBricks());
}

//------------------------------------------------------------------------------
int vtkPreIntegratedVolumeMapper::vtkInternals::AutomaticSamplesPerSlab(
  vtkPreIntegratedVolumeMapper* self, const vtkPreIntegrationFrame& frame, double d)
{
  // The same samples drawn k per slab give the same picture in less time (fewer slices
  // to rasterise and blend), until too few slices are left for the empty-space bounds
  // and early termination to act (run.py --only slabs: k = 8 fastest on the 256-voxel
  // scenes, 4 on the 128^3 one, where 8 leaves under 64). The depth is the whole
  // extent's along the view, so that every piece of a distributed volume picks the same
  // k (and so the same slice lattice).
  int whole[6];
  vtkInformation* info = self->GetInputInformation();
  if (info && info->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    info->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
  }
  else
  {
    vtkImageData::SafeDownCast(self->GetInput())->GetExtent(whole);
  }
  double zMin = VTK_DOUBLE_MAX, zMax = -VTK_DOUBLE_MAX;
  for (int c = 0; c < 8; ++c)
  {
    const double p[4] = { static_cast<double>(whole[(c & 1) ? 1 : 0]),
      static_cast<double>(whole[(c & 2) ? 3 : 2]), static_cast<double>(whole[(c & 4) ? 5 : 4]),
      1.0 };
    double e[4];
    frame.IndexToEye->MultiplyPoint(p, e);
    zMin = std::min(zMin, e[2]);
    zMax = std::max(zMax, e[2]);
  }
  return SamplesPerSlabFor((zMax - zMin) / d);
}

//------------------------------------------------------------------------------
int vtkPreIntegratedVolumeMapper::vtkInternals::SamplesPerSlabFor(double samples)
{
  for (int k = MaximumAutomaticSamplesPerSlab; k > 1; k /= 2)
  {
    if (samples / k >= MinimumAutomaticSlices)
    {
      return k;
    }
  }
  return 1;
}
