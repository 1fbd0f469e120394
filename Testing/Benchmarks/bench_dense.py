"""Dense volumes (issue 19): ours against VTK's GPU ray caster where nothing can be skipped.

Simulation-like fields (scenes.DENSE: a smooth field filling its range everywhere, three
periods per axis; 128^3, 192^3, 256^3 16-bit and 192^3 float), a sharp transfer function
(two narrow opacity spikes of 0.6) and a smooth one (a ramp over the whole range), in
384 x 384 and 512 x 512 windows, interleaved (timing.py):

  ours default:  vtkPreIntegratedVolumeMapper as constructed (automatic sampling);
  ours d=1:      ours at one sample per voxel (VTK's default sampling);
  VTK d=1:       vtkGPUVolumeRayCastMapper at its default, one sample per world unit
                 (= voxel here), no jitter.

Targets (issue 19): ours / VTK at equal sampling <= 0.7, ours at its default / VTK at
its default <= 1.0, with the better picture: the PSNR of ours at its default and of VTK
at its default against the float64 reference (384 x 384, the first view) in the same run.
"""
import scenes
import timing
from preintegration import reference as R
from preintegration import vtkPreIntegratedVolumeMapper

TITLE = "Dense volumes"
MAX_EQUAL = 0.7
MAX_DEFAULTS = 1.0
KEYS = ("dense128", "dense192", "dense256", "dense192f")


def quality(v, tf, size):
    """PSNR (dB) of ours at its default and VTK at its default against the reference."""
    scene = R.make_scene(v.image, timing.clone_property(v.props[tf]), (size, size),
                         azimuth=20, elevation=10)
    ref = R.reference_for(scene)
    ours = R.mapper_factory(vtkPreIntegratedVolumeMapper)
    rows = R.quality_rows(scene, [("ours", ours), ("vtk", R.gpu_raycast_factory(1.0))], ref)
    return rows[0]["psnr"], rows[1]["psnr"]


def run(args):
    keys = ("dense128",) if args.quick else KEYS
    sizes = (96,) if args.quick else (384, 512)
    rows = []
    for key in keys:
        v = scenes.dense(key)
        if args.quick:
            v = scenes.Volume(key, scenes.dense_volume(32), v.source, v.props["sharp"],
                              v.props["smooth"], 32, None)
        views = scenes.camera_path(v.image, args.frames)
        for tf in ("sharp", "smooth"):
            psnr = quality(v, tf, 64 if args.quick else 384)
            for size in sizes:
                specs = [timing.MapperSpec("pre", 0.0, "ours default"),
                         timing.MapperSpec("pre", 1.0, "ours d=1"),
                         timing.MapperSpec("gpu", 1.0, "VTK d=1")]
                print("%s, %s TF, %d x %d:" % (v.source, tf, size, size), flush=True)
                res = timing.interleaved(v.image, v.props[tf], specs, views, size, args.rounds,
                                         progress=lambda s: print(s, flush=True))
                ours = res["ours default"]
                rows.append((key, tf, size, ours["mapper"].GetEffectiveSampleDistance(),
                             ours["ms"], res["ours d=1"]["ms"], res["VTK d=1"]["ms"], psnr))
    return _report(args, rows)


def _report(args, rows):
    out = ["## %s" % TITLE, "", "%s." % args.machine, "",
           "`Testing/Benchmarks/run.py --only dense%s`: scenes.DENSE, median wall-clock "
           "ms/frame of %d frames x %d rounds, interleaved; PSNR against the float64 "
           "reference at 384 x 384 (the first view)." % (" --quick" if args.quick else "",
                                                         args.frames, args.rounds), "",
           "| scene | TF | window | ours default: d | ours default ms | ours d=1 ms | VTK d=1 "
           "ms | ours / VTK, d=1 | defaults: ours / VTK | PSNR ours / VTK (defaults), dB |",
           "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- |"]
    worst_eq = worst_def = 0.0
    for key, tf, size, d, dflt, eq, vtk_ms, (p_ours, p_vtk) in rows:
        worst_eq = max(worst_eq, eq / vtk_ms)
        worst_def = max(worst_def, dflt / vtk_ms)
        out.append("| %s | %s | %d | %.2f | %.1f | %.1f | %.1f | %.2f | %.2f | %.1f / %.1f |" % (
            key, tf, size, d, dflt, eq, vtk_ms, eq / vtk_ms, dflt / vtk_ms, p_ours, p_vtk))
    out += ["", "Worst ratio at equal sampling %.2f (target ≤ %.1f), at the defaults %.2f "
            "(target ≤ %.1f)." % (worst_eq, MAX_EQUAL, worst_def, MAX_DEFAULTS)]
    if args.quick:
        out.append("(--quick: a smoke test of a tiny scene; its times are not measurements.)")
    return "\n".join(out)
