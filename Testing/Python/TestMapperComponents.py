"""Multi-component scalars rendered as one scalar (docs/mapper.md "Components").

A 3-component volume (float; three different fields, each over its own range: 255 - s,
s and 0.5 s + 20, s the rotated phantom's scalars) in three ways, each against VTK's
vtkGPUVolumeRayCastMapper at sample distance 0.05 on the same scene (VTK 9.1's rules,
shared/MULTICOMPONENT.md), ours at its defaults:
- independent components with one visible (weights 0, 0.6, 0; the other slots hold
  loud functions that must not show): VTK's lone-component rule (extinction tau / w,
  colour w^2 c); also identical to ours on the extracted component with that property,
  and against the float64 reference of it;
- VectorMode COMPONENT 2 (vtkSmartVolumeMapper's: slot 0's functions on component 2; VTK
  is given them copied into slot 2 with one-hot weights, as vtkSmartVolumeMapper does);
- VectorMode MAGNITUDE (VTK renders vtkImageMagnitude's output);
then shaded (the headlight, component 1's material) against VTK shaded; and the inputs
refused (dependent 3 components, VectorComponent beyond the components, 5 components) each with its error and nothing drawn, every weight 0
(nothing drawn, no error), IsRenderSupported for each, and the caches: an invisible
slot's change remakes no table, the visible one's does, a data change uploads again.
"""
import sys

import numpy as np
import vtk
from vtk.util import numpy_support

from preintegration import reference as R
from preintegration import vtkPreIntegratedVolumeMapper as Mapper
from TestMapperCompatibility import Events

FINE = 0.05
LIMIT_VTK = 45.0  # ours at the defaults vs VTK at d = 0.05
LIMIT_VTK_SHADED = 55.0  # 66.0 measured (41.6 before the lone specular was scaled by w^2)
LIMIT_REFERENCE = 45.0


def remapped(prop, a, b, slot=0):
    """Copies of slot's colour and opacity functions with each node x at a x + b."""
    otf, ctf = vtk.vtkPiecewiseFunction(), vtk.vtkColorTransferFunction()
    src_o, src_c = prop.GetScalarOpacity(slot), prop.GetRGBTransferFunction(slot)
    node = [0.0] * 4
    for i in range(src_o.GetSize()):
        src_o.GetNodeValue(i, node)
        otf.AddPoint(a * node[0] + b, node[1], node[2], node[3])
    node = [0.0] * 6
    for i in range(src_c.GetSize()):
        src_c.GetNodeValue(i, node)
        ctf.AddRGBPoint(a * node[0] + b, node[1], node[2], node[3], node[4], node[5])
    return otf, ctf


def loud_functions(lo, hi, rgb):
    otf, ctf = vtk.vtkPiecewiseFunction(), vtk.vtkColorTransferFunction()
    otf.AddPoint(lo, 0.3)
    otf.AddPoint(hi, 0.9)
    ctf.AddRGBPoint(lo, *rgb)
    ctf.AddRGBPoint(hi, *rgb)
    return otf, ctf


def three_components(image):
    s = numpy_support.vtk_to_numpy(image.GetPointData().GetScalars()).astype(np.float32)
    data = np.stack([255.0 - s, s, 0.5 * s + 20.0], axis=1)
    out = vtk.vtkImageData()
    out.CopyStructure(image)
    arr = numpy_support.numpy_to_vtk(np.ascontiguousarray(data), deep=1)
    arr.SetName("channels")
    out.GetPointData().SetScalars(arr)
    return out, data


def component_property(base, weight):
    """Slot 1: the scene's functions, weight w; slots 0 and 2 loud, weight 0."""
    prop = vtk.vtkVolumeProperty()
    prop.SetInterpolationTypeToLinear()
    prop.IndependentComponentsOn()
    for slot, (lo, hi, rgb) in ((0, (0.0, 255.0, (1, 0, 0))), (2, (20.0, 148.0, (0, 1, 0)))):
        otf, ctf = loud_functions(lo, hi, rgb)
        prop.SetScalarOpacity(slot, otf)
        prop.SetColor(slot, ctf)
        prop.SetComponentWeight(slot, 0.0)
    prop.SetScalarOpacity(1, base.GetScalarOpacity(0))
    prop.SetColor(1, base.GetRGBTransferFunction(0))
    prop.SetScalarOpacityUnitDistance(1, base.GetScalarOpacityUnitDistance(0))
    prop.SetComponentWeight(1, weight)
    return prop


def lone_equivalent(base, weight):
    """The one-component property of a lone component: unit distance u w, colour w^2 c."""
    prop = vtk.vtkVolumeProperty()
    prop.SetInterpolationTypeToLinear()
    prop.SetScalarOpacity(base.GetScalarOpacity(0))
    ctf = vtk.vtkColorTransferFunction()
    src = base.GetRGBTransferFunction(0)
    node = [0.0] * 6
    for i in range(src.GetSize()):
        src.GetNodeValue(i, node)
        ctf.AddRGBPoint(node[0], *[weight * weight * c for c in node[1:4]], node[4], node[5])
    prop.SetColor(ctf)
    prop.SetScalarOpacityUnitDistance(base.GetScalarOpacityUnitDistance(0) * weight)
    return prop


def with_image(scene, image, prop):
    scene.image = image
    scene.property = prop
    scene.volume.SetProperty(prop)
    return scene


def ours(made, **settings):
    def make():
        m = Mapper()
        m.CheckGLErrorsOn()
        for k, v in settings.items():
            getattr(m, "Set" + k)(v)
        made.append(m)
        return m
    return make


def ours_with_events(made, **settings):
    """A factory of our mapper (GL errors checked, each K=V calling SetK(V)); made receives
    (mapper, its Events) of each one made."""
    def make():
        m = Mapper()
        m.CheckGLErrorsOn()
        for k, v in settings.items():
            getattr(m, "Set" + k)(v)
        made.append((m, Events(m)))
        return m
    return make


def lit(img):
    return int((img.max(axis=2) > 4).sum())


def main():
    failures = []

    def check(ok, what):
        print("%s: %s" % ("ok" if ok else "FAILED", what))
        if not ok:
            failures.append(what)

    scene = R.standard_scene("rotated", "smooth", size=(128, 128), scalar_type="float32")
    base = scene.property
    single = scene.image
    multi, data = three_components(single)
    w = 0.6
    vtk_fine = R.gpu_raycast_factory(FINE)

    # 1. Independent components, one visible.
    with_image(scene, multi, component_property(base, w))
    ref_vtk, _ = R.render_with(vtk_fine, scene)
    made = []
    img, _ = R.render_with(ours(made), scene)
    p = R.psnr(img, ref_vtk)
    check(p >= LIMIT_VTK and lit(img) > 500 and made[0].GetGLErrorCount() == 0,
          "lone component w = %.1f vs VTK d=%.2f: %.2f dB (limit %.0f), lit %d"
          % (w, FINE, p, LIMIT_VTK, lit(img)))
    with_image(scene, single, lone_equivalent(base, w))
    img1, _ = R.render_with(ours([]), scene)
    check(np.array_equal(img, img1),
          "identical to the extracted component with unit distance u w, colour w^2 c "
          "(max difference %d)" % int(np.abs(img.astype(int) - img1.astype(int)).max()))
    ref = R.reference_for(scene)
    p = R.psnr(img, ref)
    check(p >= LIMIT_REFERENCE, "lone component vs the float64 reference: %.2f dB (limit %.0f)"
          % (p, LIMIT_REFERENCE))

    # 2. VectorMode COMPONENT 2: slot 0's functions (remapped to component 2's values).
    prop = vtk.vtkVolumeProperty()
    prop.SetInterpolationTypeToLinear()
    otf, ctf = remapped(base, 0.5, 20.0)
    prop.SetScalarOpacity(0, otf)
    prop.SetColor(0, ctf)
    with_image(scene, multi, prop)
    made = []
    img, _ = R.render_with(ours(made, VectorMode=Mapper.COMPONENT, VectorComponent=2), scene)
    vprop = vtk.vtkVolumeProperty()  # what vtkSmartVolumeMapper makes of prop
    vprop.SetInterpolationTypeToLinear()
    for slot in (0, 2):
        vprop.SetScalarOpacity(slot, otf)
        vprop.SetColor(slot, ctf)
    for slot, weight in enumerate((0.0, 0.0, 1.0)):
        vprop.SetComponentWeight(slot, weight)
    with_image(scene, multi, vprop)
    ref_vtk, _ = R.render_with(vtk_fine, scene)
    p = R.psnr(img, ref_vtk)
    check(p >= LIMIT_VTK and lit(img) > 500 and made[0].GetGLErrorCount() == 0,
          "VectorMode COMPONENT 2 vs VTK's one-hot rendering: %.2f dB (limit %.0f)"
          % (p, LIMIT_VTK))

    # 3. VectorMode MAGNITUDE.
    mag = np.sqrt((data.astype(np.float64) ** 2).sum(axis=1))
    lo, hi = float(mag.min()), float(mag.max())
    prop = vtk.vtkVolumeProperty()
    prop.SetInterpolationTypeToLinear()
    otf, ctf = remapped(base, (hi - lo) / 255.0, lo)
    prop.SetScalarOpacity(otf)
    prop.SetColor(ctf)
    with_image(scene, multi, prop)
    made = []
    img, _ = R.render_with(ours(made, VectorMode=Mapper.MAGNITUDE), scene)
    magnitude = vtk.vtkImageMagnitude()
    magnitude.SetInputData(multi)
    magnitude.Update()
    with_image(scene, magnitude.GetOutput(), prop)
    ref_vtk, _ = R.render_with(vtk_fine, scene)
    p = R.psnr(img, ref_vtk)
    check(p >= LIMIT_VTK and lit(img) > 500 and made[0].GetGLErrorCount() == 0,
          "VectorMode MAGNITUDE vs VTK on vtkImageMagnitude's output: %.2f dB (limit %.0f)"
          % (p, LIMIT_VTK))

    # 4. Shaded lone component: Shade(0) switches it on, component 1's material.
    prop = component_property(base, w)
    prop.SetShade(0, 1)
    prop.SetAmbient(1, 0.3)
    prop.SetDiffuse(1, 0.6)
    prop.SetSpecular(1, 0.4)
    prop.SetSpecularPower(1, 15.0)
    with_image(scene, multi, prop)
    ref_vtk, _ = R.render_with(vtk_fine, scene)
    made = []
    img, _ = R.render_with(ours(made), scene)
    p = R.psnr(img, ref_vtk)
    check(p >= LIMIT_VTK_SHADED and made[0].GetGLErrorCount() == 0,
          "shaded lone component vs VTK shaded: %.2f dB (limit %.0f)" % (p, LIMIT_VTK_SHADED))
    prop.SetShade(0, 0)
    prop.SetShade(1, 1)  # Shade(1) alone shades nothing (VTK's rule)
    img2, _ = R.render_with(ours([]), scene)
    with_image(scene, multi, component_property(base, w))
    img3, _ = R.render_with(ours([]), scene)
    check(np.array_equal(img2, img3), "Shade(1) alone renders unshaded")

    refusals(check, scene, multi, base, data)
    caches(check, scene, multi, base)
    print("%d failure(s)" % len(failures))
    return 1 if failures else 0


def array_image(template, values, name="channels"):
    out = vtk.vtkImageData()
    out.CopyStructure(template)
    arr = numpy_support.numpy_to_vtk(np.ascontiguousarray(values), deep=1)
    arr.SetName(name)
    out.GetPointData().SetScalars(arr)
    return out


def refusals(check, scene, multi, base, data):
    """Refused inputs: their error, nothing drawn; every weight 0: nothing, no error."""
    five = array_image(multi, np.concatenate([data, data[:, :2]], axis=1))
    cases = []
    dep = component_property(base, 1.0)
    dep.IndependentComponentsOff()
    cases.append(("dependent 3 components", multi, dep, {}, "2 or 4 component"))
    cases.append(("VectorComponent 3 of 3", multi, component_property(base, 1.0),
                  {"VectorMode": Mapper.COMPONENT, "VectorComponent": 3}, "VectorComponent is 3"))
    cases.append(("5 components", five, component_property(base, 1.0), {}, "take 1 to 4"))
    zero = component_property(base, 1.0)
    zero.SetComponentWeight(1, 0.0)
    cases.append(("every weight 0", multi, zero, {}, None))
    for label, image, prop, settings, message in cases:
        with_image(scene, image, prop)
        made = []
        ev = []

        def make():
            m = ours(made, **settings)()
            ev.append(Events(m))
            return m
        img, _ = R.render_with(make, scene)
        errors = ev[0].errors
        if message is None:
            ok = not errors and lit(img) == 0
        else:
            ok = len(errors) == 1 and message in errors[0] and lit(img) == 0
        ok = ok and made[0].GetGLErrorCount() == 0
        supported = made[0].IsRenderSupported(scene.window, prop)
        ok = ok and supported == (1 if message is None else 0)
        check(ok, "%s: %s, lit %d, IsRenderSupported %d" % (
            label, errors[0].strip().splitlines()[-1][:110] if errors else "no error", lit(img),
            supported))


def caches(check, scene, multi, base):
    """An invisible slot's change remakes no table; the visible slot's and the data's do."""
    prop = component_property(base, 0.6)
    with_image(scene, multi, prop)
    made = []
    R.render_with(ours(made), scene)
    m = made[0]
    scene.window.Render()
    tables, uploads = m.GetTableUploadCount(), m.GetVolumeUploadCount()
    check(m.IsRenderSupported(scene.window, prop) == 1, "IsRenderSupported 1 for a lone component")
    prop.GetScalarOpacity(0).AddPoint(100.0, 0.5)  # slot 0: weight 0
    scene.window.Render()
    check(m.GetTableUploadCount() == tables and m.GetVolumeUploadCount() == uploads,
          "an invisible slot's change: no table, no upload (%d, %d)"
          % (m.GetTableUploadCount() - tables, m.GetVolumeUploadCount() - uploads))
    prop.GetScalarOpacity(1).AddPoint(120.0, 0.05)
    scene.window.Render()
    check(m.GetTableUploadCount() == tables + 1, "the visible slot's change: one new table")
    multi.GetPointData().GetScalars().Modified()
    scene.window.Render()
    check(m.GetVolumeUploadCount() == uploads + 1, "new data: one upload")
    prop.SetComponentWeight(1, 0.3)
    before = R.grab_rgb(scene.window)
    scene.window.Render()
    after = R.grab_rgb(scene.window)
    check(m.GetTableUploadCount() == tables + 2 and not np.array_equal(before, after),
          "a weight change: a new table and another picture")


if __name__ == "__main__":
    sys.exit(main())
