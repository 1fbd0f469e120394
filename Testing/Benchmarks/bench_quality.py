"""Equal quality: frame time against PSNR for ours and VTK's GPU ray caster.

On each Table 1 scene (scenes.py) with its sharp transfer function, in a 256 x 256
window, every series is swept over its sampling rate (samples per voxel along the ray; the
voxels are 1 world unit, so d = 1 / rate):

  ours pre-integrated (samples per slab automatic, the default), ours pre-integrated with 2
  samples per slab, ours post-classification, vtkGPUVolumeRayCastMapper as shipped, and
  vtkGPUVolumeRayCastMapper at its best here (a float32 copy of the scalars, refined
  transfer-function tables: see TestMapperQuality.py; on llvmpipe its 8-bit textures are
  filtered only to whole scalar units and VTK 9.1 stretches its 1D tables), and
  vtkFixedPointVolumeRayCastMapper (VTK's CPU ray caster; issue 12) as shipped and on the
  float32 copy (measured on the 128^3 scene at 4 samples per voxel: on the 8-bit data its
  frame is darker, mean 4.1 vs 5.7 of 255, and 25 dB from the GPU caster's; on the float
  copy 39 dB, mean 5.8: it loses most of the sharp spikes on 8-bit data).

Time: median ms/frame over a turning camera (timing.py, interleaved); quality: PSNR of the
first view's 8-bit RGB against the float64 reference (preintegration.reference, step 1/16
voxel; cached in the build's bench/cache). The time each series needs to reach 35, 40
and 45 dB is interpolated (log time, linear dB) between the two sweep points around it.

Shaded (issue 9): the first scene again, every series with ShadeOn on its own copy of the
property (timing.shade: ka 0.2 kd 0.7 ks 0.3 p 20, the automatic headlight, no gradient
opacity), against the shaded float64 reference (render_reference with the shaded
property, lighting="corrected", which is VTK 9.1's model for the headlight); the target
is the time to 40 dB, ours against VTK's ray caster.
"""
import hashlib
import math
import os
import pathlib

import numpy as np

import scenes
import timing
from preintegration import reference as R

TITLE = "Equal quality (time to reach 35 / 40 / 45 dB)"
LEVELS = (35.0, 40.0, 45.0)
TARGET_SPEEDUP_40DB = 4.0

FULL_RATES = dict(ours=(0.125, 0.25, 0.5, 1, 2, 4), pre2=(0.125, 0.25, 0.5, 1, 2),
                  gpu=(0.25, 0.5, 1, 2, 4, 8, 16))
QUICK_RATES = dict(ours=(0.5, 1, 2), pre2=(0.5, 1), gpu=(0.5, 1, 2, 4))


class Series:
    def __init__(self, key, label, kind, rates, ours, **spec_kw):
        self.key, self.label, self.kind, self.rates, self.ours = key, label, kind, rates, ours
        self.spec_kw = spec_kw
        self.specs = [timing.MapperSpec(kind, 1.0 / r, "%s x%g" % (key, r), **spec_kw)
                      for r in rates]
        self.points = []  # (rate, ms, psnr)

    def time_to(self, level):
        """(ms, how): interpolated time to reach level dB, or (None, best dB)."""
        pts = self.points
        for i, (rate, ms, p) in enumerate(pts):
            if p >= level:
                if i == 0:
                    return ms, "at most (first point)"
                _, ms0, p0 = pts[i - 1]
                if p <= p0:
                    return ms, "measured"
                f = (level - p0) / (p - p0)
                return math.exp(math.log(ms0) + f * (math.log(ms) - math.log(ms0))), "interp."
        return None, max(p for _, _, p in pts)


def make_series(image, rates, shaded=False):
    """The five series; shaded: each mapper's property copy also gets timing.shade."""
    floats = R.as_scalar_type(image, "float32")
    rng = image.GetScalarRange()
    shade = timing.shade if shaded else (lambda p: p)

    def best(p):
        return shade(R.refine_vtk_tables(p, rng))

    return [
        Series("pre", "ours pre-integrated (samples per slab automatic, the default)", "pre",
               rates["ours"], True, prop_hook=shade),
        Series("pre2", "ours pre-integrated, 2 samples/slab", "pre", rates["pre2"], True,
               prop_hook=shade, SamplesPerSlab=2),
        Series("post", "ours post-classification", "post", rates["ours"], True,
               prop_hook=shade),
        Series("gpu", "VTK GPU ray caster (as shipped)", "gpu", rates["gpu"], False,
               prop_hook=shade),
        Series("gpubest", "VTK GPU ray caster (float data, refined tables)", "gpu",
               rates["gpu"], False, image=floats, prop_hook=best),
        Series("fixed", "VTK fixed-point ray caster (CPU)", "fixed", rates["gpu"], False,
               prop_hook=shade),
        Series("fixedbest", "VTK fixed-point ray caster (CPU, float data)", "fixed",
               rates["gpu"], False, image=floats, prop_hook=shade),
    ]


def _nodes(func, width):
    out = []
    for i in range(func.GetSize()):
        node = [0.0] * width
        func.GetNodeValue(i, node)
        out.append(tuple(node))
    return out


def _reference(args, v, bench, view, size, volume):
    """The float64 reference of the first view, cached by scene, view and size."""
    prop = volume.GetProperty()
    shading = ((prop.GetAmbient(0), prop.GetDiffuse(0), prop.GetSpecular(0),
                prop.GetSpecularPower(0)) if prop.GetShade(0) else None)
    key = repr((v.key, v.source, v.dims, v.image.GetScalarRange(), view, size, R.DEFAULT_STEP,
                _nodes(prop.GetScalarOpacity(0), 4), _nodes(prop.GetRGBTransferFunction(0), 6))
               + ((("shaded", shading, "corrected"),) if shading else ()))
    path = pathlib.Path(args.cache_dir) / ("reference-%s.npy"
                                           % hashlib.sha1(key.encode()).hexdigest()[:16])
    if path.exists():
        return np.load(path), "cached"
    ref = R.render_reference(bench.renderer, volume, v.image, size=(size, size),
                             progress=not args.quick, lighting="corrected")
    np.save(path, ref)
    return ref, "computed"


def run(args):
    size = 64 if args.quick else 256
    rates = QUICK_RATES if args.quick else FULL_RATES
    volumes = scenes.load_all(quick=args.quick)[:1] if args.quick else scenes.load_all()
    results = [(v, False, _sweep(args, v, size, rates, False)) for v in volumes]
    results.append((volumes[0], True, _sweep(args, volumes[0], size, rates, True)))
    plot = _plot(args, size, results)
    return _report(args, size, results, plot)


def _tf_label(shaded):
    return "sharp TF, shaded" if shaded else "sharp TF"


def _sweep(args, v, size, rates, shaded):
    """Every series of one scene, timed (interleaved) and scored against the reference."""
    print("%s (%s), %s, %d x %d:" % (v.key, v.source, _tf_label(shaded), size, size),
          flush=True)
    prop = v.props["sharp"]
    views = scenes.camera_path(v.image, args.frames)
    bench = timing.Bench(v.image, prop, size)
    series = make_series(v.image, rates, shaded)
    specs = [s for ser in series for s in ser.specs]
    first = bench.show(specs[0])
    scenes.set_view(bench.renderer, views[0])
    ref, how = _reference(args, v, bench, views[0], size, first)
    print("  reference %s" % how, flush=True)
    res = timing.interleaved(v.image, prop, specs, views, size, args.rounds,
                             progress=lambda s: print(s, flush=True), bench=bench)
    for ser in series:
        for rate, spec in zip(ser.rates, ser.specs):
            bench.show(spec)
            scenes.set_view(bench.renderer, views[0])
            bench.frame()
            p = R.psnr(R.grab_rgb(bench.window), ref)
            ser.points.append((rate, res[spec.label]["ms"], p))
            print("  %-52s x%-5g %8.1f ms/frame %6.2f dB"
                  % (ser.label, rate, res[spec.label]["ms"], p), flush=True)
    return series


def _plot(args, size, results):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import matplotlib.ticker

    styles = dict(pre=("C0", "o", "-"), pre2=("C2", "D", "-"), post=("C1", "s", "-"),
                  gpu=("C3", "^", "--"), gpubest=("C4", "v", ":"), fixed=("C5", "x", "-."),
                  fixedbest=("C6", "+", "-."))
    fig, axes = plt.subplots(1, len(results), figsize=(5.2 * len(results), 5.2), squeeze=False)
    for ax, (v, shaded, series) in zip(axes[0], results):
        for ser in series:
            c, m, ls = styles[ser.key]
            ms = [p[1] for p in ser.points]
            db = [p[2] for p in ser.points]
            ax.plot(ms, db, color=c, marker=m, linestyle=ls, label=ser.label)
            for rate, t, p in ser.points:
                ax.annotate("%g" % rate, (t, p), textcoords="offset points", xytext=(4, -9),
                            fontsize=7, color=c)
        for level in LEVELS:
            ax.axhline(level, color="0.6", linewidth=0.8, linestyle="--")
        ax.set_xscale("log")
        ax.xaxis.set_major_formatter(matplotlib.ticker.ScalarFormatter())
        ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
        ax.set_xlabel("ms per frame (%d x %d, llvmpipe)" % (size, size))
        ax.set_ylabel("PSNR vs float64 reference (dB)")
        ax.set_title("%s %s, %s" % (v.key, v.source.split(" (")[0], _tf_label(shaded)),
                     fontsize=10)
        ax.grid(True, which="both", alpha=0.25)
    handles, labels = axes[0][0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=min(3, len(labels)), fontsize=8)
    fig.suptitle("Quality vs frame time; point labels: samples per voxel",
                 fontsize=10)
    fig.tight_layout(rect=(0, 0.12 if len(results) > 1 else 0.2, 1, 1))
    path = pathlib.Path(args.out_dir) / "bench-quality.png"
    fig.savefig(path, dpi=90)
    plt.close(fig)
    print("plot: %s" % path, flush=True)
    return path


def _fmt_time(t):
    ms, how = t
    if ms is None:
        return "not reached (best %.1f dB)" % how
    return ("≤ %.1f" % ms) if how.startswith("at most") else "%.1f" % ms


def _report(args, size, results, plot):
    all_rates = sorted({r for _, _, series in results for ser in series for r in ser.rates})
    # Relative to the report (RESULTS.md here, RESULTS-quick.md beside the plot).
    report_dir = args.out_dir if args.quick else pathlib.Path(__file__).resolve().parent
    plot_ref = os.path.relpath(plot, report_dir)
    out = [
        "## %s" % TITLE,
        "",
        "%s." % args.machine,
        "",
        "`Testing/Benchmarks/run.py --only quality%s`: %d x %d window, sharp transfer "
        "function (the first scene also shaded: ShadeOn, ka 0.2 kd 0.7 ks 0.3 p 20, the "
        "automatic headlight, against the shaded reference); each cell is PSNR dB / ms per frame (median of %d frames x %d rounds, "
        "interleaved, turning camera) at that many samples per voxel along the ray (ours: slices k samples apart). PSNR: the "
        "first view's 8-bit RGB against the float64 reference (step 1/16 voxel). Times "
        "to reach a level are interpolated in log time between the sweep points around it."
        % (" --quick" if args.quick else "", size, size, args.frames, args.rounds),
        "",
        "![quality vs time](%s)" % plot_ref,
        "",
    ]
    verdicts = []
    for v, shaded, series in results:
        out += ["### %s (%s)%s" % (v.key, v.source, ", shaded" if shaded else ""), "",
                "| series | " + " | ".join("×%g" % r for r in all_rates) + " |",
                "| --- |" + " ---: |" * len(all_rates)]
        for ser in series:
            cells = {r: "%.1f / %.1f" % (p, ms) for r, ms, p in ser.points}
            out.append("| %s | %s |" % (ser.label, " | ".join(cells.get(r, "") for r in all_rates)))
        out += ["", "| ms to reach | " + " | ".join("%g dB" % l for l in LEVELS) + " |",
                "| --- |" + " ---: |" * len(LEVELS)]
        for ser in series:
            out.append("| %s | %s |" % (ser.label, " | ".join(_fmt_time(ser.time_to(l))
                                                          for l in LEVELS)))
        ours = [ser for ser in series if ser.key in ("pre", "pre2")]
        line = []
        for vtk_key in ("gpu", "gpubest", "fixed", "fixedbest"):
            vser = next(s for s in series if s.key == vtk_key)
            for level in LEVELS:
                best = [s.time_to(level)[0] for s in ours if s.time_to(level)[0] is not None]
                vt = vser.time_to(level)[0]
                if not best:
                    text = "ours does not reach it"
                elif vt is None:
                    text = "VTK does not reach it (> %.1f×)" % (vser.points[-1][1] / min(best))
                else:
                    text = "%.1f×" % (vt / min(best))
                line.append("%s, %g dB: %s" % (vser.label, level, text))
                if level == 40.0:
                    verdicts.append(("%s, %s" % (v.key, _tf_label(shaded)), vser.label, vt,
                                     min(best) if best else None))
        out += ["", "Speed-up of ours (the faster pre-integrated series) at equal quality: "
                + "; ".join(line) + ".", ""]
    if args.quick:
        out.append("(--quick: a smoke test of a tiny scene; not a measurement.)")
        return "\n".join(out)
    out.append("Targets (time to 40 dB ≥ %g× faster than VTK's GPU and fixed-point ray "
               "casters; ours: the faster of the two pre-integrated series):"
               % TARGET_SPEEDUP_40DB)
    for key, label, vt, ot in verdicts:
        if ot is None:
            out.append("- %s vs %s: ours does not reach 40 dB: target **missed**." % (key, label))
        elif vt is None:
            out.append("- %s vs %s: VTK does not reach 40 dB up to 16 samples per voxel; "
                       "target (≥ %g×) met." % (key, label, TARGET_SPEEDUP_40DB))
        else:
            ratio = vt / ot
            out.append("- %s vs %s: time to 40 dB %.1f ms vs ours %.1f ms = %.1f×, target "
                       "≥ %g×: %s." % (key, label, vt, ot, ratio, TARGET_SPEEDUP_40DB,
                                       "met" if ratio >= TARGET_SPEEDUP_40DB else "**missed**"))
    return "\n".join(out)
