// Post-classification piece of the slice and entry passes' main() in
// vtkPreIntegratedVolumeMapper's fragment shader (PostClassification mode): the
// opacity-corrected 1D transfer function at the front scalar. Reads uF and len; writes
// src. Knows nothing of the back sample, the box or clipping.
  // c = (mean colour, optical depth in log2 units) of a table slab; a slab len times as
  // long has opacity 1 - (1 - alpha)^len = 1 - exp2(-len depth), colour mean * opacity.
#ifdef LABEL_MAP
  tableLayer = labelAt(tcF); // the sample's label's transfer function
#endif
  vec4 c = TABLE(vec2(uF, 0.5));
  float a = 1.0 - exp2(-len * c.a);
  vec4 src = vec4(c.rgb * a, a);
#if defined(MASK) && !defined(LABEL_MAP)
  src *= maskAt(tcF); // VTK skips the sample where the mask is 0
#endif
