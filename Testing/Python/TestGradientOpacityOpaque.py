"""A gradient opacity on a transfer function that reaches an opacity of 1, on 8-bit data:
the mapper against the float64 reference and VTK's GPU ray caster (issue 17, part 6).

usage: TestGradientOpacityOpaque.py phantom|engine|bonsai [--size N] [--no-check]

phantom: the reference's 64^3 uint8 phantom (always runs). engine, bonsai: the 8-bit
micro-CT volumes engine.mha (whole, 256 x 256 x 128) and bonsai.mha (its central 128^3,
the trunk) from $PREINTEGRATION_DATA_DIR or <repo>/../shared/data; skipped (exit 77)
when absent. Property: ct_presets' "uCT-GO" (a ramp to an opacity of exactly 1, a
gradient opacity 0 -> 1 over 0..255, i.e. G <= 0.25), shaded (the headlight) and not.

VTK 9.1 multiplies the opacity-corrected sample opacity by G; where the transfer
function is 1 the corrected opacity is 1 at any sample distance, so each sample is G
opaque and VTK's picture depends on its sample distance (its 0.05-voxel frame against
its 0.1-voxel frame is printed). The mapper and the reference take an opacity of 1 as
the extinction of 1 - 1e-7 (16.1 per unit distance), scaled by G: the mapper sets its
table's TransparencyFloor to 1e-7 for pre-integrated slabs with a gradient opacity (the
table's default stays 1e-30: 69 per unit). Post-classification keeps VTK's per-sample
rule. The mapper renders the uint8 volume at its defaults; VTK (0.1 voxel) and the
reference see a float copy. Asserted, shaded and unshaded:

- the mapper against the reference >= REF_MIN dB;
- the mapper against VTK at 0.1 voxel >= VTK_MIN dB;
- the gradient opacity changes the mapper's picture (< 40 dB against the same preset
  without it), so the scene tests it;
- post-classification at 0.1 voxel against VTK at 0.1 voxel >= POST_MIN dB (VTK's rule);
- (phantom) the table: TransparencyFloor 1e-30 by default, and an opacity of 1 gives the
  diagonal 1 - floor^(d/u) (1e-7, d = 0.5 u: 1 - 3.2e-4);
- no OpenGL error and no error or warning event.
"""
import argparse
import os
import sys

import vtk
from vtkmodules.vtkIOImage import vtkMetaImageReader

from preintegration import reference as R
from preintegration import vtkPreIntegratedVolumeMapper
import ct_presets

# Before the fix (an opacity of 1 as 69 per unit distance), shaded / unshaded: phantom
# 35.9 / 41.2 against the reference, 31.9 / 38.8 against VTK; engine 35.1 / 33.3 and
# 32.9 / 31.3; bonsai 35.3 / 36.1 and 32.1 / 32.9.
REF_MIN = {"phantom": 48.0, "engine": 39.0, "bonsai": 39.0}  # dB
VTK_MIN = {"phantom": 39.5, "engine": 35.0, "bonsai": 35.0}  # dB
POST_MIN = 45.0  # dB (measured 52.2-56.9)
SKIP = 77


def crop(image, voi):
    e = vtk.vtkExtractVOI()
    e.SetInputData(image)
    e.SetVOI(*voi)
    e.Update()
    out = vtk.vtkImageData()
    out.DeepCopy(e.GetOutput())
    out.SetOrigin(0, 0, 0)
    x = out.GetExtent()
    out.SetExtent(0, x[1] - x[0], 0, x[3] - x[2], 0, x[5] - x[4])
    return out


def volume(name):
    """The uint8 image, or None when the data is absent."""
    if name == "phantom":
        return R.phantom_volume((64, 64, 64), "uint8")
    repo = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    data = os.environ.get("PREINTEGRATION_DATA_DIR") or os.path.join(repo, "..", "shared",
                                                                     "data")
    path = os.path.join(data, name + ".mha")
    if not os.path.exists(path):
        return None
    reader = vtkMetaImageReader()
    reader.SetFileName(path)
    reader.Update()  # whole (VTK 9.1 crashes streaming a sub-extent of a compressed .mha)
    if name == "bonsai":
        return crop(reader.GetOutput(), (64, 191, 64, 191, 64, 191))
    image = vtk.vtkImageData()
    image.DeepCopy(reader.GetOutput())
    return image


def as_float(image):
    cast = vtk.vtkImageCast()
    cast.SetInputData(image)
    cast.SetOutputScalarTypeToFloat()
    cast.Update()
    out = vtk.vtkImageData()
    out.DeepCopy(cast.GetOutput())
    return out


def table_checks():
    """The table's TransparencyFloor: default, and the diagonal of an opacity of 1."""
    from preintegration import vtkPreIntegrationTable
    prop = ct_presets.micro_ct_property("uCT-GO", shade=False)
    table = vtkPreIntegrationTable()
    table.SetVolumeProperty(prop)
    table.SetTableSize(64)
    table.SetSampleDistance(0.5)
    table.UseInputScalarRangeOff()
    table.SetScalarRange(0, 255)
    default = table.GetTransparencyFloor()
    diagonal = {}
    for floor in (1e-30, 1e-7):
        table.SetTransparencyFloor(floor)
        table.Update()
        a = table.GetOutput().GetPointData().GetScalars().GetTuple4(63 * 64 + 63)[3]
        diagonal[floor] = a
    want = 1.0 - 1e-7 ** 0.5
    return [("table: TransparencyFloor defaults to 1e-30 (%g)" % default, default == 1e-30),
            ("table: an opacity of 1 at d = 0.5 u, floor 1e-7: %.7f (1 - 1e-7^0.5 = %.7f)"
             % (diagonal[1e-7], want), abs(diagonal[1e-7] - want) < 1e-6),
            ("table: floor 1e-30 keeps it opaque (%.7f)" % diagonal[1e-30],
             diagonal[1e-30] > 1.0 - 1e-6)]


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("volume", choices=("phantom", "engine", "bonsai"))
    ap.add_argument("--size", type=int, default=128)
    ap.add_argument("--no-check", action="store_true")
    args = ap.parse_args(argv)
    u8 = volume(args.volume)
    if u8 is None:
        print("SKIPPED: %s.mha not found (set PREINTEGRATION_DATA_DIR to the folder "
              "holding it; ../shared/data in the project's CI)" % args.volume)
        sys.exit(SKIP)
    f32 = as_float(u8)
    events, gl_errors = [], [0]
    checks = table_checks() if args.volume == "phantom" else []
    size = (args.size, args.size)

    def ours(post=False):
        m = vtkPreIntegratedVolumeMapper()
        m.AutoAdjustSampleDistancesOff()
        if post:
            m.SetClassificationModeToPostClassification()
            m.SetSampleDistance(0.1)
        m.CheckGLErrorsOn()
        for e in ("ErrorEvent", "WarningEvent"):
            m.AddObserver(e, lambda o, ev: events.append(ev))
        ours.last = m
        return m

    def render_ours(prop, post=False):
        img = R.render_with(lambda: ours(post),
                            R.make_scene(u8, prop, size=size, azimuth=30, elevation=20))[0]
        gl_errors[0] += ours.last.GetGLErrorCount()
        return img

    for shade in (True, False):
        prop = ct_presets.micro_ct_property("uCT-GO", shade=shade)
        scene = R.make_scene(f32, prop, size=size, azimuth=30, elevation=20, name=args.volume)
        vtk_fine = R.render_with(R.gpu_raycast_factory(0.1), scene)[0]
        vtk_finer = R.render_with(R.gpu_raycast_factory(0.05), scene)[0]
        ref = R.reference_for(scene)
        img = render_ours(prop)
        plain = render_ours(ct_presets.micro_ct_property("uCT-GO", shade, False))
        post = render_ours(prop, post=True)
        rows = {"ours vs reference": R.psnr(img, ref),
                "ours vs VTK 0.1": R.psnr(img, vtk_fine),
                "ours vs ours without the gradient opacity": R.psnr(img, plain),
                "ours post-classification 0.1 vs VTK 0.1": R.psnr(post, vtk_fine),
                "VTK 0.1 vs reference": R.psnr(vtk_fine, ref),
                "VTK 0.05 vs VTK 0.1 (VTK's own convergence)": R.psnr(vtk_finer, vtk_fine)}
        what = "shaded" if shade else "unshaded"
        print("%s %s (reference %.1f s): %s" % (args.volume, what, scene.notes["reference_s"],
              ", ".join("%s %.2f dB" % kv for kv in rows.items())), flush=True)
        checks += [
            ("%s: ours vs reference >= %g dB (%.2f)" % (what, REF_MIN[args.volume],
             rows["ours vs reference"]), rows["ours vs reference"] >= REF_MIN[args.volume]),
            ("%s: ours vs VTK 0.1 >= %g dB (%.2f)" % (what, VTK_MIN[args.volume],
             rows["ours vs VTK 0.1"]), rows["ours vs VTK 0.1"] >= VTK_MIN[args.volume]),
            ("%s: the gradient opacity changes the picture (%.2f < 40 dB)" % (
                what, rows["ours vs ours without the gradient opacity"]),
             rows["ours vs ours without the gradient opacity"] < 40.0),
            ("%s: post-classification 0.1 vs VTK 0.1 >= %g dB (%.2f)" % (
                what, POST_MIN, rows["ours post-classification 0.1 vs VTK 0.1"]),
             rows["ours post-classification 0.1 vs VTK 0.1"] >= POST_MIN)]
    checks += [("no OpenGL error (%d)" % gl_errors[0], gl_errors[0] == 0),
               ("no error or warning event (%s)" % events, not events)]
    for what, ok in checks:
        print("%s %s" % ("ok    " if ok else "FAILED", what))
    failed = [w for w, ok in checks if not ok]
    if failed and not args.no_check:
        sys.exit("FAILED: " + "; ".join(failed))
    print("ok")


if __name__ == "__main__":
    main()
