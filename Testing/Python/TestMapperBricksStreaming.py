"""Bricks streamed through a resident budget (issue 12 part 3): MaxMemoryInBytes x
MaxMemoryFraction smaller than the volume's bricks.

usage: TestMapperBricksStreaming.py [--size SIZE] [--n N]

Cases on the rotated standard scene (64^3, 8-bit promoted to 16-bit textures):
- forced bricks (MaximumBrickSize 48: 2 x 2 x 2) with a budget of 3 of them, sharp and
  smooth, and shaded (each brick's gradient texture streamed with it; the budget counts
  it: 3 bricks of volume and gradient);
- a volume that fits one texture, with a budget of 60 % of it: cut into bricks under the
  budget and streamed (what a volume larger than graphics memory gets);
- a budget smaller than any brick: one brick at a time, drawn over the budget, with one
  warning.
Asserted per case: the frame identical to the same bricks all resident (the forced cases;
the first frame >= 55 dB, see same()) or >= 55 dB from one texture, the frames after a
turn of the camera and back too; bricks were
uploaded again in every frame after the first (GetLastNumberOfBrickUploads > 0), where
the all-resident bricks upload none; the resident peak (GetLastResidentMemory) within the
effective budget (= MaxMemoryInBytes x MaxMemoryFraction) except in the last case; no
OpenGL error; no warning except the last case's one; after ReleaseGraphicsResources no
texture memory left.
"""
import argparse
import sys

import numpy as np

from preintegration import reference as R
from preintegration import vtkPreIntegratedVolumeMapper
from TestMapperBricks import Warnings

SAME = 55.0  # dB, the bricks vs one texture (issue 12)
BRICK = 48


def mapper(brick=0, budget=0, fraction=1.0):
    m = vtkPreIntegratedVolumeMapper()
    m.AutoAdjustSampleDistancesOff()
    m.CheckGLErrorsOn()
    m.SetMaximumBrickSize(brick)
    m.SetMaxMemoryInBytes(budget)
    m.SetMaxMemoryFraction(fraction)
    m.warnings = Warnings(m)
    return m


def frames(scene, m):
    """Two frames (the second after an azimuth of 25 degrees) and each one's uploads,
    resident peak; the camera restored."""
    m.SetInputData(scene.image)
    scene.volume.SetMapper(m)
    cam = scene.renderer.GetActiveCamera()
    out = []
    for turn in (0.0, 25.0, 0.0):
        cam.Azimuth(turn)
        scene.window.Render()
        out.append((R.grab_rgb(scene.window), m.GetLastNumberOfBrickUploads(),
                    m.GetLastResidentMemory()))
    cam.Azimuth(-25.0)
    return out


def same(k, a, b):
    """Frame k streamed (b) against the resident bricks (a): identical; the first frame
    >= SAME dB (any two new mappers' first frames, streamed or not, can differ by one level
    in a few pixels here: 9 of 25600 measured)."""
    return np.array_equal(a, b) or (k == 0 and R.psnr(b, a) >= SAME)


def same_text(k):
    return "identical to the resident bricks" + (" (or >= %g dB)" % SAME if k == 0 else "")


def brick_bytes(m):
    return [m.GetVolumeBrickMemorySize(i) for i in range(m.GetNumberOfVolumeBricks())]


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--size", type=int, default=160)
    ap.add_argument("--n", type=int, default=64)
    args = ap.parse_args(argv)
    checks = []

    def check(what, ok):
        checks.append((what, bool(ok)))
        print("%s %s" % ("ok  " if ok else "FAIL", what), flush=True)

    def scene_of(tf, shaded=False):
        scene = R.standard_scene("rotated", tf, (args.size, args.size), args.n)
        if shaded:
            R.shade_property(scene.volume.GetProperty())
        return scene

    # Forced bricks, a budget of three (with their gradients when shaded).
    for tf, shaded in (("sharp", False), ("smooth", False), ("smooth", True)):
        label = "%s%s, 8 forced bricks, budget of 3" % (tf, " shaded" if shaded else "")
        scene = scene_of(tf, shaded)
        resident = mapper(BRICK)
        all_in = frames(scene, resident)
        sizes = brick_bytes(resident)
        per_brick = max(sizes) * (4 if shaded else 1)  # 2 bytes a texel, gradients 6 more
        budget = 3 * per_brick
        m = mapper(BRICK, budget)
        streamed = frames(scene, m)
        check(label + ": 8 bricks in both", len(sizes) == 8 and m.GetNumberOfVolumeBricks() == 8)
        check(label + ": effective budget %d = MaxMemoryInBytes x fraction" % budget,
              m.GetEffectiveMaxMemoryInBytes() == budget)
        check(label + ": all resident without a budget (EffectiveMaxMemoryInBytes %d, "
              "uploads after the first frame %s)" % (resident.GetEffectiveMaxMemoryInBytes(),
                                                     [u for _, u, _ in all_in[1:]]),
              resident.GetEffectiveMaxMemoryInBytes() == 0 and
              all(u == 0 for _, u, _ in all_in[1:]))
        for k, ((a, _, _), (b, up, peak)) in enumerate(zip(all_in, streamed)):
            check(label + ", frame %d: %s" % (k, same_text(k)), same(k, a, b))
            # (after the first: fewer than all 8, the most recently drawn released first)
            check(label + ", frame %d: %d brick uploads (streamed%s)"
                  % (k, up, ", fewer than 8" if k else ""), up > 0 and (k == 0 or up < 8))
            check(label + ", frame %d: resident peak %d <= budget %d" % (k, peak, budget),
                  0 < peak <= budget)
        check(label + ": gradients streamed with their bricks" if shaded else
              label + ": no gradient texture", (m.GetGradientTextureUploadCount() > 8)
              if shaded else m.GetGradientTextureMemorySize() == 0)
        check(label + ": no OpenGL error", m.GetGLErrorCount() == 0)
        check(label + ": no warning %s" % m.warnings.messages[:1], not m.warnings.messages)
        m.ReleaseGraphicsResources(scene.window)
        check(label + ": nothing left after ReleaseGraphicsResources",
              m.GetVolumeTextureMemorySize() == 0 and m.GetGradientTextureMemorySize() == 0)
        scene.window.Finalize()

    # A volume that fits one texture, with a budget of 60 % of it: bricks, streamed.
    scene = scene_of("sharp")
    one = mapper()
    single = frames(scene, one)
    whole = one.GetVolumeTextureMemorySize()
    budget = int(0.6 * whole)
    m = mapper(0, budget)
    streamed = frames(scene, m)
    n = m.GetNumberOfVolumeBricks()
    label = "one texture's volume, budget 60 %% (%d of %d bytes)" % (budget, whole)
    check(label + ": cut into %d bricks, each within the budget" % n,
          n >= 2 and max(brick_bytes(m)) <= budget and one.GetNumberOfVolumeBricks() == 1)
    for k, ((a, _, _), (b, up, peak)) in enumerate(zip(single, streamed)):
        p = R.psnr(b, a)
        check(label + ", frame %d: %.1f dB >= %g from one texture" % (k, p, SAME), p >= SAME)
        check(label + ", frame %d: %d uploads, resident peak %d <= %d" % (k, up, peak, budget),
              up > 0 and 0 < peak <= budget)
    check(label + ": continuous bricks", m.GetLastContinuousBricks())
    check(label + ": no OpenGL error, no warning",
          m.GetGLErrorCount() == 0 and not m.warnings.messages)
    scene.window.Finalize()

    # A budget smaller than any brick: one at a time, over the budget, one warning.
    scene = scene_of("sharp")
    resident = mapper(BRICK)
    all_in = frames(scene, resident)
    m = mapper(BRICK, 1000)
    streamed = frames(scene, m)
    label = "budget of 1000 bytes, 8 forced bricks"
    for k, ((a, _, _), (b, up, peak)) in enumerate(zip(all_in, streamed)):
        check(label + ", frame %d: %s (%.1f dB), %d uploads" % (k, same_text(k), R.psnr(b, a), up),
              same(k, a, b) and up >= 8)
        check(label + ", frame %d: one brick resident at a time (peak %d = largest %d)"
              % (k, peak, max(brick_bytes(m))), peak == max(brick_bytes(m)))
    warned = [w for w in m.warnings.messages if "MaxMemoryInBytes" in w]
    check(label + ": one warning (%d): %s" % (len(warned), warned[:1]), len(warned) == 1)
    check(label + ": no OpenGL error", m.GetGLErrorCount() == 0)
    scene.window.Finalize()

    failed = [c for c, ok in checks if not ok]
    print("%d checks, %d failed" % (len(checks), len(failed)))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
