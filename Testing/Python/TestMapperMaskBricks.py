"""Masks on a volume in bricks (issue 17, item 4; docs/mapper.md "Masks" and "Volumes of
any size").

A volume cut into bricks (MaximumBrickSize: 2 x 2 x 2 bricks) has its mask cut into the
same bricks, ghost texels included. Each case renders the same scene with the mask in one
texture and in bricks; asserted: at least SAME dB between the two (issue 12's limit for
bricks against one texture), the mask applied in bricks (the bricked picture differs from
the bricked picture without the mask in more than CHANGED pixels), several bricks, no
error, no OpenGL error.
1. Binary masks (TestMapperMask's scene: the rotated phantom, a sphere and a half box):
   pre-integrated, post-classification, shaded, nearest interpolation; maximum and
   average intensity (on TestMapperMask's wavelet).
2. Label maps (TestMapperLabelMap's scene: TestGPURayCastCompositeMask's checkerboard of
   labels 1 and 2, the camera a little off its axis): pre-integrated, shaded with label and main gradient opacities,
   nearest interpolation, MaskBlendFactor 0.5.
3. Smooth labels in bricks (TestMapperSmoothLabels' two-label sphere, unlit and shaded;
   labels 1 and 5 side by side: none of the absent label 3).
4. Streaming: a resident budget of 3 of the 8 bricks. The frames (before and after a turn
   of the camera) as TestMapperBricksStreaming's: identical to the same bricks all
   resident (the first >= 55 dB), bricks uploaded again in
   every frame, the mask's resident bytes within the budget's share (as many texels as
   the budget holds volume texels, plus the brick drawn).
5. The mask changed in bricks: the picture of a new mapper with the new mask exactly;
   removed: the unmasked picture exactly and the mask's textures released.
"""
import sys

import numpy as np
import vtk

from preintegration import reference as R
from preintegration import vtkPreIntegratedVolumeMapper as Mapper
from TestMapperBricksStreaming import frames, same
from TestMapperComponents import ours_with_events
from TestMapperMask import mask_image, wavelet_scene
from TestMapperNearestLabels import green, label_property, label_volume
from TestMapperSmoothLabels import sphere_image, sphere_property
import TestMapperLabelMap as L

SAME = 55.0  # dB, bricks against one texture (issue 12)
CHANGED = 300
BRICK = 48  # texels per axis: a 64^3 (64 x 64 x 80) volume in 2 x 2 x 2 bricks


def differs(a, b):
    return int(np.count_nonzero(np.abs(a.astype(int) - b).sum(-1) > 6))


def pair_check(check, label, one, bricked, plain, m, events):
    p = R.psnr(bricked, one)
    changed = differs(bricked, plain)
    bricks = m.GetNumberOfVolumeBricks()
    check(p >= SAME and changed > CHANGED and bricks > 1 and not events.errors and
          m.GetGLErrorCount() == 0,
          "%s: in %d bricks %.2f dB from one texture (limit %.0f), the mask changes %d "
          "pixels%s" % (label, bricks, p, SAME, changed,
                        "; errors: %s" % events.errors[0][-120:] if events.errors else ""))


def binary(check):
    scene = R.standard_scene("rotated", "sharp", size=(128, 128), scalar_type="float32")
    mask = mask_image(scene.image)
    prop = scene.property
    cases = (("binary, pre-integrated", {}, None),
             ("binary, post-classification",
              dict(ClassificationMode=Mapper.PostClassification), None),
             ("binary, shaded", {}, lambda: R.shade_property(prop)),
             ("binary, nearest interpolation", {}, prop.SetInterpolationTypeToNearest))
    for label, settings, change in cases:
        if change:
            change()
        pair(check, label, scene, mask, settings)
        prop.ShadeOff()
        prop.SetInterpolationTypeToLinear()
    streaming(check, scene, mask)
    changes(check, scene, mask)
    # The intensity modes on TestMapperMask's wavelet (its extent moved to start at 0).
    scene = wavelet_scene()
    mask = mask_image(scene.image)
    for name in ("maximum", "average"):
        mode = getattr(vtk.vtkVolumeMapper, name.upper() + "_INTENSITY_BLEND")
        pair(check, "binary, %s intensity" % name, scene, mask, dict(BlendMode=mode))


def pair(check, label, scene, mask, settings):
    """The scene with the binary mask in one texture and in bricks, and in bricks without it."""
    made = []
    binary = dict(MaskType=Mapper.BinaryMaskType, MaskInput=mask)
    one, _ = R.render_with(ours_with_events([], **binary, **settings), scene)
    bricked, _ = R.render_with(
        ours_with_events(made, MaximumBrickSize=BRICK, **binary, **settings), scene)
    plain, _ = R.render_with(ours_with_events([], MaximumBrickSize=BRICK, **settings), scene)
    pair_check(check, label, one, bricked, plain, *made[0])


def oblique(settings, masked, modify):
    """TestMapperLabelMap's picture, the camera turned off its axis-aligned view: along
    it, rays run within the label grid's texel faces, where nearest sampling takes either
    side by rounding, which differs between a brick's texture coordinates and the whole
    texture's."""
    _, st = L.render(Mapper, settings, masked, modify)
    win = st[0]
    cam = win.GetRenderers().GetFirstRenderer().GetActiveCamera()
    cam.Azimuth(9.0)
    cam.Elevation(6.0)
    win.Render()
    return R.grab_rgb(win), st


def label_maps(check):
    cases = (("label map, pre-integrated", {}, None),
             ("label map, shaded, label and main gradient opacities", dict(Shade=1),
              L.label_gradient_opacity(True)),
             ("label map, nearest interpolation",
              dict(InterpolationType=vtk.VTK_NEAREST_INTERPOLATION), None),
             ("label map, MaskBlendFactor 0.5", dict(MaskBlendFactor=0.5), None))
    for label, settings, modify in cases:
        one, _ = oblique(settings, True, modify)
        bricked, st = oblique(dict(settings, MaximumBrickSize=BRICK), True, modify)
        plain, _ = oblique(dict(settings, MaximumBrickSize=BRICK), False, modify)
        pair_check(check, label, one, bricked, plain, st[1], st[4])


def smooth_labels(check):
    labels = sphere_image(40, 14.0)
    scene = R.make_scene(labels, sphere_property(0.0), (160, 160), azimuth=30, elevation=20)
    made = []
    one, _ = R.render_with(ours_with_events([], SmoothLabels=1), scene)
    bricked, _ = R.render_with(ours_with_events(made, SmoothLabels=1, MaximumBrickSize=32),
                               scene)
    nearest, _ = R.render_with(ours_with_events([], MaximumBrickSize=32), scene)
    m, events = made[0]
    p = R.psnr(bricked, one)
    check(p >= SAME and m.GetNumberOfVolumeBricks() > 1 and differs(bricked, nearest) > 100
          and not events.errors and m.GetGLErrorCount() == 0,
          "smooth labels in %d bricks: %.2f dB from one texture (limit %.0f), %d pixels "
          "from nearest labels" % (m.GetNumberOfVolumeBricks(), p, SAME,
                                   differs(bricked, nearest)))
    # Shaded by the occupancy gradient (32 texels around a sample: the ghosts hold them).
    prop = sphere_property(0.0)
    R.shade_property(prop)
    scene = R.make_scene(labels, prop, (160, 160), azimuth=30, elevation=20)
    made = []
    one, _ = R.render_with(ours_with_events([], SmoothLabels=1), scene)
    bricked, _ = R.render_with(ours_with_events(made, SmoothLabels=1, MaximumBrickSize=32),
                               scene)
    m, events = made[0]
    p = R.psnr(bricked, one)
    check(p >= SAME and m.GetNumberOfVolumeBricks() > 1 and not events.errors and
          m.GetGLErrorCount() == 0 and m.GetGradientTextureMemorySize() == 0,
          "smooth labels shaded in %d bricks: %.2f dB from one texture (limit %.0f), no "
          "gradient texture" % (m.GetNumberOfVolumeBricks(), p, SAME))
    scene = R.make_scene(label_volume(), label_property(True), (160, 160), azimuth=70,
                         elevation=20, zoom=1.2)
    made = []
    img, _ = R.render_with(ours_with_events(made, SmoothLabels=1, MaximumBrickSize=36), scene)
    check(green(img) == 0 and img.max() > 40 and made[0][0].GetNumberOfVolumeBricks() > 1,
          "smooth labels 1 and 5 in %d bricks: no pixel of the absent label 3 (%d)"
          % (made[0][0].GetNumberOfVolumeBricks(), green(img)))


def streaming(check, scene, mask):
    made = []
    resident = ours_with_events(made, MaskType=Mapper.BinaryMaskType, MaskInput=mask,
                                MaximumBrickSize=BRICK, AutoAdjustSampleDistances=0)()
    all_frames = frames(scene, resident)
    n = resident.GetNumberOfVolumeBricks()
    sizes = [resident.GetVolumeBrickMemorySize(i) for i in range(n)]
    extents = []
    for i in range(n):
        e = [0] * 6
        resident.GetVolumeBrickExtent(i, e)
        extents.append((e[1] - e[0] + 1) * (e[3] - e[2] + 1) * (e[5] - e[4] + 1))
    texel = sizes[0] // extents[0]
    mask_all = resident.GetOtherGraphicsMemorySize()
    budget = int(sum(sorted(sizes)[-3:]))
    made = []
    streamed = ours_with_events(made, MaskType=Mapper.BinaryMaskType, MaskInput=mask,
                                MaximumBrickSize=BRICK, AutoAdjustSampleDistances=0,
                                MaxMemoryInBytes=budget, MaxMemoryFraction=1.0)()
    got = frames(scene, streamed)
    m, events = made[0]
    identical = all(same(k, a[0], b[0]) for k, (a, b) in enumerate(zip(all_frames, got)))
    uploads = [g[1] for g in got[1:]]
    saved = mask_all - m.GetOtherGraphicsMemorySize()
    # The mask's resident bytes: at most budget / texel bytes, plus one brick drawn over.
    bound = sum(extents) - budget // texel - max(extents)
    check(identical and min(uploads) > 0 and all(a[1] == 0 for a in all_frames[1:]) and
          saved >= bound and not events.errors and m.GetGLErrorCount() == 0,
          "streamed (budget %d bytes, %d bricks): the all-resident frames exactly (%s), "
          "uploads per frame %s (all resident: %s), the mask's resident bytes %d below "
          "all resident (at least %d)" % (budget, n, identical, uploads,
                                          [a[1] for a in all_frames[1:]], saved, bound))


def changes(check, scene, mask):
    other = mask_image(scene.image, half_axis=1, radius=0.2)
    made = []
    f = ours_with_events(made, MaskType=Mapper.BinaryMaskType, MaskInput=mask,
                         MaximumBrickSize=BRICK)
    first, _ = R.render_with(f, scene)
    m, events = made[0]
    with_mask = m.GetOtherGraphicsMemorySize()
    m.SetMaskInput(other)
    scene.window.Render()
    changed = R.grab_rgb(scene.window)
    fresh, _ = R.render_with(ours_with_events([], MaskType=Mapper.BinaryMaskType,
                                              MaskInput=other, MaximumBrickSize=BRICK), scene)
    scene.volume.SetMapper(m)
    m.SetMaskInput(None)
    scene.window.Render()
    removed = R.grab_rgb(scene.window)
    unmasked, _ = R.render_with(ours_with_events([], MaximumBrickSize=BRICK), scene)
    check(np.array_equal(changed, fresh) and differs(changed, first) > CHANGED and
          np.array_equal(removed, unmasked) and m.GetOtherGraphicsMemorySize() < with_mask and
          not events.errors,
          "in bricks, the mask changed: a new mapper's picture with it exactly (%d pixels "
          "changed); removed: the unmasked picture exactly, %d -> %d bytes"
          % (differs(changed, first), with_mask, m.GetOtherGraphicsMemorySize()))


def main():
    failures = []

    def check(ok, what):
        print("%s: %s" % ("ok" if ok else "FAILED", what))
        if not ok:
            failures.append(what)

    binary(check)
    label_maps(check)
    smooth_labels(check)
    print("%d failure(s)" % len(failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
