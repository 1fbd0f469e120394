// Pre-integrated classification piece of the slice and entry passes' main() in
// vtkPreIntegratedVolumeMapper's fragment shader (pre-integrated mode only): the back
// scalar uB (read at tcB, or with REUSE_BACK_SAMPLES the front scalar the previous
// slice kept at this pixel) and the slab's colour src = classifySlab(...), or lit,
// classifySlabShaded(...). Reads tcF, tcB, uF, f, len, sliceIndex (and dir when shaded);
// writes src. Knows nothing of the box or clipping.
#ifdef REUSE_BACK_SAMPLES
  // The previous slice missed this pixel only next to skipped (transparent) bricks: the
  // slab is then in a transparent region, and (uF, uF) is a transparent entry.
  vec4 previous = previousFront;
  float uB = abs(previous.y - (sliceIndex + 1.0)) < 0.5 ? previous.x : uF;
  previousFront = vec4(uF, sliceIndex, 0.0, 0.0);
  len = f < 1.0 ? 0.0 : len; // a cut slab is the exit pass's
#else
  float uB = texture(volumeTex, tcB).r * scalarScaleBias.x + scalarScaleBias.y;
#endif
#if defined(SHADE) || defined(GRADIENT_OPACITY)
  vec4 src = classifySlabShaded(tcF, tcB, uF, uB, len, headlightDirection(tcF, dir));
#else
  vec4 src = classifySlab(tcF, tcB, uF, uB, len);
#endif
