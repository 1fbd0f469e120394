"""Dense volumes: one sample per voxel where the data are smooth enough for the transfer
function, and empty-space skipping that finds nothing to bound turns its passes off.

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
- the automatic samples per voxel (docs/mapper.md, "Sampling"): one on the dense field
  (its sharp and its smooth function) and on the phantom's smooth ramp, two on the
  phantom's sharp function, two on the dense field shaded, with a grey colour function
  or as a time step with a seam (the field rolled by a third of its width); a new input
  changes it at the next render; an explicit SampleDistance is kept;
- the dense field's default picture against the float64 reference >= 48 dB (one sample
  per voxel; VTK's ray caster at its default gives about 24 dB here);
- no OpenGL error.
"""
import sys

import numpy as np
import vtk
from vtk.util import numpy_support

from preintegration import reference as R
from preintegration import vtkPreIntegratedVolumeMapper

SAME = 60.0
QUALITY = 48.0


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


def rendered(scene, **settings):
    """A new mapper with settings (Set<name>(value) calls), given scene's image and drawn."""
    m = vtkPreIntegratedVolumeMapper()
    m.AutoAdjustSampleDistancesOff()
    m.CheckGLErrorsOn()
    for k, v in settings.items():
        getattr(m, "Set" + k)(v)
    m.SetInputData(scene.image)
    scene.volume.SetMapper(m)
    scene.window.Render()
    return m


def render(scene, **settings):
    m = rendered(scene, **settings)
    out = (R.grab_rgb(scene.window), m.GetLastSkippedBrickFraction(), m.GetLastRayBounds(),
           m.GetGLErrorCount())
    scene.volume.SetMapper(None)
    m.ReleaseGraphicsResources(scene.window)
    return out


def automatic(scene, check, expected, what, **settings):
    """The automatic sample distance of one render of scene, in voxels."""
    m = rendered(scene, **settings)
    voxel = min(scene.image.GetSpacing())
    got = m.GetEffectiveSampleDistance() / voxel
    print("%-44s %.3f voxel" % (what, got))
    check.append(("%s: sample distance %g voxel" % (what, expected), abs(got - expected) < 1e-9))
    return m


def sampling(dense, sparse, checks):
    automatic(dense, checks, 1.0, "dense, sharp")
    smooth = R.smooth_property(0.0, 65535.0, peak=0.08)
    prop = dense.volume.GetProperty()
    dense.volume.SetProperty(smooth)
    automatic(dense, checks, 1.0, "dense, smooth")
    dense.volume.SetProperty(prop)
    automatic(sparse, checks, 0.5, "phantom, sharp")
    sparse_prop = sparse.volume.GetProperty()
    sparse.volume.SetProperty(R.phantom_smooth_property(sparse.image))
    automatic(sparse, checks, 1.0, "phantom, smooth")
    sparse.volume.SetProperty(sparse_prop)
    automatic(dense, checks, 0.5, "dense, explicit SampleDistance 0.5", SampleDistance=0.5)
    prop.ShadeOn()
    automatic(dense, checks, 0.5, "dense, shaded")
    prop.ShadeOff()
    grey = vtk.vtkPiecewiseFunction()
    grey.AddPoint(0.0, 0.2)
    grey.AddPoint(65535.0, 1.0)
    prop.SetColor(grey)
    automatic(dense, checks, 0.5, "dense, a grey colour function")
    prop.SetColor(dense_property().GetRGBTransferFunction())
    # One mapper: a seam in a new input, then a sharp function on a smooth ramp.
    m = automatic(dense, checks, 1.0, "one mapper: dense")
    image = dense.image
    a = numpy_support.vtk_to_numpy(image.GetPointData().GetScalars())
    n = image.GetDimensions()[0]
    seam = R._numpy_to_image(np.roll(a.reshape(n, n, n), n // 3, axis=2))
    m.SetInputData(seam)
    dense.window.Render()
    got = m.GetEffectiveSampleDistance()
    print("%-44s %.3f voxel" % ("one mapper: a time step with a seam", got))
    checks.append(("one mapper: a time step with a seam takes 0.5 voxel", got == 0.5))
    m.SetInputData(image)
    dense.window.Render()
    checks.append(("one mapper: the smooth step again takes 1 voxel",
                   m.GetEffectiveSampleDistance() == 1.0))
    dense.volume.SetMapper(None)
    m.ReleaseGraphicsResources(dense.window)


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
    sampling(dense, sparse, checks)
    ref = R.reference_for(dense)
    img = render(dense)[0]
    quality = R.psnr(img, ref)
    print("dense, the defaults vs the float64 reference: %.2f dB" % quality)
    checks.append(("dense: the defaults >= %g dB from the reference" % QUALITY, quality >= QUALITY))
    checks.append(("no OpenGL error", errors == 0))
    for c, ok in checks:
        print("%-4s %s" % ("ok" if ok else "FAIL", c))
    return 0 if all(ok for _, ok in checks) else 1


if __name__ == "__main__":
    sys.exit(main())
