"""Validate the float64 reference against VTK's own vtkGPUVolumeRayCastMapper.

usage: TestReferenceVsGPURayCast.py SCENE TF [--sample-distance D] [--size N] [--save]

SCENE is one of preint_reference.STANDARD_SCENES, TF 'sharp' or 'smooth'. VTK renders
at sample distance D (default 0.05; no jitter, no auto-adjust) and is compared with:

1. the exact reference, VTK's 1D tables refined (refine_vtk_tables: one redundant
   transfer-function node makes VTK sample its tables 8192 times): must be > 50 dB.
   This is the validation of the reference: VTK at its most accurate agrees with it.
2. the reference that evaluates the transfer functions as VTK's default 1D textures do
   (emulate_vtk_tables), VTK with its default tables: must be > 54 dB. This checks
   the explanation of what remains between VTK as shipped and the exact model.
3. the exact reference, VTK with its default tables: reported, and must be > 45 dB
   (VTK's texel-centre stretch of the transfer functions costs sharp TFs a few dB).

8-bit phantoms are rendered from float32 copies of the same values: llvmpipe filters
8-bit textures only to whole scalar units, which no reference can match (README).
"""
import argparse
import os
import sys
import time

import numpy as np

import preint_reference as R

BOUND_REFINED = 50.0
BOUND_EMULATED = 54.0
BOUND_DEFAULT = 45.0


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("scene", choices=sorted(R.STANDARD_SCENES))
    ap.add_argument("tf", choices=("sharp", "smooth"))
    ap.add_argument("--sample-distance", type=float, default=0.05)
    ap.add_argument("--size", type=int, default=128)
    ap.add_argument("--save", action="store_true", help="write PNGs to PREINTEGRATION_TEMP_DIR")
    args = ap.parse_args(argv)
    if not args.sample_distance <= 0.1:
        sys.exit("the validation needs a sample distance <= 0.1")

    cast = None if args.scene in ("rt", "uint16") else "float32"
    scene = R.standard_scene(args.scene, args.tf, size=(args.size, args.size), scalar_type=cast)
    print("%s: %s; %s TF; VTK sample distance %g" % (
        scene.name, R.STANDARD_SCENES[args.scene], args.tf, args.sample_distance))

    t = time.perf_counter()
    exact = R.reference_for(scene)
    t_exact = time.perf_counter() - t
    emulated = R.reference_for(scene, emulate_vtk_tables=True)
    if float(exact.max()) < 0.1:
        sys.exit("the scene is empty: nothing to compare")

    vtk_default, ms_default = R.render_with(R.gpu_raycast_factory(args.sample_distance), scene)
    lo, hi = scene.image.GetScalarRange()
    before = R.TransferTables(scene.property, (lo, hi)).f
    R.refine_vtk_tables(scene.property, (lo, hi))
    # The redundant node must not change the model.
    drift = float(np.abs(R.TransferTables(scene.property, (lo, hi)).f - before).max())
    vtk_refined, ms_refined = R.render_with(R.gpu_raycast_factory(args.sample_distance), scene)

    rows = [
        {"label": "exact reference vs VTK, refined tables", "psnr": R.psnr(vtk_refined, exact),
         "ssim": R.ssim(vtk_refined, exact), "ms": ms_refined, "bound": BOUND_REFINED},
        {"label": "VTK-table reference vs VTK, default tables", "psnr": R.psnr(vtk_default, emulated),
         "ssim": R.ssim(vtk_default, emulated), "ms": ms_default, "bound": BOUND_EMULATED},
        {"label": "exact reference vs VTK, default tables", "psnr": R.psnr(vtk_default, exact),
         "ssim": R.ssim(vtk_default, exact), "ms": ms_default, "bound": BOUND_DEFAULT},
    ]
    print(R.format_table(rows, (("label", "%s"), ("psnr", "%.2f"), ("bound", "> %.0f"),
                                ("ssim", "%.5f"), ("ms", "%.0f"))))
    print("reference: %.1f s for %dx%d; exact vs VTK-table reference %.2f dB" % (
        t_exact, scene.size[0], scene.size[1], R.psnr(exact, emulated)))

    if args.save:
        out = os.environ.get("PREINTEGRATION_TEMP_DIR", ".")
        os.makedirs(out, exist_ok=True)
        R.save_png(exact, os.path.join(out, "Reference_%s.png" % scene.name))
        R.save_png(vtk_refined, os.path.join(out, "GPURayCast_%s.png" % scene.name))

    failures = ["%s: %.2f dB <= %.0f dB" % (r["label"], r["psnr"], r["bound"])
                for r in rows if not r["psnr"] > r["bound"]]
    if not drift < 1e-9:
        failures.append("the redundant TF node changed the transfer functions (by %g)" % drift)
    if failures:
        sys.exit("FAILED: " + "; ".join(failures))
    print("ok")


if __name__ == "__main__":
    main()
