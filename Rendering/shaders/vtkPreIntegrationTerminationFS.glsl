//VTK::System::Dec
//VTK::PreIntegration::Defines
#ifdef FETCH
#extension GL_EXT_shader_framebuffer_fetch : require
#extension GL_ARB_explicit_attrib_location : require
#endif
#ifdef COUNT
#extension GL_ARB_shader_image_load_store : require
#endif

// Early ray termination's mask pass of vtkPreIntegratedVolumeMapper: over the float
// accumulation target (premultiplied RGBA, slabs composited front to back), the pixels
// whose accumulated opacity has reached the threshold pass (and get the stencil value
// 255, drawn with colour writes off and the depth test failing: the stencil is the depth
// test's "fail" op); the others are discarded. The slices drawn after it test the
// stencil early, before their shader. Knows nothing of slices or transfer functions.
//
// FETCH (GL_EXT_shader_framebuffer_fetch): the target's colour is read in place, in the
// order of the draws, so the slices' queued work need not be finished first (llvmpipe
// would otherwise rasterize everything queued before this draw may sample the target).
// Otherwise it is sampled as a texture after a glTextureBarrier.
//
// COUNT: every marked pixel of the grid of one pixel in 8 x 8 also adds 1 to the 1 x 1
// counter image: the last mask of a frame estimates the fraction of its pixels that are
// opaque, so that the mapper can rest the masks where almost no ray ends. (A variant of
// its own: with the image access in it, every mask of llvmpipe's was slower.)

in vec2 texCoord; // texel centres at the viewport's pixel centres
#ifdef FETCH
layout(location = 0) inout vec4 accumulated; // premultiplied RGBA so far (not written)
#else
uniform sampler2D accumulation;
//VTK::Output::Dec
#endif
uniform float threshold; // EarlyRayTerminationThreshold (default 1 - 1/1024)
#ifdef COUNT
layout(r32ui) uniform coherent uimage2D marked; // the counter
#endif

void main()
{
#ifdef FETCH
  // (texCoord, in [0, 1], is read so that the quad's texture coordinate attribute, which
  // vtkOpenGLQuadHelper binds, stays in the program.)
  if (accumulated.a < threshold || texCoord.x < -1.0)
#else
  if (texture(accumulation, texCoord).a < threshold)
#endif
  {
    discard;
  }
#ifdef COUNT
  // (One pixel in 8 x 8 is counted: atomics on one address are slow on llvmpipe.)
  if (all(equal(ivec2(gl_FragCoord.xy) & 7, ivec2(0))))
  {
    imageAtomicAdd(marked, ivec2(0), 1u);
  }
#endif
#ifndef FETCH
  gl_FragData[0] = vec4(0.0);
#endif
}
