// vtkMultiVolume piece of vtkPreIntegratedVolumeMapper's fragment shader (declarations,
// MULTI_VOLUME ports; vtkPreIntegrationMultiVolume::Declarations repeats the per-port part
// for each port, @I@ its index): multiVolumeSlab, the slab of the union box's lattice from
// tcF to tcB (union-box texture coordinates) through every port's volume. Per port the
// slab is cut at that volume's own box and looked up in its own table; within each
// sub-slab the ports present combine as media sharing space: optical depths add, the
// colour is the mean of the ports' mean colours weighted by their optical depths
// (docs/mapper.md "Intersecting volumes": exact where one port is present or the media are
// homogeneous in the sub-slab). Knows nothing of how the slab was found, nor of the union
// box, opaque depth or clipping planes (the common part's).

uniform mat4 mvToTexture[MULTI_VOLUME]; // union-box texture -> port texture coordinates
uniform vec3 mvBoxLo[MULTI_VOLUME];     // the port's box in its texture coordinates
uniform vec3 mvBoxHi[MULTI_VOLUME];
uniform vec2 mvScaleBias[MULTI_VOLUME]; // texel value -> the port's table coordinate

// The part [t0, t1] of a + t d, t in [0, 1], inside [lo, hi] (t1 <= t0: none). An axis
// the segment does not move along is inside everywhere or nowhere.
vec2 mvClip(vec3 a, vec3 d, vec3 lo, vec3 hi)
{
  vec3 dd = mix(d, vec3(1e-20), lessThan(abs(d), vec3(1e-20)));
  vec3 tA = (lo - a) / dd;
  vec3 tB = (hi - a) / dd;
  vec3 tMin = min(tA, tB);
  vec3 tMax = max(tA, tB);
  return vec2(max(0.0, max(max(tMin.x, tMin.y), tMin.z)),
    min(1.0, min(min(tMax.x, tMax.y), tMax.z)));
}

//VTK::PreIntegration::MultiVolume::PerPort::Begin
uniform sampler3D mvVolumeTex@I@;
uniform sampler2D mvTableTex@I@;

// Port @I@'s part [max(r.x, s0), min(r.y, s1)] of the slab a + t d (r: its part in the box,
// s0, s1: the sub-slab), len table slabs per unit of t: adds its optical depth (log2 units)
// to depth and its depth-weighted mean colour to colour. The scalar at the part's front is
// the last back read (tPrev, uPrev) where they meet.
void mvAdd@I@(vec3 a, vec3 d, vec2 r, float s0, float s1, float len, inout float tPrev,
  inout float uPrev, inout float depth, inout vec3 colour)
{
  float t0 = max(r.x, s0);
  float t1 = min(r.y, s1);
  if (t1 > t0)
  {
    vec2 sb = mvScaleBias[@I@];
    float u0 = abs(t0 - tPrev) < 1e-6 ? uPrev : texture(mvVolumeTex@I@, a + t0 * d).r * sb.x + sb.y;
    float u1 = texture(mvVolumeTex@I@, a + t1 * d).r * sb.x + sb.y;
    vec4 t = texture(mvTableTex@I@, vec2(u0, u1));
    float D = (t1 - t0) * len * t.a;
    depth += D;
    colour += D * t.rgb;
    tPrev = t1;
    uPrev = u1;
  }
}
//VTK::PreIntegration::MultiVolume::PerPort::End

//VTK::PreIntegration::MultiVolume::PerPortLit::Begin
uniform sampler3D mvVolumeTex@I@;
uniform sampler2D mvTableTex@I@;

// As mvAdd above, for a port that shades or has a gradient opacity (its copy of the
// shading piece, names suffixed _@I@): its mean colour lit at the part's two ends, 1/2 each
// (the single volume's AveragedLighting: K / alpha = (Mf + Mb) / 2 c + (Sf + Sb) / 2, at
// most 1), its optical depth times the mean gradient opacity of the two ends. L: the
// headlight direction of the ray in the port's dataset frame.
void mvAdd@I@(vec3 a, vec3 d, vec2 r, float s0, float s1, float len, vec3 L, inout float tPrev,
  inout float uPrev, inout float depth, inout vec3 colour)
{
  float t0 = max(r.x, s0);
  float t1 = min(r.y, s1);
  if (t1 > t0)
  {
    vec2 sb = mvScaleBias[@I@];
    vec3 p0 = a + t0 * d;
    vec3 p1 = a + t1 * d;
    float u0 = abs(t0 - tPrev) < 1e-6 ? uPrev : texture(mvVolumeTex@I@, p0).r * sb.x + sb.y;
    float u1 = texture(mvVolumeTex@I@, p1).r * sb.x + sb.y;
    vec4 t = texture(mvTableTex@I@, vec2(u0, u1));
    Lit_@I@ l0 = shadeAt_@I@(p0, L);
    Lit_@I@ l1 = shadeAt_@I@(p1, L);
    float D = (t1 - t0) * len * t.a * 0.5 * (l0.G + l1.G);
    depth += D;
    colour += D * clamp(0.5 * (l0.M + l1.M) * t.rgb + 0.5 * (l0.S + l1.S), 0.0, 1.0);
    tPrev = t1;
    uPrev = u1;
  }
}
//VTK::PreIntegration::MultiVolume::PerPortLit::End
//VTK::PreIntegration::MultiVolume::Parts

// The slab from tcF to tcB, len table slabs long per sub-slab, as premultiplied RGBA:
// SAMPLES_PER_SLAB sub-slabs, each the ports' media combined, composited front to back.
vec4 multiVolumeSlab(vec3 tcF, vec3 tcB, float len)
{
  vec3 a[MULTI_VOLUME];
  vec3 d[MULTI_VOLUME];
  vec2 r[MULTI_VOLUME];
  float tPrev[MULTI_VOLUME];
  float uPrev[MULTI_VOLUME];
  for (int i = 0; i < MULTI_VOLUME; ++i)
  {
    a[i] = (mvToTexture[i] * vec4(tcF, 1.0)).xyz;
    d[i] = (mvToTexture[i] * vec4(tcB, 1.0)).xyz - a[i];
    r[i] = mvClip(a[i], d[i], mvBoxLo[i], mvBoxHi[i]);
    tPrev[i] = -1.0;
    uPrev[i] = 0.0;
  }
//VTK::PreIntegration::MultiVolume::Lights
  // t runs over the whole slab: each sub-slab is 1 / SAMPLES_PER_SLAB of it.
  float perT = len * float(SAMPLES_PER_SLAB);
  vec4 acc = vec4(0.0);
  for (int j = 0; j < SAMPLES_PER_SLAB; ++j)
  {
    float s0 = float(j) / float(SAMPLES_PER_SLAB);
    float s1 = float(j + 1) / float(SAMPLES_PER_SLAB);
    float depth = 0.0;
    vec3 colour = vec3(0.0);
//VTK::PreIntegration::MultiVolume::Add
    float alpha = 1.0 - exp2(-depth);
    acc += (1.0 - acc.a) * vec4(colour * (alpha / max(depth, 1e-30)), alpha);
  }
  return acc;
}
