//VTK::System::Dec
//VTK::PreIntegration::Defines

// Resolves vtkPreIntegratedVolumeMapper's float target in the blend modes (BLEND_MODE 1
// maximum, 2 minimum, 3 average, 4 additive intensity) and composites the result over the
// framebuffer (glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA)), as VTK 9.1's ray caster ends
// its rays: maximum and minimum classify the extreme scalar with the colour and the
// (uncorrected) scalar opacity; average and additive write an opaque grey, clamped to
// [0, 1]. A pixel no slab reached (or, average, no scalar in range) is left alone.
// Knows nothing of slices.

in vec2 texCoord; // texel centres at the viewport's pixel centres
uniform sampler2D accumulation;
uniform sampler2D blendTex;
uniform float blendTexSize;

//VTK::Output::Dec

void main()
{
  vec4 v = texture(accumulation, texCoord);
#if BLEND_MODE == 1 || BLEND_MODE == 2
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
