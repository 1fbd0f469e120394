// Empty-space piece of vtkPreIntegratedVolumeMapper's fragment shader, added to the
// slice pass when the empty-space bounds are in the depth/stencil attachment: the
// depth/stencil test runs before the shader (llvmpipe would run it after, with
// framebuffer fetch), so that rejected fragments cost no texture fetch. Knows nothing
// of the slab arithmetic. Inserted among the extensions, before any declaration.
#extension GL_ARB_shader_image_load_store : require
layout(early_fragment_tests) in;
