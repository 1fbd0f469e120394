// Blend-mode piece of the slice and entry passes' main() in vtkPreIntegratedVolumeMapper's
// fragment shader for several visible independent components or dependent RGBA
// (BLEND_MODE > 0, COMPONENTS or DEPENDENT: channelsAt, blendChannels and blendCombine
// from vtkPreIntegrationBlend{Components,Dependent}FS.glsl): the slab's contribution src
// = blendChannels(...) from the channels at tcF
// and, pre-integrated, at tcB (post-classification: the front sample over the whole slab,
// as VTK's ray caster takes one sample per step). Pre-integrated with SAMPLES_PER_SLAB > 1
// the slab is that many sub-slabs, combined by the mode's operation. The isosurface of
// dependent components (BLEND_MODE 5: blendIsoChannels) needs both ends in either mode,
// and lights its hits with the ray's headlight. Reads tcF, tcB, dir, len; writes src. Knows nothing of the box or clipping.
  vec4 blendFront = channelsAt(tcF);
#if defined(PREINTEGRATED) || BLEND_MODE == 5
  vec4 blendBack = channelsAt(tcB);
#else
  vec4 blendBack = blendFront;
#endif
#if BLEND_MODE == 5 && defined(SHADE)
  vec3 blendHeadlight = headlightDirection(tcF, dir);
#else
  vec3 blendHeadlight = vec3(0.0);
#endif
#if SAMPLES_PER_SLAB > 1
  vec3 blendStep = (tcB - tcF) / float(SAMPLES_PER_SLAB);
  vec4 blendPrevious = blendFront;
  vec4 src = vec4(0.0);
  for (int i = 1; i <= SAMPLES_PER_SLAB; ++i)
  {
    vec3 blendAt = i == SAMPLES_PER_SLAB ? tcB : tcF + float(i) * blendStep;
    vec4 blendNext = i == SAMPLES_PER_SLAB ? blendBack : channelsAt(blendAt);
#if BLEND_MODE == 5
    vec4 part = len > 0.0 ? blendIsoChannels(blendPrevious, blendNext,
      tcF + float(i - 1) * blendStep, blendAt, blendHeadlight) : vec4(0.0);
    src += (1.0 - src.a) * part;
#else
    vec4 part = blendChannels(blendPrevious, blendNext, len / float(SAMPLES_PER_SLAB));
#if BLEND_MODE <= 2
    src = blendCombine(src, part);
#else
    src += part;
#endif
#endif
    blendPrevious = blendNext;
  }
#elif BLEND_MODE == 5
  vec4 src = len > 0.0 ? blendIsoChannels(blendFront, blendBack, tcF, tcB, blendHeadlight)
                       : vec4(0.0);
#else
  vec4 src = blendChannels(blendFront, blendBack, len);
#endif
