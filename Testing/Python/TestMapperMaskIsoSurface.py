"""Masks in the isosurface blend mode (issue 17 item 4; docs/mapper.md "Masks").

A binary mask keeps the isosurface's hits where it is set (nearest, as VTK reads it). The
scene: TestMapperMask's wavelet (its extent moved to start at 0) with two iso-values, the
mask 1 on the voxels x <= I and 0 beyond, so that its boundary is the plane half a voxel
past I. The yardstick is VTK's ray caster without the mask and with a clipping plane there
(d = 0.05): the same hits. VTK 9.1 with the mask itself is printed, not asserted: it skips
the masked samples and so also draws a hit where a ray enters the mask on the far side of
an iso-value (a cap; docs/decisions.md).
1. Pre-integrated, post-classification, shaded, a view from the other side: at least LIMIT
   dB from that picture, changed by the mask in more than CHANGED pixels, no error.
2. In bricks (2 x 2 x 2): at least SAME dB from one texture.
3. A label-map mask in the isosurface mode: ignored with one warning, as VTK 9.1 ignores it
   (its picture there the unmasked one, checked).
"""
import sys

import numpy as np
import vtk
from vtk.util import numpy_support

from preintegration import reference as R
from preintegration import vtkPreIntegratedVolumeMapper as Mapper
from TestMapperMask import FINE, label_maps_ignored, ours, vtk_fine, wavelet_scene

ISO = vtk.vtkVolumeMapper.ISOSURFACE_BLEND
LIMIT = 45.0
SAME = 55.0  # dB, bricks against one texture (issue 12)
CHANGED = 300


def half_mask(image, fraction=0.55):
    """1 on the voxels x <= I (I = fraction of the x size), 0 beyond; and the x of the face
    between I and I + 1, where nearest sampling switches."""
    nx, ny, nz = image.GetDimensions()
    last = int(fraction * nx)
    x = np.broadcast_to(np.arange(nx), (nz, ny, nx))
    out = vtk.vtkImageData()
    out.CopyStructure(image)
    out.GetPointData().SetScalars(
        numpy_support.numpy_to_vtk((x <= last).astype(np.uint8).ravel(), deep=1))
    return out, image.GetOrigin()[0] + (last + 0.5) * image.GetSpacing()[0]


def vtk_clipped(x_face):
    """VTK without the mask, clipped at the mask's face (keeping x < x_face)."""
    base = vtk_fine(None, BlendMode=ISO)

    def make():
        m = base()
        plane = vtk.vtkPlane()
        plane.SetOrigin(x_face, 0.0, 0.0)
        plane.SetNormal(-1.0, 0.0, 0.0)
        m.AddClippingPlane(plane)
        return m
    return make


def main():
    failures = []

    def check(ok, what):
        print("%s: %s" % ("ok" if ok else "FAILED", what))
        if not ok:
            failures.append(what)

    scene = wavelet_scene()
    lo, hi = scene.image.GetScalarRange()
    prop = scene.property
    prop.GetIsoSurfaceValues().SetValue(0, lo + 0.3 * (hi - lo))
    prop.GetIsoSurfaceValues().SetValue(1, lo + 0.5 * (hi - lo))
    mask, x_face = half_mask(scene.image)
    camera = scene.renderer.GetActiveCamera()

    def turn():
        camera.Azimuth(150.0)
        scene.renderer.ResetCameraClippingRange()

    cases = (("pre-integrated", {}, None),
             ("post-classification", dict(ClassificationMode=Mapper.PostClassification), None),
             ("shaded", {}, lambda: R.shade_property(prop)),
             ("shaded, from the other side", {}, turn))
    for label, settings, change in cases:
        if change:
            change()
        ref, _ = R.render_with(vtk_clipped(x_face), scene)
        vtk_mask, _ = R.render_with(vtk_fine(mask, BlendMode=ISO), scene)
        made = []
        img, _ = R.render_with(ours(made, mask, BlendMode=ISO, **settings), scene)
        plain, _ = R.render_with(ours([], None, BlendMode=ISO, **settings), scene)
        m, ev = made[0]
        p = R.psnr(img, ref)
        changed = int(np.count_nonzero(np.abs(img.astype(int) - plain).sum(-1) > 6))
        check(p >= LIMIT and changed > CHANGED and not ev.errors and m.GetGLErrorCount() == 0,
              "%s: %.2f dB vs VTK clipped at the mask's face (limit %.0f), the mask changes "
              "%d pixels; VTK with the mask %.2f dB from that (its caps)"
              % (label, p, LIMIT, changed, R.psnr(vtk_mask, ref)))
        if label == "shaded":
            bricks(check, scene, mask, img)
    prop.ShadeOff()
    turn()
    plain_ref, _ = R.render_with(vtk_fine(None, BlendMode=ISO), scene)
    label_maps_ignored(check, scene, mask, "isosurface", ISO, plain_ref)
    print("%d failure(s)" % len(failures))
    return 1 if failures else 0


def bricks(check, scene, mask, one):
    made = []
    img, _ = R.render_with(ours(made, mask, BlendMode=ISO, MaximumBrickSize=40), scene)
    m, ev = made[0]
    p = R.psnr(img, one)
    check(p >= SAME and m.GetNumberOfVolumeBricks() > 1 and not ev.errors and
          m.GetGLErrorCount() == 0,
          "shaded, in %d bricks: %.2f dB from one texture (limit %.0f)"
          % (m.GetNumberOfVolumeBricks(), p, SAME))


if __name__ == "__main__":
    sys.exit(main())
