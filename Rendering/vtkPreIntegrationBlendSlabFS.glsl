// Blend-mode piece of the slice and entry passes' main() in vtkPreIntegratedVolumeMapper's
// fragment shader (BLEND_MODE > 0): the slab's contribution src = blendSlab(...) from
// the front scalar uF and, pre-integrated, the back scalar at tcB (post-classification:
// the front scalar over the whole slab, as VTK's ray caster takes one sample per step;
// the isosurface mode needs both ends in either mode: a hit is a crossing between two
// samples). Reads tcB, uF, len; writes src. Knows nothing of the box or clipping.
#if defined(PREINTEGRATED) || BLEND_MODE == 5
  float uB = texture(volumeTex, tcB).r * scalarScaleBias.x + scalarScaleBias.y;
#else
  float uB = uF;
#endif
  vec4 src = blendSlab(uF, uB, len);
