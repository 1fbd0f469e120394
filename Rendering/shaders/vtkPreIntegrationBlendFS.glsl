// Blend-mode piece of vtkPreIntegratedVolumeMapper's fragment shader (declarations,
// BLEND_MODE 1 maximum, 2 minimum, 3 average, 4 additive intensity, 5 isosurface):
// blendSlab, what one slab adds to the float target, which modes 1 to 4 blend with GL_MAX
// (1, 2) or GL_FUNC_ADD (3, 4) in any order, and 5 composites back to front ("over"). Scalars here are VTK's normalized scalars s in [0, 1] over the
// data's range. Knows nothing of how the slab was found, of the box or of clipping; the
// final classification is vtkPreIntegrationBlendResolveFS.glsl's.
//
// blendTex (N x 2): row 0 (colour, opacity) of the transfer functions at s; row 1
// (G(s), a(s) s) with G(s) the integral of a(x) x over [0, s], a the scalar opacity.
uniform sampler2D blendTex;
uniform float blendTexSize;   // N
uniform vec2 averageRange;    // the property's AverageIPScalarRange, normalized
uniform float additiveScale;  // slab length d / ScalarOpacityUnitDistance
#if BLEND_MODE == 5 && NUMBER_OF_ISO_VALUES > 0
uniform float isoValues[NUMBER_OF_ISO_VALUES]; // normalized, ascending
#endif

float blendCoord(float s)
{
  return clamp(s, 0.0, 1.0) * (blendTexSize - 1.0) / blendTexSize + 0.5 / blendTexSize;
}

// The mean of a(s) s over [s0, s1] (exact on a linear slab up to the table's sampling).
float meanOpacityScalar(float s0, float s1)
{
  if (abs(s1 - s0) < 1e-3)
  {
    return texture(blendTex, vec2(blendCoord(0.5 * (s0 + s1)), 0.75)).g;
  }
  float g0 = texture(blendTex, vec2(blendCoord(s0), 0.75)).r;
  float g1 = texture(blendTex, vec2(blendCoord(s1), 0.75)).r;
  return (g1 - g0) / (s1 - s0);
}

// The slab from scalar sF at tc0 to sB at tc1 (texture coordinates; linear between them),
// len slabs of d long. headlight: the shaded isosurface's (headlightDirection), else unused.
vec4 blendSlab(float sF, float sB, float len, vec3 tc0, vec3 tc1, vec3 headlight)
{
  if (!(len > 0.0))
  {
    return vec4(0.0); // behind opaque geometry, or cut to nothing
  }
#if BLEND_MODE <= 4 && defined(MASK)
  // A binary mask (nearest, as VTK's, which skips the samples where it is 0, in every
  // mode): the slab where it is set, the half at that end where it is set at one end
  // only (half as long for the average and the sum).
  float m0 = maskAt(tc0);
#ifdef PREINTEGRATED
  float m1 = maskAt(tc1);
#else
  float m1 = m0; // (one sample per slab: the front one)
#endif
  if (m0 + m1 < 0.5)
  {
    return vec4(0.0); // no sample
  }
  if (m0 != m1)
  {
    float sm = scalarAt(0.5 * (tc0 + tc1));
    sF = m0 > 0.5 ? sF : sm;
    sB = m0 > 0.5 ? sm : sB;
    len *= BLEND_MODE >= 3 ? 0.5 : 1.0;
  }
#endif
#if BLEND_MODE == 1
  // (1 + s: 0 is left for "no sample")
  return vec4(1.0 + clamp(max(sF, sB), 0.0, 1.0), 0.0, 0.0, 0.0);
#elif BLEND_MODE == 2
  return vec4(2.0 - clamp(min(sF, sB), 0.0, 1.0), 0.0, 0.0, 0.0);
#elif BLEND_MODE == 3
  // The part of the slab whose scalar is in the range, and its mean of a(s) s.
  float ds = sB - sF;
  float t0 = 0.0;
  float t1 = 0.0;
  if (abs(ds) < 1e-7)
  {
    t1 = (sF >= averageRange.x && sF <= averageRange.y) ? 1.0 : 0.0;
  }
  else
  {
    float ta = (averageRange.x - sF) / ds;
    float tb = (averageRange.y - sF) / ds;
    t0 = max(min(ta, tb), 0.0);
    t1 = min(max(ta, tb), 1.0);
  }
  float frac = max(t1 - t0, 0.0);
  float mean = frac > 0.0 ? meanOpacityScalar(sF + t0 * ds, sF + t1 * ds) : 0.0;
  return vec4(len * frac * mean, len * frac, 0.0, 0.0);
#elif BLEND_MODE == 4
  return vec4(len * additiveScale * meanOpacityScalar(sF, sB), 1.0, 0.0, 0.0);
#else
  // Each iso-value the slab's scalar crosses (sF and sB on either side) is a hit, with the
  // colour and the uncorrected opacity of the iso-value, composited front to back in the
  // order the ray meets them (ascending values when the scalar rises). With SHADE the
  // colour is lit as VTK 9.1's isosurface mode (its composite lighting, clamped to [0, 1])
  // with the gradient at the hit, exact on the linear slab: tc0 + (v - sF) / (sB - sF) of
  // the way to tc1. With GRADIENT_OPACITY the hit's opacity is times G at the hit. With
  // MASK (binary) only the hits where the mask is set (nearest) are drawn.
  vec4 acc = vec4(0.0);
#if NUMBER_OF_ISO_VALUES > 0
  for (int i = 0; i < NUMBER_OF_ISO_VALUES; ++i)
  {
    float v = isoValues[sB >= sF ? i : NUMBER_OF_ISO_VALUES - 1 - i];
    if ((sF < v) != (sB < v))
    {
      vec3 hit = mix(tc0, tc1, (v - sF) / (sB - sF));
#ifdef MASK
      if (maskAt(hit) < 0.5)
      {
        continue; // a hit where the binary mask is 0 is not drawn (VTK skips the sample)
      }
#endif
      vec4 c = texture(blendTex, vec2(blendCoord(v), 0.25));
#if defined(SHADE) || defined(GRADIENT_OPACITY)
      Lit l = shadeAt(hit, headlight);
#endif
#ifdef SHADE
      c.rgb = clamp(l.M * c.rgb + l.S, 0.0, 1.0);
#endif
#ifdef GRADIENT_OPACITY
      c.a *= l.G; // VTK 9.1: the hit's opacity times G(|gradient|) there
#endif
      acc += (1.0 - acc.a) * vec4(c.rgb * c.a, c.a);
    }
  }
#endif
  return acc;
#endif
}
