"""Early ray termination keeps the picture: on and off against the float64 reference.

usage: TestMapperTermination.py SCENE [SCENE ...] [--size SIZE] [--n N]

SCENE is one of preintegration.reference.STANDARD_SCENES (rt, rotated, spacing, uint16,
parallel, inside, geometry), "all" (every one of them), one of TestMapperShadedQuality's
CASES (rotated-sharp, ..., light-kit) or "shaded" (every one of those). A standard scene
is rendered with its sharp and smooth transfer functions, by ours pre-integrated and
post-classification at one slice per voxel, and with an opaque one (a steep ramp to
opacity 1, where rays do terminate; also shaded on the rotated scene) pre-integrated; a
shaded case as TestMapperShadedQuality renders it (pre-integrated, with 2 samples per
slab where its target is set so). Sizes as in those tests: 160 x 160 and n = 64 for the
standard scenes (TestMapperQuality.py), 128 x 128 and n = 48 for the shaded cases (unless
--size and --n say otherwise). Each with EarlyRayTermination on and off (everything
else default): the quality tests' frames. Asserted per frame pair: the two PSNRs against
the reference within 0.1 dB of each other (issue 12: the same picture within 0.1 dB),
the two frames >= 50 dB from each other, that termination applied
(GetLastEarlyRayTermination) and on the opaque TF that masks of opaque pixels were drawn.
That terminated fragments are really skipped is TestPreIntegratedVolumeMapperTermination's
check (an occlusion query).
"""
import argparse
import sys

import vtk

from preintegration import reference as R
from preintegration import vtkPreIntegratedVolumeMapper
import TestMapperShadedQuality as SQ

SAME_PSNR = 0.1   # dB, |PSNR(on) - PSNR(off)| against the reference
ON_VS_OFF = 50.0  # dB, the two frames
PRE = vtkPreIntegratedVolumeMapper.PreIntegrated
POST = vtkPreIntegratedVolumeMapper.PostClassification


def opaque(scene):
    """The scene's property with a steep opacity ramp to 1 over the upper scalars."""
    lo, hi = scene.image.GetScalarRange()
    prop = scene.volume.GetProperty()
    otf = vtk.vtkPiecewiseFunction()
    otf.AddPoint(lo, 0.0)
    otf.AddPoint(lo + 0.42 * (hi - lo), 0.0)
    otf.AddPoint(lo + 0.6 * (hi - lo), 1.0)
    otf.AddPoint(hi, 1.0)
    prop.SetScalarOpacity(otf)
    return scene


def factory(on, mode, samples_per_slab):
    def make():
        m = vtkPreIntegratedVolumeMapper()
        m.SetEarlyRayTermination(on)
        m.SetClassificationMode(mode)
        m.SetSamplesPerSlab(samples_per_slab)
        m.AutoAdjustSampleDistancesOff()
        m.CheckGLErrorsOn()
        make.mapper = m
        return m
    return make


def measure(scene, mode, samples_per_slab):
    ref = R.reference_for(scene)
    out = {}
    for on in (1, 0):
        fac = factory(on, mode, samples_per_slab)
        row = R.quality_rows(scene, [("on" if on else "off", fac)], ref)[0]
        m = fac.mapper
        out[on] = dict(psnr=row["psnr"], image=row["image"],
                       masks=m.GetLastNumberOfTerminationPasses(),
                       terminated=m.GetLastEarlyRayTermination(), errors=m.GetGLErrorCount())
    return out


def standard_cases(name, size, n):
    """(label, scene, mode, samples per slab, opaque) of one standard scene."""
    def scene(tf):
        return R.standard_scene(name, tf, (size, size), n)
    cases = [(tf + " " + label, scene(tf), mode, 1, False)
             for tf in ("sharp", "smooth") for label, mode in (("pre", PRE), ("post", POST))]
    cases.append(("opaque pre", opaque(scene("smooth")), PRE, 1, True))
    if name == "rotated":
        shaded = opaque(scene("smooth"))
        R.shade_property(shaded.volume.GetProperty())
        cases.append(("opaque shaded pre", shaded, PRE, 1, True))
    return cases


def shaded_cases(case, size, n):
    """TestMapperShadedQuality's case, as its targets render it."""
    name, tf, flags, targets = SQ.CASES[case]
    samples = 2 if "pre1k2" in targets else 1
    scene = SQ.scene_for(name, tf, flags, size, n)
    return [("%s pre, %d sample(s)/slab" % (tf, samples), scene, PRE, samples, False)]


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("scenes", nargs="+")
    ap.add_argument("--size", type=int, default=None)
    ap.add_argument("--n", type=int, default=None)
    args = ap.parse_args(argv)
    names = []
    for s in args.scenes:
        names += (list(R.STANDARD_SCENES) if s == "all" else
                  list(SQ.CASES) if s == "shaded" else [s])
    checks = []
    print("| scene | case | PSNR on | PSNR off | on - off | on vs off | masks |")
    print("| --- | --- | ---: | ---: | ---: | ---: | ---: |")
    for name in names:
        shaded = name in SQ.CASES
        size = args.size or (128 if shaded else 160)
        n = args.n or (48 if shaded else 64)
        cases = shaded_cases(name, size, n) if shaded else standard_cases(name, size, n)
        for label, scene, mode, samples, is_opaque in cases:
            r = measure(scene, mode, samples)
            on, off = r[1], r[0]
            between = R.psnr(on["image"], off["image"])
            print("| %s | %s | %.2f | %.2f | %+.3f | %.2f | %d |" % (
                name, label, on["psnr"], off["psnr"], on["psnr"] - off["psnr"], between,
                on["masks"]), flush=True)
            what = "%s %s" % (name, label)
            checks.append((what + ": PSNR on within %g dB of off" % SAME_PSNR,
                           abs(on["psnr"] - off["psnr"]) <= SAME_PSNR))
            checks.append((what + ": on vs off >= %g dB" % ON_VS_OFF, between >= ON_VS_OFF))
            checks.append((what + ": terminates (composite)",
                           on["terminated"] and not off["terminated"]))
            checks.append((what + ": no OpenGL error", on["errors"] == 0 and off["errors"] == 0))
            if is_opaque:
                checks.append((what + ": masks of opaque pixels drawn", on["masks"] > 0))
    return report(checks)


def report(checks):
    """Prints (what, ok) checks; 1 when one failed, else 0 (the exit status)."""
    for c, ok in checks:
        print("%-4s %s" % ("ok" if ok else "FAIL", c))
    return 0 if all(ok for _, ok in checks) else 1


if __name__ == "__main__":
    sys.exit(main())
