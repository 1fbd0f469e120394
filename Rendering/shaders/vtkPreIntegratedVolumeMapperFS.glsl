//VTK::System::Dec
//VTK::PreIntegration::Defines
#if defined(REUSE_BACK_SAMPLES) || defined(REUSE_ENTRY)
#extension GL_EXT_shader_framebuffer_fetch : require
#extension GL_ARB_explicit_attrib_location : require
#endif
//VTK::PreIntegration::EarlyTests::Dec

// Fragment shader of vtkPreIntegratedVolumeMapper: one slab per fragment, from the
// fragment (front) to the next slice plane along the viewing ray (back), shortened where
// the ray leaves the box, meets opaque geometry or a clipping plane, then classified by
// the pre-integration table (PREINTEGRATED) or by the opacity-corrected 1D transfer
// function at the front sample (post-classification). Output is premultiplied RGBA for
// glBlendFunc(GL_ONE_MINUS_DST_ALPHA, GL_ONE), slices drawn front to back (the "under"
// operator, which early ray termination needs: see vtkPreIntegrationTerminationFS).
//
// Defines: SLICE_PASS (else the entry pass: the slab from the box's entry point to the
// first slice plane behind it), PERSPECTIVE, PREINTEGRATED, OPAQUE_DEPTH (the renderer
// has other props: end slabs at the depth buffer), NUMBER_OF_CLIP_PLANES,
// REUSE_BACK_SAMPLES (slice pass, pre-integrated, GL_EXT_shader_framebuffer_fetch, no
// clipping planes): the front sample of slice m at a pixel is the back sample of slice
// m - 1 (drawn just before, nearer; for the first slice the entry pass's, REUSE_ENTRY)
// at the same pixel, kept with its slice index in a second colour attachment, so the
// volume texture is read once per fragment. A slab cut by the box or opaque geometry is
// left to the exit pass (EXIT_PASS, drawn last over the box's far faces: the slab from
// the last plane in front of the ray's exit, or of the opaque surface, to that point).
// Blending is done here, on the fetched colour.
// (Without a branch: llvmpipe runs both sides of a branch for every fragment.)
// Lengths are in eye (= world) units: ScalarOpacityUnitDistance is a world distance.
// OWNED_ENTRY (a brick of a volume in bricks): the entry pass keeps the fragments whose
// entry point lies in the brick's part [ownLo, ownHi) of the box.
// EARLY_TESTS (slices with empty-space bounds or early ray termination's stencil): the
// early-tests piece (vtkPreIntegrationEarlyTestsFS.glsl) is inserted with the extensions.
//
// This is the common part; the mapper inserts the pieces each variant adds at the
// PreIntegration tags: the pre-integrated classification (classifySlab and its use in
// main, vtkPreIntegrationPreIntegrated*FS.glsl) or the post-classification one
// (vtkPreIntegrationPostClassificationFS.glsl), shaded or with a gradient opacity
// (SHADE, GRADIENT_OPACITY: vtkPreIntegrationShadingFS.glsl and the *ShadedFS.glsl
// classification pieces), the clipping planes
// (vtkPreIntegrationClipPlanesFS.glsl) and the exit pass's main
// (vtkPreIntegrationExitPassFS.glsl); in the blend modes (BLEND_MODE) the blend pieces
// (vtkPreIntegrationBlend*FS.glsl) instead of the classification; with CROPPING the
// cropping pieces (vtkPreIntegrationCropping*FS.glsl) around the classification. MASK: a
// binary mask (maskAt), which the classification pieces apply; with LABEL_MAP a label map
// (labelAt: the voxel's layer of labelTableTex, the tables of its label, 0 unlabelled),
// the table read (TABLE) from layer tableLayer.
// This part knows no transfer-function math.

uniform sampler3D volumeTex;
uniform sampler2D tableTex;    // N x N (front, back) or N x 1: mean colour, -log2(1 - alpha)
#ifdef OPAQUE_DEPTH
uniform sampler2D depthTex;    // the opaque geometry's window depth in the viewport
#endif
#if defined(LABEL_MAP) || (defined(NEAREST) && defined(PREINTEGRATED))
// Where the segment from tc0 to tc1 crosses a texel face of a texture of size texels per
// axis, per axis as the fraction of the way (2: none; a (sub-)slab of at most a voxel
// crosses at most one face per axis): nearest filtering changes value there.
vec3 faceCrossings(vec3 tc0, vec3 tc1, vec3 size)
{
  vec3 p0 = tc0 * size;
  vec3 d = (tc1 - tc0) * size;
  vec3 i0 = floor(p0);
  vec3 i1 = floor(p0 + d);
  vec3 t = vec3(2.0);
  for (int k = 0; k < 3; ++k)
  {
    t[k] = i0[k] != i1[k] ? clamp((i0[k] + (d[k] > 0.0 ? 1.0 : 0.0) - p0[k]) / d[k], 0.0, 1.0)
                          : 2.0;
  }
  return t;
}
#endif

#if defined(SMOOTH_LABELS) || defined(SMOOTH_MASK)
// The label with the largest trilinear weight among tex's 8 texels (size per axis) around tc: always a
// label that is there, and the boundary between two where their weights are equal (a
// smooth surface, not nearest interpolation's staircase). Texel values (times scale and
// rounded, where scale > 0) are compared exactly (texelFetch, no filtering).
float smoothPick(sampler3D tex, vec3 size, vec3 tc, float scale)
{
  vec3 p = tc * size - 0.5;
  vec3 b = floor(p);
  vec3 f = p - b;
  ivec3 hi = ivec3(size) - 1;
  float label[8];
  float weight[8];
  for (int k = 0; k < 8; ++k)
  {
    ivec3 o = ivec3(k & 1, (k >> 1) & 1, (k >> 2) & 1);
    float v = texelFetch(tex, clamp(ivec3(b) + o, ivec3(0), hi), 0).r;
    label[k] = scale > 0.0 ? floor(v * scale + 0.5) : v;
    vec3 w = mix(1.0 - f, f, vec3(o));
    weight[k] = w.x * w.y * w.z;
  }
  float best = label[0];
  float bestWeight = -1.0;
  for (int a = 0; a < 8; ++a)
  {
    float sum = 0.0;
    for (int c = 0; c < 8; ++c)
    {
      sum += label[c] == label[a] ? weight[c] : 0.0;
    }
    if (sum > bestWeight)
    {
      bestWeight = sum;
      best = label[a];
    }
  }
  return best;
}
#endif

#ifdef MASK
uniform sampler3D maskTex;     // a binary mask: 1 where set (nearest filtering)
#ifdef LABEL_MAP
uniform sampler2D labelTableTex; // layer k (stacked along t): the table of layer k's voxels
float tableLayer = 0.0;        // the layer TABLE reads
float labelLayers()
{
  ivec2 size = textureSize(labelTableTex, 0); // N x N layers, or N x layers
#ifdef PREINTEGRATED
  return float(size.y / size.x);
#else
  return float(size.y);
#endif
}
float labelAt(vec3 tc)         // (the mask holds layer / 255)
{
#ifdef SMOOTH_MASK
  return smoothPick(maskTex, vec3(textureSize(maskTex, 0)), tc, 255.0); // (SmoothLabelsOn: the layer of the largest weight)
#else
  return floor(texture(maskTex, tc).r * 255.0 + 0.5);
#endif
}
#define TABLE(uv) texture(labelTableTex, vec2((uv).x, ((uv).y + tableLayer) / labelLayers()))
// The fraction of the way from tc0 (label l0) to tc1 where the label first changes: the
// mask is read with nearest filtering, so at a texel boundary, and a (sub-)slab of at most
// a voxel crosses at most one per axis; each candidate is tested in the middle of the
// part after it.
float labelChange(vec3 tc0, vec3 tc1, float l0)
{
#ifdef SMOOTH_MASK
  // Smooth labels change between texel faces: three bisection steps (an eighth of the
  // part, at most a sixteenth of a voxel off at two samples per voxel).
  float lo = 0.0;
  float hi = 1.0;
  for (int i = 0; i < 3; ++i)
  {
    float m = 0.5 * (lo + hi);
    if (labelAt(mix(tc0, tc1, m)) == l0)
    {
      lo = m;
    }
    else
    {
      hi = m;
    }
  }
  return 0.5 * (lo + hi);
#else
  vec3 t = faceCrossings(tc0, tc1, vec3(textureSize(maskTex, 0)));
  float a = min(t.x, min(t.y, t.z));
  float c = max(t.x, max(t.y, t.z));
  float b = t.x + t.y + t.z - a - c;
  c = c > 1.5 ? 1.0 : c;
  b = b > 1.5 ? 1.0 : b;
  if (a > 1.5)
  {
    return 0.5; // (no boundary found: the midpoint)
  }
  if (labelAt(mix(tc0, tc1, 0.5 * (a + b))) != l0 || b >= 1.0)
  {
    return a;
  }
  return labelAt(mix(tc0, tc1, 0.5 * (b + c))) != l0 || c >= 1.0 ? b : c;
#endif
}
#ifdef LABEL_GRADIENT_OPACITY
uniform sampler2D labelGradientOpacityTex; // row k: layer k's G (vtkPreIntegrationLabelMap)
#endif
// The gradient opacity factor at a sample of layer layer whose main G is G, its gradient at
// W in a gradient opacity table: VTK applies the main gradient opacity to the unlabelled
// voxels only, and a labelled voxel's label's (LABEL_GRADIENT_OPACITY; else none).
float labelG(float layer, float G, float W)
{
#ifdef LABEL_GRADIENT_OPACITY
  float rows = float(textureSize(labelGradientOpacityTex, 0).y);
  return layer > 0.5 ? texture(labelGradientOpacityTex, vec2(W, (layer + 0.5) / rows)).r : G;
#else
  return layer > 0.5 ? 1.0 : G;
#endif
}
// The G of the lighting terms l (shadeAt's) at tc, as the mask makes it.
#define MASK_G(tc, l) labelG(labelAt(tc), (l).G, (l).W)
#else
float maskAt(vec3 tc)
{
  return texture(maskTex, tc).r > 0.5 ? 1.0 : 0.0;
}
#define MASK_G(tc, l) ((l).G * maskAt(tc))
#endif
#endif
#ifndef TABLE
#define TABLE(uv) texture(tableTex, uv)
#endif
uniform vec2 scalarScaleBias;  // table coordinate = texel value * x + y
uniform vec3 boxLo;            // the box in texture coordinates
uniform vec3 boxHi;
uniform vec2 viewportOrigin;
uniform vec2 depthToEye;       // projection terms A, B: window depth -> eye z
uniform float sampleDistance;  // slice spacing d (eye units)
#ifndef SLICE_PASS
uniform mat4 eyeToTexture;
uniform float sliceTop;        // slice planes are z = sliceTop - (m + 1/2) d
#endif
#ifdef EXIT_PASS
uniform float boxEpsilon;      // tolerance of the box test, texture coordinates
#endif
#ifdef OWNED_ENTRY
uniform vec3 ownLo;            // a brick's part of the entry surface, texture coordinates
uniform vec3 ownHi;
#endif
#if NUMBER_OF_CLIP_PLANES > 0
uniform vec4 clipPlanes[NUMBER_OF_CLIP_PLANES]; // texture coordinates, kept where >= 0
#endif

#ifdef SMOOTH_LABELS
uniform vec3 volumeSize;       // texels per axis (SMOOTH_LABELS)

// The input's label at tc (smoothPick of its texel values).
float smoothLabel(vec3 tc)
{
  return smoothPick(volumeTex, volumeSize, tc, 0.0);
}

#if defined(SHADE) || defined(GRADIENT_OPACITY)
uniform vec3 occupancyScale;   // 2 h_k a / s_k (vtkPreIntegrationShading)

float isLabel(ivec3 i, ivec3 hi, float l)
{
  return texelFetch(volumeTex, clamp(i, ivec3(0), hi), 0).r == l ? 1.0 : 0.0;
}

// The gradient of label l's occupancy (the trilinear interpolation of its indicator) at
// tc, in the gradient texture's units for a scalar that is the data range where the label
// is and 0 elsewhere: the central difference over one texel per axis of the interpolated
// occupancy (the interpolated central differences, as the gradient texture's), from the
// 32 texels it reads (the 8 around tc, 8 beyond them along each axis).
vec3 occupancyGradient(vec3 tc, float l)
{
  vec3 p = tc * volumeSize - 0.5;
  vec3 b = floor(p);
  vec3 f = p - b;
  ivec3 ib = ivec3(b);
  ivec3 hi = ivec3(volumeSize) - 1;
  float c[8];
  for (int k = 0; k < 8; ++k)
  {
    c[k] = isLabel(ib + ivec3(k & 1, (k >> 1) & 1, (k >> 2) & 1), hi, l);
  }
  vec3 g = vec3(0.0);
  for (int a = 0; a < 3; ++a)
  {
    ivec3 e = ivec3(0);
    e[a] = 1;
    int u = (a + 1) % 3;
    int v = (a + 2) % 3;
    for (int j = 0; j < 4; ++j) // the four lines along axis a through the 8 texels
    {
      ivec3 o = ivec3(0);
      o[u] = j & 1;
      o[v] = j >> 1;
      int k0 = o.x + 2 * o.y + 4 * o.z;
      int k1 = k0 + (1 << a);
      float w = (o[u] == 1 ? f[u] : 1.0 - f[u]) * (o[v] == 1 ? f[v] : 1.0 - f[v]);
      float before = isLabel(ib + o - e, hi, l);
      float after = isLabel(ib + o + 2 * e, hi, l);
      // occupancy(p + e) - occupancy(p - e) on this line
      g[a] += w * ((1.0 - f[a]) * (c[k1] - before) + f[a] * (after - c[k0]));
    }
  }
  return g * occupancyScale;
}
#endif
#endif

// The scalar at tc as a table coordinate (SMOOTH_LABELS: the label smoothLabel picks).
float scalarAt(vec3 tc)
{
#ifdef SMOOTH_LABELS
  return smoothLabel(tc) * scalarScaleBias.x + scalarScaleBias.y;
#else
  return texture(volumeTex, tc).r * scalarScaleBias.x + scalarScaleBias.y;
#endif
}

#if defined(NEAREST) && defined(PREINTEGRATED)
// Nearest interpolation: a (sub-)slab is its front value up to where the ray leaves the
// front texel and its back value after (NEAREST_SPLIT sets nearestFront, the front part,
// before each one). One face crossed (the common case: a (sub-)slab is at most a voxel
// long) is exact; two or three (near a texel's edge or corner) split midway between the
// first and the last. Smooth labels change elsewhere than on faces: halves.
float nearestFront = 0.5;
void setNearestSplit(vec3 tc0, vec3 tc1)
{
#ifdef SMOOTH_LABELS
  nearestFront = 0.5;
#else
  vec3 t = faceCrossings(tc0, tc1, vec3(textureSize(volumeTex, 0)));
  float first = min(t.x, min(t.y, t.z));
  vec3 crossed = mix(t, vec3(-1.0), greaterThan(t, vec3(1.5)));
  float last = max(crossed.x, max(crossed.y, crossed.z));
  nearestFront = first > 1.5 ? 0.5 : 0.5 * (first + last);
#endif
}
#define NEAREST_SPLIT(tc0, tc1) setNearestSplit(tc0, tc1)
#else
#define NEAREST_SPLIT(tc0, tc1)
#endif


in vec3 tcFront;
#ifdef SLICE_PASS
in vec3 tcBack;
#endif
#ifdef REUSE_BACK_SAMPLES
flat in float sliceIndex;
#endif
#if defined(REUSE_BACK_SAMPLES) || defined(REUSE_ENTRY)
layout(location = 0) inout vec4 accumulated;  // premultiplied RGBA so far
layout(location = 1) inout vec4 previousBack; // (table coordinate, slice index, -, -)
#endif
#if defined(PERSPECTIVE) || !defined(SLICE_PASS)
in vec3 posEye;
#endif

//VTK::Output::Dec

float eyeDepth(float windowDepth)
{
  float zn = 2.0 * windowDepth - 1.0;
#ifdef PERSPECTIVE
  return -depthToEye.y / (zn + depthToEye.x);
#else
  return (zn - depthToEye.y) / depthToEye.x;
#endif
}

//VTK::PreIntegration::Shading::Dec
//VTK::PreIntegration::Classification::Dec
//VTK::PreIntegration::Cropping::Dec

#ifdef EXIT_PASS
//VTK::PreIntegration::ExitPass::Impl
#else
void main()
{
  vec3 tcF = tcFront;
#ifdef SLICE_PASS
  vec3 tcB = tcBack;
  float slabZ = sampleDistance; // eye-z extent of the slab
#ifdef PERSPECTIVE
  float zF = posEye.z;
  float rayLength = sampleDistance * length(posEye) / -posEye.z;
#else
  float zF = eyeDepth(gl_FragCoord.z);
  float rayLength = sampleDistance;
#endif
#else
#ifdef OWNED_ENTRY
  // A brick's entry pass: the whole box's entry surface where it lies in the brick.
  if (any(lessThan(tcF, ownLo)) || any(greaterThanEqual(tcF, ownHi)))
  {
    discard;
  }
#endif
  float zF = posEye.z;
  float mP = ceil((sliceTop - zF) / sampleDistance - 0.5); // the first slice behind
  float zP = sliceTop - sampleDistance * (mP + 0.5);
#ifdef PERSPECTIVE
  vec3 posBack = posEye * (zP / zF);
#else
  vec3 posBack = vec3(posEye.xy, zP);
#endif
  vec3 tcB = (eyeToTexture * vec4(posBack, 1.0)).xyz;
  float rayLength = distance(posEye, posBack);
  float slabZ = max(zF - zP, 1e-30);
#endif

  // Fraction of the slab inside the box (the front is inside) ...
  vec3 dir = tcB - tcF;
#ifdef REUSE_BACK_SAMPLES
  // (only whether it is whole: a cut slab is the exit pass's)
  float f = all(greaterThanEqual(tcB, boxLo)) && all(lessThanEqual(tcB, boxHi)) ? 1.0 : 0.0;
#else
  vec3 over = max(max(tcB - boxHi, boxLo - tcB), 0.0);
  vec3 inside = 1.0 - over / max(abs(dir), vec3(1e-12));
  float f = min(min(inside.x, inside.y), inside.z);
#endif
#ifdef OPAQUE_DEPTH
  // ... and in front of opaque geometry (a slab behind it gets length 0).
  float zSurface = eyeDepth(texelFetch(depthTex, ivec2(gl_FragCoord.xy - viewportOrigin), 0).r);
  f = min(f, (zF - zSurface) / slabZ);
#endif
  f = clamp(f, 0.0, 1.0);

#if NUMBER_OF_CLIP_PLANES > 0
//VTK::PreIntegration::ClipPlanes::Impl
#else
  tcB = tcF + f * dir;
#endif
  // Slab length in units of the table's slab length.
  float len = f * rayLength / sampleDistance;

#ifdef REUSE_BACK_SAMPLES
  // The back scalar (the front one was kept by the slab in front).
  float uR = scalarAt(tcB);
#elif !defined(COMPONENTS) && !defined(DEPENDENT) && !defined(MULTI_VOLUME)
  float uF = scalarAt(tcF);
#endif
//VTK::PreIntegration::Cropping::Impl
//VTK::PreIntegration::Classification::Impl
//VTK::PreIntegration::Cropping::End
#if defined(DEPENDENT) && defined(BLEND_MODE) && BLEND_MODE <= 2
  // The depth test GL_LESS keeps the largest key, the first drawn on ties (front to
  // back): VTK's first extreme sample (vtkPreIntegrationBlendDependentFS.glsl).
  gl_FragDepth = src.a > 0.5 ? 1.0 - 0.5 * src.a : 1.0;
#endif
#if defined(REUSE_BACK_SAMPLES) || defined(REUSE_ENTRY)
  accumulated += (1.0 - accumulated.a) * src;
#else
  gl_FragData[0] = src;
#endif
}
#endif
