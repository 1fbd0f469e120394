// vtkPreIntegrationSlabShaders: composes the slab passes' GLSL variants (defines and
// pieces) from the .glsl files compiled into the library. Strings only: knows no GL state
// and no transfer-function math.
#include "vtkPreIntegrationSlabShaders.h"

#include "vtkPreIntegratedVolumeMapperFS.h"
#include "vtkPreIntegratedVolumeMapperVS.h"
#include "vtkPreIntegrationBlendComponentsFS.h"
#include "vtkPreIntegrationBlendComponentsSlabFS.h"
#include "vtkPreIntegrationBlendDependentFS.h"
#include "vtkPreIntegrationBlendFS.h"
#include "vtkPreIntegrationBlendSlabFS.h"
#include "vtkPreIntegrationClipPlanesFS.h"
#include "vtkPreIntegrationComponentsFS.h"
#include "vtkPreIntegrationComponentsShadedFS.h"
#include "vtkPreIntegrationComponentsSlabFS.h"
#include "vtkPreIntegrationDependentFS.h"
#include "vtkPreIntegrationDependentShadedFS.h"
#include "vtkPreIntegrationCroppingEndFS.h"
#include "vtkPreIntegrationCroppingFS.h"
#include "vtkPreIntegrationCroppingLoopFS.h"
#include "vtkPreIntegrationEarlyTestsFS.h"
#include "vtkPreIntegrationExitPassFS.h"
#include "vtkPreIntegrationFrame.h"
#include "vtkPreIntegrationMultiVolume.h"
#include "vtkPreIntegrationMultiVolumeSlabFS.h"
#include "vtkPreIntegrationPostClassificationFS.h"
#include "vtkPreIntegrationPreIntegratedFS.h"
#include "vtkPreIntegrationPostClassificationShadedFS.h"
#include "vtkPreIntegrationPreIntegratedShadedFS.h"
#include "vtkPreIntegrationPreIntegratedSlabFS.h"
#include "vtkPreIntegrationShadingFS.h"
#include "vtkShaderProgram.h"
#include "vtkVersionMacros.h"

#include <algorithm>
#include <sstream>

//------------------------------------------------------------------------------
std::string vtkPreIntegrationSlabShaders::WithDefines(
  const char* source, const Variant& v, const vtkPreIntegrationFrame& frame)
{
  const int pass = v.Pass;
  std::ostringstream defs;
  defs << "#define SAMPLES_PER_SLAB " << (v.PreIntegrated ? v.SamplesPerSlab : 1) << "\n";
  if (v.Nearest)
  {
    defs << "#define NEAREST\n";
  }
  if (v.Components > 1)
  {
    defs << "#define COMPONENTS " << v.Components << "\n";
  }
  if (v.Dependent > 0)
  {
    defs << "#define DEPENDENT " << v.Dependent << "\n";
  }
  if (v.Mask)
  {
    defs << "#define MASK\n";
  }
  if (v.LabelMap)
  {
    defs << "#define LABEL_MAP\n";
  }
  if (v.LabelGradientOpacity)
  {
    defs << "#define LABEL_GRADIENT_OPACITY\n";
  }
  if (v.Volumes > 0)
  {
    defs << "#define MULTI_VOLUME " << v.Volumes << "\n";
  }
  if (v.SmoothMask)
  {
    defs << "#define SMOOTH_MASK\n";
  }
  if (v.SmoothLabels)
  {
    defs << "#define SMOOTH_LABELS\n";
  }
  if (v.NearestGradient)
  {
    defs << "#define NEAREST_GRADIENT\n";
  }
  if (v.EarlyTests && pass == SlicePass)
  {
    defs << "#define EARLY_TESTS\n";
  }
  if (v.Reuse && pass == SlicePass)
  {
    defs << "#define REUSE_BACK_SAMPLES\n";
  }
  if (v.Reuse && pass == EntryPass)
  {
    defs << "#define REUSE_ENTRY\n"; // keeps its back sample for the first slice
  }
  if (pass == SlicePass)
  {
    defs << "#define SLICE_PASS\n";
  }
  if (pass == ExitPass)
  {
    defs << "#define EXIT_PASS\n";
  }
  if (pass == EntryPass && frame.Owned)
  {
    defs << "#define OWNED_ENTRY\n";
  }
  if (frame.Perspective)
  {
    defs << "#define PERSPECTIVE\n";
  }
  if (v.PreIntegrated)
  {
    defs << "#define PREINTEGRATED\n";
  }
  if (frame.UseDepth)
  {
    defs << "#define OPAQUE_DEPTH\n";
  }
  if (v.BlendMode > 0)
  {
    defs << "#define BLEND_MODE " << v.BlendMode << "\n";
    defs << "#define NUMBER_OF_ISO_VALUES " << v.IsoValues << "\n";
  }
  if (v.Cropping)
  {
    defs << "#define CROPPING\n";
  }
  if (v.Shade)
  {
    defs << "#define SHADE\n#define LIGHT_MODEL " << v.LightModel << "\n"
         << "#define NUMBER_OF_LIGHTS " << std::max(v.NumberOfLights, 1) << "\n";
    if (v.TwoSided)
    {
      defs << "#define TWO_SIDED\n";
    }
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 2, 0)
    defs << "#define PHONG_HEADLIGHT\n"; // VTK 9.2 changed its headlight to Phong
#endif
    if (v.FrontTable && v.PreIntegrated)
    {
      defs << "#define FRONT_TABLE\n";
    }
  }
  if (v.GradientOpacity)
  {
    defs << "#define GRADIENT_OPACITY\n";
  }
  defs << "#define NUMBER_OF_CLIP_PLANES " << frame.ClipPlanes.size() / 4 << "\n";
  std::string s = source;
  vtkShaderProgram::Substitute(s, "//VTK::PreIntegration::Defines", defs.str());
  return s;
}

//------------------------------------------------------------------------------
std::string vtkPreIntegrationSlabShaders::Vertex(
  const Variant& v, const vtkPreIntegrationFrame& frame)
{
  return WithDefines(vtkPreIntegratedVolumeMapperVS, v, frame);
}

//------------------------------------------------------------------------------
std::string vtkPreIntegrationSlabShaders::Fragment(
  const Variant& v, const vtkPreIntegrationFrame& frame)
{
  std::string s = WithDefines(vtkPreIntegratedVolumeMapperFS, v, frame);
  // Each piece where the common part has its tag (an empty string removes the tag).
  const bool earlyTests = v.EarlyTests && v.Pass == SlicePass;
  vtkShaderProgram::Substitute(
    s, "//VTK::PreIntegration::EarlyTests::Dec", earlyTests ? vtkPreIntegrationEarlyTestsFS : "");
  const bool blend = v.BlendMode > 0;
  // Of the blend modes only the isosurface is lit (vtkPreIntegrationShading::Prepare).
  const bool shaded = v.Shade || v.GradientOpacity;
  vtkShaderProgram::Substitute(
    s, "//VTK::PreIntegration::Shading::Dec", shaded ? vtkPreIntegrationShadingFS : "");
  const bool components = v.Components > 1;
  std::string classification = v.PreIntegrated ? vtkPreIntegrationPreIntegratedFS : "";
  if (shaded && v.PreIntegrated)
  {
    classification += vtkPreIntegrationPreIntegratedShadedFS;
  }
  if (components)
  {
    classification = std::string(vtkPreIntegrationComponentsFS) +
      (shaded ? vtkPreIntegrationComponentsShadedFS : "");
  }
  if (v.Dependent > 0)
  {
    classification = std::string(vtkPreIntegrationDependentFS) +
      (shaded ? vtkPreIntegrationDependentShadedFS : "");
  }
  if (v.Volumes > 0) // (composite, pre-integrated)
  {
    classification = vtkPreIntegrationMultiVolume::Declarations(v);
  }
  // Several independent components blend per channel, dependent RGBA by its alpha
  // (vtkPreIntegrationBlendModes).
  const char* blendDec = components ? vtkPreIntegrationBlendComponentsFS
    : v.Dependent > 0               ? vtkPreIntegrationBlendDependentFS
                                    : vtkPreIntegrationBlendFS;
  const char* blendImpl = components || v.Dependent > 0 ? vtkPreIntegrationBlendComponentsSlabFS
                                                        : vtkPreIntegrationBlendSlabFS;
  vtkShaderProgram::Substitute(s, "//VTK::PreIntegration::Classification::Dec",
    blend ? std::string(blendDec) : classification);
  vtkShaderProgram::Substitute(
    s, "//VTK::PreIntegration::Cropping::Dec", v.Cropping ? vtkPreIntegrationCroppingFS : "");
  vtkShaderProgram::Substitute(s, "//VTK::PreIntegration::Cropping::Impl",
    v.Cropping ? vtkPreIntegrationCroppingLoopFS : "");
  vtkShaderProgram::Substitute(
    s, "//VTK::PreIntegration::Cropping::End", v.Cropping ? vtkPreIntegrationCroppingEndFS : "");
  vtkShaderProgram::Substitute(s, "//VTK::PreIntegration::ExitPass::Impl",
    v.Pass == ExitPass ? vtkPreIntegrationExitPassFS : "");
  vtkShaderProgram::Substitute(s, "//VTK::PreIntegration::ClipPlanes::Impl",
    frame.ClipPlanes.empty() ? "" : vtkPreIntegrationClipPlanesFS);
  vtkShaderProgram::Substitute(s, "//VTK::PreIntegration::Classification::Impl",
    blend ? blendImpl
          : v.Volumes > 0 ? vtkPreIntegrationMultiVolumeSlabFS
          : components || v.Dependent > 0 ? vtkPreIntegrationComponentsSlabFS
          : (v.PreIntegrated ? vtkPreIntegrationPreIntegratedSlabFS
                             : (shaded ? vtkPreIntegrationPostClassificationShadedFS
                                       : vtkPreIntegrationPostClassificationFS)));
  return s;
}
