// Numeric checks of vtkPreIntegratedVolumeMapper's shading and gradient opacity: the
// gradient texture is made only when used, once per data change, reported and freed; a
// gradient opacity that changes nothing is no gradient opacity (bit-identical frame);
// gradient opacity works with ShadeOff; no light on draws black (as VTK); a light kit,
// spot lights, two-sided lighting and SamplesPerSlab 2 render without error and do what
// they say; back-sample reuse is off when shaded; shaded pre-integrated slabs get the
// front-weighted table beside the (C, alpha) one only with SetSlabLightingToFrontWeighted
// (the default averaged lighting needs none).
#include "PreIntegrationMapperTestUtilities.h"

#include "vtkLight.h"
#include "vtkLightKit.h"

#include <cstdio>

namespace
{
using namespace preint_test;

void Shade(vtkVolumeProperty* prop)
{
  prop->ShadeOn();
  prop->SetAmbient(0.2);
  prop->SetDiffuse(0.7);
  prop->SetSpecular(0.3);
  prop->SetSpecularPower(20.0);
}

// One render of img with prop by a fresh mapper of mode; lights, when given, replace
// the renderer's automatic light.
std::vector<unsigned char> Render(vtkImageData* img, vtkVolumeProperty* prop, int mode,
  EventCounter& events, void (*lights)(vtkRenderer*) = nullptr, int samplesPerSlab = 1)
{
  auto m = Ours(img, mode);
  m->SetSamplesPerSlab(samplesPerSlab);
  events.Watch(m);
  Scene s(m, prop, 128);
  if (lights)
  {
    lights(s.Renderer);
  }
  std::vector<unsigned char> out = Grab(s.Window);
  Check(m->GetGLErrorCount() == 0, "no OpenGL error");
  return out;
}

void SwitchedOffLight(vtkRenderer* ren)
{
  ren->AutomaticLightCreationOff();
  vtkNew<vtkLight> l;
  l->SwitchOff();
  ren->AddLight(l);
}

void LightKit(vtkRenderer* ren)
{
  vtkNew<vtkLightKit> kit;
  kit->AddLightsToRenderer(ren);
}

void SpotLight(vtkRenderer* ren, double cone)
{
  ren->AutomaticLightCreationOff();
  vtkNew<vtkLight> l;
  l->SetLightTypeToSceneLight();
  l->PositionalOn();
  l->SetPosition(0.0, 0.0, 150.0);
  l->SetFocalPoint(0.0, 0.0, 0.0);
  l->SetConeAngle(cone);
  l->SetExponent(1.0);
  ren->AddLight(l);
}

void NarrowSpot(vtkRenderer* ren)
{
  SpotLight(ren, 8.0);
}

void WideLight(vtkRenderer* ren)
{
  SpotLight(ren, 180.0); // no cone (a cone <= 90 degrees is a spot, as in VTK)
}

void OneSided(vtkRenderer* ren)
{
  ren->TwoSidedLightingOff();
}
}

int TestPreIntegratedVolumeMapperShadingResources(int, char*[])
{
  vtkSmartPointer<vtkImageData> img = Wavelet(VTK_FLOAT);
  const int pre = vtkPreIntegratedVolumeMapper::PreIntegrated;
  const int post = vtkPreIntegratedVolumeMapper::PostClassification;
  EventCounter events;

  // Unshaded: no gradient texture; a stored gradient opacity of constant 1 changes
  // nothing and makes none (the frame is bit-identical).
  vtkSmartPointer<vtkVolumeProperty> flat = SmoothProperty(37.0, 277.0);
  const std::vector<unsigned char> plain = Render(img, flat, pre, events);
  vtkNew<vtkPiecewiseFunction> one;
  one->AddPoint(0.0, 1.0);
  one->AddPoint(100.0, 1.0);
  flat->SetGradientOpacity(one);
  Check(Render(img, flat, pre, events) == plain, "a constant-1 gradient opacity changes nothing");

  // Gradient opacity with ShadeOff: a visible change, in both modes.
  vtkSmartPointer<vtkVolumeProperty> go = SmoothProperty(37.0, 277.0);
  vtkNew<vtkPiecewiseFunction> ramp;
  ramp->AddPoint(0.0, 0.0);
  ramp->AddPoint(15.0, 1.0);
  go->SetGradientOpacity(ramp);
  const std::vector<unsigned char> goPre = Render(img, go, pre, events);
  const std::vector<unsigned char> goPost = Render(img, go, post, events);
  std::printf("gradient opacity vs none: %.2f dB (pre), modes %.2f dB apart; means %.2f %.2f\n",
    PSNR(goPre, plain), PSNR(goPre, goPost), Mean(goPre), Mean(plain));
  Check(PSNR(goPre, plain) < 35.0 && Mean(goPre) < Mean(plain), "gradient opacity removes opacity");
  Check(PSNR(goPre, goPost) > 35.0, "both modes agree on a smooth gradient-opacity scene");

  // The gradient texture: made when shading, once per data change, freed.
  vtkSmartPointer<vtkVolumeProperty> lit = SmoothProperty(37.0, 277.0);
  Shade(lit);
  {
    auto m = Ours(img, pre);
    events.Watch(m);
    Scene s(m, lit, 128);
    const std::vector<unsigned char> a = Grab(s.Window);
    Check(m->GetGradientTextureMemorySize() == 6 * 64 * 64 * 64, "gradient texture bytes");
    Check(m->GetGradientTextureUploadCount() == 1, "gradient made once");
    Check(!m->GetLastReusedBackSamples(), "no back-sample reuse when shaded");
    vtkIdType unshadedTable = 0;
    {
      auto u = Ours(img, pre);
      Scene su(u, SmoothProperty(37.0, 277.0), 128);
      su.Window->Render();
      unshadedTable = u->GetTableTextureMemorySize();
    }
    std::printf("table bytes: shaded %lld, unshaded %lld\n",
      static_cast<long long>(m->GetTableTextureMemorySize()),
      static_cast<long long>(unshadedTable));
    Check(unshadedTable > 0 && m->GetTableTextureMemorySize() == unshadedTable,
      "averaged slab lighting: the (C, alpha) table only");
    m->SetSlabLightingToFrontWeighted();
    const std::vector<unsigned char> fw = Grab(s.Window);
    std::printf("front-weighted: table bytes %lld, vs averaged %.2f dB\n",
      static_cast<long long>(m->GetTableTextureMemorySize()), PSNR(fw, a));
    Check(m->GetTableTextureMemorySize() == 2 * unshadedTable,
      "front-weighted slab lighting: the (C, alpha) table and the front-weighted one");
    Check(fw != a && PSNR(fw, a) > 40.0, "front-weighted lighting: a slightly different picture");
    m->SetSlabLightingToAveraged();
    // The cached table entry keeps its front table (held, and reported, until the entry
    // is replaced), so switching back and forth recomputes nothing.
    const int uploads = m->GetTableUploadCount();
    Check(Grab(s.Window) == a, "back to averaged: the same picture");
    Check(m->GetTableUploadCount() == uploads && m->GetTableTextureMemorySize() == 2 * unshadedTable,
      "back to averaged: no table recomputed, the cached front table still reported");
    s.Renderer->GetActiveCamera()->Azimuth(20.0);
    Grab(s.Window);
    Check(m->GetGradientTextureUploadCount() == 1, "a new view keeps the gradient");
    img->GetPointData()->GetScalars()->Modified();
    Grab(s.Window);
    Check(m->GetGradientTextureUploadCount() == 2, "new data remakes the gradient");
    Check(PSNR(a, plain) < 35.0, "shading changes the picture");
    m->ReleaseGraphicsResources(s.Window);
    Check(m->GetGradientTextureMemorySize() == 0, "released");
  }

  // Lights: none on is black (VTK 9.1); a light kit, spot cones, two-sided lighting.
  const std::vector<unsigned char> head = Render(img, lit, pre, events);
  Check(Lit(Render(img, lit, pre, events, SwitchedOffLight)) == 0, "no light on: black");
  Check(Lit(Render(img, lit, post, events, SwitchedOffLight)) == 0, "no light on: black (post)");
  const std::vector<unsigned char> kit = Render(img, lit, pre, events, LightKit);
  const std::vector<unsigned char> narrow = Render(img, lit, pre, events, NarrowSpot);
  const std::vector<unsigned char> wide = Render(img, lit, pre, events, WideLight);
  const std::vector<unsigned char> oneSided = Render(img, lit, pre, events, OneSided);
  const std::vector<unsigned char> k2 = Render(img, lit, pre, events, nullptr, 2);
  std::printf("means: headlight %.2f, kit %.2f, narrow spot %.2f, wide %.2f, one-sided %.2f; "
              "kit vs headlight %.2f dB, 2 samples/slab vs 1 %.2f dB\n",
    Mean(head), Mean(kit), Mean(narrow), Mean(wide), Mean(oneSided), PSNR(kit, head),
    PSNR(k2, head));
  Check(Lit(kit, 8) > 0 && PSNR(kit, head) < 40.0, "a light kit lights differently");
  Check(Mean(narrow) > 0.0 && Mean(narrow) < 0.8 * Mean(wide), "a spot cone darkens outside");
  Check(Mean(oneSided) < Mean(head), "one-sided lighting is darker on back faces");
  Check(PSNR(k2, head) > 35.0, "2 samples per slab shaded agrees with 1");

  Check(events.Errors == 0 && events.Warnings == 0, "no error or warning: " + events.Last);
  return Failures() != 0;
}
