"""Several visible independent components, mixed in the slabs (docs/mapper.md "Components").

The 3-component float volume of TestMapperComponents.py (255 - s, s, 0.5 s + 20, s the
rotated phantom's scalars: the components overlap everywhere), each visible component its
own colour and opacity over its own range, weight and unit distance. Against VTK's
vtkGPUVolumeRayCastMapper at sample distance 0.05 (its per-sample mix of VTK 9.1,
shared/MULTICOMPONENT.md 1.2, converged), ours at the defaults, pre-integrated and
post-classification:
- two components, smooth functions, weights (1, 0.6), unit distances (1.5, 1);
- two components, sharp spikes (the phantom's sharp functions): ours is compared with
  VTK at its own sampling too (d = 0.5, our default sample distance), where VTK is far
  below the converged picture and ours is not;
- three components, weights (0.8, 1, 0.5);
- two components with nearest interpolation;
- two components cut by a clipping plane;
then empty-space skipping (the bricks where no visible component has opacity: the same
picture as without), the case that is not mixed yet (the average of three components over a
partial AverageIPScalarRange: an error, black; in bricks: TestMapperComponentsBricks.py), shading
(no warning, another picture: against VTK in TestMapperComponentsShaded.py), and the
caches (a change of one component's function remakes that component's table only; a
weight change remakes that component's; new data uploads once).
"""
import sys

import numpy as np
import vtk

from preintegration import reference as R
from preintegration import vtkPreIntegratedVolumeMapper as Mapper
from TestMapperComponents import lit, remapped, three_components, with_image
from TestMapperComponents import ours_with_events as ours

FINE = 0.05
LIMITS = {"smooth": 50.0, "sharp": 40.0, "three": 45.0, "nearest": 40.0, "clipped": 45.0}


def recoloured(ctf, order=(2, 0, 1), scale=(1.0, 1.0, 0.6)):
    out = vtk.vtkColorTransferFunction()
    node = [0.0] * 6
    for i in range(ctf.GetSize()):
        ctf.GetNodeValue(i, node)
        rgb = [scale[k] * node[1 + order[k]] for k in range(3)]
        out.AddRGBPoint(node[0], *rgb, node[4], node[5])
    return out


def mixed_property(base, weights, units=(1.5, 1.0, 1.0)):
    """Slot 0: base's functions on 255 - s (recoloured); 1: base's on s; 2: on 0.5 s + 20."""
    prop = vtk.vtkVolumeProperty()
    prop.SetInterpolationTypeToLinear()
    prop.IndependentComponentsOn()
    for slot, (a, b, order) in enumerate(((-1.0, 255.0, (2, 0, 1)), (1.0, 0.0, (0, 1, 2)),
                                          (0.5, 20.0, (1, 2, 0)))):
        otf, ctf = remapped(base, a, b)
        prop.SetScalarOpacity(slot, otf)
        prop.SetColor(slot, recoloured(ctf, order))
        prop.SetComponentWeight(slot, weights[slot])
        prop.SetScalarOpacityUnitDistance(slot, units[slot])
    return prop


def main():
    failures = []

    def check(ok, what):
        print("%s: %s" % ("ok" if ok else "FAILED", what))
        if not ok:
            failures.append(what)

    def compare(label, scene, limit, vtk_coarse=None):
        ref, _ = R.render_with(R.gpu_raycast_factory(FINE), scene)
        for mode, name in ((Mapper.PreIntegrated, "pre"), (Mapper.PostClassification, "post")):
            made = []
            img, _ = R.render_with(ours(made, ClassificationMode=mode), scene)
            m, ev = made[0]
            p = R.psnr(img, ref)
            # Post-classification is a ray caster's per-sample mix: on sharp spikes it is
            # as far from the converged picture as VTK at the same sampling.
            lim = limit if name == "pre" or label != "sharp" else 24.0
            check(p >= lim and lit(img) > 500 and m.GetGLErrorCount() == 0 and not ev.errors,
                  "%s, %s: %.2f dB vs VTK d=%.2f (limit %.0f), lit %d"
                  % (label, name, p, FINE, lim, lit(img)))
        if vtk_coarse:
            coarse, _ = R.render_with(R.gpu_raycast_factory(vtk_coarse), scene)
            print("   (VTK at d=%g vs VTK d=%.2f: %.2f dB)" % (vtk_coarse, FINE, R.psnr(coarse, ref)))
            return R.psnr(coarse, ref)
        return None

    smooth = R.standard_scene("rotated", "smooth", size=(128, 128), scalar_type="float32")
    multi, data = three_components(smooth.image)
    with_image(smooth, multi, mixed_property(smooth.property, (1.0, 0.6, 0.0)))
    compare("smooth", smooth, LIMITS["smooth"])

    sharp = R.standard_scene("rotated", "sharp", size=(128, 128), scalar_type="float32")
    multi_sharp, _ = three_components(sharp.image)
    with_image(sharp, multi_sharp, mixed_property(sharp.property, (1.0, 0.6, 0.0)))
    coarse = compare("sharp", sharp, LIMITS["sharp"], vtk_coarse=0.5)
    check(coarse is not None and coarse < LIMITS["sharp"],
          "sharp: VTK at our default sample distance is below our limit (%.2f dB)" % coarse)

    with_image(smooth, multi, mixed_property(smooth.property, (0.8, 1.0, 0.5), (1.0, 1.5, 2.0)))
    compare("three", smooth, LIMITS["three"])
    # Nearest interpolation (a new vtkVolumeProperty's default).
    prop = mixed_property(smooth.property, (1.0, 0.6, 0.0))
    prop.SetInterpolationTypeToNearest()
    with_image(smooth, multi, prop)
    compare("nearest", smooth, LIMITS["nearest"])

    clipped = R.standard_scene("rotated", "smooth", size=(128, 128), scalar_type="float32")
    with_image(clipped, multi, mixed_property(clipped.property, (1.0, 0.6, 0.0)))
    plane = vtk.vtkPlane()
    # Through the volume's centre in world coordinates (the vtkVolume is posed; it has no
    # mapper yet to ask for its bounds).
    b = clipped.image.GetBounds()
    centre = clipped.volume.GetMatrix().MultiplyPoint(
        [0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]), 1.0])
    plane.SetOrigin(*centre[:3])
    plane.SetNormal(0.6, 0.3, 0.74)

    def clip(factory):
        def make():
            m = factory()
            m.AddClippingPlane(plane)
            return m
        return make
    ref, _ = R.render_with(clip(R.gpu_raycast_factory(FINE)), clipped)
    made = []
    img, _ = R.render_with(clip(ours(made)), clipped)
    p = R.psnr(img, ref)
    unclipped, _ = R.render_with(ours([]), clipped)
    cut = lit(unclipped) - lit(img)
    check(p >= LIMITS["clipped"] and cut > 50 and made[0][0].GetGLErrorCount() == 0,
          "clipped: %.2f dB vs VTK d=%.2f (limit %.0f), %d pixels cut away"
          % (p, FINE, LIMITS["clipped"], cut))

    skipping(check, sharp)
    not_yet(check, smooth, multi)
    caches(check, smooth, multi)
    print("%d failure(s)" % len(failures))
    return 1 if failures else 0


def skipping(check, scene):
    """Empty-space skipping over every visible component's bricks: the same picture."""
    made = []
    on, _ = R.render_with(ours(made), scene)
    skipped = made[0][0].GetLastSkippedBrickFraction()
    off, _ = R.render_with(ours([], SkipEmptySpace=0), scene)
    p = R.psnr(on, off)
    check(skipped > 0.2 and p >= 70.0,
          "empty-space skipping: %.0f %% of the bricks skipped, %.2f dB against it off (>= 70)"
          % (100.0 * skipped, p))


def not_yet(check, scene, multi):
    base = R.standard_scene("rotated", "smooth", size=(128, 128), scalar_type="float32").property
    prop = mixed_property(base, (1.0, 0.6, 0.0))
    with_image(scene, multi, prop)
    made = []
    # (The blend modes: TestVTKComponentPorts.py; here the one refused.)
    with_image(scene, multi, mixed_property(base, (0.8, 1.0, 0.5)))
    img, _ = R.render_with(ours(made, BlendMode=vtk.vtkVolumeMapper.AVERAGE_INTENSITY_BLEND,
                                AverageIPScalarRange=(60.0, 200.0)), scene)
    m, ev = made[0]
    check(len(ev.errors) == 1 and "AverageIPScalarRange must contain" in ev.errors[0] and
          lit(img) == 0 and m.GetGLErrorCount() == 0,
          "the average of three components over a partial range: an error, black")
    with_image(scene, multi, prop)
    unshaded, _ = R.render_with(ours([]), scene)
    prop.SetShade(0, 1)
    made = []
    img, _ = R.render_with(ours(made), scene)
    scene.window.Render()
    m, ev = made[0]
    check(not ev.warnings and not ev.errors and R.psnr(img, unshaded) < 30.0 and lit(img) > 500,
          "shaded mixed components: no warning, lit (%.2f dB from the unshaded picture)"
          % R.psnr(img, unshaded))
    prop.SetShade(0, 0)


def caches(check, scene, multi):
    base = R.standard_scene("rotated", "smooth", size=(128, 128), scalar_type="float32").property
    prop = mixed_property(base, (1.0, 0.6, 0.0))
    with_image(scene, multi, prop)
    made = []
    R.render_with(ours(made), scene)
    m = made[0][0]
    scene.window.Render()
    tables, uploads = m.GetTableUploadCount(), m.GetVolumeUploadCount()
    memory = m.GetTableTextureMemorySize()
    check(memory > 0 and m.GetVolumeTextureMemorySize() == multi.GetNumberOfPoints() * 2 * 2,
          "two 16-bit channels (%d bytes), two tables (%d bytes)"
          % (m.GetVolumeTextureMemorySize(), memory))
    prop.GetScalarOpacity(1).AddPoint(120.0, 0.05)
    scene.window.Render()
    check(m.GetTableUploadCount() == tables + 1 and m.GetVolumeUploadCount() == uploads,
          "one component's function: one table, no upload")
    prop.SetComponentWeight(0, 0.7)
    scene.window.Render()
    check(m.GetTableUploadCount() == tables + 2 and m.GetVolumeUploadCount() == uploads,
          "one component's weight: one table, no upload")
    prop.GetScalarOpacity(2).AddPoint(60.0, 0.5)  # weight 0: not drawn
    scene.window.Render()
    check(m.GetTableUploadCount() == tables + 2, "an invisible component's function: nothing")
    multi.GetPointData().GetScalars().Modified()
    scene.window.Render()
    check(m.GetVolumeUploadCount() == uploads + 1, "new data: one upload")
    prop.SetComponentWeight(2, 0.5)  # a third visible component: three channels
    scene.window.Render()
    check(m.GetVolumeUploadCount() == uploads + 2 and
          m.GetVolumeTextureMemorySize() == multi.GetNumberOfPoints() * 2 * 3,
          "a third visible component: uploaded again with three channels")


if __name__ == "__main__":
    sys.exit(main())
