#!/usr/bin/env python3
"""Where a gradient opacity on an opacity of 1 loses quality (a diagnostic, issue 17 part 6).

Renders the whole engine.mha (8-bit micro-CT) with ct_presets' "uCT-GO" (an opacity ramp
to exactly 1, a gradient opacity G <= 0.25), shaded and unshaded, and compares each frame
with VTK's GPU ray caster at 0.1 voxel on a float copy and with the float64 reference:
the mapper on the uint8 volume, on the float copy, without the 8-bit promotion, at 0.1
voxel pre-integrated and post-classified; VTK on the uint8 volume and at other sample
distances; the same preset with its plateau at 0.99 and 0.8 instead of 1, and without the
gradient opacity. The numbers, before and after the fix, are in docs/quality.md
("Gradient opacity on an opacity of 1").

usage: PYTHONPATH=build/python:Testing/Python xvfb-run -a -s "-screen 0 1280x1024x24" \
           /usr/bin/python3 Testing/Benchmarks/gradient_opacity_ablation.py [--size 128]
engine.mha from $PREINTEGRATION_DATA_DIR or <repo>/../shared/data (about 4 minutes).
"""
import argparse
import os
import sys

import vtk
from vtkmodules.vtkIOImage import vtkMetaImageReader

from preintegration import reference as R
from preintegration import vtkPreIntegratedVolumeMapper
import ct_presets


def load():
    repo = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    data = os.environ.get("PREINTEGRATION_DATA_DIR") or os.path.join(repo, "..", "shared",
                                                                     "data")
    path = os.path.join(data, "engine.mha")
    if not os.path.exists(path):
        sys.exit("engine.mha not found in %s (set PREINTEGRATION_DATA_DIR)" % data)
    reader = vtkMetaImageReader()
    reader.SetFileName(path)
    reader.Update()
    u8 = vtk.vtkImageData()
    u8.DeepCopy(reader.GetOutput())
    cast = vtk.vtkImageCast()
    cast.SetInputData(u8)
    cast.SetOutputScalarTypeToFloat()
    cast.Update()
    f32 = vtk.vtkImageData()
    f32.DeepCopy(cast.GetOutput())
    return u8, f32


def ours(**settings):
    return R.mapper_factory(vtkPreIntegratedVolumeMapper, AutoAdjustSampleDistances=False,
                            **settings)


def plateau(prop, a):
    f = prop.GetScalarOpacity()
    f.RemoveAllPoints()
    for x, y in ((0, 0), (60, 0), (100, a), (255, a)):
        f.AddPoint(x, y)
    return prop


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--size", type=int, default=128)
    args = ap.parse_args()
    u8, f32 = load()
    for shade in (True, False):
        prop = ct_presets.micro_ct_property("uCT-GO", shade)

        def scene(image, p=prop):
            return R.make_scene(image, p, size=(args.size, args.size), azimuth=30,
                                elevation=20)
        fine_scene = scene(f32)
        fine = R.render_with(R.gpu_raycast_factory(0.1), fine_scene)[0]
        ref = R.reference_for(fine_scene)
        rows = [
            ("ours uint8, defaults", ours(), u8),
            ("ours float copy, defaults", ours(), f32),
            ("ours uint8, PromoteEightBitScalars off", ours(PromoteEightBitScalars=0), u8),
            ("ours uint8, pre-integrated d = 0.1", ours(SampleDistance=0.1), u8),
            ("ours uint8, post-classification d = 0.1",
             ours(ClassificationModeToPostClassification=None, SampleDistance=0.1), u8),
            ("VTK uint8 d = 0.1", R.gpu_raycast_factory(0.1), u8),
            ("VTK float d = 0.05", R.gpu_raycast_factory(0.05), f32),
            ("VTK float d = 0.025", R.gpu_raycast_factory(0.025), f32),
            ("VTK float d = 0.5", R.gpu_raycast_factory(0.5), f32),
        ]
        print("%s: PSNR in dB against VTK at 0.1 voxel (float copy) / the reference"
              % ("shaded" if shade else "unshaded"))
        print("  %-44s %6.2f / -" % ("the reference", R.psnr(fine, ref)))
        for label, factory, image in rows:
            img = R.render_with(factory, scene(image))[0]
            print("  %-44s %6.2f / %.2f" % (label, R.psnr(img, fine), R.psnr(img, ref)),
                  flush=True)
        for a in (0.99, 0.8):
            p = plateau(ct_presets.micro_ct_property("uCT-GO", shade), a)
            s = scene(f32, p)
            vtk_fine = R.render_with(R.gpu_raycast_factory(0.1), s)[0]
            img = R.render_with(ours(), scene(u8, p))[0]
            print("  %-44s %6.2f / %.2f" % ("ours, the plateau at %g" % a,
                                            R.psnr(img, vtk_fine),
                                            R.psnr(img, R.reference_for(s))), flush=True)
        p = ct_presets.micro_ct_property("uCT-GO", shade, False)
        vtk_fine = R.render_with(R.gpu_raycast_factory(0.1), scene(f32, p))[0]
        img = R.render_with(ours(), scene(u8, p))[0]
        print("  %-44s %6.2f / -" % ("ours, no gradient opacity", R.psnr(img, vtk_fine)))


if __name__ == "__main__":
    main()
