#!/usr/bin/env python3
"""Frame times of the same mappers through two window systems, interleaved (a development
tool: does headless rendering through OSMesa cost anything against Xvfb + GLX?).

usage: compare_window_systems.py --a NAME:SYSTEM:PYTHONPATH --b NAME:SYSTEM:PYTHONPATH
                                 [--scene 256x256x280] [--mappers gpu:1,post:1,pre:1]
                                 [--size 512] [--frames 7] [--rounds 2] [--runs 3]

SYSTEM is xvfb (the process under `xvfb-run -a -s "-screen 0 1280x1024x24 -noreset"`,
VTK's X window: GLX on Mesa) or osmesa (DISPLAY unset and
VTK_DEFAULT_OPENGL_WINDOW=vtkOSOpenGLRenderWindow: VTK's OSMesa window); PYTHONPATH
holds the module's python/ folder and, for a VTK that is not the system's, that VTK's
site-packages. Each run starts mapper_speed.py (this folder) once per configuration, A
then B, A, B, ... (--runs of each), under `nice -n 19`, so that both see the same machine
load; a probe first prints each configuration's VTK version, render window class and
OpenGL renderer. The report gives, per mapper, the median over runs of each run's median
wall ms/frame, of its fastest frame (min: the least disturbed by other processes on a
shared machine) and of its median CPU ms/frame (every llvmpipe thread), each with B/A,
and every run's median with the load average before it. Run it from the repository root.
"""
import argparse
import os
import re
import statistics
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
LINE = re.compile(r"^(\S+)\s+median\s+([\d.]+)\s+min\s+([\d.]+)\s+CPU\s+([\d.]+)")
XVFB = ["xvfb-run", "-a", "-s", "-screen 0 1280x1024x24 -noreset"]
PROBE = ("import vtk; w = vtk.vtkRenderWindow(); w.OffScreenRenderingOn(); w.Render(); "
         "c = [l for l in w.ReportCapabilities().splitlines() if 'renderer string' in l]; "
         "print(vtk.vtkVersion.GetVTKVersion(), w.GetClassName(), "
         "c[0].split(':', 1)[1].strip() if c else '?')")


class Config:
    def __init__(self, text):
        self.name, self.system, self.pythonpath = text.split(":", 2)
        if self.system not in ("xvfb", "osmesa"):
            sys.exit("SYSTEM must be xvfb or osmesa, not %r" % self.system)

    def command(self, args):
        env = dict(os.environ, PYTHONPATH=self.pythonpath)
        prefix = ["nice", "-n", "19"]
        if self.system == "xvfb":
            prefix = XVFB + prefix
        else:
            env.pop("DISPLAY", None)
            env["VTK_DEFAULT_OPENGL_WINDOW"] = "vtkOSOpenGLRenderWindow"
        return prefix + [sys.executable] + args, env

    def run(self, args):
        cmd, env = self.command(args)
        out = subprocess.run(cmd, env=env, capture_output=True, text=True)
        if out.returncode != 0:
            sys.exit("%s (%s) failed:\n%s" % (" ".join(cmd), self.name, out.stdout + out.stderr))
        return out.stdout


def load():
    with open("/proc/loadavg") as f:
        return " ".join(f.read().split()[:3])


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--a", required=True, type=Config)
    ap.add_argument("--b", required=True, type=Config)
    ap.add_argument("--scene", default="256x256x280")
    ap.add_argument("--mappers", default="gpu:1,post:1,pre:1")
    ap.add_argument("--size", type=int, default=512)
    ap.add_argument("--frames", type=int, default=7)
    ap.add_argument("--rounds", type=int, default=2)
    ap.add_argument("--runs", type=int, default=3)
    args = ap.parse_args()
    configs = (("A", args.a), ("B", args.b))
    for key, c in configs:
        print("%s = %s (%s): %s" % (key, c.name, c.system, c.run(["-c", PROBE]).strip()),
              flush=True)
    speed = [os.path.join(HERE, "mapper_speed.py"), "--scene", args.scene, "--mappers",
             args.mappers, "--size", str(args.size), "--frames", str(args.frames),
             "--rounds", str(args.rounds)]
    wall = {k: {} for k, _ in configs}
    best = {k: {} for k, _ in configs}
    cpu = {k: {} for k, _ in configs}
    for run in range(args.runs):
        for key, c in configs:
            before = load()
            for line in c.run(speed).splitlines():
                m = LINE.match(line)
                if m:
                    wall[key].setdefault(m.group(1), []).append(float(m.group(2)))
                    best[key].setdefault(m.group(1), []).append(float(m.group(3)))
                    cpu[key].setdefault(m.group(1), []).append(float(m.group(4)))
            print("run %d %s (load %s): %s" % (run + 1, key, before, "  ".join(
                "%s %.1f" % (label, times[-1]) for label, times in wall[key].items())),
                flush=True)
    print("\n| mapper:d | A ms | B ms | B/A | A min | B min | B/A min | A CPU | B CPU | B/A CPU "
          "| A runs | B runs |")
    print("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- | --- |")
    for label in wall["A"]:
        row = [label]
        for table in (wall, best, cpu):
            a, b = statistics.median(table["A"][label]), statistics.median(table["B"][label])
            row += ["%.1f" % a, "%.1f" % b, "%.3f" % (b / a)]
        row += [" ".join("%.1f" % t for t in wall[k][label]) for k in ("A", "B")]
        print("| " + " | ".join(row) + " |")


if __name__ == "__main__":
    main()
