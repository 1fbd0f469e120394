"""A volume beyond GL_MAX_3D_TEXTURE_SIZE renders, in bricks (issue 12 part 3).

usage: TestMapperBricksLarge.py [--nx NX] [--width W] [--height H]

The 8-bit phantom stretched to 2100 x 64 x 64 (2100 > 2048, llvmpipe's
GL_MAX_3D_TEXTURE_SIZE; before the bricks it was refused), seen obliquely (azimuth 25,
elevation 30), zoomed 5 times on its middle (about 500 voxels of it in view, across the
brick boundaries), in a 240 x 160 window, smooth and sharp transfer functions. Asserted:
- the volume covers >= 10 % of the frame (a frame that is not mostly background);
- it renders in bricks (at least 2 along x), every texture within GL_MAX_3D_TEXTURE_SIZE
  (the brick extents), without OpenGL error, continuous (the same slabs as one texture);
- against the float64 reference (an independent renderer) at the quality tests' targets
  for the same sampling (TestMapperQuality.py): the smooth TF at one slice per voxel
  >= 45 dB, the sharp TF at one slice per voxel with 2 samples per slab >= 40 dB;
- two different brick splits (GL's limit: 2 bricks; MaximumBrickSize 300: 8 along x)
  >= 55 dB from each other;
- shaded (the smooth TF, headlight): the two splits >= 55 dB from each other, a gradient
  texture per brick, and the shading visible (< 40 dB from the unshaded frame).
"""
import argparse
import sys

import vtk

from preintegration import reference as R
from preintegration import vtkPreIntegratedVolumeMapper
from TestMapperTermination import report

SMOOTH = 45.0  # dB vs reference, 1 slice per voxel (TestMapperQuality's SMOOTH)
SHARP = 40.0   # dB vs reference, 1 slice per voxel, 2 samples per slab (SHARP_PRE)
SAME = 55.0    # dB, two brick splits


def factory(brick=0, samples=1):
    def make():
        m = vtkPreIntegratedVolumeMapper()
        m.AutoAdjustSampleDistancesOff()
        m.CheckGLErrorsOn()
        m.SetMaximumBrickSize(brick)
        m.SetSamplesPerSlab(samples)
        make.mapper = m
        return m
    return make


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--nx", type=int, default=2100)
    ap.add_argument("--width", type=int, default=240)
    ap.add_argument("--height", type=int, default=160)
    args = ap.parse_args(argv)
    image = R.phantom_volume((args.nx, 64, 64))
    checks = []
    print("| TF | bricks | vs reference (dB) | target | split vs split (dB) |")
    print("| --- | ---: | ---: | ---: | ---: |")
    for tf, samples, target in (("smooth", 1, SMOOTH), ("sharp", 2, SHARP)):
        prop = (R.phantom_smooth_property(image) if tf == "smooth"
                else R.phantom_sharp_property(image))
        scene = R.make_scene(image, prop, (args.width, args.height), azimuth=25, elevation=30,
                             zoom=5.0, name="large-" + tf)
        ref = R.reference_for(scene)
        limit = factory(0, samples)
        img, _ = R.render_with(limit, scene)
        m = limit.mapper
        glmax = vtk.vtkTextureObject.GetMaximumTextureSize3D(scene.window)
        n = m.GetNumberOfVolumeBricks()
        largest = 0
        for i in range(n):
            e = [0] * 6
            m.GetVolumeBrickExtent(i, e)
            largest = max(largest, *(e[2 * k + 1] - e[2 * k] + 1 for k in range(3)))
        fine = factory(300, samples)
        img2, _ = R.render_with(fine, scene)
        m2 = fine.mapper
        vs_ref, split = R.psnr(img, ref), R.psnr(img, img2)
        print("| %s | %d / %d | %.2f | %g | %.2f |" % (
            tf, n, m2.GetNumberOfVolumeBricks(), vs_ref, target, split), flush=True)
        what = "%d x 64 x 64 %s" % (args.nx, tf)
        checks.append((what + ": in bricks (%d)" % n, n >= 2 and m2.GetNumberOfVolumeBricks() > n))
        checks.append((what + ": every brick within GL_MAX_3D_TEXTURE_SIZE %d (%d)" % (
            glmax, largest), 0 < largest <= glmax))
        checks.append((what + ": drawn", m.GetLastNumberOfSlices() > 0))
        covered = float((img.max(axis=2) > 10).mean())
        checks.append((what + ": covers >= 10 %% of the frame (%.0f %%)" % (100 * covered),
                       covered >= 0.1))
        checks.append((what + ": continuous", m.GetLastContinuousBricks()
                       and m2.GetLastContinuousBricks()))
        checks.append((what + ": no OpenGL error",
                       m.GetGLErrorCount() == 0 and m2.GetGLErrorCount() == 0))
        checks.append((what + ": vs reference >= %g dB" % target, vs_ref >= target))
        checks.append((what + ": two splits >= %g dB" % SAME, split >= SAME))
    # Shaded: a gradient texture per brick; the two splits agree; the light shows.
    prop = R.shade_property(R.phantom_smooth_property(image))
    scene = R.make_scene(image, prop, (args.width, args.height), azimuth=25, elevation=30,
                         zoom=5.0, name="large-shaded")
    shaded, fine = factory(0), factory(300)
    img, _ = R.render_with(shaded, scene)
    img2, _ = R.render_with(fine, scene)
    prop.ShadeOff()
    flat, _ = R.render_with(factory(0), scene)
    m, m2 = shaded.mapper, fine.mapper
    split, lit = R.psnr(img, img2), R.psnr(img, flat)
    print("shaded: %d / %d bricks, split vs split %.2f dB, shaded vs unshaded %.2f dB" % (
        m.GetNumberOfVolumeBricks(), m2.GetNumberOfVolumeBricks(), split, lit))
    what = "%d x 64 x 64 shaded" % args.nx
    checks.append((what + ": gradient textures made",
                   m.GetGradientTextureMemorySize() > 0 and m2.GetGradientTextureMemorySize() > 0))
    checks.append((what + ": two splits >= %g dB" % SAME, split >= SAME))
    checks.append((what + ": shading visible (< 40 dB from unshaded)", lit < 40.0))
    checks.append((what + ": no OpenGL error",
                   m.GetGLErrorCount() == 0 and m2.GetGLErrorCount() == 0))
    return report(checks)


if __name__ == "__main__":
    sys.exit(main())
