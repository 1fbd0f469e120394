// Blend-mode piece of vtkPreIntegratedVolumeMapper's fragment shader for dependent RGBA or
// LA components (declarations; BLEND_MODE 1 maximum, 2 minimum, 3 average, 4 additive
// intensity; DEPENDENT 4 or 2): channelsAt, blendChannels and blendCombine (the interface of
// vtkPreIntegrationBlendComponentsSlabFS.glsl) by VTK 9.1's rules for dependent
// components (vtkVolumeShaderComposer.h, the non-independent branches), on the texel
// values VTK's shader sees (raw RGBA: vtkPreIntegrationDependentFS.glsl):
//   1, 2: the sample of the largest (smallest) raw alpha, the first one along the ray
//         on ties, kept whole: (r, g, b, key) with key 1 + alpha (2 - alpha); the slabs
//         are drawn with the depth test GL_LESS on depth 1 - key / 2 (the depth
//         attachment selects it, front to back); the resolve classifies it: colour the
//         clamped rgb, opacity slot 0's function of the alpha over component 3's range;
//   3: over the part of the slab whose red channel's intensity (component 0's range) is
//      in AverageIPScalarRange: (integral of a(alpha) red, its length, -, -);
//   4: ((d / u_3) integral of a(alpha) red, 1, -, -), a the uncorrected opacity.
// On a linear slab alpha and red are linear: the integral of a(alpha(t)) red(t) is
// exact from the running integrals of a and a x (blendTex row 1, .b and .r).
// LA (DEPENDENT 2): "alpha" is component 1 and "red" component 0, each normalized over
// its range (VTK's scalar.y and scalar.x); the colour of the selected sample slot 0's
// colour of component 0 (blendTex row 2). VTK 9.1's maximum and minimum of LA compare
// the texture's fourth channel, which RG has not (each ray keeps its first sample: a
// defect, docs/decisions.md); ours select by component 1 as RGBA's by its alpha.
//   5: the isosurface of the red channel (LA: component 0; VTK 9.1 crosses scalar[0] with
//      the iso-values normalized over component 0's range, as the average range above):
//      a hit where the slab's red crosses an iso-value, at the exact point of the linear
//      slab; its colour and uncorrected opacity those of the sample there (colorOf, slot
//      0's function of its alpha). VTK 9.1 classifies vec4(iso-value) instead, so its RGBA
//      surfaces are grey and take the alpha's function at the red iso-value: a defect,
//      docs/decisions.md. Lit (SHADE) and weighted by G (GRADIENT_OPACITY) at the hit.
// Knows nothing of how the slab was found, of the box or of clipping.
uniform sampler2D blendTex;   // N x 2 (LA: N x 4; vtkPreIntegrationBlendModes)
uniform float blendTexSize;   // N
uniform vec4 componentFactor; // .x: additive d / u_3, else 1
uniform vec4 averageLow;      // .x: AverageIPScalarRange as the red channel's texel value
uniform vec4 averageHigh;

float blendCoord(float s)
{
  return clamp(s, 0.0, 1.0) * (blendTexSize - 1.0) / blendTexSize + 0.5 / blendTexSize;
}

#if DEPENDENT == 2
const float blendRows = 4.0;
#else
const float blendRows = 2.0;
#endif

vec4 channelsAt(vec3 tc)
{
#if DEPENDENT == 2
  vec4 v = texture(volumeTex, tc);
  return vec4(v.x, v.x, v.x, v.y);
#else
  return texture(volumeTex, tc);
#endif
}

// The selected sample's colour (RGBA: its own; LA: slot 0's colour of component 0).
vec3 colorOf(vec4 v)
{
#if DEPENDENT == 2
  return texture(blendTex, vec2(blendCoord(v.r), 2.5 / blendRows)).rgb;
#else
  return v.rgb;
#endif
}

// The integral over t in [0, 1] of a(alpha(t)) red(t), both linear from (aF, rF) to
// (aB, rB).
float opacityRed(float aF, float aB, float rF, float rB)
{
  float da = clamp(aB, 0.0, 1.0) - clamp(aF, 0.0, 1.0);
  if (abs(da) < 1e-3)
  {
    float a = texture(blendTex, vec2(blendCoord(0.5 * (aF + aB)), 1.5 / blendRows)).a;
    return a * 0.5 * (rF + rB);
  }
  vec4 f = texture(blendTex, vec2(blendCoord(aF), 1.5 / blendRows));
  vec4 b = texture(blendTex, vec2(blendCoord(aB), 1.5 / blendRows));
  float mean = (b.b - f.b) / da;                                      // of a
  float moment = ((b.r - f.r) / da - clamp(aF, 0.0, 1.0) * mean) / da; // of t a
  return rF * mean + (rB - rF) * moment;
}

vec4 blendChannels(vec4 vF, vec4 vB, float len)
{
  if (!(len > 0.0))
  {
    return vec4(0.0);
  }
#if BLEND_MODE == 1
  vec4 v = vB.a > vF.a ? vB : vF;
  return vec4(colorOf(v), 1.0 + clamp(v.a, 0.0, 1.0));
#elif BLEND_MODE == 2
  vec4 v = vB.a < vF.a ? vB : vF;
  return vec4(colorOf(v), 2.0 - clamp(v.a, 0.0, 1.0));
#elif BLEND_MODE == 3
  float dr = vB.r - vF.r;
  float t0 = 0.0;
  float t1 = 0.0;
  if (abs(dr) < 1e-7)
  {
    t1 = (vF.r >= averageLow.x && vF.r <= averageHigh.x) ? 1.0 : 0.0;
  }
  else
  {
    float ta = (averageLow.x - vF.r) / dr;
    float tb = (averageHigh.x - vF.r) / dr;
    t0 = max(min(ta, tb), 0.0);
    t1 = min(max(ta, tb), 1.0);
  }
  float frac = max(t1 - t0, 0.0);
  vec4 v0 = mix(vF, vB, t0);
  vec4 v1 = mix(vF, vB, t1);
  float sum = frac > 0.0 ? frac * opacityRed(v0.a, v1.a, v0.r, v1.r) : 0.0;
  return vec4(len * sum, len * frac, 0.0, 0.0);
#else
  return vec4(len * componentFactor.x * opacityRed(vF.a, vB.a, vF.r, vB.r), 1.0, 0.0, 0.0);
#endif
}

// Two parts of a slab, front then back: the larger key, the front one on ties (1, 2).
vec4 blendCombine(vec4 front, vec4 back)
{
  return back.a > front.a ? back : front;
}

#if BLEND_MODE == 5
#if NUMBER_OF_ISO_VALUES > 0
uniform float isoValues[NUMBER_OF_ISO_VALUES]; // as red texel values, ascending
#endif

// The hits between vF at tc0 and vB at tc1 (linear between them), composited front to
// back in the order the ray meets them. headlight: the shaded hits' (headlightDirection).
vec4 blendIsoChannels(vec4 vF, vec4 vB, vec3 tc0, vec3 tc1, vec3 headlight)
{
  vec4 acc = vec4(0.0);
#if NUMBER_OF_ISO_VALUES > 0
  for (int i = 0; i < NUMBER_OF_ISO_VALUES; ++i)
  {
    float v = isoValues[vB.r >= vF.r ? i : NUMBER_OF_ISO_VALUES - 1 - i];
    if ((vF.r < v) != (vB.r < v))
    {
      float t = (v - vF.r) / (vB.r - vF.r);
      vec4 hit = mix(vF, vB, t);
      vec4 c = vec4(colorOf(hit), texture(blendTex, vec2(blendCoord(hit.a), 1.5 / blendRows)).a);
#if defined(SHADE) || defined(GRADIENT_OPACITY)
      Lit l = shadeAt(mix(tc0, tc1, t), headlight);
#endif
#ifdef SHADE
      c.rgb = l.M * c.rgb + l.S;
#endif
#ifdef GRADIENT_OPACITY
      c.a *= l.G;
#endif
      c.rgb = clamp(c.rgb, 0.0, 1.0); // (VTK clamps the lit colour)
      acc += (1.0 - acc.a) * vec4(c.rgb * c.a, c.a);
    }
  }
#endif
  return acc;
}
#endif
