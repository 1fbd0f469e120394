#!/usr/bin/env python3
"""Runs the benchmarks (never part of ctest) and writes their sections of RESULTS.md.

Every Testing/Benchmarks/bench_<name>.py module is one benchmark: it defines TITLE and
run(args) -> markdown text. run.py replaces (or appends) the text between
"<!-- BEGIN <name> -->" and "<!-- END <name> -->" in RESULTS.md, so each benchmark owns
its section and leaves the others alone.

  Testing/Benchmarks/run.py [--build build] [--only NAME] [--runs 11]
                            [--frames 7] [--rounds 3] [--quick] [--no-write]

NAME: table, mapper, quality, termination, firstframe, slabs, bricks, multivolume, soak (repeatable;
soak: --soak-frames N, default 3000).
--quick (the ctest smoke test, label Benchmark): small synthetic scenes, few frames; it
writes build/bench/RESULTS-quick.md and its plot there, never RESULTS.md or docs/.

The machine is shared: run it when `uptime` shows a low load, and rerun when a section
says its numbers look noisy.
"""
import argparse
import datetime
import importlib
import os
import pathlib
import platform
import re
import subprocess
import sys

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent.parent


def machine():
    """One line: date, CPU model, cores, load average."""
    model, cpus = platform.processor() or "unknown CPU", os.cpu_count()
    try:
        out = subprocess.run(["lscpu"], capture_output=True, text=True, check=True).stdout
        fields = dict(line.split(":", 1) for line in out.splitlines() if ":" in line)
        model = fields.get("Model name", model).strip()
        cpus = fields.get("CPU(s)", cpus).strip()
    except (OSError, subprocess.CalledProcessError):
        pass
    load = ", ".join("%.2f" % x for x in os.getloadavg())
    date = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    try:
        commit = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short", "HEAD"],
                                capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        commit = "unknown"
    return "%s, %s, %s CPU(s), load average %s (1/5/15 min), commit %s" % (
        date, model, cpus, load, commit)


def write_section(path, name, text):
    begin, end = "<!-- BEGIN %s -->" % name, "<!-- END %s -->" % name
    block = "%s\n%s\n%s" % (begin, text.strip(), end)
    old = path.read_text() if path.exists() else "# Benchmark results\n\nWritten by `make bench` (Testing/Benchmarks/run.py).\n"
    pattern = re.compile(re.escape(begin) + r".*?" + re.escape(end), re.S)
    new = pattern.sub(lambda _: block, old) if pattern.search(old) else old.rstrip() + "\n\n" + block + "\n"
    path.write_text(new if new.endswith("\n") else new + "\n")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--build", default=str(ROOT / "build"), help="build directory")
    parser.add_argument("--only", action="append", help="run only these benchmarks")
    parser.add_argument("--runs", type=int, default=11, help="runs per measurement (>= 10)")
    parser.add_argument("--frames", type=int, default=7,
                        help="timed frames per mapper and round (after a warm-up)")
    parser.add_argument("--rounds", type=int, default=3, help="interleaved rounds")
    parser.add_argument("--quick", action="store_true",
                        help="smoke test: small scenes, few frames, output under the build")
    parser.add_argument("--no-write", action="store_true", help="print, do not write RESULTS.md")
    parser.add_argument("--soak-frames", type=int, default=3000, help="frames of the soak part")
    args = parser.parse_args(argv)
    args.machine = machine()
    if args.quick:
        args.frames, args.rounds, args.runs = min(args.frames, 2), 1, min(args.runs, 3)
        args.out_dir = pathlib.Path(args.build) / "bench"
        results = args.out_dir / "RESULTS-quick.md"
    else:
        args.out_dir = ROOT / "docs" / "images"
        results = HERE / "RESULTS.md"
    args.cache_dir = pathlib.Path(args.build) / "bench" / "cache"
    for d in (args.out_dir, args.cache_dir):
        d.mkdir(parents=True, exist_ok=True)
    sys.path[:0] = [str(HERE), str(ROOT / "Testing" / "Python")]
    names = sorted(p.stem[len("bench_"):] for p in HERE.glob("bench_*.py"))
    if args.only:
        names = [n for n in names if n in args.only]
    if not names:
        sys.exit("no benchmarks selected")
    status = 0
    for name in names:
        module = importlib.import_module("bench_" + name)
        print("== %s ==" % module.TITLE, flush=True)
        try:
            text = module.run(args)
        except RuntimeError as e:
            print("FAILED: %s" % e)
            status = 1
            continue
        print(text)
        if not args.no_write:
            write_section(results, name, text)
            print("(written to %s)" % results, flush=True)
    return status


if __name__ == "__main__":
    sys.exit(main())
