//VTK::System::Dec
//VTK::PreIntegration::Defines
#ifdef NEAR_BOUND
#extension GL_ARB_shader_stencil_export : require
#endif

// Fragment shader of vtkPreIntegratedVolumeMapper's empty-space bounds. Only slabs that
// meet a visible brick are shaded; per pixel, those lie between the nearest and the
// farthest point of the visible bricks' boundary surface on the pixel's ray.
//
// NEAR_BOUND (drawn with depth test LESS, stencil op REPLACE): the stencil gets the group
// of the slice in front of the first slice whose slab can reach the nearest surface
// point: slice m (plane z_m = sliceTop - (m + 1/2) d) spans [z_m - d, z_m], so
// m >= (sliceTop - z)/d - 3/2, and one less. That slice's slab lies wholly in front of
// the visible bricks (transparent): with back-sample reuse (slices drawn front to back)
// it hands the next slice its front sample.
// Slices of group g = floor(m / groupSize) are drawn with stencil test "g >= stored".
// Otherwise (the far bound, depth test GREATER): the depth of the point one slab (and a
// margin) behind the farthest surface point; slices are drawn with depth test LEQUAL.
// Keeping the slab behind the far point lets a slice that is shaded find its back
// sample's slice shaded too (back-sample reuse); that slice's slab is transparent.
// Knows nothing of the volume's scalars or the transfer function.

uniform float sliceTop;
uniform float sampleDistance;
uniform float groupSize;
uniform vec2 depthAB; // projection terms: clip z = A z + B (w = -z, or 1 when parallel)

in float zEye;

void main()
{
#ifdef NEAR_BOUND
  float m = ceil((sliceTop - zEye) / sampleDistance - 1.5 - 1e-3) - 1.0;
  gl_FragStencilRefARB = int(clamp(floor(max(m, 0.0) / groupSize), 0.0, 254.0));
#else
  float z = zEye - 1.01 * sampleDistance;
#ifdef PERSPECTIVE
  float ndc = (depthAB.x * z + depthAB.y) / -z;
#else
  float ndc = depthAB.x * z + depthAB.y;
#endif
  gl_FragDepth = clamp(0.5 * ndc + 0.5 + 1e-6, 0.0, 1.0);
#endif
}
