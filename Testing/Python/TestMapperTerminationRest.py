"""Early ray termination rests where almost no ray ends, and only there.

usage: TestMapperTerminationRest.py

The last termination mask of a frame counts the pixels that became opaque; where fewer
than 2 % of the sliced pixels did, the next 7 frames draw no masks and no stencil test,
then it is tried again, and 3 frames after a change of the mapper, the property or the
data, when that is sooner (docs/mapper.md, "Early ray termination"). On the standard rt scene (160 x 160, n = 64)
rendered 18 frames by one mapper, asserted:

- a transparent TF (peak opacity 0.05, no ray ends): frame 1 terminates, frames 2-8 rest
  (GetLastEarlyRayTermination off, no masks), frame 9 tries again, 10-16 rest; a resting
  frame is the picture of EarlyRayTermination off, exactly; a change of the opacity
  function in a rest (before frame 4) cuts it to 3 frames (frame 7 tries again); a change
  before every frame tries once in 5 frames (not on every frame);
- an opaque TF (a ramp to 1, most rays end): every frame terminates, with masks, and
  each frame is the picture of the first mapper's frame of that view within 50 dB of
  termination off;
- no OpenGL error.
"""
import sys

import vtk

from preintegration import reference as R
from preintegration import vtkPreIntegratedVolumeMapper
from TestMapperTermination import opaque

FRAMES = 18
REST = 7  # the mapper's TerminationRestFrames
REST_AFTER_CHANGE = 3  # its TerminationRestAfterChange
ON_VS_OFF = 50.0


def transparent(scene):
    lo, hi = scene.image.GetScalarRange()
    otf = vtk.vtkPiecewiseFunction()
    otf.AddPoint(lo, 0.0)
    otf.AddPoint(lo + 0.5 * (hi - lo), 0.05)
    otf.AddPoint(hi, 0.0)
    scene.volume.GetProperty().SetScalarOpacity(otf)
    return scene


def frames(scene, on, modify_at=None):
    """(terminated, masks, image) of each of FRAMES frames, the camera turning 2 deg."""
    m = vtkPreIntegratedVolumeMapper()
    m.SetEarlyRayTermination(on)
    m.AutoAdjustSampleDistancesOff()
    m.CheckGLErrorsOn()
    m.SetInputData(scene.image)
    scene.volume.SetMapper(m)
    cam = scene.renderer.GetActiveCamera()
    out = []
    for i in range(FRAMES):
        if modify_at is not None and (i == modify_at or (modify_at < 0 and i > 0)):
            scene.volume.GetProperty().GetScalarOpacity().Modified()
        cam.Azimuth(2.0)
        scene.window.Render()
        out.append((m.GetLastEarlyRayTermination(), m.GetLastNumberOfTerminationPasses(),
                    R.grab_rgb(scene.window)))
        if m.GetGLErrorCount():
            raise SystemExit("OpenGL error in frame %d" % i)
    cam.Azimuth(-2.0 * FRAMES)
    return out


def main():
    checks = []
    scene = transparent(R.standard_scene("rt", "smooth", (160, 160), 64))
    on, off = frames(scene, 1), frames(scene, 0)
    pattern = "".join("T" if t else "." for t, _, _ in on)
    print("transparent: %s" % pattern)
    expected = ("T" + "." * REST) * 2 + "T" + "." * (FRAMES - 2 * (REST + 1) - 1)
    checks.append(("transparent: terminates, rests %d frames, tries again (%s)"
                   % (REST, expected), pattern == expected))
    checks.append(("transparent: a resting frame draws no mask",
                   all(masks == 0 for t, masks, _ in on if not t)))
    worst = min(R.psnr(a[2], b[2]) for a, b in zip(on, off))
    print("transparent: on vs off, worst frame %.2f dB" % worst)
    checks.append(("transparent: every frame is the picture without termination",
                   worst == float("inf")))
    changed = frames(scene, 1, modify_at=3)
    pattern = "".join("T" if t else "." for t, _, _ in changed)
    print("transparent, opacity changed before frame 4: %s" % pattern)
    expected = "T" + "." * (3 - 1 + REST_AFTER_CHANGE) + "T" + "." * REST + "T"
    checks.append(("transparent: a change of the opacity function cuts the rest to %d "
                   "frames (%s)" % (REST_AFTER_CHANGE, expected), pattern.startswith(expected)))
    always = frames(scene, 1, modify_at=-1)
    pattern = "".join("T" if t else "." for t, _, _ in always)
    print("transparent, opacity changed before every frame: %s" % pattern)
    expected = (("T" + "." * (REST_AFTER_CHANGE + 1)) * FRAMES)[:FRAMES]
    checks.append(("transparent: a change before every frame tries once in %d frames (%s)"
                   % (REST_AFTER_CHANGE + 2, expected), pattern == expected))

    scene = opaque(R.standard_scene("rt", "smooth", (160, 160), 64))
    on, off = frames(scene, 1), frames(scene, 0)
    print("opaque: %s, masks %s" % ("".join("T" if t else "." for t, _, _ in on),
                                    [masks for _, masks, _ in on]))
    checks.append(("opaque: every frame terminates, with masks",
                   all(t and masks > 0 for t, masks, _ in on)))
    worst = min(R.psnr(a[2], b[2]) for a, b in zip(on, off))
    print("opaque: on vs off, worst frame %.2f dB" % worst)
    checks.append(("opaque: on vs off >= %g dB on every frame" % ON_VS_OFF, worst >= ON_VS_OFF))
    for c, ok in checks:
        print("%-4s %s" % ("ok" if ok else "FAIL", c))
    return 0 if all(ok for _, ok in checks) else 1


if __name__ == "__main__":
    sys.exit(main())
