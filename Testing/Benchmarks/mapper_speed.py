#!/usr/bin/env python3
"""Interleaved frame times of a few mappers on one benchmark scene (a development tool;
bench_mapper.py is the report).

usage: mapper_speed.py [--scene 256x256x280|phantom256|dense192|...] [--tf sharp|smooth]
                       [--size 512] [--frames 7] [--rounds 2]
                       [--mappers gpu:1,post:1,pre:1,pre:1:SkipEmptySpace=0,fixed:1]

A mapper is kind:d[:Setting=value...]: kind gpu (vtkGPUVolumeRayCastMapper, no
auto-adjust, no jitter), fixed (vtkFixedPointVolumeRayCastMapper), post or pre (ours,
post-classification / pre-integrated) at sample distance / slice spacing d (world units
= voxels here); Settings are calls of our mapper's setters (ReuseBackSamples=0,
SkipEmptySpace=0, PromoteEightBitScalars=0, ...), except Float=1: the mapper renders a
float32 copy of the scalars (any kind; e.g. fixed:1:Float=1). Scenes: the keys of scenes.SIZES
(real data when present, else the phantom), or phantomN (the n^3 8-bit phantom, as the
mapper's first measurements used), or a dense scene (scenes.DENSE), or a dataset of
scenes.DATASETS at its own size (e.g. foot: ../shared/data/foot.mha, 256^3 8-bit). The camera turns 5 degrees per frame.
Run under Xvfb (-noreset) with PYTHONPATH holding the build's python/, Testing/Python
and Testing/Benchmarks (run.py sets the latter two itself; this script does too).
"""
import argparse
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path[:0] = [HERE, os.path.join(HERE, "..", "Python")]

import preint_reference as R  # noqa: E402
import scenes  # noqa: E402
import timing  # noqa: E402


def parse_mapper(text, image):
    parts = text.split(":")
    settings = {}
    for p in parts[2:]:
        k, v = p.split("=")
        settings[k] = int(v) if v.lstrip("-").isdigit() else float(v)
    floats = R.as_scalar_type(image, "float32") if settings.pop("Float", 0) else None
    return timing.MapperSpec(parts[0], float(parts[1]) if len(parts) > 1 else 1.0,
                             label=text, image=floats, **settings)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scene", default="256x256x280")
    ap.add_argument("--tf", default="sharp", choices=("sharp", "smooth"))
    ap.add_argument("--size", type=int, default=512)
    ap.add_argument("--frames", type=int, default=7)
    ap.add_argument("--rounds", type=int, default=2)
    ap.add_argument("--mappers", default="gpu:1,post:1,pre:1")
    args = ap.parse_args()
    if args.scene.startswith("phantom"):
        n = int(args.scene[len("phantom"):] or 256)
        image = R.phantom_volume((n, n, n))
        prop = (R.phantom_sharp_property if args.tf == "sharp" else R.phantom_smooth_property)(image)
        print("scene: %d^3 8-bit phantom, %s TF" % (n, args.tf))
    elif args.scene in scenes.DENSE:
        v = scenes.dense(args.scene)
        image, prop = v.image, v.props[args.tf]
        print("scene: %s, %s TF" % (v.source, args.tf))
    elif args.scene in scenes.DATASETS:
        v = scenes.load_dataset(args.scene)
        image, prop = v.image, v.props[args.tf]
        print("scene: %s, %s TF" % (v.source, args.tf))
    else:
        sizes = dict(scenes.SIZES, **scenes.QUICK_SIZES)
        v = scenes.load(args.scene, sizes[args.scene])
        image, prop = v.image, v.props[args.tf]
        print("scene: %s, %s, %s TF" % (args.scene, v.source, args.tf))
    specs = [parse_mapper(m, image) for m in args.mappers.split(",")]
    views = scenes.camera_path(image, args.frames)
    res = timing.interleaved(image, prop, specs, views, args.size, args.rounds,
                             progress=lambda s: print(s, flush=True))
    base = res[specs[0].label]
    for s in specs:
        r = res[s.label]
        extra = ""
        if r["slices"] is not None:
            extra = "  slices %d, skipped bricks %.0f %%" % (r["slices"], 100 * r["skipped"])
        print("%-34s median %7.1f  min %7.1f  CPU %7.1f ms/frame  %.3f x %s%s" % (
            s.label, r["ms"], r["min"], r["cpu"], r["ms"] / base["ms"], specs[0].label, extra))


if __name__ == "__main__":
    main()
