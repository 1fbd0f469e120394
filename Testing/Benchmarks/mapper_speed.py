#!/usr/bin/env python3
"""Frame times of vtkPreIntegratedVolumeMapper against vtkGPUVolumeRayCastMapper.

usage: mapper_speed.py [--n 256] [--size 512] [--dtype uint8] [--tf sharp|smooth]
                       [--frames 15] [--rounds 2] [--mappers gpu,post,pre,...]

One CT-like phantom (preint_reference.phantom_volume) of n^3 voxels in a size x size
window, the camera turning 5 degrees per frame. Each mapper renders `frames` frames after
one warm-up frame; a frame is timed from Render() to a one-pixel read-back (which waits for
llvmpipe to finish). The rounds are interleaved (gpu, post, pre, gpu, post, pre, ...) so
that a busy machine hurts all alike; the minimum over frames is the least disturbed
figure, the median the typical one; the CPU time of the process (llvmpipe renders in its
threads) is the least sensitive to other processes. Mappers:
  gpu         vtkGPUVolumeRayCastMapper, sample distance 1 (voxel), no auto-adjust
  post, pre   ours, post-classification / pre-integrated, one slice per voxel
  pre-noreuse pre-integrated reading the volume twice per fragment
  pre-noskip  pre-integrated without empty-space skipping
  pre8        pre-integrated with 8-bit textures (PromoteEightBitScalarsOff)
Run under Xvfb with -noreset, with PYTHONPATH holding the build's python/ and Testing/Python.
"""
import argparse
import time

import numpy as np
import vtk

import preint_reference as R
from preintegration import vtkPreIntegratedVolumeMapper


def make_mapper(name):
    if name == "gpu":
        m = vtk.vtkGPUVolumeRayCastMapper()
        m.AutoAdjustSampleDistancesOff()
        m.SetSampleDistance(1.0)
        return m
    m = vtkPreIntegratedVolumeMapper()
    if name == "post":
        m.SetClassificationModeToPostClassification()
    elif name == "pre-noreuse":
        m.ReuseBackSamplesOff()
    elif name == "pre-noskip":
        m.SkipEmptySpaceOff()
    elif name == "pre8":
        m.PromoteEightBitScalarsOff()
    elif name != "pre":
        raise SystemExit("unknown mapper " + name)
    return m


KEEP = []  # VTK 9.1's GPU mapper misbehaves when destroyed after its window's Finalize


def run(name, image, prop, size, frames):
    mapper = make_mapper(name)
    mapper.SetInputData(image)
    volume = vtk.vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    renderer = vtk.vtkRenderer()
    renderer.AddVolume(volume)
    window = vtk.vtkRenderWindow()
    window.SetSize(size, size)
    window.SetMultiSamples(0)
    window.AddRenderer(renderer)
    renderer.ResetCamera()
    camera = renderer.GetActiveCamera()
    camera.Azimuth(20)
    camera.Elevation(10)
    pixel = vtk.vtkUnsignedCharArray()
    window.Render()
    window.GetPixelData(0, 0, 0, 0, 0, pixel, 0)
    times, cpu = [], []
    for _ in range(frames):
        camera.Azimuth(5)
        renderer.ResetCameraClippingRange()
        t0, c0 = time.perf_counter(), time.process_time()
        window.Render()
        window.GetPixelData(0, 0, 0, 0, 0, pixel, 0)
        times.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)
    KEEP.append((mapper, volume, renderer, window))
    extra = ""
    if isinstance(mapper, vtkPreIntegratedVolumeMapper):
        extra = "slices %d, skipped bricks %.0f %%, reuse %s" % (
            mapper.GetLastNumberOfSlices(), 100 * mapper.GetLastSkippedBrickFraction(),
            "yes" if mapper.GetLastReusedBackSamples() else "no")
    return 1e3 * np.min(times), 1e3 * np.median(times), 1e3 * np.median(cpu), extra


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=256)
    ap.add_argument("--size", type=int, default=512)
    ap.add_argument("--dtype", default="uint8", choices=("uint8", "uint16"))
    ap.add_argument("--tf", default="sharp", choices=("sharp", "smooth"))
    ap.add_argument("--frames", type=int, default=15)
    ap.add_argument("--rounds", type=int, default=2)
    ap.add_argument("--mappers", default="gpu,post,pre")
    args = ap.parse_args()
    image = R.phantom_volume((args.n,) * 3, dtype=args.dtype)
    prop = (R.phantom_sharp_property if args.tf == "sharp" else R.phantom_smooth_property)(image)
    names = args.mappers.split(",")
    best, bestCpu = {}, {}
    for r in range(args.rounds):
        for name in names:
            mn, med, cpu, extra = run(name, image, prop, args.size, args.frames)
            best[name] = min(best.get(name, 1e30), mn)
            bestCpu[name] = min(bestCpu.get(name, 1e30), cpu)
            print("round %d %-12s min %7.1f  median %7.1f ms/frame, CPU %7.1f ms/frame  %s"
                  % (r + 1, name, mn, med, cpu, extra), flush=True)
    print("best of rounds, min wall ms/frame: " +
          ", ".join("%s %.1f" % (k, v) for k, v in best.items()))
    print("best of rounds, median CPU ms/frame (all threads): " +
          ", ".join("%s %.1f" % (k, v) for k, v in bestCpu.items()))
    for a, b in (("pre", "post"), ("pre", "gpu"), ("post", "gpu")):
        if a in best and b in best:
            print("%s / %s = %.3f wall, %.3f CPU"
                  % (a, b, best[a] / best[b], bestCpu[a] / bestCpu[b]))


if __name__ == "__main__":
    main()
