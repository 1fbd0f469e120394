"""PSNR of vtkGPUVolumeRayCastMapper against the reference as its sample distance shrinks.

usage: TestQualitySweep.py [--scene rt] [--tf sharp] [--size 160] [--n 64]
                           [--distances 2,1,0.5,0.25,0.1] [--cast float32] [--frames 1]

Checks the harness (render_with / reference_for / quality_rows / format_table) that
the mapper's quality tests and the benchmarks use, and prints the table. Asserts that
the quality rises monotonically as the sample distance shrinks, that a coarse
distance shows its artefacts on the sharp TF (< 30 dB at 2 voxels) and that the
finest reaches > 45 dB.
"""
import argparse
import sys

import preint_reference as R


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scene", default="rt", choices=sorted(R.STANDARD_SCENES))
    ap.add_argument("--tf", default="sharp", choices=("sharp", "smooth"))
    ap.add_argument("--size", type=int, default=160)
    ap.add_argument("--n", type=int, default=64)
    ap.add_argument("--distances", default="2,1,0.5,0.25,0.1")
    ap.add_argument("--cast", default=None, help="cast the scalars (e.g. float32)")
    ap.add_argument("--frames", type=int, default=1, help="renders per mapper for the timing")
    ap.add_argument("--no-check", action="store_true", help="only print the table")
    args = ap.parse_args(argv)

    scene = R.standard_scene(args.scene, args.tf, size=(args.size, args.size), n=args.n,
                             scalar_type=args.cast)
    distances = [float(d) for d in args.distances.split(",")]
    ref = R.reference_for(scene)
    rows = R.quality_rows(scene, [("d=%g" % d, R.gpu_raycast_factory(d)) for d in distances],
                          ref, frames=args.frames)
    print(R.format_table(rows, title="vtkGPUVolumeRayCastMapper vs reference, %s, %dx%d, "
                         "%s (reference %.1f s)" % (scene.name, args.size, args.size,
                                                    R.STANDARD_SCENES[args.scene],
                                                    scene.notes["reference_s"])))
    if args.no_check:
        return
    failures = []
    order = sorted(zip(distances, rows), key=lambda x: -x[0])
    for (d0, r0), (d1, r1) in zip(order, order[1:]):
        if not r1["psnr"] > r0["psnr"]:
            failures.append("PSNR does not rise from d=%g (%.2f) to d=%g (%.2f)"
                            % (d0, r0["psnr"], d1, r1["psnr"]))
    if args.tf == "sharp" and order[0][0] >= 2 and not order[0][1]["psnr"] < 30:
        failures.append("d=%g shows no artefacts (%.2f dB)" % (order[0][0], order[0][1]["psnr"]))
    if not order[-1][1]["psnr"] > 45:
        failures.append("d=%g: %.2f dB <= 45" % (order[-1][0], order[-1][1]["psnr"]))
    if failures:
        sys.exit("FAILED: " + "; ".join(failures))
    print("ok")


if __name__ == "__main__":
    main()
