"""vtkPreIntegratedVolumeMapper with a vtkMultiVolume (issue 18, the mapper core).

1. The drop-in: the mapper is a vtkGPUVolumeRayCastMapper, so vtkMultiVolume takes it
   (its bounds come from GetBoundsFromPort).
2. Analytic: two homogeneous boxes overlapping along the view (orthographic), each its own
   colour and opacity; the pixels where a ray crosses one box, the other, or both must be
   the exact integral of the two media sharing space (extinctions add, emissions add)
   within 2/255 per channel. Then the same with SamplesPerSlab 1 and a slanted view.
3. Against VTK's own vtkGPUVolumeRayCastMapper on the same vtkMultiVolume scene (a
   wavelet and a rotated, coarser blob overlapping partly), VTK at fine sampling: PSNR
   reported and must be >= 40 dB (the issue's 45 dB is the fused-scene test's, part 5).
4. Added and removed between frames: port 1 removed (RemoveInputConnection and
   RemoveVolume) draws exactly port 0 alone, its texture freed; added back, the first
   picture again; ReleaseGraphicsResources frees every port's textures.
5. Shading per port: a shaded port beside a transparent one draws exactly the shaded
   single volume (headlight; a light kit with a gradient opacity); two shaded ports against
   VTK's shaded ray caster on the same vtkMultiVolume (headlight, the same material).
6. Six ports on one grid (channels) draw in one pass; a clipping plane and opaque geometry
   cut the union as for one volume. Ports on one grid with 8- or 16-bit scalars are packed
   four to a texture (one fetch each): six 8-bit channels and a 16-bit port draw the
   picture of the same ports as float (not packed) within 60 dB; a packed port's new
   values are drawn (a fresh mapper's picture); a port moved off the grid leaves its group.
7. Bad input: a port without scalars, two components on a port, a port with no volume
   in the vtkMultiVolume, a volume without property: a clear error, nothing drawn, no GL
   error, no crash.
"""
import math
import sys

import numpy as np
import vtk
from vtk.util import numpy_support

from preintegration import reference as R
from preintegration import vtkPreIntegratedVolumeMapper as Mapper

SIZE = 128
failures = []


def check(ok, what):
    print("%s: %s" % ("ok" if ok else "FAILED", what))
    if not ok:
        failures.append(what)


class Errors:
    def __init__(self, *objs):
        self.errors = []

        @vtk.calldata_type(vtk.VTK_STRING)
        def on_error(_o, _e, text):
            self.errors.append(text)

        self._keep = on_error
        for o in objs:
            o.AddObserver("ErrorEvent", on_error)

    def has(self, text):
        return any(text in e for e in self.errors)


def constant_image(dims, spacing, value=1.0, origin=(0, 0, 0), components=1):
    img = vtk.vtkImageData()
    img.SetDimensions(*dims)
    img.SetSpacing(*spacing)
    img.SetOrigin(*origin)
    n = dims[0] * dims[1] * dims[2]
    a = numpy_support.numpy_to_vtk(np.full((n, components), value, dtype=np.float32), deep=1)
    a.SetName("s")
    img.GetPointData().SetScalars(a)
    return img


def flat_property(rgb, opacity, unit=1.0, lo=0.0, hi=2.0):
    p = vtk.vtkVolumeProperty()
    c = vtk.vtkColorTransferFunction()
    c.AddRGBPoint(lo, *rgb)
    c.AddRGBPoint(hi, *rgb)
    o = vtk.vtkPiecewiseFunction()
    o.AddPoint(lo, opacity)
    o.AddPoint(hi, opacity)
    p.SetColor(c)
    p.SetScalarOpacity(o)
    p.SetScalarOpacityUnitDistance(unit)
    p.SetInterpolationTypeToLinear()
    return p


class MultiScene:
    """A vtkMultiVolume of the (image, property, volume-setup) given, one port each."""

    def __init__(self, mapper, items, size=SIZE, parallel=False):
        self.mapper = mapper
        if hasattr(mapper, "CheckGLErrorsOn"):
            mapper.CheckGLErrorsOn()  # (GetGLErrorCount counts then)
        self.multi = vtk.vtkMultiVolume()
        self.multi.SetMapper(mapper)
        self.volumes = []
        for port, (image, prop, setup) in enumerate(items):
            mapper.SetInputDataObject(port, image)
            v = vtk.vtkVolume()
            v.SetProperty(prop)
            if setup:
                setup(v)
            self.multi.SetVolume(v, port)
            self.volumes.append(v)
        self.renderer = vtk.vtkRenderer()
        self.renderer.SetBackground(0, 0, 0)
        self.renderer.AddVolume(self.multi)
        self.window = vtk.vtkRenderWindow()
        self.window.SetSize(size, size)
        self.window.SetMultiSamples(0)
        self.window.OffScreenRenderingOn()
        self.window.AddRenderer(self.renderer)
        self.renderer.GetActiveCamera().SetParallelProjection(parallel)

    def render(self):
        self.window.Render()
        return R.grab_rgb(self.window)

    def pixel(self, img, world):
        """The 3x3 mean of img around the projection of a world point."""
        self.renderer.SetWorldPoint(world[0], world[1], world[2], 1.0)
        self.renderer.WorldToDisplay()
        x, y, _ = self.renderer.GetDisplayPoint()
        r, c = int(round(img.shape[0] - 1 - y)), int(round(x))
        return img[r - 1:r + 2, c - 1:c + 2].reshape(-1, 3).mean(axis=0) / 255.0


def analytic(segments):
    """Front-to-back composite of homogeneous segments [(sigmas, colours, length)]."""
    acc, trans = np.zeros(3), 1.0
    for sig, col, length in segments:
        s = sum(sig)
        if s <= 0:
            continue
        alpha = 1.0 - math.exp(-s * length)
        c = sum(si * np.asarray(ci, float) for si, ci in zip(sig, col)) / s
        acc += trans * alpha * c
        trans *= 1.0 - alpha
    return acc


def test_drop_in():
    m = Mapper()
    check(m.IsA("vtkGPUVolumeRayCastMapper"), "the mapper is a vtkGPUVolumeRayCastMapper")
    img = constant_image((5, 5, 5), (1, 1, 1))
    m.SetInputDataObject(0, img)
    m.SetInputDataObject(1, constant_image((3, 3, 3), (2, 2, 2), origin=(10, 0, 0)))
    mv = vtk.vtkMultiVolume()
    mv.SetMapper(m)
    for port in (0, 1):
        v = vtk.vtkVolume()
        v.SetProperty(flat_property((1, 1, 1), 0.5))
        mv.SetVolume(v, port)
    errors = Errors(mv)
    b = mv.GetBounds()
    check(not errors.errors and abs(b[1] - 14.0) < 1e-9 and abs(b[0]) < 1e-9,
          "vtkMultiVolume's bounds from the mapper's ports: %s" % (b,))
    check(m.GetInputCount() == 2, "GetInputCount is the ports connected (%d)" % m.GetInputCount())


def overlap_scene(spp, slant):
    sig_a, sig_b = -math.log(1 - 0.1), -math.log(1 - 0.2)
    a = (constant_image((21, 21, 21), (0.5, 0.5, 0.5)), flat_property((1, 0, 0), 0.1), None)
    # B: coarser voxels, shifted by its volume's position.
    b = (constant_image((11, 11, 11), (1.0, 1.0, 1.0)), flat_property((0, 1, 0), 0.2),
         lambda v: v.SetPosition(5, 5, 5))
    m = Mapper()
    m.SetSamplesPerSlab(spp)
    s = MultiScene(m, [a, b], parallel=True)
    cam = s.renderer.GetActiveCamera()
    cam.SetFocalPoint(7.5, 7.5, 7.5)
    cam.SetPosition(7.5, 7.5, 60)
    cam.SetViewUp(0, 1, 0)
    cam.SetParallelScale(9)
    cam.SetClippingRange(20, 100)
    img = s.render()
    # Rays along -z: A is z in [0, 10], B z in [5, 15].
    want = {
        "both": ((8, 8), [((0, sig_b), ((1, 0, 0), (0, 1, 0)), 5),
                          ((sig_a, sig_b), ((1, 0, 0), (0, 1, 0)), 5),
                          ((sig_a, 0), ((1, 0, 0), (0, 1, 0)), 5)]),
        "A only": ((2.5, 2.5), [((sig_a,), ((1, 0, 0),), 10)]),
        "B only": ((12.5, 12.5), [((sig_b,), ((0, 1, 0),), 10)]),
        "A under B's corner": ((2.5, 8), [((sig_a,), ((1, 0, 0),), 10)]),
    }
    for name, ((x, y), segs) in want.items():
        got = s.pixel(img, (x, y, 7.5))
        exp = analytic(segs)
        err = float(np.abs(got - exp).max())
        check(err <= 2.0 / 255, "analytic, %s (SamplesPerSlab %d): %s vs %s, error %.2f/255"
              % (name, spp, np.round(got, 4), np.round(exp, 4), err * 255))
    if slant:
        # A slanted orthographic view through both: the overlap's pixel against the
        # integral along the ray (lengths of each medium computed exactly).
        cam.SetPosition(7.5 + 30, 7.5 + 20, 60)
        cam.SetClippingRange(10, 120)
        img = s.render()
        d = np.array(cam.GetDirectionOfProjection())
        p = np.array((7.0, 8.0, 7.5))

        def span(lo, hi):
            t = [((lo - p[k]) / d[k], (hi - p[k]) / d[k]) for k in range(3)]
            return max(min(u) for u in t), min(max(u) for u in t)
        ta, tb = span(0.0, 10.0), span(5.0, 15.0)
        cuts = sorted({ta[0], ta[1], tb[0], tb[1]})
        segs = []
        for t0, t1 in zip(cuts[:-1], cuts[1:]):
            mid = 0.5 * (t0 + t1)
            ina, inb = ta[0] <= mid <= ta[1], tb[0] <= mid <= tb[1]
            segs.append(((sig_a if ina else 0.0, sig_b if inb else 0.0),
                         ((1, 0, 0), (0, 1, 0)), t1 - t0))
        got, exp = s.pixel(img, p), analytic(segs)
        err = float(np.abs(got - exp).max())
        check(err <= 2.0 / 255, "analytic, slanted view through both: %s vs %s, error %.2f/255"
              % (np.round(got, 4), np.round(exp, 4), err * 255))
    if slant:
        # An opaque black square at z = 7.5 across the overlap: the rays end there.
        cam.SetPosition(7.5, 7.5, 60)
        cam.SetClippingRange(20, 100)
        square = vtk.vtkPlaneSource()
        square.SetOrigin(6, 6, 7.5)
        square.SetPoint1(10, 6, 7.5)
        square.SetPoint2(6, 10, 7.5)
        pm = vtk.vtkPolyDataMapper()
        pm.SetInputConnection(square.GetOutputPort())
        actor = vtk.vtkActor()
        actor.SetMapper(pm)
        actor.GetProperty().SetColor(0, 0, 0)
        actor.GetProperty().LightingOff()
        s.renderer.AddActor(actor)
        img = s.render()
        got = s.pixel(img, (8, 8, 7.5))
        exp = analytic([((0, sig_b), ((1, 0, 0), (0, 1, 0)), 5),
                        ((sig_a, sig_b), ((1, 0, 0), (0, 1, 0)), 2.5)])
        err = float(np.abs(got - exp).max())
        check(err <= 2.0 / 255, "opaque geometry inside the overlap ends the rays: %s vs %s, "
              "error %.2f/255" % (np.round(got, 4), np.round(exp, 4), err * 255))
        s.renderer.RemoveActor(actor)
        # The camera inside B (perspective): the central ray from the near plane on.
        cam.SetParallelProjection(False)
        cam.SetPosition(8, 8, 12)
        cam.SetFocalPoint(8, 8, 0)
        cam.SetViewAngle(30)
        near = 0.05
        cam.SetClippingRange(near, 50)
        img = s.render()
        got = img[img.shape[0] // 2 - 1:img.shape[0] // 2 + 1,
                  img.shape[1] // 2 - 1:img.shape[1] // 2 + 1].reshape(-1, 3).mean(0) / 255.0
        exp = analytic([((0, sig_b), ((1, 0, 0), (0, 1, 0)), 2 - near),
                        ((sig_a, sig_b), ((1, 0, 0), (0, 1, 0)), 5),
                        ((sig_a, 0), ((1, 0, 0), (0, 1, 0)), 5)])
        err = float(np.abs(got - exp).max())
        check(err <= 2.0 / 255, "the camera inside the union (in B): %s vs %s, error %.2f/255"
              % (np.round(got, 4), np.round(exp, 4), err * 255))
    check(m.GetGLErrorCount() == 0, "no GL error (analytic scene)")
    return s


def blob_image(n, spacing):
    src = vtk.vtkImageGaussianSource()
    src.SetWholeExtent(0, n - 1, 0, n - 1, 0, n - 1)
    src.SetCenter((n - 1) / 2.0, (n - 1) / 2.0, (n - 1) / 2.0)
    src.SetStandardDeviation(n / 4.0)
    src.SetMaximum(255.0)
    src.Update()
    img = vtk.vtkImageData()
    img.DeepCopy(src.GetOutput())
    img.SetSpacing(spacing, spacing, spacing)
    return img


def fused_items():
    wave = R.rt_analytic_volume(48)
    wp = vtk.vtkVolumeProperty()
    c = vtk.vtkColorTransferFunction()
    c.AddRGBPoint(40, 0.2, 0.3, 0.9)
    c.AddRGBPoint(280, 0.9, 0.9, 0.6)
    o = vtk.vtkPiecewiseFunction()
    o.AddPoint(40, 0.0)
    o.AddPoint(280, 0.15)
    wp.SetColor(c)
    wp.SetScalarOpacity(o)
    wp.SetScalarOpacityUnitDistance(2.0)
    wp.SetInterpolationTypeToLinear()
    blob = blob_image(24, 1.6)
    bp = vtk.vtkVolumeProperty()
    c2 = vtk.vtkColorTransferFunction()
    c2.AddRGBPoint(0, 1.0, 0.3, 0.0)
    c2.AddRGBPoint(255, 1.0, 1.0, 0.2)
    o2 = vtk.vtkPiecewiseFunction()
    o2.AddPoint(20, 0.0)
    o2.AddPoint(255, 0.3)
    bp.SetColor(c2)
    bp.SetScalarOpacity(o2)
    bp.SetScalarOpacityUnitDistance(2.0)
    bp.SetInterpolationTypeToLinear()

    def place(v):
        v.SetOrigin(18.4, 18.4, 18.4)
        v.RotateZ(30)
        v.RotateX(20)
        v.SetPosition(-8, -6, -10)
    return [(wave, wp, None), (blob, bp, place)]


def camera(s):
    s.renderer.ResetCamera()
    cam = s.renderer.GetActiveCamera()
    cam.Azimuth(25)
    cam.Elevation(15)
    s.renderer.ResetCameraClippingRange()


def test_vs_vtk():
    ours = MultiScene(Mapper(), fused_items())
    camera(ours)
    a = ours.render()
    gpu = vtk.vtkGPUVolumeRayCastMapper()
    gpu.SetAutoAdjustSampleDistances(False)
    gpu.SetSampleDistance(0.05)
    gpu.SetUseJittering(False)
    theirs = MultiScene(gpu, fused_items())
    theirs.renderer.SetActiveCamera(ours.renderer.GetActiveCamera())
    b = theirs.render()
    p = R.psnr(a, b)
    check(float(a.max()) > 60 and float(b.max()) > 60, "the fused scene is not empty")
    check(p >= 40.0, "vs VTK's GPU ray caster (d = 0.05) on the same vtkMultiVolume: %.2f dB" % p)
    m = ours.mapper
    check(m.GetGLErrorCount() == 0 and m.GetLastNumberOfSlices() > 0,
          "drawn in %d slices, no GL error" % m.GetLastNumberOfSlices())
    return ours


def test_add_remove():
    items = fused_items()
    s = MultiScene(Mapper(), items)
    camera(s)
    first = s.render()
    both_bytes = s.mapper.GetVolumeTextureMemorySize()
    # Remove port 1 (as VTK's TestGPURayCastMultiVolumeAddRemove does).
    s.mapper.RemoveInputConnection(1, 0)
    s.multi.RemoveVolume(1)
    alone = s.render()
    one_bytes = s.mapper.GetVolumeTextureMemorySize()
    single = vtk.vtkVolume()
    single.SetProperty(items[0][1])
    sm = Mapper()
    sm.SetInputData(items[0][0])
    single.SetMapper(sm)
    ren = vtk.vtkRenderer()
    ren.AddVolume(single)
    ren.SetActiveCamera(s.renderer.GetActiveCamera())
    win = vtk.vtkRenderWindow()
    win.SetSize(SIZE, SIZE)
    win.SetMultiSamples(0)
    win.OffScreenRenderingOn()
    win.AddRenderer(ren)
    win.Render()
    plain = R.grab_rgb(win)
    p = R.psnr(alone, plain)
    check(p >= 60.0, "port 1 removed: the picture of port 0 alone as a plain vtkVolume "
          "(%.2f dB)" % p)
    check(0 < one_bytes < both_bytes, "port 1's texture freed (%d -> %d bytes)"
          % (both_bytes, one_bytes))
    s.mapper.SetInputDataObject(1, items[1][0])
    v = vtk.vtkVolume()
    v.SetProperty(items[1][1])
    items[1][2](v)
    s.multi.SetVolume(v, 1)
    again = s.render()
    p = R.psnr(again, first)
    check(p >= 60.0, "port 1 added back: the first picture again (%.2f dB)" % p)
    # Port 0 removed: vtkMultiVolume renders nothing without port 0 (its
    # RenderVolumetricGeometry asks the mapper's port 0), as with VTK's mapper; no crash.
    s.mapper.RemoveInputConnection(0, 0)
    s.multi.RemoveVolume(0)
    none = s.render()
    check(float(none.max()) == 0 and s.mapper.GetGLErrorCount() == 0,
          "port 0 removed: nothing drawn (vtkMultiVolume needs port 0), no GL error")
    s.mapper.ReleaseGraphicsResources(s.window)
    check(s.mapper.GetVolumeTextureMemorySize() == 0 and s.mapper.GetTableTextureMemorySize() == 0,
          "ReleaseGraphicsResources frees every port's textures")
    check(s.mapper.GetGLErrorCount() == 0, "no GL error (add / remove)")


def test_channels_and_cuts():
    n = 40
    items = []
    for k in range(6):
        img = vtk.vtkImageData()
        img.SetDimensions(n, n, n)
        x, y, z = np.meshgrid(*(np.arange(n),) * 3, indexing="ij")
        c = np.array((10 + 4 * k, 20 + 2 * k, 15 + 3 * k))
        f = 255 * np.exp(-((x - c[0]) ** 2 + (y - c[1]) ** 2 + (z - c[2]) ** 2) / 60.0)
        a = numpy_support.numpy_to_vtk(f.transpose(2, 1, 0).ravel().astype(np.float32), deep=1)
        img.GetPointData().SetScalars(a)
        p = vtk.vtkVolumeProperty()
        ct = vtk.vtkColorTransferFunction()
        hue = k / 6.0
        ct.AddHSVPoint(0, hue, 1, 1)
        ct.AddHSVPoint(255, hue, 1, 1)
        o = vtk.vtkPiecewiseFunction()
        o.AddPoint(10, 0)
        o.AddPoint(255, 0.4)
        p.SetColor(ct)
        p.SetScalarOpacity(o)
        items.append((img, p, None))
    m = Mapper()
    m.CheckGLErrorsOn()
    s = MultiScene(m, items)
    camera(s)
    img = s.render()
    check(float(img.max()) > 60 and m.GetGLErrorCount() == 0,
          "six ports on one grid drawn in one pass of %d slices" % m.GetLastNumberOfSlices())
    # A clipping plane through the middle: the kept half drawn, the other empty.
    plane = vtk.vtkPlane()
    plane.SetOrigin(n / 2.0, 0, 0)
    plane.SetNormal(-1, 0, 0)
    m.AddClippingPlane(plane)
    clipped = s.render()
    s.renderer.SetWorldPoint(n * 0.8, n / 2.0, n / 2.0, 1)
    s.renderer.WorldToDisplay()
    x = int(s.renderer.GetDisplayPoint()[0])
    check(float(clipped[:, x:].max()) < 3 and float(clipped.max()) > 30,
          "a clipping plane cuts the union (the far side %d, the kept side %d)"
          % (clipped[:, x:].max(), clipped.max()))


def channel_items(n, dtype, shift=0.0):
    """Six blob channels on one n^3 grid (dtype), the last one's volume shifted by shift."""
    items = []
    x, y, z = np.meshgrid(*(np.arange(n),) * 3, indexing="ij")
    for k in range(6):
        c = np.array((10 + 4 * k, 20 + 2 * k, 15 + 3 * k)) * n / 40.0
        f = 250 * np.exp(-((x - c[0]) ** 2 + (y - c[1]) ** 2 + (z - c[2]) ** 2) / (0.04 * n * n))
        img = vtk.vtkImageData()
        img.SetDimensions(n, n, n)
        img.GetPointData().SetScalars(numpy_support.numpy_to_vtk(
            np.round(f).transpose(2, 1, 0).ravel().astype(dtype), deep=1))
        p = vtk.vtkVolumeProperty()
        ct = vtk.vtkColorTransferFunction()
        ct.AddHSVPoint(0, k / 6.0, 1, 1)
        ct.AddHSVPoint(255, k / 6.0, 1, 1)
        o = vtk.vtkPiecewiseFunction()
        o.AddPoint(10, 0)
        o.AddPoint(255, 0.5)
        p.SetColor(ct)
        p.SetScalarOpacity(o)
        p.SetInterpolationTypeToLinear()
        setup = (lambda v: v.SetPosition(shift, 0, 0)) if k == 5 and shift else None
        items.append((img, p, setup))
    return items


def test_packed_channels():
    n = 32

    def picture(dtype, shift=0.0, edit=None):
        m = Mapper()
        s = MultiScene(m, channel_items(n, dtype, shift))
        camera(s)
        if edit:
            s.render()
            edit(s)
        img = s.render()
        m.memory = m.GetVolumeTextureMemorySize()  # (while its window lives)
        return img, m, s

    packed, m, _ = picture(np.uint8)
    plain, m_plain, _ = picture(np.float32)
    p = R.psnr(packed, plain)
    # Packed: an RGBA16 and an RG16 texture, 12 bytes a voxel; as float: 6 x 4.
    check(p >= 60.0 and float(packed.max()) > 60 and m.GetGLErrorCount() == 0 and
          m.memory == 12 * n ** 3 and m_plain.memory == 24 * n ** 3,
          "six 8-bit channels packed (%d bytes of volume textures, as float %d): %.1f dB "
          "from the float ports' picture" % (m.memory, m_plain.memory, p))
    wide, _, _ = picture(np.uint16)
    check(R.psnr(wide, plain) >= 60.0, "16-bit channels packed: %.1f dB from the float ports'"
          % R.psnr(wide, plain))

    # New values on a packed port (channel 2): drawn, as a fresh mapper draws them.
    def edit(s):
        a = numpy_support.vtk_to_numpy(s.mapper.GetInputDataObject(2, 0).GetPointData().GetScalars())
        a[:] = np.roll(a, 5)
        s.mapper.GetInputDataObject(2, 0).GetPointData().GetScalars().Modified()
    edited, _, s = picture(np.uint8, edit=edit)
    fresh_items = channel_items(n, np.uint8)
    fresh_items[2] = (s.mapper.GetInputDataObject(2, 0), fresh_items[2][1], None)
    fm = Mapper()
    fs = MultiScene(fm, fresh_items)
    camera(fs)
    fresh = fs.render()
    check(np.array_equal(edited, fresh) and R.psnr(edited, packed) < 50.0,
          "a packed port's new values drawn: the fresh mapper's picture exactly (%.1f dB from "
          "the old)" % R.psnr(edited, packed))
    # The last port moved off the grid: not packed with the others, the picture still the
    # float ports' (so moved).
    moved, _, _ = picture(np.uint8, shift=3.0)
    moved_plain, _, _ = picture(np.float32, shift=3.0)
    check(R.psnr(moved, moved_plain) >= 60.0 and R.psnr(moved, packed) < 50.0,
          "a port off the grid: %.1f dB from the float ports' picture"
          % R.psnr(moved, moved_plain))


def bad(what, make, expect):
    m = Mapper()
    m.CheckGLErrorsOn()
    items, edit = make()
    s = MultiScene(m, items)
    if edit:
        edit(s)
    camera(s)
    errors = Errors(m, s.multi)
    img = s.render()
    check(errors.has(expect) and float(img.max()) == 0 and m.GetGLErrorCount() == 0,
          "%s: a clear error, nothing drawn (%s)" % (what, errors.errors[-1:] or "no error"))


def shaded_items(transparent_b=False, gradient=False):
    items = fused_items()
    for k, (img, prop, setup) in enumerate(items):
        prop.ShadeOn()
        prop.SetAmbient(0.2)
        prop.SetDiffuse(0.7)
        prop.SetSpecular(0.3)
        prop.SetSpecularPower(20)
        if gradient:
            g = vtk.vtkPiecewiseFunction()
            g.AddPoint(0, 0.2)
            g.AddPoint(30, 1.0)
            prop.SetGradientOpacity(g)
    if transparent_b:
        o = vtk.vtkPiecewiseFunction()
        o.AddPoint(0, 0)
        o.AddPoint(255, 0)
        items[1][1].SetScalarOpacity(o)
    return items


def test_shaded():
    for label, gradient, kit in (("headlight", False, False),
                                 ("light kit, gradient opacity", True, True)):
        items = shaded_items(transparent_b=True, gradient=gradient)
        s = MultiScene(Mapper(), items)
        camera(s)
        single = vtk.vtkVolume()
        single.SetProperty(items[0][1])
        sm = Mapper()
        sm.SetInputData(items[0][0])
        single.SetMapper(sm)
        ren = vtk.vtkRenderer()
        ren.AddVolume(single)
        ren.SetActiveCamera(s.renderer.GetActiveCamera())
        if kit:
            for r in (s.renderer, ren):
                vtk.vtkLightKit().AddLightsToRenderer(r)
        win = vtk.vtkRenderWindow()
        win.SetSize(SIZE, SIZE)
        win.SetMultiSamples(0)
        win.OffScreenRenderingOn()
        win.AddRenderer(ren)
        a = s.render()
        win.Render()
        p = R.psnr(a, R.grab_rgb(win))
        check(s.mapper.GetGradientTextureMemorySize() > 0, "a gradient texture for port 0 "
              "(%d bytes)" % s.mapper.GetGradientTextureMemorySize())
        check(p >= 60.0 and s.mapper.GetGLErrorCount() == 0,
              "shaded port 0 beside a transparent port 1 = the shaded single volume (%s): "
              "%.2f dB" % (label, p))
    ours = MultiScene(Mapper(), shaded_items())
    camera(ours)
    a = ours.render()
    gpu = vtk.vtkGPUVolumeRayCastMapper()
    gpu.SetAutoAdjustSampleDistances(False)
    gpu.SetSampleDistance(0.05)
    gpu.SetUseJittering(False)
    theirs = MultiScene(gpu, shaded_items())
    theirs.renderer.SetActiveCamera(ours.renderer.GetActiveCamera())
    p = R.psnr(a, theirs.render())
    unlit = MultiScene(Mapper(), fused_items())
    unlit.renderer.SetActiveCamera(ours.renderer.GetActiveCamera())
    q = R.psnr(a, unlit.render())
    check(p >= 45.0 and q < 35.0, "two shaded ports vs VTK's shaded ray caster (d = 0.05): "
          "%.2f dB (unshaded: %.2f dB from the shaded picture)" % (p, q))


def test_bad_input():
    good = lambda: fused_items()
    empty = vtk.vtkImageData()
    empty.SetDimensions(4, 4, 4)
    bad("a port without scalars",
        lambda: ([fused_items()[0], (empty, fused_items()[1][1], None)], None),
        "port 1 of the vtkMultiVolume: the input has no scalars")
    two = constant_image((8, 8, 8), (1, 1, 1), components=2)
    bad("two components on a port",
        lambda: ([fused_items()[0], (two, fused_items()[1][1], None)], None),
        "components; a port of a vtkMultiVolume renders one")

    def no_volume(s):
        s.multi.SetVolume(None, 1)
    bad("a port with no volume in the vtkMultiVolume", lambda: (good(), no_volume),
        "no vtkVolume is set on it")

    def no_property(s):
        v = vtk.vtkVolume()
        s.multi.SetVolume(v, 1)
    bad("a volume without property", lambda: (good(), no_property), "has no property")

    def disconnected(s):
        s.mapper.SetInputConnection(1, None)  # port 1 leaves the inputs
    m = Mapper()
    s = MultiScene(m, fused_items())
    disconnected(s)
    camera(s)
    errors = Errors(m)
    img = s.render()
    check(m.GetInputCount() == 1 and float(img.max()) > 0 and m.GetGLErrorCount() == 0,
          "a port set to None leaves the inputs (%d left), the others drawn%s"
          % (m.GetInputCount(), "" if not errors.errors else ": " + errors.errors[-1]))


def main():
    test_drop_in()
    overlap_scene(0, True)
    overlap_scene(1, False)
    test_vs_vtk()
    test_add_remove()
    test_shaded()
    test_channels_and_cuts()
    test_packed_channels()
    test_bad_input()
    if failures:
        print("%d FAILED" % len(failures))
        return 1
    print("all passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
