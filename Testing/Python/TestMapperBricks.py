"""Volumes in bricks keep the picture (issue 12 part 3): a forced small brick size on
volumes that fit one texture, against the unbricked render.

usage: TestMapperBricks.py [--size SIZE] [--n N]

Every standard scene of preintegration.reference (rt, rotated, spacing (extent not from 0,
anisotropic spacing), uint16, parallel, inside (the camera in the volume), geometry
(opaque geometry)), sharp and smooth transfer functions, pre-integrated; the rt and
rotated scenes post-classified too; and on the rotated scene a clipping plane, cropping
(the sub-volume, a cross of regions), MIP, cell data, a coarse sample distance (9 voxels:
longer slabs than the ghost texels reach, the slabs are cut at the bricks), shaded
(headlight; and parallel projection, whose headlight direction varies per pixel; and a
light kit), shaded post-classified, and a gradient opacity. Each rendered with
MaximumBrickSize 48 (a 64^3 volume in 2 x 2 x 2 bricks) and without (one texture),
everything else default.
Asserted per case: the bricked frame >= 55 dB from the unbricked one (the coarse case,
whose slabs are cut at the bricks, against the unbricked frame on the world slice lattice,
the planes the cut bricks use, is instead judged against the float64 reference: the
bricks' PSNR no more than 0.1 dB below one texture's),
2 pieces along each axis over 48 texels, bricks whose extents (ghosts included) lie in the input's extent, overlap their
neighbours and cover it, whose memory is each brick's texels x 2 bytes (8-bit data
promoted; 4 for float) and sums to GetVolumeTextureMemorySize(), the continuous draw
where expected (GetLastContinuousBricks), no OpenGL error, no warning, a gradient texture
per brick exactly where the property shades or has a gradient opacity (its memory 6
bytes per brick texel); and that empty-space skipping (its sub-box and ray bounds, on
the continuous bricks) applied in some case.
"""
import argparse
import sys

import numpy as np
import vtk
from vtk.util import numpy_support

from preintegration import reference as R
from preintegration import vtkPreIntegratedVolumeMapper

SAME = 55.0  # dB, bricked vs unbricked (issue 12)
CUT_SAME = 0.1  # dB, cut slabs: bricks vs one texture, each against the reference
BRICK = 48   # texels per axis: a 64^3 volume in 2 x 2 x 2 bricks (33 + 8 ghosts)
PRE = vtkPreIntegratedVolumeMapper.PreIntegrated
POST = vtkPreIntegratedVolumeMapper.PostClassification


class Warnings:
    """Collects a vtkObject's warning messages."""
    CallDataType = vtk.VTK_STRING

    def __init__(self, obj):
        self.messages = []
        obj.AddObserver("WarningEvent", self)

    def __call__(self, obj, event, data=None):
        self.messages.append(str(data))


def factory(brick, mode=PRE, **settings):
    def make():
        m = vtkPreIntegratedVolumeMapper()
        m.SetClassificationMode(mode)
        m.AutoAdjustSampleDistancesOff()
        m.CheckGLErrorsOn()
        m.SetMaximumBrickSize(brick)
        for key, value in settings.items():
            getattr(m, "Set" + key)(value)
        make.mapper = m
        make.warnings = Warnings(m)
        return m
    return make


def to_cells(scene):
    """The scene's image with its point scalars as cell scalars (one more point per axis)."""
    img = scene.image
    out = vtk.vtkImageData()
    e = img.GetExtent()
    out.SetExtent(e[0], e[1] + 1, e[2], e[3] + 1, e[4], e[5] + 1)
    out.SetSpacing(img.GetSpacing())
    out.SetOrigin(img.GetOrigin())
    out.GetCellData().SetScalars(img.GetPointData().GetScalars())
    scene.image = out
    return scene


def brick_checks(what, m, image, cells, texel_bytes):
    """The brick plan's invariants: count, extents in and covering the input, memory."""
    checks = []
    n = m.GetNumberOfVolumeBricks()
    ext = list(image.GetExtent())
    if cells:
        ext = [ext[0], ext[1] - 1, ext[2], ext[3] - 1, ext[4], ext[5] - 1]
    # Two pieces along each axis over BRICK texels (half of 64 + 1 + 8 ghosts fits).
    expected = int(np.prod([2 if ext[2 * k + 1] - ext[2 * k] + 1 > BRICK else 1
                            for k in range(3)]))
    checks.append((what + ": %d bricks (%d)" % (expected, n), n == expected))
    covered = np.zeros([ext[2 * k + 1] - ext[2 * k] + 1 for k in range(3)], dtype=int)
    total = 0
    inside = memory = True
    for i in range(n):
        b = [0] * 6
        m.GetVolumeBrickExtent(i, b)
        inside = inside and all(b[2 * k] >= ext[2 * k] and b[2 * k + 1] <= ext[2 * k + 1]
                                for k in range(3))
        covered[b[0] - ext[0]:b[1] - ext[0] + 1, b[2] - ext[2]:b[3] - ext[2] + 1,
                b[4] - ext[4]:b[5] - ext[4] + 1] += 1
        texels = (b[1] - b[0] + 1) * (b[3] - b[2] + 1) * (b[5] - b[4] + 1)
        memory = memory and m.GetVolumeBrickMemorySize(i) == texels * texel_bytes
        total += m.GetVolumeBrickMemorySize(i)
    checks.append((what + ": brick extents inside the input's", inside))
    checks.append((what + ": bricks cover every texel", covered.min() >= 1))
    checks.append((what + ": neighbours overlap (ghost texels)", covered.max() >= 2))
    checks.append((what + ": brick memory = texels x %d bytes" % texel_bytes, memory))
    checks.append((what + ": the bricks' memory sums to the volume's",
                   total == m.GetVolumeTextureMemorySize()))
    return checks


def cases(size, n):
    """(label, scene factory, mode, settings, continuous expected, lattice for reference)."""
    def std(name, tf):
        return lambda: R.standard_scene(name, tf, (size, size), n)

    def clipped():
        scene = std("rotated", "smooth")()
        plane = vtk.vtkPlane()
        c = scene.volume.GetCenter()
        plane.SetOrigin(c)
        plane.SetNormal(0.6, -0.5, 0.62)
        scene.clip = plane
        return scene

    def shaded(name="rotated", tf="smooth", gradient_opacity=False, kit=False):
        def make():
            scene = std(name, tf)()
            prop = scene.volume.GetProperty()
            if gradient_opacity:
                prop.SetGradientOpacity(R.phantom_gradient_opacity(scene.image))
            else:
                R.shade_property(prop)
            if kit:
                R.add_light_kit(scene.renderer)
            return scene
        return make

    out = []
    for name in R.STANDARD_SCENES:
        for tf in ("sharp", "smooth"):
            out.append(("%s %s pre" % (name, tf), std(name, tf), PRE, {}, True, False))
    for name in ("rt", "rotated"):
        for tf in ("sharp", "smooth"):
            out.append(("%s %s post" % (name, tf), std(name, tf), POST, {}, True, False))
    out.append(("rotated smooth clipping plane", clipped, PRE, {}, True, False))
    out.append(("rotated sharp MIP", std("rotated", "sharp"), PRE,
                {"BlendMode": vtk.vtkVolumeMapper.MAXIMUM_INTENSITY_BLEND}, True, False))
    planes = (16.0, 48.0, 10.0, 50.0, 20.0, 44.0)
    out.append(("rotated smooth cropped sub-volume", std("rotated", "smooth"), PRE,
                {"Cropping": 1, "CroppingRegionPlanes": planes,
                 "CroppingRegionFlags": vtk.VTK_CROP_SUBVOLUME}, True, False))
    out.append(("rotated smooth cropping cross", std("rotated", "smooth"), PRE,
                {"Cropping": 1, "CroppingRegionPlanes": planes,
                 "CroppingRegionFlags": vtk.VTK_CROP_CROSS}, True, False))
    out.append(("rotated smooth cell data", lambda: to_cells(std("rotated", "smooth")()),
                PRE, {}, True, False))
    out.append(("rotated smooth d = 9 (cut slabs)", std("rotated", "smooth"), PRE,
                {"SampleDistance": 9.0}, False, True))
    out.append(("rotated smooth shaded", shaded(), PRE, {}, True, False))
    out.append(("rotated sharp shaded", shaded(tf="sharp"), PRE, {}, True, False))
    out.append(("parallel smooth shaded", shaded("parallel"), PRE, {}, True, False))
    out.append(("spacing smooth shaded, light kit", shaded("spacing", kit=True), PRE, {}, True,
                False))
    out.append(("rotated smooth shaded post", shaded(), POST, {}, True, False))
    out.append(("rotated smooth gradient opacity", shaded(gradient_opacity=True), PRE, {}, True,
                False))
    return out


def render(scene, fac):
    clip = getattr(scene, "clip", None)
    if clip is not None:
        orig = fac

        def fac():
            m = orig()
            m.AddClippingPlane(clip)
            return m
        fac.mapper_of = orig
    img, _ = R.render_with(fac, scene)
    return img


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--size", type=int, default=160)
    ap.add_argument("--n", type=int, default=64)
    args = ap.parse_args(argv)
    checks = []
    print("| case | bricks | continuous | bricks skipped | bricked vs one texture (dB) |")
    print("| --- | ---: | --- | ---: | ---: |")
    skipping = []
    for label, make_scene, mode, settings, continuous, lattice in cases(args.size, args.n):
        scene = make_scene()
        prop = scene.volume.GetProperty()
        lit = bool(prop.GetShade(0)) or prop.HasGradientOpacity(0)
        one = dict(settings, WorldSliceLattice=1) if lattice else dict(settings)
        bricked = factory(BRICK, mode, **settings)
        img_b = render(scene, bricked)
        unbricked = factory(0, mode, **one)
        img_u = render(scene, unbricked)
        m, u = bricked.mapper, unbricked.mapper
        between = R.psnr(img_b, img_u)
        skipped = m.GetLastSkippedBrickFraction()
        skipping.append(skipped > 0.0 and u.GetLastSkippedBrickFraction() > 0.0)
        print("| %s | %d | %s | %.2f | %.2f |" % (
            label, m.GetNumberOfVolumeBricks(), m.GetLastContinuousBricks(), skipped, between),
            flush=True)
        if continuous:
            checks.append((label + ": bricked vs one texture >= %g dB" % SAME, between >= SAME))
        else:
            # Cut slabs (slabs longer than the ghosts reach): a slab crossing a boundary is
            # drawn as two, the picture no worse: against the float64 reference the bricks
            # within CUT_SAME dB of one texture, or better.
            ref = R.reference_for(scene)
            own, cut = R.psnr(img_u, ref), R.psnr(img_b, ref)
            print("  (cut slabs vs the reference: one texture %.2f dB, bricks %.2f dB)"
                  % (own, cut))
            checks.append((label + ": vs reference, bricks %.2f >= one texture %.2f - %g dB"
                           % (cut, own, CUT_SAME), cut >= own - CUT_SAME))
        checks.append((label + ": one texture unbricked", u.GetNumberOfVolumeBricks() == 1))
        checks.append((label + ": continuous %s" % continuous,
                       m.GetLastContinuousBricks() == continuous))
        checks.append((label + ": slices drawn", m.GetLastNumberOfSlices() > 0))
        checks.append((label + ": no OpenGL error",
                       m.GetGLErrorCount() == 0 and u.GetGLErrorCount() == 0))
        cells = scene.image.GetCellData().GetScalars() is not None
        scalars = (scene.image.GetCellData() if cells else scene.image.GetPointData()).GetScalars()
        texel_bytes = 4 if scalars.GetDataType() == vtk.VTK_FLOAT else 2  # 8-bit promoted
        checks += brick_checks(label, m, scene.image, cells, texel_bytes)
        texels = 0
        for i in range(m.GetNumberOfVolumeBricks()):
            e = [0] * 6
            m.GetVolumeBrickExtent(i, e)
            texels += (e[1] - e[0] + 1) * (e[3] - e[2] + 1) * (e[5] - e[4] + 1)
        gradient = m.GetGradientTextureMemorySize()
        checks.append((label + ": gradient textures %s (%d bytes)" % (lit, gradient),
                       gradient == (6 * texels if lit else 0)))
        checks.append((label + ": no warning (%s)" % bricked.warnings.messages[:1],
                       not bricked.warnings.messages))
    checks.append(("empty-space skipping applied to the bricks in some case", any(skipping)))
    failed = [c for c, ok in checks if not ok]
    for c, ok in checks:
        if not ok:
            print("FAIL", c)
    print("%d checks, %d failed" % (len(checks), len(failed)))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
