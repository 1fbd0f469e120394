"""Several channels shaded and with gradient opacity (docs/mapper.md "Components").

VTK 9.1's rules (shared/MULTICOMPONENT.md 1.3, 2.1, 2.2): mixed independent components
each lit with their own gradient (from their own channel), material and gradient opacity
before the mix; dependent LA and RGBA with component 0's gradient (not the one VTK's
header names; RGBA's alpha built against VTK 9.4 or later, as that VTK's ray caster),
slot 0's material and gradient opacity over a quarter of the last component's range.
Scenes of TestMapperComponents{Mixed,Dependent}.py (the rotated phantom, the headlight),
against VTK's vtkGPUVolumeRayCastMapper at sample distance 0.05,
ours at the defaults, pre-integrated and post-classification:
- two and three mixed components shaded, a material per component; the wrong rule
  "material 0 for every component" is shown to fail the same limit;
- mixed components with gradient opacity: ours takes each component's own (the rule
  docs/decisions.md keeps), VTK multiplies every slot's table (and weight): VTK is given
  functions whose product over the slots is ours (G^(1/n) on every slot, weights 1); and
  with a zero weight, where VTK draws nothing, ours draws the visible components;
- LA and RGBA (uchar, float) shaded, LA and RGBA with gradient opacity;
- every light kind of the one-component path (headlight, a vtkLightKit, a positional spot
  and a directional scene light): a mixed input whose second component is visible but
  transparent is the lone first component, lit the same (against the one-component path);
then the resources (a gradient texture per visible channel, 6 bytes a voxel each, made once;
a material or gradient opacity change uploads no gradient, new data does), no warning, bad
input (shaded dependent 3 components: VTK's error, black; an empty gradient opacity
function: none), and the regression image (TestMapperComponentsShaded.png: the shaded mixed
scene; -vtk92.png built against VTK 9.2 or later, whose headlight is Phong).
"""
import sys

import numpy as np
import vtk

from preintegration import reference as R
from preintegration import vtkPreIntegratedVolumeMapper as Mapper
from TestMapperComponents import component_property, lit, three_components, with_image
from TestMapperComponents import ours_with_events as ours
from TestMapperComponentsDependent import la_scene, rgba_scene
from TestMapperComponentsMixed import mixed_property
import regression_images

FINE = 0.05
LIMIT = 50.0  # ours at the defaults vs VTK at d = 0.05 (measured 56.8-65.7)
LIMIT_SAME = 60.0  # the mixed path against the one-component path, same light (identical measured)
MATERIALS = ((0.2, 0.7, 0.3, 20.0), (0.4, 0.5, 0.6, 8.0), (0.1, 0.9, 0.2, 30.0))


def set_materials(prop, materials):
    for k, (a, d, s, p) in enumerate(materials):
        prop.SetAmbient(k, a)
        prop.SetDiffuse(k, d)
        prop.SetSpecular(k, s)
        prop.SetSpecularPower(k, p)


def gradient_opacity(top, power=1.0):
    """G(t) = (0.1 + 0.9 smoothstep(t))^power over t = x / top in [0, 1], densely sampled
    (so that the power of it is the same function for VTK's linear interpolation)."""
    g = vtk.vtkPiecewiseFunction()
    for i in range(65):
        t = i / 64.0
        g.AddPoint(t * top, (0.1 + 0.9 * t * t * (3.0 - 2.0 * t)) ** power)
    return g


def main():
    failures = []

    def check(ok, what):
        print("%s: %s" % ("ok" if ok else "FAILED", what))
        if not ok:
            failures.append(what)

    def compare(label, scene, limit=LIMIT, ref=None):
        if ref is None:
            ref, _ = R.render_with(R.gpu_raycast_factory(FINE), scene)
        out = {}
        for mode, name in ((Mapper.PreIntegrated, "pre"), (Mapper.PostClassification, "post")):
            made = []
            img, _ = R.render_with(ours(made, ClassificationMode=mode), scene)
            m, ev = made[0]
            p = R.psnr(img, ref)
            check(p >= limit and lit(img) > 500 and m.GetGLErrorCount() == 0 and not ev.errors
                  and not ev.warnings, "%s, %s: %.2f dB vs VTK d=%.2f (limit %.0f), lit %d"
                  % (label, name, p, FINE, limit, lit(img)))
            out[name] = img
        return ref, out

    # 1. Mixed components, a material each.
    scene = R.standard_scene("rotated", "smooth", size=(128, 128), scalar_type="float32")
    base = scene.property
    multi, _ = three_components(scene.image)
    prop = mixed_property(base, (1.0, 0.6, 0.0))
    prop.SetShade(0, 1)
    set_materials(prop, MATERIALS)
    with_image(scene, multi, prop)
    ref, imgs = compare("two mixed components shaded", scene)
    unlit_prop = mixed_property(base, (1.0, 0.6, 0.0))
    with_image(scene, multi, unlit_prop)
    unlit, _ = R.render_with(ours([]), scene)
    set_materials(prop, (MATERIALS[0],) * 3)
    with_image(scene, multi, prop)
    wrong, _ = R.render_with(ours([]), scene)
    p_unlit, p_wrong = R.psnr(unlit, ref), R.psnr(wrong, ref)
    check(p_unlit < LIMIT - 20 and p_wrong < LIMIT - 10,
          "the wrong rules fail: unlit %.2f dB, material 0 for every component %.2f dB"
          % (p_unlit, p_wrong))
    set_materials(prop, MATERIALS)
    regression(check, scene, imgs["pre"])
    prop.SetComponentWeight(0, 0.8)
    prop.SetComponentWeight(2, 0.5)
    prop.SetScalarOpacityUnitDistance(1, 1.5)
    compare("three mixed components shaded, w (0.8, 0.6, 0.5)", scene)

    # 2. Mixed gradient opacity: each component's own (VTK: the product over the slots).
    mixed_gradient_opacity(check, compare, base, multi, scene)

    # 3. Dependent components.
    la = la_scene()
    la.property.ShadeOn()
    set_materials(la.property, MATERIALS[:1])
    la.property.SetAmbient(1, 0.9)  # slot 1's material is not used (VTK's rule)
    compare("LA shaded", la)
    la.property.ShadeOff()
    la.property.SetGradientOpacity(gradient_opacity(0.25 * width(la, 1)))  # over R_1 / 4
    compare("LA gradient opacity", la)
    for kind in ("uchar", "float"):
        sc = rgba_scene(kind)
        sc.property.ShadeOn()
        set_materials(sc.property, MATERIALS[1:2])
        compare("RGBA %s shaded" % kind, sc)
    sc = rgba_scene("float")
    sc.property.SetGradientOpacity(gradient_opacity(0.25 * width(sc, 3)))  # over R_3 / 4
    sc.property.ShadeOn()
    compare("RGBA float shaded, gradient opacity", sc)

    # 4. Every light kind, through the mixed path.
    light_kinds(check, base, multi)
    resources(check, base, multi)
    bad_input(check, base, multi)
    print("%d failure(s)" % len(failures))
    return 1 if failures else 0


def width(scene, k):
    r = scene.image.GetPointData().GetScalars().GetRange(k)
    return r[1] - r[0]


def mixed_gradient_opacity(check, compare, base, multi, scene):
    two = vtk.vtkImageExtractComponents()
    two.SetInputData(multi)
    two.SetComponents(0, 1)
    two.Update()
    image = two.GetOutput()
    r = [image.GetPointData().GetScalars().GetRange(k) for k in range(2)]

    def prop_with(power, weights=(1.0, 1.0)):
        prop = mixed_property(base, weights + (0.0,))
        prop.SetShade(0, 1)
        set_materials(prop, MATERIALS)
        for k in range(2):
            prop.SetGradientOpacity(k, gradient_opacity(0.25 * (r[k][1] - r[k][0]), power))
        return prop
    with_image(scene, image, prop_with(0.5))  # VTK: G^(1/2) G^(1/2) = G on each component
    ref, _ = R.render_with(R.gpu_raycast_factory(FINE), scene)
    with_image(scene, image, prop_with(1.0))  # ours: each component's own G
    compare("two mixed components, own gradient opacity (VTK: its product of G^1/2)", scene,
            ref=ref)
    with_image(scene, image, prop_with(0.5))
    same, _ = R.render_with(ours([]), scene)
    check(R.psnr(same, ref) < LIMIT - 10,
          "the product rule applied to ours' functions fails: %.2f dB" % R.psnr(same, ref))
    # A zero weight: VTK's product is 0 everywhere (nothing drawn); ours draws the rest.
    with_image(scene, multi, prop_with(1.0, (1.0, 0.6)))
    scene.property.SetComponentWeight(2, 0.0)
    scene.property.SetGradientOpacity(2, gradient_opacity(10.0))
    vtk_img, _ = R.render_with(R.gpu_raycast_factory(0.5), scene)
    made = []
    img, _ = R.render_with(ours(made), scene)
    check(lit(vtk_img) == 0 and lit(img) > 500 and not made[0][1].errors,
          "a zero weight with gradient opacity: VTK lit %d pixels, ours %d (each its own)"
          % (lit(vtk_img), lit(img)))


def light_kinds(check, base, multi):
    """Mixed (component 1 visible, component 2 visible but transparent) against the lone
    component 1 (the one-component path), under each light kind."""
    for kind in ("headlight", "lightkit", "positional", "none"):
        scene = R.standard_scene("rotated", "smooth", size=(128, 128), scalar_type="float32")
        ren = scene.renderer
        if kind == "lightkit":
            R.add_light_kit(ren)
        elif kind == "positional":
            b = scene.image.GetBounds()
            centre = scene.volume.GetMatrix().MultiplyPoint(
                [0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]), 1.0])[:3]
            R.add_positional_lights(ren, centre, 0.5 * max(b[1] - b[0], b[3] - b[2]))
        elif kind == "none":  # (VTK draws black)
            ren.AutomaticLightCreationOff()
            light = vtk.vtkLight()
            light.SwitchOff()
            ren.AddLight(light)
        lone = component_property(base, 0.6)
        lone.SetShade(0, 1)
        set_materials(lone, ((0.9, 0.1, 0.9, 3.0),) + MATERIALS[1:])
        lone.SetGradientOpacity(1, gradient_opacity(0.25 * 255.0))
        with_image(scene, multi, lone)
        one, _ = R.render_with(ours([]), scene)
        mixed = component_property(base, 0.6)
        mixed.SetShade(0, 1)
        set_materials(mixed, ((0.9, 0.1, 0.9, 3.0),) + MATERIALS[1:])
        mixed.SetGradientOpacity(1, gradient_opacity(0.25 * 255.0))
        transparent = vtk.vtkPiecewiseFunction()
        transparent.AddPoint(0.0, 0.0)
        transparent.AddPoint(300.0, 0.0)
        mixed.SetScalarOpacity(2, transparent)
        mixed.SetComponentWeight(2, 0.7)
        with_image(scene, multi, mixed)
        made = []
        img, _ = R.render_with(ours(made), scene)
        m, ev = made[0]
        p = R.psnr(img, one)
        ok = (lit(img) == 0 and lit(one) == 0) if kind == "none" else (
            p >= LIMIT_SAME and lit(img) > 500)
        check(ok and m.GetGLErrorCount() == 0 and not ev.errors,
              "light %s: mixed vs the lone component's path %.2f dB (limit %.0f), lit %d"
              % (kind, p, LIMIT_SAME, lit(img)))


def resources(check, base, multi):
    scene = R.standard_scene("rotated", "smooth", size=(128, 128), scalar_type="float32")
    prop = mixed_property(base, (1.0, 0.6, 0.5))
    prop.SetShade(0, 1)
    with_image(scene, multi, prop)
    made = []
    R.render_with(ours(made), scene)
    m, ev = made[0]
    voxels = multi.GetNumberOfPoints()
    uploads = m.GetGradientTextureUploadCount()
    check(m.GetGradientTextureMemorySize() == 3 * 6 * voxels and uploads == 3,
          "three visible components: three gradient textures (%d bytes, %d uploads)"
          % (m.GetGradientTextureMemorySize(), uploads))
    prop.SetSpecular(1, 0.9)
    prop.SetGradientOpacity(1, gradient_opacity(30.0))
    scene.window.Render()
    check(m.GetGradientTextureUploadCount() == uploads,
          "a material and a gradient opacity change: no gradient upload")
    multi.GetPointData().GetScalars().Modified()
    scene.window.Render()
    check(m.GetGradientTextureUploadCount() == uploads + 3, "new data: three gradients again")
    prop.SetComponentWeight(2, 0.0)
    scene.window.Render()
    check(m.GetGradientTextureMemorySize() == 2 * 6 * voxels,
          "a component no longer visible: its gradient texture released (%d bytes)"
          % m.GetGradientTextureMemorySize())
    check(not ev.warnings and not ev.errors and m.GetGLErrorCount() == 0,
          "no warning, no error (%s %s)" % (ev.warnings, ev.errors))


def bad_input(check, base, multi):
    """Shaded three dependent components: VTK's error, nothing drawn; an empty gradient
    opacity function on a mixed component: no gradient opacity (the same frame)."""
    scene = R.standard_scene("rotated", "smooth", size=(128, 128), scalar_type="float32")
    prop = mixed_property(base, (1.0, 0.6, 0.0))
    prop.SetShade(0, 1)
    prop.IndependentComponentsOff()
    with_image(scene, multi, prop)
    made = []
    img, _ = R.render_with(ours(made), scene)
    m, ev = made[0]
    check(len(ev.errors) == 1 and "2 or 4 component" in ev.errors[0] and lit(img) == 0 and
          m.GetGLErrorCount() == 0, "shaded dependent 3 components: VTK's error, black")
    prop.IndependentComponentsOn()
    plain, _ = R.render_with(ours([]), scene)
    prop.SetGradientOpacity(1, vtk.vtkPiecewiseFunction())
    made = []
    img, _ = R.render_with(ours(made), scene)
    m, ev = made[0]
    check(np.array_equal(img, plain) and not ev.errors and m.GetGLErrorCount() == 0,
          "an empty gradient opacity function: none applied, the same frame")


def regression(check, scene, img):
    """The shaded mixed scene's frame against its baseline (vtkTesting, and PSNR). The
    headlight is the one of the VTK built against (docs/decisions.md): VTK 9.1's
    Blinn-Phong, TestMapperComponentsShaded.png; VTK 9.2 and later's Phong,
    TestMapperComponentsShaded-vtk92.png (made with VTK 9.7.0; the 9.1 picture is 38.8 dB
    from it, and the 9.7 build with 9.1's headlight reproduces the 9.1 baseline exactly)."""
    version = (vtk.vtkVersion.GetVTKMajorVersion(), vtk.vtkVersion.GetVTKMinorVersion())
    name = ("TestMapperComponentsShaded.png" if version < (9, 2)
            else "TestMapperComponentsShaded-vtk92.png")
    made = []
    frame, _ = R.render_with(ours(made), scene)
    ok, text = regression_images.compare(scene.window, frame, name)
    check(ok and np.array_equal(frame, img), text + " (and the frame of the run above)")


if __name__ == "__main__":
    sys.exit(main())
