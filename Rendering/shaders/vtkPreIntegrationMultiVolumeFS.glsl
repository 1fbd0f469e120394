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

// Port @I@ along the slab a + t d, t in [0, 1], r its part in its box: its parts of the
// sub-slabs [s_j, s_j+1] (s_j = j / SAMPLES_PER_SLAB) are [q_j, q_j+1], q_j = s_j clamped
// to r (outside r empty: q_j = q_j+1), u_j their table coordinates. One fetch per end,
// the back one kept for the next sub-slab, without a branch (llvmpipe runs both sides of
// one, fetches included, for every fragment).
// mvStart: q_0, u_0.
void mvStart@I@(vec3 a, vec3 d, vec2 r, out float q, out float u)
{
  vec2 sb = mvScaleBias[@I@];
  q = r.x;
  u = texture(mvVolumeTex@T@, a + q * d).@C@ * sb.x + sb.y;
}

// The sub-slab from (q, u) to s1, len table slabs per unit of t: adds its optical depth
// (log2 units) to depth and its depth-weighted mean colour to colour; (q, u) then its back.
void mvAdd@I@(vec3 a, vec3 d, vec2 r, float s1, float len, inout float q, inout float u,
  inout float depth, inout vec3 colour)
{
  vec2 sb = mvScaleBias[@I@];
  float q1 = clamp(s1, r.x, max(r.x, r.y));
  float u1 = texture(mvVolumeTex@T@, a + q1 * d).@C@ * sb.x + sb.y;
  vec4 t = texture(mvTableTex@I@, vec2(u, u1));
  float D = (q1 - q) * len * t.a;
  depth += D;
  colour += D * t.rgb;
  q = q1;
  u = u1;
}
//VTK::PreIntegration::MultiVolume::PerPort::End

//VTK::PreIntegration::MultiVolume::PerPortLit::Begin
uniform sampler3D mvVolumeTex@I@;
uniform sampler2D mvTableTex@I@;

// As mvStart and mvAdd above, for a port that shades or has a gradient opacity (its copy of
// the shading piece, names suffixed _@I@), each end also lit (l). L: the headlight direction
// of the ray in the port's dataset frame.
void mvStart@I@(vec3 a, vec3 d, vec2 r, vec3 L, out float q, out float u, out Lit_@I@ l)
{
  vec2 sb = mvScaleBias[@I@];
  q = r.x;
  vec3 p = a + q * d;
  u = texture(mvVolumeTex@T@, p).@C@ * sb.x + sb.y;
  l = shadeAt_@I@(p, L);
}

// Its mean colour lit at the part's two ends, 1/2 each (the single volume's
// AveragedLighting: K / alpha = (Mf + Mb) / 2 c + (Sf + Sb) / 2, at most 1), its optical
// depth times the mean gradient opacity of the two ends.
void mvAdd@I@(vec3 a, vec3 d, vec2 r, float s1, float len, vec3 L, inout float q,
  inout float u, inout Lit_@I@ l, inout float depth, inout vec3 colour)
{
  vec2 sb = mvScaleBias[@I@];
  float q1 = clamp(s1, r.x, max(r.x, r.y));
  vec3 p = a + q1 * d;
  float u1 = texture(mvVolumeTex@T@, p).@C@ * sb.x + sb.y;
  Lit_@I@ l1 = shadeAt_@I@(p, L);
  vec4 t = texture(mvTableTex@I@, vec2(u, u1));
  float D = (q1 - q) * len * t.a * 0.5 * (l.G + l1.G);
  depth += D;
  colour += D * clamp(0.5 * (l.M + l1.M) * t.rgb + 0.5 * (l.S + l1.S), 0.0, 1.0);
  q = q1;
  u = u1;
  l = l1;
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
  for (int i = 0; i < MULTI_VOLUME; ++i)
  {
    a[i] = (mvToTexture[i] * vec4(tcF, 1.0)).xyz;
    d[i] = (mvToTexture[i] * vec4(tcB, 1.0)).xyz - a[i];
    r[i] = mvClip(a[i], d[i], mvBoxLo[i], mvBoxHi[i]);
  }
//VTK::PreIntegration::MultiVolume::Lights
//VTK::PreIntegration::MultiVolume::Start
  // t runs over the whole slab: each sub-slab is 1 / SAMPLES_PER_SLAB of it.
  float perT = len * float(SAMPLES_PER_SLAB);
  vec4 acc = vec4(0.0);
  for (int j = 1; j <= SAMPLES_PER_SLAB; ++j)
  {
    float s1 = float(j) / float(SAMPLES_PER_SLAB);
    float depth = 0.0;
    vec3 colour = vec3(0.0);
//VTK::PreIntegration::MultiVolume::Add
    float alpha = 1.0 - exp2(-depth);
    acc += (1.0 - acc.a) * vec4(colour * (alpha / max(depth, 1e-30)), alpha);
  }
  return acc;
}
