#!/usr/bin/env python3
"""ParaView scale benchmark (not a test, not part of `make bench`): one big volume with
"Pre-integrated Volume" in pvbatch at 1, 2, 4 ranks (mpirun; the .vti is read one piece
per rank). Needs the plugin (make paraview-plugin) and an X display (xvfb-run).

    xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" /usr/bin/python3 \\
        Testing/Benchmarks/paraview_scale.py [--n 512] [--ranks 1 2 4] [--frames 5] \\
        [--size 512] [--build build] [--no-write]

Per rank count: read time, first frame, median frame time (rank 0's Render(), i.e. the
composited frame), peak RSS of every rank (/usr/bin/time; llvmpipe's textures are host
memory, so this is the rank's whole footprint), and PSNR of the image against the
1-rank one. Writes the "paraview" section of RESULTS.md (run.py's format).
"""
import argparse
import json
import os
import pathlib
import re
import statistics
import subprocess
import sys
import time

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent.parent
sys.path[:0] = [str(HERE), str(ROOT / "Testing" / "Python"), str(ROOT / "ParaView" / "Testing")]

import run as bench_run  # noqa: E402


def volume(n, path):
    import scenes
    from preintegration import reference as R
    t0 = time.perf_counter()
    image = R.phantom_volume((n, n, n), dtype="uint16")
    prop = R.phantom_sharp_property(image)
    scenes.write_vti(image, path)
    print("volume %d^3 uint16: %.1f s" % (n, time.perf_counter() - t0), flush=True)
    return image, prop


def run_ranks(ranks, cfg_path):
    env = dict(os.environ)
    env.pop("PYTHONPATH", None)
    timed = ["/usr/bin/time", "-f", "PEAKRSS %M"]
    cmd = [str(ROOT / "ParaView" / "pv-run")] + (["mpirun", "-np", str(ranks)] if ranks > 1 else [])
    cmd += timed + ["pvbatch", str(HERE / "pv_scale_render.py"), str(cfg_path)]
    t0 = time.perf_counter()
    p = subprocess.run(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    wall = time.perf_counter() - t0
    if p.returncode != 0:
        print(p.stdout[-4000:])
        raise RuntimeError("pvbatch at %d ranks failed" % ranks)
    rss = sorted(int(m) / 1024.0 for m in re.findall(r"PEAKRSS (\d+)", p.stdout))
    return rss, wall


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--n", type=int, default=512)
    ap.add_argument("--ranks", type=int, nargs="+", default=[1, 2, 4])
    ap.add_argument("--frames", type=int, default=5)
    ap.add_argument("--size", type=int, default=512)
    ap.add_argument("--build", default=str(ROOT / "build"))
    ap.add_argument("--no-write", action="store_true")
    args = ap.parse_args()
    from preintegration import reference as R
    import pv_testing as T
    T.require_plugin()
    out = pathlib.Path(args.build) / "bench" / "paraview"
    out.mkdir(parents=True, exist_ok=True)
    vti = out / ("phantom%d.vti" % args.n)
    image, prop = volume(args.n, vti)
    base = dict(T.tf_config(prop), volume=str(vti), array=image.GetPointData().GetScalars().GetName(),
                size=[args.size, args.size], frames=args.frames)
    del image
    rows, first = [], None
    for ranks in args.ranks:
        cfg = dict(base, output=str(out / ("np%d" % ranks)))
        cfg_path = out / ("np%d-config.json" % ranks)
        cfg_path.write_text(json.dumps(cfg))
        rss, wall = run_ranks(ranks, cfg_path)
        res = json.loads(pathlib.Path(cfg["output"] + ".json").read_text())
        picture = T.read_png(cfg["output"] + ".png")
        if first is None:
            first = picture
        p = R.psnr(picture, first) if ranks != args.ranks[0] else float("inf")
        row = dict(ranks=ranks, read=res["read_s"], first=res["first_s"],
                   median=statistics.median(res["frames_s"]), frames=res["frames_s"], rss=rss,
                   wall=wall, psnr=p, slices=res["slices_rank0"], lit=float((picture > 0).mean()))
        print(json.dumps(row), flush=True)
        rows.append(row)
    text = report(args, rows)
    print(text)
    if not args.no_write:
        bench_run.write_section(HERE / "RESULTS.md", "paraview", text)
    return 0


def report(args, rows):
    lines = [
        "## ParaView: pvbatch at 1, 2, 4 ranks (issue 10)", "",
        bench_run.machine() + "; llvmpipe (Mesa, software OpenGL), ParaView 5.11 (Debian 12).", "",
        "`xvfb-run -a -s \"-screen 0 1280x1024x24 -noreset\" /usr/bin/python3 "
        "Testing/Benchmarks/paraview_scale.py --n %d --frames %d --size %d`: the phantom %d^3 "
        "uint16 (%.0f MB), its sharp transfer function, \"Pre-integrated Volume\" defaults "
        "(one slice per voxel), %d x %d image, camera turning 1 degree a frame; "
        "`mpirun -np N pvbatch`, the .vti read one piece per rank. Frame: rank 0's Render() and a one-pixel "
        "read-back (all ranks draw, IceT composites in visibility order). RSS: peak resident memory of each "
        "rank (llvmpipe textures included). PSNR: against the %d-rank image." % (
            args.n, args.frames, args.size, args.n, args.n ** 3 * 2 / 2 ** 20, args.size,
            args.size, rows[0]["ranks"]), "",
        "| ranks | read s | first frame s | median frame s (min..max) | slices on rank 0 | peak RSS per rank MB | PSNR dB |",
        "| ---: | ---: | ---: | ---: | ---: | ---: | ---: |"]
    for r in rows:
        lines.append("| %d | %.2f | %.2f | %.2f (%.2f..%.2f) | %d | %s | %s |" % (
            r["ranks"], r["read"], r["first"], r["median"], min(r["frames"]), max(r["frames"]),
            r["slices"], " / ".join("%.0f" % m for m in r["rss"]),
            "-" if r["psnr"] == float("inf") else "%.2f" % r["psnr"]))
    return "\n".join(lines)


if __name__ == "__main__":
    sys.exit(main())
