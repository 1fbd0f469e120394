#!/usr/bin/env python3
"""Demo: post-classification | pre-integrated | reference, unshaded and shaded.

Renders a CT-like phantom generated in code (no download) with a sharp transfer
function (narrow opacity spikes on skin, organs and bone) by vtkPreIntegratedVolumeMapper
at one slice per voxel, once per classification mode, computes the float64 CPU
reference of the same view, and writes one PNG with the three side by side, labelled.
A second row does the same with the volume lit (ShadeOn, the reference's typical
coefficients R.SHADE_COEFFICIENTS, the renderer's automatic headlight) against the
shaded reference. Prints ms/frame (median of several frames after warm-up) and the PSNR
of each mode against its row's reference.

Owns the demo picture (docs/images/demo.png) and the --table picture: the scene,
the timing, the labels and the layout; the mapper and the reference are used as given.

    make demo                                  # build/demo.png
    PYTHONPATH=build/python /usr/bin/python3 Examples/Python/demo.py --output demo.png
    ... demo.py --table --output table.png     # the pre-integration table picture

Importable: ``demo.run(output, size=..., n=...)`` returns the numbers and frames.
Needs an X display (Debian's VTK): under ``xvfb-run`` when headless.

It uses the mapper through its public setters and the reference through the public
names of ``preintegration.reference`` only; neither knows of this demo.
"""
import argparse
import os
import statistics
import sys
import time

import numpy as np
import vtk
from vtk.util import numpy_support

from preintegration import reference as R
from preintegration import vtkPreIntegratedVolumeMapper, vtkPreIntegrationTable

MODES = (("post-classification", vtkPreIntegratedVolumeMapper.PostClassification),
         ("pre-integrated", vtkPreIntegratedVolumeMapper.PreIntegrated))
SHADED = " shaded"       # appended to the names of the second (lit) row's panels
PANELS = ("post-classification", "pre-integrated", "reference",
          "post-classification" + SHADED, "pre-integrated" + SHADED, "reference" + SHADED)
GAP = 2                 # pixels between panels
STRIP_COLOUR = (32, 32, 32)


def phantom_scene(n=128, size=256):
    """The phantom (n^3, 8-bit), its sharp transfer function and the camera."""
    image = R.phantom_volume((n, n, n))
    prop = R.phantom_sharp_property(image)
    return R.make_scene(image, prop, (size, size), azimuth=30, elevation=20, zoom=1.6,
                        name="phantom")


def time_mode(scene, mode, frames=7, warmup=2):
    """Render with our mapper in the given mode; (frame uint8, median ms, mapper)."""
    mapper = vtkPreIntegratedVolumeMapper()
    mapper.SetClassificationMode(mode)
    # Both modes at the same slices, one per voxel, one sample per slab: the comparison of
    # the paper (the defaults sample twice per voxel, k per slab: docs/mapper.md "Sampling").
    mapper.SetSampleDistance(min(scene.image.GetSpacing()))
    mapper.SetSamplesPerSlab(1)
    mapper.SetInputData(scene.image)
    scene.volume.SetMapper(mapper)
    camera = scene.renderer.GetActiveCamera()
    times = []
    for i in range(warmup + frames):
        camera.Modified()
        t = time.perf_counter()
        scene.window.Render()
        scene.window.WaitForCompletion()
        if i >= warmup:
            times.append(1e3 * (time.perf_counter() - t))
    return R.grab_rgb(scene.window), statistics.median(times), mapper


def text_image(text, font_size, colour=(1.0, 1.0, 1.0)):
    """The text rendered by VTK (FreeType) as (h, w) coverage in [0, 1], top row first."""
    prop = vtk.vtkTextProperty()
    prop.SetFontFamilyToArial()
    prop.SetFontSize(font_size)
    prop.SetColor(*colour)
    out = vtk.vtkImageData()
    dims = [0, 0]
    if not vtk.vtkTextRenderer().RenderString(prop, text, out, dims, 72):
        raise RuntimeError("could not render the label %r" % text)
    w, h, _ = out.GetDimensions()
    rgba = numpy_support.vtk_to_numpy(out.GetPointData().GetScalars()).reshape(h, w, 4)
    return rgba[:dims[1], :dims[0], 3][::-1].astype(float) / 255.0


def label_strip(lines, width, font_size):
    """A dark strip with the given lines of white text, (h, width, 3) uint8."""
    line_h = int(round(1.45 * font_size))
    strip = np.empty((line_h * len(lines) + font_size // 2, width, 3))
    strip[:] = STRIP_COLOUR
    for i, line in enumerate(lines):
        cov = text_image(line, font_size)
        y, x = font_size // 4 + i * line_h, max(2, font_size // 2)
        cov = cov[:strip.shape[0] - y, :width - x]
        region = strip[y:y + cov.shape[0], x:x + cov.shape[1]]
        region[:] = region * (1.0 - cov[..., None]) + 255.0 * cov[..., None]
    return np.clip(np.rint(strip), 0, 255).astype(np.uint8)


def compose(panels, labels, font_size):
    """Panels (each (H, W, 3) uint8) side by side, GAP apart, each with its label strip
    on top. Returns the picture and the panels' (x, y) positions in it."""
    h, w = panels[0].shape[:2]
    strips = [label_strip(lines, w, font_size) for lines in labels]
    sh = max(s.shape[0] for s in strips)
    out = np.zeros((sh + h, len(panels) * w + (len(panels) - 1) * GAP, 3), np.uint8)
    out[:] = 96  # the gaps
    positions = []
    for i, (panel, strip) in enumerate(zip(panels, strips)):
        x = i * (w + GAP)
        out[:sh, x:x + w] = STRIP_COLOUR
        out[:strip.shape[0], x:x + w] = strip
        out[sh:, x:x + w] = panel
        positions.append((x, sh))
    return out, positions


def render_row(scene, frames, warmup, result, suffix="", log=print):
    """One row: both modes timed with our mapper, then the float64 reference, under the
    scene's current volume property. Fills result (keys: mode name + suffix) and returns
    the row's three label texts (lists of lines)."""
    for name, mode in MODES:
        key = name + suffix
        img, ms, mapper = time_mode(scene, mode, frames, warmup)
        result["images"][key] = img
        result["ms"][key] = ms
        result["slices"][key] = mapper.GetLastNumberOfSlices()
        log("%-28s %7.1f ms/frame (median of %d after %d warm-up), %d slices at d = %g" % (
            key + ":", ms, frames, warmup, mapper.GetLastNumberOfSlices(),
            mapper.GetEffectiveSampleDistance()))
    log("computing the float64 reference%s (CPU, steps of 1/16 voxel) ..." % suffix)
    t = time.perf_counter()
    ref = R.render_reference(scene.renderer, scene.volume, scene.image, size=scene.size,
                             progress=True)
    result["reference_s" + suffix.replace(" ", "_")] = time.perf_counter() - t
    result["images"]["reference" + suffix] = R.to_uint8(ref)
    for name, _ in MODES:
        key = name + suffix
        result["psnr"][key] = R.psnr(result["images"][key], ref)
        log("%-28s PSNR %.2f dB against the reference%s" % (key + ":", result["psnr"][key],
                                                              suffix))
    labels = [[name + suffix, "1 slice/voxel: %.1f dB, %.0f ms" % (
        result["psnr"][name + suffix], result["ms"][name + suffix])] for name, _ in MODES]
    labels.append(["reference" + suffix, "float64 CPU: %.0f s" % (
        result["reference_s" + suffix.replace(" ", "_")])])
    return labels


def run(output="demo.png", size=256, n=128, frames=7, warmup=2, log=print):
    """Render the demo and write the PNG: row 1 unshaded, row 2 the same view lit
    (ShadeOn, R.SHADE_COEFFICIENTS, the renderer's automatic headlight). Returns a dict
    with the numbers and frames: output, size (panel w, h), positions (each panel's
    top-left in the PNG, in PANELS order), labels (same order), psnr / ms / slices (per
    mode, shaded ones with SHADED appended), reference_s, reference_s_shaded, images (per
    panel, uint8)."""
    scene = phantom_scene(n, size)
    log("phantom %dx%dx%d (8-bit), sharp transfer function, %dx%d per panel" % (
        n, n, n, size, size))
    result = {"output": os.path.abspath(output), "size": (size, size), "psnr": {}, "ms": {},
              "slices": {}, "images": {}}
    font = max(9, int(round(size / 19.0)))
    labels = render_row(scene, frames, warmup, result, log=log)
    lit = vtk.vtkVolumeProperty()
    lit.DeepCopy(scene.volume.GetProperty())
    R.shade_property(lit)
    scene.volume.SetProperty(lit)
    log("shaded: ka %g kd %g ks %g p %g, the renderer's automatic headlight" %
        R.SHADE_COEFFICIENTS)
    labels += render_row(scene, frames, warmup, result, SHADED, log=log)
    rows = []
    for r in range(2):
        keys = PANELS[3 * r:3 * r + 3]
        rows.append(compose([result["images"][k] for k in keys], labels[3 * r:3 * r + 3],
                            font))
    top, (row2, pos2) = rows[0][0], rows[1]
    picture = np.empty((top.shape[0] + GAP + row2.shape[0], top.shape[1], 3), np.uint8)
    picture[:] = 96
    picture[:top.shape[0]] = top
    picture[top.shape[0] + GAP:] = row2
    positions = rows[0][1] + [(x, y + top.shape[0] + GAP) for x, y in pos2]
    R.save_png(picture, output)
    result.update(positions=positions, labels=labels)
    log("wrote %s (%dx%d)" % (result["output"], picture.shape[1], picture.shape[0]))
    scene.window.Finalize()
    return result


def table_picture(output, sample_distance=4.0, log=print):
    """The pre-integration table of a two-spike transfer function as a PNG: pixel (x, y)
    is the premultiplied colour of a slab with front scalar x, back scalar y, over black.
    """
    otf = vtk.vtkPiecewiseFunction()
    for s, a in [(0, 0), (70, 0), (80, 0.6), (90, 0), (170, 0), (180, 0.9), (190, 0), (255, 0)]:
        otf.AddPoint(s, a)
    ctf = vtk.vtkColorTransferFunction()
    ctf.AddRGBPoint(0, 0.2, 0.2, 0.2)
    ctf.AddRGBPoint(80, 1.0, 0.5, 0.2)
    ctf.AddRGBPoint(180, 0.9, 0.9, 1.0)
    ctf.AddRGBPoint(255, 1.0, 1.0, 1.0)
    prop = vtk.vtkVolumeProperty()
    prop.SetScalarOpacity(otf)
    prop.SetColor(ctf)
    table = vtkPreIntegrationTable()
    table.SetVolumeProperty(prop)
    table.SetSampleDistance(sample_distance)
    t0 = time.perf_counter()
    table.Update()
    ms = 1e3 * (time.perf_counter() - t0)
    rgb = vtk.vtkImageExtractComponents()
    rgb.SetInputConnection(table.GetOutputPort())
    rgb.SetComponents(0, 1, 2)
    to8 = vtk.vtkImageShiftScale()
    to8.SetInputConnection(rgb.GetOutputPort())
    to8.SetScale(255.0)
    to8.SetOutputScalarTypeToUnsignedChar()
    to8.ClampOverflowOn()
    writer = vtk.vtkPNGWriter()
    writer.SetInputConnection(to8.GetOutputPort())
    writer.SetFileName(output)
    writer.Write()
    dims = table.GetOutput().GetDimensions()
    log("table %dx%d (%s, d=%g) built in %.1f ms" % (
        dims[0], dims[1], table.GetMethodAsString(), sample_distance, ms))
    log("wrote %s" % os.path.abspath(output))


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--output", default="demo.png")
    parser.add_argument("--size", type=int, default=256, help="panel size in pixels")
    parser.add_argument("--n", type=int, default=128, help="the phantom is n^3 voxels")
    parser.add_argument("--frames", type=int, default=7, help="timed frames per mode")
    parser.add_argument("--warmup", type=int, default=2, help="untimed frames first")
    parser.add_argument("--table", action="store_true",
                        help="write the pre-integration table picture instead")
    parser.add_argument("--sample-distance", type=float, default=4.0,
                        help="slab length of the --table picture")
    args = parser.parse_args(argv)
    if args.table:
        table_picture(args.output, args.sample_distance)
        return 0
    if args.size < 16 or args.n < 8 or args.frames < 1 or args.warmup < 0:
        parser.error("need --size >= 16, --n >= 8, --frames >= 1, --warmup >= 0")
    run(args.output, args.size, args.n, args.frames, args.warmup)
    return 0


if __name__ == "__main__":
    sys.exit(main())
