"""The blend modes and a cropping mask on a standard scene, against VTK's ray caster.

usage: TestBlendModesVsGPURayCast.py SCENE

SCENE is one of preintegration.reference.STANDARD_SCENES (rotated: a posed vtkVolume;
spacing: anisotropic spacing, origin, an extent not from 0), with the smooth TF, float
data. VTK's vtkGPUVolumeRayCastMapper renders at sample distance 0.05 (no jitter) with the
same blend mode; ours at one slice per voxel in both classification modes must be within
the stated PSNR limits (docs/mapper.md, "Blend modes and cropping": a few dB under the
measured values), draw something, and raise no OpenGL error. The cropping mask (inverted
cross) is given to VTK with its planes moved by VTK 9.1's half-texel offset (see
TestPreIntegratedVolumeMapperCropping.cxx).
"""
import sys

import vtk

from preintegration import reference as R
from preintegration import vtkPreIntegratedVolumeMapper

B = vtk.vtkVolumeMapper
# mode name -> (VTK blend mode, limit pre-integrated, limit post-classification)
# (Minimum intensity is in TestPreIntegratedVolumeMapperBlendModes: the phantoms' minimum,
# the background, is transparent, so its picture here is empty.)
MODES = {
    "maximum": (B.MAXIMUM_INTENSITY_BLEND, 62.0, 62.0),
    "average": (B.AVERAGE_INTENSITY_BLEND, 70.0, 70.0),
    "additive": (B.ADDITIVE_BLEND, 62.0, 55.0),
    "isosurface": (B.ISOSURFACE_BLEND, 55.0, 55.0),
    "composite, inverted cross": (B.COMPOSITE_BLEND, 58.0, 44.0),
}


def crop_planes(image, for_vtk):
    b = image.GetBounds()
    dims = image.GetDimensions()
    out = []
    for j, t in enumerate((0.3, 0.7, 0.35, 0.65, 0.4, 0.6)):
        k = j // 2
        lo, hi = b[2 * k], b[2 * k + 1]
        index = t * (dims[k] - 1)
        out.append(lo + (hi - lo) * ((index + 0.5) / dims[k] if for_vtk else t))
    return out


def configure(m, blend, name, image, for_vtk):
    m.SetBlendMode(blend)
    if "cross" in name:
        m.CroppingOn()
        m.SetCroppingRegionPlanes(*crop_planes(image, for_vtk))
        m.SetCroppingRegionFlags(int(vtk.VTK_CROP_INVERTED_CROSS))


def main(argv):
    scene_name = argv[1] if len(argv) > 1 else "rotated"
    failures = 0
    for name, (blend, lim_pre, lim_post) in MODES.items():
        scene = R.standard_scene(scene_name, "smooth", size=(128, 128), scalar_type="float32")
        image = scene.image
        lo, hi = image.GetScalarRange()
        scene.property.GetIsoSurfaceValues().SetValue(0, lo + 0.3 * (hi - lo))
        scene.property.GetIsoSurfaceValues().SetValue(1, lo + 0.5 * (hi - lo))

        def vtk_mapper():
            m = R.gpu_raycast_factory(0.05)()
            configure(m, blend, name, image, True)
            return m

        ref, _ = R.render_with(vtk_mapper, scene)
        for mode, limit in ((vtkPreIntegratedVolumeMapper.PreIntegrated, lim_pre),
                            (vtkPreIntegratedVolumeMapper.PostClassification, lim_post)):
            made = []

            def ours():
                m = vtkPreIntegratedVolumeMapper()
                m.SetClassificationMode(mode)
                m.CheckGLErrorsOn()
                configure(m, blend, name, image, False)
                made.append(m)
                return m

            img, _ = R.render_with(ours, scene)
            p = R.psnr(img, ref)
            lit = int((img.max(axis=2) > 4).sum())
            ok = p > limit and lit > 500 and made[0].GetGLErrorCount() == 0
            failures += 0 if ok else 1
            print("%-6s %-26s %-4s PSNR vs VTK d=0.05 %6.2f dB (limit %.0f), lit %d" % (
                "ok" if ok else "FAILED", name, "pre" if mode == 0 else "post", p, limit, lit))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
