// Cropping-region piece of vtkPreIntegratedVolumeMapper's fragment shader (declarations,
// CROPPING: a region mask other than VTK_CROP_SUBVOLUME). The cropping planes split the
// box into 27 regions, numbered x + 3 y + 9 z with 0 below a plane pair's lower plane, 1
// between, 2 above (vtkVolumeMapper's numbering); bit i of croppingMask keeps region i.
// A slab is cut at the planes it crosses (at most 6 cuts: 7 pieces), and each piece is
// kept or dropped whole by the region of its midpoint: exact on the region boundaries.
// Knows nothing of the classification (the main's cropping loop calls it per piece).
uniform vec3 cropLo; // the planes in texture coordinates
uniform vec3 cropHi;
uniform int croppingMask;

bool croppingVisible(vec3 tc)
{
  ivec3 r = ivec3(step(cropLo, tc)) + ivec3(step(cropHi, tc));
  int index = r.x + 3 * r.y + 9 * r.z;
  return ((croppingMask >> index) & 1) != 0;
}

// The slab p + t dir, t in [0, 1], cut at the planes: cuts[0] = 0 < ... < cuts[n - 1] = 1.
int croppingCuts(vec3 p, vec3 dir, out float cuts[8])
{
  cuts[0] = 0.0;
  int n = 1;
  for (int k = 0; k < 3; ++k)
  {
    if (abs(dir[k]) > 1e-12)
    {
      float ta = (cropLo[k] - p[k]) / dir[k];
      float tb = (cropHi[k] - p[k]) / dir[k];
      if (ta > 0.0 && ta < 1.0)
      {
        cuts[n++] = ta;
      }
      if (tb > 0.0 && tb < 1.0)
      {
        cuts[n++] = tb;
      }
    }
  }
  cuts[n++] = 1.0;
  for (int i = 2; i < n - 1; ++i)
  {
    float t = cuts[i];
    int j = i - 1;
    for (; j >= 1 && cuts[j] > t; --j)
    {
      cuts[j + 1] = cuts[j];
    }
    cuts[j + 1] = t;
  }
  return n;
}
