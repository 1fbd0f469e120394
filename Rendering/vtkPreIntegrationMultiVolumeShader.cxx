// vtkPreIntegrationMultiVolume's shader text: the per-port parts of
// vtkPreIntegrationMultiVolumeFS.glsl repeated for each port (its texture, channel, the
// shading piece for each port lit). Knows nothing of the GL objects.
#include "vtkPreIntegrationMultiVolume.h"

#include "vtkPreIntegrationMultiVolumeFS.h"
#include "vtkPreIntegrationShadingFS.h"
#include "vtkShaderProgram.h"
#include "vtkVersionMacros.h"

#include <regex>
#include <sstream>
#include <string>

namespace
{
// The text between begin and end tags of the piece (tags removed from s).
std::string TakePart(std::string& s, const std::string& tag)
{
  const std::string begin = "//VTK::PreIntegration::MultiVolume::" + tag + "::Begin";
  const std::string end = "//VTK::PreIntegration::MultiVolume::" + tag + "::End";
  const size_t b = s.find(begin);
  const size_t e = s.find(end);
  std::string part = s.substr(b + begin.size(), e - b - begin.size());
  s = s.substr(0, b) + s.substr(e + end.size());
  return part;
}

std::string ForPort(std::string part, int i, int source, int channel)
{
  // @I@ the port, @T@ the port whose texture it reads, @C@ its channel there.
  const std::pair<const char*, std::string> tags[3] = { { "@I@", std::to_string(i) },
    { "@T@", std::to_string(source) }, { "@C@", std::string(1, "rgba"[channel & 3]) } };
  for (const auto& tag : tags)
  {
    for (size_t at = part.find(tag.first); at != std::string::npos; at = part.find(tag.first, at))
    {
      part.replace(at, 3, tag.second);
    }
  }
  return part;
}

// Port i's copy of the shading piece: its names suffixed _i, its box the port's, its
// SHADE and GRADIENT_OPACITY sections on or off for this port.
std::string ShadingForPort(int i, bool shade, bool gradientOpacity)
{
  std::string s = vtkPreIntegrationShadingFS;
  const std::string k = std::to_string(i);
  s = std::regex_replace(s, std::regex("#ifdef SHADE\\b"), shade ? "#if 1" : "#if 0");
  s = std::regex_replace(
    s, std::regex("#ifdef GRADIENT_OPACITY\\b"), gradientOpacity ? "#if 1" : "#if 0");
  s = std::regex_replace(s, std::regex("\\bboxLo\\b"), "mvBoxLo[" + k + "]");
  s = std::regex_replace(s, std::regex("\\bboxHi\\b"), "mvBoxHi[" + k + "]");
  static const char* const names = "gradientTex|gradientToEye|textureToEye|eyeToDataset|"
                                   "textureToDataset|cameraDataset|entryZMax|"
                                   "gradientOpacityTex|gradientOpacityScaleBias|material|"
                                   "lightDiffuse|lightSpecular|lightAmbient|lightDirection|"
                                   "lightPosition|lightAttenuation|lightSpot|lightSpotAxis|"
                                   "litClamp|shadeGradient|Lit|eyePosition|toDataset|headlightDirection|shadeAt";
  return std::regex_replace(s, std::regex(std::string("\\b(") + names + ")\\b"), "$1_" + k);
}
}

//------------------------------------------------------------------------------
std::string vtkPreIntegrationMultiVolume::Declarations(
  const vtkPreIntegrationSlabShaders::Variant& v)
{
  // The per-port part once per port (@I@ its index; the lit one with the port's copy of the
  // shading piece), and the calls of each port's mvAdd.
  std::string s = vtkPreIntegrationMultiVolumeFS;
  const std::string part = TakePart(s, "PerPort");
  const std::string litPart = TakePart(s, "PerPortLit");
  std::ostringstream defs;
  if (v.VolumeShade | v.VolumeGradientOpacity)
  {
    defs << "#define LIGHT_MODEL " << v.LightModel << "\n"
         << "#define NUMBER_OF_LIGHTS " << std::max(v.NumberOfLights, 1) << "\n";
    if (v.TwoSided)
    {
      defs << "#define TWO_SIDED\n";
    }
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 2, 0)
    defs << "#define PHONG_HEADLIGHT\n"; // as the single volume's (vtkPreIntegrationSlabShaders)
#endif
  }
  std::string parts, lights, start, calls;
  for (int i = 0; i < v.Volumes; ++i)
  {
    const std::string k = std::to_string(i);
    const bool shade = (v.VolumeShade >> i) & 1;
    const bool gradientOpacity = (v.VolumeGradientOpacity >> i) & 1;
    const bool lit = shade || gradientOpacity;
    // A packed port reads its group's first port's texture at its coordinates (the same
    // texture instruction: one fetch for the group) and its channel of it.
    const int channel = v.VolumeSource.empty() ? 0 : v.VolumeChannel[i];
    const int source = v.VolumeSource.empty() ? i : v.VolumeSource[i];
    parts += lit ? ShadingForPort(i, shade, gradientOpacity) + ForPort(litPart, i, source, channel)
                 : ForPort(part, i, source, channel);
    const std::string q = "q" + k, u = "u" + k, l = "l" + k;
    const std::string src = std::to_string(source);
    const std::string port = "a[" + src + "], d[" + src + "], r[" + src + "], ";
    const std::string light = lit ? "L" + k + ", " : "";
    start += "  float " + q + ", " + u + ";\n";
    if (lit)
    {
      lights += "  vec3 L" + k + " = headlightDirection_" + k + "(a[" + k + "], d[" + k + "]);\n";
      start += "  Lit_" + k + " " + l + ";\n";
    }
    start += "  mvStart" + k + "(" + port + light + q + ", " + u + (lit ? ", " + l : "") + ");\n";
    calls += "    mvAdd" + k + "(" + port + "s1, perT, " + light + q + ", " + u + ", " +
      (lit ? l + ", " : "") + "depth, colour);\n";
  }
  const std::string begin = "//VTK::PreIntegration::MultiVolume::Parts";
  s = defs.str() + s;
  vtkShaderProgram::Substitute(s, begin, parts);
  vtkShaderProgram::Substitute(s, "//VTK::PreIntegration::MultiVolume::Lights", lights);
  vtkShaderProgram::Substitute(s, "//VTK::PreIntegration::MultiVolume::Start", start);
  vtkShaderProgram::Substitute(s, "//VTK::PreIntegration::MultiVolume::Add", calls);
  return s;
}
