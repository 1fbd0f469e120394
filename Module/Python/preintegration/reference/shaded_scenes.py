"""The shaded scenes of the quality tests (SHADED_SCENES): shading, lights, gradient opacity.

Owns the names, descriptions and set-up of the shaded views: the CT-like phantom with
its sharp or smooth transfer function, ShadeOn with typical coefficients
(shade_property), the automatic headlight in perspective and parallel projection, a
posed anisotropic volume (spacing, rotated direction matrix, rotated and translated
vtkVolume), a vtkLightKit, positional lights, and gradient opacity with shading on and
off. Composes volumes.py, scenes.py and harness.make_scene; knows nothing of the
integrator's internals, the lighting formulas or the mapper.
"""
import vtk

from .harness import _world_bounds, make_scene
from .scenes import _phantom_props, as_scalar_type
from .volumes import phantom_top, phantom_volume

#: Typical Phong coefficients of the shaded scenes: Ambient, Diffuse, Specular, SpecularPower.
SHADE_COEFFICIENTS = (0.2, 0.7, 0.3, 20.0)

#: name -> one-line description of the shaded scenes.
SHADED_SCENES = {
    "headlight": "8-bit phantom n^3, vtkVolume rotated (25, 40, 10) and translated, "
                 "perspective, the renderer's automatic headlight",
    "parallel": "8-bit phantom n^3, parallel projection, azimuth -30 elevation 25, headlight",
    "posed": "8-bit phantom (5n/6, n, 3n/4), spacing (0.9, 1.2, 1.5), direction matrix "
             "rotated 30 deg about (1, 2, 0.5), vtkVolume rotated (20, -35, 10) and "
             "translated, headlight",
    "lightkit": "the posed volume lit by a vtkLightKit (5 directional lights)",
    "positional": "the posed volume lit by a positional spot light and a scene light",
    "gradient": "the headlight scene with a gradient opacity (0.05 at 0 to 1 at "
                "0.08 * top per voxel), ShadeOn",
    "gradient-unshaded": "the gradient scene with ShadeOff",
}


def shade_property(prop, coefficients=SHADE_COEFFICIENTS):
    """ShadeOn with (Ambient, Diffuse, Specular, SpecularPower); returns prop."""
    ka, kd, ks, power = coefficients
    prop.ShadeOn()
    prop.SetAmbient(ka)
    prop.SetDiffuse(kd)
    prop.SetSpecular(ks)
    prop.SetSpecularPower(power)
    return prop


def phantom_gradient_opacity(image):
    """A gradient-opacity function for the phantom: 0.05 at 0 rising to 1 at 0.08 top."""
    top = phantom_top(image)
    g = vtk.vtkPiecewiseFunction()
    g.AddPoint(0.0, 0.05)
    g.AddPoint(0.08 * top, 1.0)
    return g


def add_light_kit(renderer):
    """Add a default vtkLightKit's lights to the renderer; returns the kit."""
    kit = vtk.vtkLightKit()
    kit.AddLightsToRenderer(renderer)
    return kit


def add_positional_lights(renderer, centre, radius):
    """A positional spot light (cone 30 deg) and a directional scene light.

    The spot sits 3 radii from ``centre`` along (1, 0.5, 2), aims at it, attenuation
    (1, 0.002, 0); the scene light shines along (-1, -1, -0.3), intensity 0.4.
    """
    spot = vtk.vtkLight()
    spot.SetLightTypeToSceneLight()
    spot.SetPositional(True)
    spot.SetPosition(*(c + 3.0 * radius * d / 2.29 for c, d in zip(centre, (1.0, 0.5, 2.0))))
    spot.SetFocalPoint(*centre)
    spot.SetConeAngle(30.0)
    spot.SetExponent(2.0)
    spot.SetAttenuationValues(1.0, 0.002, 0.0)
    spot.SetDiffuseColor(1.0, 0.95, 0.85)
    fill = vtk.vtkLight()
    fill.SetLightTypeToSceneLight()
    fill.SetPosition(*(c + d for c, d in zip(centre, (1.0, 1.0, 0.3))))
    fill.SetFocalPoint(*centre)
    fill.SetIntensity(0.4)
    for light in (spot, fill):
        renderer.AddLight(light)
    return spot, fill


def _posed_image(n):
    img = phantom_volume((int(n * 5 / 6), n, int(n * 3 / 4)), spacing=(0.9, 1.2, 1.5),
                         origin=(-10.0, 5.0, 3.0))
    t = vtk.vtkTransform()
    t.RotateWXYZ(30.0, 1.0, 2.0, 0.5)
    d = vtk.vtkMatrix3x3()
    for i in range(3):
        for j in range(3):
            d.SetElement(i, j, t.GetMatrix().GetElement(i, j))
    img.SetDirectionMatrix(d)
    return img


def shaded_scene(name, tf="sharp", size=(128, 128), n=48, scalar_type=None,
                 coefficients=SHADE_COEFFICIENTS):
    """One of SHADED_SCENES with the phantom's sharp or smooth transfer function.

    n scales the volume; size is the window size; scalar_type (e.g. "float32") casts
    the scalars, values unchanged (for validation against VTK's ray caster, see
    standard_scene). The scene's notes hold "lights" ("headlight", "lightkit",
    "positional") for the tests' labels.
    """
    if tf not in ("sharp", "smooth"):
        raise ValueError("tf must be 'sharp' or 'smooth'")
    if name not in SHADED_SCENES:
        raise ValueError("unknown shaded scene %r (known: %s)" % (name, ", ".join(SHADED_SCENES)))
    label = "shaded-%s-%s" % (name, tf)
    if name in ("posed", "lightkit", "positional"):
        img = _posed_image(n)
        view = dict(azimuth=25, elevation=15, zoom=1.3, orientation=(20, -35, 10),
                    position=(4, -3, 6))
    elif name == "parallel":
        img = phantom_volume((n, n, n))
        view = dict(azimuth=-30, elevation=25, parallel=True)
    else:
        img = phantom_volume((n, n, n))
        view = dict(azimuth=10, elevation=5, zoom=1.4, orientation=(25, 40, 10),
                    position=(7, -4, 5))
    if scalar_type is not None:
        img = as_scalar_type(img, scalar_type)
    prop = shade_property(_phantom_props(img, tf), coefficients)
    if name.startswith("gradient"):
        prop.SetGradientOpacity(phantom_gradient_opacity(img))
        if name == "gradient-unshaded":
            prop.ShadeOff()
    scene = make_scene(img, prop, size, name=label, **view)
    scene.notes["lights"] = "headlight"
    if name == "lightkit":
        add_light_kit(scene.renderer)
        scene.notes["lights"] = "lightkit"
    elif name == "positional":
        b, _ = _world_bounds(img, scene.volume)
        centre = [0.5 * (b[2 * i] + b[2 * i + 1]) for i in range(3)]
        radius = 0.5 * max(b[2 * i + 1] - b[2 * i] for i in range(3))
        add_positional_lights(scene.renderer, centre, radius)
        scene.notes["lights"] = "positional"
    return scene
