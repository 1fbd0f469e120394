"""A label volume with nearest interpolation: exactly the labels present (issue 17, item 5).

Labels 1 (left half) and 5 (right half) of a 48^3 volume, 0 outside a centred block;
a categorical transfer function (each label its own colour and opacity over +-0.45 of its
value) that gives label 3 -- absent from the volume -- an opaque green. With nearest
interpolation the scalar along a ray is piecewise constant; a pre-integrated slab from
label 1 to label 5 must not integrate through 3 (the linear-in-the-slab table lookup did:
a green seam along the boundary). Checks, ours at the defaults and at one sample per slab,
shaded and not: no green pixel at all (a seam would be thousands: 7,160 before), the
picture against VTK's GPU ray caster with nearest interpolation at sample distance 0.05
(>= 45 dB unshaded, measured 51.2, 10.7 before; shaded >= 37, see LIMIT_VTK_SHADED), and linear interpolation still integrating through label 3
(the green seam is what linear interpolation means, and VTK's ray caster shows it too).
"""
import sys

import numpy as np
import vtk
from vtk.util import numpy_support

from preintegration import reference as R
from preintegration import vtkPreIntegratedVolumeMapper as Mapper

LABELS = {1: ((0.9, 0.2, 0.2), 0.08), 3: ((0.1, 1.0, 0.1), 1.0), 5: ((0.2, 0.3, 0.9), 0.08)}
LIMIT_VTK = 45.0
# Shaded: VTK differences nearest-interpolated fetches for its normals (staircase normals on
# the blocks' faces), ours reads the gradient texture with the volume's filtering; measured
# 39.5 dB, the labels' blocks themselves the same (the unshaded pictures: 51.2 dB).
LIMIT_VTK_SHADED = 37.0


def label_volume(n=48):
    data = np.zeros((n, n, n), dtype=np.uint8)
    lo, hi = n // 6, n - n // 6
    data[lo:hi, lo:hi, lo:n // 2] = 1
    data[lo:hi, lo:hi, n // 2:hi] = 5
    img = vtk.vtkImageData()
    img.SetDimensions(n, n, n)
    arr = numpy_support.numpy_to_vtk(data.reshape(-1), deep=1)
    arr.SetName("labels")
    img.GetPointData().SetScalars(arr)
    return img


def label_property(nearest, shade=False):
    otf, ctf = vtk.vtkPiecewiseFunction(), vtk.vtkColorTransferFunction()
    otf.AddPoint(0.0, 0.0)
    ctf.AddRGBPoint(0.0, 0.0, 0.0, 0.0)
    for label in range(1, 6):
        rgb, alpha = LABELS.get(label, ((0.0, 0.0, 0.0), 0.0))
        for x, a in ((label - 0.46, 0.0), (label - 0.45, alpha), (label + 0.45, alpha),
                     (label + 0.46, 0.0)):
            otf.AddPoint(x, a)
            ctf.AddRGBPoint(x, *rgb)
    prop = vtk.vtkVolumeProperty()
    prop.SetScalarOpacity(otf)
    prop.SetColor(ctf)
    prop.SetInterpolationType(vtk.VTK_NEAREST_INTERPOLATION if nearest
                              else vtk.VTK_LINEAR_INTERPOLATION)
    if shade:
        prop.ShadeOn()
        prop.SetAmbient(0.4)
        prop.SetDiffuse(0.6)
    return prop


def green(img):
    """Pixels where green clearly dominates (label 3's colour)."""
    r, g, b = (img[..., k].astype(int) for k in range(3))
    return int(((g > 40) & (g > 2 * r) & (g > 2 * b)).sum())


def main():
    failures = []

    def check(ok, what):
        print("%s: %s" % ("ok" if ok else "FAILED", what))
        if not ok:
            failures.append(what)

    image = label_volume()
    for shade in (False, True):
        prop = label_property(True, shade)
        scene = R.make_scene(image, prop, (160, 160), azimuth=70, elevation=20, zoom=1.2)
        gpu = R.gpu_raycast_factory(0.05)
        ref, _ = R.render_with(gpu, scene)
        check(green(ref) == 0, "shade %d: VTK's nearest picture has no green" % shade)
        for label, settings in (("defaults", {}), ("one sample per slab", {"SamplesPerSlab": 1})):
            made = []

            def ours():
                m = Mapper()
                m.CheckGLErrorsOn()
                for k, v in settings.items():
                    getattr(m, "Set" + k)(v)
                made.append(m)
                return m
            img, _ = R.render_with(ours, scene)
            p = R.psnr(img, ref)
            limit = LIMIT_VTK_SHADED if shade else LIMIT_VTK
            check(green(img) == 0 and p >= limit and made[0].GetGLErrorCount() == 0,
                  "shade %d, %s: %d green pixels, %.2f dB vs VTK nearest d=0.05 (limit %.0f)"
                  % (shade, label, green(img), p, limit))
    # Linear interpolation does pass through label 3 at the boundary, in VTK too.
    scene = R.make_scene(image, label_property(False), (160, 160), azimuth=70, elevation=20,
                         zoom=1.2)
    img, _ = R.render_with(Mapper, scene)
    ref, _ = R.render_with(R.gpu_raycast_factory(0.05), scene)
    check(green(img) > 100 and green(ref) > 100,
          "linear interpolation: the seam of label 3 (ours %d, VTK %d green pixels)"
          % (green(img), green(ref)))
    print("%d failure(s)" % len(failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
