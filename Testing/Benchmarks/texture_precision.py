#!/usr/bin/env python3
"""How the GPU's texture filtering of the scalar type limits quality (a diagnostic).

Renders the 8-bit 'rotated' phantom scene (sharp TF) with vtkGPUVolumeRayCastMapper at
sample distance 0.05 (its tables refined, see preint_reference.refine_vtk_tables) from
three uploads of the same values: uint8 (an R8 texture), float32 (R32F), and uint16
holding v*257 with the TF scaled to match (R16: the same normalised values). On Mesa
llvmpipe an R8 texture is filtered only to whole scalar units, which caps the PSNR of
sharp transfer functions; a mapper that wants sub-unit scalars from 8-bit data should
upload it as 16-bit (v*257) or float.

usage: xvfb-run -a -s "-screen 0 1280x1024x24" /usr/bin/python3 \
           Testing/Benchmarks/texture_precision.py [--size 128]
(PYTHONPATH must include Testing/Python.)
"""
import argparse
import os
import sys

import numpy as np
import vtk
from vtk.util import numpy_support

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Python"))
import preint_reference as R  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--size", type=int, default=128)
    ap.add_argument("--sample-distance", type=float, default=0.05)
    args = ap.parse_args()
    rows = []
    for mode in ("uint8 (R8)", "float32 (R32F)", "uint16 = 257 v (R16)"):
        sc = R.standard_scene("rotated", "sharp", size=(args.size, args.size))
        if mode.startswith("float32"):
            sc.image = R.as_scalar_type(sc.image, "float32")
        elif mode.startswith("uint16"):
            v = numpy_support.vtk_to_numpy(sc.image.GetPointData().GetScalars())
            img = vtk.vtkImageData()
            img.CopyStructure(sc.image)
            img.GetPointData().SetScalars(
                numpy_support.numpy_to_vtk(v.astype(np.uint16) * 257, deep=1))
            sc.image = img
            L, top = R.PHANTOM_LEVELS, 255.0 * 257
            prop = R.sharp_property([(0.2 * top, 0.25, (0.9, 0.55, 0.4)),
                                     (L["organ"] * top, 0.4, (0.8, 0.25, 0.2)),
                                     (0.7 * top, 0.8, (1.0, 1.0, 0.85))], 2.0 * 257)
            sc.volume.SetProperty(prop)
            sc.property = prop
        ref = R.reference_for(sc)
        R.refine_vtk_tables(sc.property, sc.image.GetScalarRange())
        img, ms = R.render_with(R.gpu_raycast_factory(args.sample_distance), sc)
        rows.append({"label": mode, "psnr": R.psnr(img, ref), "ssim": R.ssim(img, ref), "ms": ms})
    print(R.format_table(rows, title="vtkGPUVolumeRayCastMapper d=%g vs reference, rotated-sharp, "
                         "%dx%d, by upload type" % (args.sample_distance, args.size, args.size)))


if __name__ == "__main__":
    main()
