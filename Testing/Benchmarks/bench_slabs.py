"""Samples per slab at equal sampling (issue 12, part 2): which slices reach a sampling fastest.

On each Table 1 scene (scenes.py) with its sharp and its smooth transfer function, in a
256 x 256 window, ours pre-integrated at a fixed spacing of the samples along the ray
(1 and 2 samples per voxel), each drawn with k = 1, 2, 4 and 8 samples per slab, i.e.
slices k / (samples per voxel) voxels apart (SampleDistance = the sample spacing,
SamplesPerSlab = k; the other settings default). Same samples, so (nearly) the same
picture: the PSNR of the first view against the float64 reference (as bench_quality.py,
cached in the build's bench/cache) says so, and the median ms/frame (timing.py,
interleaved over the turning camera) says which k is fastest. This is the measurement
behind the rule for an automatic SamplesPerSlab (docs/decisions.md).
"""
import bench_quality as Q
import scenes
import timing
from preintegration import reference as R

TITLE = "Samples per slab at equal sampling"
FULL = dict(rates=(1, 2), ks=(1, 2, 4, 8), tfs=("sharp", "smooth"), size=256)
QUICK = dict(rates=(1,), ks=(1, 2), tfs=("sharp",), size=64)


def _specs(conf):
    return [(rate, k, timing.MapperSpec("pre", 1.0 / rate, "%g/voxel k=%d" % (rate, k),
                                        SamplesPerSlab=k))
            for rate in conf["rates"] for k in conf["ks"]]


def _measure(args, v, tf, conf):
    size = conf["size"]
    prop = v.props[tf]
    views = scenes.camera_path(v.image, args.frames)
    bench = timing.Bench(v.image, prop, size)
    specs = _specs(conf)
    first = bench.show(specs[0][2])
    scenes.set_view(bench.renderer, views[0])
    ref, how = Q._reference(args, v, bench, views[0], size, first)
    print("%s, %s TF: reference %s" % (v.key, tf, how), flush=True)
    res = timing.interleaved(v.image, prop, [s for _, _, s in specs], views, size, args.rounds,
                             bench=bench)
    out = {}
    for rate, k, spec in specs:
        bench.show(spec)
        scenes.set_view(bench.renderer, views[0])
        bench.frame()
        out[(rate, k)] = (res[spec.label]["ms"], R.psnr(R.grab_rgb(bench.window), ref))
    return out


def run(args):
    conf = QUICK if args.quick else FULL
    volumes = scenes.load_all(quick=args.quick)
    rows = []
    for v in volumes:
        for tf in conf["tfs"]:
            m = _measure(args, v, tf, conf)
            for rate in conf["rates"]:
                rows.append((v.key, tf, rate, [m[(rate, k)] for k in conf["ks"]]))
    return _report(args, conf, rows)


def _report(args, conf, rows):
    ks = conf["ks"]
    out = [
        "## %s" % TITLE,
        "",
        "%s." % args.machine,
        "",
        "`Testing/Benchmarks/run.py --only slabs%s`: %d x %d window, ours pre-integrated; "
        "each cell is ms/frame / PSNR dB (median of %d frames x %d rounds, interleaved) with "
        "the samples along the ray at the stated spacing, drawn with k samples per slab "
        "(slices k samples apart). Fastest: the k of the least time, and its time over "
        "k = 1's." % (" --quick" if args.quick else "", conf["size"], conf["size"],
                      args.frames, args.rounds),
        "",
        "| scene | TF | samples/voxel | " + " | ".join("k = %d" % k for k in ks)
        + " | fastest | its time / k = 1 | PSNR spread |",
        "| --- | --- | ---: | " + " | ".join("---:" for _ in ks) + " | ---: | ---: | ---: |",
    ]
    for key, tf, rate, cells in rows:
        best = min(range(len(ks)), key=lambda i: cells[i][0])
        spread = max(p for _, p in cells) - min(p for _, p in cells)
        out.append("| %s | %s | %g | %s | %d | %.2f | %.2f dB |" % (
            key, tf, rate, " | ".join("%.1f / %.2f" % c for c in cells), ks[best],
            cells[best][0] / cells[0][0], spread))
    out.append("")
    if args.quick:
        out.append("(--quick: a smoke test of tiny scenes; its times are not measurements.)")
    return "\n".join(out)
