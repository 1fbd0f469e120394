"""Blend modes with several components: ports of VTK 9.1's multi-component blend tests.

usage: TestVTKComponentPorts.py PORT [--save DIR]   (--save: write the ports' pictures)

Ports (Rendering/Volume/Testing/Cxx at v9.1.0, with vtkPreIntegratedVolumeMapper swapped
in; VTK's vase_4comp.vti is not here, so the four-component ports render a synthetic
8-bit RGBA "vase" of the same kind: a smooth colour field, the alpha a blob, so that
each ray's extreme alpha is at one place):
- FourComponentsComposite (ShadeOff), ...MIP, ...MinIP (the data 255 - v, as the test's
  vtkImageShiftScale), ...Average (AverageIPScalarRange 20..300), ...Additive: dependent
  RGBA (IndependentComponentsOff), the test's opacity functions, ShadeOn but in the
  composite port (VTK does not shade these modes; neither do we);
- ThreeComponentsAdditive: the test's three double spheres, independent components, its
  colour and opacity functions and sample distance 0.9.
Each is rendered with the script's own calls, then at our defaults and at one sample
per voxel, against VTK's vtkGPUVolumeRayCastMapper at sample distance 0.05 voxel on the
same scene (>= 45 dB), and compared with its regression image
(Testing/Data/Baseline/TestVTKComponentPorts-PORT.png).
- Independent: four independent float components of the posed phantom (docs/mapper.md
  "Blend modes and cropping"): maximum, minimum, average, additive against VTK at
  d = 0.1 voxel; the minimum against VTK's maximum of the mirrored scene (-v, the
  functions mirrored), since VTK 9.1's own minimum of independent components takes a
  maximum and adds alpha squared to blue (docs/decisions.md; checked here: VTK's
  "minimum" is our maximum in red and green, not in blue); two components with a partial
  AverageIPScalarRange; a clipping plane (VTK at d = 0.02 there); the isosurface (VTK
  9.1: the component of the largest weight alone); a lone visible component of weight
  0.6 (VTK weighs its opacity linearly in these modes); fence cropping (against the sum of
  the four lone components' cropped maxima, and VTK with its planes moved, printed);
  changes of a colour, a weight and the mode on one mapper (each frame a new mapper's).
- DependentLA: two dependent components: average and additive against VTK (its rule);
  maximum and minimum against VTK's RGBA of the same colours and opacity channel, since
  VTK 9.1's own LA maximum and minimum keep each ray's first sample (checked: its picture
  is almost empty).
- Errors: the cases refused (an error, nothing drawn, no GL error), then good input;
  two blend modes in bricks against one texture.
"""
import os
import sys

import numpy as np
import vtk
from vtk.util import numpy_support

from preintegration import reference as R
from preintegration import vtkPreIntegratedVolumeMapper as Mapper
from TestMapperComponents import Events, lit, remapped, with_image

FINE = 0.05
LIMIT = 45.0
DEFAULTS = Mapper()
V = vtk.vtkVolumeMapper


def vase(n=64, red_floor=25.0):
    """An 8-bit RGBA volume: colour fields over the box, alpha a blob (20..255)."""
    g = (np.arange(n) + 0.5) / n
    z, y, x = np.meshgrid(g, g, g, indexing="ij")
    blob = np.exp(-(((x - 0.55) ** 2 + (y - 0.45) ** 2) / 0.06 + (z - 0.5) ** 2 / 0.1))
    rgba = np.stack([red_floor + (255.0 - red_floor) * x, 255.0 * (0.3 + 0.7 * z) * (1.0 - 0.5 * y),
                     160.0 + 90.0 * np.cos(6.0 * x) * y, 20.0 + 235.0 * blob], axis=-1)
    img = vtk.vtkImageData()
    img.SetDimensions(n, n, n)
    arr = numpy_support.numpy_to_vtk(
        np.ascontiguousarray(np.clip(np.rint(rgba), 0, 255).reshape(-1, 4).astype(np.uint8)),
        deep=1)
    arr.SetName("vase")
    img.GetPointData().SetScalars(arr)
    return img


def three_spheres():
    """TestGPURayCastThreeComponentsAdditive's 100^3 double data."""
    n = 100
    z, y, x = np.meshgrid(np.arange(n), np.arange(n), np.arange(n), indexing="ij")
    c1, c2, c3 = (n // 3, n // 2, n // 2), (2 * (n // 3), n // 2, n // 2), (n // 2, n // 3, n // 2)
    radius = n // 3
    comps = [np.where((x - c[0]) ** 2 + (y - c[1]) ** 2 + (z - c[2]) ** 2 > radius ** 2, 0.0, 0.33)
             for c in (c1, c2, c3)]
    img = vtk.vtkImageData()
    img.SetDimensions(n, n, n)
    arr = numpy_support.numpy_to_vtk(np.ascontiguousarray(np.stack(comps, -1).reshape(-1, 3)),
                                     deep=1)
    img.GetPointData().SetScalars(arr)
    return img


def four_component_port(mode, points, average=None, invert=False, shade=1):
    def build(mapper):
        data = vase()
        if invert:
            shift = vtk.vtkImageShiftScale()
            shift.SetShift(-255)
            shift.SetScale(-1)
            shift.SetInputData(data)
            shift.Update()
            data = shift.GetOutput()
        mapper.SetBlendMode(mode)
        if average:
            mapper.SetAverageIPScalarRange(*average)
        mapper.SetInputData(data)
        prop = vtk.vtkVolumeProperty()
        prop.IndependentComponentsOff()
        prop.SetInterpolationType(vtk.VTK_LINEAR_INTERPOLATION)
        prop.SetShade(shade)
        f = vtk.vtkPiecewiseFunction()
        for x, a in points:
            f.AddPoint(x, a)
        prop.SetScalarOpacity(f)
        return prop, (0.1, 0.4, 0.2)
    return build


def three_components_additive(mapper):
    mapper.AutoAdjustSampleDistancesOff()
    mapper.SetSampleDistance(0.9)
    mapper.SetInputData(three_spheres())
    mapper.SetBlendModeToAdditive()
    prop = vtk.vtkVolumeProperty()
    prop.IndependentComponentsOn()
    for k, (rgb, a) in enumerate((((1, 0, 0), 0.005), ((0, 1, 0), 0.02), ((0, 0, 1), 0.01))):
        ctf = vtk.vtkColorTransferFunction()
        ctf.AddRGBPoint(0.0, 0.0, 0.0, 0.0)
        ctf.AddRGBPoint(1.0, *rgb)
        pf = vtk.vtkPiecewiseFunction()
        pf.AddPoint(0.0, 0.0)
        pf.AddPoint(1.0, a)
        prop.SetColor(k, ctf)
        prop.SetScalarOpacity(k, pf)
    return prop, (0.0, 0.0, 0.0)


PORTS = {
    "FourComponentsComposite": four_component_port(V.COMPOSITE_BLEND, ((0, 0.0), (255, 1.0)),
                                                   shade=0),
    "FourComponentsMIP": four_component_port(V.MAXIMUM_INTENSITY_BLEND, ((0, 0.0), (255, 1.0))),
    "FourComponentsMinIP": four_component_port(V.MINIMUM_INTENSITY_BLEND, ((0, 1.0), (255, 0.0)),
                                               invert=True),
    "FourComponentsAverage": four_component_port(V.AVERAGE_INTENSITY_BLEND,
                                                 ((0, 0.0), (255, 1.0)), average=(20, 300)),
    "FourComponentsAdditive": four_component_port(V.ADDITIVE_BLEND, ((0, 0.0), (255, 0.1))),
    "ThreeComponentsAdditive": three_components_additive,
}


def render_port(build, mapper, settle=None):
    """The port's scene with mapper (settle(mapper) after the script's calls): (rgb, window)."""
    prop, background = build(mapper)
    if settle:
        settle(mapper)
    volume = vtk.vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    win = vtk.vtkRenderWindow()
    win.SetSize(301, 300)
    win.SetMultiSamples(0)
    ren = vtk.vtkRenderer()
    ren.SetBackground(*background)
    win.AddRenderer(ren)
    ren.AddVolume(volume)
    ren.ResetCamera()
    ren.GetActiveCamera().Elevation(30.0)  # (a view across the volume's axes)
    ren.GetActiveCamera().Azimuth(20.0)
    ren.ResetCameraClippingRange()
    win.Render()
    return R.grab_rgb(win), win


def vtk_fine(m):
    m.SetAutoAdjustSampleDistances(False)
    m.SetLockSampleDistanceToInputSpacing(False)
    m.SetUseJittering(False)
    m.SetImageSampleDistance(1.0)
    m.SetSampleDistance(FINE)


def run_port(name, check, save):
    build = PORTS[name]
    ref, _ = render_port(build, vtk.vtkGPUVolumeRayCastMapper(), vtk_fine)
    cases = (("the script's calls", None),
             ("our defaults", lambda m: (m.SetAutoAdjustSampleDistances(
                 DEFAULTS.GetAutoAdjustSampleDistances()),
                 m.SetSampleDistance(DEFAULTS.GetSampleDistance()))),
             ("one sample per voxel", lambda m: m.SetSampleDistance(1.0)),
             ("post-classification", lambda m: m.SetClassificationMode(Mapper.PostClassification)))
    for label, settle in cases:
        m = Mapper()
        m.CheckGLErrorsOn()
        ev = Events(m)
        img, win = render_port(build, m, settle)
        p = R.psnr(img, ref)
        check(p >= LIMIT and not ev.errors and m.GetGLErrorCount() == 0 and lit(img) > 1000,
              "%s, %s: %.2f dB vs VTK d=%.2f (limit %.0f), lit %d"
              % (name, label, p, FINE, LIMIT, lit(img)))
        if settle is None:
            regression(name, win, img, check, save)


def regression(name, win, img, check, save):
    baseline_dir = os.environ.get("PREINTEGRATION_BASELINE_DIR", os.path.join(
        os.path.dirname(os.path.abspath(__file__)), "..", "Data", "Baseline"))
    baseline = os.path.join(baseline_dir, "TestVTKComponentPorts-%s.png" % name)
    if save:
        R.save_png(img, os.path.join(save, os.path.basename(baseline)))
        return
    testing = vtk.vtkTesting()
    for a in ("-V", baseline, "-T", os.environ.get("PREINTEGRATION_TEMP_DIR", ".")):
        testing.AddArgument(a)
    testing.SetRenderWindow(win)
    check(os.path.exists(baseline) and testing.RegressionTest(0.15) == vtk.vtkTesting.PASSED,
          "%s: the regression image %s" % (name, os.path.basename(baseline)))


def four_independent(image):
    """The phantom's scalars s as four components: 255 - s, s, 0.5 s + 20, 100 + 3 z."""
    s = numpy_support.vtk_to_numpy(image.GetPointData().GetScalars()).astype(np.float32)
    n = image.GetDimensions()
    z = np.repeat(np.arange(n[2]), n[0] * n[1]).astype(np.float32)
    out = vtk.vtkImageData()
    out.CopyStructure(image)
    arr = numpy_support.numpy_to_vtk(
        np.ascontiguousarray(np.stack([255.0 - s, s, 0.5 * s + 20.0, 100.0 + 3.0 * z], 1)), deep=1)
    arr.SetName("channels")
    out.GetPointData().SetScalars(arr)
    return out


def independent_property(image, weights):
    prop = vtk.vtkVolumeProperty()
    prop.SetInterpolationTypeToLinear()
    prop.IndependentComponentsOn()
    colours = ((1, 0.2, 0.1), (0.1, 1, 0.2), (0.2, 0.3, 1), (0.9, 0.9, 0.2))
    for k in range(4):
        lo, hi = image.GetPointData().GetScalars().GetRange(k)
        o = vtk.vtkPiecewiseFunction()
        o.AddPoint(lo, 0.0)
        o.AddPoint(lo + 0.6 * (hi - lo), 0.3)
        o.AddPoint(hi, 0.8)
        c = vtk.vtkColorTransferFunction()
        c.AddRGBPoint(lo, 0.1, 0.1, 0.1)
        c.AddRGBPoint(hi, *colours[k])
        prop.SetScalarOpacity(k, o)
        prop.SetColor(k, c)
        prop.SetComponentWeight(k, weights[k])
        prop.SetScalarOpacityUnitDistance(k, 1.0 + 0.5 * k)
    return prop


def mirrored(scene):
    """The scene with -v and every slot's functions mirrored (VTK's maximum of it is the
    minimum of the original)."""
    out = vtk.vtkImageData()
    out.CopyStructure(scene.image)
    v = numpy_support.vtk_to_numpy(scene.image.GetPointData().GetScalars())
    out.GetPointData().SetScalars(numpy_support.numpy_to_vtk(np.ascontiguousarray(-v), deep=1))
    prop = vtk.vtkVolumeProperty()
    prop.SetInterpolationTypeToLinear()
    prop.IndependentComponentsOn()
    for k in range(4):
        o, c = remapped(scene.property, -1.0, 0.0, slot=k)
        prop.SetScalarOpacity(k, o)
        prop.SetColor(k, c)
        prop.SetComponentWeight(k, scene.property.GetComponentWeight(k))
    return out, prop


def vtk_at(d, mode, **settings):
    f = R.gpu_raycast_factory(d)

    def make():
        m = f()
        m.SetBlendMode(mode)
        for k, v in settings.items():
            getattr(m, "Set" + k)(v)
        return m
    return make


def ours(made, mode, **settings):
    def make():
        m = Mapper()
        m.CheckGLErrorsOn()
        m.SetBlendMode(mode)
        for k, v in settings.items():
            getattr(m, "Set" + k)(v)
        made.append((m, Events(m)))
        return m
    return make


def compare(check, label, scene, ref, mode, limit=LIMIT, **settings):
    for cm, name in ((Mapper.PreIntegrated, "pre"), (Mapper.PostClassification, "post")):
        made = []
        img, _ = R.render_with(ours(made, mode, ClassificationMode=cm, **settings), scene)
        m, ev = made[0]
        p = R.psnr(img, ref)
        check(p >= limit and lit(img) > 1000 and not ev.errors and m.GetGLErrorCount() == 0,
              "%s, %s: %.2f dB (limit %.0f), lit %d" % (label, name, p, limit, lit(img)))


def independent(check, save):
    scene = R.standard_scene("rotated", "smooth", size=(128, 128), scalar_type="float32")
    image = four_independent(scene.image)
    with_image(scene, image, independent_property(image, (1.0, 0.6, 0.8, 0.5)))
    for label, mode in (("maximum", V.MAXIMUM_INTENSITY_BLEND),
                        ("average", V.AVERAGE_INTENSITY_BLEND), ("additive", V.ADDITIVE_BLEND)):
        ref, _ = R.render_with(vtk_at(0.1, mode), scene)
        compare(check, "4 independent, %s vs VTK d=0.1" % label, scene, ref, mode)
    # Minimum: VTK 9.1's is a maximum with alpha squared added to blue.
    vtk_minimum, _ = R.render_with(vtk_at(0.1, V.MINIMUM_INTENSITY_BLEND), scene)
    our_maximum, _ = R.render_with(ours([], V.MAXIMUM_INTENSITY_BLEND), scene)
    rg = R.psnr(vtk_minimum[..., :2], our_maximum[..., :2])
    blue = R.psnr(vtk_minimum[..., 2:], our_maximum[..., 2:])
    check(rg >= LIMIT and blue < 20.0, "VTK 9.1's minimum of independent components is a "
          "maximum (red, green: %.2f dB against our maximum) with more blue (%.2f dB)" % (rg, blue))
    image_m, prop_m = mirrored(scene)
    with_image(scene, image_m, prop_m)
    ref, _ = R.render_with(vtk_at(0.1, V.MAXIMUM_INTENSITY_BLEND), scene)
    with_image(scene, image, independent_property(image, (1.0, 0.6, 0.8, 0.5)))
    compare(check, "4 independent, minimum vs VTK's maximum of the mirrored scene", scene, ref,
            V.MINIMUM_INTENSITY_BLEND)
    # Isosurface: VTK 9.1 renders the component of the largest weight alone (here 0,
    # unweighted).
    prop = independent_property(image, (1.0, 0.6, 0.8, 0.5))
    prop.GetIsoSurfaceValues().SetValue(0, 130.0)
    prop.GetIsoSurfaceValues().SetValue(1, 190.0)
    with_image(scene, image, prop)
    ref, _ = R.render_with(vtk_at(0.1, V.ISOSURFACE_BLEND), scene)
    compare(check, "4 independent, isosurface (component 0 alone) vs VTK d=0.1", scene, ref,
            V.ISOSURFACE_BLEND)
    # A lone visible component of weight 0.6: its opacity weighted linearly in the modes.
    with_image(scene, image, independent_property(image, (0.0, 0.6, 0.0, 0.0)))
    for label, mode in (("maximum", V.MAXIMUM_INTENSITY_BLEND), ("additive", V.ADDITIVE_BLEND)):
        ref, _ = R.render_with(vtk_at(0.1, mode), scene)
        compare(check, "lone component, w = 0.6, %s vs VTK d=0.1" % label, scene, ref, mode)
    # Two components (per-component sample counts), a partial average range.
    with_image(scene, image, independent_property(image, (1.0, 0.6, 0.0, 0.0)))
    ref, _ = R.render_with(vtk_at(0.1, V.AVERAGE_INTENSITY_BLEND, AverageIPScalarRange=(60, 200)),
                           scene)
    compare(check, "2 independent, average over 60..200", scene, ref, V.AVERAGE_INTENSITY_BLEND,
            AverageIPScalarRange=(60.0, 200.0))
    # A clipping plane through the centre.
    with_image(scene, image, independent_property(image, (1.0, 0.6, 0.8, 0.5)))
    plane = vtk.vtkPlane()
    b = image.GetBounds()
    centre = scene.volume.GetMatrix().MultiplyPoint(
        [0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]), 1.0])
    plane.SetOrigin(*centre[:3])
    plane.SetNormal(0.6, 0.3, 0.74)
    # (VTK at d = 0.02: at 0.1 its rays miss clipped stretches shorter than a step, whose
    # maximum shows in ours: 7 pixels at 0.1, 1 at 0.02.)
    ref, _ = R.render_with(vtk_at(0.02, V.MAXIMUM_INTENSITY_BLEND, ClippingPlanes=planes(plane)),
                           scene)
    compare(check, "4 independent, maximum, clipped, vs VTK d=0.02", scene, ref,
            V.MAXIMUM_INTENSITY_BLEND,
            ClippingPlanes=planes(plane))
    cropping(check, scene, image)
    changes(check, scene, image)


def changes(check, scene, image):
    """The same mapper after a change of one slot's colour, of a weight and of the blend
    mode: each frame as a new mapper's (the modes' texture and channels remade)."""
    prop = independent_property(image, (1.0, 0.6, 0.8, 0.5))
    with_image(scene, image, prop)
    made = []
    first, _ = R.render_with(ours(made, V.MAXIMUM_INTENSITY_BLEND), scene)
    m = made[0][0]
    steps = (("slot 2's colour", lambda: prop.GetRGBTransferFunction(2).AddRGBPoint(
                 60.0, 1.0, 0.0, 1.0)),
             ("weight 1", lambda: prop.SetComponentWeight(1, 0.2)),
             ("additive", lambda: m.SetBlendMode(V.ADDITIVE_BLEND)),
             ("weight 3 to 0", lambda: prop.SetComponentWeight(3, 0.0)))
    previous = first
    for label, change in steps:
        change()
        scene.window.Render()
        again = R.grab_rgb(scene.window)
        fresh, _ = R.render_with(ours([], m.GetBlendMode()), scene)
        scene.volume.SetMapper(m)
        check(np.array_equal(again, fresh) and not np.array_equal(again, previous),
              "after a change of %s: the picture changed and is a new mapper's" % label)
        previous = again


def cropping(check, scene, image):
    """Cropping (VTK_CROP_FENCE) of the 4 independent components' maximum. Its picture is
    the sum of the components' own maxima (w_k (c_k a_k, a_k) each, over black): checked
    against the sum of four lone-component renders (the one-component cropping path,
    tested against VTK by the C++ cropping tests), limit 45 dB. Against VTK (printed only):
    VTK 9.1 places its planes up to half a voxel off (docs/mapper.md "Cropping"), so its
    planes are given where that puts them at ours, and at d = 0.02 its rays still miss
    stretches at the regions' corners that ours show (2 pixels: 44.5 dB)."""
    b, o, sp, n = image.GetBounds(), image.GetOrigin(), image.GetSpacing(), image.GetDimensions()
    ours_planes, vtk_planes = [], []
    for k in range(3):
        for f in (0.3, 0.65):
            p = b[2 * k] + f * (b[2 * k + 1] - b[2 * k])
            t = ((p - o[k]) / sp[k] + 0.5) / n[k]
            ours_planes.append(p)
            vtk_planes.append(b[2 * k] + t * (b[2 * k + 1] - b[2 * k]))
    crop = dict(Cropping=1, CroppingRegionFlags=int(vtk.VTK_CROP_FENCE),
                CroppingRegionPlanes=ours_planes)
    weights = (1.0, 0.6, 0.8, 0.5)
    total = np.zeros(scene.window.GetSize()[::-1] + (3,))
    for k in range(4):
        with_image(scene, image, independent_property(image, [w if i == k else 0.0
                                                              for i, w in enumerate(weights)]))
        lone, _ = R.render_with(ours([], V.MAXIMUM_INTENSITY_BLEND, **crop), scene)
        total += lone
    summed = np.clip(total, 0, 255).astype(np.uint8)
    with_image(scene, image, independent_property(image, weights))
    for cm, name in ((Mapper.PreIntegrated, "pre"), (Mapper.PostClassification, "post")):
        made = []
        img, _ = R.render_with(ours(made, V.MAXIMUM_INTENSITY_BLEND, ClassificationMode=cm,
                                    **crop), scene)
        p = R.psnr(img, summed)
        ref = None
        if name == "pre":
            ref, _ = R.render_with(vtk_at(0.02, V.MAXIMUM_INTENSITY_BLEND, Cropping=1,
                                          CroppingRegionFlags=int(vtk.VTK_CROP_FENCE),
                                          CroppingRegionPlanes=vtk_planes), scene)
            print("   (fence cropping, maximum, against VTK d=0.02, planes moved: %.2f dB)"
                  % R.psnr(img, ref))
        check(p >= LIMIT and lit(img) > 1000 and not made[0][1].errors and
              (name == "post" or R.psnr(img, ref) > 40.0),
              "4 independent, maximum, fence cropping, %s: %.2f dB against the sum of the "
              "4 lone components' cropped maxima (limit %.0f), lit %d"
              % (name, p, LIMIT, lit(img)))


def planes(plane):
    c = vtk.vtkPlaneCollection()
    c.AddItem(plane)
    return c


def errors(check, save):
    scene = R.standard_scene("rotated", "smooth", size=(128, 128), scalar_type="float32")
    image = four_independent(scene.image)
    prop = independent_property(image, (1.0, 0.6, 0.8, 0.5))
    with_image(scene, image, prop)
    prop.GetIsoSurfaceValues().SetValue(0, 100.0)
    rgba = dependent_scene(scene, 4)
    for label, sc, mode, settings, text in (
            ("average of 4 over a partial range", scene, V.AVERAGE_INTENSITY_BLEND,
             {"AverageIPScalarRange": (60.0, 200.0)}, "AverageIPScalarRange must contain"),):
        made = []
        img, _ = R.render_with(ours(made, mode, **settings), sc)
        m, ev = made[0]
        check(len(ev.errors) == 1 and text in ev.errors[0] and lit(img) == 0
              and m.GetGLErrorCount() == 0, "%s: an error, nothing drawn" % label)
    # Then good input renders again.
    made = []
    img, _ = R.render_with(ours(made, V.MAXIMUM_INTENSITY_BLEND), scene)
    check(lit(img) > 1000 and not made[0][1].errors, "after the errors, maximum renders")
    # In bricks (budgets below the channels' texture, 2 MiB or more; once refused): the
    # picture of one texture (more cases: TestMapperComponentsBricks.py).
    for label, sc, mode in (("4 independent, maximum", scene, V.MAXIMUM_INTENSITY_BLEND),
                            ("dependent RGBA, minimum", rgba, V.MINIMUM_INTENSITY_BLEND)):
        one, _ = R.render_with(ours([], mode), sc)
        made = []
        img, _ = R.render_with(ours(made, mode, MaximumGraphicsMemory=1000000), sc)
        m, ev = made[0]
        p = R.psnr(img, one)
        check(p >= 55.0 and m.GetNumberOfVolumeBricks() > 1 and lit(img) > 1000 and
              not ev.errors and m.GetGLErrorCount() == 0,
              "%s in %d bricks: %.2f dB from one texture (limit 55)"
              % (label, m.GetNumberOfVolumeBricks(), p))


def dependent_la(check, save):
    """Dependent LA (TestMapperComponentsDependent's scene: colour slot 0's of component 0,
    opacity slot 0's of component 1): average and additive against VTK d = 0.1 (its rule:
    a(s_1) s_0); maximum and minimum against VTK's RGBA of the same colours and opacity
    channel (rgb = the colour function at each voxel, alpha = component 1 normalized),
    since VTK 9.1's LA maximum and minimum keep each ray's first sample (docs/decisions.md)."""
    from TestMapperComponentsDependent import la_scene
    scene = la_scene()
    for label, mode, settings in (("average", V.AVERAGE_INTENSITY_BLEND, {}),
                                  ("average over 40..200", V.AVERAGE_INTENSITY_BLEND,
                                   {"AverageIPScalarRange": (40.0, 200.0)}),
                                  ("additive", V.ADDITIVE_BLEND, {})):
        ref, _ = R.render_with(vtk_at(0.1, mode, **settings), scene)
        compare(check, "LA, %s vs VTK d=0.1" % label, scene, ref, mode, **settings)
    for label, mode in (("maximum", V.MAXIMUM_INTENSITY_BLEND),
                        ("minimum", V.MINIMUM_INTENSITY_BLEND)):
        # (the minimum: component 1 and its opacity mirrored, lo + hi - v, as VTK's MinIP
        # test mirrors its data: the minimum is inside, not the background's)
        la_image, la_prop, rgba, rgba_prop = la_and_rgba(scene, mode == V.MINIMUM_INTENSITY_BLEND)
        with_image(scene, rgba, rgba_prop)
        ref, _ = R.render_with(vtk_at(0.1, mode), scene)
        with_image(scene, la_image, la_prop)
        compare(check, "LA, %s vs VTK's RGBA of it, d=0.1" % label, scene, ref, mode)
        own, _ = R.render_with(vtk_at(0.1, mode), scene)
        check(lit(own) < 0.1 * lit(ref), "VTK 9.1's own LA %s is not that: %d pixels lit "
              "against %d (its rays keep their first sample, in the transparent background)"
              % (label, lit(own), lit(ref)))


def la_and_rgba(scene, mirror):
    """scene's LA image and property (component 1 and the opacity mirrored with mirror),
    and an RGBA image and property of the same colours and opacity."""
    from TestMapperComponentsDependent import la_scene
    base = la_scene()
    v = numpy_support.vtk_to_numpy(base.image.GetPointData().GetScalars()).astype(np.float64)
    lo, hi = v[:, 1].min(), v[:, 1].max()
    prop = base.property
    if mirror:
        v[:, 1] = lo + hi - v[:, 1]
        otf, _ = remapped(prop, -1.0, lo + hi)
        prop.SetScalarOpacity(otf)
    la = vtk.vtkImageData()
    la.CopyStructure(base.image)
    la.GetPointData().SetScalars(
        numpy_support.numpy_to_vtk(np.ascontiguousarray(v.astype(np.float32)), deep=1))
    ctf = prop.GetRGBTransferFunction(0)
    rgb = np.array([ctf.GetColor(x) for x in v[:, 0]])
    rgba = vtk.vtkImageData()
    rgba.CopyStructure(base.image)
    rgba.GetPointData().SetScalars(numpy_support.numpy_to_vtk(np.ascontiguousarray(
        np.concatenate([rgb, ((v[:, 1] - lo) / (hi - lo))[:, None]], 1).astype(np.float32)),
        deep=1))
    rgba_prop = vtk.vtkVolumeProperty()
    rgba_prop.IndependentComponentsOff()
    rgba_prop.SetInterpolationTypeToLinear()
    otf, _ = remapped(prop, 1.0 / (hi - lo), -lo / (hi - lo))
    rgba_prop.SetScalarOpacity(otf)
    return la, prop, rgba, rgba_prop


def dependent_scene(scene, n):
    """The phantom's first n of the four components, dependent (IndependentComponentsOff)."""
    sc = R.standard_scene("rotated", "smooth", size=(128, 128), scalar_type="float32")
    v = numpy_support.vtk_to_numpy(scene.image.GetPointData().GetScalars())[:, :n]
    image = vtk.vtkImageData()
    image.CopyStructure(scene.image)
    image.GetPointData().SetScalars(numpy_support.numpy_to_vtk(np.ascontiguousarray(v), deep=1))
    prop = vtk.vtkVolumeProperty()
    prop.IndependentComponentsOff()
    prop.SetScalarOpacity(scene.property.GetScalarOpacity(0))
    prop.SetColor(scene.property.GetRGBTransferFunction(0))
    prop.GetIsoSurfaceValues().SetValue(0, 100.0)
    return with_image(sc, image, prop)


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    save = None
    if "--save" in argv:
        save = argv[argv.index("--save") + 1]
        os.makedirs(save, exist_ok=True)
    port = argv[0] if argv else ""
    failures = []

    def check(ok, what):
        print("%s: %s" % ("ok" if ok else "FAILED", what))
        sys.stdout.flush()
        if not ok:
            failures.append(what)

    if port in PORTS:
        run_port(port, check, save)
    elif port == "Independent":
        independent(check, save)
    elif port == "DependentLA":
        dependent_la(check, save)
    elif port == "Errors":
        errors(check, save)
    else:
        sys.exit("usage: TestVTKComponentPorts.py {%s} [--save DIR]"
                 % ",".join(list(PORTS) + ["Independent", "DependentLA", "Errors"]))
    print("%d failure(s)" % len(failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
