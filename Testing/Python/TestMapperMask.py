"""Binary masks (SetMaskInput, SetMaskTypeToBinary; docs/mapper.md "Masks").

The rotated phantom (float copy) with a binary mask (unsigned char: 1 inside a sphere off
the centre and in one half of the box, 0 elsewhere; so that the mask cuts through visible
tissue along curved and flat boundaries), against VTK's vtkGPUVolumeRayCastMapper with
the same mask at sample distance 0.05 (VTK reads the mask with nearest interpolation and
skips the samples where it is 0), ours at the defaults: pre-integrated, post-classification,
shaded, cropped, nearest interpolation; the mask changed (uploaded again, another
picture), removed (the unmasked picture exactly); the maximum, minimum, average and
additive intensity modes with the mask (pre-integrated and post-classification, on the
wavelet under its smooth function, whose every sample is in the range: VTK skips a masked
sample in every mode), each against VTK in that mode within MASK_COST of the unmasked
pair and changed by the mask; and what is refused with an error and a black picture: a
mask of another size, a mask on RGBA data (masks in bricks: TestMapperMaskBricks.py; in
the isosurface mode: TestMapperMaskIsoSurface.py). A label-map mask in the four intensity
modes is ignored with a warning, as VTK 9.1 ignores it (its picture there is the unmasked
one, checked).
"""
import sys

import numpy as np
import vtk
from vtk.util import numpy_support

from preintegration import reference as R
from preintegration import vtkPreIntegratedVolumeMapper as Mapper
from TestMapperComponents import lit, ours_with_events, with_image

FINE = 0.05
LIMIT = 45.0
LIMIT_SHADED = 45.0
MASK_COST = 2.0


def mask_image(image, half_axis=0, radius=0.3):
    nx, ny, nz = image.GetDimensions()
    z, y, x = np.mgrid[0:nz, 0:ny, 0:nx].astype(np.float64)
    c = (0.6 * nx, 0.45 * ny, 0.5 * nz)
    sphere = (x - c[0]) ** 2 + (y - c[1]) ** 2 + (z - c[2]) ** 2 <= (radius * nx) ** 2
    half = (x, y, z)[half_axis] < 0.42 * (nx, ny, nz)[half_axis]
    out = vtk.vtkImageData()
    out.CopyStructure(image)
    arr = numpy_support.numpy_to_vtk((sphere | half).astype(np.uint8).ravel(), deep=1)
    arr.SetName("mask")
    out.GetPointData().SetScalars(arr)
    return out


def ours(made, mask, **settings):
    """Our mapper with a binary mask (settings may change its type)."""
    return ours_with_events(made, **dict(dict(MaskType=Mapper.BinaryMaskType, MaskInput=mask),
                                         **settings))


def vtk_fine(mask, **settings):
    base = R.gpu_raycast_factory(FINE)

    def make():
        m = base()
        m.SetMaskTypeToBinary()
        m.SetMaskInput(mask)
        for k, v in settings.items():
            getattr(m, "Set" + k)(v)
        return m
    return make


def main():
    failures = []

    def check(ok, what):
        print("%s: %s" % ("ok" if ok else "FAILED", what))
        if not ok:
            failures.append(what)

    scene = R.standard_scene("rotated", "sharp", size=(128, 128), scalar_type="float32")
    mask = mask_image(scene.image)
    crop = dict(Cropping=1, CroppingRegionFlags=vtk.VTK_CROP_SUBVOLUME)
    unmasked, _ = R.render_with(ours([], None), scene)
    # Each against VTK with the mask, and the same without the mask: masking costs at
    # most MASK_COST dB of the mode's own quality on this sharp scene (the mask's
    # boundaries are where slabs are split).
    for label, settings in (("pre-integrated", {}),
                            ("post-classification",
                             dict(ClassificationMode=Mapper.PostClassification))):
        ref, _ = R.render_with(vtk_fine(mask), scene)
        plain_ref, _ = R.render_with(vtk_fine(None), scene)
        made = []
        img, _ = R.render_with(ours(made, mask, **settings), scene)
        plain, _ = R.render_with(ours([], None, **settings), scene)
        m, ev = made[0]
        p, p0 = R.psnr(img, ref), R.psnr(plain, plain_ref)
        gone = lit(unmasked) - lit(img)
        limit = min(LIMIT, p0) - MASK_COST
        check(p >= limit and gone > 300 and not ev.errors and m.GetGLErrorCount() == 0,
              "%s: %.2f dB vs VTK with the mask at d=%.2f (%.2f without a mask; limit %.1f), "
              "%d pixels masked away" % (label, p, FINE, p0, limit, gone))
    # Shaded, nearest interpolation, cropped.
    prop = scene.property
    R.shade_property(prop)
    ref, _ = R.render_with(vtk_fine(mask), scene)
    made = []
    img, _ = R.render_with(ours(made, mask), scene)
    p = R.psnr(img, ref)
    check(p >= LIMIT_SHADED and not made[0][1].errors,
          "shaded: %.2f dB vs VTK shaded with the mask (limit %.0f)" % (p, LIMIT_SHADED))
    prop.ShadeOff()
    prop.SetInterpolationTypeToNearest()
    ref, _ = R.render_with(vtk_fine(mask), scene)
    img, _ = R.render_with(ours([], mask), scene)
    plain_ref, _ = R.render_with(vtk_fine(None), scene)
    plain, _ = R.render_with(ours([], None), scene)
    p, p0 = R.psnr(img, ref), R.psnr(plain, plain_ref)
    check(p >= p0 - MASK_COST, "nearest interpolation: %.2f dB vs VTK (%.2f without a mask; "
          "limit %.1f)" % (p, p0, p0 - MASK_COST))
    prop.SetInterpolationTypeToLinear()
    b = scene.image.GetBounds()
    planes = [b[0] + 0.2 * (b[1] - b[0]), b[1], b[2], b[2] + 0.8 * (b[3] - b[2]), b[4], b[5]]
    crop["CroppingRegionPlanes"] = planes
    ref, _ = R.render_with(vtk_fine(mask, **crop), scene)
    img, _ = R.render_with(ours([], mask, **crop), scene)
    p = R.psnr(img, ref)
    # (38: VTK 9.1 places its cropping planes up to half a voxel off, docs/mapper.md.)
    check(p >= 38.0, "cropped (sub-volume): %.2f dB vs VTK (limit 38)" % p)

    changes(check, scene, mask, unmasked)
    blend_modes(check)
    refusals(check, scene, mask)
    print("%d failure(s)" % len(failures))
    return 1 if failures else 0


def wavelet_scene():
    """The wavelet under its smooth function, its extent moved to start at 0 (the volume
    where it was): it starts at -32, where VTK 9.1's ray caster misplaces a mask (a mask of
    one half of the box had no effect in its picture; ours masks that half)."""
    scene = R.standard_scene("rt", "smooth", size=(128, 128), scalar_type="float32")
    moved = vtk.vtkImageTranslateExtent()
    moved.SetInputData(scene.image)
    moved.SetTranslation([-e for e in scene.image.GetExtent()[::2]])
    moved.Update()
    scene.image = moved.GetOutput()
    return scene


def blend_modes(check):
    """The intensity modes with a binary mask against VTK's in the same mode."""
    scene = wavelet_scene()
    mask = mask_image(scene.image)
    modes = (("maximum", vtk.vtkVolumeMapper.MAXIMUM_INTENSITY_BLEND),
             ("minimum", vtk.vtkVolumeMapper.MINIMUM_INTENSITY_BLEND),
             ("average", vtk.vtkVolumeMapper.AVERAGE_INTENSITY_BLEND),
             ("additive", vtk.vtkVolumeMapper.ADDITIVE_BLEND))
    for name, mode in modes:
        ref, _ = R.render_with(vtk_fine(mask, BlendMode=mode), scene)
        plain_ref, _ = R.render_with(vtk_fine(None, BlendMode=mode), scene)
        for label, settings in (("pre-integrated", {}),
                                ("post-classification",
                                 dict(ClassificationMode=Mapper.PostClassification))):
            made = []
            img, _ = R.render_with(ours(made, mask, BlendMode=mode, **settings), scene)
            plain, _ = R.render_with(ours([], None, BlendMode=mode, **settings), scene)
            m, ev = made[0]
            p, p0 = R.psnr(img, ref), R.psnr(plain, plain_ref)
            changed = int(np.count_nonzero(np.any(img != plain, axis=2)))
            limit = min(LIMIT, p0) - MASK_COST
            extra = ""
            if mode == vtk.vtkVolumeMapper.MINIMUM_INTENSITY_BLEND:
                # A ray whose samples are all masked is empty in ours; VTK 9.1 draws the
                # function at the top of the range there (its minimum starts at 1 and is
                # classified whether or not a sample was taken): compared where ours has
                # a sample, and VTK's colour checked where it has none.
                empty = ~np.any(img > 0, axis=2)
                p = R.psnr(img[~empty], ref[~empty])
                hi = scene.image.GetScalarRange()[1]
                prop = scene.volume.GetProperty()
                top = 255.0 * np.array(prop.GetRGBTransferFunction(0).GetColor(hi)) * \
                    prop.GetScalarOpacity(0).GetValue(hi)
                there = empty & np.any(ref > 0, axis=2)
                at_top = np.all(np.abs(ref[there] - top) <= 2.0, axis=1)
                ok_top = there.sum() > 100 and at_top.mean() > 0.99
                extra = "; where ours has no sample (%d pixels) VTK is the function's top " \
                    "colour %s at %.1f %%" % (there.sum(), np.round(top).astype(int).tolist(),
                                                100.0 * at_top.mean() if there.any() else 0.0)
                changed = changed if ok_top else 0
            check(p >= limit and changed > 300 and not ev.errors and m.GetGLErrorCount() == 0,
                  "%s, %s intensity: %.2f dB vs VTK with the mask (%.2f without; limit %.1f), "
                  "%d pixels changed by the mask%s" % (label, name, p, p0, limit, changed, extra))
        label_maps_ignored(check, scene, mask, name + " intensity", mode, plain_ref)


def label_maps_ignored(check, scene, mask, name, mode, plain_ref):
    """A label-map mask in a mode other than composite: VTK 9.1 draws the unmasked picture (its label
    map is classified in the composite code only), and so do we, with one warning."""
    prop = scene.volume.GetProperty()
    ctf = vtk.vtkColorTransferFunction()
    ctf.AddRGBPoint(0.0, 0.0, 1.0, 0.0)
    otf = vtk.vtkPiecewiseFunction()
    otf.AddPoint(0.0, 1.0)
    prop.SetLabelColor(1, ctf)
    prop.SetLabelScalarOpacity(1, otf)

    def vtk_labels():
        m = R.gpu_raycast_factory(FINE)()
        m.SetBlendMode(mode)
        m.SetMaskTypeToLabelMap()
        m.SetMaskInput(mask)
        m.SetMaskBlendFactor(1.0)
        return m
    ref, _ = R.render_with(vtk_labels, scene)
    plain, _ = R.render_with(ours([], None, BlendMode=mode), scene)
    made = []
    img, _ = R.render_with(ours(made, mask, BlendMode=mode, MaskType=Mapper.LabelMapMaskType,
                                MaskBlendFactor=1.0), scene)
    m, ev = made[0]
    check(np.array_equal(ref, plain_ref) and np.array_equal(img, plain) and not ev.errors and
          len(ev.warnings) == 1 and "composite blend mode only" in ev.warnings[0],
          "a label map in the %s mode: VTK's picture that without the mask (%s), "
          "ours too (%s), with a warning (%d)" % (name, np.array_equal(ref, plain_ref),
                                                 np.array_equal(img, plain), len(ev.warnings)))


def changes(check, scene, mask, unmasked):
    made = []
    first, _ = R.render_with(ours(made, mask), scene)
    m = made[0][0]
    uploads = m.GetVolumeUploadCount()
    memory = m.GetOtherGraphicsMemorySize()
    other = mask_image(scene.image, half_axis=1)
    mask.GetPointData().GetScalars().DeepCopy(other.GetPointData().GetScalars())
    mask.GetPointData().GetScalars().Modified()
    scene.window.Render()
    second = R.grab_rgb(scene.window)
    check(not np.array_equal(first, second) and m.GetVolumeUploadCount() == uploads,
          "the mask changed: another picture, the volume not uploaded again")
    m.SetMaskInput(None)
    scene.window.Render()
    check(np.array_equal(R.grab_rgb(scene.window), unmasked) and
          m.GetOtherGraphicsMemorySize() < memory,
          "the mask removed: the unmasked picture, its texture released (%d -> %d bytes)"
          % (memory, m.GetOtherGraphicsMemorySize()))


def refusals(check, scene, mask):
    small = vtk.vtkImageData()
    small.SetDimensions(16, 16, 16)
    small.AllocateScalars(vtk.VTK_UNSIGNED_CHAR, 1)
    s = numpy_support.vtk_to_numpy(scene.image.GetPointData().GetScalars())
    rgba = vtk.vtkImageData()
    rgba.CopyStructure(scene.image)
    arr = numpy_support.numpy_to_vtk(np.stack([s, s, s, s], axis=1).astype(np.float32), deep=1)
    rgba.GetPointData().SetScalars(arr)
    dependent = vtk.vtkVolumeProperty()
    dependent.DeepCopy(scene.property)
    dependent.IndependentComponentsOff()
    cases = [("a mask of another size", scene.image, scene.property, small, {}, "not the volume's"),
             ("a mask on RGBA", rgba, dependent, mask, {}, "several components")]
    for label, image, prop, m_in, settings, message in cases:
        with_image(scene, image, prop)
        made = []
        img, _ = R.render_with(ours(made, m_in, **settings), scene)
        m, ev = made[0]
        ok = len(ev.errors) >= 1 and message in ev.errors[0] and lit(img) == 0
        check(ok and m.GetGLErrorCount() == 0, "%s: an error (%s), black" % (
            label, ev.errors[0].strip().splitlines()[-1][:100] if ev.errors else "none"))


if __name__ == "__main__":
    sys.exit(main())
