// Blend-mode piece of the slice and entry passes' main() in vtkPreIntegratedVolumeMapper's
// fragment shader for several visible independent components or dependent RGBA
// (BLEND_MODE > 0, COMPONENTS or DEPENDENT: channelsAt, blendChannels and blendCombine
// from vtkPreIntegrationBlend{Components,Dependent}FS.glsl): the slab's contribution src
// = blendChannels(...) from the channels at tcF
// and, pre-integrated, at tcB (post-classification: the front sample over the whole slab,
// as VTK's ray caster takes one sample per step). Pre-integrated with SAMPLES_PER_SLAB > 1
// the slab is that many sub-slabs, combined by the mode's operation. Reads tcF, tcB, len;
// writes src. Knows nothing of the box or clipping.
  vec4 blendFront = channelsAt(tcF);
#ifdef PREINTEGRATED
  vec4 blendBack = channelsAt(tcB);
#else
  vec4 blendBack = blendFront;
#endif
#if SAMPLES_PER_SLAB > 1
  vec3 blendStep = (tcB - tcF) / float(SAMPLES_PER_SLAB);
  vec4 blendPrevious = blendFront;
  vec4 src = vec4(0.0);
  for (int i = 1; i <= SAMPLES_PER_SLAB; ++i)
  {
    vec4 blendNext = i == SAMPLES_PER_SLAB ? blendBack : channelsAt(tcF + float(i) * blendStep);
    vec4 part = blendChannels(blendPrevious, blendNext, len / float(SAMPLES_PER_SLAB));
#if BLEND_MODE <= 2
    src = blendCombine(src, part);
#else
    src += part;
#endif
    blendPrevious = blendNext;
  }
#else
  vec4 src = blendChannels(blendFront, blendBack, len);
#endif
