"""Smooth label boundaries (SmoothLabelsOn; issue 17, item 5; docs/mapper.md "Label
volumes").

1. A two-label sphere (label 1 inside a voxelised sphere of radius 14 in a 40^3 volume, 0
   outside): with smooth labels a sample takes label 1 where its trilinear weight is above
   one half, which is where the trilinear interpolation of the sphere's indicator is
   above 1/2. So the reference is the float64 reference of that indicator (float, linear
   interpolation) under a step transfer function at 1/2: ours >= 40 dB against it. Against
   the analytic sphere (a 4x finer voxelisation, nearest interpolation), the smooth
   boundary is closer than nearest interpolation's staircase.
2. Labels 1 and 5 side by side with label 3 (absent) opaque green (TestMapperNearestLabels'
   volume): no green pixel with smooth labels either.
3. Shaded, and with a gradient opacity, by the occupancy gradient of each sample's label:
   against VTK's ray caster shading the float indicator's level 1/2 (>= LIMIT_SHADED dB),
   the shading and the gradient opacity each changing the picture, no gradient texture.
4. Several components: an error, black. (In bricks: TestMapperMaskBricks.py.)
"""
import sys

import numpy as np
import vtk
from vtk.util import numpy_support

from preintegration import reference as R
from preintegration import vtkPreIntegratedVolumeMapper as Mapper
from TestMapperComponents import ours_with_events as ours
from TestMapperNearestLabels import green, label_property, label_volume

LIMIT_REFERENCE = 40.0
LIMIT_SHADED = 43.0  # against VTK's shaded float indicator (measured 45.7 and 46.1)


def sphere_image(n, radius, scale=1, dtype=np.uint8):
    """A sphere's indicator on an n*scale grid of spacing 1/scale (the same box)."""
    m = n * scale
    c = (n - 1) / 2.0
    z, y, x = (np.mgrid[0:m, 0:m, 0:m].astype(np.float64) + 0.5) / scale - 0.5
    inside = ((x - c) ** 2 + (y - c) ** 2 + (z - c) ** 2 <= radius ** 2).astype(dtype)
    img = vtk.vtkImageData()
    img.SetDimensions(m, m, m)
    img.SetSpacing(1.0 / scale, 1.0 / scale, 1.0 / scale)
    img.SetOrigin(*([(1.0 / scale - 1.0) / 2.0] * 3))
    arr = numpy_support.numpy_to_vtk(inside.ravel(), deep=1)
    arr.SetName("labels")
    img.GetPointData().SetScalars(arr)
    return img


def sphere_property(step):
    """Label 1 (or the indicator above 1/2 with step): orange, opacity 0.3 per voxel."""
    prop = vtk.vtkVolumeProperty()
    otf, ctf = vtk.vtkPiecewiseFunction(), vtk.vtkColorTransferFunction()
    pts = ((0.0, 0.0), (0.5 - step, 0.0), (0.5 + step, 0.3), (1.0, 0.3)) if step else \
        ((0.0, 0.0), (0.54, 0.0), (0.55, 0.3), (1.45, 0.3), (1.46, 0.0))
    for x, a in pts:
        otf.AddPoint(x, a)
    ctf.AddRGBPoint(0.0, 1.0, 0.6, 0.2)
    ctf.AddRGBPoint(1.5, 1.0, 0.6, 0.2)
    prop.SetScalarOpacity(otf)
    prop.SetColor(ctf)
    prop.SetInterpolationTypeToLinear() if step else prop.SetInterpolationTypeToNearest()
    return prop


def main():
    failures = []

    def check(ok, what):
        print("%s: %s" % ("ok" if ok else "FAILED", what))
        if not ok:
            failures.append(what)

    n, radius = 40, 14.0
    labels = sphere_image(n, radius)
    scene = R.make_scene(labels, sphere_property(0.0), (160, 160), azimuth=30, elevation=20)
    made = []
    smooth, _ = R.render_with(ours(made, SmoothLabels=1), scene)
    check(made[0][0].GetGLErrorCount() == 0 and not made[0][1].errors, "smooth labels: no error")
    nearest, _ = R.render_with(ours([]), scene)
    # The reference: the indicator as float, linear, a step at 1/2.
    indicator = sphere_image(n, radius, dtype=np.float32)
    ref = R.render_reference(scene.renderer, scene.volume, indicator, sphere_property(0.005),
                             size=scene.size)
    p = R.psnr(smooth, ref)
    check(p >= LIMIT_REFERENCE, "two-label sphere: smooth labels vs the reference of the "
          "indicator's level 1/2: %.2f dB (limit %.0f; nearest labels %.2f)"
          % (p, LIMIT_REFERENCE, R.psnr(nearest, ref)))
    fine = sphere_image(n, radius, scale=4)
    scene_fine = R.make_scene(fine, sphere_property(0.0), (160, 160), azimuth=30, elevation=20)
    analytic, _ = R.render_with(ours([], SampleDistance=0.125), scene_fine)
    ps, pn = R.psnr(smooth, analytic), R.psnr(nearest, analytic)
    check(ps > pn, "against the analytic sphere (4x finer voxels): smooth %.2f dB, "
          "nearest %.2f dB" % (ps, pn))

    image = label_volume()
    scene = R.make_scene(image, label_property(True), (160, 160), azimuth=70, elevation=20,
                         zoom=1.2)
    made = []
    img, _ = R.render_with(ours(made, SmoothLabels=1), scene)
    check(green(img) == 0 and img.max() > 40 and made[0][0].GetGLErrorCount() == 0,
          "labels 1 and 5: no pixel of the absent label 3 (%d)" % green(img))

    shaded(check, labels, indicator, smooth)
    refusals(check, labels)
    print("%d failure(s)" % len(failures))
    return 1 if failures else 0


def shaded(check, labels, indicator, unlit):
    """Smooth labels lit by the occupancy gradient of each sample's label: for the
    two-label sphere that is the gradient of the indicator's trilinear interpolation, so
    VTK's ray caster shading the float indicator (a step at 1/2) at d = 0.05 is the
    picture (VTK, not the float64 reference: on this step the reference's shaded picture
    is 32.5 dB from VTK's and 32.1-32.3 from ours, the scalar path's as the labels', at
    any sampling down to 1/8 voxel; not yet explained)."""
    for go in (False, True):
        prop, fprop = sphere_property(0.0), sphere_property(0.005)
        for p in (prop, fprop):
            R.shade_property(p)
            if go:
                f = vtk.vtkPiecewiseFunction()
                f.AddPoint(0.0, 1.0)  # (over [0, R/4] = [0, 0.25])
                f.AddPoint(0.25, 0.3)
                p.SetGradientOpacity(f)
        scene = R.make_scene(labels, prop, (160, 160), azimuth=30, elevation=20)
        made = []
        img, _ = R.render_with(ours(made, SmoothLabels=1), scene)
        m, ev = made[0]
        fscene = R.make_scene(indicator, fprop, (160, 160), azimuth=30, elevation=20)
        ref, _ = R.render_with(R.gpu_raycast_factory(0.05), fscene)
        p = R.psnr(img, ref)
        what = "with a gradient opacity" if go else "shaded"
        other = R.psnr(img, shaded.last) if go else R.psnr(img, unlit)
        check(p >= LIMIT_SHADED and other < 40.0 and not ev.errors and not ev.warnings and
              m.GetGLErrorCount() == 0 and m.GetGradientTextureMemorySize() == 0,
              "smooth labels %s: %.2f dB from VTK shading the float indicator at d = 0.05 "
              "(limit %.0f), %.2f dB from the picture %s, no gradient texture (%d bytes)"
              % (what, p, LIMIT_SHADED, other, "shaded without it" if go else "unlit",
                 m.GetGradientTextureMemorySize()))
        shaded.last = img


def refusals(check, labels):
    rgba = vtk.vtkImageData()
    rgba.CopyStructure(labels)
    s = numpy_support.vtk_to_numpy(labels.GetPointData().GetScalars())
    rgba.GetPointData().SetScalars(numpy_support.numpy_to_vtk(
        np.stack([s, s, s, s], axis=1).astype(np.uint8), deep=1))
    dependent = sphere_property(0.0)
    dependent.IndependentComponentsOff()
    scene = R.make_scene(rgba, dependent, (96, 96))
    made = []
    img, _ = R.render_with(ours(made, SmoothLabels=1), scene)
    ev = made[0][1]
    check(len(ev.errors) >= 1 and "several components" in ev.errors[0] and img.max() == 0,
          "smooth labels with several components: an error, black")


if __name__ == "__main__":
    sys.exit(main())
