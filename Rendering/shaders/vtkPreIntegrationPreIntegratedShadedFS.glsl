// Shaded pre-integrated classification piece of vtkPreIntegratedVolumeMapper's fragment
// shader (declarations, pre-integrated mode with SHADE or GRADIENT_OPACITY):
// classifySlabShaded, the lookup of a slab in the 2D pre-integration table lit by
// interpolated pre-integrated lighting (Lum, Wilson & Ma 2004). Needs the shading piece
// (shadeAt); knows nothing of how the slab was found nor of the box or clipping.
//
// Per (sub-)slab, the lighting terms at its front (Mf, Sf) and back (Mb, Sb) are weighted
// by the front-weighted part of the slab's colour and opacity (Cf, Af):
//   K = Mf Cf + Mb (C - Cf) + Sf Af + Sb (alpha - Af), clamped to K <= litClamp alpha,
// the lighting taken as linear along the slab. With FRONT_TABLE, frontTex holds the
// front-weighted table as fractions (Cf / C per channel, Af / alpha) at the same (front,
// back) coordinates, kept as they are for a slab of another length (the approximation);
// without it (gradient opacity alone) the front and back weigh 1/2 each. The gradient
// opacity scales the slab's optical depth by the mean of G at its two ends. With NEAREST
// (nearest interpolation) a sub-slab is two homogeneous parts split where the ray leaves
// the front texel (NEAREST_SPLIT), each lit at its end. With
// MASK the mask at each end gates its G (a sub-slab with the mask set at one end only
// gets half its optical depth: the unshaded pieces split it at the midpoint instead).
// With LABEL_MAP each sub-slab reads its label's table; where the label changes, the
// parts before and after the change (labelChange) each with their label's table, lit at
// their end.

#ifdef FRONT_TABLE
uniform sampler2D frontTex;
#endif

// The slab from tcF (scalar uF) to tcB (uB), len table slabs long, as premultiplied RGBA:
// SAMPLES_PER_SLAB sub-slabs composited front to back; L is the headlight direction.
vec4 classifySlabShaded(vec3 tcF, vec3 tcB, float uF, float uB, float len, vec3 L)
{
  vec3 subStep = (tcB - tcF) / float(SAMPLES_PER_SLAB);
  float uPrev = uF;
  Lit lPrev = shadeAt(tcF, L);
#ifdef MASK
  lPrev.G = MASK_G(tcF, lPrev); // (the mask gates the optical depth at each end)
#endif
  vec4 acc = vec4(0.0);
  for (int i = 1; i <= SAMPLES_PER_SLAB; ++i)
  {
    vec3 tcNext = i == SAMPLES_PER_SLAB ? tcB : tcF + float(i) * subStep;
    float uNext = i == SAMPLES_PER_SLAB
      ? uB
      : scalarAt(tcNext);
    Lit lNext = shadeAt(tcNext, L);
#ifdef MASK
    lNext.G = MASK_G(tcNext, lNext);
#endif
    vec3 tcPrev = tcF + float(i - 1) * subStep;
    NEAREST_SPLIT(tcPrev, tcNext);
#ifdef LABEL_MAP
    float l0 = labelAt(tcPrev);
    float l1 = labelAt(tcNext);
    tableLayer = l0;
#ifdef NEAREST
    bool halves = true;
#else
    bool halves = l0 != l1;
#endif
    if (halves)
    {
      // Two homogeneous halves (NEAREST), or two halves split where the label changes.
#ifdef NEAREST
      vec2 c0 = vec2(uPrev, uPrev);
      vec2 c1 = vec2(uNext, uNext);
      float tm = l0 == l1 ? nearestFront : labelChange(tcPrev, tcNext, l0);
#else
      float tm = labelChange(tcPrev, tcNext, l0);
      float um = scalarAt(mix(tcPrev, tcNext, tm));
      vec2 c0 = vec2(uPrev, um);
      vec2 c1 = vec2(um, uNext);
#endif
      vec4 t0 = TABLE(c0);
      tableLayer = l1;
      vec4 t1 = TABLE(c1);
      float a0 = 1.0 - exp2(-tm * len * lPrev.G * t0.a);
      float a1 = 1.0 - exp2(-(1.0 - tm) * len * lNext.G * t1.a);
      vec3 K0 = lPrev.M * t0.rgb * a0 + lPrev.S * a0;
      vec3 K1 = lNext.M * t1.rgb * a1 + lNext.S * a1;
      acc += (1.0 - acc.a) * vec4(clamp(K0, 0.0, a0), a0);
      acc += (1.0 - acc.a) * vec4(clamp(K1, 0.0, a1), a1);
      uPrev = uNext;
      lPrev = lNext;
      continue;
    }
#endif
#ifdef NEAREST
    // Piecewise constant (nearest interpolation): the front part at uPrev lit at the
    // front, the back part at uNext lit at the back (see lookupSlab).
    vec4 t0 = TABLE(vec2(uPrev, uPrev));
    vec4 t1 = TABLE(vec2(uNext, uNext));
    float a0 = 1.0 - exp2(-nearestFront * len * lPrev.G * t0.a);
    float a1 = 1.0 - exp2(-(1.0 - nearestFront) * len * lNext.G * t1.a);
    vec3 K0 = lPrev.M * t0.rgb * a0 + lPrev.S * a0;
    vec3 K1 = lNext.M * t1.rgb * a1 + lNext.S * a1;
    acc += (1.0 - acc.a) * vec4(clamp(K0, 0.0, litClamp * a0), a0);
    acc += (1.0 - acc.a) * vec4(clamp(K1, 0.0, litClamp * a1), a1);
#else
    vec4 t = TABLE(vec2(uPrev, uNext));
    float ta = 1.0 - exp2(-len * 0.5 * (lPrev.G + lNext.G) * t.a);
    vec3 C = t.rgb * ta;
#ifdef FRONT_TABLE
    vec4 fraction = texture(frontTex, vec2(uPrev, uNext));
#else
    vec4 fraction = vec4(0.5);
#endif
    vec3 Cf = fraction.rgb * C;
    float Af = fraction.a * ta;
    vec3 K = lPrev.M * Cf + lNext.M * (C - Cf) + lPrev.S * Af + lNext.S * (ta - Af);
    acc += (1.0 - acc.a) * vec4(clamp(K, 0.0, litClamp * ta), ta);
#endif
    uPrev = uNext;
    lPrev = lNext;
  }
  return acc;
}
