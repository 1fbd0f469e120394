// Pre-integrated classification piece of vtkPreIntegratedVolumeMapper's fragment
// shader (declarations, added in pre-integrated mode only): classifySlab, the lookup of
// a slab in the 2D pre-integration table. Knows nothing of how the slab was found
// (slice, entry or exit pass) nor of the box, opaque depth or clipping planes.

// The slab from tcF (scalar uF) to tcB (uB), len table slabs long, as premultiplied
// RGBA: SAMPLES_PER_SLAB sub-slabs, each looked up in the table (made for slabs of
// d / SAMPLES_PER_SLAB, so each sub-slab is len of them long), composited front to back.
// The table's entries are (mean colour, optical depth in log2 units): a slab len times
// as long has opacity 1 - exp2(-len depth), colour mean * opacity.
vec4 classifySlab(vec3 tcF, vec3 tcB, float uF, float uB, float len)
{
#if SAMPLES_PER_SLAB > 1
  vec3 subStep = (tcB - tcF) / float(SAMPLES_PER_SLAB);
  float uPrev = uF;
  vec4 acc = vec4(0.0);
  for (int i = 1; i <= SAMPLES_PER_SLAB; ++i)
  {
    float uNext = i == SAMPLES_PER_SLAB
      ? uB
      : texture(volumeTex, tcF + float(i) * subStep).r * scalarScaleBias.x + scalarScaleBias.y;
    vec4 t = texture(tableTex, vec2(uPrev, uNext));
    float ta = 1.0 - exp2(-len * t.a);
    acc += (1.0 - acc.a) * vec4(t.rgb * ta, ta);
    uPrev = uNext;
  }
  return acc;
#else
  vec4 c = texture(tableTex, vec2(uF, uB));
  float a = 1.0 - exp2(-len * c.a);
  return vec4(c.rgb * a, a);
#endif
}
