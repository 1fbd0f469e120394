//VTK::System::Dec
//VTK::PreIntegration::Defines

// Resolves vtkPreIntegratedVolumeMapper's float target in the blend modes (BLEND_MODE 1
// maximum, 2 minimum, 3 average, 4 additive intensity) and composites the result over the
// framebuffer (glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA)), as VTK 9.1's ray caster ends
// its rays: maximum and minimum classify the extreme scalar with the colour and the
// (uncorrected) scalar opacity; average and additive write an opaque grey, clamped to
// [0, 1]. A pixel no slab reached (or, average, no scalar in range) is left alone.
// COMPONENTS (2..4 channels, vtkPreIntegrationBlendComponentsFS.glsl): VTK 9.1's mix of
// the channels by the weights w_k: maximum and minimum sum w_k (c_k a_k, a_k) at each
// channel's extreme (not clamped here: the framebuffer clamps, as VTK's); average sums
// w_k times each channel's mean (2 channels; 3 and 4 come weighted, with one count), an
// opaque grey clamped to [0, 1]; additive as for one (the slabs weighted it).
// DEPENDENT (RGBA or LA, vtkPreIntegrationBlendDependentFS.glsl): maximum and minimum the
// selected sample's clamped colour and opacity; average and additive as for one.
// Knows nothing of slices.

in vec2 texCoord; // texel centres at the viewport's pixel centres
uniform sampler2D accumulation;
uniform sampler2D blendTex;
uniform float blendTexSize;
#ifdef COMPONENTS
uniform vec4 componentWeight; // w_k
#endif

//VTK::Output::Dec

void main()
{
  vec4 v = texture(accumulation, texCoord);
#if defined(DEPENDENT) && BLEND_MODE <= 2
  // Dependent RGBA: the selected sample (rgb, key); colour the clamped rgb, opacity
  // slot 0's function at the alpha.
  if (v.a < 0.5)
  {
    discard;
  }
#if BLEND_MODE == 1
  float s = v.a - 1.0;
#else
  float s = 2.0 - v.a;
#endif
  float u = clamp(s, 0.0, 1.0) * (blendTexSize - 1.0) / blendTexSize + 0.5 / blendTexSize;
  float a = texture(blendTex, vec2(u, DEPENDENT == 2 ? 0.125 : 0.25)).a; // (row 0)
  gl_FragData[0] = vec4(clamp(v.rgb, 0.0, 1.0) * a, a);
#elif defined(COMPONENTS) && BLEND_MODE <= 2
  if (v.r < 0.5)
  {
    discard;
  }
  vec4 mixed = vec4(0.0);
  for (int k = 0; k < COMPONENTS; ++k)
  {
#if BLEND_MODE == 1
    float s = v[k] - 1.0;
#else
    float s = 2.0 - v[k];
#endif
    float u = clamp(s, 0.0, 1.0) * (blendTexSize - 1.0) / blendTexSize + 0.5 / blendTexSize;
    vec4 c = texture(blendTex, vec2(u, (float(2 * k) + 0.5) / float(2 * COMPONENTS)));
    mixed += componentWeight[k] * vec4(c.rgb * c.a, c.a);
  }
  gl_FragData[0] = mixed;
#elif defined(COMPONENTS) && BLEND_MODE == 3 && COMPONENTS == 2
  if (!(v.g > 0.0) && !(v.a > 0.0))
  {
    discard;
  }
  float x = (v.g > 0.0 ? componentWeight.x * v.r / v.g : 0.0) +
    (v.a > 0.0 ? componentWeight.y * v.b / v.a : 0.0);
  gl_FragData[0] = vec4(vec3(clamp(x, 0.0, 1.0)), 1.0);
#elif BLEND_MODE == 1 || BLEND_MODE == 2
  if (v.r < 0.5)
  {
    discard;
  }
#if BLEND_MODE == 1
  float s = v.r - 1.0;
#else
  float s = 2.0 - v.r;
#endif
  float u = clamp(s, 0.0, 1.0) * (blendTexSize - 1.0) / blendTexSize + 0.5 / blendTexSize;
  vec4 c = texture(blendTex, vec2(u, 0.25));
  gl_FragData[0] = vec4(c.rgb * c.a, c.a);
#else
  if (!(v.g > 0.0))
  {
    discard;
  }
#if BLEND_MODE == 3
  float x = clamp(v.r / v.g, 0.0, 1.0);
#else
  float x = clamp(v.r, 0.0, 1.0);
#endif
  gl_FragData[0] = vec4(vec3(x), 1.0);
#endif
}
