"""Label-map masks with SmoothLabelsOn (issue 17 items 4, 5; docs/mapper.md "Masks").

With a label-map mask, SmoothLabelsOn picks the *mask's* label smoothly (the label of the
largest trilinear weight among the 8 mask voxels around a sample; the input's scalars
interpolated as the property says). The scene: TestMapperSmoothLabels' two-label sphere
as the mask (label 1 inside a voxelised sphere), the input a constant 1 under a
transparent main function, label 1 orange with opacity 0.3: so the picture is the
sphere's smooth label-1 region, the same as the float64 reference of the indicator's level
1/2 that TestMapperSmoothLabels uses.
1. Ours against that reference: at least LIMIT_REFERENCE dB, and closer than the nearest
   label map (SmoothLabelsOff); post-classification too.
2. Against the same sphere as a label volume rendered with SmoothLabelsOn: at least SAME
   dB (two ways to one picture).
3. In bricks (2 x 2 x 2): at least SAME dB from one texture.
4. The input interpolated linearly, not labelled: a ramp input under the label's
   colour function changes the picture as the ramp does (another picture than 1.).
"""
import sys

import numpy as np
import vtk
from vtk.util import numpy_support

from preintegration import reference as R
from preintegration import vtkPreIntegratedVolumeMapper as Mapper
from TestMapperComponents import ours_with_events as ours
from TestMapperSmoothLabels import sphere_image, sphere_property

LIMIT_REFERENCE = 40.0
SAME = 50.0  # dB between two renderings of one picture


def constant_input(template, values=None):
    out = vtk.vtkImageData()
    out.CopyStructure(template)
    n = template.GetNumberOfPoints()
    v = np.ones(n, np.float32) if values is None else values.astype(np.float32)
    out.GetPointData().SetScalars(numpy_support.numpy_to_vtk(v, deep=1))
    return out


def label_property():
    """The main functions transparent; label 1 orange, opacity 0.3 (sphere_property's)."""
    prop = vtk.vtkVolumeProperty()
    prop.SetInterpolationTypeToLinear()
    main = vtk.vtkPiecewiseFunction()
    main.AddPoint(0.0, 0.0)
    main.AddPoint(2.0, 0.0)
    prop.SetScalarOpacity(main)
    colour = vtk.vtkColorTransferFunction()
    colour.AddRGBPoint(0.0, 1.0, 0.6, 0.2)
    colour.AddRGBPoint(2.0, 1.0, 0.6, 0.2)
    prop.SetColor(colour)
    opacity = vtk.vtkPiecewiseFunction()
    opacity.AddPoint(0.0, 0.3)
    opacity.AddPoint(2.0, 0.3)
    label = vtk.vtkColorTransferFunction()
    label.AddRGBPoint(0.0, 1.0, 0.6, 0.2)
    label.AddRGBPoint(2.0, 1.0, 0.6, 0.2)
    prop.SetLabelColor(1, label)
    prop.SetLabelScalarOpacity(1, opacity)
    return prop


def masked(made, mask, **settings):
    return ours(made, MaskInput=mask, MaskType=Mapper.LabelMapMaskType, MaskBlendFactor=1.0,
                **settings)


def main():
    failures = []

    def check(ok, what):
        print("%s: %s" % ("ok" if ok else "FAILED", what))
        if not ok:
            failures.append(what)

    n, radius = 40, 14.0
    mask = sphere_image(n, radius)
    image = constant_input(mask)
    prop = label_property()
    scene = R.make_scene(image, prop, (160, 160), azimuth=30, elevation=20)
    indicator = sphere_image(n, radius, dtype=np.float32)
    ref = R.render_reference(scene.renderer, scene.volume, indicator, sphere_property(0.005),
                             size=scene.size)
    nearest, _ = R.render_with(masked([], mask), scene)
    pictures = {}
    for label, settings in (("pre-integrated", {}),
                            ("post-classification",
                             dict(ClassificationMode=Mapper.PostClassification))):
        made = []
        img, _ = R.render_with(masked(made, mask, SmoothLabels=1, **settings), scene)
        m, ev = made[0]
        pictures[label] = img
        p, pn = R.psnr(img, ref), R.psnr(nearest, ref)
        check(p >= LIMIT_REFERENCE and p > pn + 3.0 and not ev.errors and
              m.GetGLErrorCount() == 0,
              "%s: the smooth label map vs the reference of the indicator's level 1/2: "
              "%.2f dB (limit %.0f; the nearest label map %.2f)" % (label, p, LIMIT_REFERENCE, pn))
    smooth = pictures["pre-integrated"]

    # The same sphere as a label volume with smooth labels.
    volume_scene = R.make_scene(mask, sphere_property(0.0), (160, 160), azimuth=30,
                                elevation=20)
    as_volume, _ = R.render_with(ours([], SmoothLabels=1), volume_scene)
    p = R.psnr(smooth, as_volume)
    check(p >= SAME, "the smooth label map vs the sphere as a smooth label volume: %.2f dB "
          "(limit %.0f)" % (p, SAME))

    made = []
    bricked, _ = R.render_with(masked(made, mask, SmoothLabels=1, MaximumBrickSize=32), scene)
    m, ev = made[0]
    p = R.psnr(bricked, smooth)
    check(p >= SAME and m.GetNumberOfVolumeBricks() > 1 and not ev.errors and
          m.GetGLErrorCount() == 0,
          "in %d bricks: %.2f dB from one texture (limit %.0f)"
          % (m.GetNumberOfVolumeBricks(), p, SAME))

    # The input stays interpolated: a ramp under a label colour function that follows it.
    ramp = np.linspace(0.0, 2.0, n)[None, None, :] * np.ones((n, n, 1))
    scene.image = constant_input(mask, ramp.ravel())
    colour = vtk.vtkColorTransferFunction()
    colour.AddRGBPoint(0.0, 0.1, 0.2, 1.0)
    colour.AddRGBPoint(2.0, 1.0, 0.9, 0.1)
    prop.SetLabelColor(1, colour)
    made = []
    img, _ = R.render_with(masked(made, mask, SmoothLabels=1), scene)
    m, ev = made[0]
    left, right = img[:, :60].reshape(-1, 3), img[:, 100:].reshape(-1, 3)
    blue = left[left.max(1) > 20].mean(0) if (left.max(1) > 20).any() else np.zeros(3)
    red = right[right.max(1) > 20].mean(0) if (right.max(1) > 20).any() else np.zeros(3)
    check(blue[2] > blue[0] and red[0] > red[2] and not ev.errors,
          "a ramp input: the label's colour follows it across the sphere (left %s, right %s)"
          % (np.round(blue).astype(int).tolist(), np.round(red).astype(int).tolist()))
    print("%d failure(s)" % len(failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
