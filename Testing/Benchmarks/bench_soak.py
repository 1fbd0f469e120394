"""The soak (issue 19 part 4): memory bounded under any sequence of changes.

Runs Testing/Python/TestMapperSoak.py (the ctest test MapperSoak is its short variant, 300
frames) for --soak-frames frames (default 3000; warm-up 200, the canonical frame every
100) in one window, each frame after a random (seeded) combination of the changes a user
makes (transfer functions, shading, lights, blend and classification modes, sampling,
cropping, 0-6 clipping planes, window size, camera, inputs of other types and sizes,
brick and streaming budgets, early ray termination, empty-space skipping, back-sample
reuse), with the build's python/ on PYTHONPATH (so --build of an older build measures
it the same way). Reports the resident memory (VmRSS) after the warm-up, at the end and
at its most, its slope over the frames after the warm-up, the mapper's shader programs
(kept at most, compiled) and the test's verdict. --quick skips it (ctest runs the short
variant).
"""
import json
import os
import pathlib
import subprocess
import sys
import tempfile

TITLE = "Soak: memory under any sequence of changes"
HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent.parent


def run(args):
    if args.quick:
        return "## %s\n\nSkipped with --quick (ctest's MapperSoak is the short variant).\n" % TITLE
    frames = getattr(args, "soak_frames", 3000)
    warmup, every = min(200, frames // 3), max(frames // 30, 10)
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "soak.json")
        env = dict(os.environ, PYTHONPATH=os.pathsep.join(
            [str(pathlib.Path(args.build).resolve() / "python"), str(ROOT / "Testing" / "Python")]))
        cmd = [sys.executable, str(ROOT / "Testing" / "Python" / "TestMapperSoak.py"),
               "--frames", str(frames), "--warmup", str(warmup), "--every", str(every),
               "--json", out]
        proc = subprocess.run(cmd, env=env, capture_output=True, text=True)
        print(proc.stdout[-3000:], flush=True)
        if not os.path.exists(out):
            raise RuntimeError("the soak wrote no results:\n" + proc.stdout[-2000:] + proc.stderr[-2000:])
        with open(out) as f:
            r = json.load(f)
    peak = max(mb for _, mb in r["samples"] if _ > warmup)
    programs = ("%d kept at most, %d compiled" % (r["programs_peak"], r["compiles"])
                if r["compiles"] >= 0 else "not reported (this build keeps them in the window's cache)")
    lines = [
        "## %s" % TITLE, "",
        "`Testing/Benchmarks/run.py --only soak%s` (build `%s`), %s." % (
            "" if frames == 3000 else " --soak-frames %d" % frames,
            pathlib.Path(args.build).name, args.machine), "",
        "| frames | s | ms/frame | VmRSS at frame %d, MB | at the end | most after frame %d | "
        "slope after it, MB/frame | slab shader programs | canonical frame vs first | verdict |"
        % (warmup, warmup),
        "| ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- | --- | --- |",
        "| %d | %.0f | %.0f | %.0f | %.0f | %.0f | %.3f | %s | %s | %s |" % (
            frames, r["seconds"], 1000 * r["seconds"] / frames, r["baseline_mb"],
            r["rss_end_mb"], peak, r["slope_mb_per_frame"], programs,
            "identical" if all(p == float("inf") for p in r["canonical_psnr"])
            else "min %.1f dB" % min(r["canonical_psnr"]),
            "pass" if proc.returncode == 0 else "FAIL: " + "; ".join(r["failures"])[:300]),
        ""]
    return "\n".join(lines)
