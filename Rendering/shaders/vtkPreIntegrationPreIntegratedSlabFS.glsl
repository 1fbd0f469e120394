// Pre-integrated classification piece of the slice and entry passes' main() in
// vtkPreIntegratedVolumeMapper's fragment shader (pre-integrated mode only): the back
// scalar uB (read at tcB; with REUSE_BACK_SAMPLES the back scalar uR is read and the
// front one is the back scalar the slab in front kept at this pixel, which the entry
// pass keeps with REUSE_ENTRY) and the slab's colour src = classifySlab(...), or lit,
// classifySlabShaded(...). Reads tcF, tcB, uF (uR), f, len, sliceIndex or mP (and dir
// when shaded); writes src. Knows nothing of the box or clipping.
#ifdef REUSE_BACK_SAMPLES
  // The slab in front (slice m - 1, or the entry pass) missed this pixel only where this
  // is the first slice drawn after skipped space: the sub-box's margin or the near
  // bound's slice in front of the visible bricks, both transparent; (uB, uB) is then a
  // transparent entry too.
  float uB = uR;
  vec4 previous = previousBack;
  float uF = abs(previous.y - (sliceIndex - 1.0)) < 0.5 ? previous.x : uB;
  previousBack = vec4(uB, sliceIndex, 0.0, 0.0);
  len = f < 1.0 ? 0.0 : len; // a cut slab is the exit pass's
#else
  float uB = scalarAt(tcB);
#endif
#ifdef REUSE_ENTRY
  previousBack = vec4(uB, mP - 1.0, 0.0, 0.0); // for slice mP, the first behind the entry
#endif
#if defined(SHADE) || defined(GRADIENT_OPACITY)
  vec4 src = classifySlabShaded(tcF, tcB, uF, uB, len, headlightDirection(tcF, dir));
#else
  vec4 src = classifySlab(tcF, tcB, uF, uB, len);
#endif
