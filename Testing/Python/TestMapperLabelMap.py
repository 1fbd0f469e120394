"""Label-map masks (SetMaskTypeToLabelMap; docs/mapper.md "Masks") in every mode.

The scene of TestGPURayCastCompositeMask (TestVTKMaskPorts.py: the phantom, a grid
checkerboard of labels 1 and 2 with their own colours), ours at the defaults against
VTK's ray caster at 0.05 voxel with the label opacities corrected for its step (see
TestVTKMaskPorts.py), in post-classification, with nearest interpolation, shaded,
cropped, clipped, with MaskBlendFactor 0.5, with label gradient opacities (label 1's
alone; with a main one, shaded), with a label without functions and a main gradient
opacity (VTK: the main functions, no G; alone and at MaskBlendFactor 0.5): each at least
LIMIT dB, or where the mode's own agreement without the mask is below LIMIT + MASK_COST,
within MASK_COST dB of it; MaskBlendFactor 0 renders the unmasked picture exactly; a
label function changed remakes the tables (another picture), an unchanged frame remakes
none; the mask removed releases the label tables; empty-space skipping by every label's
opacity. (In bricks: TestMapperMaskBricks.py.)
"""
import sys

import numpy as np
import vtk

from preintegration import reference as R
from preintegration import vtkPreIntegratedVolumeMapper as Mapper
import TestVTKMaskPorts as P

LIMIT = 45.0
MASK_COST = 2.0


def render(cls, settings, masked, modify=None):
    voxel = 1.0
    build = P.composite_mask(None)
    settle = P.vtk_fine(voxel) if cls is not Mapper else (lambda m: None)
    win, ren, m, prop, keep = build(cls, settle)
    events = P.Events(m)
    if cls is Mapper:
        m.CheckGLErrorsOn()
    for k, v in settings.items():
        if k == "Clip":
            plane = vtk.vtkPlane()
            plane.SetOrigin(*m.GetInput().GetCenter())
            plane.SetNormal(0.3, 1.0, 0.2)
            m.AddClippingPlane(plane)
            keep.append(plane)
        elif k in ("Shade", "InterpolationType"):
            getattr(prop, "Set" + k)(v)
        elif hasattr(m, "Set" + k):  # (VTK's has no ClassificationMode: per sample)
            getattr(m, "Set" + k)(v)
    if not masked:
        m.SetMaskInput(None)
    elif cls is not Mapper:
        keep.append(P.vtk_labels_corrected(prop, m.GetSampleDistance()))
    if modify:
        modify(m, prop)
    win.Render()
    return R.grab_rgb(win), (win, m, prop, keep, events)


def label_gradient_opacity(main_too):
    """A modify for render: label 1 a gradient opacity of its own (and the main property
    another with main_too); label 2 none."""
    def modify(m, prop):
        label = vtk.vtkPiecewiseFunction()
        label.AddPoint(0.0, 0.0)
        label.AddPoint(60.0, 1.0)
        prop.SetLabelGradientOpacity(1, label)
        if main_too:
            main = vtk.vtkPiecewiseFunction()
            main.AddPoint(0.0, 0.2)
            main.AddPoint(30.0, 1.0)
            prop.SetGradientOpacity(main)
    return modify


KEEP = []  # (what the modify hooks make, kept alive for the render)


def unlisted_label(m, prop, value=3):
    """A modify for render: a block of the mask set to label 3, which has no functions of
    its own, and a main gradient opacity. VTK 9.1 draws label 3 with the main colour and
    opacity but as a labelled voxel: without the main gradient opacity (its label G is a
    row of ones); so does ours (vtkPreIntegrationLabelMap::GetOtherLayer). VTK's side
    gets label 3 functions equal to the main ones, its opacity corrected for its step as
    the other labels' (a label with functions and no gradient opacity: the same rule)."""
    from vtk.util import numpy_support
    mask = m.GetMaskInput()
    if mask is not None:  # (the unmasked picture: the main gradient opacity alone)
        nx, ny, nz = mask.GetDimensions()
        values = numpy_support.vtk_to_numpy(mask.GetPointData().GetScalars()).copy()
        values = values.reshape(nz, ny, nx)
        values[nz // 4:3 * nz // 4, ny // 3:ny, nx // 5:3 * nx // 5] = value
        out = vtk.vtkImageData()
        out.CopyStructure(mask)
        out.GetPointData().SetScalars(numpy_support.numpy_to_vtk(values.ravel(), deep=1))
        m.SetMaskInput(out)
        KEEP.append(out)
    main = vtk.vtkPiecewiseFunction()
    main.AddPoint(0.0, 0.2)
    main.AddPoint(30.0, 1.0)
    prop.SetGradientOpacity(main)
    KEEP.append(main)
    if not isinstance(m, Mapper):
        opacity = P.corrected(prop.GetScalarOpacity(), m.GetSampleDistance(),
                              prop.GetScalarOpacityUnitDistance())
        prop.SetLabelColor(3, prop.GetRGBTransferFunction())
        prop.SetLabelScalarOpacity(3, opacity)
        KEEP.append(opacity)


def main():
    failures = []

    def check(ok, what):
        print("%s: %s" % ("ok" if ok else "FAILED", what))
        if not ok:
            failures.append(what)

    b = R.phantom_volume((64, 64, 80)).GetBounds()
    crop = [b[0] + 0.2 * (b[1] - b[0]), b[1], b[2], b[2] + 0.8 * (b[3] - b[2]), b[4], b[5]]
    modes = (("pre-integrated", {}),
             ("post-classification", dict(ClassificationMode=Mapper.PostClassification)),
             ("nearest interpolation", dict(InterpolationType=vtk.VTK_NEAREST_INTERPOLATION)),
             ("shaded", dict(Shade=1)),
             ("cropped", dict(Cropping=1, CroppingRegionFlags=vtk.VTK_CROP_SUBVOLUME,
                              CroppingRegionPlanes=crop)),
             ("clipped", dict(Clip=1)),
             ("MaskBlendFactor 0.5", dict(MaskBlendFactor=0.5)),
             # Label gradient opacities (VTK 9.1: a labelled voxel takes its label's G, 1
             # without one, and never the main one): label 1's alone, unlit; with a main
             # gradient opacity (the unlabelled voxels') and shading.
             ("label gradient opacity", {}, label_gradient_opacity(False)),
             ("label and main gradient opacity, shaded", dict(Shade=1),
              label_gradient_opacity(True)),
             ("label gradient opacity, MaskBlendFactor 0.5", dict(MaskBlendFactor=0.5),
              label_gradient_opacity(True)),
             # A mask value without functions, with a main gradient opacity (VTK 9.1: the
             # main functions, no G), alone and at MaskBlendFactor 0.5.
             ("an unlisted label, a main gradient opacity", {}, unlisted_label),
             ("an unlisted label, a main gradient opacity, MaskBlendFactor 0.5",
              dict(MaskBlendFactor=0.5), unlisted_label))
    for label, settings, *modify in modes:
        modify = modify[0] if modify else None
        ours, st = render(Mapper, settings, True, modify)
        ref, _ = render(vtk.vtkGPUVolumeRayCastMapper, settings, True, modify)
        plain, _ = render(Mapper, settings, False, modify)
        plain_ref, _ = render(vtk.vtkGPUVolumeRayCastMapper, settings, False, modify)
        p, p0 = R.psnr(ours, ref), R.psnr(plain, plain_ref)
        limit = min(LIMIT, p0 - MASK_COST)
        if label == "cropped":
            # As TestMapperMask: VTK 9.1 places its cropping planes up to half a voxel off
            # (docs/mapper.md); the differences lie along the planes only, where the label
            # grid's lines make them larger than without the mask.
            limit = 38.0
        m, events = st[1], st[4]
        changed = int(np.count_nonzero(np.abs(ours.astype(int) - plain).sum(-1) > 30))
        check(p >= limit and changed > 2000 and not events.errors and m.GetGLErrorCount() == 0,
              "%s: %.2f dB vs VTK with the label map (%.2f without; limit %.1f), %d pixels "
              "differ from the unmasked picture" % (label, p, p0, limit, changed))

    # The unlisted label is drawn without the main gradient opacity, as VTK draws it: ours
    # is closer to VTK's picture of it than to VTK's picture with that block unlabelled (0,
    # which takes the main G), and those two differ (VTK 9.1: 22.8 dB; 9.7: 47.9, its
    # label's picture there nearer the main G's: ours 55.0 dB from it, 47.0 from the other).
    ours, _ = render(Mapper, {}, True, unlisted_label)
    ref, _ = render(vtk.vtkGPUVolumeRayCastMapper, {}, True, unlisted_label)
    zero, _ = render(vtk.vtkGPUVolumeRayCastMapper, {}, True,
                     lambda m, prop: unlisted_label(m, prop, 0))
    p, q = R.psnr(ours, ref), R.psnr(ours, zero)
    check(p >= q + 3.0 and R.psnr(ref, zero) < 50.0,
          "an unlisted label without the main G: %.2f dB from VTK's picture, %.2f from VTK's "
          "with the block unlabelled (which is %.2f dB from the first)"
          % (p, q, R.psnr(ref, zero)))

    # The label gradient opacity is applied, by both: without it each picture is another.
    for cls in (Mapper, vtk.vtkGPUVolumeRayCastMapper):
        with_go, _ = render(cls, {}, True, label_gradient_opacity(False))
        without, _ = render(cls, {}, True)
        moved = int(np.count_nonzero(np.abs(with_go.astype(int) - without).sum(-1) > 30))
        check(moved > 2000 and R.psnr(with_go, without) < 35.0,
              "%s: label 1's gradient opacity changes %d pixels (%.1f dB from the picture "
              "without it)" % (cls.__name__, moved, R.psnr(with_go, without)))

    zero, st = render(Mapper, dict(MaskBlendFactor=0.0), True)
    plain, _ = render(Mapper, {}, False)
    check(np.array_equal(zero, plain) and not st[4].errors,
          "MaskBlendFactor 0: the unmasked picture exactly (as VTK: the mask ignored)")

    first, (win, m, prop, keep, events) = render(Mapper, {}, True)
    tables = m.GetTableUploadCount()
    memory = m.GetOtherGraphicsMemorySize()
    win.Render()
    same = R.grab_rgb(win)
    check(m.GetTableUploadCount() == tables and np.array_equal(same, first),
          "an unchanged frame remakes no table (%d tables made)" % tables)
    prop.GetLabelColor(2).AddRGBPoint(200.0, 0.0, 0.0, 1.0)
    win.Render()
    second = R.grab_rgb(win)
    check(m.GetTableUploadCount() > tables and not np.array_equal(first, second),
          "label 2's colour changed: its tables remade (%d -> %d), another picture" % (
              tables, m.GetTableUploadCount()))
    m.SetMaskInput(None)
    win.Render()
    check(m.GetOtherGraphicsMemorySize() < memory,
          "the mask removed: the mask and label tables released (%d -> %d bytes)" % (
              memory, m.GetOtherGraphicsMemorySize()))

    # Empty-space skipping classifies the bricks by every label's opacity: with the main
    # opacity 0 everywhere, the labels still show, as without skipping (the labels' opacity
    # 0 below 60, so that the air's bricks are skipped).
    def invisible_main(m, prop):
        zero, tissue = vtk.vtkPiecewiseFunction(), vtk.vtkPiecewiseFunction()
        zero.AddPoint(0.0, 0.0)
        zero.AddPoint(255.0, 0.0)
        for x, a in ((0.0, 0.0), (60.0, 0.0), (240.0, 1.0)):
            tissue.AddPoint(x, a)
        for label in (1, 2):
            prop.SetLabelScalarOpacity(label, tissue)
        prop.SetScalarOpacity(zero)
    skipped, st = render(Mapper, {}, True, invisible_main)
    unskipped, _ = render(Mapper, dict(SkipEmptySpace=0), True, invisible_main)
    fraction = st[1].GetLastSkippedBrickFraction()
    p = R.psnr(skipped, unskipped)
    check(p >= 70.0 and P.lit(skipped, skipped[0, 0].astype(int)) > 5000 and fraction > 0.2,
          "empty-space skipping with a label map (main opacity 0): the labels shown, %.2f dB "
          "against skipping off (>= 70, as TestMapperComponentsMixed), %.0f %% of the bricks "
          "skipped" % (p, 100 * fraction))

    print("%d failure(s)" % len(failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
