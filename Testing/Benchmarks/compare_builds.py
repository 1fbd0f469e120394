#!/usr/bin/env python3
"""Frame times of two builds of the module on the same scenes, interleaved (a
development tool for refactorings: "no slowdown" is a ratio measured in one run).

usage: compare_builds.py BUILD_A BUILD_B [--scenes 128^3,256x256x225,256x256x280]
                         [--mappers pre:1,post:1] [--size 512] [--frames 7] [--runs 5]
                         [--record NAME [--title TEXT]]

Each run starts mapper_speed.py (this folder) once per build, A then B then A ...,
with PYTHONPATH at that build's python/ folder, so both builds see the same machine
load; a build is a CMake build tree (the folder holding python/preintegration). The
report gives, per scene and mapper, the median over runs of each run's median ms/frame
and B/A; --record NAME also writes it as the section NAME of RESULTS.md (run.py's
sections are left alone). Run under Xvfb (-noreset), e.g.
  xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" /usr/bin/python3 \
      Testing/Benchmarks/compare_builds.py ../before/build build
"""
import argparse
import os
import pathlib
import re
import statistics
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
LINE = re.compile(r"^(\S+)\s+median\s+([\d.]+)\s+min")


def one_run(build, scene, mappers, args):
    env = dict(os.environ, PYTHONPATH=os.path.join(os.path.abspath(build), "python"))
    cmd = [sys.executable, os.path.join(HERE, "mapper_speed.py"), "--scene", scene,
           "--mappers", mappers, "--size", str(args.size), "--frames", str(args.frames),
           "--rounds", "1"]
    out = subprocess.run(cmd, env=env, capture_output=True, text=True)
    if out.returncode != 0:
        sys.exit("%s failed with %s:\n%s" % (" ".join(cmd), build, out.stdout + out.stderr))
    return {m.group(1): float(m.group(2)) for m in map(LINE.match, out.stdout.splitlines()) if m}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("build_a")
    ap.add_argument("build_b")
    ap.add_argument("--scenes", default="128^3,256x256x225,256x256x280")
    ap.add_argument("--mappers", default="pre:1,post:1")
    ap.add_argument("--size", type=int, default=512)
    ap.add_argument("--frames", type=int, default=7)
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--record", default=None, help="write the table as this RESULTS.md section")
    ap.add_argument("--title", default="Two builds compared", help="the section's heading")
    args = ap.parse_args()
    print("A = %s\nB = %s" % (args.build_a, args.build_b))
    import run as report  # this folder's report writer: machine line and sections
    header = report.machine()
    rows = []
    for scene in args.scenes.split(","):
        times = {"A": {}, "B": {}}
        for run in range(args.runs):
            for key, build in (("A", args.build_a), ("B", args.build_b)):
                for label, ms in one_run(build, scene, args.mappers, args).items():
                    times[key].setdefault(label, []).append(ms)
            print("  %s run %d/%d done" % (scene, run + 1, args.runs), flush=True)
        for label in times["A"]:
            a = statistics.median(times["A"][label])
            b = statistics.median(times["B"][label])
            runs_a = " ".join("%.1f" % t for t in times["A"][label])
            runs_b = " ".join("%.1f" % t for t in times["B"][label])
            print("%-12s %-10s A %7.1f  B %7.1f ms/frame  B/A %.3f  (A runs %s; B runs %s)" % (
                scene, label, a, b, b / a, runs_a, runs_b), flush=True)
            rows.append("| %s | %s | %.1f | %.1f | %.3f | %s | %s |" % (
                scene, label, a, b, b / a, runs_a, runs_b))
    if args.record:
        text = "\n".join([
            "## %s" % args.title, "", header + ".", "",
            "`Testing/Benchmarks/compare_builds.py A B --scenes %s --mappers %s --size %d "
            "--frames %d --runs %d`: A = `%s`, B = `%s`; each run is one mapper_speed.py process "
            "per build, A then B; per run the median ms/frame of %d frames, then the median "
            "over runs." % (args.scenes, args.mappers, args.size, args.frames, args.runs,
                            args.build_a, args.build_b, args.frames), "",
            "| scene | mapper:d | A ms | B ms | B/A | A runs | B runs |",
            "| --- | --- | ---: | ---: | ---: | --- | --- |"] + rows)
        report.write_section(pathlib.Path(HERE) / "RESULTS.md", args.record, text)


if __name__ == "__main__":
    main()
