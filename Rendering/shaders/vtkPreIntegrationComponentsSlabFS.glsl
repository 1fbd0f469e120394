// Mixed independent components piece of the slice and entry passes' main() in
// vtkPreIntegratedVolumeMapper's fragment shader (COMPONENTS): the slab's colour src from
// every visible component (classifyComponents, vtkPreIntegrationComponentsFS.glsl).
// Reads tcF, tcB, len; writes src.
  vec4 src = classifyComponents(tcF, tcB, len);
