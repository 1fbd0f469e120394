#!/usr/bin/env python3
"""ParaView time-series benchmark (issue 19; not a test, not part of `make bench`): a
simulation's time steps played in pvbatch with ParaView's own "Volume" representation
and with "Pre-integrated Volume", both at their defaults, in one process, interleaved.
Needs the plugin (make paraview-plugin) and an X display (xvfb-run).

    xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" /usr/bin/python3 \\
        Testing/Benchmarks/paraview_timeseries.py [--n 192] [--steps 20] [--rounds 3] \\
        [--size 384] [--build build] [--no-write]

The volume: the dense smooth 16-bit field of the dense benchmarks (scenes.dense_volume,
every voxel in the functions' range, no empty space) moved by one voxel along x per
step, written as one .vti per step (uncompressed, appended raw); the sharp transfer
functions of scenes.dense (two narrow spikes of 0.6). Per representation: the median
frame drawing the step it has (steady), the median frame drawing a new step (its
upload and per-volume work; the read apart), the median read, and the playback rate
(one frame per step, read included). Writes the "paraview-timeseries" section of
RESULTS.md.
"""
import argparse
import json
import os
import pathlib
import statistics
import subprocess
import sys
import time

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent.parent
sys.path[:0] = [str(HERE), str(ROOT / "Testing" / "Python"), str(ROOT / "ParaView" / "Testing")]

import run as bench_run  # noqa: E402

NAMES = ["Volume", "Pre-integrated Volume"]


def write_steps(n, steps, out):
    import scenes
    files = []
    for s in range(steps):
        image = scenes.dense_volume(n, "uint16", shift=float(s))
        image.GetPointData().GetScalars().SetName("field")
        path = out / ("dense%d_%02d.vti" % (n, s))
        scenes.write_vti(image, path)
        files.append(str(path))
        print("\rwriting time steps: %d/%d" % (s + 1, steps), end="", flush=True)
    print(flush=True)
    return files


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--n", type=int, default=192)
    ap.add_argument("--steps", type=int, default=20)
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--size", type=int, default=384)
    ap.add_argument("--build", default=str(ROOT / "build"))
    ap.add_argument("--no-write", action="store_true")
    args = ap.parse_args()
    sys.path.insert(0, str(pathlib.Path(args.build) / "python"))  # the module's Python
    import pv_testing as T
    import scenes
    T.require_plugin()
    out = pathlib.Path(args.build) / "bench" / "paraview-timeseries"
    out.mkdir(parents=True, exist_ok=True)
    files = write_steps(args.n, args.steps, out)
    prop = scenes.dense("dense%d" % args.n if ("dense%d" % args.n) in scenes.DENSE else "dense192").props["sharp"]
    cfg = dict(T.tf_config(prop), files=files, array="field", size=[args.size, args.size],
               rounds=args.rounds, output=str(out / "play"))
    cfg_path = out / "config.json"
    cfg_path.write_text(json.dumps(cfg))
    env = dict(os.environ)
    env.pop("PYTHONPATH", None)
    cmd = [str(ROOT / "ParaView" / "pv-run"), "pvbatch", str(HERE / "pv_timeseries_render.py"),
           str(cfg_path)]
    print("pvbatch: %d steps x %d rounds x 2 representations ..." % (args.steps, args.rounds),
          flush=True)
    t0 = time.perf_counter()
    p = subprocess.run(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if p.returncode != 0:
        print(p.stdout[-4000:])
        raise RuntimeError("pvbatch failed")
    print("pvbatch: %.0f s" % (time.perf_counter() - t0), flush=True)
    res = json.loads(pathlib.Path(cfg["output"] + ".json").read_text())
    pictures = [T.read_png("%s-%d.png" % (cfg["output"], i)) for i in range(len(NAMES))]
    text = report(args, res, pictures)
    print(text)
    if not args.no_write:
        bench_run.write_section(HERE / "RESULTS.md", "paraview-timeseries", text)
    for f in files:
        os.remove(f)
    return 0


def report(args, res, pictures):
    ms = lambda v: 1e3 * statistics.median(v)  # noqa: E731
    lines = [
        "## ParaView: a time series in pvbatch (issue 19)", "",
        bench_run.machine() + "; llvmpipe (Mesa, software OpenGL), ParaView 5.11 (Debian 12).", "",
        "`xvfb-run -a -s \"-screen 0 1280x1024x24 -noreset\" /usr/bin/python3 "
        "Testing/Benchmarks/paraview_timeseries.py --n %d --steps %d --rounds %d --size %d`: "
        "the dense smooth field %d^3 uint16 (%.0f MB a step, moved one voxel a step, one .vti "
        "per step), two narrow opacity spikes of 0.6, %d x %d, both representations at their "
        "defaults in one pvbatch, interleaved per round. Frame: Render() and a one-pixel "
        "read-back; a step's frame is drawn after UpdatePipeline(t) (the read, timed apart). "
        "Medians of %d frames of each kind per representation." % (
            args.n, args.steps, args.rounds, args.size, args.n, args.n ** 3 * 2 / 2 ** 20,
            args.size, args.size, args.steps * args.rounds), "",
        "| representation | steady ms | new step ms | step / steady | read ms | playback fps (read included) |",
        "| --- | ---: | ---: | ---: | ---: | ---: |"]
    rows = {}
    for name in NAMES:
        r = res[name]
        steady, step, read = ms(r["steady"]), ms(r["step"]), ms(r["read"])
        rows[name] = (steady, step)
        lines.append("| %s | %.1f | %.1f | %.2f | %.1f | %.2f |" % (
            name, steady, step, step / steady, read, 1e3 / (step + read)))
    (vs, vn), (ps, pn) = rows[NAMES[0]], rows[NAMES[1]]
    lit = [float((p > 0).mean()) for p in pictures]
    lines += ["", "Pre-integrated / Volume: steady %.2f, a new step %.2f; a new step costs %+.0f %% "
              "of a steady frame with Pre-integrated Volume and %+.0f %% with Volume (lit "
              "pixels of the last step's picture: %.3f / %.3f)." % (
                  ps / vs, pn / vn, 100 * (pn / ps - 1), 100 * (vn / vs - 1), lit[1], lit[0])]
    return "\n".join(lines)


if __name__ == "__main__":
    sys.exit(main())
