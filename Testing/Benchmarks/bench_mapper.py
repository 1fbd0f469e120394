"""Frame times of the paper's Table 1 scenes: ours against VTK's ray casters, side by side.

For each scene (scenes.py: the paper's three sizes, real CT when present) and each
transfer function (sharp, smooth), in one window at 512 x 512, interleaved (timing.py):

  ours post-classification and pre-integrated at one slice per voxel (d = 1),
  vtkGPUVolumeRayCastMapper at sample distance 1 voxel,
  vtkFixedPointVolumeRayCastMapper at sample distance 1 voxel,
  ours post and pre at the paper's slice count (d = mean box depth / slices);
  with the sharp TF also shaded (ShadeOn, ka 0.2 kd 0.7 ks 0.3 p 20, the renderer's
  automatic headlight, no gradient opacity): ours post and pre and
  vtkGPUVolumeRayCastMapper at d = 1, in the same interleaved run as the unshaded ones.

Median ms/frame over rounds x frames views of a camera turning 5 degrees per frame.
Also: the graphics memory our mapper holds (GetVolumeTextureMemorySize & co., and
GetGradientTextureMemorySize when shaded).
"""
import statistics

import scenes
import timing

TITLE = "Mapper frame times (the paper's Table 1)"
#: issue 4's targets
MAX_PRE_OVER_GPU = 1.0
MAX_PRE_OVERHEAD = 0.15
#: issue 9's targets (shaded sharp TF, d = 1): ours shaded / VTK's shaded GPU ray caster,
#: and shading's cost over ours unshaded
MAX_SHADED_OVER_GPU = 0.7
MAX_SHADING_COST = 0.40
#: issue 12's targets (sharp TF, one sample per voxel): ours / VTK's GPU and fixed-point
#: ray casters; the defaults' frame time over the old defaults' (1 sample per voxel and slab)
MAX_PRE_OVER_GPU_12 = 0.5
MAX_PRE_OVER_FIXED = 1.0
MAX_DEFAULT_OVER_OLD = 1.0
SHADED = ("post d=1 shaded", "pre d=1 shaded", "gpu d=1 shaded")


def _specs(paper_d, tf):
    shaded = [timing.MapperSpec(label.split()[0], 1.0, label, prop_hook=timing.shade)
              for label in SHADED] if tf == "sharp" else []
    return shaded + [
        timing.MapperSpec("post", 1.0, "post d=1"),
        timing.MapperSpec("pre", 1.0, "pre d=1"),
        timing.MapperSpec("pre", 1.0, "pre d=1 k=1", SamplesPerSlab=1),
        timing.MapperSpec("pre", 0.0, "pre default"),
        timing.MapperSpec("pre", 1.0, "pre d=1 noskip", SkipEmptySpace=0),
        timing.MapperSpec("gpu", 1.0, "gpu d=1"),
        timing.MapperSpec("fixed", 1.0, "fixed d=1"),
        timing.MapperSpec("post", paper_d, "post paper"),
        timing.MapperSpec("pre", paper_d, "pre paper", SamplesPerSlab=1),
    ]


def _mb(nbytes):
    return nbytes / float(1 << 20)


def run(args):
    size = 128 if args.quick else 512
    volumes = scenes.load_all(quick=args.quick)
    rows, memory = [], []
    for v in volumes:
        views = scenes.camera_path(v.image, args.frames)
        depth = statistics.mean(scenes.box_depths(v.image, views[1:]))
        paper_d = depth / v.paper_slices
        for tf in ("sharp", "smooth"):
            print("%s (%s), %s TF, %d x %d:" % (v.key, v.source, tf, size, size), flush=True)
            res = timing.interleaved(v.image, v.props[tf], _specs(paper_d, tf), views, size,
                                     args.rounds, progress=lambda s: print(s, flush=True))
            rows.append((v, tf, paper_d, res))
            if tf == "sharp":
                m = res["pre d=1"]
                memory.append((v,) + tuple(m["memory"][:3]) +
                              (m["mapper"].GetPreIntegrationTable().GetEffectiveTableSize(),
                               res["pre d=1 shaded"]["memory"]))
    return _report(args, size, rows, memory)


def _report(args, size, rows, memory):
    frames = rows[0][3]["pre d=1"]["frames"] if rows else 0
    out = [
        "## %s" % TITLE,
        "",
        "%s." % args.machine,
        "",
        "`Testing/Benchmarks/run.py --only mapper%s`: %d x %d window, median wall-clock "
        "ms/frame of %d frames (%d rounds, interleaved: every mapper in the same window, "
        "taking turns) of a camera turning 5° per frame, after a warm-up frame; a frame is "
        "Render() plus a one-pixel read-back, so it includes waiting for llvmpipe. d is "
        "the sample distance along the ray in voxels. Ours: the defaults (empty-space "
        "skipping, back-sample reuse and early ray termination on, samples per slab "
        "automatic: 8, 4 or 2 while at least 64 slices remain) at that sample distance; "
        "'1 per slab' is the same at one sample per slab (one slice per sample, the "
        "defaults before issue 12); the last column is pre-integrated with empty-space "
        "skipping off. VTK's mappers: no "
        "auto-adjust, no jittering, image sample distance 1."
        % (" --quick" if args.quick else "", size, size, frames, args.rounds),
        "",
        "### One sample per voxel (d = 1)",
        "",
        "| scene | TF | ours post | ours pre (k) | ours pre, 1 per slab | VTK GPU ray caster "
        "| VTK fixed point | pre / GPU | pre / fixed point | pre / post | bricks skipped | "
        "ours pre, no skipping |",
        "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |",
    ]
    misses = []
    for v, tf, _, r in rows:
        post, pre, pre1, gpu, fixed = (r[k]["ms"] for k in (
            "post d=1", "pre d=1", "pre d=1 k=1", "gpu d=1", "fixed d=1"))
        out.append("| %s | %s | %.1f | %.1f (%d) | %.1f | %.1f | %.1f | %.2f× | %.2f× | "
                   "%+.0f %% | %.0f %% | %.1f |" % (
                       v.key, tf, post, pre, r["pre d=1"]["k"], pre1, gpu, fixed, pre / gpu,
                       pre / fixed, 100 * (pre / post - 1), 100 * r["pre d=1"]["skipped"],
                       r["pre d=1 noskip"]["ms"]))
        if tf == "sharp" and pre / gpu > MAX_PRE_OVER_GPU_12:
            misses.append("%s %s: pre / GPU = %.2f× (issue 12's target ≤ %.1f×)"
                          % (v.key, tf, pre / gpu, MAX_PRE_OVER_GPU_12))
        if tf == "sharp" and pre / fixed > MAX_PRE_OVER_FIXED:
            misses.append("%s %s: pre / fixed point = %.2f× (target ≤ %.1f×)"
                          % (v.key, tf, pre / fixed, MAX_PRE_OVER_FIXED))
    out += [
        "",
        "### The defaults against the defaults before issue 12",
        "",
        "Ours pre-integrated with every setting at its default (SampleDistance automatic: "
        "half the smallest voxel spacing, two samples per voxel; SamplesPerSlab automatic) "
        "against one sample per voxel and per slab (one slice per voxel, the defaults "
        "before issue 12), same interleaved run. The pictures: `ctest -R "
        "'MapperQuality|PresetQuality' -V` (default row).",
        "",
        "| scene | TF | defaults (k, slices) | 1 per voxel and slab | defaults / before |",
        "| --- | --- | ---: | ---: | ---: |",
    ]
    for v, tf, _, r in rows:
        new, old = r["pre default"]["ms"], r["pre d=1 k=1"]["ms"]
        out.append("| %s | %s | %.1f (%d, %d) | %.1f | %.2f× |" % (
            v.key, tf, new, r["pre default"]["k"], r["pre default"]["slices"], old, new / old))
        if new / old > MAX_DEFAULT_OVER_OLD:
            misses.append("%s %s: the defaults' frame %.2f× the old defaults' (target ≤ "
                          "%.1f×)" % (v.key, tf, new / old, MAX_DEFAULT_OVER_OLD))
    out += [
        "",
        "### The paper's slice counts",
        "",
        "d = mean depth of the volume's box along the views / the paper's slice count. The "
        "paper's fps are an ATI Radeon X800 (2004) at 512 x 512; ours are Mesa llvmpipe on "
        "the CPU, so compare the ratios, not the fps.",
        "",
        "| scene | source | slices (d) | ours post fps | ours pre fps | pre / post fps | "
        "paper slicing fps | paper pre-int. fps | paper pre / post |",
        "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |",
    ]
    for v, tf, paper_d, r in rows:
        if tf != "sharp":
            continue
        post, pre = r["post paper"]["ms"], r["pre paper"]["ms"]
        fp = v.paper_fps
        out.append("| %s | %s | %d (%.2f) | %.1f | %.1f | %.2f | %.1f | %.1f | %.2f |" % (
            v.key, v.source, r["pre paper"]["slices"], paper_d, 1e3 / post, 1e3 / pre,
            post / pre, fp[0], fp[1], fp[1] / fp[0]))
    out += [
        "",
        "### Graphics memory of our mapper (pre-integrated, sharp TF)",
        "",
        "| scene | volume texture | table textures (N) | other (render targets, buffers) | "
        "total | volume as RGBA8 (not made) |",
        "| --- | ---: | ---: | ---: | ---: | ---: |",
    ]
    for v, vol, table, other, n, _ in memory:
        nx, ny, nz = v.dims
        out.append("| %s (%s) | %.1f MB | %.2f MB (%d) | %.1f MB | %.1f MB | %.1f MB |" % (
            v.key, v.image.GetScalarTypeAsString(), _mb(vol), _mb(table), n, _mb(other),
            _mb(vol + table + other), _mb(4 * nx * ny * nz)))
    out += [
        "",
        "8-bit volumes are held as 16-bit (PromoteEightBitScalars, on by default: Mesa "
        "filters 8-bit textures only to whole scalar units, which costs sharp transfer "
        "functions several dB); SetPromoteEightBitScalars(0) halves the volume texture. "
        "No RGBA copy of the volume exists: classification is a table lookup per fragment.",
        "",
    ]
    out += _shaded_report(rows, memory, misses)
    if args.quick:
        out.append("(--quick: a smoke test of tiny scenes; its times are not measurements "
                   "and the targets are not judged.)")
    elif misses:
        out.append("Targets missed: " + "; ".join(misses) + ".")
    else:
        out.append("Targets (pre ≤ %.1f× the GPU ray caster at d = 1, pre-integration "
                   "overhead ≤ %d %%; shaded: ours ≤ %.1f× VTK's shaded GPU ray caster, "
                   "shading's cost ≤ +%d %%): met on every scene."
                   % (MAX_PRE_OVER_GPU, 100 * MAX_PRE_OVERHEAD, MAX_SHADED_OVER_GPU,
                      100 * MAX_SHADING_COST))
    return "\n".join(out)


def _shaded_report(rows, memory, misses):
    """The shaded sharp-TF table (issue 9), its memory, and its target misses."""
    out = [
        "### Shaded, sharp TF, one sample per voxel (d = 1)",
        "",
        "ShadeOn on every mapper's own copy of the property (ka 0.2, kd 0.7, ks 0.3, "
        "specular power 20, `preintegration.reference.shade_property`), the renderer's "
        "automatic headlight, no gradient opacity; in the same interleaved run as the "
        "unshaded columns above. Shading's cost: ours shaded / ours unshaded − 1, same "
        "mode.",
        "",
        "| scene | ours post shaded | ours pre shaded | VTK GPU ray caster shaded | "
        "pre shaded / GPU shaded | post shaded / GPU shaded | shading's cost, pre | "
        "shading's cost, post | gradient texture | ours pre shaded, total memory |",
        "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |",
    ]
    mem = {m[0].key: m for m in memory}
    for v, tf, _, r in rows:
        if tf != "sharp":
            continue
        post, pre, gpu = (r[k]["ms"] for k in SHADED)
        cost_pre = r["pre d=1 shaded"]["ms"] / r["pre d=1"]["ms"] - 1
        cost_post = r["post d=1 shaded"]["ms"] / r["post d=1"]["ms"] - 1
        shaded_mem = mem[v.key][5]
        out.append("| %s | %.1f | %.1f | %.1f | %.2f× | %.2f× | %+.0f %% | %+.0f %% | "
                   "%.1f MB | %.1f MB |" % (
                       v.key, post, pre, gpu, pre / gpu, post / gpu, 100 * cost_pre,
                       100 * cost_post, _mb(shaded_mem[3]), _mb(sum(shaded_mem))))
        for mode, ratio, cost in (("pre", pre / gpu, cost_pre), ("post", post / gpu, cost_post)):
            if ratio > MAX_SHADED_OVER_GPU:
                misses.append("%s shaded %s: %s / GPU shaded = %.2f× (target ≤ %.1f×)"
                              % (v.key, mode, mode, ratio, MAX_SHADED_OVER_GPU))
            if cost > MAX_SHADING_COST:
                misses.append("%s shaded %s: shading's cost %+.0f %% (target ≤ +%d %%)"
                              % (v.key, mode, 100 * cost, 100 * MAX_SHADING_COST))
    out += [
        "",
        "The gradient texture (three half floats per voxel, VTK 9.1's gradient, made only "
        "when shading or gradient opacity is on) is `GetGradientTextureMemorySize()`; the "
        "total adds the volume, table and other graphics memory of the shaded mapper.",
        "",
    ]
    return out
