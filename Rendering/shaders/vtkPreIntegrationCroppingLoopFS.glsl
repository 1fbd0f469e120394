// Cropping loop of the slice and entry passes' main() in vtkPreIntegratedVolumeMapper's
// fragment shader (CROPPING): opens a loop over the slab's pieces between the cropping
// planes (vtkPreIntegrationCroppingFS.glsl), setting tcF, tcB, len and uF to each kept
// piece; the classification piece follows inside the loop, then the end piece
// (vtkPreIntegrationCroppingEndFS.glsl) combines the pieces front to back. Knows nothing
// of the classification.
  vec3 cropF = tcF;
  vec3 cropDir = tcB - tcF;
  float cropLen = len;
  float cuts[8];
  int cutCount = croppingCuts(cropF, cropDir, cuts);
  vec4 cropTotal = vec4(0.0);
  for (int ci = 0; ci + 1 < cutCount; ++ci)
  {
    float c0 = cuts[ci];
    float c1 = cuts[ci + 1];
    if (!(c1 > c0) || !croppingVisible(cropF + (0.5 * (c0 + c1)) * cropDir))
    {
      continue;
    }
    tcF = cropF + c0 * cropDir;
    tcB = cropF + c1 * cropDir;
    len = cropLen * (c1 - c0);
#if !defined(COMPONENTS) && !defined(DEPENDENT)
    float uF = scalarAt(tcF);
#endif
