"""Ports of VTK 9.1's shaded and gradient-opacity multi-component tests, with
vtkPreIntegratedVolumeMapper (Rendering/Volume/Testing/Cxx at v9.1.0).

usage: TestVTKShadedComponentPorts.py PORT [--save]

As TestVTKScriptPorts.py: each port is our Python rewrite of one of VTK's tests, the
script's own calls sent to the mapper it receives. It is rendered three times: by VTK's
vtkGPUVolumeRayCastMapper at fine sampling (0.05 voxel, 0.1 for the 100^3 volume; no
jitter; the reference), by ours
with the script's settings, and by ours at our defaults (SampleDistance automatic); both of
ours must exceed the port's limits against the reference. VTK's vase_4comp.vti (an RGBA
unsigned char vase) is not here: the vase ports draw a synthetic one (a shell of
revolution, its colours varying around and up, alpha the shell's density; say so in
their output), or VTK's file when PREINTEGRATION_VTK_DATA names a directory that holds
Data/vase_4comp.vti. TestGPURayCastTwoComponentsGradient sets a gradient opacity on both
components: VTK multiplies every slot's function at each component's gradient
(shared/MULTICOMPONENT.md 1.4), ours takes each component's own (docs/decisions.md), so
VTK's reference is given functions whose product is ours (the square root of each).
"""
import argparse
import os
import sys

import numpy as np
import vtk
from vtk.util import numpy_support

from preintegration import reference as R
from preintegration import vtkPreIntegratedVolumeMapper
from TestVTKScriptPorts import FINE, offscreen_window, vtk_fine


def image_of(field, dims, vtk_type=None):
    image = vtk.vtkImageData()
    image.SetDimensions(*dims)
    arr = numpy_support.numpy_to_vtk(np.ascontiguousarray(field), deep=1,
                                     array_type=vtk_type)
    image.GetPointData().SetScalars(arr)
    return image


def vase():
    """VTK's Data/vase_4comp.vti if PREINTEGRATION_VTK_DATA has it, else a synthetic RGBA
    unsigned char vase (64 x 64 x 80): (image, what it is)."""
    root = os.environ.get("PREINTEGRATION_VTK_DATA", "")
    path = os.path.join(root, "Data", "vase_4comp.vti")
    if root and os.path.exists(path):
        reader = vtk.vtkXMLImageDataReader()
        reader.SetFileName(path)
        reader.Update()
        return reader.GetOutput(), path
    nx, ny, nz = 64, 80, 64  # upright: its axis along y, the default view's up
    z, y, x = np.mgrid[0:nz, 0:ny, 0:nx].astype(np.float64)
    rho = np.hypot(x - 31.5, z - 31.5)
    theta = np.arctan2(z - 31.5, x - 31.5)
    radius = 12.0 + 9.0 * np.sin(np.pi * (y - 6.0) / 90.0 * 1.6) + 3.0 * np.cos(y / 7.0)
    inside = (y >= 6.0) & (y <= 72.0)
    shell = np.exp(-((rho - radius) / 1.6) ** 2) * inside
    base = np.exp(-((y - 6.0) / 1.2) ** 2) * (rho <= radius)
    density = np.clip(np.maximum(shell, base), 0.0, 1.0)
    red = density * (0.55 + 0.45 * np.cos(3.0 * theta))
    green = density * (0.2 + 0.7 * y / ny)
    blue = density * 0.6
    rgba = np.stack([red, green, blue, density], axis=-1).reshape(-1, 4)
    image = image_of(np.rint(255.0 * rgba).astype(np.uint8), (nx, ny, nz))
    return image, "a synthetic vase (vase_4comp.vti is not here)"


def window_with(mapper, prop, background=None):
    volume = vtk.vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    win = offscreen_window(301, 300)
    ren = vtk.vtkRenderer()
    if background:
        ren.SetBackground(*background)
    win.AddRenderer(ren)
    ren.AddVolume(volume)
    ren.ResetCamera()
    return win, ren, volume


def four_components_dependent_gradient(cls, settle):
    """TestGPURayCastFourComponentsDependentGradient.cxx: the RGBA vase, opacity (0, 0) to
    (255, 1) of the alpha, a gradient opacity (30, 0) to (255, 1) (of the red channel's
    gradient, VTK's rule), unshaded, SampleDistance 0.5."""
    image, what = vase()
    mapper = cls()
    mapper.AutoAdjustSampleDistancesOff()
    mapper.SetSampleDistance(0.5)
    settle(mapper)
    mapper.SetInputData(image)
    pf, pf1 = vtk.vtkPiecewiseFunction(), vtk.vtkPiecewiseFunction()
    pf.AddPoint(0, 0)
    pf.AddPoint(255, 1)
    pf1.AddPoint(30, 0)
    pf1.AddPoint(255, 1)
    prop = vtk.vtkVolumeProperty()
    prop.IndependentComponentsOff()
    prop.SetScalarOpacity(pf)
    prop.SetGradientOpacity(pf1)
    win, ren, volume = window_with(mapper, prop)
    win.Render()
    return win, [image, mapper, prop, pf, pf1, volume, ren], what


def two_components_gradient(vtk_rule):
    """TestGPURayCastTwoComponentsGradient.cxx: 35^3 double, both components 0 left of the
    middle and 1 right of it, independent, red and blue colour ramps, opacity ramps to 1,
    a gradient opacity ramp (0, 0) to (1, 1) on each, the default (nearest) interpolation,
    SampleDistance 0.9. vtk_rule: the gradient opacities as VTK's reference needs them
    (the square root of ours on each slot: VTK multiplies them)."""
    def build(cls, settle):
        n = 35
        z, y, x = np.mgrid[0:n, 0:n, 0:n].astype(np.float64)
        half = (x >= n // 2).astype(np.float64).ravel()
        image = image_of(np.stack([half, half], axis=1), (n, n, n))
        mapper = cls()
        mapper.AutoAdjustSampleDistancesOff()
        mapper.SetSampleDistance(0.9)
        settle(mapper)
        mapper.SetInputData(image)
        prop = vtk.vtkVolumeProperty()
        prop.IndependentComponentsOn()
        keep = [image, mapper, prop]
        for i, rgb in enumerate(((1, 0, 0), (0, 0, 1))):
            ctf, pf, go = (vtk.vtkColorTransferFunction(), vtk.vtkPiecewiseFunction(),
                           vtk.vtkPiecewiseFunction())
            ctf.AddRGBPoint(0.0, 0.0, 0.0, 0.0)
            ctf.AddRGBPoint(1.0, *rgb)
            pf.AddPoint(0.0, 0.0)
            pf.AddPoint(1.0, 1.0)
            if vtk_rule:  # sqrt(x) up to the table's end, 0.25 (a quarter of the range 1)
                for k in range(65):
                    t = k / 64.0
                    go.AddPoint(0.25 * t * t, 0.5 * t)
                go.AddPoint(1.0, 1.0)
            else:
                go.AddPoint(0.0, 0.0)
                go.AddPoint(1.0, 1.0)
            prop.SetColor(i, ctf)
            prop.SetScalarOpacity(i, pf)
            prop.SetGradientOpacity(i, go)
            keep += [ctf, pf, go]
        win, ren, volume = window_with(mapper, prop)
        win.Render()
        return win, keep + [volume, ren], ""
    return build


def two_components_dependent_gradient(cls, settle):
    """TestGPURayCastTwoComponentsDependentGradient.cxx: 30^3 double LA, four quadrants in
    x and y ((0, 0), (0.25, 25), (0.5, 50), (1, 100)), colour from component 0, opacity a
    constant 0.1 of component 1, gradient opacity (0, 0.2) to (30, 1) (of component 0's
    gradient over a quarter of component 1's range, VTK's rule), unshaded, the default
    (nearest) interpolation, SampleDistance 0.5."""
    n = 30
    z, y, x = np.mgrid[0:n, 0:n, 0:n].astype(np.float64)
    right, top = x >= n // 2, y >= n // 2
    c0 = np.where(right, np.where(top, 1.0, 0.5), np.where(top, 0.25, 0.0)).ravel()
    image = image_of(np.stack([c0, 100.0 * c0], axis=1), (n, n, n))
    mapper = cls()
    mapper.AutoAdjustSampleDistancesOff()
    mapper.SetSampleDistance(0.5)
    settle(mapper)
    mapper.SetInputData(image)
    ctf1, ctf2 = vtk.vtkColorTransferFunction(), vtk.vtkColorTransferFunction()
    ctf1.AddRGBPoint(0.0, 0.0, 0.0, 1.0)
    ctf1.AddRGBPoint(0.5, 0.0, 1.0, 0.0)
    ctf1.AddRGBPoint(1.0, 1.0, 0.0, 0.0)
    ctf2.AddRGBPoint(0.0, 0.0, 0.0, 0.0)
    ctf2.AddRGBPoint(1.0, 0.0, 0.0, 1.0)
    pf1, pf2 = vtk.vtkPiecewiseFunction(), vtk.vtkPiecewiseFunction()
    pf1.AddPoint(0.0, 0.1)
    pf1.AddPoint(100.0, 0.1)
    pf2.AddPoint(0.0, 0.2)
    pf2.AddPoint(30.0, 1.0)
    prop = vtk.vtkVolumeProperty()
    prop.IndependentComponentsOff()
    prop.SetColor(0, ctf1)
    prop.SetColor(1, ctf2)
    prop.SetScalarOpacity(0, pf1)
    prop.SetGradientOpacity(0, pf2)
    win, ren, volume = window_with(mapper, prop)
    win.Render()
    return win, [image, mapper, prop, ctf1, ctf2, pf1, pf2, volume, ren], ""


def independent_components_light_parameters(cls, settle):
    """TestGPURayCastIndependentComponentsLightParameters.cxx: 100^3 double, three
    overlapping spheres (0.33 inside), independent, green ramps, opacity ramps to 0.2,
    ShadeOn with a material per component (0.2/0.9/0.4/10, 0.5/0.3/0.1/1, 0.7/0.9/0.4/10),
    the default (nearest) interpolation, SampleDistance 0.9, the camera zoomed 1.5."""
    n = 100
    z, y, x = np.mgrid[0:n, 0:n, 0:n].astype(np.float64)
    c1 = n // 3
    centres = [(c1, n // 2, n // 2), (2 * c1, n // 2, n // 2), (n // 2, n // 3, n // 2)]
    field = np.stack([0.33 * ((x - cx) ** 2 + (y - cy) ** 2 + (z - cz) ** 2 <= c1 ** 2)
                      .astype(np.float64).ravel() for cx, cy, cz in centres], axis=1)
    image = image_of(field, (n, n, n))
    mapper = cls()
    mapper.AutoAdjustSampleDistancesOff()
    mapper.SetSampleDistance(0.9)
    settle(mapper)
    mapper.SetInputData(image)
    prop = vtk.vtkVolumeProperty()
    prop.IndependentComponentsOn()
    keep = [image, mapper, prop]
    for i in range(3):
        ctf, pf = vtk.vtkColorTransferFunction(), vtk.vtkPiecewiseFunction()
        ctf.AddRGBPoint(0.0, 0.0, 0.0, 0.0)
        ctf.AddRGBPoint(1.0, 0.0, 1.0, 0.0)
        pf.AddPoint(0.0, 0.0)
        pf.AddPoint(1.0, 0.2)
        prop.SetColor(i, ctf)
        prop.SetScalarOpacity(i, pf)
        keep += [ctf, pf]
    prop.ShadeOn()
    for i, (a, d, s, p) in enumerate(((0.2, 0.9, 0.4, 10.0), (0.5, 0.3, 0.1, 1.0),
                                      (0.7, 0.9, 0.4, 10.0))):
        prop.SetAmbient(i, a)
        prop.SetDiffuse(i, d)
        prop.SetSpecular(i, s)
        prop.SetSpecularPower(i, p)
    win, ren, volume = window_with(mapper, prop)
    win.Render()
    ren.GetActiveCamera().Zoom(1.5)
    win.Render()
    return win, keep + [volume, ren], ""


def dependent_components_light_parameters(cls, settle):
    """TestGPURayCastDependentComponentsLightParameters.cxx: the RGBA vase, opacity (0, 0)
    to (255, 1), ShadeOn, ambient 0.1, diffuse 0.9, specular 0.4, power 10 (of slot 0, VTK's
    rule for dependent components), the background (0.1, 0.4, 0.2), the mapper's defaults
    otherwise."""
    image, what = vase()
    mapper = cls()
    mapper.SetBlendModeToComposite()
    settle(mapper)
    mapper.SetInputData(image)
    opacity = vtk.vtkPiecewiseFunction()
    opacity.AddPoint(0, 0)
    opacity.AddPoint(255, 1)
    prop = vtk.vtkVolumeProperty()
    prop.IndependentComponentsOff()
    prop.ShadeOn()
    prop.SetScalarOpacity(opacity)
    prop.SetAmbient(0.1)
    prop.SetDiffuse(0.9)
    prop.SetSpecular(0.4)
    prop.SetSpecularPower(10.0)
    win, ren, volume = window_with(mapper, prop, background=(0.1, 0.4, 0.2))
    win.Render()
    return win, [image, mapper, prop, opacity, volume, ren], what


def linear(build):
    """The port's scene with linear interpolation (VTK's tests keep the property's default,
    nearest): the same frame rendered again after SetInterpolationTypeToLinear."""
    def variant(cls, settle):
        win, keep, what = build(cls, settle)
        for obj in keep:
            if isinstance(obj, vtk.vtkVolumeProperty):
                obj.SetInterpolationTypeToLinear()
        win.Render()
        return win, keep, what
    return variant


def our_defaults(m):
    m.SetAutoAdjustSampleDistances(False)
    m.SetSampleDistance(0.0)  # automatic: two samples per voxel


# name: (build, VTK's reference build, VTK's sample distance in voxels, limit of ours with
# the script's settings, limit of ours at our defaults), both against VTK at that distance.
# With VTK's (nearest) interpolation: NEAREST_LIMITS (below); each port again
# with linear interpolation ("-linear"), against 45 dB.
PORTS = {
    "four-components-dependent-gradient":
        (four_components_dependent_gradient, four_components_dependent_gradient, FINE),
    "two-components-gradient":
        (two_components_gradient(False), two_components_gradient(True), FINE),
    "two-components-dependent-gradient":
        (two_components_dependent_gradient, two_components_dependent_gradient, FINE),
    # 100^3, three components: VTK at 0.1 voxel (at 0.05 it takes minutes on llvmpipe).
    "independent-components-light-parameters":
        (independent_components_light_parameters, independent_components_light_parameters,
         0.1),
    "dependent-components-light-parameters":
        (dependent_components_light_parameters, dependent_components_light_parameters, FINE),
}
# Nearest interpolation: VTK differentiates nearest texels at +-n/(n-1) voxel, which puts
# thin bands of gradient beside every step that a texel's own difference has not; ours
# differences the same texels (NEAREST_GRADIENT). Compared over the pixels VTK defines
# (vtk_defined: not the rays along a texel face, a tie), against 45 dB, or where ours
# misses that, VTK's own agreement at half its step less OWN_SLACK (vtk_own_agreement).
# Measured (VTK 9.1, script / defaults, over the defined pixels; all pixels in brackets):
# four-components-dependent-gradient 46.39 (45.00), two-components-gradient 67.93 / 67.42,
# two-components-dependent-gradient 59.21 (35.85: its boundary column, a tie),
# independent-components-light-parameters 54.41 / 51.63, dependent-components-light-
# parameters 44.97 (44.66; VTK's own 0.05 vs 0.025: 42.94). VTK 9.7: 44.36 (VTK's own
# 44.62), 67.93 / 67.42, 59.21, 55.23 / 52.14, 44.18 (42.94).
NEAREST_LIMITS = dict((name, (45.0, 45.0)) for name in PORTS)
OWN_SLACK = 1.0  # dB (vtk_own_agreement); VTK 9.7: four-components-dependent-gradient 44.36
# against VTK's own 44.62
for _name in list(PORTS):
    _b, _r, _d = PORTS[_name]
    PORTS[_name] = (_b, _r, _d) + NEAREST_LIMITS[_name]
    PORTS[_name + "-linear"] = (linear(_b), linear(_r), _d, 45.0, 45.0)


def vtk_defined(win, keep, ref):
    """The pixels VTK's picture defines under nearest interpolation: those that do not change
    when its volume moves by 1/1000 voxel either way along (1, 1, 1). A ray running exactly
    along a texel face is a tie that either side answers (VTK's own picture flips there)."""
    volume = [o for o in keep if isinstance(o, vtk.vtkVolume)][0]
    spacing = min(volume.GetMapper().GetInput().GetSpacing())
    position = volume.GetPosition()
    shifted = []
    for sign in (1.0, -1.0):
        volume.SetPosition(*[x + sign * 1e-3 * spacing for x in position])
        win.Render()
        shifted.append(R.grab_rgb(win).astype(int))
    volume.SetPosition(*position)
    return np.abs(shifted[0] - shifted[1]).sum(-1) <= 6


def vtk_own_agreement(build_ref, fine, ref, defined):
    """How well VTK defines its picture: its agreement with itself at half the step (dB,
    over the defined pixels). With nearest interpolation and gradient opacity it converges
    slowly (VTK 9.1: four-components-dependent-gradient 44.2, dependent-components-light-
    parameters 42.9 between 0.05 and 0.025 voxel; at 0.0125 they move further, 38.5 and 39.0
    from 0.05), and no other renderer can be held closer to it than that. Its two pictures
    share every other sample, so the figure flatters VTK: OWN_SLACK allows for that."""
    win, keep, _ = build_ref(vtk.vtkGPUVolumeRayCastMapper, vtk_fine(0.5 * fine / FINE))
    half = R.grab_rgb(win)
    win.Finalize()
    p = R.psnr(half[defined], ref[defined])
    print("VTK at d=%g vs d=%g voxel: %.2f dB over the defined pixels" % (fine, 0.5 * fine, p))
    return p


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("port", choices=sorted(PORTS))
    ap.add_argument("--save", action="store_true", help="write PNGs to PREINTEGRATION_TEMP_DIR")
    args = ap.parse_args(argv)
    build, build_ref, fine, limit_script, limit_defaults = PORTS[args.port]
    warnings, errors = [], []

    @vtk.calldata_type(vtk.VTK_STRING)
    def on_warning(_o, _e, text):
        warnings.append(text)

    @vtk.calldata_type(vtk.VTK_STRING)
    def on_error(_o, _e, text):
        errors.append(text)

    made = []

    def ours_class():
        m = vtkPreIntegratedVolumeMapper()
        m.CheckGLErrorsOn()
        m.AddObserver("WarningEvent", on_warning)
        m.AddObserver("ErrorEvent", on_error)
        made.append(m)
        return m

    images = {}
    for name, settle in (("script", lambda m: None), ("defaults", our_defaults)):
        win, keep, what = build(ours_class, settle)
        images[name] = R.grab_rgb(win)
        win.Finalize()
    if what:
        print("data:", what)
    win_ref, keep_ref, _ = build_ref(vtk.vtkGPUVolumeRayCastMapper, vtk_fine(fine / FINE))
    ref = R.grab_rgb(win_ref)
    nearest = not args.port.endswith("-linear")
    defined = vtk_defined(win_ref, keep_ref, ref) if nearest else np.ones(ref.shape[:2], bool)
    win_ref.Finalize()
    background = ref[0, 0].astype(int)
    failures = []
    own = None
    for name, limit in (("script", limit_script), ("defaults", limit_defaults)):
        p = R.psnr(images[name][defined], ref[defined])
        if nearest and p < limit and own is None:
            own = vtk_own_agreement(build_ref, fine, ref, defined)
        if nearest and p < limit:
            limit = min(limit, own - OWN_SLACK)
        print("%s: ours (%s) vs vtkGPUVolumeRayCastMapper d=%g voxel: %.2f dB (limit %.1f)%s"
              % (args.port, "the script's settings" if name == "script" else "our defaults",
                 fine, p, limit, "; over the %d of %d pixels VTK defines (all: %.2f dB)"
                 % (defined.sum(), defined.size, R.psnr(images[name], ref)) if nearest else ""))
        if not p > limit:
            failures.append("%s: %.2f dB <= %.1f dB" % (name, p, limit))
    if args.save:
        out = os.environ.get("PREINTEGRATION_TEMP_DIR", ".")
        os.makedirs(out, exist_ok=True)
        for name, img in (("ours", images["script"]), ("defaults", images["defaults"]),
                          ("vtk", ref)):
            R.save_png(img, os.path.join(out, "ShadedPort_%s_%s.png" % (args.port, name)))
    for w in warnings:
        print("  warning:", w.strip().splitlines()[-1])
    if errors or warnings:
        failures.append("errors %s, warnings %s" % (errors, warnings))
    if any(m.GetGLErrorCount() for m in made):
        failures.append("OpenGL errors")
    drawn = np.count_nonzero(np.abs(ref.astype(int) - background).sum(-1) > 6)
    if drawn < 200:
        failures.append("VTK's picture is empty: nothing to compare")
    if failures:
        sys.exit("FAILED: " + "; ".join(failures))
    print("ok")


if __name__ == "__main__":
    main()
