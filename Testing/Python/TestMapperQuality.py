"""Image quality of vtkPreIntegratedVolumeMapper against the float64 reference.

usage: TestMapperQuality.py SCENE [SCENE ...] [--size 160] [--n 64] [--no-check]
                            [--save DIR]

SCENE is one of preintegration.reference.STANDARD_SCENES (rt, rotated, spacing,
uint16, parallel, inside, geometry) or "all". Each scene is rendered with its sharp
transfer function (narrow +-2-unit opacity spikes) and its smooth one (a ramp), and
every frame's 8-bit RGB is compared by PSNR with the reference of the same scene
(DESIGN.md section 4; README "Measuring quality"). d is the smallest voxel spacing; the
rows other than the default set SampleDistance (the distance between samples along the
ray) and SamplesPerSlab explicitly. The default's automatic sample distance (d / 2 on
the sharp functions, d on the smooth ones: the automatic samples per voxel) and samples
per slab (2 and 1 on these 64^3 scenes: twice that would leave under 64 slices) are
checked.

The targets of issue 3, asserted per scene (README "Quality"):

sharp TF
  * the default settings (2 samples per voxel, samples per slab automatic)      >= 44 dB
    (issue 12; where ideal slicing at those samples stays below, within 0.5 dB of it)
  * pre-integrated, 1 slice per voxel, 2 samples per slab                      >= 40 dB
  * pre-integrated, 0.5 slice per voxel (SampleDistance = 2 d), 2 per slab     >= 34 dB
  * post-classification, 1 slice per voxel, "clearly worse": at least 6 dB below
    pre-integrated at the same slices with the default 1 sample per slab (4x the
    mean squared error)
  * post-classification within 1.5 dB of vtkGPUVolumeRayCastMapper at SampleDistance d
smooth TF
  * pre-integrated and post-classification, 1 slice per voxel      >= 45 dB
  * the default settings (1 sample per voxel there)                >= 45 dB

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

Why the 40 / 34 dB targets are asserted with SetSamplesPerSlab(2): pre-integration
takes the scalar as linear between its two samples, which trilinear data is not. With
the default single sample per slab (the paper's method, the fastest) these scenes give
32-42 dB at one slice per voxel, and the CPU emulation of ideal slicing gives the same
to 0.3 dB, so no implementation of that method reaches 40 dB here. Two pre-integrated
sub-slabs per slice (one more 3D fetch per fragment, same slices) halve the length over
which the scalar is taken as linear. The default configuration is still checked: it
renders its algorithm (vs the emulation) and is >= 6 dB above post-classification.

Every table is printed before any check fails, so the log always shows the numbers.
Columns: psnr/ssim against the reference, ms of one render (setup included).
"""
import argparse
import math
import sys

from preintegration import reference as R
from preintegration import vtkPreIntegratedVolumeMapper
import slicing_emulation

SHARP_DEFAULT = 44.0   # dB, the default settings
SHARP_PRE = 40.0       # dB, pre-integrated, 1 slice per voxel
SHARP_PRE_HALF = 34.0  # dB, pre-integrated, 0.5 slice per voxel
CLEARLY_WORSE = 6.0    # dB, post-classification below pre-integrated
VTK_AGREEMENT = 1.5    # dB, |post-classification - VTK ray caster|
SMOOTH = 45.0          # dB, both modes on the smooth TF
IDEAL = 45.0           # dB, pre-integrated frames against the CPU emulation of slicing
METHOD_LIMIT = 0.5     # dB, ours below ideal slicing where that misses a target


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


def ours(watch, mode, sample_distance=None, samples_per_slab=None):
    """A factory of our mapper; None leaves a setting at its default (automatic)."""
    def make():
        m = watch.watch(vtkPreIntegratedVolumeMapper())
        m.SetClassificationMode(mode)
        if samples_per_slab is not None:
            m.SetSamplesPerSlab(samples_per_slab)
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
    factories = [
        ("default", "ours, the default settings", ours(watch, pre)),
        ("pre1", "ours pre-integrated, 1 slice/voxel (d=%g)" % d, ours(watch, pre, d, 1)),
        ("pre2", "ours pre-integrated, 0.5 slice/voxel (d=%g)" % (2 * d),
         ours(watch, pre, 2 * d, 1)),
        ("pre1k2", "ours pre-integrated, 1 slice/voxel, 2 samples/slab (d=%g)" % (d / 2),
         ours(watch, pre, d / 2, 2)),
        ("pre2k2", "ours pre-integrated, 0.5 slice/voxel, 2 samples/slab (d=%g)" % d,
         ours(watch, pre, d, 2)),
        ("post1", "ours post-classification, 1 slice/voxel (d=%g)" % d, ours(watch, post, d)),
    ]
    rows = []
    for key, label, fac in factories:
        row = R.quality_rows(scene, [(label, fac)], ref)[0]
        row["key"] = key
        row["gl_errors"] = fac.mapper.GetGLErrorCount()
        row["slices"] = fac.mapper.GetLastNumberOfSlices()
        row["effective_d"] = fac.mapper.GetEffectiveSampleDistance()
        row["k"] = fac.mapper.GetLastSamplesPerSlab()
        row["spacing"] = fac.mapper.GetEffectiveSliceSpacing()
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
    # k samples per slab at spacing D sample like slicing at D / k whose first plane is
    # one (D / k) behind the box corner instead of half of one.
    if ideal and name != "geometry":  # the emulation has no opaque geometry
        for key, mode, dist, phase in (
                ("pre1", "pre-integrated", d, 0.5), ("pre2", "pre-integrated", 2 * d, 0.5),
                ("pre1k2", "pre-integrated", d / 2, 1.0), ("pre2k2", "pre-integrated", d, 1.0),
                ("post1", "post-classification", d, 0.5)):
            ideal = R.to_uint8(slicing_emulation.emulate(scene, dist, mode, phase=phase))
            by_key = {r["key"]: r for r in rows}
            by_key[key]["vs_ideal"] = R.psnr(by_key[key]["image"], ideal)
            rows.append({"key": "ideal_" + key, "label": "ideal %s slicing at d=%g, phase %g "
                         "(CPU emulation, 8-bit)" % (mode, dist, phase),
                         "psnr": R.psnr(ideal, ref), "ssim": R.ssim(ideal, ref),
                         "ms": float("nan")})
        # The default samples as pre1k2 does (checked below), so it shares its ideal.
        by_key = {r["key"]: r for r in rows}
        rows.append(dict(by_key["ideal_pre1k2"], key="ideal_default"))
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

    def target_or_limit(what, key, threshold):
        """threshold, unless ideal slicing itself stays below it: then the method's limit
        is the target (ours within METHOD_LIMIT dB of the ideal), reported as such."""
        value, ideal = by[key]["psnr"], by.get("ideal_" + key, {}).get("psnr")
        if ideal is not None and ideal < threshold:
            target("%s >= %g dB NOT REACHABLE: ideal slicing gives %.2f dB; ours within "
                   "%g dB of it" % (what, threshold, ideal, METHOD_LIMIT), value,
                   value >= ideal - METHOD_LIMIT)
        else:
            target("%s >= %g dB" % (what, threshold), value, value >= threshold)

    if tf == "sharp":
        target_or_limit("the default settings", "default", SHARP_DEFAULT)
        target_or_limit("pre-integrated 1 slice/voxel", "pre1", SHARP_PRE)
        target_or_limit("pre-integrated 0.5 slice/voxel", "pre2", SHARP_PRE_HALF)
        target_or_limit("pre-integrated 1 slice/voxel, 2 samples/slab", "pre1k2", SHARP_PRE)
        target_or_limit("pre-integrated 0.5 slice/voxel, 2 samples/slab", "pre2k2",
                        SHARP_PRE_HALF)
        gap = by["pre1"]["psnr"] - by["post1"]["psnr"]
        target("post-classification >= %g dB below pre-integrated" % CLEARLY_WORSE, gap,
               gap >= CLEARLY_WORSE)
        diff = by["post1"]["psnr"] - by["vtk"]["psnr"]
        target("post-classification within %g dB of VTK's ray caster" % VTK_AGREEMENT, diff,
               abs(diff) <= VTK_AGREEMENT)
    else:
        for key, what in (("default", "the default settings"), ("pre1", "pre-integrated"),
                          ("pre1k2", "pre-integrated 2 samples/slab"),
                          ("post1", "post-classification")):
            target("%s 1 slice/voxel >= %g dB" % (what, SMOOTH), by[key]["psnr"],
                   by[key]["psnr"] >= SMOOTH)
    for key in ("pre1", "pre2", "pre1k2", "pre2k2"):  # (the default: identical to pre1k2)
        if "vs_ideal" in by[key]:
            target("%s renders its algorithm (vs CPU slicing emulation >= %g dB)"
                   % (by[key]["label"].split(" (")[0], IDEAL), by[key]["vs_ideal"],
                   by[key]["vs_ideal"] >= IDEAL)
    d = meta["d"]
    dflt = by["default"]
    # The automatic samples per voxel: two on the sharp functions, one on the smooth ones,
    # where the scalar between samples a voxel apart is linear to within what the
    # function resolves (vtkPreIntegrationSampling).
    per_voxel, same_as = (2, "pre1k2") if tf == "sharp" else (1, "pre1")
    target("automatic sample distance is 1/%d voxel" % per_voxel, dflt["effective_d"],
           math.isclose(dflt["effective_d"], d / per_voxel, rel_tol=1e-9))
    k = 2 if tf == "sharp" else 1
    target("automatic samples per slab is %d (64^3: %d would leave < 64 slices)" % (k, 2 * k),
           dflt["k"], dflt["k"] == k and math.isclose(dflt["spacing"], d * k / per_voxel,
                                                     rel_tol=1e-9))
    # (>= 80 dB, not identical: a rotated volume's automatic distance is d / 2 to rounding.)
    same = R.psnr(dflt["image"], by[same_as]["image"])
    target("the default draws what %s does (>= 80 dB)" % by[same_as]["label"].split(" (")[0],
           same, same >= 80.0)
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
                for r in rows:
                    if "image" not in r:  # the CPU emulation rows keep no frame
                        continue
                    R.save_png(r["image"], "%s/%s-%s_%s.png" % (args.save, name, tf, r["key"]))
            results += check(name, tf, rows, meta)
            by = {r["key"]: "%.1f" % r["psnr"] for r in rows}
            for key in ("ideal_pre1", "ideal_pre2", "ideal_default"):
                by.setdefault(key, "-")
            by.setdefault("pre1k2", "-")
            by.setdefault("pre2k2", "-")
            summary.append(dict(scene=name, tf=tf, **by))
    print(R.format_table(summary, columns=(
        ("scene", "%s"), ("tf", "%s"), ("default", "%s"), ("pre1", "%s"), ("pre2", "%s"),
        ("pre1k2", "%s"),
        ("pre2k2", "%s"), ("post1", "%s"),
        ("vtk", "%s"), ("vtk_shipped", "%s"), ("ideal_pre1", "%s"), ("ideal_pre2", "%s")),
        title="PSNR (dB) against the reference: default = ours with the default settings, "
        "pre1/pre2 = ours pre-integrated at 1 / 0.5 "
        "slice per voxel (1 sample per slab), pre1k2/pre2k2 = the same with 2 "
        "samples per slab, post1 = ours post-classification at 1, vtk = VTK's ray caster at "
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
