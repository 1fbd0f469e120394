"""Image quality of vtkPreIntegratedVolumeMapper against the float64 reference.

usage: TestMapperQuality.py SCENE [SCENE ...] [--size 160] [--n 64] [--no-check]
                            [--save DIR]

SCENE is one of preintegration.reference.STANDARD_SCENES (rt, rotated, spacing,
uint16, parallel, inside, geometry) or "all". Each scene is rendered with its sharp
transfer function (narrow +-2-unit opacity spikes) and its smooth one (a ramp), and
every frame's 8-bit RGB is compared by PSNR with the reference of the same scene
(DESIGN.md section 4; README "Measuring quality"). d is the smallest voxel spacing
(one slice per voxel; the mapper's automatic spacing, checked).

The targets of issue 3, asserted per scene (README "Quality"):

sharp TF
  * pre-integrated, 1 slice per voxel (automatic spacing)          >= 40 dB
  * pre-integrated, 0.5 slice per voxel (SampleDistance = 2 d)     >= 34 dB
  * post-classification, 1 slice per voxel, "clearly worse": at least 6 dB below
    pre-integrated at the same slices (4x the mean squared error)
  * post-classification within 1.5 dB of vtkGPUVolumeRayCastMapper at SampleDistance d
smooth TF
  * pre-integrated and post-classification, 1 slice per voxel      >= 45 dB

The ray-caster baseline is VTK at its best on this machine: it renders a float32 copy
of the same scalar values (Mesa llvmpipe filters 8-bit textures only to whole scalar
units, which our mapper avoids by uploading 8-bit data as 16-bit) and its transfer
functions are refined (``refine_vtk_tables``: VTK 9.1 applies its 1D tables stretched
by W/(W-1), a bug of VTK's, not of post-classification). So both sides are
post-classification ray integrations of the same data at the same distance, each at
its best: the comparison says whether our post-classification mode is a fair
baseline. VTK as shipped (8-bit texture, unrefined tables) is printed for information.

Also printed: the same slicing done on the CPU (slicing_emulation.py: the scalar
sampled only on the mapper's planes, each slab integrated exactly for a linear scalar,
or classified at its front sample), i.e. the quality the algorithm itself reaches at
these slices, and (column vs_ideal_s) each of our frames against it; checked: our
pre-integrated frames are >= 45 dB from it (they render their algorithm). By default
only for the sharp TFs (--ideal all: the smooth ones too, slower).

Every table is printed before any check fails, so the log always shows the numbers.
Columns: psnr/ssim against the reference, ms of one render (setup included).
"""
import argparse
import math
import sys

from preintegration import reference as R
from preintegration import vtkPreIntegratedVolumeMapper
import slicing_emulation

SHARP_PRE = 40.0       # dB, pre-integrated, 1 slice per voxel
SHARP_PRE_HALF = 34.0  # dB, pre-integrated, 0.5 slice per voxel
CLEARLY_WORSE = 6.0    # dB, post-classification below pre-integrated
VTK_AGREEMENT = 1.5    # dB, |post-classification - VTK ray caster|
SMOOTH = 45.0          # dB, both modes on the smooth TF
IDEAL = 45.0           # dB, pre-integrated frames against the CPU emulation of slicing


class Watch:
    """Counts ErrorEvent/WarningEvent of the mappers it is given."""

    def __init__(self):
        self.messages = []

    def __call__(self, obj, event, *args):
        self.messages.append("%s: %s" % (event, obj.GetClassName()))

    def watch(self, mapper):
        mapper.AddObserver("ErrorEvent", self)
        mapper.AddObserver("WarningEvent", self)
        return mapper


def ours(watch, mode, sample_distance=None):
    """A factory of our mapper; sample_distance None leaves the automatic spacing."""
    def make():
        m = watch.watch(vtkPreIntegratedVolumeMapper())
        m.SetClassificationMode(mode)
        if sample_distance is not None:
            m.SetSampleDistance(sample_distance)
        m.AutoAdjustSampleDistancesOff()
        m.CheckGLErrorsOn()
        make.mapper = m
        return m
    return make


def measure(name, tf, size, n, ideal=True):
    """Rows (dicts: label, psnr, ssim, ms, key) of one scene and transfer function."""
    scene = R.standard_scene(name, tf, size=(size, size), n=n)
    d = float(min(scene.image.GetSpacing()))
    ref = R.reference_for(scene)
    watch = Watch()
    pre = vtkPreIntegratedVolumeMapper.PreIntegrated
    post = vtkPreIntegratedVolumeMapper.PostClassification
    pre1 = ours(watch, pre)  # automatic spacing: one slice per voxel
    factories = [
        ("pre1", "ours pre-integrated, 1 slice/voxel (auto d=%g)" % d, pre1),
        ("pre2", "ours pre-integrated, 0.5 slice/voxel (d=%g)" % (2 * d), ours(watch, pre, 2 * d)),
        ("post1", "ours post-classification, 1 slice/voxel (d=%g)" % d, ours(watch, post, d)),
    ]
    rows = []
    for key, label, fac in factories:
        row = R.quality_rows(scene, [(label, fac)], ref)[0]
        row["key"] = key
        row["gl_errors"] = fac.mapper.GetGLErrorCount()
        row["slices"] = fac.mapper.GetLastNumberOfSlices()
        row["effective_d"] = fac.mapper.GetEffectiveSampleDistance()
        rows.append(row)
    # VTK's ray caster at its best (float copy of the same values, refined tables) ...
    fair = R.standard_scene(name, tf, size=(size, size), n=n,
                            scalar_type=None if name == "rt" else "float32")
    R.refine_vtk_tables(fair.property, fair.image.GetScalarRange())
    row = R.quality_rows(fair, [("VTK ray caster d=%g (float data, refined tables)" % d,
                                 R.gpu_raycast_factory(d))], ref)[0]
    row["key"] = "vtk"
    rows.append(row)
    # ... and as shipped, on the same data as ours (information only).
    row = R.quality_rows(scene, [("VTK ray caster d=%g (as shipped)" % d,
                                  R.gpu_raycast_factory(d))], ref)[0]
    row["key"] = "vtk_shipped"
    rows.append(row)
    # What the algorithm itself gives at these slices (CPU, exact tables, same planes):
    # the gap between ours and the reference that no implementation can close.
    if ideal and name != "geometry":  # the emulation has no opaque geometry
        for key, mode, dist in (("pre1", "pre-integrated", d), ("pre2", "pre-integrated", 2 * d),
                                ("post1", "post-classification", d)):
            ideal = R.to_uint8(slicing_emulation.emulate(scene, dist, mode))  # as stored
            by_key = {r["key"]: r for r in rows}
            by_key[key]["vs_ideal"] = R.psnr(by_key[key]["image"], ideal)
            rows.append({"key": "ideal_" + key, "label": "ideal %s slicing at d=%g (CPU "
                         "emulation, 8-bit)" % (mode, dist), "psnr": R.psnr(ideal, ref),
                         "ssim": R.ssim(ideal, ref), "ms": float("nan")})
    for r in rows:
        r.setdefault("gl_errors", 0)
        r["vs_ideal_s"] = "%.2f" % r["vs_ideal"] if "vs_ideal" in r else "-"
    meta = {"d": d, "reference_s": scene.notes["reference_s"], "events": watch.messages,
            "scene": scene}
    return rows, meta


def check(name, tf, rows, meta):
    """The targets: a list of (description, value, ok)."""
    by = {r["key"]: r for r in rows}
    out = []

    def target(what, value, ok):
        out.append(("%s-%s: %s" % (name, tf, what), value, bool(ok)))

    if tf == "sharp":
        target("pre-integrated 1 slice/voxel >= %g dB" % SHARP_PRE, by["pre1"]["psnr"],
               by["pre1"]["psnr"] >= SHARP_PRE)
        target("pre-integrated 0.5 slice/voxel >= %g dB" % SHARP_PRE_HALF, by["pre2"]["psnr"],
               by["pre2"]["psnr"] >= SHARP_PRE_HALF)
        gap = by["pre1"]["psnr"] - by["post1"]["psnr"]
        target("post-classification >= %g dB below pre-integrated" % CLEARLY_WORSE, gap,
               gap >= CLEARLY_WORSE)
        diff = by["post1"]["psnr"] - by["vtk"]["psnr"]
        target("post-classification within %g dB of VTK's ray caster" % VTK_AGREEMENT, diff,
               abs(diff) <= VTK_AGREEMENT)
    else:
        for key, what in (("pre1", "pre-integrated"), ("post1", "post-classification")):
            target("%s 1 slice/voxel >= %g dB" % (what, SMOOTH), by[key]["psnr"],
                   by[key]["psnr"] >= SMOOTH)
    for key in ("pre1", "pre2"):
        if "vs_ideal" in by[key]:
            target("%s renders its algorithm (vs CPU slicing emulation >= %g dB)"
                   % (by[key]["label"].split(" (")[0], IDEAL), by[key]["vs_ideal"],
                   by[key]["vs_ideal"] >= IDEAL)
    d = meta["d"]
    target("automatic spacing is one slice per voxel", by["pre1"]["effective_d"],
           math.isclose(by["pre1"]["effective_d"], d, rel_tol=1e-9))
    target("slices drawn", by["pre1"]["slices"], by["pre1"]["slices"] > 0)
    target("no OpenGL error", sum(r["gl_errors"] for r in rows),
           all(r["gl_errors"] == 0 for r in rows))
    target("no error or warning event", len(meta["events"]), not meta["events"])
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("scenes", nargs="+", help="standard scene names, or 'all'")
    ap.add_argument("--size", type=int, default=160)
    ap.add_argument("--n", type=int, default=64)
    ap.add_argument("--tf", choices=("sharp", "smooth", "both"), default="both")
    ap.add_argument("--ideal", choices=("sharp", "all", "none"), default="sharp",
                    help="which TFs get the CPU slicing emulation (slow on smooth TFs)")
    ap.add_argument("--save", default=None, help="write each frame as PNG into this folder")
    ap.add_argument("--no-check", action="store_true", help="only print the tables")
    args = ap.parse_args(argv)
    names = list(R.STANDARD_SCENES) if args.scenes == ["all"] else args.scenes
    for n_ in names:
        if n_ not in R.STANDARD_SCENES:
            ap.error("unknown scene %r (known: %s)" % (n_, ", ".join(R.STANDARD_SCENES)))
    tfs = ("sharp", "smooth") if args.tf == "both" else (args.tf,)

    results, summary = [], []
    for name in names:
        for tf in tfs:
            rows, meta = measure(name, tf, args.size, args.n,
                                 args.ideal == "all" or (args.ideal == "sharp" and tf == "sharp"))
            print(R.format_table(rows, columns=(
                ("label", "%s"), ("psnr", "%.2f"), ("ssim", "%.4f"), ("ms", "%.0f"),
                ("vs_ideal_s", "%s")), title="%s-%s: %s, %dx%d, d = %g (reference %.1f s)" % (
                name, tf, R.STANDARD_SCENES[name], args.size, args.size, meta["d"],
                meta["reference_s"])))
            print()
            if args.save:
                for i, r in enumerate(rows):
                    R.save_png(r["image"], "%s/%s-%s_%s.png" % (args.save, name, tf, r["key"]))
            results += check(name, tf, rows, meta)
            by = {r["key"]: "%.1f" % r["psnr"] for r in rows}
            for key in ("ideal_pre1", "ideal_pre2"):
                by.setdefault(key, "-")
            summary.append(dict(scene=name, tf=tf, **by))
    print(R.format_table(summary, columns=(
        ("scene", "%s"), ("tf", "%s"), ("pre1", "%s"), ("pre2", "%s"), ("post1", "%s"),
        ("vtk", "%s"), ("vtk_shipped", "%s"), ("ideal_pre1", "%s"), ("ideal_pre2", "%s")),
        title="PSNR (dB) against the reference: pre1/pre2 = ours pre-integrated at 1 / 0.5 "
        "slice per voxel, post1 = ours post-classification at 1, vtk = VTK's ray caster at "
        "d (float data, refined tables), vtk_shipped = as shipped, ideal_pre1/2 = the CPU "
        "emulation of pre-integrated slicing at 1 / 0.5 slice per voxel"))
    print()
    failed = [r for r in results if not r[2]]
    for what, value, ok in results:
        print("%s %s (%s)" % ("ok    " if ok else "FAILED", what,
                              "%.2f" % value if isinstance(value, float) else value))
    if failed and not args.no_check:
        sys.exit("FAILED %d of %d checks: %s" % (len(failed), len(results),
                                                 "; ".join("%s (%.2f)" % (w, v)
                                                           for w, v, _ in failed)))
    print("ok" if not failed else "(checks not enforced)")


if __name__ == "__main__":
    main()
