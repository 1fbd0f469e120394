"""Dense volumes: empty-space skipping that finds nothing to bound turns its passes off.

usage: TestMapperDense.py

A smooth field that fills its range everywhere (simulation data: no empty space,
192^3 16-bit, three periods per axis) with two narrow opacity spikes leaves some bricks
invisible, scattered between visible ones: the per-pixel ray bounds would cut almost
nothing and cost a quarter of the frame (docs/mapper.md, "How it renders"), so the mapper
slices without them. On the sparse phantom they apply. Asserted (120 x 120):

- dense: bricks are skipped (GetLastSkippedBrickFraction > 0) but GetLastRayBounds() is
  off; the picture equals SkipEmptySpaceOff()'s within 60 dB;
- sparse (the phantom's sharp TF): GetLastRayBounds() is on, the picture equals
  SkipEmptySpaceOff()'s within 60 dB;
- no OpenGL error.
"""
import sys

import numpy as np

from preintegration import reference as R
from preintegration import vtkPreIntegratedVolumeMapper

SAME = 60.0


def dense_field(n):
    """An n^3 16-bit smooth field over 4 %..96 % of 0..65535, three periods per axis (the
    benchmark's dense scenes, Testing/Benchmarks/scenes.py)."""
    t = (np.arange(n, dtype=np.float64) + 0.5) / n
    z, y, x = t[:, None, None], t[None, :, None], t[None, None, :]
    f = (np.sin(2 * np.pi * (3.0 * x + 0.7 * y)) + np.cos(2 * np.pi * (2.5 * y - 0.4 * z))
         + np.sin(2 * np.pi * (3.5 * z + 0.3 * x)))
    f = 0.04 + 0.92 * (f - f.min()) / (f.max() - f.min())
    return R._numpy_to_image(np.rint(f * 65535.0).astype(np.uint16))


def dense_property():
    return R.sharp_property([(0.35 * 65535, 0.6, (1.0, 0.55, 0.3)),
                             (0.65 * 65535, 0.6, (0.4, 0.7, 1.0))], half_width=655.0)


def render(scene, **settings):
    m = vtkPreIntegratedVolumeMapper()
    m.AutoAdjustSampleDistancesOff()
    m.CheckGLErrorsOn()
    for k, v in settings.items():
        getattr(m, "Set" + k)(v)
    m.SetInputData(scene.image)
    scene.volume.SetMapper(m)
    scene.window.Render()
    out = (R.grab_rgb(scene.window), m.GetLastSkippedBrickFraction(), m.GetLastRayBounds(),
           m.GetGLErrorCount())
    scene.volume.SetMapper(None)
    m.ReleaseGraphicsResources(scene.window)
    return out


def main():
    checks = []
    dense = R.make_scene(dense_field(192), dense_property(), (120, 120), azimuth=30,
                         elevation=20, name="dense")
    sparse = R.standard_scene("rotated", "sharp", (120, 120), 64)
    errors = 0
    for name, scene, bounded in (("dense", dense, False), ("sparse", sparse, True)):
        img, skipped, bounds, e = render(scene)
        off, _, _, e2 = render(scene, SkipEmptySpace=0)
        errors += e + e2
        same = R.psnr(img, off)
        print("%-6s skipped bricks %.3f, ray bounds %s, vs no skipping %.2f dB"
              % (name, skipped, bounds, same))
        checks.append(("%s: bricks skipped" % name, skipped > 0.0))
        checks.append(("%s: ray bounds %s" % (name, "on" if bounded else "off"),
                       bool(bounds) == bounded))
        checks.append(("%s: the picture of no skipping (>= %g dB)" % (name, SAME), same >= SAME))
    checks.append(("no OpenGL error", errors == 0))
    for c, ok in checks:
        print("%-4s %s" % ("ok" if ok else "FAIL", c))
    return 0 if all(ok for _, ok in checks) else 1


if __name__ == "__main__":
    sys.exit(main())
