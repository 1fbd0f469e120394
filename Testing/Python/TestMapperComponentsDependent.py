"""Dependent components, LA and RGBA (docs/mapper.md "Components").

IndependentComponentsOff by VTK 9.1's rules (shared/MULTICOMPONENT.md 2, each verified
against VTK's rendering): LA takes its colour from slot 0's colour function of component
0 and its opacity from slot 0's opacity function of component 1 (over component 1's
range, with ScalarOpacityUnitDistance(1): slot 0's is ignored); RGBA takes the data's
colour (clamped) and the opacity of slot 0's function of component 3, looked up at the
*raw* alpha (unsigned char v / 255, float v: OTF over [lo, hi] at lo + raw (hi - lo)),
the larger types normalised per component. Volumes from the rotated phantom's scalars s
(the components differ and overlap; the box boundary transparent), against VTK's
vtkGPUVolumeRayCastMapper at sample distance 0.05, ours at the defaults and in
post-classification mode:
- LA float (colour s, opacity 0.5 s + 20; unit distances 3 (ignored) and 1.5);
- RGBA unsigned char (alpha 20..200), float (alpha 0.1..0.7) and double (normalised);
- RGBA with sharp opacity spikes: ours against VTK at its own sampling too (d = 0.5).
Then empty-space skipping on the opacity's channel (the raw alpha's mapping included: the
same picture as without); shading lights the slabs (no warning, another picture: against VTK in
TestMapperComponentsShaded.py), and the caches (LA: a change of the colour function remakes the colour
table only).
"""
import sys

import numpy as np
import vtk
from vtk.util import numpy_support

from preintegration import reference as R
from preintegration import vtkPreIntegratedVolumeMapper as Mapper
from TestMapperComponents import lit, remapped, with_image
from TestMapperComponents import ours_with_events as ours

FINE = 0.05
LIMIT = 45.0
LIMIT_SHARP = 40.0


def image_of(template, values, dtype):
    out = vtk.vtkImageData()
    out.CopyStructure(template)
    arr = numpy_support.numpy_to_vtk(np.ascontiguousarray(values.astype(dtype)), deep=1)
    arr.SetName("rgba")
    out.GetPointData().SetScalars(arr)
    return out


def la_scene():
    scene = R.standard_scene("rotated", "smooth", size=(128, 128), scalar_type="float32")
    s = numpy_support.vtk_to_numpy(scene.image.GetPointData().GetScalars()).astype(np.float64)
    image = image_of(scene.image, np.stack([s, 0.5 * s + 20.0], axis=1), np.float32)
    prop = vtk.vtkVolumeProperty()
    prop.IndependentComponentsOff()
    prop.SetInterpolationTypeToLinear()
    otf, _ = remapped(scene.property, 0.5, 20.0)  # the opacity over component 1's values
    ctf = vtk.vtkColorTransferFunction()  # over component 0's values
    for x, rgb in ((0.0, (0.1, 0.2, 0.9)), (100.0, (0.2, 0.9, 0.3)), (180.0, (1.0, 0.8, 0.1)),
                   (255.0, (1.0, 0.2, 0.2))):
        ctf.AddRGBPoint(x, *rgb)
    prop.SetScalarOpacity(otf)
    prop.SetColor(ctf)
    prop.SetScalarOpacityUnitDistance(0, 3.0)  # ignored (VTK's rule)
    prop.SetScalarOpacityUnitDistance(1, 1.5)
    return with_image(scene, image, prop)


def rgba_scene(kind, tf="smooth"):
    scene = R.standard_scene("rotated", tf, size=(128, 128), scalar_type="float32")
    s = numpy_support.vtk_to_numpy(scene.image.GetPointData().GetScalars()).astype(np.float64)
    t = s / 255.0
    colour = np.stack([t, 1.0 - t, 0.5 + 0.5 * np.sin(6.0 * t)], axis=1)
    if kind == "uchar":
        alpha = 20.0 + 180.0 * t  # the raw alpha v / 255 spans 20/255 .. 200/255
        values, dtype, lo, hi = np.concatenate([255.0 * colour, alpha[:, None]], 1), np.uint8, 20.0, 200.0
        raw_lo, raw_hi = 20.0 / 255.0, 200.0 / 255.0
    elif kind == "float":
        alpha = 0.1 + 0.6 * t
        values, dtype, lo, hi = np.concatenate([colour, alpha[:, None]], 1), np.float32, 0.1, 0.7
        raw_lo, raw_hi = 0.1, 0.7
    else:  # double: normalised per component on the CPU (the raw alpha spans 0 .. 1)
        alpha = 5.0 + 10.0 * t
        values, dtype, lo, hi = np.concatenate([2.0 * colour, alpha[:, None]], 1), np.float64, 5.0, 15.0
        raw_lo, raw_hi = 0.0, 1.0
    image = image_of(scene.image, values, dtype)
    # The scene's opacity function of s, as a function of the opacity lookup's value
    # lo + raw (hi - lo) (VTK's rule): so that it shows the phantom's features.
    a = (hi - lo) * (raw_hi - raw_lo) / 255.0
    b = lo + (hi - lo) * raw_lo
    otf, _ = remapped(scene.property, a, b)
    prop = vtk.vtkVolumeProperty()
    prop.IndependentComponentsOff()
    prop.SetInterpolationTypeToLinear()
    prop.SetScalarOpacity(otf)
    prop.SetScalarOpacityUnitDistance(3, 1.5)
    return with_image(scene, image, prop)


def main():
    failures = []

    def check(ok, what):
        print("%s: %s" % ("ok" if ok else "FAILED", what))
        if not ok:
            failures.append(what)

    cases = [("LA float", la_scene(), LIMIT), ("RGBA uchar", rgba_scene("uchar"), LIMIT),
             ("RGBA float", rgba_scene("float"), LIMIT),
             ("RGBA double", rgba_scene("double"), LIMIT),
             ("RGBA float, sharp", rgba_scene("float", "sharp"), LIMIT_SHARP)]
    for label, scene, limit in cases:
        ref, _ = R.render_with(R.gpu_raycast_factory(FINE), scene)
        for mode, name in ((Mapper.PreIntegrated, "pre"), (Mapper.PostClassification, "post")):
            made = []
            img, _ = R.render_with(ours(made, ClassificationMode=mode), scene)
            m, ev = made[0]
            p = R.psnr(img, ref)
            # (Post-classification on sharp spikes: a ray caster's sampling, measured 38.5.)
            lim = limit if name == "pre" or "sharp" not in label else 34.0
            check(p >= lim and lit(img) > 500 and m.GetGLErrorCount() == 0 and not ev.errors,
                  "%s, %s: %.2f dB vs VTK d=%.2f (limit %.0f), lit %d"
                  % (label, name, p, FINE, lim, lit(img)))
        if "sharp" in label:
            coarse, _ = R.render_with(R.gpu_raycast_factory(0.5), scene)
            pc = R.psnr(coarse, ref)
            check(pc < LIMIT_SHARP, "%s: VTK at our sample distance (0.5): %.2f dB" % (label, pc))

    for label, scene in (("LA", la_scene()), ("RGBA uchar", rgba_scene("uchar")),
                         ("RGBA float, sharp", rgba_scene("float", "sharp"))):
        made = []
        on, _ = R.render_with(ours(made), scene)
        skipped = made[0][0].GetLastSkippedBrickFraction()
        off, _ = R.render_with(ours([], SkipEmptySpace=0), scene)
        p = R.psnr(on, off)
        check(skipped > 0.2 and p >= 70.0, "%s: empty-space skipping on the opacity channel: "
              "%.0f %% skipped, %.2f dB against it off (>= 70)" % (label, 100.0 * skipped, p))

    # (The other blend modes: TestVTKComponentPorts.py, TestMapperDependentIsoSurface.py.)
    scene = rgba_scene("float")
    unlit, _ = R.render_with(ours([]), scene)
    scene.property.ShadeOn()
    made = []
    img, _ = R.render_with(ours(made), scene)
    scene.window.Render()
    m, ev = made[0]
    check(not ev.warnings and not ev.errors and R.psnr(img, unlit) < 30.0 and lit(img) > 500,
          "shaded RGBA: no warning, lit (%.2f dB from the unlit picture)" % R.psnr(img, unlit))
    scene.property.ShadeOff()

    scene = la_scene()
    made = []
    R.render_with(ours(made), scene)
    m = made[0][0]
    scene.window.Render()
    tables, uploads = m.GetTableUploadCount(), m.GetVolumeUploadCount()
    scene.property.GetRGBTransferFunction(0).AddRGBPoint(140.0, 0.9, 0.1, 0.9)
    before = R.grab_rgb(scene.window)
    scene.window.Render()
    check(m.GetTableUploadCount() == tables + 1 and m.GetVolumeUploadCount() == uploads and
          not np.array_equal(before, R.grab_rgb(scene.window)),
          "LA: a colour change remakes the colour table only, another picture")
    print("%d failure(s)" % len(failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
