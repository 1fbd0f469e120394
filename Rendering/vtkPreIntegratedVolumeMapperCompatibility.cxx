// vtkPreIntegratedVolumeMapper's compatibility with vtkGPUVolumeRayCastMapper and
// vtkSmartVolumeMapper: the methods scripts call on those (IsRenderSupported, render
// modes, jittering, image sample distances, masks, ...), the one-time warnings for the
// settings that would change VTK's picture but do not apply here, the warning for a
// volume's shader replacements, and their part of PrintSelf. docs/mapper.md,
// "Compatibility with VTK's mappers", says what each does. Knows nothing of the passes,
// the textures or the transfer-function math.
#include "vtkPreIntegratedVolumeMapperInternals.h"
#include "vtkPreIntegrationShading.h"

#include "vtkContourValues.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkProp.h"
#include "vtkRenderer.h"
#include "vtkShaderProperty.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <string>

namespace
{
// The shader property a prop holds, without vtkProp::GetShaderProperty's side effect of
// creating one: vtkProp::ShaderProperty is protected, named here through a derived class
// (a pointer to member; no object of this class exists).
struct PropShaderPropertyAccess : public vtkProp
{
  static vtkShaderProperty* Peek(vtkProp* prop)
  {
    vtkShaderProperty* vtkProp::*member = &PropShaderPropertyAccess::ShaderProperty;
    return prop->*member;
  }
};

bool HasShaderReplacements(vtkVolume* vol)
{
  vtkShaderProperty* sp = PropShaderPropertyAccess::Peek(vol);
  return sp &&
    (sp->GetNumberOfShaderReplacements() > 0 || sp->HasVertexShaderCode() ||
      sp->HasFragmentShaderCode() || sp->HasGeometryShaderCode());
}

const char* RenderModeName(int mode)
{
  switch (mode)
  {
    case vtkPreIntegratedVolumeMapper::DefaultRenderMode:
      return "Default";
    case vtkPreIntegratedVolumeMapper::RayCastRenderMode:
      return "RayCast";
    case vtkPreIntegratedVolumeMapper::GPURenderMode:
      return "GPU";
    case vtkPreIntegratedVolumeMapper::OSPRayRenderMode:
      return "OSPRay";
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 4, 0)
    case vtkPreIntegratedVolumeMapper::AnariRenderMode:
      return "Anari";
#endif
    case vtkPreIntegratedVolumeMapper::UndefinedRenderMode:
      return "Undefined";
    default:
      return "Invalid";
  }
}
}

//------------------------------------------------------------------------------
int vtkPreIntegratedVolumeMapper::IsRenderSupported(
  vtkRenderWindow* window, vtkVolumeProperty* property)
{
  vtkOpenGLRenderWindow* win = vtkOpenGLRenderWindow::SafeDownCast(window);
  if (!win)
  {
    return 0;
  }
  if (win->GetContextCreationTime() > 0)
  {
    win->MakeCurrent();
    int major = 0, minor = 0;
    win->GetOpenGLVersion(major, minor);
    if (major * 10 + minor < 32)
    {
      return 0;
    }
  }
  else if (!win->SupportsOpenGL()) // a separate test context: 3.2 or later
  {
    return 0;
  }
  if (this->GetNumberOfInputConnections(0) < 1)
  {
    return 1; // nothing more to check yet
  }
  this->GetInputAlgorithm()->Update();
  vtkImageData* image = vtkImageData::SafeDownCast(this->GetInput());
  if (!image)
  {
    return 0;
  }
  int cellFlag = 0;
  vtkDataArray* scalars = vtkAbstractMapper::GetScalars(
    image, this->ScalarMode, this->ArrayAccessMode, this->ArrayId, this->ArrayName, cellFlag);
  return vtkPreIntegrationComponents::IsSupported(
           this->VectorMode, this->VectorComponent, scalars, property)
    ? 1
    : 0;
}

//------------------------------------------------------------------------------
void vtkPreIntegratedVolumeMapper::SetRequestedRenderMode(int mode)
{
  // The requestable modes are those below UndefinedRenderMode (Anari too from VTK 9.4).
  if (mode < DefaultRenderMode || mode >= UndefinedRenderMode)
  {
    vtkErrorMacro("Invalid render mode "
      << mode << ": expected Default (0), RayCast (1), GPU (2), OSPRay (3)"
      << (UndefinedRenderMode > 4 ? " or Anari (4)." : "."));
    return;
  }
  if (this->RequestedRenderMode != mode)
  {
    this->RequestedRenderMode = mode;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkPreIntegratedVolumeMapper::SetPartitions(
  unsigned short x, unsigned short y, unsigned short z)
{
  if (this->Partitions[0] != x || this->Partitions[1] != y || this->Partitions[2] != z)
  {
    this->Partitions[0] = x;
    this->Partitions[1] = y;
    this->Partitions[2] = z;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkPreIntegratedVolumeMapper::GetReductionRatio(double ratio[3])
{
  ratio[0] = ratio[1] = ratio[2] = 1.0;
}

//------------------------------------------------------------------------------
void vtkPreIntegratedVolumeMapper::SetVectorMode(int mode)
{
  if (mode < DISABLED || mode > COMPONENT)
  {
    vtkErrorMacro("Invalid vector mode " << mode << ": expected DISABLED (-1), MAGNITUDE (0) "
                                          "or COMPONENT (1).");
    return;
  }
  if (this->VectorMode != mode)
  {
    this->VectorMode = mode;
    this->Modified();
  }
}

#if VTK_VERSION_NUMBER < VTK_VERSION_CHECK(9, 6, 0)
//------------------------------------------------------------------------------
void vtkPreIntegratedVolumeMapper::SetDepthPassContourValues(vtkContourValues* values)
{
  // As vtkGPUVolumeRayCastMapper's (VTK 9.6 on, vtkCxxSetObjectMacro): the object is kept.
  vtkSetObjectBodyMacro(DepthPassContourValues, vtkContourValues, values);
}
#endif

//------------------------------------------------------------------------------
void vtkPreIntegratedVolumeMapper::GetDepthImage(vtkImageData* image)
{
  vtkErrorMacro("GetDepthImage: RenderToImage is not supported; the image is left empty.");
  if (image)
  {
    image->Initialize();
  }
}

//------------------------------------------------------------------------------
void vtkPreIntegratedVolumeMapper::GetColorImage(vtkImageData* image)
{
  vtkErrorMacro("GetColorImage: RenderToImage is not supported; the image is left empty.");
  if (image)
  {
    image->Initialize();
  }
}


//------------------------------------------------------------------------------
bool vtkPreIntegratedVolumeMapper::AdjustsSampleDistances() const
{
  return this->AutoAdjustSampleDistances || this->InteractiveAdjustSampleDistances;
}

//------------------------------------------------------------------------------
bool vtkPreIntegratedVolumeMapper::IsInteractiveRender(double allocatedRenderTime) const
{
  return allocatedRenderTime < 1.0 / this->InteractiveUpdateRate;
}

//------------------------------------------------------------------------------
double vtkPreIntegratedVolumeMapper::GetRequestedSampleDistance(vtkImageData* image)
{
  if (this->LockSampleDistanceToInputSpacing && image)
  {
    double spacing[3];
    int extent[6];
    image->GetSpacing(spacing);
    image->GetExtent(extent);
    return this->SpacingAdjustedSampleDistance(spacing, extent);
  }
  return this->SampleDistance;
}

//------------------------------------------------------------------------------
void vtkPreIntegratedVolumeMapper::WarnAboutCompatibility(
  vtkRenderer* vtkNotUsed(ren), vtkVolume* vol)
{
  vtkInternals& in = *this->Internals;
  if (vol && HasShaderReplacements(vol))
  {
    in.WarnOnce(this, "The volume's vtkShaderProperty has shader replacements or shader code; "
                      "they are not applied (this mapper has its own shaders).");
  }
  if (this->RequestedRenderMode != DefaultRenderMode &&
    this->RequestedRenderMode != GPURenderMode)
  {
    in.WarnOnce(this, std::string("RequestedRenderMode ") +
        RenderModeName(this->RequestedRenderMode) +
        " is not available: this mapper renders with OpenGL (GPURenderMode).");
  }
  if (this->UseJittering)
  {
    in.WarnOnce(this, "UseJittering is not applicable: slices are not jittered (each slab is "
                      "integrated to its end); the picture has no jitter noise.");
  }
  if (this->ImageSampleDistance != 1.0f)
  {
    in.WarnOnce(this, "ImageSampleDistance is not applied: every pixel is drawn (VTK's ray "
                      "caster would trace fewer rays and upsample).");
  }
  if (this->UseDepthPass)
  {
    in.WarnOnce(this, "UseDepthPass is not applicable: no isosurface depth pass is made.");
  }
  if (this->RenderToImage)
  {
    in.WarnOnce(this, "RenderToImage is not supported: the volume is drawn into the window.");
  }
  if (this->ColorRangeType == NATIVE || this->ScalarOpacityRangeType == NATIVE ||
    this->GradientOpacityRangeType == NATIVE)
  {
    in.WarnOnce(this, "NATIVE transfer-function range types are not applied: the functions "
                      "are evaluated at the data values (SCALAR), the same picture where "
                      "they clamp outside their range.");
  }
  vtkVolumeProperty* prop = vol ? vol->GetProperty() : nullptr;
  if (prop &&
    (this->BlendMode == MAXIMUM_INTENSITY_BLEND || this->BlendMode == MINIMUM_INTENSITY_BLEND) &&
    vtkPreIntegrationShading::HasEffectiveGradientOpacity(prop))
  {
    in.WarnOnce(this, "The gradient opacity is not applied in maximum and minimum intensity "
                      "modes: VTK 9.1 multiplies the ray's colour by the gradient opacity at "
                      "the ray's last sample (its exit from the volume), unrelated to the "
                      "extreme value shown.");
  }
  if (this->LowResMode == LowResModeResample)
  {
    in.WarnOnce(this, "LowResMode Resample is not applied: the volume is drawn at its full "
                      "resolution (in bricks beyond the memory budget).");
  }
  if (this->VolumetricScatteringBlending > 0.0f && prop && prop->GetShade(0))
  {
    in.WarnOnce(this, "VolumetricScatteringBlending is not supported: no volumetric "
                      "scattering or shadows.");
  }
}

//------------------------------------------------------------------------------
void vtkPreIntegratedVolumeMapper::WarnAboutMemory()
{
  // Streamed bricks keep to the budget; one texture, or a brick, larger than it cannot.
  const vtkIdType bytes = this->Internals->IsBricked() ? this->LastResidentMemory
                                                      : this->GetVolumeTextureMemorySize();
  const double limit = this->MaxMemoryFraction * static_cast<double>(this->MaxMemoryInBytes);
  if (this->MaxMemoryInBytes > 0 && static_cast<double>(bytes) > limit)
  {
    this->Internals->WarnOnce(this, "The volume texture exceeds MaxMemoryInBytes x "
                                    "MaxMemoryFraction and no brick of the volume fits that "
                                    "budget: it is drawn over it.");
  }
}

//------------------------------------------------------------------------------
void vtkPreIntegratedVolumeMapper::PrintCompatibility(ostream& os, vtkIndent indent)
{
  os << indent << "RequestedRenderMode: " << RenderModeName(this->RequestedRenderMode) << "\n";
  os << indent << "LastUsedRenderMode: " << RenderModeName(this->LastUsedRenderMode) << "\n";
  os << indent << "UseJittering: " << this->UseJittering << " (not applicable)\n";
  os << indent << "LockSampleDistanceToInputSpacing: " << this->LockSampleDistanceToInputSpacing
     << "\n";
  os << indent << "ImageSampleDistance: " << this->ImageSampleDistance << " (not applied)\n";
  os << indent << "MinimumImageSampleDistance: " << this->MinimumImageSampleDistance << "\n";
  os << indent << "MaximumImageSampleDistance: " << this->MaximumImageSampleDistance << "\n";
  os << indent << "FinalColorWindow: " << this->FinalColorWindow << "\n";
  os << indent << "FinalColorLevel: " << this->FinalColorLevel << "\n";
  os << indent << "MaxMemoryInBytes: " << this->MaxMemoryInBytes << "\n";
  os << indent << "MaxMemoryFraction: " << this->MaxMemoryFraction << "\n";
  os << indent << "ReportProgress: " << this->ReportProgress << "\n";
  os << indent << "Partitions: " << this->Partitions[0] << ", " << this->Partitions[1] << ", "
     << this->Partitions[2] << "\n";
  os << indent << "InteractiveUpdateRate: " << this->InteractiveUpdateRate << "\n";
  os << indent << "InteractiveAdjustSampleDistances: " << this->InteractiveAdjustSampleDistances
     << "\n";
  os << indent << "InterpolationMode: " << this->InterpolationMode << "\n";
  os << indent << "VectorMode: " << this->VectorMode << "\n";
  os << indent << "VectorComponent: " << this->VectorComponent << "\n";
  os << indent << "UseDepthPass: " << this->UseDepthPass << " (not applicable)\n";
  os << indent << "RenderToImage: " << this->RenderToImage << " (not supported)\n";
  os << indent << "DepthImageScalarType: " << this->DepthImageScalarType << "\n";
  os << indent << "ClampDepthToBackface: " << this->ClampDepthToBackface << "\n";
  os << indent << "MaskInput: " << this->MaskInput << "\n";
  os << indent << "MaskType: " << this->MaskType << "\n";
  os << indent << "MaskBlendFactor: " << this->MaskBlendFactor << "\n";
  os << indent << "ColorRangeType: " << this->ColorRangeType << "\n";
  os << indent << "ScalarOpacityRangeType: " << this->ScalarOpacityRangeType << "\n";
  os << indent << "GradientOpacityRangeType: " << this->GradientOpacityRangeType << "\n";
  os << indent << "Transfer2DYAxisArray: "
     << (this->Transfer2DYAxisArray ? this->Transfer2DYAxisArray : "(none)") << "\n";
  os << indent << "GlobalIlluminationReach: " << this->GlobalIlluminationReach << "\n";
  os << indent << "VolumetricScatteringBlending: " << this->VolumetricScatteringBlending << "\n";
  os << indent << "LowResMode: " << this->LowResMode << "\n";
}
