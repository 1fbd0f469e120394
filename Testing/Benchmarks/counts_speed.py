#!/usr/bin/env python3
"""Frame times of two builds on scenes whose shader variants depend on a count: clipping
planes (1 and 6), iso-values (3, shaded) and scene lights (5, shaded), interleaved (a
development tool, like compare_builds.py). Issue 19 part 4 measured with it what passing
those counts as uniforms (below fixed maxima) instead of defines would cost: too much.

usage: counts_speed.py BUILD_A BUILD_B [--runs 5] [--frames 9] [--size 256]

Each run starts this script once per build (A, B, A, ...) with PYTHONPATH at that
build's python/ folder; a child renders the 128^3 8-bit phantom (sharp TF) in each case,
one warm-up frame, then --frames frames turning the camera, and prints its median
ms/frame per case, wall clock and process CPU time (every llvmpipe thread: on a loaded
machine the steadier one). The report is the median over runs and B/A. Run under Xvfb
(-noreset).
"""
import argparse
import os
import statistics
import subprocess
import sys
import time

CASES = ["clip1", "clip6", "iso3", "lights5"]


def child(frames, size):
    import numpy as np
    import vtk
    from preintegration import reference as R
    from preintegration import vtkPreIntegratedVolumeMapper
    img = R.phantom_volume((128, 128, 128), "uint8")
    for case in CASES:
        win = vtk.vtkRenderWindow()
        win.SetSize(size, size)
        win.SetMultiSamples(0)
        ren = vtk.vtkRenderer()
        win.AddRenderer(ren)
        m = vtkPreIntegratedVolumeMapper()
        m.AutoAdjustSampleDistancesOff()
        m.SetInputData(img)
        prop = R.phantom_sharp_property(img)
        vol = vtk.vtkVolume()
        vol.SetMapper(m)
        vol.SetProperty(prop)
        ren.AddVolume(vol)
        if case.startswith("clip"):
            planes = vtk.vtkPlaneCollection()
            for i in range(int(case[4:])):
                p = vtk.vtkPlane()
                p.SetOrigin(64 - 20 * np.cos(i), 64, 64 - 20 * np.sin(i))
                p.SetNormal(np.cos(i), 0.2, np.sin(i))
                planes.AddItem(p)
            m.SetClippingPlanes(planes)
        elif case == "iso3":
            m.SetBlendModeToIsoSurface()
            prop.ShadeOn()
            iso = prop.GetIsoSurfaceValues()
            for i, v in enumerate((90.0, 130.0, 200.0)):
                iso.SetValue(i, v)
        else:
            prop.ShadeOn()
            for i in range(5):
                light = vtk.vtkLight()
                light.SetLightTypeToSceneLight()
                light.SetPosition(300 * np.cos(i), 300 * np.sin(i), 200)
                light.SetFocalPoint(64, 64, 64)
                light.SetIntensity(0.4)
                ren.AddLight(light)
        ren.ResetCamera()
        win.Render()
        wall, cpu = [], []
        for _ in range(frames):
            ren.GetActiveCamera().Azimuth(360.0 / frames)
            t0, c0 = time.perf_counter(), time.process_time()
            win.Render()
            wall.append(1000 * (time.perf_counter() - t0))
            cpu.append(1000 * (time.process_time() - c0))
        print("%s %.2f %.2f" % (case, statistics.median(wall), statistics.median(cpu)),
              flush=True)
        win.Finalize()


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("build_a", nargs="?")
    ap.add_argument("build_b", nargs="?")
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--frames", type=int, default=9)
    ap.add_argument("--size", type=int, default=256)
    ap.add_argument("--child", action="store_true", help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.child:
        return child(args.frames, args.size)
    times = {"A": {c: [] for c in CASES}, "B": {c: [] for c in CASES}}
    cpus = {"A": {c: [] for c in CASES}, "B": {c: [] for c in CASES}}
    for run in range(args.runs):
        for key, build in (("A", args.build_a), ("B", args.build_b)):
            env = dict(os.environ, PYTHONPATH=os.path.join(os.path.abspath(build), "python"))
            out = subprocess.run([sys.executable, os.path.abspath(__file__), "--child",
                                  "--frames", str(args.frames), "--size", str(args.size)],
                                 env=env, capture_output=True, text=True, check=True).stdout
            for line in out.splitlines():
                case, ms, cpu = line.split()
                times[key][case].append(float(ms))
                cpus[key][case].append(float(cpu))
        print("  run %d/%d done" % (run + 1, args.runs), flush=True)
    print("A = %s\nB = %s" % (args.build_a, args.build_b))
    for c in CASES:
        a, b = statistics.median(times["A"][c]), statistics.median(times["B"][c])
        print("%-8s A %7.1f  B %7.1f ms/frame  B/A %.3f  (A %s; B %s)" % (
            c, a, b, b / a, " ".join("%.1f" % t for t in times["A"][c]),
            " ".join("%.1f" % t for t in times["B"][c])))
    print("process CPU time (all llvmpipe threads; less hit by other processes' load):")
    for c in CASES:
        a, b = statistics.median(cpus["A"][c]), statistics.median(cpus["B"][c])
        print("%-8s A %7.1f  B %7.1f ms/frame  B/A %.3f" % (c, a, b, b / a))


if __name__ == "__main__":
    sys.exit(main())
