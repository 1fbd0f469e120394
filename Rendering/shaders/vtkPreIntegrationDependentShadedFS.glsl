// Shaded dependent components piece of vtkPreIntegratedVolumeMapper's fragment shader
// (declarations, DEPENDENT with SHADE or GRADIENT_OPACITY; after
// vtkPreIntegrationDependentFS.glsl and the shading piece): classifyComponentsShaded, a
// dependent (LA, RGBA) slab lit by VTK 9.1's rules (shared/MULTICOMPONENT.md 2.1, 2.2):
// the gradient of component 0 (the colour channel, not the opacity channel the VTK
// header names; built against VTK 9.4 or later, RGBA's alpha, as that VTK: gradientTex
// holds whichever), the material of slot 0 (material), slot 0's gradient
// opacity over a quarter of the last component's range. Knows nothing of how the slab
// was found nor of the box, opaque depth or clipping planes.
//
// Pre-integrated: the slab's emission splits into its front-weighted part f (the
// opacity table's fractions, which already weigh the colours at the ends) lit at the
// front, and 1 - f lit at the back:
//   K = alpha (f (Mf c_f + Sf) + (1 - f) (Mb c_b + Sb)), clamped to K <= alpha;
// the gradient opacity scales the optical depth by the mean of G at the ends.
// Post-classification: the front sample's, G after the opacity correction (as VTK).

// The slab from f (lit lf) to b (lit lb), len table slabs long, as premultiplied RGBA.
vec4 dependentSlabShaded(Channels f, Channels b, float len, Lit lf, Lit lb)
{
#if defined(PREINTEGRATED) && defined(NEAREST)
  // Two homogeneous parts, each with its end's colour and lighting.
  float a0 = 1.0 - exp2(-nearestFront * len * lf.G * texture(tableTex, vec2(f.u, f.u)).a);
  float a1 = 1.0 - exp2(-(1.0 - nearestFront) * len * lb.G * texture(tableTex, vec2(b.u, b.u)).a);
  vec3 K0 = (lf.M * f.c + lf.S) * a0;
  vec3 K1 = (lb.M * b.c + lb.S) * a1;
  return vec4(clamp(K0, 0.0, a0), a0) + (1.0 - a0) * vec4(clamp(K1, 0.0, a1), a1);
#elif defined(PREINTEGRATED)
  float a = 1.0 - exp2(-len * 0.5 * (lf.G + lb.G) * texture(tableTex, vec2(f.u, b.u)).a);
  float front = texture(fractionTex, vec2(f.u, b.u)).a;
  vec3 K = a * (front * (lf.M * f.c + lf.S) + (1.0 - front) * (lb.M * b.c + lb.S));
  return vec4(clamp(K, 0.0, a), a);
#else
  float a = (1.0 - exp2(-len * texture(tableTex, vec2(f.u, 0.5)).a)) * lf.G;
  return vec4(clamp(lf.M * f.c + lf.S, 0.0, 1.0) * a, a);
#endif
}

// The slab from tcF to tcB, lit (L: the headlight): SAMPLES_PER_SLAB sub-slabs,
// composited front to back.
vec4 classifyComponentsShaded(vec3 tcF, vec3 tcB, float len, vec3 L)
{
  Channels prev = channelsAt(tcF);
  Lit lPrev = shadeAt(tcF, L);
#ifndef PREINTEGRATED
  return dependentSlabShaded(prev, prev, len, lPrev, lPrev); // (the front sample's)
#elif SAMPLES_PER_SLAB > 1
  vec3 subStep = (tcB - tcF) / float(SAMPLES_PER_SLAB);
  vec4 acc = vec4(0.0);
  for (int i = 1; i <= SAMPLES_PER_SLAB; ++i)
  {
    vec3 tcNext = tcF + float(i) * subStep;
    Channels next = channelsAt(tcNext);
    Lit lNext = shadeAt(tcNext, L);
    NEAREST_SPLIT(tcNext - subStep, tcNext);
    acc += (1.0 - acc.a) * dependentSlabShaded(prev, next, len, lPrev, lNext);
    prev = next;
    lPrev = lNext;
  }
  return acc;
#else
  NEAREST_SPLIT(tcF, tcB);
  return dependentSlabShaded(prev, channelsAt(tcB), len, lPrev, shadeAt(tcB, L));
#endif
}
