// vtkMultiVolume piece of the slice and entry passes' main() in vtkPreIntegratedVolumeMapper's
// fragment shader (MULTI_VOLUME): the slab [tcF, tcB] (cut at the union box, opaque depth
// and clipping planes by the common part) through every port's volume. Reads tcF, tcB, len;
// writes src.
  vec4 src = multiVolumeSlab(tcF, tcB, len);
