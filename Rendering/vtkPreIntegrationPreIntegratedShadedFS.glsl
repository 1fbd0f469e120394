// Shaded pre-integrated classification piece of vtkPreIntegratedVolumeMapper's fragment
// shader (declarations, pre-integrated mode with SHADE or GRADIENT_OPACITY):
// classifySlabShaded, the lookup of a slab in the 2D pre-integration table lit by
// interpolated pre-integrated lighting (Lum, Wilson & Ma 2004). Needs the shading piece
// (shadeAt); knows nothing of how the slab was found nor of the box or clipping.
//
// Per (sub-)slab, the lighting terms at its front (Mf, Sf) and back (Mb, Sb) are weighted
// by the front-weighted part of the slab's colour and opacity (Cf, Af):
//   K = Mf Cf + Mb (C - Cf) + Sf Af + Sb (alpha - Af), clamped to K <= alpha,
// the lighting taken as linear along the slab. With FRONT_TABLE, frontTex holds the
// front-weighted table as fractions (Cf / C per channel, Af / alpha) at the same (front,
// back) coordinates, kept as they are for a slab of another length (the approximation);
// without it (gradient opacity alone) the front and back weigh 1/2 each. The gradient
// opacity scales the slab's optical depth by the mean of G at its two ends.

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
  vec4 acc = vec4(0.0);
  for (int i = 1; i <= SAMPLES_PER_SLAB; ++i)
  {
    vec3 tcNext = i == SAMPLES_PER_SLAB ? tcB : tcF + float(i) * subStep;
    float uNext = i == SAMPLES_PER_SLAB
      ? uB
      : texture(volumeTex, tcNext).r * scalarScaleBias.x + scalarScaleBias.y;
    Lit lNext = shadeAt(tcNext, L);
    vec4 t = texture(tableTex, vec2(uPrev, uNext));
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
    acc += (1.0 - acc.a) * vec4(clamp(K, 0.0, ta), ta);
    uPrev = uNext;
    lPrev = lNext;
  }
  return acc;
}
