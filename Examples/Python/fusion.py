#!/usr/bin/env python3
"""Fusion: a CT with a PET-like overlay, and six channels on one grid (vtkMultiVolume).

Top row: a CT-like phantom generated in code (skin, organs and bone) and a PET-like
overlay (smooth "uptake" blobs on a 2.5x coarser grid, rotated), as one vtkMultiVolume:
each volume on its own input port of one mapper, with its own vtkVolume (matrix and
property); where they overlap the two media share the space (their extinctions and
emissions add). Left: that scene; middle: the same two volumes as two plain vtkVolumes
in one renderer, each with its own mapper, drawn one after the other (the overlay is
composited over the CT instead of inside it); right: the float64 reference of the
mixed media (Testing/Python/multivolume_reference.py, when the source tree is there).
Bottom row: six channels of one grid (a microscope's five to eight) as six ports of one
vtkMultiVolume, beyond the four components VTK allows in one volume.

    PYTHONPATH=build/python /usr/bin/python3 Examples/Python/fusion.py --output fusion.png
    ... fusion.py --mapper vtk     # VTK's vtkGPUVolumeRayCastMapper on the same scenes

--mapper ours (vtkPreIntegratedVolumeMapper) needs a build where it takes a
vtkMultiVolume (it derives from vtkGPUVolumeRayCastMapper); --mapper auto (default)
takes ours when it does, else VTK's ray caster. Needs an X display (Debian's VTK): under
``xvfb-run`` when headless. Owns the picture docs/images/fusion.png; uses the mappers
through their public setters only.
"""
import argparse
import os
import sys

import numpy as np
import vtk
from vtk.util import numpy_support

from preintegration import reference as R

import demo  # the label strips of the demo picture

HERE = os.path.dirname(os.path.abspath(__file__))
TESTING = os.path.join(HERE, "..", "..", "Testing", "Python")
HOT = ((0.0, (0.25, 0.0, 0.0)), (0.4, (0.95, 0.2, 0.0)), (0.75, (1.0, 0.8, 0.0)),
       (1.0, (1.0, 1.0, 0.85)))
CHANNEL_COLOURS = ((1.0, 0.3, 0.2), (0.2, 1.0, 0.3), (0.3, 0.45, 1.0), (1.0, 0.95, 0.3),
                   (1.0, 0.3, 1.0), (0.3, 1.0, 1.0))


def mapper_class(name):
    """vtkPreIntegratedVolumeMapper or vtkGPUVolumeRayCastMapper, and its label."""
    try:
        from preintegration import vtkPreIntegratedVolumeMapper as ours
    except ImportError:
        ours = None
    multi = ours is not None and issubclass(ours, vtk.vtkGPUVolumeRayCastMapper)
    if name == "ours" and not multi:
        raise SystemExit("vtkPreIntegratedVolumeMapper does not take a vtkMultiVolume in this "
                         "build (it is not a vtkGPUVolumeRayCastMapper): use --mapper vtk")
    if name == "ours" or (name == "auto" and multi):
        return ours, "ours"
    return vtk.vtkGPUVolumeRayCastMapper, "VTK ray caster"


def make_mapper(cls, sample_distance):
    m = cls()
    m.SetAutoAdjustSampleDistances(False)
    m.SetSampleDistance(sample_distance)
    if hasattr(m, "SetUseJittering"):
        m.SetUseJittering(False)
    if hasattr(m, "SetLockSampleDistanceToInputSpacing"):
        m.SetLockSampleDistanceToInputSpacing(False)
    return m


def _image(values, spacing=(1.0, 1.0, 1.0), origin=(0.0, 0.0, 0.0)):
    nz, ny, nx = values.shape
    img = vtk.vtkImageData()
    img.SetDimensions(nx, ny, nz)
    img.SetSpacing(*spacing)
    img.SetOrigin(*origin)
    arr = numpy_support.numpy_to_vtk(np.ascontiguousarray(values, dtype=np.float32).ravel(), deep=1)
    arr.SetName("scalars")
    img.GetPointData().SetScalars(arr)
    return img


def _property(opacity, colours, unit=1.0):
    prop = vtk.vtkVolumeProperty()
    otf, ctf = vtk.vtkPiecewiseFunction(), vtk.vtkColorTransferFunction()
    for s, a in opacity:
        otf.AddPoint(s, a)
    for s, rgb in colours:
        ctf.AddRGBPoint(s, *rgb)
    prop.SetScalarOpacity(otf)
    prop.SetColor(ctf)
    prop.SetScalarOpacityUnitDistance(unit)
    prop.SetInterpolationTypeToLinear()
    return prop


def blobs(dims, centres, seed=None):
    nx, ny, nz = dims
    z, y, x = np.meshgrid(np.linspace(-1, 1, nz), np.linspace(-1, 1, ny), np.linspace(-1, 1, nx),
                          indexing="ij")
    v = np.zeros((nz, ny, nx))
    for (cx, cy, cz), r, w in centres:
        v += w * np.exp(-((x - cx) ** 2 + (y - cy) ** 2 + (z - cz) ** 2) / (2 * r * r))
    return 100.0 * v / v.max()


def fusion_volumes(n=96):
    """[(image, vtkVolume)]: the CT (port 0) and the PET-like overlay (port 1)."""
    ct = R.phantom_volume((n, n, n), dtype="float32")
    ct_prop = _property([(40, 0.0), (60, 0.02), (120, 0.02), (170, 0.0), (195, 0.0), (215, 0.6),
                         (255, 0.8)],
                        [(0, (0.5, 0.35, 0.3)), (60, (0.85, 0.6, 0.5)), (140, (0.8, 0.4, 0.35)),
                         (215, (1.0, 0.97, 0.9)), (255, (1.0, 1.0, 1.0))])
    f = 2.5
    dims = (int(n / f),) * 3
    pet = blobs(dims, [((0.3, -0.15, 0.05), 0.16, 1.0), ((-0.35, 0.05, -0.1), 0.14, 0.8),
                       ((0.05, 0.4, 0.3), 0.1, 0.6), ((0.0, 0.0, 0.0), 0.45, 0.15)])
    c = np.full(3, (n - 1) / 2.0)
    pet_img = _image(pet, (f, f, f), c - (np.array(dims, float) - 1) * f / 2)
    pet_prop = _property([(18, 0.0), (100, 0.4)], [(s * 100, rgb) for s, rgb in HOT], unit=2.0)
    v0, v1 = vtk.vtkVolume(), vtk.vtkVolume()
    v0.SetProperty(ct_prop)
    v1.SetProperty(pet_prop)
    v1.SetOrigin(*c)
    v1.RotateZ(15.0)
    v1.RotateX(-10.0)
    return [(ct, v0), (pet_img, v1)]


def channel_volumes(n=64):
    """Six channels on one grid: cells' nuclei, membranes and four kinds of spots."""
    rng = np.random.default_rng(11)
    z, y, x = np.mgrid[0:n, 0:n, 0:n].astype(np.float32)
    chans = np.zeros((6, n, n, n), np.float32)
    for _ in range(5):
        c = rng.uniform(0.3 * n, 0.7 * n, 3)
        r = rng.uniform(0.1 * n, 0.16 * n)
        d = np.sqrt((x - c[0]) ** 2 + (y - c[1]) ** 2 + (z - c[2]) ** 2)
        chans[0] = np.maximum(chans[0], np.exp(-(d / (0.45 * r)) ** 2))
        chans[1] = np.maximum(chans[1], np.exp(-((d - r) / (0.12 * r)) ** 2))
        for k in range(2, 6):
            for _ in range(3):
                p = c + rng.normal(0.0, 0.6 * r, 3)
                e = (x - p[0]) ** 2 + (y - p[1]) ** 2 + (z - p[2]) ** 2
                chans[k] = np.maximum(chans[k], np.exp(-e / (0.03 * r * r)))
    out = []
    for k in range(6):
        lo = 0.3 if k else 0.35
        prop = _property([(lo, 0.0), (1.0, 0.12 if k == 1 else 0.25)],
                         [(0.0, CHANNEL_COLOURS[k]), (1.0, CHANNEL_COLOURS[k])], unit=2.0)
        vol = vtk.vtkVolume()
        vol.SetProperty(prop)
        out.append((_image(chans[k]), vol))
    return out


def _window(size):
    win = vtk.vtkRenderWindow()
    win.SetSize(size, size)
    win.SetMultiSamples(0)
    win.OffScreenRenderingOn()
    ren = vtk.vtkRenderer()
    win.AddRenderer(ren)
    return win, ren


def _camera(ren, inputs, azimuth, elevation, zoom):
    b = np.array([R._world_bounds(img, vol)[0] for img, vol in inputs])
    bounds = [b[:, 0].min(), b[:, 1].max(), b[:, 2].min(), b[:, 3].max(), b[:, 4].min(),
              b[:, 5].max()]
    ren.ResetCamera(bounds)
    cam = ren.GetActiveCamera()
    cam.Azimuth(azimuth)
    cam.Elevation(elevation)
    cam.OrthogonalizeViewUp()
    cam.Zoom(zoom)
    ren.ResetCameraClippingRange(bounds)


def render_multi(cls, inputs, size, d, view):
    """One vtkMultiVolume: each input on its own port. Returns (frame, renderer, window)."""
    win, ren = _window(size)
    mapper = make_mapper(cls, d)
    mv = vtk.vtkMultiVolume()
    for port, (img, vol) in enumerate(inputs):
        mapper.SetInputDataObject(port, img)
        mv.SetVolume(vol, port)
    mv.SetMapper(mapper)
    _camera(ren, inputs, *view)
    ren.AddVolume(mv)
    win.Render()
    return R.grab_rgb(win), ren, win


def render_separate(cls, inputs, size, d, view):
    """The same volumes as plain vtkVolumes, each its own mapper, in one renderer."""
    win, ren = _window(size)
    _camera(ren, inputs, *view)
    for img, vol in inputs:
        m = make_mapper(cls, d)
        m.SetInputData(img)
        plain = vtk.vtkVolume()
        plain.SetUserMatrix(vol.GetMatrix())
        plain.SetProperty(vol.GetProperty())
        plain.SetMapper(m)
        ren.AddVolume(plain)
    win.Render()
    return R.grab_rgb(win)


def reference(ren, inputs, size):
    """The float64 mixed-media reference, or None outside the source tree."""
    sys.path.insert(0, TESTING)
    try:
        import multivolume_reference as MR
    except ImportError:
        return None
    return R.to_uint8(MR.render_multivolume_reference(ren, inputs, size=(size, size)))


def row(name, inputs, cls, label, plain_cls, size, view, log):
    multi, ren, win = render_multi(cls, inputs, size, 0.5, view)
    separate = render_separate(plain_cls, inputs, size, 0.5, view)
    ref = reference(ren, inputs, size)
    panels = [multi, separate]
    plain = "ours" if plain_cls.__name__ == "vtkPreIntegratedVolumeMapper" else "VTK ray caster"
    labels = [["%s: vtkMultiVolume" % name, "%s, d = 0.5" % label],
              ["%d plain vtkVolumes (in order)" % len(inputs), "%s, d = 0.5" % plain]]
    psnrs = {}
    if ref is not None:
        psnrs = {"multi": R.psnr(multi, ref), "separate": R.psnr(separate, ref)}
        labels[0][1] += ": %.1f dB" % psnrs["multi"]
        labels[1][1] += ": %.1f dB" % psnrs["separate"]
        panels.append(ref)
        labels.append(["float64 reference", "the media mixed"])
        log("%s: vtkMultiVolume (%s) %.2f dB, plain vtkVolumes %.2f dB against the reference"
            % (name, label, psnrs["multi"], psnrs["separate"]))
    win.Finalize()
    return demo.compose(panels, labels, 13)[0], psnrs


def run(output="fusion.png", size=256, n=96, mapper="auto", log=print):
    cls, label = mapper_class(mapper)
    try:
        from preintegration import vtkPreIntegratedVolumeMapper as plain_cls
    except ImportError:
        plain_cls = vtk.vtkGPUVolumeRayCastMapper
    top, p_top = row("CT + PET", fusion_volumes(n), cls, label, plain_cls, size, (30, 15, 1.5), log)
    bottom, p_bottom = row("6 channels", channel_volumes(max(32, 2 * n // 3)), cls, label,
                           plain_cls, size, (35, 20, 1.5), log)
    gap = np.full((demo.GAP, top.shape[1], 3), 96, np.uint8)
    R.save_png(np.concatenate([top, gap, bottom], axis=0), output)
    log("wrote %s" % output)
    return {"CT + PET": p_top, "6 channels": p_bottom}


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--output", default="fusion.png")
    parser.add_argument("--mapper", choices=("auto", "ours", "vtk"), default="auto")
    parser.add_argument("--size", type=int, default=256, help="panel size in pixels")
    parser.add_argument("--n", type=int, default=96, help="CT size (n^3)")
    args = parser.parse_args(argv)
    run(args.output, args.size, args.n, args.mapper)
    return 0


if __name__ == "__main__":
    sys.exit(main())
