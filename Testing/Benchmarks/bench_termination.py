"""Early ray termination (issue 12, part 1): ours with it on and off, interleaved.

On the 256x256x225 CT scene of scenes.py (prone, 16-bit, taken as HU + 1024; without the
data the CT-like 12-bit phantom, read the same way), in one 512 x 512 window:

  opaque: the CLI's ct-bone preset (preint_render.transfer, bone from ~250 HU, opacity
          up to 0.9 per voxel), shaded (timing.shade) and unshaded; its ct-skin preset
          (the air/tissue boundary), shaded: most rays end at the skin;
  transparent: the scene's own smooth (a ramp, peak 0.08) and sharp TFs (spikes).

Each TF is one interleaved run (timing.py) of ours pre-integrated with the default
settings (two samples per voxel, samples per slab and the termination interval
automatic) with EarlyRayTermination on, on with a mask every 8 slices (the interval's
default before the automatic one), and off, so the ratio on / off is
taken on the same frames of the same loaded machine. Also the number of termination
masks drawn per frame, and the fraction of the window's pixels that become opaque (8-bit
alpha 255 in one frame read back with alpha; only their slices behind that point can be
saved) and that have any opacity. The machine is shared: the ratios, not the absolute
times, are the measurement (wall clock and process CPU time, all llvmpipe threads).
"""
import pathlib
import sys

import vtk

import scenes
import timing

TITLE = "Early ray termination"
#: issue 12's targets: on / off on the opaque shaded preset, and on a transparent one
MAX_OPAQUE_RATIO = 0.5
MAX_TRANSPARENT_RATIO = 1.05
SCENE = "256x256x225"


def bone_property(unit_distance=1.0, name="ct-bone"):
    """The CLI's ct-bone (or another) preset on data = HU + 1024 (one place:
    preint_render.transfer)."""
    sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "Examples" / "Python"))
    from preint_render import transfer
    preset = transfer.PRESETS[name]
    prop = vtk.vtkVolumeProperty()
    otf, ctf = vtk.vtkPiecewiseFunction(), vtk.vtkColorTransferFunction()
    for hu, a in preset["opacity"]:
        otf.AddPoint(hu + 1024.0, a)
    for hu, r, g, b in preset["color"]:
        ctf.AddRGBPoint(hu + 1024.0, r, g, b)
    prop.SetScalarOpacity(otf)
    prop.SetColor(ctf)
    prop.SetScalarOpacityUnitDistance(unit_distance)
    prop.SetInterpolationTypeToLinear()
    return prop


def _specs(shaded):
    hook = timing.shade if shaded else None
    suffix = " shaded" if shaded else ""
    return [timing.MapperSpec("pre", 0.0, "ERT on" + suffix, prop_hook=hook),
            timing.MapperSpec("pre", 0.0, "ERT off" + suffix, prop_hook=hook,
                              EarlyRayTermination=0),
            timing.MapperSpec("pre", 0.0, "ERT on 8" + suffix, prop_hook=hook,
                              EarlyRayTerminationInterval=8)]


def run(args):
    size = 128 if args.quick else 512
    key, spec = (next(iter(scenes.QUICK_SIZES.items())) if args.quick
                 else (SCENE, scenes.SIZES[SCENE]))
    v = scenes.load(key, spec, use_data=not args.quick)
    views = scenes.camera_path(v.image, args.frames)
    cases = [("ct-bone, shaded", "opaque", bone_property(), True),
             ("ct-bone", "opaque", bone_property(), False),
             ("ct-skin, shaded", "opaque", bone_property(name="ct-skin"), True),
             ("smooth (ramp)", "transparent", v.props["smooth"], False),
             ("sharp (spikes)", "transparent", v.props["sharp"], False)]
    rows = []
    for name, kind, prop, shaded in cases:
        print("%s (%s), %s, %d x %d:" % (v.key, v.source, name, size, size), flush=True)
        specs = _specs(shaded)
        res = timing.interleaved(v.image, prop, specs, views, size, args.rounds,
                                 progress=lambda s: print(s, flush=True))
        on, off, on8 = (res[s.label] for s in specs)
        masks = on["mapper"].GetLastNumberOfTerminationPasses()
        cover = _coverage(v.image, prop, shaded, views[1], size)
        rows.append((name, kind, on, off, masks, cover, on8))
    return _report(args, v, size, rows)


def _report(args, v, size, rows):
    out = [
        "## %s" % TITLE,
        "",
        "%s." % args.machine,
        "",
        "`Testing/Benchmarks/run.py --only termination%s`: scene %s (%s), %d x %d window, "
        "ours pre-integrated with the default settings (two samples per voxel, k per slab "
        "and the termination interval automatic: a mask every 8 samples), median "
        "wall-clock ms/frame of %d frames (%d rounds, interleaved: the mappers take turns "
        "on the same camera path, so a load from other users slows all alike). Masks: the "
        "termination masks of the last frame; k: samples per slab; 'every 8 slices': "
        "EarlyRayTerminationInterval = 8, the interval before it was automatic."
        % (" --quick" if args.quick else "", v.key, v.source, size, size,
           on_frames(rows), args.rounds),
        "",
        "| TF | kind | ERT on ms | ERT off ms | on / off | CPU on / off | on, every 8 slices "
        "/ off | slices (k) | masks | opaque px | any opacity px |",
        "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |",
    ]
    misses = []
    for name, kind, on, off, masks, cover, on8 in rows:
        ratio = on["ms"] / off["ms"]
        out.append("| %s | %s | %.1f | %.1f | %.2f | %.2f | %.2f | %.0f (%d) | %d | %.1f %% "
                   "| %.1f %% |" % (
                       name, kind, on["ms"], off["ms"], ratio, on["cpu"] / off["cpu"],
                       on8["ms"] / off["ms"], on["slices"] or 0, on["k"], masks,
                       100.0 * cover[0], 100.0 * cover[1]))
        if name == "ct-bone, shaded" and ratio > MAX_OPAQUE_RATIO:
            misses.append("%s: on / off = %.2f (target ≤ %.2f)" % (name, ratio, MAX_OPAQUE_RATIO))
        if kind == "transparent" and ratio > MAX_TRANSPARENT_RATIO:
            misses.append("%s: on / off = %.2f (target ≤ %.2f)"
                          % (name, ratio, MAX_TRANSPARENT_RATIO))
    out.append("")
    if args.quick:
        out.append("(--quick: a smoke test of a tiny scene; its times are not measurements "
                   "and the targets are not judged.)")
    elif misses:
        out.append("Targets missed: " + "; ".join(misses) + ".")
    else:
        out.append("Targets (≥ 2× faster on the opaque shaded preset, ≤ 5 %% slower on "
                   "the transparent ones): met.")
    return "\n".join(out)


def _coverage(image, prop, shaded, view, size):
    """(opaque, any opacity): fractions of the window's pixels whose alpha is 255 and
    above 2 (of 255) in one frame of ours with EarlyRayTermination off, read with alpha."""
    from vtk.util.numpy_support import vtk_to_numpy
    win = vtk.vtkRenderWindow()
    win.SetSize(size, size)
    win.SetMultiSamples(0)
    win.SetAlphaBitPlanes(1)
    win.OffScreenRenderingOn()
    ren = vtk.vtkRenderer()
    win.AddRenderer(ren)
    m = timing.vtkPreIntegratedVolumeMapper()
    m.SetInputData(image)
    m.SetEarlyRayTermination(0)
    m.AutoAdjustSampleDistancesOff()
    m.SetSampleDistance(1.0)
    vol = vtk.vtkVolume()
    vol.SetMapper(m)
    vol.SetProperty(timing.clone_property(prop))
    if shaded:
        timing.shade(vol.GetProperty())
    ren.AddVolume(vol)
    scenes.set_view(ren, view)
    win.Render()
    grab = vtk.vtkWindowToImageFilter()
    grab.SetInput(win)
    grab.SetInputBufferTypeToRGBA()
    grab.ReadFrontBufferOff()
    grab.Update()
    alpha = vtk_to_numpy(grab.GetOutput().GetPointData().GetScalars())[:, 3]
    win.Finalize()
    return float((alpha == 255).mean()), float((alpha > 2).mean())


def on_frames(rows):
    return rows[0][2]["frames"] if rows else 0
