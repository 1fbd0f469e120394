"""Multi-component volumes (issue 17): independent components and RGBA, ours vs VTK.

A 4-channel volume made from the 256x256x280 scene of scenes.py (bonsai, 8-bit; without
the data the CT-like phantom): channel 0 the scalars s, 1 255 - s, 2 and 3 the scalars
shifted by a quarter of the volume along x and y (four fields that overlap, as channels
of a microscope do), each its own smooth transfer function (scenes' ramp, recoloured).
In one 512 x 512 window, interleaved (timing.py), at equal sampling (d = 0.5 voxel,
our default) and at VTK's default (1 voxel):

  1 component:  ours and vtkGPUVolumeRayCastMapper on channel 0 alone;
  4 components: ours and VTK on all four, IndependentComponentsOn, every weight 1;
  RGBA:         ours and VTK on an 8-bit RGBA volume (colours from the channels, alpha s).

Targets (issue 17): ours with 4 components at most 2.5x ours with 1, and at most 0.7x
VTK's ray caster at equal sampling. Also the graphics memory (volume texture and tables)
per case, and the time to 40 dB: 1 and 4 components at 256 x 256 against VTK's ray caster
at d = 0.1 voxel (VTK's per-sample rule, to which ours converges as the slabs shrink: a
yardstick, not a converged reference), both mappers at d = 2, 1, 1/2 and 1/4 voxel.
The machine is shared: the ratios of one run are the measurement.
"""
import numpy as np
import vtk
from vtk.util import numpy_support

from preintegration import reference as R

import scenes
import timing

TITLE = "Multi-component volumes"
MAX_FOUR_OVER_ONE = 2.5
MAX_OURS_OVER_VTK = 0.7
SCENE = "256x256x280"  # (--scene-less: the issue asks 256^3)


def channels(image):
    """(n, 4) float channels and the volume's shape (x fastest)."""
    nx, ny, nz = image.GetDimensions()
    s = numpy_support.vtk_to_numpy(image.GetPointData().GetScalars()).astype(np.float32)
    v = s.reshape(nz, ny, nx)
    top = float(v.max())
    out = [v, top - v, np.roll(v, nx // 4, axis=2), np.roll(v, ny // 4, axis=1)]
    return np.stack([c.ravel() for c in out], axis=1), top


def array_image(template, values, dtype, name):
    out = vtk.vtkImageData()
    out.CopyStructure(template)
    arr = numpy_support.numpy_to_vtk(np.ascontiguousarray(values.astype(dtype)), deep=1)
    arr.SetName(name)
    out.GetPointData().SetScalars(arr)
    return out


def component_hook(base, n, colours=((1, 0.3, 0.2), (0.2, 1, 0.3), (0.3, 0.4, 1), (1, 1, 0.3))):
    """A prop_hook giving slots 0..n-1 the base's opacity ramp with their own colour."""
    def hook(prop):
        prop.IndependentComponentsOn()
        src = base.GetScalarOpacity(0)
        for k in range(n):
            otf = vtk.vtkPiecewiseFunction()
            otf.DeepCopy(src)
            ctf = vtk.vtkColorTransferFunction()
            lo, hi = src.GetRange()
            ctf.AddRGBPoint(lo, *colours[k])
            ctf.AddRGBPoint(hi, *colours[k])
            prop.SetScalarOpacity(k, otf)
            prop.SetColor(k, ctf)
            prop.SetComponentWeight(k, 1.0)
            prop.SetScalarOpacityUnitDistance(k, base.GetScalarOpacityUnitDistance(0))
        return prop
    return hook


def rgba_hook(base, top):
    """Dependent RGBA: slot 0's opacity over the alpha channel's values (raw v / 255)."""
    def hook(prop):
        prop.IndependentComponentsOff()
        otf = vtk.vtkPiecewiseFunction()
        otf.DeepCopy(base.GetScalarOpacity(0))
        prop.SetScalarOpacity(0, otf)
        prop.SetScalarOpacityUnitDistance(3, base.GetScalarOpacityUnitDistance(0))
        return prop
    return hook


def run(args):
    size = 128 if args.quick else 512
    key, spec = (next(iter(scenes.QUICK_SIZES.items())) if args.quick
                 else (SCENE, scenes.SIZES[SCENE]))
    v = scenes.load(key, spec, use_data=not args.quick)
    base = v.props["smooth"]
    views = scenes.camera_path(v.image, args.frames)
    data, top = channels(v.image)
    one = array_image(v.image, data[:, :1], np.float32, "c0")
    four = array_image(v.image, data, np.float32, "channels")
    colour = 255.0 * np.clip(data[:, 1:4] / top, 0.0, 1.0)
    rgba = array_image(v.image, np.concatenate([colour, data[:, :1] * 255.0 / top], axis=1),
                       np.uint8, "rgba")
    cases = [("1 component", one, component_hook(base, 1)),
             ("4 components", four, component_hook(base, 4)),
             ("RGBA 8-bit", rgba, rgba_hook(base, top))]
    rows = []
    for name, image, hook in cases:
        specs = [timing.MapperSpec("pre", 0.5, "ours d=0.5", image=image, prop_hook=hook),
                 timing.MapperSpec("gpu", 0.5, "VTK d=0.5", image=image, prop_hook=hook),
                 timing.MapperSpec("gpu", 1.0, "VTK d=1", image=image, prop_hook=hook)]
        print("%s (%s), %s, %d x %d:" % (v.key, v.source, name, size, size), flush=True)
        res = timing.interleaved(image, base, specs, views, size, args.rounds,
                                 progress=lambda s: print(s, flush=True))
        rows.append((name, [res[s.label] for s in specs]))
    size40 = 64 if args.quick else 256
    t40 = [(name, time_to_40(image, base, hook, views, size40))
           for name, image, hook in cases[:2]]
    return _report(args, v, size, rows) + "\n\n" + _report_40(size40, t40)


def time_to_40(image, base, hook, views, size, steps=(2.0, 1.0, 0.5, 0.25)):
    """{kind: [(d, psnr, ms)]}: ours ('pre') and VTK ('gpu') at each d against VTK at 0.1,
    at the first view (a warm-up frame, then the faster of two timed ones)."""
    bench = timing.Bench(image, base, size)

    def shot(spec):
        bench.show(spec)
        scenes.set_view(bench.renderer, views[0])
        bench.frame()
        ms = sorted(1e3 * bench.frame()[0] for _ in range(2))[0]
        return R.grab_rgb(bench.window), ms
    fine, _ = shot(timing.MapperSpec("gpu", 0.1, "VTK d=0.1", prop_hook=hook))
    out = {}
    for kind in ("pre", "gpu"):
        out[kind] = []
        for d in steps:
            img, ms = shot(timing.MapperSpec(kind, d, "%s %g" % (kind, d), prop_hook=hook))
            out[kind].append((d, R.psnr(img, fine), ms))
            print("  time to 40 dB: %s d=%g %.1f dB %.0f ms" % (kind, d, out[kind][-1][1], ms),
                  flush=True)
    return out


def _report_40(size, t40):
    steps = [d for d, _, _ in t40[0][1]["pre"]]
    out = ["| %d x %d, PSNR against VTK at d = 0.1 (dB) / ms | mapper | %s | time to 40 dB, "
           "ms |" % (size, size, " | ".join("d = %g" % d for d in steps)),
           "| --- | --- |" + " ---: |" * (len(steps) + 1)]
    for name, res in t40:
        for kind, label in (("pre", "ours"), ("gpu", "VTK")):
            rows = res[kind]
            reach = next((ms for _, p, ms in rows if p >= 40.0), None)
            out.append("| %s | %s | %s | %s |" % (
                name, label, " | ".join("%.1f / %.0f" % (p, ms) for _, p, ms in rows),
                "%.0f" % reach if reach is not None else "never (%.1f dB)" % rows[-1][1]))
    return "\n".join(out)


def _report(args, v, size, rows):
    mb = 1.0 / (1024.0 * 1024.0)
    out = [
        "## %s" % TITLE, "", "%s." % args.machine, "",
        "`Testing/Benchmarks/run.py --only components%s`: scene %s (%s) as 4 channels (s, "
        "max - s, s shifted by a quarter along x and along y), each the scene's smooth ramp "
        "in its own colour, every weight 1; RGBA: 8-bit colours from channels 1-3, alpha "
        "from s. %d x %d window, median wall-clock ms/frame of %d frames (%d rounds, "
        "interleaved). Memory: ours' volume texture and tables (MiB)."
        % (" --quick" if args.quick else "", v.key, v.source, size, size,
           rows[0][1][0]["frames"], args.rounds), "",
        "| case | ours d=0.5 ms | VTK d=0.5 ms | VTK d=1 ms | ours / VTK (d=0.5) | ours / VTK "
        "d=1 | volume MiB | tables MiB |",
        "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"]
    for name, (ours, gpu, gpu1) in rows:
        memory = ours["memory"] or (0, 0, 0, 0)
        out.append("| %s | %.1f | %.1f | %.1f | %.2f | %.2f | %.1f | %.1f |" % (
            name, ours["ms"], gpu["ms"], gpu1["ms"], ours["ms"] / gpu["ms"],
            ours["ms"] / gpu1["ms"], memory[0] * mb, memory[1] * mb))
    one, four = rows[0][1][0], rows[1][1][0]
    ratio = four["ms"] / one["ms"]
    vs_vtk = four["ms"] / rows[1][1][1]["ms"]
    out += ["", "4 components / 1 component (ours): %.2f (target ≤ %.1f); 4 components ours / "
            "VTK at equal sampling: %.2f (target ≤ %.1f)." % (ratio, MAX_FOUR_OVER_ONE, vs_vtk,
                                                              MAX_OURS_OVER_VTK)]
    if args.quick:
        out.append("(--quick: a smoke test of a tiny scene; its times are not measurements.)")
    return "\n".join(out)
