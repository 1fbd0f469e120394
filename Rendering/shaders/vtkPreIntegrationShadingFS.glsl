// Shading piece of vtkPreIntegratedVolumeMapper's fragment shader (declarations, added
// only when the property shades (SHADE) or has a gradient opacity (GRADIENT_OPACITY)):
// the gradient texture, the gradient opacity table, the lights and shadeAt, the
// lighting terms at one sample. Knows nothing of slabs, tables or how they are composited.
//
// The gradient texture holds VTK 9.1's gradient (central differences with its n/(n-1)
// voxel offset, in scalar units per average voxel edge, per axis of the dataset frame)
// divided by a quarter of the data range, so |g| is VTK's gradient-opacity coordinate
// before its clamp to 1. gradientToEye takes it to eye space (a covector). With
// NEAREST_GRADIENT (nearest interpolation) the same units come from VTK's differences of
// the nearest texels instead (nearestGradients), with SMOOTH_LABELS from the label's
// occupancy (occupancyGradient); neither has a gradient texture.
//
// LIGHT_MODEL 0: no light is on (VTK: rgb 0). 1: the renderer's automatic headlight,
// exactly as VTK 9.1 (L = H = V = the direction from the ray's box entry point to the
// camera in dataset coordinates, dotted with the gradient in the index axes, i.e. not
// turned by the image's direction matrix; |.| of the dots with TWO_SIDED), Blinn-Phong
// with H = L; with PHONG_HEADLIGHT (built against VTK 9.2 or later) as VTK 9.2-9.7 instead:
// the gradient taken as pointing inside (d = -n.L), Phong with R.V = 2 d^2 - 1, specular
// only where lit. 2: NUMBER_OF_LIGHTS lights, Blinn-Phong in eye
// space (directional, positional with attenuation, spot cones; V towards the eye, +z in
// parallel projection; specular where n.L > 0 and n.H > 0, summed; |.| of the dots with
// TWO_SIDED; ambient ka times the lights' ambient colours). The terms are M = ambient +
// kd diffuse (per channel, times the colour) and S = ks specular: a sample of colour c
// is lit to M c + S (clamped by the caller).

#if !defined(SMOOTH_LABELS) && !defined(NEAREST_GRADIENT)
uniform sampler3D gradientTex;
#endif
#ifdef NEAREST_GRADIENT
uniform vec3 nearestStep;          // h_k / texels_k, h_k = n_k / (n_k - 1) texels
uniform vec3 nearestAxisScale;     // a / (2 s_k)
uniform vec4 nearestChannelScale;  // lit channel k: data units per texel unit / Scale
uniform int nearestChannel[4];     // lit channel k's channel of volumeTex

// VTK 9.1's gradient of nearest-interpolated data (each lit channel's, in the gradient
// texture's units): the nearest texels at +-h_k along each axis, differenced. Within
// h_k - 1 of a texel's faces that is not the texel's own central difference.
void nearestGradients(vec3 tc, out vec3 g[4])
{
  vec4 dx = texture(volumeTex, tc + vec3(nearestStep.x, 0.0, 0.0)) -
    texture(volumeTex, tc - vec3(nearestStep.x, 0.0, 0.0));
  vec4 dy = texture(volumeTex, tc + vec3(0.0, nearestStep.y, 0.0)) -
    texture(volumeTex, tc - vec3(0.0, nearestStep.y, 0.0));
  vec4 dz = texture(volumeTex, tc + vec3(0.0, 0.0, nearestStep.z)) -
    texture(volumeTex, tc - vec3(0.0, 0.0, nearestStep.z));
  for (int k = 0; k < 4; ++k)
  {
    int c = nearestChannel[k];
    g[k] = vec3(dx[c], dy[c], dz[c]) * nearestAxisScale * nearestChannelScale[k];
  }
}
#endif
uniform mat3 gradientToEye;
uniform mat4 textureToEye;
uniform mat4 eyeToDataset; // the headlight's frame (VTK 9.1): before the volume's matrix
uniform mat4 textureToDataset;
uniform vec3 cameraDataset; // the camera in that frame
#ifndef PERSPECTIVE
uniform float entryZMax; // eye z just behind the near plane: rays enter there at the latest
#endif
uniform float litClamp; // the lit colour's bound: 1 (a lone component of weight w: w^2)
#ifdef GRADIENT_OPACITY
uniform sampler2D gradientOpacityTex; // G over [0, 1] (units of a quarter data range), N x 1
uniform vec2 gradientOpacityScaleBias;
#endif
#ifdef SHADE
uniform vec4 material; // ka, kd, ks, specular power (one component; several: their own)
#if LIGHT_MODEL > 0
uniform vec3 lightDiffuse[NUMBER_OF_LIGHTS];  // colour x intensity
uniform vec3 lightSpecular[NUMBER_OF_LIGHTS];
#endif
#if LIGHT_MODEL == 2
uniform vec3 lightAmbient;                      // sum of colour x intensity
uniform vec3 lightDirection[NUMBER_OF_LIGHTS];   // eye space, towards the light (directional)
uniform vec3 lightPosition[NUMBER_OF_LIGHTS];    // eye space (positional)
uniform vec3 lightAttenuation[NUMBER_OF_LIGHTS]; // constant, linear, quadratic
uniform vec3 lightSpot[NUMBER_OF_LIGHTS];        // positional (0/1), cos(cone), exponent
uniform vec3 lightSpotAxis[NUMBER_OF_LIGHTS];    // eye space, from the light to its focus
#endif
#endif

struct Lit
{
  vec3 M;  // ka + kd diffuse, per channel (multiplies the colour)
  vec3 S;  // ks specular, per channel (added)
  float G; // gradient opacity factor
  float W; // the gradient's coordinate in a gradient opacity table (0 without one)
};

vec3 eyePosition(vec3 tc)
{
  return (textureToEye * vec4(tc, 1.0)).xyz;
}

// The headlight's direction (dataset coordinates) for the ray through tcF along dir
// (texture coordinates): to the camera from the ray's entry into the box (VTK 9.1 lights
// from there; in perspective that is along the ray, in parallel projection it varies per
// pixel; a box cut by the near plane is entered on the near plane).
vec3 toDataset(vec3 eye)
{
  return (eyeToDataset * vec4(eye, 1.0)).xyz;
}

vec3 headlightDirection(vec3 tcF, vec3 dir)
{
#ifdef PERSPECTIVE
  return normalize(cameraDataset - (textureToDataset * vec4(tcF, 1.0)).xyz);
#else
  vec3 safe = mix(dir, vec3(1e-20), lessThan(abs(dir), vec3(1e-20)));
  vec3 t0 = (boxLo - tcF) / safe;
  vec3 t1 = (boxHi - tcF) / safe;
  vec3 tNear = min(t0, t1);
  float tIn = min(max(max(tNear.x, tNear.y), tNear.z), 0.0);
  vec3 entry = eyePosition(tcF + tIn * dir);
  entry.z = min(entry.z, entryZMax);
  return normalize(cameraDataset - toDataset(entry));
#endif
}

// The lighting terms at tc of a sample whose gradient is g (a gradient texture's value),
// lit with mat (ka, kd, ks, power), its gradient opacity in row goRow (the texture's
// y coordinate) of the gradient opacity table: one component's (shadeAt), or each of
// several channels' (vtkPreIntegrationComponentsShadedFS.glsl).
Lit shadeGradient(vec3 tc, vec3 g, vec4 mat, float goRow, vec3 headlight)
{
  Lit l;
#ifdef GRADIENT_OPACITY
  float gw = min(length(g), 1.0);
  l.W = gw * gradientOpacityScaleBias.x + gradientOpacityScaleBias.y;
  l.G = texture(gradientOpacityTex, vec2(l.W, goRow)).r;
#else
  l.W = 0.0;
  l.G = 1.0;
#endif
#ifdef SHADE
  l.M = vec3(mat.x);
  l.S = vec3(0.0);
#if LIGHT_MODEL == 1
  float gl = length(g);
  vec3 n = gl > 0.0 ? g / gl : vec3(0.0); // index axes, as VTK 9.1's headlight
#ifdef PHONG_HEADLIGHT
  float d = -dot(n, headlight);
  float nL = d;
#ifdef TWO_SIDED
  nL = abs(nL);
#endif
  float spec = nL > 0.0 ? pow(max(2.0 * d * d - 1.0, 0.0), mat.w) : 0.0;
#else
  float nL = dot(n, headlight);
#ifdef TWO_SIDED
  nL = abs(nL);
#endif
  float spec = gl > 0.0 ? pow(max(nL, 0.0), mat.w) : 0.0;
#endif
  l.M += mat.y * max(nL, 0.0) * lightDiffuse[0];
  l.S = mat.z * spec * lightSpecular[0];
#elif LIGHT_MODEL == 2
  vec3 ge = gradientToEye * g;
  float gl = length(ge);
  vec3 n = gl > 0.0 ? ge / gl : vec3(0.0);
  vec3 p = eyePosition(tc);
#ifdef PERSPECTIVE
  vec3 V = normalize(-p);
#else
  vec3 V = vec3(0.0, 0.0, 1.0);
#endif
  vec3 dif = vec3(0.0);
  vec3 spe = vec3(0.0);
  for (int i = 0; i < NUMBER_OF_LIGHTS; ++i)
  {
    vec3 L = lightDirection[i];
    float att = 1.0;
    if (lightSpot[i].x > 0.5)
    {
      vec3 toLight = lightPosition[i] - p;
      float r = length(toLight);
      L = toLight / max(r, 1e-30);
      vec3 a = lightAttenuation[i];
      att = 1.0 / max(a.x + a.y * r + a.z * r * r, 1e-30);
      float cosA = dot(-L, lightSpotAxis[i]);
      att *= cosA >= lightSpot[i].y
        ? (lightSpot[i].z > 0.0 ? pow(max(cosA, 0.0), lightSpot[i].z) : 1.0)
        : 0.0;
    }
    float nL = dot(n, L);
    float nH = dot(n, normalize(L + V));
#ifdef TWO_SIDED
    nL = abs(nL);
    nH = abs(nH);
#endif
    if (nL > 0.0)
    {
      dif += att * nL * lightDiffuse[i];
      spe += nH > 0.0 ? att * pow(nH, mat.w) * lightSpecular[i] : vec3(0.0);
    }
  }
  l.M = mat.x * lightAmbient + mat.y * dif;
  l.S = mat.z * spe;
#else
  l.M = vec3(0.0); // no light on: VTK draws black
#endif
#else
  l.M = vec3(1.0);
  l.S = vec3(0.0);
#endif
  return l;
}

// The lighting terms at tc of the scalar (the gradient texture gradientTex, material;
// SMOOTH_LABELS: the occupancy gradient of the label there).
Lit shadeAt(vec3 tc, vec3 headlight)
{
#if defined(SMOOTH_LABELS)
  vec3 g = occupancyGradient(tc, smoothLabel(tc));
#elif defined(NEAREST_GRADIENT)
  vec3 gs[4];
  nearestGradients(tc, gs);
  vec3 g = gs[0];
#else
  vec3 g = texture(gradientTex, tc).xyz;
#endif
#ifdef SHADE
  return shadeGradient(tc, g, material, 0.5, headlight);
#else
  return shadeGradient(tc, g, vec4(0.0), 0.5, headlight);
#endif
}
