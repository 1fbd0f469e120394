// Pre-integrated classification piece of vtkPreIntegratedVolumeMapper's fragment
// shader (declarations, added in pre-integrated mode only): classifySlab, the lookup of
// a slab in the 2D pre-integration table. Knows nothing of how the slab was found
// (slice, entry or exit pass) nor of the box, opaque depth or clipping planes.

// One (sub-)slab from scalar u0 to u1, len table slabs long, as premultiplied RGBA. With
// NEAREST (nearest interpolation) the scalar along the ray is piecewise constant: the slab
// is u0 for its front part (nearestFront, NEAREST_SPLIT) and u1 for the rest, each a
// homogeneous slab (the table's diagonal), so that no value between the two (a label
// between two labels) is integrated.
vec4 lookupSlab(float u0, float u1, float len)
{
#ifdef NEAREST
  vec4 t0 = TABLE(vec2(u0, u0));
  vec4 t1 = TABLE(vec2(u1, u1));
  float a0 = 1.0 - exp2(-nearestFront * len * t0.a);
  float a1 = 1.0 - exp2(-(1.0 - nearestFront) * len * t1.a);
  return vec4(t0.rgb * a0, a0) + (1.0 - a0) * vec4(t1.rgb * a1, a1);
#else
  vec4 t = TABLE(vec2(u0, u1));
  float a = 1.0 - exp2(-len * t.a);
  return vec4(t.rgb * a, a);
#endif
}

#ifdef LABEL_MAP
// A (sub-)slab under a label map, read with nearest filtering as VTK reads it: each part
// with its label's table (layer); where the label changes, split where it changes (the
// texel boundary, labelChange; the scalar read there; with NEAREST the scalar changes
// there too).
float labelCarried = -1.0; // the label at the end of the sub-slab before (classifySlab)
vec4 labelSlab(vec3 tc0, vec3 tc1, float u0, float u1, float len)
{
  float l0 = labelCarried >= 0.0 ? labelCarried : labelAt(tc0);
  float l1 = labelAt(tc1);
  labelCarried = l1;
#ifdef NEAREST
  // (the scalar changes where the label does, at the texel boundary)
  float t = l0 == l1 ? nearestFront : labelChange(tc0, tc1, l0);
  tableLayer = l0;
  vec4 t0 = TABLE(vec2(u0, u0));
  tableLayer = l1;
  vec4 t1 = TABLE(vec2(u1, u1));
  float a0 = 1.0 - exp2(-t * len * t0.a);
  float a1 = 1.0 - exp2(-(1.0 - t) * len * t1.a);
  return vec4(t0.rgb * a0, a0) + (1.0 - a0) * vec4(t1.rgb * a1, a1);
#else
  tableLayer = l0;
  if (l0 == l1)
  {
    return lookupSlab(u0, u1, len);
  }
  float t = labelChange(tc0, tc1, l0);
  float um = scalarAt(mix(tc0, tc1, t));
  vec4 a = lookupSlab(u0, um, t * len);
  tableLayer = l1;
  return a + (1.0 - a.a) * lookupSlab(um, u1, (1.0 - t) * len);
#endif
}
#define SUB_SLAB(tc0, tc1, u0, u1, len) labelSlab(tc0, tc1, u0, u1, len)
#elif defined(MASK)
// A (sub-)slab under the binary mask, read with nearest filtering as VTK reads it (so
// piecewise constant along the ray): all of it, none of it, or the half at the end where
// the mask is set (the scalar read at the midpoint).
vec4 maskedSlab(vec3 tc0, vec3 tc1, float u0, float u1, float len)
{
  float m0 = maskAt(tc0);
  float m1 = maskAt(tc1);
  if (m0 == m1)
  {
    return m0 * lookupSlab(u0, u1, len);
  }
#ifdef NEAREST
  // (the mask changes where the scalar does, on the texel face: NEAREST_SPLIT's)
  vec4 t0 = TABLE(vec2(u0, u0));
  vec4 t1 = TABLE(vec2(u1, u1));
  float a0 = m0 * (1.0 - exp2(-nearestFront * len * t0.a));
  float a1 = m1 * (1.0 - exp2(-(1.0 - nearestFront) * len * t1.a));
  return vec4(t0.rgb * a0, a0) + (1.0 - a0) * vec4(t1.rgb * a1, a1);
#else
  float um = scalarAt(0.5 * (tc0 + tc1));
  vec4 a = m0 * lookupSlab(u0, um, 0.5 * len);
  return a + (1.0 - a.a) * (m1 * lookupSlab(um, u1, 0.5 * len));
#endif
}
#define SUB_SLAB(tc0, tc1, u0, u1, len) maskedSlab(tc0, tc1, u0, u1, len)
#else
#define SUB_SLAB(tc0, tc1, u0, u1, len) lookupSlab(u0, u1, len)
#endif

// The slab from tcF (scalar uF) to tcB (uB), len table slabs long, as premultiplied
// RGBA: SAMPLES_PER_SLAB sub-slabs, each looked up in the table (made for slabs of
// d / SAMPLES_PER_SLAB, so each sub-slab is len of them long), composited front to back.
// The table's entries are (mean colour, optical depth in log2 units): a slab len times
// as long has opacity 1 - exp2(-len depth), colour mean * opacity.
vec4 classifySlab(vec3 tcF, vec3 tcB, float uF, float uB, float len)
{
#ifdef LABEL_MAP
  labelCarried = -1.0; // (each slab, or cropped piece, reads its front label)
#endif
#if SAMPLES_PER_SLAB > 1
  vec3 subStep = (tcB - tcF) / float(SAMPLES_PER_SLAB);
  float uPrev = uF;
  vec4 acc = vec4(0.0);
  for (int i = 1; i <= SAMPLES_PER_SLAB; ++i)
  {
    float uNext = i == SAMPLES_PER_SLAB
      ? uB
      : scalarAt(tcF + float(i) * subStep);
    NEAREST_SPLIT(tcF + float(i - 1) * subStep, tcF + float(i) * subStep);
    acc += (1.0 - acc.a) *
      SUB_SLAB(tcF + float(i - 1) * subStep, tcF + float(i) * subStep, uPrev, uNext, len);
    uPrev = uNext;
  }
  return acc;
#else
  NEAREST_SPLIT(tcF, tcB);
  return SUB_SLAB(tcF, tcB, uF, uB, len);
#endif
}
