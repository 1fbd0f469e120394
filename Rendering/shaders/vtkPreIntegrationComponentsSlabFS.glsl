// Mixed independent components piece of the slice and entry passes' main() in
// vtkPreIntegratedVolumeMapper's fragment shader (COMPONENTS or DEPENDENT): the slab's
// colour src from every visible component (classifyComponents,
// vtkPreIntegrationComponentsFS.glsl / vtkPreIntegrationDependentFS.glsl), lit with
// SHADE or GRADIENT_OPACITY (classifyComponentsShaded, the *ShadedFS.glsl pieces).
// Reads tcF, tcB, len (and dir when lit); writes src.
#if defined(SHADE) || defined(GRADIENT_OPACITY)
  vec4 src = classifyComponentsShaded(tcF, tcB, len, headlightDirection(tcF, dir));
#else
  vec4 src = classifyComponents(tcF, tcB, len);
#endif
