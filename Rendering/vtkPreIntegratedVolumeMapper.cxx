// vtkPreIntegratedVolumeMapper: the public class's own code (construction, Render's
// sequence of steps, PrintSelf). The compatibility API of VTK's mappers lives in
// vtkPreIntegratedVolumeMapperCompatibility.cxx. The steps live with vtkInternals, by
// job: frame set-up (vtkPreIntegratedVolumeMapperFrame.cxx), draw
// (vtkPreIntegratedVolumeMapperDraw.cxx), GL resources and memory report
// (vtkPreIntegratedVolumeMapperResources.cxx). Knows no
// GL state of its own beyond the context checks, and no transfer-function math.
#include "vtkPreIntegratedVolumeMapperInternals.h"

#include "vtkContourValues.h"
#include "vtkNew.h"
#include "vtkMultiVolume.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTimerLog.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkPreIntegrationGL.h"

#include <cmath>
#include <cstdlib>
#include <string>

vtkStandardNewMacro(vtkPreIntegratedVolumeMapper);

//------------------------------------------------------------------------------
vtkPreIntegratedVolumeMapper::vtkPreIntegratedVolumeMapper()
  : Internals(new vtkInternals)
{
  const char* env = std::getenv("PREINTEGRATION_CHECK_GL_ERRORS");
  this->CheckGLErrors = env && *env && std::string(env) != "0";
  // Our defaults where vtkGPUVolumeRayCastMapper's differ: automatic spacing, no level of
  // detail, the memory budget unset (the context's, MaxMemoryInBytes).
  this->SampleDistance = 0.0f;
  this->AutoAdjustSampleDistances = 0;
  this->MaxMemoryInBytes = 0;
  this->Internals->Table->SetInputData(this->Internals->RangeProxy);
}

//------------------------------------------------------------------------------
vtkPreIntegratedVolumeMapper::~vtkPreIntegratedVolumeMapper()
{
  // GL objects must be freed in their context: the window's DeleteEvent or Finalize
  // normally did it already; never delete them in whatever context is current.
  if (this->Internals->Window)
  {
    this->ReleaseGraphicsResources(this->Internals->Window);
  }
  else if (this->Internals->HasGLObjects)
  {
    this->Internals->Drop();
  }
  this->Internals->Unwatch();
}

//------------------------------------------------------------------------------
const char* vtkPreIntegratedVolumeMapper::GetClassificationModeAsString()
{
  return this->ClassificationMode == PreIntegrated ? "PreIntegrated" : "PostClassification";
}

//------------------------------------------------------------------------------
vtkPreIntegrationTable* vtkPreIntegratedVolumeMapper::GetPreIntegrationTable()
{
  return this->Internals->Table;
}

//------------------------------------------------------------------------------
vtkPreIntegrationComponentRanges* vtkPreIntegratedVolumeMapper::GetComponentRanges()
{
  return this->Internals->ComponentRanges;
}

//------------------------------------------------------------------------------
void vtkPreIntegratedVolumeMapper::Render(vtkRenderer* ren, vtkVolume* vol)
{
  vtkInternals& in = *this->Internals;
  this->LastNumberOfSlices = 0;
  this->LastUsedRenderMode = InvalidRenderMode; // until the input is accepted

  // A vtkMultiVolume: its ports in one pass (RenderMultiVolume), or with port 0 alone the
  // volume registered there as a plain one (everything one volume supports).
  vtkMultiVolume* multi = vtkMultiVolume::SafeDownCast(vol);
  if (multi && this->Ports.size() == 1 && this->Ports[0] == 0)
  {
    vol = multi->GetVolume(0);
    multi = nullptr;
  }
  vtkOpenGLRenderWindow* win =
    ren ? vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow()) : nullptr;
  if (!win || !vol || (!multi && !vol->GetProperty()))
  {
    vtkErrorMacro("vtkPreIntegratedVolumeMapper needs a vtkVolume with a property, in a "
                  "renderer of a vtkOpenGLRenderWindow.");
    return;
  }
  win->MakeCurrent();
  int major = 0, minor = 0;
  win->GetOpenGLVersion(major, minor);
  if (major * 10 + minor < 32)
  {
    vtkErrorMacro("vtkPreIntegratedVolumeMapper needs OpenGL 3.2 or later; the context has "
      << major << "." << minor << ".");
    return;
  }
  in.Attach(this, win); // the window our GL objects live in
  if (multi)
  {
    this->RenderMultiVolume(ren, win, multi);
    return;
  }
  in.Multi.Release(win); // (a vtkMultiVolume's ports, when it had several)
  in.MultiSpace.Clear();
  in.MultiBounds.Release();

  vtkPreIntegrationInputInfo info;
  if (!in.ValidateInput(this, win, vol, info))
  {
    return;
  }
  this->CheckErrors(false);
  // After the draw, or an upload that failed (a brick plan refused, a texture not made).
  auto checkErrors = [this]() { this->CheckErrors(true); };
  in.Bricks.TakeUploadCount(); // (this render's uploads, streamed or not, from here)
  in.Bricks.TakePeakResidentBytes();
  if (!in.UpdateVolume(this, win, info) || !in.UpdateMask(this, win, info))
  {
    checkErrors();
    return;
  }
  this->LastUsedRenderMode = GPURenderMode;
  this->WarnAboutCompatibility(ren, vol);
  std::string error;
  vtkPreIntegrationFrame frame;
  if (!in.SetupFrame(this, ren, vol, info, frame))
  {
    return;
  }
  this->EffectiveSampleDistance = frame.SampleDistance;
  this->EffectiveSliceSpacing = frame.Distance;
  this->LastSamplesPerSlab = frame.SamplesPerSlab;
  if (!in.PrepareShading(this, win, ren, info, frame, error))
  {
    vtkErrorMacro("Cannot shade the volume: " << error << ".");
    return;
  }

  vtkPreIntegrationTable* table = in.Table;
  if (table->GetVolumeProperty() != info.Property)
  {
    table->SetVolumeProperty(info.Property);
  }
  // A gradient opacity G scales the pre-integrated slabs' extinction: an opacity of 1 is
  // then 16.1 per unit distance (the reference's clamp), not 69, or G would barely matter
  // there (docs/decisions.md). Post-classification keeps VTK's per-sample rule.
  // (A label map's layers take their own, vtkPreIntegrationLabelMap: where only labels
  // have a gradient opacity, the main table is not scaled.)
  const bool scaled = this->ClassificationMode == PreIntegrated &&
    in.Shading.GetGradientOpacity() &&
    (info.IsMultiChannel() || vtkPreIntegrationShading::HasEffectiveGradientOpacity(info.Property));
  table->SetTransparencyFloor(scaled ? 1e-7 : 1e-30);
  bool uploaded = false;
  // Pre-integrated sub-slabs: the table is made for their length, the sample distance.
  const double tableDistance = frame.SampleDistance;
  // Shaded pre-integrated slabs with FrontWeightedLighting weigh their front and back
  // lighting by the front-weighted table; the isosurface's hits need none.
  const bool front = this->ClassificationMode == PreIntegrated && in.Shading.GetShade() &&
    this->SlabLighting == FrontWeightedLighting &&
    info.BlendMode == vtkPreIntegrationBlendModes::Composite && !info.LabelMap;
  const vtkPreIntegrationTableTextures::Entry* entry = nullptr;
  if (info.IsMultiChannel())
  {
    int uploads = 0;
    entry = in.ComponentTables.UpdateFor(win, table, info, in.Components, in.ChannelTexture(),
      this->ClassificationMode, tableDistance, uploads, error);
    this->TableUploadCount += uploads;
  }
  else
  {
    entry = in.Tables.Get(win, table, this->ClassificationMode, tableDistance, uploaded, error,
      front);
    this->TableUploadCount += uploaded ? 1 : 0;
  }
  int labelUploads = 0;
  const bool labelsOk = !entry ||
    in.UpdateLabelTextures(win, table, info, *entry, this->ClassificationMode, tableDistance,
      labelUploads, error);
  this->TableUploadCount += labelUploads;
  if (!entry || !labelsOk)
  {
    vtkErrorMacro("Cannot classify the volume: " << error << ".");
    return;
  }

  const bool timing = this->AdjustsSampleDistances();
  vtkNew<vtkTimerLog> timer;
  if (timing)
  {
    glFinish(); // time our draw only (llvmpipe and GPUs both work asynchronously)
    timer->StartTimer();
  }
  // FinalColorWindow / Level as VTK's ray caster applies them (1, 0.5: none); a window
  // closer to 0 than 1e-5 is taken as +-1e-5, as vtkSmartVolumeMapper does.
  const float w = this->FinalColorWindow;
  const float window = std::abs(w) >= 1e-5f ? w : (w < 0.0f ? -1e-5f : 1e-5f);
  in.Accumulation.SetColorCorrection(1.0f / window, 0.5f - this->FinalColorLevel / window);
  in.Draw(this, win, info, frame, *entry);
  if (timing)
  {
    glFinish();
    timer->StopTimer();
    // The draw time scales with the number of slices: estimate the full-quality time,
    // smoothed since it varies with the view.
    const double full = timer->GetElapsedTime() * (1 << frame.Level);
    in.FullQualitySeconds =
      in.FullQualitySeconds > 0.0 ? 0.5 * (in.FullQualitySeconds + full) : full;
  }
  const int maskUploads = in.Mask.TakeUploadCount(); // (counted in bricks only)
  this->LastNumberOfBrickUploads =
    in.Bricks.TakeUploadCount() + (in.IsBricked() ? maskUploads : 0);
  this->LastResidentMemory = in.Bricks.TakePeakResidentBytes();
  this->WarnAboutMemory();
  checkErrors();
}

//------------------------------------------------------------------------------
void vtkPreIntegratedVolumeMapper::SetInputConnection(int port, vtkAlgorithmOutput* input)
{
  this->Superclass::SetInputConnection(port, input);
  if (!input)
  {
    this->RemovePortInternal(port);
  }
}

//------------------------------------------------------------------------------
void vtkPreIntegratedVolumeMapper::RenderMultiVolume(
  vtkRenderer* ren, vtkOpenGLRenderWindow* win, vtkMultiVolume* multi)
{
  vtkInternals& in = *this->Internals;
  this->CheckErrors(false);
  this->WarnAboutCompatibility(ren, multi);
  const bool timing = this->AdjustsSampleDistances();
  vtkNew<vtkTimerLog> timer;
  if (timing)
  {
    glFinish();
    timer->StartTimer();
  }
  const float w = this->FinalColorWindow;
  const float window = std::abs(w) >= 1e-5f ? w : (w < 0.0f ? -1e-5f : 1e-5f);
  in.Accumulation.SetColorCorrection(1.0f / window, 0.5f - this->FinalColorLevel / window);
  in.RenderMultiVolume(this, win, ren, multi);
  if (timing)
  {
    glFinish();
    timer->StopTimer();
    const double full = timer->GetElapsedTime() * (1 << in.MultiLevel);
    in.FullQualitySeconds =
      in.FullQualitySeconds > 0.0 ? 0.5 * (in.FullQualitySeconds + full) : full;
  }
  this->CheckErrors(true);
}

//------------------------------------------------------------------------------
void vtkPreIntegratedVolumeMapper::CheckErrors(bool report)
{
  if (this->CheckGLErrors)
  {
    for (GLenum e = glGetError(); e != GL_NO_ERROR; e = glGetError())
    {
      if (report)
      {
        ++this->GLErrorCount;
        vtkErrorMacro("OpenGL error 0x" << std::hex << e << std::dec << " while rendering.");
      }
    }
  }
}

//------------------------------------------------------------------------------
void vtkPreIntegratedVolumeMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ClassificationMode: " << this->GetClassificationModeAsString() << "\n";
  os << indent << "SampleDistance: " << this->SampleDistance << "\n";
  os << indent << "EffectiveSampleDistance: " << this->EffectiveSampleDistance << "\n";
  os << indent << "EffectiveSliceSpacing: " << this->EffectiveSliceSpacing << "\n";
  os << indent << "LastSamplesPerSlab: " << this->LastSamplesPerSlab << "\n";
  os << indent << "AutoAdjustSampleDistances: " << this->AutoAdjustSampleDistances << "\n";
  os << indent << "CheckGLErrors: " << this->CheckGLErrors << "\n";
  os << indent << "PromoteEightBitScalars: " << this->PromoteEightBitScalars << "\n";
  os << indent << "SkipEmptySpace: " << this->SkipEmptySpace << "\n";
  os << indent << "SmoothLabels: " << this->SmoothLabels << "\n";
  os << indent << "ReuseBackSamples: " << this->ReuseBackSamples << "\n";
  os << indent << "WorldSliceLattice: " << this->WorldSliceLattice << "\n";
  os << indent << "SamplesPerSlab: " << this->SamplesPerSlab
     << (this->SamplesPerSlab == 0 ? " (automatic)" : "") << "\n";
  os << indent << "SlabLighting: "
     << (this->SlabLighting == FrontWeightedLighting ? "FrontWeighted" : "Averaged") << "\n";
  os << indent << "EarlyRayTermination: " << this->EarlyRayTermination << "\n";
  os << indent << "EarlyRayTerminationInterval: " << this->EarlyRayTerminationInterval << "\n";
  os << indent << "EarlyRayTerminationThreshold: " << this->EarlyRayTerminationThreshold
     << "\n";
  os << indent << "LastEarlyRayTermination: " << this->LastEarlyRayTermination << "\n";
  os << indent << "LastNumberOfTerminationPasses: " << this->LastNumberOfTerminationPasses
     << "\n";
  os << indent << "LastSkippedBrickFraction: " << this->LastSkippedBrickFraction << "\n";
  os << indent << "LastRayBounds: " << this->LastRayBounds << "\n";
  os << indent << "VolumeUploadCount: " << this->VolumeUploadCount << "\n";
  os << indent << "TableUploadCount: " << this->TableUploadCount << "\n";
  os << indent << "LastNumberOfSlices: " << this->LastNumberOfSlices << "\n";
  os << indent << "GLErrorCount: " << this->GLErrorCount << "\n";
  os << indent << "MaximumGraphicsMemory: " << this->MaximumGraphicsMemory << " (effective "
     << this->EffectiveMaximumGraphicsMemory << ") bytes\n";
  os << indent << "MaximumBrickSize: " << this->MaximumBrickSize << "\n";
  os << indent << "MaximumShaderPrograms: " << this->Internals->Slabs.GetShaders().GetCapacity()
     << " (kept: " << this->Internals->Slabs.GetShaders().GetNumberOfPrograms() << ")\n";
  os << indent << "EffectiveMaxMemoryInBytes: " << this->EffectiveMaxMemoryInBytes << "\n";
  os << indent << "LastNumberOfBrickUploads: " << this->LastNumberOfBrickUploads << "\n";
  os << indent << "LastResidentMemory: " << this->LastResidentMemory << "\n";
  os << indent << "NumberOfVolumeBricks: " << this->GetNumberOfVolumeBricks() << "\n";
  for (int i = 0; i < this->GetNumberOfVolumeBricks(); ++i)
  {
    int e[6];
    this->GetVolumeBrickExtent(i, e);
    os << indent << "  Brick " << i << ": extent " << e[0] << " " << e[1] << " " << e[2] << " "
       << e[3] << " " << e[4] << " " << e[5] << ", " << this->GetVolumeBrickMemorySize(i)
       << " bytes\n";
  }
  os << indent << "GraphicsMemory (volume, tables, other): "
     << this->Internals->Volume.GetMemorySize() << ", "
     << this->Internals->Tables.GetMemorySize() << ", " << this->GetOtherGraphicsMemorySize()
     << " bytes\n";
  os << indent << "GradientTextureMemory: " << this->GetGradientTextureMemorySize()
     << " bytes\n";
  os << indent << "PreIntegrationTable: " << this->Internals->Table.Get() << "\n";
  this->PrintCompatibility(os, indent);
}
