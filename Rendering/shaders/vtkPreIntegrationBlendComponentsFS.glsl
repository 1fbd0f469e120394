// Blend-mode piece of vtkPreIntegratedVolumeMapper's fragment shader for several visible
// independent components (declarations; BLEND_MODE 1 maximum, 2 minimum, 3 average,
// 4 additive intensity; COMPONENTS = 2..4 channels of volumeTex): channelsAt,
// blendCombine and blendChannels, what one
// slab adds to the float target per channel, by VTK 9.1's per-component rules
// (vtkVolumeShaderComposer.h: l_maxValue[i], l_minValue[i], l_avgValue[i] with
// l_numSamples[i], l_sumValue[i]). Channel k's scalar s_k is VTK's normalized scalar of
// its component over that component's range. Knows nothing of how the slab was found, of
// the box or of clipping; the final mix of the channels is
// vtkPreIntegrationBlendResolveFS.glsl's.
//
// Target (GL_MAX for 1, 2; GL_FUNC_ADD for 3, 4):
//   1: 1 + max s_k per channel; 2: 2 - min s_k (0 is left for "no slab");
//   3, 2 channels: (sum of a_0 s_0, samples of channel 0 in range, the same for 1);
//   3, 3 or 4 channels (every channel's range in AverageIPScalarRange, so one count):
//      (sum over k of w_k a_k s_k, samples, -, -);
//   4: (sum over k of w_k (d / u_k) a_k s_k, 1, -, -).
// blendTex (N x 2 COMPONENTS): rows 2k (colour, opacity) of component k's functions at
// s; 2k + 1 (G_k(s), a_k(s) s), G_k the integral of a_k(x) x over [0, s].
uniform sampler2D blendTex;
uniform float blendTexSize;   // N
uniform vec4 componentScale;  // s_k = texel_k * scale_k + bias_k
uniform vec4 componentBias;
uniform vec4 componentFactor; // additive: w_k d / u_k; average of 3, 4 channels: w_k
uniform vec4 averageLow;      // AverageIPScalarRange as each channel's s
uniform vec4 averageHigh;

float blendCoord(float s)
{
  return clamp(s, 0.0, 1.0) * (blendTexSize - 1.0) / blendTexSize + 0.5 / blendTexSize;
}

float blendRow(int k, int row)
{
  return (float(2 * k + row) + 0.5) / float(2 * COMPONENTS);
}

// The mean of a_k(s) s over [s0, s1] (exact on a linear slab up to the table's sampling).
float meanOpacityScalar(int k, float s0, float s1)
{
  float row = blendRow(k, 1);
  if (abs(s1 - s0) < 1e-3)
  {
    return texture(blendTex, vec2(blendCoord(0.5 * (s0 + s1)), row)).g;
  }
  float g0 = texture(blendTex, vec2(blendCoord(s0), row)).r;
  float g1 = texture(blendTex, vec2(blendCoord(s1), row)).r;
  return (g1 - g0) / (s1 - s0);
}

vec4 channelsAt(vec3 tc)
{
  return texture(volumeTex, tc) * componentScale + componentBias;
}

#if BLEND_MODE == 3 && COMPONENTS <= 2
// Channel k's part of the linear slab sF..sB whose scalar is in its average range (cut
// exactly), as (its sum of a s, its length), per slab length.
vec2 averagePart(int k, float sF, float sB)
{
  float ds = sB - sF;
  float t0 = 0.0;
  float t1 = 0.0;
  if (abs(ds) < 1e-7)
  {
    t1 = (sF >= averageLow[k] && sF <= averageHigh[k]) ? 1.0 : 0.0;
  }
  else
  {
    float ta = (averageLow[k] - sF) / ds;
    float tb = (averageHigh[k] - sF) / ds;
    t0 = max(min(ta, tb), 0.0);
    t1 = min(max(ta, tb), 1.0);
  }
  float frac = max(t1 - t0, 0.0);
  float mean = frac > 0.0 ? meanOpacityScalar(k, sF + t0 * ds, sF + t1 * ds) : 0.0;
  return vec2(frac * mean, frac);
}
#endif

// The slab from the channels' scalars sF to sB (linear between them), len slabs of d.
vec4 blendChannels(vec4 sF, vec4 sB, float len)
{
  if (!(len > 0.0))
  {
    return vec4(0.0); // behind opaque geometry, or cut to nothing
  }
#if BLEND_MODE == 1
  return 1.0 + clamp(max(sF, sB), 0.0, 1.0);
#elif BLEND_MODE == 2
  return 2.0 - clamp(min(sF, sB), 0.0, 1.0);
#elif BLEND_MODE == 3 && COMPONENTS <= 2
  return len * vec4(averagePart(0, sF.x, sB.x), averagePart(1, sF.y, sB.y));
#else
  float sum = 0.0;
  for (int k = 0; k < COMPONENTS; ++k)
  {
    sum += componentFactor[k] * meanOpacityScalar(k, sF[k], sB[k]);
  }
#if BLEND_MODE == 3
  return vec4(len * sum, len, 0.0, 0.0);
#else
  return vec4(len * sum, 1.0, 0.0, 0.0);
#endif
#endif
}

// Two parts of a slab (maximum and minimum: the encoded extremes per channel).
vec4 blendCombine(vec4 front, vec4 back)
{
  return max(front, back);
}
