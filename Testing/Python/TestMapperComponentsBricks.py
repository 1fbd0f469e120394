"""Several channels on a volume in bricks (issue 17; docs/mapper.md "Components" and
"Volumes of any size").

Mixed independent components and dependent LA / RGBA data cut into forced bricks
(MaximumBrickSize 48: the 64^3 scenes in 2 x 2 x 2), each brick's texture the channels of
its texels normalised over the whole volume's ranges (or those given from outside), so a
brick reads what one texture would. Each case against the same scene in one texture:
at least SAME dB (issue 12's limit for bricks), several bricks, no error, no OpenGL error.
- mixed (TestMapperComponentsMixed's three-component volume): two components smooth,
  pre-integrated and post-classification; three components; nearest interpolation;
  shaded (a gradient texture per channel per brick; with nearest interpolation VTK's
  differences in the shader, per brick); maximum intensity; ranges given from outside
  (GetComponentRanges); one component shaded with nearest interpolation too;
- dependent (TestMapperComponentsDependent's scenes): LA float, RGBA unsigned char,
  RGBA double (normalised per component on the CPU: over the whole volume's ranges),
  RGBA float with sharp spikes, RGBA shaded;
- streamed (a resident budget of 3 of the 8 bricks, mixed and shaded): the frames of the
  bricks all resident (TestMapperBricksStreaming's rule), bricks uploaded every frame.
"""
import sys

import numpy as np
import vtk

from preintegration import reference as R
from preintegration import vtkPreIntegratedVolumeMapper as Mapper
from TestMapperBricksStreaming import frames, same
from TestMapperComponents import lit, three_components, with_image
from TestMapperComponents import ours_with_events as ours
from TestMapperComponentsDependent import la_scene, rgba_scene
from TestMapperComponentsMixed import mixed_property

SAME = 55.0  # dB, bricks against one texture (issue 12)
BRICK = 48


def main():
    failures = []

    def check(ok, what):
        print("%s: %s" % ("ok" if ok else "FAILED", what))
        if not ok:
            failures.append(what)

    def pair(label, scene, brick=BRICK, **settings):
        one, _ = R.render_with(ours([], **settings), scene)
        made = []
        bricked, _ = R.render_with(ours(made, MaximumBrickSize=brick, **settings), scene)
        m, ev = made[0]
        p = R.psnr(bricked, one)
        check(p >= SAME and m.GetNumberOfVolumeBricks() > 1 and lit(bricked) > 500 and
              not ev.errors and m.GetGLErrorCount() == 0,
              "%s: in %d bricks %.2f dB from one texture (limit %.0f)%s"
              % (label, m.GetNumberOfVolumeBricks(), p, SAME,
                 "; " + ev.errors[0][-160:] if ev.errors else ""))
        return m

    scene = R.standard_scene("rotated", "smooth", size=(128, 128), scalar_type="float32")
    base = scene.property
    multi, _ = three_components(scene.image)
    with_image(scene, multi, mixed_property(base, (1.0, 0.6, 0.0)))
    pair("mixed, two components", scene)
    pair("mixed, two components, post-classification", scene,
         ClassificationMode=Mapper.PostClassification)
    pair("mixed, maximum intensity", scene, BlendMode=vtk.vtkVolumeMapper.MAXIMUM_INTENSITY_BLEND)
    with_image(scene, multi, mixed_property(base, (0.8, 1.0, 0.5), (1.0, 1.5, 2.0)))
    pair("mixed, three components", scene)
    prop = mixed_property(base, (1.0, 0.6, 0.0))
    prop.SetInterpolationTypeToNearest()
    with_image(scene, multi, prop)
    pair("mixed, nearest interpolation", scene)
    prop = mixed_property(base, (1.0, 0.6, 0.0))
    prop.SetShade(0, 1)
    with_image(scene, multi, prop)
    pair("mixed, shaded", scene)
    streaming(check, scene)
    prop.SetInterpolationTypeToNearest()  # (VTK's nearest differences, per brick)
    pair("mixed, shaded, nearest interpolation", scene)
    prop.SetShade(0, 0)
    prop.SetInterpolationTypeToLinear()
    one = R.shaded_scene("gradient", "sharp", size=(128, 128), scalar_type="float32")
    one.property.SetInterpolationTypeToNearest()
    pair("one component, shaded, a gradient opacity, nearest interpolation", one, brick=32)

    def fixed(m):
        r = m.GetComponentRanges()
        r.SetRange(0, 40.0, 200.0)  # (the data: 0 .. 255 both; values outside clamped)
        r.SetRange(1, 30.0, 180.0)
    one, _ = R.render_with(with_ranges(fixed), scene)
    made = []
    bricked, _ = R.render_with(with_ranges(fixed, made, MaximumBrickSize=BRICK), scene)
    plain, _ = R.render_with(ours([], MaximumBrickSize=BRICK), scene)
    p = R.psnr(bricked, one)
    check(p >= SAME and made[0].GetNumberOfVolumeBricks() > 1 and R.psnr(bricked, plain) < 45,
          "mixed, ranges given from outside: in bricks %.2f dB from one texture with them "
          "(limit %.0f), another picture than the data's ranges (%.2f dB)"
          % (p, SAME, R.psnr(bricked, plain)))

    for label, dep in (("LA float", la_scene()), ("RGBA uchar", rgba_scene("uchar")),
                       ("RGBA double", rgba_scene("double")),
                       ("RGBA float, sharp", rgba_scene("float", "sharp"))):
        pair("dependent, " + label, dep)
    dep = rgba_scene("uchar")
    dep.volume.GetProperty().SetShade(0, 1)
    pair("dependent, RGBA uchar, shaded", dep)
    print("%d failure(s)" % len(failures))
    return 1 if failures else 0


def with_ranges(fixed, made=None, **settings):
    def make():
        m = Mapper()
        m.CheckGLErrorsOn()
        for k, v in settings.items():
            getattr(m, "Set" + k)(v)
        fixed(m)
        if made is not None:
            made.append(m)
        return m
    return make


def streaming(check, scene):
    """Mixed shaded components streamed through 3 of their 8 bricks."""
    resident = ours([], MaximumBrickSize=BRICK, AutoAdjustSampleDistances=0)()
    all_frames = frames(scene, resident)
    sizes = [resident.GetVolumeBrickMemorySize(i)
             for i in range(resident.GetNumberOfVolumeBricks())]
    gradients = resident.GetGradientTextureMemorySize()
    budget = int(3 * (sum(sizes) + gradients) / len(sizes))
    made = []
    streamed = ours(made, MaximumBrickSize=BRICK, AutoAdjustSampleDistances=0,
                    MaxMemoryInBytes=budget, MaxMemoryFraction=1.0)()
    got = frames(scene, streamed)
    m, ev = made[0]
    identical = all(same(k, a[0], b[0]) for k, (a, b) in enumerate(zip(all_frames, got)))
    uploads = [g[1] for g in got[1:]]
    check(identical and min(uploads) > 0 and all(a[1] == 0 for a in all_frames[1:]) and
          gradients > 0 and not ev.errors and m.GetGLErrorCount() == 0,
          "mixed shaded components streamed (budget %d bytes of %d): the resident frames "
          "(%s), uploads per frame %s" % (budget, sum(sizes) + gradients, identical, uploads))


if __name__ == "__main__":
    sys.exit(main())
