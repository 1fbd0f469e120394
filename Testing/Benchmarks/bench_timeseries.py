"""Time series (issue 19): a new input every frame, a transfer function changed every frame.

Two volumes: the 192^3 16-bit dense field (scenes.DENSE) and the 256^3 8-bit CT-like
phantom (uploaded as 16-bit), sharp transfer functions, 384 x 384, the camera still. The
time steps are four vtkImageData made before timing (new arrays, same size and type,
as a 4D CT or a simulation's steps: the dense field moved by 0-3 voxels along x, the
phantom rolled by 0-3 voxels). Per mapper, in rounds: steady frames, frames each after
a change of the opacity function (its first spike's peak alternated 0.6 / 0.55: a new
table) and frames each with the next time step (SetInputData), frame by frame in the
order steady, new input, steady, TF change (so that each changed frame is compared with steady frames next to it
in time). Mappers: ours at its default, ours at one sample per voxel,
vtkGPUVolumeRayCastMapper at one sample per voxel (its default).

Targets: a new time step <= 1.10 of a steady frame, a transfer-function change <= 1.05
(VTK's ray caster: 1.01-1.09 and about 1.0).
"""
import statistics

import numpy as np
import vtk
from vtk.util import numpy_support

import preint_reference as R
import scenes
import timing

TITLE = "Time series"
MAX_INPUT = 1.10
MAX_TF = 1.05


def steps(image, count=4, make=None):
    """count time steps: make(s) for s < count, or the image rolled by s voxels along x."""
    if make is not None:
        return [make(s) for s in range(count)]
    dims = image.GetDimensions()
    a = numpy_support.vtk_to_numpy(image.GetPointData().GetScalars())
    vol = a.reshape(dims[2], dims[1], dims[0])
    out = []
    for s in range(count):
        im = vtk.vtkImageData()
        im.CopyStructure(image)
        im.GetPointData().SetScalars(numpy_support.numpy_to_vtk(
            np.ascontiguousarray(np.roll(vol, s, axis=2)).reshape(-1), deep=1))
        out.append(im)
    return out


def measure(bench, spec, series, views, rounds, frames):
    """Median ms of steady, TF-change and new-input frames."""
    vol = bench.show(spec)
    m = vol.GetMapper()
    m.SetInputData(series[0])
    scenes.set_view(bench.renderer, views[0])
    bench.frame()
    bench.frame()
    otf = vol.GetProperty().GetScalarOpacity()
    node = [0.0] * 4
    otf.GetNodeValue(1, node)
    peak = node[1]
    res = {"steady": [], "tf": [], "input": []}
    # Frame by frame: steady, new input, steady, TF change, ... so that each changed
    # frame has steady neighbours in time (the shared machine's speed drifts by more
    # than the 5-10 % measured over seconds).
    step = tf = 0
    for _ in range(rounds):
        for i in range(2 * frames):
            mode = ("steady", "input", "steady", "tf")[i % 4]
            if mode == "input":
                step += 1
                m.SetInputData(series[step % len(series)])
            elif mode == "tf":
                tf += 1
                node[1] = peak if tf % 2 else 0.55 / 0.6 * peak
                otf.SetNodeValue(1, node)
            res[mode].append(bench.frame()[0])
    node[1] = peak
    otf.SetNodeValue(1, node)
    return {k: 1e3 * statistics.median(v) for k, v in res.items()}


def run(args):
    n = 32 if args.quick else 256
    dense = scenes.dense("dense192")
    if args.quick:
        dense = scenes.Volume("dense", scenes.dense_volume(32), "dense smooth field 32^3",
                              dense.props["sharp"], dense.props["smooth"], 32, None)
    phantom = R.phantom_volume((n, n, n))
    nd = 32 if args.quick else 192
    cases = [(dense.source, dense.image, dense.props["sharp"],
              lambda s: scenes.dense_volume(nd, "uint16", shift=s)),
             ("CT-like phantom %d^3 (uint8)" % n, phantom, R.phantom_sharp_property(phantom),
              None)]
    size = 96 if args.quick else 384
    rows = []
    for name, image, prop, make in cases:
        series = steps(image, make=make)
        views = scenes.camera_path(image, 1, step=0.0)
        bench = timing.Bench(image, prop, size)
        for spec in (timing.MapperSpec("pre", 0.0, "ours default"),
                     timing.MapperSpec("pre", 1.0, "ours d=1"),
                     timing.MapperSpec("gpu", 1.0, "VTK d=1")):
            r = measure(bench, spec, series, views, args.rounds, args.frames)
            print("%s, %s: steady %.1f, TF %.1f, input %.1f ms" % (
                name, spec.label, r["steady"], r["tf"], r["input"]), flush=True)
            rows.append((name, spec.label, r))
    return _report(args, size, rows)


def _report(args, size, rows):
    out = ["## %s" % TITLE, "", "%s." % args.machine, "",
           "`Testing/Benchmarks/run.py --only timeseries%s`: %d x %d, median wall-clock "
           "ms/frame; per mapper %d rounds of %d frames in the order steady, new input, "
           "steady, TF change (%d steady frames, %d of each change in all)."
           % (" --quick" if args.quick else "", size, size, args.rounds, 2 * args.frames,
              args.rounds * args.frames, args.rounds * args.frames // 2), "",
           "| volume | mapper | steady ms | TF change ms | new input ms | TF / steady | "
           "input / steady |", "| --- | --- | ---: | ---: | ---: | ---: | ---: |"]
    worst_tf = worst_in = 0.0
    for name, label, r in rows:
        tf, inp = r["tf"] / r["steady"], r["input"] / r["steady"]
        if label.startswith("ours"):
            worst_tf, worst_in = max(worst_tf, tf), max(worst_in, inp)
        out.append("| %s | %s | %.1f | %.1f | %.1f | %.2f | %.2f |" % (
            name, label, r["steady"], r["tf"], r["input"], tf, inp))
    out += ["", "Ours, worst: a TF change %.2f of a steady frame (target ≤ %.2f), a new input "
            "%.2f (target ≤ %.2f)." % (worst_tf, MAX_TF, worst_in, MAX_INPUT)]
    if args.quick:
        out.append("(--quick: a smoke test of a tiny scene; its times are not measurements.)")
    return "\n".join(out)
