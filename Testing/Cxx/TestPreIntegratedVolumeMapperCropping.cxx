// Cropping by every region mask (vtkVolumeMapper's sub-volume, fence, inverted fence,
// cross, inverted cross and an arbitrary 27-bit mask) agrees with VTK's ray caster at
// sample distance 0.1 (float data), in both classification modes, in composite and in
// maximum intensity; the removed regions are empty in a straight view; no region kept draws
// nothing, all 27 the whole volume; a rotated direction matrix is warned about (cropping
// ignored).
//
// VTK 9.1's ray caster compares its samples' texture coordinates, which put the first and
// last points half a texel inside [0, 1], with the planes mapped by the texture-to-data
// matrix alone, which puts them at 0 and 1: its planes sit at e0 - 1/2 + t n (index units,
// t = (plane - b0) / (b1 - b0)) instead of e0 + t (n - 1), up to half a voxel off. Ours
// are where vtkVolumeMapper says (data coordinates); VTK is given planes moved so that
// its effective planes are ours (VTKPlanes), and the difference is measured separately.
#include "PreIntegrationMapperTestUtilities.h"

#include "vtkMatrix3x3.h"

#include <cstdio>
#include <functional>

namespace
{
using namespace preint_test;
const int Size = 128;

// The 64^3 wavelet's planes (spacing 1, extent -32..31).
const double Planes[6] = { -12.5, 9.0, -7.0, 14.0, -10.0, 6.5 };

// Planes that VTK 9.1's ray caster places where ours are (see the header comment).
void VTKPlanes(vtkImageData* img, const double p[6], double out[6])
{
  double b[6];
  img->GetBounds(b);
  int dims[3];
  img->GetDimensions(dims);
  for (int j = 0; j < 6; ++j)
  {
    const int k = j / 2;
    const double lo = b[2 * k], hi = b[2 * k + 1], n = dims[k];
    const double index = (p[j] - lo) / (hi - lo) * (n - 1);
    out[j] = lo + (hi - lo) * (index + 0.5) / n;
  }
}

std::vector<unsigned char> Render(vtkVolumeMapper* m, vtkVolumeProperty* prop, int flags,
  const double planes[6], int blend, bool straight = false)
{
  m->CroppingOn();
  m->SetCroppingRegionPlanes(const_cast<double*>(planes));
  m->SetCroppingRegionFlags(flags);
  m->SetBlendMode(blend);
  Scene s(m, prop, Size, straight ? 0.0 : 30.0, straight ? 0.0 : 20.0);
  return Grab(s.Window);
}

void Compare(const std::string& name, vtkImageData* img, vtkVolumeProperty* prop, int flags,
  int blend, const double minPSNR[2])
{
  double vtkPlanes[6];
  VTKPlanes(img, Planes, vtkPlanes);
  const std::vector<unsigned char> ref =
    Render(RayCaster(FloatCopy(img), 0.1), prop, flags, vtkPlanes, blend);
  for (int mode = 0; mode < 2; ++mode)
  {
    auto ours = Ours(img, mode);
    EventCounter events;
    events.Watch(ours);
    const std::vector<unsigned char> frame = Render(ours, prop, flags, Planes, blend);
    const double p = PSNR(frame, ref);
    std::printf("%-34s %-4s PSNR vs ray caster %.2f dB (limit %.0f), lit %d / %d\n",
      name.c_str(), mode ? "post" : "pre", p, minPSNR[mode], Lit(frame, 4), Lit(ref, 4));
    Check(p > minPSNR[mode], name + (mode ? " post" : " pre") + ": agrees with the ray caster");
    Check(Lit(frame, 4) > 500, name + ": something is drawn");
    Check(events.Errors == 0 && events.Warnings == 0, name + ": no error or warning");
    Check(ours->GetGLErrorCount() == 0, name + ": no OpenGL error");
  }
}
}

int TestPreIntegratedVolumeMapperCropping(int, char*[])
{
  vtkSmartPointer<vtkImageData> img = Wavelet(VTK_FLOAT);
  double range[2];
  img->GetScalarRange(range);
  vtkSmartPointer<vtkVolumeProperty> prop = SmoothProperty(range[0], range[1], 0.3);

  struct Flag
  {
    const char* Name;
    int Flags;
  };
  const Flag flags[] = {
    { "sub-volume", VTK_CROP_SUBVOLUME },
    { "fence", VTK_CROP_FENCE },
    { "inverted fence", VTK_CROP_INVERTED_FENCE },
    { "cross", VTK_CROP_CROSS },
    { "inverted cross", VTK_CROP_INVERTED_CROSS },
    { "mask 0x5a5a5a5", 0x5a5a5a5 },
  };
  // Limits: a few dB under the measured PSNRs (docs/mapper.md, "Blend modes and cropping").
  const double compositeLimits[2] = { 50.0, 45.0 };
  const double mipLimits[2] = { 45.0, 45.0 };
  for (const Flag& f : flags)
  {
    Compare(std::string("composite, ") + f.Name, img, prop, f.Flags,
      vtkVolumeMapper::COMPOSITE_BLEND, compositeLimits);
  }
  Compare("maximum intensity, cross", img, prop, VTK_CROP_CROSS,
    vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND, mipLimits);
  Compare("maximum intensity, inverted fence", img, prop, VTK_CROP_INVERTED_FENCE,
    vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND, mipLimits);

  // Straight down -z, x to the right: the cross keeps nothing in the corners of the
  // picture (the regions with x and y both outside the planes' middle slab), the inverted
  // cross keeps them.
  const std::vector<unsigned char> cross =
    Render(Ours(img), prop, VTK_CROP_CROSS, Planes, vtkVolumeMapper::COMPOSITE_BLEND, true);
  const std::vector<unsigned char> inverted = Render(
    Ours(img), prop, VTK_CROP_INVERTED_CROSS, Planes, vtkVolumeMapper::COMPOSITE_BLEND, true);
  const int c = Size / 5;
  Check(RegionSum(cross, Size, 0, c, 0, c) == 0 && RegionSum(cross, Size, Size - c, Size, 0, c) == 0,
    "cross: the corners are empty");
  Check(RegionSum(inverted, Size, 0, c, 0, c) > 0, "inverted cross: the corners are drawn");

  // No region kept: nothing drawn; every region kept: the whole volume.
  {
    auto none = Ours(img);
    const std::vector<unsigned char> empty =
      Render(none, prop, 0, Planes, vtkVolumeMapper::COMPOSITE_BLEND);
    Check(Lit(empty, 0) == 0 && none->GetGLErrorCount() == 0, "mask 0: nothing drawn");
    auto plain = Ours(img);
    Scene s(plain, prop, Size);
    const std::vector<unsigned char> whole =
      Render(Ours(img), prop, 0x7ffffff, Planes, vtkVolumeMapper::COMPOSITE_BLEND);
    Check(PSNR(whole, Grab(s.Window)) > 90.0, "all 27 regions: the uncropped picture");
  }

  // How far VTK 9.1's own plane placement is from the planes given (measured, reported).
  {
    const std::vector<unsigned char> ours =
      Render(Ours(img), prop, VTK_CROP_FENCE, Planes, vtkVolumeMapper::COMPOSITE_BLEND);
    const std::vector<unsigned char> vtkAsGiven = Render(RayCaster(FloatCopy(img), 0.1), prop,
      VTK_CROP_FENCE, Planes, vtkVolumeMapper::COMPOSITE_BLEND);
    std::printf("fence, VTK given the same planes: PSNR %.2f dB (its half-voxel offset)\n",
      PSNR(ours, vtkAsGiven));
  }

  // A rotated direction matrix: one warning, cropping ignored.
  {
    vtkNew<vtkImageData> rotated;
    rotated->DeepCopy(img);
    const double dir[9] = { 0.8, -0.6, 0.0, 0.6, 0.8, 0.0, 0.0, 0.0, 1.0 };
    rotated->SetDirectionMatrix(dir);
    auto m = Ours(rotated);
    EventCounter events;
    events.Watch(m);
    const std::vector<unsigned char> frame =
      Render(m, prop, VTK_CROP_FENCE, Planes, vtkVolumeMapper::COMPOSITE_BLEND);
    auto plain = Ours(rotated);
    plain->CroppingOff();
    Scene s(plain, prop, Size);
    Check(events.Warnings == 1 && events.Errors == 0, "rotated direction: one warning");
    Check(PSNR(frame, Grab(s.Window)) > 60.0, "rotated direction: cropping ignored");
  }
  return Failures() != 0;
}
