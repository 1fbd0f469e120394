#!/usr/bin/env python3
"""Channels: a 3-channel microscopy-like volume, an RGBA colour volume, a CT with a label map.

Top row: a synthetic "cells" volume generated in code, three float channels as a
fluorescence microscope records them (nuclei, cell membranes, a spotted protein), each
its own transfer function (IndependentComponentsOn, every weight 1; a sharp spike on the
membranes), rendered by vtkPreIntegratedVolumeMapper at its defaults (two samples per
voxel, the channels mixed per slab by VTK 9.1's rule), by VTK's vtkGPUVolumeRayCastMapper
at the same sampling, and by VTK's ray caster at 1/20 voxel (the converged picture, the
reference of the PSNR in the labels).
Bottom row: the same cells as a float RGBA colour volume (IndependentComponentsOff: the
data's colour, opacity a ramp of the alpha channel), the same three renderings: a smooth
function, where VTK's sampling converges too; thin iso-shells of the alpha seen edge-on
are where both need finer slabs (the scalar is not linear along a grazing ray).
Third row: a CT-like phantom (16-bit) with a label map (SetMaskTypeToLabelMap): an organ,
the bone of one side and a lesion each with their own colour and opacity
(vtkVolumeProperty::SetLabelColor, SetLabelScalarOpacity), the unlabelled voxels with a
soft-tissue function; VTK's side gets the label opacities corrected for its step (VTK
9.1 applies them uncorrected per sample; ours per ScalarOpacityUnitDistance).

    PYTHONPATH=build/python /usr/bin/python3 Examples/Python/channels.py --output channels.png

Needs an X display (Debian's VTK): under ``xvfb-run`` when headless. Owns the picture
docs/images/channels.png; uses the mapper through its public setters only.
"""
import argparse
import sys

import numpy as np
import vtk
from vtk.util import numpy_support

from preintegration import reference as R
from preintegration import vtkPreIntegratedVolumeMapper

import demo  # the label strips and the layout of the demo picture

FINE = 0.05


def cells_volume(n=96, seed=7):
    """(n^3, 3) float channels: nuclei (blobs), membranes (spherical shells), spots."""
    rng = np.random.default_rng(seed)
    z, y, x = np.mgrid[0:n, 0:n, 0:n].astype(np.float32)
    nuclei = np.zeros_like(x)
    membranes = np.zeros_like(x)
    spots = np.zeros_like(x)
    for _ in range(7):
        c = rng.uniform(0.25 * n, 0.75 * n, 3)
        r = rng.uniform(0.09 * n, 0.15 * n)
        d = np.sqrt((x - c[0]) ** 2 + (y - c[1]) ** 2 + (z - c[2]) ** 2)
        nuclei = np.maximum(nuclei, np.exp(-(d / (0.45 * r)) ** 2))
        membranes = np.maximum(membranes, np.exp(-((d - r) / (0.12 * r)) ** 2))
        for _ in range(6):
            p = c + rng.normal(0.0, 0.6 * r, 3)
            e = (x - p[0]) ** 2 + (y - p[1]) ** 2 + (z - p[2]) ** 2
            spots = np.maximum(spots, np.exp(-e / (0.02 * r * r)))
    return np.stack([nuclei.ravel(), membranes.ravel(), spots.ravel()], axis=1), n


def image_of(values, n, dtype):
    img = vtk.vtkImageData()
    img.SetDimensions(n, n, n)
    arr = numpy_support.numpy_to_vtk(np.ascontiguousarray(values.astype(dtype)), deep=1)
    arr.SetName("channels")
    img.GetPointData().SetScalars(arr)
    return img


def channel_property():
    prop = vtk.vtkVolumeProperty()
    prop.IndependentComponentsOn()
    prop.SetInterpolationTypeToLinear()
    functions = [((0.3, 0.0), (0.6, 0.05), (1.0, 0.15), (0.25, 0.45, 1.0)),   # nuclei
                 ((0.55, 0.0), (0.62, 0.6), (0.69, 0.0), (0.2, 1.0, 0.35)),   # membranes
                 ((0.2, 0.0), (0.5, 0.4), (1.0, 0.9), (1.0, 0.3, 0.2))]       # spots
    for k, (a, b, c, rgb) in enumerate(functions):
        otf, ctf = vtk.vtkPiecewiseFunction(), vtk.vtkColorTransferFunction()
        for x, alpha in (a, b, c):
            otf.AddPoint(x, alpha)
        ctf.AddRGBPoint(0.0, *rgb)
        ctf.AddRGBPoint(1.0, *rgb)
        prop.SetScalarOpacity(k, otf)
        prop.SetColor(k, ctf)
        prop.SetScalarOpacityUnitDistance(k, 2.0)
    return prop


def rgba_volume(channels):
    """The cells as float RGBA in [0, 1]: colour from the channels, alpha their maximum
    (float: llvmpipe filters 8-bit textures to whole units, which VTK's reference would
    show on a sharp function)."""
    rgb = np.stack([channels[:, 2], channels[:, 1], channels[:, 0]], axis=1)
    alpha = channels.max(axis=1, keepdims=True)
    return np.clip(np.concatenate([rgb, alpha], axis=1), 0.0, 1.0)


def rgba_property():
    prop = vtk.vtkVolumeProperty()
    prop.IndependentComponentsOff()
    prop.SetInterpolationTypeToLinear()
    otf = vtk.vtkPiecewiseFunction()
    for x, a in ((0.0, 0.0), (0.25, 0.0), (0.6, 0.25), (1.0, 0.6)):  # a ramp
        otf.AddPoint(x, a)
    prop.SetScalarOpacity(otf)
    prop.SetScalarOpacityUnitDistance(3, 2.0)
    return prop


def labelmap_scene(n=96):
    """(CT-like image 0..4095, its label map, a function making the property: labels 1
    organ, 2 the bone of the x < centre side, 3 a lesion sphere; step: VTK's sample
    distance, whose label opacities are then corrected for it)."""
    image = R.phantom_volume((n, n, n), dtype="uint16")
    s = numpy_support.vtk_to_numpy(image.GetPointData().GetScalars()).reshape(n, n, n)
    z, y, x = np.mgrid[0:n, 0:n, 0:n].astype(np.float32) / (n - 1)
    levels = R.PHANTOM_LEVELS
    organ = np.abs(s / 4095.0 - levels["organ"]) < 0.06
    bone = (s / 4095.0 > 0.7) & (x < 0.5)
    lesion = (x - 0.62) ** 2 + (y - 0.45) ** 2 + (z - 0.5) ** 2 < 0.1 ** 2
    labels = np.where(lesion, 3, np.where(bone, 2, np.where(organ, 1, 0))).astype(np.uint8)
    mask = vtk.vtkImageData()
    mask.CopyStructure(image)
    mask.GetPointData().SetScalars(numpy_support.numpy_to_vtk(labels.ravel(), deep=1))

    def make_property(step=None):
        prop = vtk.vtkVolumeProperty()
        prop.SetInterpolationTypeToLinear()
        functions = [  # (opacity points, colour): soft tissue, organ, bone, lesion
            (((0, 0.0), (1200, 0.0), (1700, 0.012), (4095, 0.02)), (0.75, 0.7, 0.65)),
            (((0, 0.0), (2000, 0.0), (2300, 0.08), (4095, 0.1)), (0.85, 0.25, 0.2)),
            (((0, 0.0), (2800, 0.0), (3400, 0.6), (4095, 0.8)), (1.0, 0.97, 0.85)),
            (((0, 0.0), (1000, 0.3), (4095, 0.3)), (1.0, 0.85, 0.1))]
        for k, (points, rgb) in enumerate(functions):
            otf, ctf = vtk.vtkPiecewiseFunction(), vtk.vtkColorTransferFunction()
            for v, a in points:
                otf.AddPoint(v, a)
            if step is not None and k > 0:  # corrected finely: the correction is not linear
                raw, otf = otf, vtk.vtkPiecewiseFunction()
                for v in sorted(set(np.linspace(0, 4095, 2049)) | {p[0] for p in points}):
                    otf.AddPoint(v, 1.0 - (1.0 - raw.GetValue(v)) ** step)
            ctf.AddRGBPoint(0, *[0.6 * c for c in rgb])
            ctf.AddRGBPoint(4095, *rgb)
            if k == 0:
                prop.SetScalarOpacity(otf)
                prop.SetColor(ctf)
            else:
                prop.SetLabelScalarOpacity(k, otf)
                prop.SetLabelColor(k, ctf)
        return prop
    return image, mask, make_property


def labelmap_renderings(size, n):
    """(ours, VTK at d = 0.5, VTK at d = 0.05) of the CT with its label map."""
    image, mask, make_property = labelmap_scene(n)
    frames = []
    for factory, step in ((vtkPreIntegratedVolumeMapper, None),
                          (R.gpu_raycast_factory(0.5), 0.5),
                          (R.gpu_raycast_factory(FINE), FINE)):
        scene = R.make_scene(image, make_property(step), (size, size), azimuth=30,
                             elevation=20, zoom=1.4)

        def make(factory=factory):
            m = factory()
            m.SetMaskTypeToLabelMap()
            m.SetMaskInput(mask)
            return m
        frames.append(R.render_with(make, scene)[0])
        scene.window.Finalize()
    return frames


def renderings(image, prop, size):
    """(ours at the defaults, VTK at d = 0.5, VTK at d = 0.05) frames of one scene."""
    scene = R.make_scene(image, prop, (size, size), azimuth=30, elevation=20, zoom=1.6)
    ours, _ = R.render_with(vtkPreIntegratedVolumeMapper, scene)
    same, _ = R.render_with(R.gpu_raycast_factory(0.5), scene)
    fine, _ = R.render_with(R.gpu_raycast_factory(FINE), scene)
    scene.window.Finalize()
    return ours, same, fine


def run(output="channels.png", size=256, n=96, log=print):
    channels, n = cells_volume(n)
    rows = [("3 channels", image_of(channels, n, np.float32), channel_property()),
            ("RGBA", image_of(rgba_volume(channels), n, np.float32), rgba_property())]
    pictures, psnrs = [], {}
    rows.append(("CT, label map", None, None))
    for name, image, prop in rows:
        ours, same, fine = (renderings(image, prop, size) if image is not None
                            else labelmap_renderings(size, n))
        p_ours, p_same = R.psnr(ours, fine), R.psnr(same, fine)
        psnrs[name] = (p_ours, p_same)
        log("%s: ours %.2f dB, VTK at the same sampling %.2f dB (against VTK at d = %g)"
            % (name, p_ours, p_same, FINE))
        labels = [[name + ": ours, defaults", "%.1f dB" % p_ours],
                  [name + ": VTK, d = 0.5", "%.1f dB" % p_same],
                  [name + ": VTK, d = %g" % FINE, "reference"]]
        pictures.append(demo.compose([ours, same, fine], labels, 13)[0])
    gap = np.full((demo.GAP, pictures[0].shape[1], 3), 96, np.uint8)
    R.save_png(np.concatenate([pictures[0], gap, pictures[1], gap, pictures[2]], axis=0),
               output)
    log("wrote %s" % output)
    return psnrs


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--output", default="channels.png")
    parser.add_argument("--size", type=int, default=256, help="panel size in pixels")
    parser.add_argument("--n", type=int, default=96, help="volume size (n^3)")
    args = parser.parse_args(argv)
    run(args.output, args.size, args.n)
    return 0


if __name__ == "__main__":
    sys.exit(main())
