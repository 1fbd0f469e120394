// Shaded mixed independent components piece of vtkPreIntegratedVolumeMapper's fragment
// shader (declarations, COMPONENTS with SHADE or GRADIENT_OPACITY; after
// vtkPreIntegrationComponentsFS.glsl and the shading piece): classifyComponentsShaded,
// every visible component's slab lit with its own gradient, material and gradient
// opacity before VTK 9.1's mix (shared/MULTICOMPONENT.md 1.3). Knows nothing of how the
// slab was found nor of the box, opaque depth or clipping planes.
//
// Component k's gradient is its own channel's (gradientTex for the first visible one,
// gradientTex1..3 for the others: vtkPreIntegrationGradientTexture of that channel, in
// units of a quarter of its range), its material componentMaterial[k], its gradient
// opacity its own function (row componentGradientOpacityRow[k] of the gradient opacity
// table; a component without one has a row of ones). Each component's sub-slab is lit as
// one scalar's (vtkPreIntegrationPreIntegratedShadedFS.glsl, the ends weighted 1/2 each;
// the gradient opacity scales its optical depth by the mean of G at the ends), with the
// weight folded in as in its table: the table's colour is w^2 c and the material's
// specular coefficient w^2 ks (vtkPreIntegrationComponents), and the lit colour is clamped
// to w^2 alpha (VTK clamps each sample's lit colour to 1 before it weighs it by w a). The lit slabs are then mixed as the unlit ones
// (A = sum w^2 a^2 / sum w^2 a, rgb = sum C). Post-classification: the front sample's,
// the gradient opacity after the opacity correction (as VTK).

#if COMPONENTS > 1 && !defined(NEAREST_GRADIENT)
uniform sampler3D gradientTex1;
#endif
#if COMPONENTS > 2 && !defined(NEAREST_GRADIENT)
uniform sampler3D gradientTex2;
#endif
#if COMPONENTS > 3 && !defined(NEAREST_GRADIENT)
uniform sampler3D gradientTex3;
#endif
uniform vec4 componentGradientOpacityRow; // y coordinate of component k's row
#ifdef SHADE
uniform vec4 componentMaterial[COMPONENTS]; // ka, kd, ks, specular power of component k
#define COMPONENT_MATERIAL(k) componentMaterial[k]
#else
#define COMPONENT_MATERIAL(k) vec4(0.0)
#endif

// The lighting terms of every visible component at tc (L: the headlight).
void shadeComponents(vec3 tc, vec3 L, out Lit l[COMPONENTS])
{
#ifdef NEAREST_GRADIENT
  vec3 g[4]; // (VTK's nearest differences, every channel from the same 6 fetches)
  nearestGradients(tc, g);
#else
  vec3 g[4];
  g[0] = texture(gradientTex, tc).xyz;
#if COMPONENTS > 1
  g[1] = texture(gradientTex1, tc).xyz;
#endif
#if COMPONENTS > 2
  g[2] = texture(gradientTex2, tc).xyz;
#endif
#if COMPONENTS > 3
  g[3] = texture(gradientTex3, tc).xyz;
#endif
#endif
  l[0] = shadeGradient(tc, g[0], COMPONENT_MATERIAL(0), componentGradientOpacityRow.x, L);
#if COMPONENTS > 1
  l[1] = shadeGradient(tc, g[1], COMPONENT_MATERIAL(1), componentGradientOpacityRow.y, L);
#endif
#if COMPONENTS > 2
  l[2] = shadeGradient(tc, g[2], COMPONENT_MATERIAL(2), componentGradientOpacityRow.z, L);
#endif
#if COMPONENTS > 3
  l[3] = shadeGradient(tc, g[3], COMPONENT_MATERIAL(3), componentGradientOpacityRow.w, L);
#endif
}

// One component's slab from u0 (lit f) to u1 (lit b), len table slabs long, weight
// squared w2, as premultiplied RGBA.
vec4 componentSlabShaded(sampler2D table, float u0, float u1, float len, float w2, Lit f, Lit b)
{
#if defined(PREINTEGRATED) && defined(NEAREST)
  // Two homogeneous parts, each lit at its end (as classifySlabShaded).
  vec4 t0 = texture(table, vec2(u0, u0));
  vec4 t1 = texture(table, vec2(u1, u1));
  float a0 = 1.0 - exp2(-nearestFront * len * f.G * t0.a);
  float a1 = 1.0 - exp2(-(1.0 - nearestFront) * len * b.G * t1.a);
  vec3 K0 = (f.M * t0.rgb + f.S) * a0;
  vec3 K1 = (b.M * t1.rgb + b.S) * a1;
  return vec4(clamp(K0, 0.0, w2 * a0), a0) + (1.0 - a0) * vec4(clamp(K1, 0.0, w2 * a1), a1);
#elif defined(PREINTEGRATED)
  vec4 t = texture(table, vec2(u0, u1));
  float ta = 1.0 - exp2(-len * 0.5 * (f.G + b.G) * t.a);
  vec3 C = t.rgb * ta;
  vec3 K = 0.5 * ((f.M + b.M) * C + (f.S + b.S) * ta);
  return vec4(clamp(K, 0.0, w2 * ta), ta);
#else
  vec4 t = texture(table, vec2(u0, 0.5));
  float a = (1.0 - exp2(-len * t.a)) * f.G;
  return vec4(clamp(f.M * t.rgb + f.S, 0.0, w2) * a, a);
#endif
}

// Adds one component's lit slab to the mix's sums.
void addComponentShaded(sampler2D table, float u0, float u1, float len, float w2, Lit f,
  Lit b, inout vec3 rgb, inout float den, inout float num)
{
  vec4 c = componentSlabShaded(table, u0, u1, len, w2, f, b);
  rgb += c.rgb;
  den += w2 * c.a;
  num += w2 * c.a * c.a;
}

// VTK's mix of the visible components' lit slabs.
vec4 mixComponentsShaded(vec4 u0, vec4 u1, float len, Lit f[COMPONENTS], Lit b[COMPONENTS])
{
  vec3 rgb = vec3(0.0);
  float den = 0.0;
  float num = 0.0;
  addComponentShaded(tableTex, u0.x, u1.x, len, componentWeight2.x, f[0], b[0], rgb, den, num);
#if COMPONENTS > 1
  addComponentShaded(tableTex1, u0.y, u1.y, len, componentWeight2.y, f[1], b[1], rgb, den, num);
#endif
#if COMPONENTS > 2
  addComponentShaded(tableTex2, u0.z, u1.z, len, componentWeight2.z, f[2], b[2], rgb, den, num);
#endif
#if COMPONENTS > 3
  addComponentShaded(tableTex3, u0.w, u1.w, len, componentWeight2.w, f[3], b[3], rgb, den, num);
#endif
  return vec4(rgb, den > 0.0 ? num / den : 0.0);
}

// The slab from tcF to tcB, len table slabs long, lit (L: the headlight):
// SAMPLES_PER_SLAB sub-slabs, each mixed, composited front to back.
vec4 classifyComponentsShaded(vec3 tcF, vec3 tcB, float len, vec3 L)
{
  vec4 uPrev = componentsAt(tcF);
  Lit lPrev[COMPONENTS];
  shadeComponents(tcF, L, lPrev);
#ifndef PREINTEGRATED
  return mixComponentsShaded(uPrev, uPrev, len, lPrev, lPrev); // (the front sample's)
#elif SAMPLES_PER_SLAB > 1
  vec3 subStep = (tcB - tcF) / float(SAMPLES_PER_SLAB);
  vec4 acc = vec4(0.0);
  for (int i = 1; i <= SAMPLES_PER_SLAB; ++i)
  {
    vec3 tcNext = tcF + float(i) * subStep;
    vec4 uNext = componentsAt(tcNext);
    Lit lNext[COMPONENTS];
    shadeComponents(tcNext, L, lNext);
    NEAREST_SPLIT(tcNext - subStep, tcNext);
    acc += (1.0 - acc.a) * mixComponentsShaded(uPrev, uNext, len, lPrev, lNext);
    uPrev = uNext;
    lPrev = lNext;
  }
  return acc;
#else
  Lit lNext[COMPONENTS];
  shadeComponents(tcB, L, lNext);
  NEAREST_SPLIT(tcF, tcB);
  return mixComponentsShaded(uPrev, componentsAt(tcB), len, lPrev, lNext);
#endif
}
