// Dependent components piece of vtkPreIntegratedVolumeMapper's fragment shader
// (declarations, DEPENDENT = 2 (LA) or 4 (RGBA); vtkPreIntegrationComponents):
// classifyComponents for dependent data, by VTK 9.1's rules (shared/MULTICOMPONENT.md 2):
// the opacity is slot 0's opacity function of the last component (over its range, with
// its unit distance: the table tableTex); the colour is slot 0's colour function of
// component 0 (LA, the table colorTex) or the data's own (RGBA, clamped to [0, 1]). Knows
// nothing of how the slab was found nor of the box, opaque depth or clipping planes.
//
// Pre-integrated, the colour varies along the slab while the opacity's table integrates
// the last component: the slab's colour is alpha (f c_front + (1 - f) c_back), f the
// front-weighted part of its emission (A_f / alpha, the table's front-weighted fractions:
// exact for RGBA, whose colour is linear along the slab, where the table is; LA's colour
// function is taken as linear between the ends). Post-classification: the front sample's.

uniform vec4 componentScale; // table coordinates of the channels (LA: both; RGBA: alpha)
uniform vec4 componentBias;
#ifdef PREINTEGRATED
uniform sampler2D fractionTex; // A_f / alpha of the opacity table (its .a)
#endif
#if DEPENDENT == 2
uniform sampler2D colorTex; // N x 1: slot 0's colour function over component 0's range
#endif

struct Channels
{
  float u; // the opacity table's coordinate
  vec3 c;  // the colour
};

Channels channelsAt(vec3 tc)
{
  vec4 v = texture(volumeTex, tc);
  Channels ch;
#if DEPENDENT == 2
  vec4 t = v * componentScale + componentBias;
  ch.u = t.y;
  ch.c = texture(colorTex, vec2(t.x, 0.5)).rgb;
#else
  ch.u = clamp(v.a, 0.0, 1.0) * componentScale.w + componentBias.w;
  ch.c = clamp(v.rgb, 0.0, 1.0);
#endif
  return ch;
}

// The slab from f to b, len table slabs long, as premultiplied RGBA.
vec4 dependentSlab(Channels f, Channels b, float len)
{
#if defined(PREINTEGRATED) && defined(NEAREST)
  // Nearest interpolation: two homogeneous parts, each with its end's colour.
  float a0 = 1.0 - exp2(-nearestFront * len * texture(tableTex, vec2(f.u, f.u)).a);
  float a1 = 1.0 - exp2(-(1.0 - nearestFront) * len * texture(tableTex, vec2(b.u, b.u)).a);
  return vec4(a0 * f.c, a0) + (1.0 - a0) * vec4(a1 * b.c, a1);
#elif defined(PREINTEGRATED)
  float a = 1.0 - exp2(-len * texture(tableTex, vec2(f.u, b.u)).a);
  float front = texture(fractionTex, vec2(f.u, b.u)).a;
  return vec4(a * mix(b.c, f.c, front), a);
#else
  float a = 1.0 - exp2(-len * texture(tableTex, vec2(f.u, 0.5)).a);
  return vec4(a * f.c, a);
#endif
}

// The slab from tcF to tcB: SAMPLES_PER_SLAB sub-slabs, composited front to back.
vec4 classifyComponents(vec3 tcF, vec3 tcB, float len)
{
  Channels prev = channelsAt(tcF);
#if SAMPLES_PER_SLAB > 1
  vec3 subStep = (tcB - tcF) / float(SAMPLES_PER_SLAB);
  vec4 acc = vec4(0.0);
  for (int i = 1; i <= SAMPLES_PER_SLAB; ++i)
  {
    Channels next = channelsAt(tcF + float(i) * subStep);
    NEAREST_SPLIT(tcF + float(i - 1) * subStep, tcF + float(i) * subStep);
    acc += (1.0 - acc.a) * dependentSlab(prev, next, len);
    prev = next;
  }
  return acc;
#else
  NEAREST_SPLIT(tcF, tcB);
  return dependentSlab(prev, channelsAt(tcB), len);
#endif
}
