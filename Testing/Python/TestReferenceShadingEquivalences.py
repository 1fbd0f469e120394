"""Equivalences and rules of the shaded reference that could fail.

1. ShadeOn with Ambient 1, Diffuse 0, Specular 0 (headlight) equals ShadeOff.
2. A gradient-opacity function constant 1 equals none (shading off and on), and so does
   a disabled one; rendering never creates a gradient-opacity function.
3. No light switched on (AutomaticLightCreation off): rgb = 0, opacity kept, in the
   reference and in VTK's ray caster; with it on, the automatic headlight.
4. VTK 9.1's light-complexity rule, and the automatic headlight of a renderer without
   lights; explicit lights= equal to the renderer's give the same image.
5. The headlight in parallel projection points at the camera position per pixel (not
   -DOP): its vectors differ across the image.
6. "corrected" is Blinn-Phong of the true normal, checked on a linear field.
"""
import sys

import numpy as np
import vtk

import preint_reference as R

FAILED = []


def check(ok, what):
    print("%s  %s" % ("ok   " if ok else "FAIL ", what))
    if not ok:
        FAILED.append(what)


def scene(name="posed", tf="sharp", size=64, n=32):
    return R.shaded_scene(name, tf, size=(size, size), n=n, scalar_type="float32")


def render(sc, **kw):
    return R.render_reference(sc.renderer, sc.volume, sc.image, size=sc.size, **kw)


# 1. Ambient-only shading is no shading.
for name in ("posed", "parallel"):
    sc = scene(name)
    R.shade_property(sc.property, (1.0, 0.0, 0.0, 20.0))
    lit = render(sc)
    sc.property.ShadeOff()
    plain = render(sc)
    d = float(np.abs(lit - plain).max())
    check(plain.max() > 0.1 and d < 1e-12,
          "%s: ShadeOn ka=1 kd=ks=0 equals ShadeOff (max difference %.3g)" % (name, d))

# 2. Gradient opacity that multiplies by 1.
for shade in (False, True):
    sc = scene("gradient" if shade else "gradient-unshaded", "smooth")
    prop = sc.property
    with_go = render(sc)
    one = vtk.vtkPiecewiseFunction()
    one.AddPoint(0.0, 1.0)
    one.AddPoint(255.0, 1.0)
    prop.SetGradientOpacity(one)
    const = render(sc)
    prop.SetGradientOpacity(R.phantom_gradient_opacity(sc.image))
    prop.DisableGradientOpacityOn()
    disabled = render(sc)
    prop.DisableGradientOpacityOff()
    fresh = vtk.vtkVolumeProperty()  # a property that never had a gradient opacity
    fresh.SetScalarOpacity(prop.GetScalarOpacity(0))
    fresh.SetColor(prop.GetRGBTransferFunction(0))
    fresh.SetScalarOpacityUnitDistance(prop.GetScalarOpacityUnitDistance(0))
    fresh.SetInterpolationTypeToLinear()
    R.shade_property(fresh) if shade else fresh.ShadeOff()
    none = render(sc, prop=fresh)
    label = "shade %s" % ("on" if shade else "off")
    d1 = float(np.abs(const - none).max())
    d2 = float(np.abs(disabled - none).max())
    check(d1 < 1e-12, "%s: gradient opacity constant 1 equals none (%.3g)" % (label, d1))
    check(d2 < 1e-12, "%s: a disabled gradient opacity equals none (%.3g)" % (label, d2))
    check(R.psnr(with_go, none) < 40, "%s: the scene's gradient opacity changes the image "
          "(%.1f dB from none)" % (label, R.psnr(with_go, none)))
    check(not fresh.HasGradientOpacity(0),
          "%s: rendering created no gradient-opacity function" % label)

# 3. No light on: black, opaque as before. (With AutomaticLightCreation, VTK appends a
# headlight when no light is on: the reference does too.)
sc = scene("posed")
auto = render(sc)
off = vtk.vtkLight()
off.SwitchOff()
sc.renderer.AddLight(off)
check(np.array_equal(render(sc), auto), "a switched-off light and AutomaticLightCreation: "
      "the automatic headlight, as with no lights")
sc.renderer.AutomaticLightCreationOff()
rgb, alpha = render(sc, return_alpha=True)
check(float(rgb.max()) == 0.0 and float(alpha.max()) > 0.5,
      "no light on: rgb = 0 (max %g), opacity kept (max %.2f)" % (rgb.max(), alpha.max()))
vtk_img, _ = R.render_with(R.gpu_raycast_factory(1.0), sc)
check(int(vtk_img.max()) == 0, "no light on: VTK's ray caster renders black too (max %d)"
      % vtk_img.max())
rgb_empty = render(sc, lights=[])
check(float(rgb_empty.max()) == 0.0, "lights=[]: rgb = 0")

# 4. Light complexity (vtkOpenGLGPUVolumeRayCastMapper::ReplaceShaderValues' rule).
sc = scene("posed")
lights, created = R.renderer_lights(sc.renderer)
check(created and len(lights) == 1 and R.light_complexity(lights) == 1,
      "a renderer without lights: the automatic headlight, complexity 1")


def light(kind="head", intensity=1.0, on=True, positional=False):
    lt = vtk.vtkLight()
    {"head": lt.SetLightTypeToHeadlight, "scene": lt.SetLightTypeToSceneLight,
     "camera": lt.SetLightTypeToCameraLight}[kind]()
    lt.SetIntensity(intensity)
    lt.SetSwitch(on)
    lt.SetPositional(positional)
    return lt


for lights, want, what in (
        ([], 0, "no lights"), ([light(on=False)], 0, "a switched-off headlight"),
        ([light()], 1, "one headlight"), ([light(intensity=0.5)], 2, "a dimmed headlight"),
        ([light("scene")], 2, "one scene light"), ([light(), light()], 2, "two headlights"),
        ([light(), light("scene", on=False)], 2, "a headlight and a switched-off scene light"),
        ([light("scene", positional=True)], 3, "a positional light")):
    got = R.light_complexity(lights)
    check(got == want, "complexity of %s: %d (VTK 9.1: %d)" % (what, got, want))
sc = scene("lightkit", size=48, n=24)
lc = sc.renderer.GetLights()
lc.InitTraversal()
explicit = [lc.GetNextItem() for _ in range(lc.GetNumberOfItems())]
a = render(sc, lighting="vtk91")
b = render(sc, lighting="vtk91", lights=explicit)
check(np.array_equal(a, b), "lights= the renderer's lights gives the renderer's image")

# 5. Parallel projection: the headlight vector varies per pixel.
sc = scene("parallel")
lighting = R.Lighting(sc.renderer, sc.volume, sc.image, sc.property)
origins, dirs, _, _ = R.camera_rays(sc.renderer, *sc.size)
vecs = lighting.headlight_vectors((origins + 100.0 * dirs).reshape(-1, 3))
spread = float(np.degrees(np.arccos(np.clip(vecs @ vecs.mean(axis=0) / np.linalg.norm(
    vecs.mean(axis=0)), -1, 1))).max())
check(spread > 1.0, "parallel projection: the headlight vectors spread %.1f deg (not -DOP)"
      % spread)


# 6. The "corrected" model is Blinn-Phong of the true normal: a field linear in world
# coordinates (so trilinear samples and central differences are exact) in a posed,
# anisotropic, non-uniformly scaled volume, one directional and one positional light.
img = R._numpy_to_image(np.zeros((9, 9, 9)), spacing=(0.7, 1.3, 1.1), origin=(2, -1, 3))
rot = vtk.vtkTransform()
rot.RotateWXYZ(40.0, 0.3, -1.0, 0.6)
dm = vtk.vtkMatrix3x3()
for i in range(3):
    for j in range(3):
        dm.SetElement(i, j, rot.GetMatrix().GetElement(i, j))
img.SetDirectionMatrix(dm)
pose = R.make_scene(img, vtk.vtkVolumeProperty(), (32, 32), azimuth=30, elevation=20,
                    orientation=(15, -25, 40), position=(3, 1, -2), scale=(1.0, 1.4, 0.8))
m = R.index_to_world_matrix(img, pose.volume)
g_world = np.array([0.3, -0.5, 0.8])
kk, jj, ii = np.meshgrid(*[np.arange(9.0)] * 3, indexing="ij")
idx = np.stack([ii, jj, kk, np.ones_like(ii)], axis=-1)
field = (idx @ m.T)[..., :3] @ g_world
R.shade_property(pose.property, (0.15, 0.6, 0.4, 12.0))
sun = light("scene")
sun.SetPosition(5.0, 8.0, 20.0)
sun.SetFocalPoint(0.0, 0.0, 0.0)
lamp = light("scene", positional=True)
lamp.SetPosition(-4.0, 10.0, 6.0)
lamp.SetConeAngle(180.0)
lamp.SetAttenuationValues(1.0, 0.02, 0.001)
lamp.SetAmbientColor(0.3, 0.2, 0.1)
lamp.SetDiffuseColor(0.9, 0.8, 0.6)
model = R.Lighting(pose.renderer, pose.volume, img, pose.property, "corrected", [sun, lamp])
pts = np.random.default_rng(9).uniform(2.0, 6.0, (40, 3))  # (x, y, z) index positions
grad = R.vtk_gradient(field, pts[:, ::-1].T, img.GetSpacing())
A, S = model.terms(grad, pts)
n = g_world / np.linalg.norm(g_world)
p_w = np.c_[pts, np.ones(len(pts))] @ m.T
v = np.array(pose.renderer.GetActiveCamera().GetPosition()) - p_w[:, :3]
v /= np.linalg.norm(v, axis=1, keepdims=True)
want_a = np.full((len(pts), 3), 0.15 * 0.3)  # ka * the lamp's ambient colour (sun: 0)
want_a *= np.array([1.0, 2 / 3, 1 / 3])
want_s = np.zeros((len(pts), 3))
for lt in (sun, lamp):
    to = np.array(lt.GetPosition()) - (p_w[:, :3] if lt.GetPositional() else
                                       np.array(lt.GetFocalPoint()))
    dist = np.linalg.norm(to, axis=1) if to.ndim == 2 else np.zeros(len(pts))
    lv = to / np.linalg.norm(to, axis=-1, keepdims=True) * np.ones((len(pts), 1))
    a0, a1, a2 = lt.GetAttenuationValues() if lt.GetPositional() else (1.0, 0.0, 0.0)
    att = 1.0 / (a0 + a1 * dist + a2 * dist ** 2)
    nl = np.abs(lv @ n)
    hv = lv + v
    nh = np.abs((hv / np.linalg.norm(hv, axis=1, keepdims=True)) @ n)
    want_a += 0.6 * (att * nl)[:, None] * np.array(lt.GetDiffuseColor())[None, :]
    want_s += 0.4 * (att * nh ** 12.0)[:, None] * np.array(lt.GetSpecularColor())[None, :]
err = max(float(np.abs(A - want_a).max()), float(np.abs(S - want_s).max()))
check(err < 1e-9 and float(S.max()) > 1e-3, "corrected model = Blinn-Phong of the true normal "
      "(posed, anisotropic, scaled volume; directional + positional light): %.2g" % err)

if FAILED:
    sys.exit("FAILED: %d check(s)" % len(FAILED))
print("all ok")
