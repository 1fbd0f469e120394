// Shaded post-classification piece of the slice and entry passes' main() in
// vtkPreIntegratedVolumeMapper's fragment shader (PostClassification mode with SHADE or
// GRADIENT_OPACITY): as VTK's ray caster per sample, the opacity-corrected 1D transfer
// function at the front scalar, times the gradient opacity (after the correction), the
// colour lit at the front sample and clamped to [0, litClamp] (1; a lone component: w^2). Reads tcF, dir, uF and len;
// writes src. Needs the shading piece (shadeAt); knows nothing of the box or clipping.
#ifdef LABEL_MAP
  tableLayer = labelAt(tcF); // the sample's label's transfer function
#endif
  vec4 c = TABLE(vec2(uF, 0.5));
  Lit lF = shadeAt(tcF, headlightDirection(tcF, dir));
#ifdef LABEL_MAP
  lF.G = MASK_G(tcF, lF);
#endif
  float a = (1.0 - exp2(-len * c.a)) * lF.G;
  vec3 rgb = clamp(lF.M * c.rgb + lF.S, 0.0, litClamp);
  vec4 src = vec4(rgb * a, a);
#if defined(MASK) && !defined(LABEL_MAP)
  src *= maskAt(tcF); // VTK skips the sample where the mask is 0
#endif
