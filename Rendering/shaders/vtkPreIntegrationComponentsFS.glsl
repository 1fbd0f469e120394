// Mixed independent components piece of vtkPreIntegratedVolumeMapper's fragment shader
// (declarations, COMPONENTS = 2..4 visible components; vtkPreIntegrationComponents):
// classifyComponents, a slab of every visible component looked up in its own table and
// mixed by VTK 9.1's rule. Knows nothing of how the slab was found nor of the box,
// opaque depth or clipping planes.
//
// volumeTex holds the visible components as channels, each normalised to its range;
// componentScale/Bias turn them into table coordinates. Component k's table is a lone
// component's (extinction tau_k / w_k, colour w_k^2 c_k), so its slab (a_k, C_k) gives
// VTK's per-sample mix in the limit of short slabs (shared/MULTICOMPONENT.md 4.2):
//   A = sum w_k^2 a_k^2 / sum w_k^2 a_k,  rgb = sum C_k  (premultiplied).
// Exact where one component is visible in a slab; elsewhere the mix is per slab, not per
// point (docs/mapper.md "Components"). Post-classification: each table's diagonal at the
// front sample (its opacity-corrected transfer function), the same mix.

#if COMPONENTS > 1
uniform sampler2D tableTex1;
#endif
#if COMPONENTS > 2
uniform sampler2D tableTex2;
#endif
#if COMPONENTS > 3
uniform sampler2D tableTex3;
#endif
uniform vec4 componentScale; // table coordinate of channel k = texel * scale + bias
uniform vec4 componentBias;
uniform vec4 componentWeight2; // w_k^2

vec4 componentsAt(vec3 tc)
{
  return texture(volumeTex, tc) * componentScale + componentBias;
}

// One component's slab from u0 to u1 (len table slabs) as premultiplied RGBA.
vec4 componentSlab(sampler2D table, float u0, float u1, float len)
{
#if defined(PREINTEGRATED) && defined(NEAREST)
  // Nearest interpolation: two homogeneous parts (as lookupSlab for one scalar).
  vec4 t0 = texture(table, vec2(u0, u0));
  vec4 t1 = texture(table, vec2(u1, u1));
  float a0 = 1.0 - exp2(-nearestFront * len * t0.a);
  float a1 = 1.0 - exp2(-(1.0 - nearestFront) * len * t1.a);
  return vec4(t0.rgb * a0, a0) + (1.0 - a0) * vec4(t1.rgb * a1, a1);
#else
#ifdef PREINTEGRATED
  vec4 t = texture(table, vec2(u0, u1));
#else
  vec4 t = texture(table, vec2(u0, 0.5));
#endif
  float a = 1.0 - exp2(-len * t.a);
  return vec4(t.rgb * a, a);
#endif
}

// Adds one component's slab (weight squared w2) to the mix's sums.
void addComponent(sampler2D table, float u0, float u1, float len, float w2, inout vec3 rgb,
  inout float den, inout float num)
{
  vec4 c = componentSlab(table, u0, u1, len);
  rgb += c.rgb;
  den += w2 * c.a;
  num += w2 * c.a * c.a;
}

// VTK's mix of the visible components' slabs.
vec4 mixComponents(vec4 u0, vec4 u1, float len)
{
  vec3 rgb = vec3(0.0);
  float den = 0.0;
  float num = 0.0;
  addComponent(tableTex, u0.x, u1.x, len, componentWeight2.x, rgb, den, num);
#if COMPONENTS > 1
  addComponent(tableTex1, u0.y, u1.y, len, componentWeight2.y, rgb, den, num);
#endif
#if COMPONENTS > 2
  addComponent(tableTex2, u0.z, u1.z, len, componentWeight2.z, rgb, den, num);
#endif
#if COMPONENTS > 3
  addComponent(tableTex3, u0.w, u1.w, len, componentWeight2.w, rgb, den, num);
#endif
  return vec4(rgb, den > 0.0 ? num / den : 0.0);
}

// The slab from tcF to tcB, len table slabs long: SAMPLES_PER_SLAB sub-slabs, each mixed,
// composited front to back.
vec4 classifyComponents(vec3 tcF, vec3 tcB, float len)
{
  vec4 uPrev = componentsAt(tcF);
#if SAMPLES_PER_SLAB > 1
  vec3 subStep = (tcB - tcF) / float(SAMPLES_PER_SLAB);
  vec4 acc = vec4(0.0);
  for (int i = 1; i <= SAMPLES_PER_SLAB; ++i)
  {
    vec4 uNext = componentsAt(tcF + float(i) * subStep);
    NEAREST_SPLIT(tcF + float(i - 1) * subStep, tcF + float(i) * subStep);
    acc += (1.0 - acc.a) * mixComponents(uPrev, uNext, len);
    uPrev = uNext;
  }
  return acc;
#else
  NEAREST_SPLIT(tcF, tcB);
  return mixComponents(uPrev, componentsAt(tcB), len);
#endif
}
