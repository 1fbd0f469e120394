"""A vtkMultiVolume's ports in bricks (issue 18 item 2; docs/mapper.md "Intersecting
volumes").

A port beyond one 3D texture (GL_MAX_3D_TEXTURE_SIZE, or MaximumBrickSize along an axis)
is cut into bricks as a single volume is, each brick an entry of the multi-volume pass
with its own texture and box. Asserted, on TestMapperMultiVolume's fused scene (the
wavelet and a rotated, coarser blob overlapping; MaximumBrickSize 36, so the wavelet's
48^3 is 8 bricks beside the blob's one texture):
1. unlit, shaded with a gradient opacity (the wavelet cut to 48 x 30 x 30: two bricks),
   nearest interpolation, one sample per slab: in bricks at least SAME dB from the same
   ports in one texture each, several uploads per port, no error; more lit bricks than the
   context has samplers for: a clear error, nothing drawn;
2. in bricks against VTK's ray caster on the same vtkMultiVolume (d = 0.05): at least
   LIMIT_VTK dB, as one texture is (TestMapperMultiVolume);
3. a port longer than GL_MAX_3D_TEXTURE_SIZE (a bar of 2100 x 12 x 12 voxels) beside a
   transparent port: the picture of the bar as a plain vtkVolume (ours, which cuts it as
   well) within SAME dB, drawn in bricks;
4. a bricked port's scalars changed: the picture a new mapper draws of them; the port in
   one texture and in bricks in turn (MaximumBrickSize): each plan's memory, not growing;
   the bricks freed by ReleaseGraphicsResources.
"""
import sys

import numpy as np
import vtk
from vtk.util import numpy_support

from preintegration import reference as R
from preintegration import vtkPreIntegratedVolumeMapper as Mapper
from TestMapperMultiVolume import Errors, MultiScene, camera, fused_items, shaded_items

SAME = 50.0       # dB: the same ports in bricks and in one texture
LIMIT_VTK = 40.0  # dB, as TestMapperMultiVolume's fused scene against VTK
BRICK = 36
failures = []


def check(ok, what):
    print("%s: %s" % ("ok" if ok else "FAILED", what))
    if not ok:
        failures.append(what)


def pair(label, make_items, **settings):
    """The scene with ports in one texture and in bricks: (bricked picture, scene)."""
    one = MultiScene(Mapper(), make_items())
    camera(one)
    for k, v in settings.items():
        getattr(one.mapper, "Set" + k)(v)
    a = one.render()
    cut = MultiScene(Mapper(), make_items())
    cut.renderer.SetActiveCamera(one.renderer.GetActiveCamera())
    cut.mapper.SetMaximumBrickSize(BRICK)
    for k, v in settings.items():
        getattr(cut.mapper, "Set" + k)(v)
    errors = Errors(cut.mapper)
    b = cut.render()
    p = R.psnr(a, b)
    uploads = cut.mapper.GetVolumeUploadCount()
    check(p >= SAME and uploads > one.mapper.GetVolumeUploadCount() and not errors.errors and
          cut.mapper.GetGLErrorCount() == 0 and float(b.max()) > 60,
          "%s: in bricks %.2f dB from one texture per port (limit %.0f), %d textures uploaded "
          "(one texture per port: %d)%s" % (label, p, SAME, uploads,
                                             one.mapper.GetVolumeUploadCount(),
                                             "; " + errors.errors[0][-150:] if errors.errors else ""))
    return b, cut


def slim_items(make_items):
    """The items with the wavelet cut to 48 x 30 x 30 voxels: in two bricks at BRICK."""
    def make():
        items = make_items()
        voi = vtk.vtkExtractVOI()
        voi.SetInputData(items[0][0])
        e = items[0][0].GetExtent()
        voi.SetVOI(e[0], e[1], e[2] + 9, e[2] + 38, e[4] + 9, e[4] + 38)
        voi.Update()
        img = vtk.vtkImageData()
        img.DeepCopy(voi.GetOutput())
        items[0] = (img,) + tuple(items[0][1:])
        return items
    return make


def nearest_items():
    items = fused_items()
    for _, prop, _ in items:
        prop.SetInterpolationTypeToNearest()
    return items


def main():
    bricked, _ = pair("unlit", fused_items)
    pair("shaded, a gradient opacity", slim_items(lambda: shaded_items(gradient=True)))
    too_many_samplers()
    pair("nearest interpolation", nearest_items)
    pair("one sample per slab", fused_items, SamplesPerSlab=1)

    gpu = vtk.vtkGPUVolumeRayCastMapper()
    gpu.SetAutoAdjustSampleDistances(False)
    gpu.SetSampleDistance(0.05)
    gpu.SetUseJittering(False)
    theirs = MultiScene(gpu, fused_items())
    camera(theirs)
    p = R.psnr(bricked, theirs.render())
    check(p >= LIMIT_VTK, "in bricks vs VTK's GPU ray caster (d = 0.05) on the same "
          "vtkMultiVolume: %.2f dB (limit %.0f)" % (p, LIMIT_VTK))

    long_port()
    changes()
    print("%d failure(s)" % len(failures))
    return 1 if failures else 0


def too_many_samplers():
    """Eight shaded bricks with gradient opacities need more samplers than llvmpipe's 32:
    a clear error, nothing drawn, no OpenGL error (where the context has fewer than 38)."""
    s = MultiScene(Mapper(), shaded_items(gradient=True))
    camera(s)
    s.mapper.SetMaximumBrickSize(BRICK)
    s.window.Render()
    errors = Errors(s.mapper)
    img = s.render()
    if not errors.errors:
        print("(the context has samplers for 9 lit entries: nothing to refuse)")
        return
    check(errors.has("texture units") and errors.has("one per brick") and img.max() == 0 and
          s.mapper.GetGLErrorCount() == 0,
          "9 lit entries (8 bricks) beyond the context's samplers: a clear error (%s), nothing "
          "drawn" % errors.errors[0].strip().splitlines()[-1][-110:])


def bar_image(n=2100, m=12):
    x = np.arange(n, dtype=np.float64)
    z, y = np.mgrid[0:m, 0:m].astype(np.float64)
    r2 = (y - (m - 1) / 2.0) ** 2 + (z - (m - 1) / 2.0) ** 2
    v = 100.0 + 80.0 * np.sin(x / 37.0)[None, None, :] * np.exp(-r2 / 18.0)[:, :, None]
    img = vtk.vtkImageData()
    img.SetDimensions(n, m, m)
    img.SetSpacing(0.05, 1.0, 1.0)
    img.GetPointData().SetScalars(numpy_support.numpy_to_vtk(v.astype(np.float32).ravel(),
                                                             deep=1))
    return img


def bar_property():
    p = vtk.vtkVolumeProperty()
    c = vtk.vtkColorTransferFunction()
    c.AddRGBPoint(20, 0.1, 0.4, 1.0)
    c.AddRGBPoint(180, 1.0, 0.8, 0.2)
    o = vtk.vtkPiecewiseFunction()
    o.AddPoint(20, 0.0)
    o.AddPoint(180, 0.4)
    p.SetColor(c)
    p.SetScalarOpacity(o)
    p.SetInterpolationTypeToLinear()
    return p


def long_port():
    bar, prop = bar_image(), bar_property()
    hidden = vtk.vtkVolumeProperty()
    hidden.DeepCopy(fused_items()[1][1])
    zero = vtk.vtkPiecewiseFunction()
    zero.AddPoint(0, 0)
    zero.AddPoint(255, 0)
    hidden.SetScalarOpacity(zero)
    items = [(bar, prop, None), (fused_items()[1][0], hidden, None)]
    s = MultiScene(Mapper(), items)
    s.renderer.ResetCamera(bar.GetBounds())
    s.renderer.GetActiveCamera().Elevation(30)
    s.renderer.ResetCameraClippingRange(bar.GetBounds())
    errors = Errors(s.mapper)
    s.window.Render()
    limit = vtk.vtkTextureObject.GetMaximumTextureSize3D(s.window)
    cut = 1024 if limit >= 2100 else 0  # (where the context takes 2100, cut it anyway)
    s.mapper.SetMaximumBrickSize(cut)
    a = s.render()
    single = vtk.vtkVolume()
    single.SetProperty(prop)
    sm = Mapper()
    sm.SetMaximumBrickSize(cut)
    sm.SetInputData(bar)
    single.SetMapper(sm)
    ren = vtk.vtkRenderer()
    ren.AddVolume(single)
    ren.SetActiveCamera(s.renderer.GetActiveCamera())
    win = vtk.vtkRenderWindow()
    win.SetSize(a.shape[1], a.shape[0])
    win.SetMultiSamples(0)
    win.OffScreenRenderingOn()
    win.AddRenderer(ren)
    win.Render()
    p = R.psnr(a, R.grab_rgb(win))
    check(p >= SAME and s.mapper.GetVolumeUploadCount() > 2 and not errors.errors and
          s.mapper.GetGLErrorCount() == 0 and float(a.max()) > 60,
          "a port of 2100 texels (the limit %d) beside a transparent one: %.2f dB from the "
          "bar as a plain vtkVolume (limit %.0f; the single volume in %d bricks), %d textures "
          "uploaded%s" % (limit, p, SAME, sm.GetNumberOfVolumeBricks(),
                          s.mapper.GetVolumeUploadCount(),
                          "; " + errors.errors[0][-150:] if errors.errors else ""))


def changes():
    items = fused_items()
    s = MultiScene(Mapper(), items)
    camera(s)
    s.mapper.SetMaximumBrickSize(BRICK)
    first = s.render()
    arr = items[0][0].GetPointData().GetScalars()
    v = numpy_support.vtk_to_numpy(arr)
    v[:] = v[::-1]  # (the wavelet turned over)
    arr.Modified()
    second = s.render()
    fresh = MultiScene(Mapper(), items)
    fresh.renderer.SetActiveCamera(s.renderer.GetActiveCamera())
    fresh.mapper.SetMaximumBrickSize(BRICK)
    check(not np.array_equal(first, second) and np.array_equal(second, fresh.render()),
          "a bricked port's scalars changed: the picture a new mapper draws of them")
    # The plan changed back and forth: the memory of each plan, not growing.
    bricked = s.mapper.GetVolumeTextureMemorySize()
    sizes = []
    for size in (0, BRICK, 0, BRICK):
        s.mapper.SetMaximumBrickSize(size)
        s.render()
        sizes.append(s.mapper.GetVolumeTextureMemorySize())
    check(sizes[1] == sizes[3] == bricked and sizes[0] == sizes[2] < bricked,
          "one texture and bricks in turn: %s bytes (bricks %d; ghosts make them larger)"
          % (sizes, bricked))
    before = s.mapper.GetVolumeTextureMemorySize()
    s.mapper.ReleaseGraphicsResources(s.window)
    after = s.mapper.GetVolumeTextureMemorySize()
    check(before > 0 and after == 0,
          "ReleaseGraphicsResources frees the bricks (%s -> %s bytes)" % (before, after))


if __name__ == "__main__":
    sys.exit(main())
