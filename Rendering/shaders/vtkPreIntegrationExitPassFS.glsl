// Exit-pass main() of vtkPreIntegratedVolumeMapper's fragment shader (back-sample
// reuse only, EXIT_PASS, drawn last over the box's far faces): the slab from the last
// slice plane in front of the ray's exit point (the far face or the opaque surface) to
// that point, which the reusing slice pass leaves out. Needs the pre-integrated piece
// (classifySlab); knows nothing of clipping planes (no reuse with them).
void main()
{
  // The ray's exit point: the far face's fragment, or the opaque surface in front of it.
  vec3 exitEye = posEye;
#ifdef OPAQUE_DEPTH
  float zSurface = eyeDepth(texelFetch(depthTex, ivec2(gl_FragCoord.xy - viewportOrigin), 0).r);
  float zExit = max(posEye.z, zSurface);
#ifdef PERSPECTIVE
  exitEye = posEye * (zExit / posEye.z);
#else
  exitEye = vec3(posEye.xy, zExit);
#endif
#endif
  // The last slice plane at or in front of it, z_m = sliceTop - (m + 1/2) d with m >= 0.
  float m = floor((sliceTop - exitEye.z) / sampleDistance - 0.5);
  float zP = sliceTop - sampleDistance * (m + 0.5);
#ifdef PERSPECTIVE
  vec3 planeEye = exitEye * (zP / exitEye.z);
#else
  vec3 planeEye = vec3(exitEye.xy, zP);
#endif
  vec3 tcP = (eyeToTexture * vec4(planeEye, 1.0)).xyz;
  vec3 tcX = (eyeToTexture * vec4(exitEye, 1.0)).xyz;
  // A plane point outside the box: the ray meets no slice; the entry pass has it all.
  bool inBox = m >= 0.0 && all(greaterThanEqual(tcP, boxLo - boxEpsilon)) &&
    all(lessThanEqual(tcP, boxHi + boxEpsilon));
  float len = inBox ? distance(planeEye, exitEye) / sampleDistance : 0.0;
  float uF = scalarAt(tcP);
  float uB = scalarAt(tcX);
  gl_FragData[0] = classifySlab(tcP, tcX, uF, uB, len);
}
