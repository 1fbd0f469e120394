"""The standard scenes of the quality tests and benchmarks (STANDARD_SCENES).

Owns the names, descriptions and set-up of the standard views (volume, transfer
function, camera, vtkVolume placement, opaque geometry) and as_scalar_type. Composes
volumes.py and harness.make_scene; knows nothing of the integrator's internals or
the mapper.
"""
import vtk
from vtk.util import numpy_support

from .harness import make_scene
from .volumes import (phantom_sharp_property, phantom_smooth_property, phantom_volume,
                      rt_analytic_volume, sharp_property, smooth_property)


def rt_sharp_property():
    """Two +-2 spikes on vtkRTAnalyticSource's scalars (range ~32..286)."""
    return sharp_property([(130.0, 0.35, (1.0, 0.55, 0.25)),
                           (190.0, 0.7, (0.95, 0.95, 1.0))], 2.0)


def rt_smooth_property():
    return smooth_property(60.0, 280.0, peak=0.15)


def _phantom_props(image, tf):
    return phantom_sharp_property(image) if tf == "sharp" else phantom_smooth_property(image)


#: name -> one-line description of the standard scenes.
STANDARD_SCENES = {
    "rt": "vtkRTAnalyticSource 64^3 (extent -32..31), perspective, azimuth 20 elevation 15",
    "rotated": "8-bit phantom 64^3, vtkVolume rotated (25, 40, 10) and translated (7, -4, 5)",
    "spacing": "8-bit phantom 60x56x48, spacing (0.9, 1.2, 1.5), origin (-30, 12, 4), "
               "extent from (5, -7, 3)",
    "uint16": "16-bit phantom (0..4095) 64^3, azimuth 35 elevation -20, spikes +-32",
    "parallel": "8-bit phantom 64^3, parallel projection, azimuth -30 elevation 25",
    "inside": "8-bit phantom 64^3, perspective camera inside the volume",
    "geometry": "8-bit phantom 64^3 with an opaque sphere inside and an opaque plane "
                "cutting it",
}


def as_scalar_type(image, scalar_type):
    """A copy of the image with its scalars cast to scalar_type (values unchanged)."""
    data = numpy_support.vtk_to_numpy(image.GetPointData().GetScalars())
    out = vtk.vtkImageData()
    out.CopyStructure(image)
    arr = numpy_support.numpy_to_vtk(data.astype(scalar_type), deep=1)
    arr.SetName("scalars")
    out.GetPointData().SetScalars(arr)
    return out


def standard_scene(name, tf="sharp", size=(160, 160), n=64, scalar_type=None):
    """One of STANDARD_SCENES with the sharp or smooth transfer function.

    n scales the volume (n^3 or the equivalent shape); size is the window size.
    scalar_type (e.g. "float32") casts the scalars, values unchanged: llvmpipe
    filters 8-bit textures only to whole scalar units (see README), so validating
    against VTK's ray caster on llvmpipe uses the phantom's values as floats.
    """
    scene = _standard_scene(name, tf, size, n)
    if scalar_type is not None:
        scene.image = as_scalar_type(scene.image, scalar_type)
    return scene


def _standard_scene(name, tf, size, n):
    if tf not in ("sharp", "smooth"):
        raise ValueError("tf must be 'sharp' or 'smooth'")
    label = "%s-%s" % (name, tf)
    if name == "rt":
        img = rt_analytic_volume(n)
        prop = rt_sharp_property() if tf == "sharp" else rt_smooth_property()
        return make_scene(img, prop, size, azimuth=20, elevation=15, name=label)
    if name == "rotated":
        img = phantom_volume((n, n, n))
        return make_scene(img, _phantom_props(img, tf), size, azimuth=10, elevation=5, zoom=1.4,
                          orientation=(25, 40, 10), position=(7, -4, 5), name=label)
    if name == "spacing":
        shape = (int(n * 60 / 64), int(n * 56 / 64), int(n * 48 / 64))
        img = phantom_volume(shape, spacing=(0.9, 1.2, 1.5), origin=(-30, 12, 4),
                             extent_start=(5, -7, 3))
        return make_scene(img, _phantom_props(img, tf), size, azimuth=30, elevation=20,
                          name=label)
    if name == "uint16":
        img = phantom_volume((n, n, n), dtype="uint16")
        return make_scene(img, _phantom_props(img, tf), size, azimuth=35, elevation=-20,
                          name=label)
    if name == "parallel":
        img = phantom_volume((n, n, n))
        return make_scene(img, _phantom_props(img, tf), size, azimuth=-30, elevation=25,
                          parallel=True, name=label)
    if name == "inside":
        img = phantom_volume((n, n, n))
        return make_scene(img, _phantom_props(img, tf), size, azimuth=15, elevation=10,
                          camera_inside=True, name=label)
    if name == "geometry":
        img = phantom_volume((n, n, n))
        scene = make_scene(img, _phantom_props(img, tf), size, azimuth=40, elevation=20,
                           name=label)
        c = 0.5 * (n - 1)
        sphere = vtk.vtkSphereSource()
        sphere.SetCenter(c + 0.15 * n, c, c)
        sphere.SetRadius(0.18 * n)
        sphere.SetThetaResolution(48)
        sphere.SetPhiResolution(24)
        plane = vtk.vtkPlaneSource()  # cuts the volume at z = c, over the lower half in y
        plane.SetOrigin(-0.1 * n, -0.1 * n, c)
        plane.SetPoint1(1.1 * n, -0.1 * n, c)
        plane.SetPoint2(-0.1 * n, c, c)
        for src, col in ((sphere, (0.3, 0.6, 0.9)), (plane, (0.5, 0.8, 0.4))):
            m = vtk.vtkPolyDataMapper()
            m.SetInputConnection(src.GetOutputPort())
            a = vtk.vtkActor()
            a.SetMapper(m)
            a.GetProperty().SetColor(*col)
            scene.renderer.AddActor(a)
        return scene
    raise ValueError("unknown scene %r (known: %s)" % (name, ", ".join(STANDARD_SCENES)))
