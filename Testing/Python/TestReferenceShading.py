"""Validate the shaded float64 reference against VTK's vtkGPUVolumeRayCastMapper.

usage: TestReferenceShading.py SCENE TF [--sample-distance D] [--size N] [--n N]
                               [--offset-control] [--save]

SCENE is one of preint_reference.SHADED_SCENES (headlight in perspective and parallel
projection, a posed anisotropic volume, a vtkLightKit, positional lights, gradient
opacity with shading on and off), TF 'sharp' or 'smooth'. VTK renders at sample
distance D (default 0.05 voxel, must be <= 0.1; no jitter) float32 scalars with
refined transfer-function tables (as TestReferenceVsGPURayCast.py), and the
reference with the lighting model of the VTK running (R.vtk_lighting_model(): "vtk91"
for VTK 9.1, "vtk97" for the Phong formulas of 9.2 on, see shading.py) must agree:
> 45 dB PSNR (8-bit RGB) on sharp TFs, > 60 dB on smooth ones (where the reference and
VTK agree to 60-67 dB, so a modelled detail that is wrong shows).

Also checked:
* headlight scenes: "corrected" and the model give the same image (the headlight is the
  running VTK's in both);
* light kit and positional lights: the model and "corrected" differ by more than the
  validation bound (the switch is real); their PSNR (the size of VTK's mistakes)
  is printed;
* --offset-control: the reference with 1-voxel gradient offsets instead of VTK's
  n/(n-1) must fall below the bound (run on a small volume, where n/(n-1) matters).
"""
import argparse
import os
import sys
import time

import numpy as np
from vtkmodules.vtkCommonCore import vtkVersion

import preint_reference as R

BOUND = {"sharp": 45.0, "smooth": 60.0}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("scene", choices=sorted(R.SHADED_SCENES))
    ap.add_argument("tf", choices=("sharp", "smooth"))
    ap.add_argument("--sample-distance", type=float, default=0.05)
    ap.add_argument("--size", type=int, default=96)
    ap.add_argument("--n", type=int, default=48)
    ap.add_argument("--offset-control", action="store_true")
    ap.add_argument("--save", action="store_true", help="write PNGs to PREINTEGRATION_TEMP_DIR")
    args = ap.parse_args(argv)
    if not args.sample_distance <= 0.1:
        sys.exit("the validation needs a sample distance <= 0.1")
    bound = BOUND[args.tf]

    scene = R.shaded_scene(args.scene, args.tf, size=(args.size, args.size), n=args.n,
                           scalar_type="float32")
    print("%s: %s; %s TF; n %d; VTK sample distance %g" % (
        scene.name, R.SHADED_SCENES[args.scene], args.tf, args.n, args.sample_distance))
    lo, hi = scene.image.GetScalarRange()
    R.refine_vtk_tables(scene.property, (lo, hi))
    vtk_img, ms = R.render_with(R.gpu_raycast_factory(args.sample_distance), scene)

    model = R.vtk_lighting_model()
    t = time.perf_counter()
    ref_v = R.reference_for(scene, lighting=model)
    t_ref = time.perf_counter() - t
    ref_c = R.reference_for(scene, lighting="corrected")
    if float(ref_v.max()) < 0.1:
        sys.exit("the scene is empty: nothing to compare")
    print("VTK %s: lighting model %r" % (vtkVersion.GetVTKVersion(), model))
    rows = [{"label": "reference (%s) vs VTK" % model, "psnr": R.psnr(vtk_img, ref_v),
             "ssim": R.ssim(vtk_img, ref_v), "bound": "> %.0f" % bound},
            {"label": "reference (corrected) vs VTK", "psnr": R.psnr(vtk_img, ref_c),
             "ssim": R.ssim(vtk_img, ref_c), "bound": "-"},
            {"label": "%s vs corrected" % model, "psnr": R.psnr(ref_v, ref_c),
             "ssim": R.ssim(ref_v, ref_c), "bound": "-"}]
    failures = []
    if not rows[0]["psnr"] > bound:
        failures.append("%s reference vs VTK: %.2f dB <= %.0f" % (model, rows[0]["psnr"], bound))
    lights = scene.notes["lights"]
    if lights == "headlight":
        rows[2]["bound"] = "equal"
        if not np.array_equal(ref_v, ref_c):
            failures.append("the headlight differs between the two models")
    else:
        rows[2]["bound"] = "< %.0f" % bound
        if not rows[2]["psnr"] < bound:
            failures.append("%s and corrected agree (%.2f dB): the switch does nothing"
                            % (model, rows[2]["psnr"]))
    if args.offset_control:
        ref1 = R.reference_for(scene, lighting=model, gradient_offset=1.0)
        p1 = R.psnr(vtk_img, ref1)
        rows.append({"label": "control: 1-voxel gradient offsets vs VTK", "psnr": p1,
                     "ssim": R.ssim(vtk_img, ref1), "bound": "<= %.0f" % bound})
        if not p1 <= bound:
            failures.append("the 1-voxel offset control passes the bound (%.2f dB): the "
                            "check cannot see the n/(n-1) offset" % p1)
    print(R.format_table(rows, (("label", "%s"), ("psnr", "%.2f"), ("bound", "%s"),
                                ("ssim", "%.5f"))))
    print("VTK %.0f ms; reference %.1f s for %dx%d" % (ms, t_ref, args.size, args.size))
    if args.save:
        out = os.environ.get("PREINTEGRATION_TEMP_DIR", ".")
        os.makedirs(out, exist_ok=True)
        R.save_png(ref_v, os.path.join(out, "ReferenceShaded_%s.png" % scene.name))
        R.save_png(vtk_img, os.path.join(out, "GPURayCastShaded_%s.png" % scene.name))
    if failures:
        sys.exit("FAILED: " + "; ".join(failures))
    print("ok")


if __name__ == "__main__":
    main()
