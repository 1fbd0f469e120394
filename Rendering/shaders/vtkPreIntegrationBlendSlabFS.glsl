// Blend-mode piece of the slice and entry passes' main() in vtkPreIntegratedVolumeMapper's
// fragment shader (BLEND_MODE > 0): the slab's contribution src = blendSlab(...) from
// the front scalar uF and, pre-integrated, the back scalar at tcB (post-classification:
// the front scalar over the whole slab, as VTK's ray caster takes one sample per step;
// the isosurface mode needs both ends in either mode: a hit is a crossing between two
// samples). Pre-integrated with SAMPLES_PER_SLAB > 1, the slab is SAMPLES_PER_SLAB
// sub-slabs, each with its own scalars, combined by the mode's operation. The shaded
// isosurface (SHADE) lights its hits with the headlight of the ray (as the composite mode).
// Reads tcF, tcB, dir, uF, len; writes src. Knows nothing of the box or clipping.
#if defined(PREINTEGRATED) || BLEND_MODE == 5
  float uB = scalarAt(tcB);
#else
  float uB = uF;
#endif
#ifdef SHADE
  vec3 blendHeadlight = headlightDirection(tcF, dir);
#else
  vec3 blendHeadlight = vec3(0.0);
#endif
#if SAMPLES_PER_SLAB > 1
  vec3 blendStep = (tcB - tcF) / float(SAMPLES_PER_SLAB);
  float blendPrevious = uF;
  vec4 src = vec4(0.0);
  for (int i = 1; i <= SAMPLES_PER_SLAB; ++i)
  {
    float blendNext = i == SAMPLES_PER_SLAB
      ? uB
      : scalarAt(tcF + float(i) * blendStep);
    vec4 part = blendSlab(blendPrevious, blendNext, len / float(SAMPLES_PER_SLAB),
      tcF + float(i - 1) * blendStep, i == SAMPLES_PER_SLAB ? tcB : tcF + float(i) * blendStep,
      blendHeadlight);
#if BLEND_MODE <= 2
    src = max(src, part);
#elif BLEND_MODE <= 4
    src += part;
#else
    src += (1.0 - src.a) * part;
#endif
    blendPrevious = blendNext;
  }
#else
  vec4 src = blendSlab(uF, uB, len, tcF, tcB, blendHeadlight);
#endif
