"""Isosurface mode with gradient opacity and with scene lights, against VTK's ray caster.

usage: TestIsoSurfaceLighting.py CASE

CASE is one of CASES. Each renders the phantom (float scalars, the smooth TF, two
iso-values) in VTK_ISO_SURFACE_BLEND with VTK's vtkGPUVolumeRayCastMapper at sample
distance 0.05 (no jitter) and with ours at one slice per voxel in both classification
modes, and requires:
- ours within the case's PSNR limit of VTK's image (a few dB under the measured values,
  docs/mapper.md "Blend modes and cropping");
- a sensitivity control: VTK's image *without* the case's feature (no gradient opacity;
  the automatic headlight instead of the scene lights) is far from VTK's image with it
  (PSNR at least 8 dB under the limit), so the limit could not be met by ignoring it;
- gradient opacity darkens the picture as VTK's does (ours: mean over mean without
  gradient opacity within 0.1 of VTK's ratio);
- no OpenGL error, and no warning.
CASE "mip-warning" checks instead that maximum intensity with a gradient opacity warns
once over two renders (VTK 9.1 applies it at the ray's exit; we do not apply it).

VTK 9.1 applies the gradient opacity in isosurface mode to each hit's opacity, shaded or
not. With scene lights the case uses ka = ks = 0 on an unrotated isotropic volume: there
VTK 9.1's lighting (its normal transform, view vector and last-light specular) equals the
corrected Blinn-Phong model the mapper implements, so VTK's image is the reference.
"""
import sys

import numpy as np
import vtk

from preintegration import reference as R
from preintegration import vtkPreIntegratedVolumeMapper
from TestMapperCompatibility import Events  # warnings and errors a VTK object sends

# case -> (shade, gradient opacity ("constant" | "ramp" | None), lights, limit dB)
CASES = {
    "go-constant-shaded": (True, "constant", "headlight", 58.0),
    "go-constant-unshaded": (False, "constant", "headlight", 52.0),
    "go-ramp-shaded": (True, "ramp", "headlight", 58.0),
    "scene-lights": (True, None, "scene", 45.0),
}
CONTROL_MARGIN = 8.0
RAMP_TOP = 0.5
RATIO_TOLERANCE = 0.1


def gradient_opacity(kind, image):
    g = vtk.vtkPiecewiseFunction()
    if kind == "ramp":
        # 0 -> 1 over magnitudes the iso hits span, so G varies over the surfaces.
        g.AddPoint(0.0, 0.0)
        g.AddPoint(RAMP_TOP * R.phantom_top(image), 1.0)
        return g
    g.AddPoint(0.0, 0.2)
    g.AddPoint(1000.0, 0.2)
    return g


def scene_lights(renderer):
    """Two directional scene lights (replacing the automatic headlight)."""
    for direction, colour, intensity in (((1.0, 0.2, 0.3), (1.0, 0.4, 0.2), 1.0),
                                         ((-1.0, 0.6, 0.2), (0.2, 0.5, 1.0), 0.8)):
        light = vtk.vtkLight()
        light.SetLightTypeToSceneLight()
        light.SetPositional(False)
        light.SetFocalPoint(0.0, 0.0, 0.0)
        light.SetPosition(*direction)
        light.SetColor(*colour)
        light.SetIntensity(intensity)
        renderer.AddLight(light)


def make(shade, go, lights, blend=vtk.vtkVolumeMapper.ISOSURFACE_BLEND):
    image = R.as_scalar_type(R.phantom_volume((48, 48, 48)), "float32")
    prop = R.phantom_smooth_property(image)
    top = R.phantom_top(image)
    prop.GetIsoSurfaceValues().SetValue(0, 0.25 * top)
    prop.GetIsoSurfaceValues().SetValue(1, 0.7 * top)
    if shade:
        R.shade_property(prop, (0.0, 0.8, 0.0, 1.0) if lights == "scene"
                         else R.SHADE_COEFFICIENTS)
    if go:
        prop.SetGradientOpacity(gradient_opacity(go, image))
    scene = R.make_scene(image, prop, (128, 128), azimuth=20, elevation=10, zoom=1.3)
    if lights == "scene":
        scene_lights(scene.renderer)
    return scene, blend


def render_vtk(scene, blend):
    def factory():
        m = R.gpu_raycast_factory(0.05)()
        m.SetBlendMode(blend)
        return m
    return R.render_with(factory, scene)[0]


def render_ours(scene, blend, mode):
    made = []

    def factory():
        m = vtkPreIntegratedVolumeMapper()
        m.SetClassificationMode(mode)
        m.SetBlendMode(blend)
        m.CheckGLErrorsOn()
        made.append((m, Events(m)))
        return m
    img = R.render_with(factory, scene, frames=2)[0]
    return img, made[0]


def run_case(name):
    shade, go, lights, limit = CASES[name]
    failures = 0
    scene, blend = make(shade, go, lights)
    ref = render_vtk(scene, blend)
    # The control: the same scene without the feature, in VTK.
    control_scene, _ = make(shade, None, "headlight" if lights == "scene" else lights)
    control = render_vtk(control_scene, blend)
    p_control = R.psnr(control, ref)
    ok = p_control < limit - CONTROL_MARGIN
    failures += 0 if ok else 1
    print("%-6s control: VTK without the feature vs with it %6.2f dB (must be < %.0f)" % (
        "ok" if ok else "FAILED", p_control, limit - CONTROL_MARGIN))
    vtk_ratio = float(ref.mean()) / max(float(control.mean()), 1e-9)
    for mode in (vtkPreIntegratedVolumeMapper.PreIntegrated,
                 vtkPreIntegratedVolumeMapper.PostClassification):
        label = "pre" if mode == 0 else "post"
        img, (mapper, events) = render_ours(scene, blend, mode)
        p = R.psnr(img, ref)
        lit = int((img.max(axis=2) > 4).sum())
        clean = mapper.GetGLErrorCount() == 0 and not events.warnings and not events.errors
        ok = p > limit and lit > 500 and clean
        failures += 0 if ok else 1
        print("%-6s %-22s %-4s PSNR vs VTK d=0.05 %6.2f dB (limit %.0f), lit %d%s" % (
            "ok" if ok else "FAILED", name, label, p, limit, lit,
            "" if clean else ", warnings/errors: %s" % (events.warnings + events.errors)))
        if go:
            plain_scene, _ = make(shade, None, lights)
            plain, _ = render_ours(plain_scene, blend, mode)
            ratio = float(img.mean()) / max(float(plain.mean()), 1e-9)
            ok = abs(ratio - vtk_ratio) < RATIO_TOLERANCE and ratio < 0.9
            failures += 0 if ok else 1
            print("%-6s %-22s %-4s darkening by the gradient opacity: mean ratio %.3f, "
                  "VTK's %.3f" % ("ok" if ok else "FAILED", name, label, ratio, vtk_ratio))
    return failures


def mip_warning():
    scene, blend = make(False, "ramp", "headlight", vtk.vtkVolumeMapper.MAXIMUM_INTENSITY_BLEND)
    made = []

    def factory():
        m = vtkPreIntegratedVolumeMapper()
        m.SetBlendMode(blend)
        made.append((m, Events(m)))
        return m
    img = R.render_with(factory, scene, frames=2)[0]
    _, events = made[0]
    n = sum("gradient opacity is not applied in maximum" in w for w in events.warnings)
    ok = n == 1 and not events.errors and np.asarray(img).max() > 4
    print("%-6s MIP with a gradient opacity: %d warning(s) over two renders (want 1)" % (
        "ok" if ok else "FAILED", n))
    return 0 if ok else 1


def main(argv):
    name = argv[1] if len(argv) > 1 else "go-constant-shaded"
    if name == "mip-warning":
        return 1 if mip_warning() else 0
    if name not in CASES:
        print("unknown case %r (known: %s, mip-warning)" % (name, ", ".join(CASES)))
        return 2
    return 1 if run_case(name) else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
