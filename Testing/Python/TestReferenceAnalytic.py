"""The reference integrator against closed forms and an independent brute-force sum.

No GPU mapper is involved (one tiny window is rendered to check grab_rgb's rows).
"""
import math
import sys

import numpy as np
import vtk

import preint_reference as R

failures = []


def check(cond, msg):
    print(("ok    " if cond else "FAIL  ") + msg)
    if not cond:
        failures.append(msg)


def volume_from(values_zyx, spacing=(1, 1, 1), origin=(0, 0, 0), extent_start=(0, 0, 0)):
    return R._numpy_to_image(np.ascontiguousarray(values_zyx), spacing, origin, extent_start)


def centre_pixel(img):
    h, w = img.shape[:2]
    return img[h // 2, w // 2]


# 1. A uniform box seen along z: opacity 1 - (1 - a)^(L/u), colour c times that.
for u, spacing in ((1.0, (1, 1, 1)), (2.5, (0.7, 1.3, 1.9))):
    vol = volume_from(np.full((12, 10, 9), 100.0, np.float32), spacing, (3, -2, 5), (2, -4, 7))
    prop = R.sharp_property([(100.0, 0.3, (1.0, 0.5, 0.25))], 2.0, unit_distance=u)
    scene = R.make_scene(vol, prop, (41, 31), parallel=True)
    img, alpha = R.render_reference(scene.renderer, scene.volume, vol, size=scene.size,
                                    return_alpha=True)
    length = 11 * spacing[2]
    a = 1 - (1 - 0.3) ** (length / u)
    check(abs(centre_pixel(alpha) - a) < 1e-9,
          "uniform box u=%g spacing=%s: opacity %.12f, closed form %.12f"
          % (u, spacing, centre_pixel(alpha), a))
    check(np.allclose(centre_pixel(img), np.array([1.0, 0.5, 0.25]) * a, atol=1e-9),
          "uniform box: colour %s = c * opacity" % (centre_pixel(img),))
    check(alpha[0, 0] == 0 and np.all(img[0, 0] == 0), "a pixel that misses the box is background")


# 2. A scalar ramp along z, two spikes of different colours: brute force, both directions.
def brute_force(prop, s_front, s_back, length, n=200000):
    """Composite n slabs of the ramp front to back, TF evaluated per sample (GetValue)."""
    otf = prop.GetScalarOpacity()
    ctf = prop.GetRGBTransferFunction()
    u = prop.GetScalarOpacityUnitDistance()
    w = (np.arange(n) + 0.5) / n
    s = s_front + w * (s_back - s_front)
    h = length / n
    a = np.array([otf.GetValue(x) for x in s])
    c = np.array([ctf.GetColor(x) for x in s])
    tau = -np.log1p(-np.minimum(a, 1 - 1e-7)) / u
    od = tau * h
    trans = np.exp(-(np.cumsum(od) - od))
    rgb = ((1 - np.exp(-od)) * trans) @ c
    return rgb, 1 - math.exp(-od.sum())


nz = 17
ramp = np.linspace(40.0, 200.0, nz)[:, None, None] * np.ones((nz, 6, 6))
vol = volume_from(ramp.astype(np.float32), spacing=(1, 1, 1.5))
prop = R.sharp_property([(80.0, 0.6, (1.0, 0.2, 0.1)), (150.0, 0.9, (0.1, 0.3, 1.0))], 2.0)
for elevation_flip, (sf, sb) in ((False, (200.0, 40.0)), (True, (40.0, 200.0))):
    scene = R.make_scene(vol, prop, (21, 21), parallel=True)
    if elevation_flip:  # look from -z: the low scalars are in front
        cam = scene.renderer.GetActiveCamera()
        cam.Azimuth(180)
        scene.renderer.ResetCameraClippingRange(R._world_bounds(vol, scene.volume)[0])
    img, alpha = R.render_reference(scene.renderer, scene.volume, vol, size=scene.size,
                                    return_alpha=True)
    rgb_bf, a_bf = brute_force(prop, sf, sb, (nz - 1) * 1.5)
    got = centre_pixel(img)
    check(abs(centre_pixel(alpha) - a_bf) < 2e-5 and np.abs(got - rgb_bf).max() < 2e-5,
          "ramp %g -> %g: reference %s / %.6f, brute force %s / %.6f"
          % (sf, sb, np.round(got, 6), centre_pixel(alpha), np.round(rgb_bf, 6), a_bf))
    if not elevation_flip:
        front_high = got  # the blue spike (150) in front
    else:
        check(got[0] > front_high[0] + 0.05 and got[2] < front_high[2] - 0.05,
              "the front spike weighs more: redder with the red spike in front (asymmetry)")


# 3. The reference's own discretisation is negligible: step 1/16 vs 1/64 voxel.
scene = R.standard_scene("rotated", "sharp", size=(64, 64), n=40)
fine = R.render_reference(scene.renderer, scene.volume, scene.image, size=scene.size, step=1 / 64)
default = R.render_reference(scene.renderer, scene.volume, scene.image, size=scene.size)
p = R.psnr(fine, default)
check(p > 65, "phantom, step 1/16 vs 1/64 voxel: %.1f dB > 65" % p)
coarse = R.render_reference(scene.renderer, scene.volume, scene.image, size=scene.size, step=1.0)
check(R.psnr(fine, coarse) < p, "a coarser step is further from the fine one (%.1f dB)"
      % R.psnr(fine, coarse))

# 4. Background colour/image and a z-buffer that ends the rays half way.
vol = volume_from(np.full((11, 8, 8), 100.0, np.float32))
prop = R.sharp_property([(100.0, 0.2, (1.0, 1.0, 1.0))], 2.0)
scene = R.make_scene(vol, prop, (15, 15), parallel=True, background=(0.0, 0.4, 0.8))
img, alpha = R.render_reference(scene.renderer, scene.volume, vol, size=scene.size,
                                return_alpha=True)
a = 1 - 0.8 ** 10
check(np.allclose(centre_pixel(img), a + (1 - a) * np.array([0, 0.4, 0.8]), atol=1e-9),
      "composited over the renderer's background")
cam = scene.renderer.GetActiveCamera()
near, far = cam.GetClippingRange()
zmid = 5.0  # world z of the middle of the box (z = 0..10)
# Parallel projection: window depth is linear in the eye distance.
depth = (cam.GetPosition()[2] - zmid - near) / (far - near)
zb = np.full((15, 15), depth)
bg = np.zeros((15, 15, 3), np.uint8)
bg[...] = (255, 0, 0)
img, alpha = R.render_reference(scene.renderer, scene.volume, vol, size=scene.size,
                                zbuffer=zb, background=bg, return_alpha=True)
a = 1 - 0.8 ** 5
check(abs(centre_pixel(alpha) - a) < 1e-6 and abs(centre_pixel(img)[0] - 1.0) < 1e-9
      and abs(centre_pixel(img)[1] - a) < 1e-6,
      "z-buffer ends the ray half way (opacity %.6f, closed form %.6f) over a background image"
      % (centre_pixel(alpha), a))

# 5. Metrics.
x = np.random.default_rng(1).random((20, 30, 3))
check(R.psnr(x, x) == float("inf") and abs(R.ssim(x, x) - 1) < 1e-12, "psnr/ssim of identical images")
check(abs(R.psnr(np.zeros((4, 4, 3), np.uint8), np.full((4, 4, 3), 255, np.uint8))) < 1e-12,
      "psnr of black vs white is 0 dB")

# 6. Bad input is refused with a clear exception.
def refused(fn, what):
    try:
        fn()
    except ValueError as e:
        check(True, "%s refused: %s" % (what, e))
        return
    check(False, "%s not refused" % what)


empty = vtk.vtkImageData()
empty.SetDimensions(4, 4, 4)
refused(lambda: R.render_reference(scene.renderer, scene.volume, empty, size=(8, 8)), "no scalars")
two = vtk.vtkImageData()
two.SetDimensions(4, 4, 4)
arr = vtk.vtkFloatArray()
arr.SetNumberOfComponents(2)
arr.SetNumberOfTuples(64)
two.GetPointData().SetScalars(arr)
refused(lambda: R.render_reference(scene.renderer, scene.volume, two, size=(8, 8)), "2 components")
thin = volume_from(np.zeros((1, 4, 4), np.float32))
refused(lambda: R.render_reference(scene.renderer, scene.volume, thin, size=(8, 8)), "1-voxel slab")
shaded = vtk.vtkVolumeProperty()
shaded.DeepCopy(prop)
shaded.ShadeOn()
# A shaded property is rendered (TestReferenceShading*.py checks how); a lighting model
# that does not exist is refused.
lit = R.render_reference(scene.renderer, scene.volume, vol, prop=shaded, size=(8, 8))
check(lit.shape == (8, 8, 3) and bool(np.all(np.isfinite(lit))), "a shaded property renders")
refused(lambda: R.render_reference(scene.renderer, scene.volume, vol, prop=shaded, size=(8, 8),
                                   lighting="phong"), "unknown lighting model")
nan = volume_from(np.full((4, 4, 4), np.nan, np.float32))
refused(lambda: R.render_reference(scene.renderer, scene.volume, nan, size=(8, 8)), "NaN scalars")

# 7. grab_rgb returns the top row first: a red square in the top half of the window.
ren = vtk.vtkRenderer()
ren.SetBackground(0, 0, 1)
plane = vtk.vtkPlaneSource()
plane.SetOrigin(-1, 0, 0)
plane.SetPoint1(1, 0, 0)
plane.SetPoint2(-1, 1, 0)
mapper = vtk.vtkPolyDataMapper()
mapper.SetInputConnection(plane.GetOutputPort())
actor = vtk.vtkActor()
actor.SetMapper(mapper)
actor.GetProperty().SetColor(1, 0, 0)
actor.GetProperty().LightingOff()
ren.AddActor(actor)
win = vtk.vtkRenderWindow()
win.SetSize(40, 30)
win.OffScreenRenderingOn()
win.AddRenderer(ren)
cam = ren.GetActiveCamera()
cam.ParallelProjectionOn()
cam.SetPosition(0, 0, 5)
cam.SetFocalPoint(0, 0, 0)
cam.SetViewUp(0, 1, 0)
cam.SetParallelScale(1.0)  # the window spans y in [-1, 1]: the plane is its top half
cam.SetClippingRange(1, 10)
win.Render()
rgb = R.grab_rgb(win)
check(rgb.shape == (30, 40, 3) and rgb.dtype == np.uint8, "grab_rgb shape %r" % (rgb.shape,))
check(tuple(rgb[2, 20]) == (255, 0, 0) and tuple(rgb[27, 20]) == (0, 0, 255),
      "grab_rgb: row 0 is the top (top %s, bottom %s)" % (rgb[2, 20], rgb[27, 20]))

if failures:
    sys.exit("%d failure(s): %s" % (len(failures), "; ".join(failures)))
print("all ok")
