// Clipping-plane piece of the slice and entry passes' main() in
// vtkPreIntegratedVolumeMapper's fragment shader (NUMBER_OF_CLIP_PLANES > 0): cuts the
// slab [tcF, tcF + f dir] to the part on the kept side of every plane (discarding the
// fragment when nothing is left) and sets tcF, tcB and f to it. Knows nothing of the
// classification.
  float t0 = 0.0;
  float t1 = f;
  for (int i = 0; i < NUMBER_OF_CLIP_PLANES; ++i)
  {
    float gF = dot(clipPlanes[i], vec4(tcF, 1.0));
    float gB = dot(clipPlanes[i], vec4(tcF + f * dir, 1.0));
    float cross = gF / (gF - gB) * f;
    if (gF < 0.0)
    {
      t0 = max(t0, gB > 0.0 ? cross : 2.0);
    }
    else if (gB < 0.0)
    {
      t1 = min(t1, cross);
    }
  }
  if (t1 <= t0)
  {
    discard;
  }
  tcB = tcF + t1 * dir;
  tcF = tcF + t0 * dir;
  f = t1 - t0;
