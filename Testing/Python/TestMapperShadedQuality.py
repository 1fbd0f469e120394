"""Shaded image quality of vtkPreIntegratedVolumeMapper against the float64 reference.

usage: TestMapperShadedQuality.py CASE [CASE ...] [--size 128] [--n 48] [--no-check]
                                  [--save DIR]

CASE is one of CASES (or "all"): a standard scene (preintegration.reference) or one of
its SHADED_SCENES (posed: anisotropic spacing, a direction matrix, a placed vtkVolume), its
transfer function, and what is switched on: shading (ShadeOn, ka 0.2, kd 0.7, ks 0.3,
p 20, the renderer's automatic headlight), a gradient opacity (0 -> 1 over the first
5 % of the data range, in VTK's units of scalar per average voxel), a vtkLightKit
(the reference's "corrected" model, Blinn-Phong in eye space). Every frame's 8-bit RGB
is compared by PSNR with the shaded reference of the same scene (issue 9's targets):

  * shaded sharp TF, pre-integrated, 1 slice per voxel: >= 40 dB (perspective),
    >= 38 dB (parallel), at the default single sample per slab and with 2 samples
    per slab; smooth TF >= 55 dB likewise. Where the CPU emulation of shaded slicing
    (slicing_emulation_shaded.py: the same planes, each slab exact for a linear scalar
    and lit 1/2 each by its ends (the default) or linearly between them, in float64) itself stays below a target, the
    target is the method's limit instead, as TestMapperQuality.py does unshaded: ours
    within 0.5 dB of the emulation, reported as NOT REACHABLE;
  * ours renders its algorithm: its frame against that emulation >= 45 dB (1 slice
    per voxel), with the default averaged slab lighting (the emulation's "half") and
    with SetSlabLightingToFrontWeighted (its "linear"); the default no worse than the
    front-weighted lighting (within 0.1 dB), which is why it is the default;
  * the shaded error within 1.5 dB of the same scene unshaded (pre-integrated, 1 slice
    per voxel, default settings): shading costs (almost) no accuracy;
  * gradient-opacity scenes >= 50 dB; the light kit >= 38 dB;
  * the unshaded-gap check applies to the sharp TFs: on the smooth ones the unshaded
    error is at the 8-bit ceiling (65 dB) while the shaded scenes are at 55-58 dB, a
    gap that says nothing about shading's cost (printed);
  * post-classification shaded within 1.5 dB of VTK's GPU ray caster at the same
    sampling (float data, refined tables: both at their best, see TestMapperQuality.py);
    not for the light kit, where VTK 9.1 draws its own (mistaken) model, not the
    reference's corrected one (printed).

Every table is printed before any check fails.
Columns: psnr against the reference, ms of one render (setup included).
"""
import argparse
import sys

import vtk

from preintegration import reference as R
from preintegration import vtkPreIntegratedVolumeMapper
from preintegration.reference import shaded_scenes
from TestMapperQuality import IDEAL, METHOD_LIMIT, Watch  # Watch: the mappers' events
import slicing_emulation_shaded

SHARP = 40.0          # dB, shaded sharp TF, perspective
SHARP_PARALLEL = 38.0 # dB, shaded sharp TF, parallel projection
SMOOTH = 55.0         # dB, shaded smooth TF
GRADIENT_OPACITY = 50.0
LIGHT_KIT = 38.0
UNSHADED_GAP = 1.5    # dB, |shaded - unshaded| error of the same scene
VTK_AGREEMENT = 1.5   # dB, |post-classification - VTK's ray caster|
WEIGHTS_TOLERANCE = 0.1  # dB, averaged vs front-weighted slab lighting

#: name -> (standard scene, tf, flags: s shade, g gradient opacity, k light kit, targets)
CASES = {
    "rotated-sharp": ("rotated", "sharp", "s", {"pre1": SHARP, "pre1k2": SHARP}),
    "spacing-sharp": ("spacing", "sharp", "s", {"pre1": SHARP, "pre1k2": SHARP}),
    # The reference's posed volume (anisotropic, direction matrix, vtkVolume placed).
    "posed-sharp": ("@posed", "sharp", "s", {"pre1": SHARP, "pre1k2": SHARP}),
    "parallel-sharp": ("parallel", "sharp", "s", {"pre1": SHARP_PARALLEL,
                                                  "pre1k2": SHARP_PARALLEL}),
    "rotated-smooth": ("rotated", "smooth", "s", {"pre1": SMOOTH, "pre1k2": SMOOTH}),
    "gradient-opacity": ("rotated", "smooth", "g", {"pre1": GRADIENT_OPACITY}),
    "shaded-gradient-opacity": ("spacing", "smooth", "sg", {"pre1": GRADIENT_OPACITY}),
    "light-kit": ("rotated", "smooth", "sk", {"pre1": LIGHT_KIT}),
}


def ours(watch, mode, d, samples_per_slab=1, front_weighted=False):
    """Our mapper at one slice per voxel d: samples_per_slab samples d / k apart."""
    def make():
        m = watch.watch(vtkPreIntegratedVolumeMapper())
        m.SetClassificationMode(mode)
        m.SetSamplesPerSlab(samples_per_slab)
        m.SetSampleDistance(d / samples_per_slab)
        if front_weighted:
            m.SetSlabLightingToFrontWeighted()
        m.AutoAdjustSampleDistancesOff()
        m.CheckGLErrorsOn()
        make.mapper = m
        return m
    return make


def scene_for(name, tf, flags, size, n, scalar_type=None, lit=True):
    if name.startswith("@"):  # one of the reference's SHADED_SCENES, lit as it defines
        scene = shaded_scenes.shaded_scene(name[1:], tf, size=(size, size), n=n,
                                           scalar_type=scalar_type)
        if not lit:
            scene.property.ShadeOff()
        return scene
    scene = R.standard_scene(name, tf, size=(size, size), n=n, scalar_type=scalar_type)
    prop = scene.property
    if "s" in flags and lit:
        prop.ShadeOn()
        prop.SetAmbient(0.2)
        prop.SetDiffuse(0.7)
        prop.SetSpecular(0.3)
        prop.SetSpecularPower(20.0)
    if "g" in flags and lit:
        lo, hi = scene.image.GetScalarRange()
        g = vtk.vtkPiecewiseFunction()
        g.AddPoint(0.0, 0.0)
        g.AddPoint(0.05 * (hi - lo), 1.0)
        prop.SetGradientOpacity(g)
    if "k" in flags:
        kit = vtk.vtkLightKit()
        kit.AddLightsToRenderer(scene.renderer)
    return scene


def measure(case, size, n):
    name, tf, flags, targets = CASES[case]
    watch = Watch()
    pre = vtkPreIntegratedVolumeMapper.PreIntegrated
    post = vtkPreIntegratedVolumeMapper.PostClassification
    scene = scene_for(name, tf, flags, size, n)
    ref = R.reference_for(scene)
    d = float(min(scene.image.GetSpacing()))
    factories = [("pre1", "ours pre-integrated, 1 slice/voxel", ours(watch, pre, d)),
                 ("pre1k2", "ours pre-integrated, 1 slice/voxel, 2 samples/slab",
                  ours(watch, pre, d, 2)),
                 ("pre1fw", "ours pre-integrated, 1 slice/voxel, front-weighted lighting",
                  ours(watch, pre, d, 1, True)),
                 ("post1", "ours post-classification, 1 slice/voxel", ours(watch, post, d))]
    rows = []
    for key, label, fac in factories:
        row = R.quality_rows(scene, [(label, fac)], ref)[0]
        row.update(key=key, gl_errors=fac.mapper.GetGLErrorCount(),
                   gradient_bytes=fac.mapper.GetGradientTextureMemorySize())
        rows.append(row)
    fair = scene_for(name, tf, flags, size, n, None if name == "rt" else "float32")
    R.refine_vtk_tables(fair.property, fair.image.GetScalarRange())
    row = R.quality_rows(fair, [("VTK ray caster d=%g (float data, refined tables)" % d,
                                 R.gpu_raycast_factory(d))], R.reference_for(fair))[0]
    row["key"] = "vtk"
    rows.append(row)
    # What shaded slicing itself gives at these planes (the method's limit).
    by = {r["key"]: r for r in rows}
    for weights in ("linear", "half"):
        img = R.to_uint8(slicing_emulation_shaded.emulate_shaded(scene, d, weights))
        rows.append({"key": "ideal_" + weights, "psnr": R.psnr(img, ref),
                     "ssim": R.ssim(img, ref), "ms": float("nan"), "image": img,
                     "label": "CPU emulation of shaded slicing at d=%g, lighting %s"
                     % (d, "linear along the slab" if weights == "linear"
                        else "front and back 1/2 each")})
        key = "pre1fw" if weights == "linear" else "pre1"  # the default: 1/2 each
        by[key]["vs_ideal"] = R.psnr(by[key]["image"], img)
    # The same scene unshaded (the lights of a kit change nothing there).
    flat = scene_for(name, tf, flags, size, n, lit=False)
    fac = ours(watch, pre, d)
    row = R.quality_rows(flat, [("ours pre-integrated, unshaded scene", fac)])[0]
    row.update(key="unshaded_pre1", gl_errors=fac.mapper.GetGLErrorCount())
    rows.append(row)
    return rows, {"targets": targets, "events": watch.messages, "scene": scene}


def check(case, rows, meta):
    by = {r["key"]: r for r in rows}
    out = []

    def target(what, value, ok):
        out.append(("%s: %s" % (case, what), value, bool(ok)))

    ideal = by["ideal_half"]["psnr"]  # the default lighting weights
    for key, threshold in meta["targets"].items():
        value = by[key]["psnr"]
        if key == "pre1" and ideal < threshold:
            target("%s >= %g dB NOT REACHABLE: shaded slicing gives %.2f dB; ours within "
                   "%g dB of it" % (by[key]["label"], threshold, ideal, METHOD_LIMIT), value,
                   value >= ideal - METHOD_LIMIT)
        else:
            target("%s >= %g dB" % (by[key]["label"], threshold), value, value >= threshold)
    for key in ("pre1", "pre1fw"):
        target("%s renders its algorithm (vs the shaded slicing emulation >= %g dB)"
               % (by[key]["label"], IDEAL), by[key]["vs_ideal"], by[key]["vs_ideal"] >= IDEAL)
    # The default weights are the better ones at one slice per voxel (the reason they are
    # the default; measured in both the mapper and the emulation).
    better = by["pre1"]["psnr"] - by["pre1fw"]["psnr"]
    target("averaged lighting (default) no worse than front-weighted (within %g dB)"
           % WEIGHTS_TOLERANCE, better, better >= -WEIGHTS_TOLERANCE)
    name, tf, flags = CASES[case][:3]
    gap = by["pre1"]["psnr"] - by["unshaded_pre1"]["psnr"]
    diff = by["post1"]["psnr"] - by["vtk"]["psnr"]
    print("%s: shaded - unshaded %.2f dB, post-classification - VTK %.2f dB" % (case, gap, diff))
    if tf == "sharp":
        target("shaded within %g dB of unshaded (pre-integrated, default settings)"
               % UNSHADED_GAP, gap, gap >= -UNSHADED_GAP)
    if "k" not in flags:
        target("post-classification within %g dB of VTK's ray caster" % VTK_AGREEMENT, diff,
               abs(diff) <= VTK_AGREEMENT)
    target("gradient texture made", by["pre1"]["gradient_bytes"],
           by["pre1"]["gradient_bytes"] > 0)
    target("no OpenGL error", sum(r.get("gl_errors", 0) for r in rows),
           all(r.get("gl_errors", 0) == 0 for r in rows))
    target("no error or warning event (no 'not supported' warning)", len(meta["events"]),
           not meta["events"])
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("cases", nargs="+", help="names of CASES, or 'all'")
    ap.add_argument("--size", type=int, default=128)
    ap.add_argument("--n", type=int, default=48)
    ap.add_argument("--save", default=None, help="write each frame as PNG into this folder")
    ap.add_argument("--no-check", action="store_true", help="only print the tables")
    args = ap.parse_args(argv)
    cases = list(CASES) if args.cases == ["all"] else args.cases
    for c in cases:
        if c not in CASES:
            ap.error("unknown case %r (known: %s)" % (c, ", ".join(CASES)))
    results = []
    for case in cases:
        rows, meta = measure(case, args.size, args.n)
        print(R.format_table(rows, title="%s: %s, %dx%d" % (case, CASES[case][:3], args.size,
                                                            args.size)))
        print()
        if args.save:
            for r in rows:
                R.save_png(r["image"], "%s/%s_%s.png" % (args.save, case, r["key"]))
        results += check(case, rows, meta)
    failed = [r for r in results if not r[2]]
    for what, value, ok in results:
        print("%s %s (%s)" % ("ok    " if ok else "FAILED", what,
                              "%.2f" % value if isinstance(value, float) else value))
    if failed and not args.no_check:
        sys.exit("FAILED %d of %d checks: %s" % (len(failed), len(results),
                                                 "; ".join("%s (%.2f)" % (w, v)
                                                           for w, v, _ in failed)))
    print("ok")


if __name__ == "__main__":
    main()
