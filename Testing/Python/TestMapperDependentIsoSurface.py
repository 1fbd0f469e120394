"""The isosurface blend mode with dependent components, LA and RGBA (issue 17 items 2, 8;
docs/mapper.md "Components", docs/decisions.md).

VTK 9.1's rule for where the surface is: the iso-values normalized over component 0's
range, crossed by component 0 (RGBA's red). What a hit shows is ours: the sample at the
hit, its colour (RGBA: its rgb; LA: slot 0's colour of component 0) and slot 0's opacity
of its alpha (component 3, LA's 1). VTK 9.1 classifies vec4(iso-value) there, so its RGBA
surfaces are grey and take the alpha's function at the red iso-value: a defect.
1. Against VTK's ray caster (d = 0.05) where the two rules agree: every component equal
   (RGBA float over [0, 1], LA float), two iso-values, unlit and shaded; ours at the
   defaults, post-classification and SamplesPerSlab 3: at least LIMIT dB; shaded in
   bricks at least SAME dB from one texture.
2. Against the analytic picture (parallel view along z): RGBA unsigned char, red a ramp
   along z (one hit per ray, at red 102.5), green and blue constant, alpha a ramp along x
   under a linear opacity function: each pixel c a(alpha(x)) within TOLERANCE of 255;
   VTK's grey picture of the same data printed beside.
"""
import sys

import numpy as np
import vtk
from vtk.util import numpy_support

from preintegration import reference as R
from preintegration import vtkPreIntegratedVolumeMapper as Mapper
from TestMapperComponents import lit, with_image
from TestMapperComponents import ours_with_events as ours
from TestMapperComponentsDependent import image_of

ISO = vtk.vtkVolumeMapper.ISOSURFACE_BLEND
FINE = 0.05
LIMIT = 45.0
SAME = 55.0  # dB, bricks against one texture (issue 12)
TOLERANCE = 2.0  # of 255, the analytic picture


def equal_scene(n):
    """The rotated phantom's t = s normalized to [0, 1] in every component: RGBA (float, so
    that VTK's raw texel is its normalized value) or LA (s itself)."""
    scene = R.standard_scene("rotated", "smooth", size=(128, 128), scalar_type="float32")
    s = numpy_support.vtk_to_numpy(scene.image.GetPointData().GetScalars()).astype(np.float64)
    lo, hi = s.min(), s.max()
    if n == 4:
        image, r = image_of(scene.image, np.stack([(s - lo) / (hi - lo)] * 4, 1), np.float32), (0.0, 1.0)
    else:
        image, r = image_of(scene.image, np.stack([s, s], 1), np.float32), (lo, hi)
    prop = vtk.vtkVolumeProperty()
    prop.IndependentComponentsOff()
    prop.SetInterpolationTypeToLinear()
    otf = vtk.vtkPiecewiseFunction()
    otf.AddPoint(r[0], 0.1)
    otf.AddPoint(r[1], 0.9)
    prop.SetScalarOpacity(otf)
    ctf = vtk.vtkColorTransferFunction()
    for f, rgb in ((0.0, (0.1, 0.2, 0.9)), (0.4, (0.2, 0.9, 0.3)), (0.7, (1.0, 0.8, 0.1)),
                   (1.0, (1.0, 0.2, 0.2))):
        ctf.AddRGBPoint(r[0] + f * (r[1] - r[0]), *rgb)
    prop.SetColor(ctf)
    prop.GetIsoSurfaceValues().SetValue(0, r[0] + 0.3 * (r[1] - r[0]))
    prop.GetIsoSurfaceValues().SetValue(1, r[0] + 0.55 * (r[1] - r[0]))
    return with_image(scene, image, prop)


def vtk_iso(distance=FINE):
    base = R.gpu_raycast_factory(distance)

    def make():
        m = base()
        m.SetBlendMode(ISO)
        return m
    return make


def main():
    failures = []

    def check(ok, what):
        print("%s: %s" % ("ok" if ok else "FAILED", what))
        if not ok:
            failures.append(what)

    for name, n in (("RGBA", 4), ("LA", 2)):
        scene = equal_scene(n)
        for shaded in (False, True):
            if shaded:
                R.shade_property(scene.property)
            ref, _ = R.render_with(vtk_iso(), scene)
            for label, settings in (("defaults", {}),
                                    ("post-classification",
                                     dict(ClassificationMode=Mapper.PostClassification)),
                                    ("3 samples per slab", dict(SamplesPerSlab=3))):
                made = []
                img, _ = R.render_with(ours(made, BlendMode=ISO, **settings), scene)
                m, ev = made[0]
                p = R.psnr(img, ref)
                check(p >= LIMIT and lit(img) > 1000 and not ev.errors and not ev.warnings and
                      m.GetGLErrorCount() == 0,
                      "%s equal components%s, %s: %.2f dB vs VTK at d=%.2f (limit %.0f)"
                      % (name, ", shaded" if shaded else "", label, p, FINE, LIMIT))
                if label == "defaults" and shaded:
                    made = []
                    bricked, _ = R.render_with(
                        ours(made, BlendMode=ISO, MaximumBrickSize=40), scene)
                    m, ev = made[0]
                    pb = R.psnr(bricked, img)
                    check(pb >= SAME and m.GetNumberOfVolumeBricks() > 1 and not ev.errors and
                          m.GetGLErrorCount() == 0,
                          "%s shaded in %d bricks: %.2f dB from one texture (limit %.0f)"
                          % (name, m.GetNumberOfVolumeBricks(), pb, SAME))
    analytic(check)
    print("%d failure(s)" % len(failures))
    return 1 if failures else 0


def ramp_scene():
    """52^3 voxels of spacing 1: red 5 k along z, green 200, blue 60, alpha 5 i along x
    (each spans 0 .. 255, so the raw texel is the value / 255); slot 0's opacity 0.2 +
    0.6 alpha / 255; a parallel camera looking down z."""
    scene = R.standard_scene("rotated", "smooth", size=(128, 128), scalar_type="float32")
    n = 52
    z, y, x = np.mgrid[0:n, 0:n, 0:n]
    values = np.stack([5 * z, np.full_like(z, 200), np.full_like(z, 60), 5 * x], -1)
    image = vtk.vtkImageData()
    image.SetDimensions(n, n, n)
    image = image_of(image, values.reshape(-1, 4), np.uint8)
    prop = vtk.vtkVolumeProperty()
    prop.IndependentComponentsOff()
    prop.SetInterpolationTypeToLinear()
    otf = vtk.vtkPiecewiseFunction()
    otf.AddPoint(0.0, 0.2)
    otf.AddPoint(255.0, 0.8)
    prop.SetScalarOpacity(otf)
    prop.GetIsoSurfaceValues().SetValue(0, 102.5)
    scene.volume.SetOrientation(0.0, 0.0, 0.0)  # (the phantom's scene turns its volume)
    scene.volume.SetPosition(0.0, 0.0, 0.0)
    scene.volume.SetOrigin(0.0, 0.0, 0.0)
    scene.volume.SetScale(1.0)
    scene.volume.SetUserMatrix(None)
    camera = scene.renderer.GetActiveCamera()
    camera.ParallelProjectionOn()
    centre = 0.5 * (n - 1)
    camera.SetFocalPoint(centre, centre, centre)
    camera.SetPosition(centre, centre, centre + 200.0)
    camera.SetViewUp(0.0, 1.0, 0.0)
    camera.SetParallelScale(30.0)
    camera.SetClippingRange(100.0, 300.0)
    return with_image(scene, image, prop), centre


def analytic(check):
    scene, centre = ramp_scene()
    h, w = 128, 128
    px = 60.0 / h  # world units a pixel
    xs = centre + (np.arange(w) + 0.5 - 0.5 * w) * px
    ys = centre - (np.arange(h) + 0.5 - 0.5 * h) * px  # (row 0 at the top)
    alpha = 0.2 + 0.6 * (5.0 * xs) / 255.0
    colour = np.array([102.5, 200.0, 60.0]) / 255.0
    expected = 255.0 * colour[None, None, :] * alpha[None, :, None] * np.ones((h, 1, 1))
    inside = ((xs[None, :] > 1.0) & (xs[None, :] < 50.0)) & ((ys[:, None] > 1.0) &
                                                               (ys[:, None] < 50.0))
    ref, _ = R.render_with(vtk_iso(0.1), scene)
    for label, settings in (("defaults", {}),
                            ("post-classification",
                             dict(ClassificationMode=Mapper.PostClassification))):
        made = []
        img, _ = R.render_with(ours(made, BlendMode=ISO, **settings), scene)
        m, ev = made[0]
        err = np.abs(img.astype(float) - expected)[inside].max()
        vtk_err = np.abs(ref.astype(float) - expected)[inside].max()
        check(err <= TOLERANCE and inside.sum() > 5000 and not ev.errors and
              m.GetGLErrorCount() == 0,
              "RGBA unsigned char ramps, %s: the hit's colour times the opacity of its alpha "
              "within %.2f of 255 over %d pixels (limit %.0f); VTK's grey surface %.0f off, its "
              "mean colour %s, ours %s" % (label, err, inside.sum(), TOLERANCE, vtk_err,
                                           np.round(ref[inside].mean(0)).astype(int).tolist(),
                                           np.round(img[inside].mean(0)).astype(int).tolist()))


if __name__ == "__main__":
    sys.exit(main())
