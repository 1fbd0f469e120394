"""The quality harness: scenes, mapper factories, renders and their comparison.

Owns Scene and make_scene (renderer, offscreen window, camera and vtkVolume for one
view), factories of mappers configured by setter calls, render_with (one VTK render
with a mapper), geometry_layer and reference_for (the cached reference of a scene,
with opaque geometry), quality_rows and format_table. It is the only part that
renders with VTK, and knows mappers only through factories and setter calls (nothing
of vtkPreIntegratedVolumeMapper's internals); the integrator it calls knows nothing of
this module.
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np
import vtk

from .camera import index_to_world_matrix
from .images import grab_rgb, grab_zbuffer, psnr, save_png, ssim
from .integrate import DEFAULT_STEP, render_reference


@dataclass
class Scene:
    """A renderer/window/camera set up for one view of one volume."""
    name: str
    image: object
    property: object
    renderer: object
    window: object
    volume: object
    size: tuple
    notes: dict = field(default_factory=dict)


def _world_bounds(image, volume):
    ext = image.GetExtent()
    m = index_to_world_matrix(image, volume)
    corners = np.array([[i, j, k, 1.0] for i in ext[0:2] for j in ext[2:4] for k in ext[4:6]])
    w = corners @ m.T
    w = w[:, :3] / w[:, 3:4]
    lo, hi = w.min(axis=0), w.max(axis=0)
    return [lo[0], hi[0], lo[1], hi[1], lo[2], hi[2]], w


def make_scene(image, prop, size=(200, 200), azimuth=0.0, elevation=0.0, roll=0.0,
               zoom=1.0, parallel=False, position=None, orientation=None, scale=None,
               user_matrix=None, camera_inside=False, background=(0.0, 0.0, 0.0),
               name="scene"):
    """A black-background renderer in an offscreen-capable window looking at the volume.

    The camera looks at the centre of the volume's world box from +z, turned by
    azimuth/elevation/roll (degrees) and zoomed; parallel selects a parallel
    projection. position/orientation/scale/user_matrix place the vtkVolume. With
    camera_inside the eye sits inside the box (a quarter of the way from the centre
    to the box's +z face, looking along -z after the rotations), the near plane just in
    front of it. The clipping range is set once from the box, so every mapper and
    the reference see the same near plane.
    """
    volume = vtk.vtkVolume()
    volume.SetProperty(prop)
    if position is not None:
        volume.SetPosition(*position)
    if orientation is not None:
        volume.SetOrientation(*orientation)
    if scale is not None:
        volume.SetScale(*scale) if np.ndim(scale) else volume.SetScale(scale)
    if user_matrix is not None:
        um = vtk.vtkMatrix4x4()
        for i in range(4):
            for j in range(4):
                um.SetElement(i, j, float(user_matrix[i][j]))
        volume.SetUserMatrix(um)
    ren = vtk.vtkRenderer()
    ren.SetBackground(*background)
    ren.AddVolume(volume)
    win = vtk.vtkRenderWindow()
    win.SetSize(int(size[0]), int(size[1]))
    win.SetMultiSamples(0)
    win.OffScreenRenderingOn()
    win.AddRenderer(ren)
    bounds, corners = _world_bounds(image, volume)
    cam = ren.GetActiveCamera()
    cam.SetParallelProjection(bool(parallel))
    ren.ResetCamera(bounds)
    cam.Azimuth(azimuth)
    cam.Elevation(elevation)
    cam.Roll(roll)
    cam.OrthogonalizeViewUp()
    cam.Zoom(zoom)
    if camera_inside:
        centre = 0.5 * (np.array(bounds[0::2]) + np.array(bounds[1::2]))
        dop = np.array(cam.GetDirectionOfProjection())
        half = 0.5 * (np.array(bounds[1::2]) - np.array(bounds[0::2]))
        eye = centre - dop * 0.25 * float(np.abs(dop) @ half)
        cam.SetFocalPoint(*(eye + dop))
        cam.SetPosition(*eye)
        far = float(np.max((corners - eye) @ dop)) * 1.01
        cam.SetClippingRange(0.01 * float(min(image.GetSpacing())), far)
    else:
        ren.ResetCameraClippingRange(bounds)
    return Scene(name, image, prop, ren, win, volume, (int(size[0]), int(size[1])))


def gpu_raycast_factory(sample_distance):
    """A factory of vtkGPUVolumeRayCastMapper with a fixed sample distance, no jitter."""
    def make():
        m = vtk.vtkGPUVolumeRayCastMapper()
        m.SetAutoAdjustSampleDistances(False)
        m.SetLockSampleDistanceToInputSpacing(False)
        m.SetSampleDistance(float(sample_distance))
        m.SetUseJittering(False)
        m.SetImageSampleDistance(1.0)
        return m
    make.label = "vtkGPUVolumeRayCastMapper d=%g" % sample_distance
    return make


def mapper_factory(cls, label=None, **settings):
    """A factory of ``cls()`` configured by setter calls, for render_with/quality_rows.

    Each keyword K=V calls ``mapper.SetK(V)``, or ``mapper.SetK()`` when V is None
    (e.g. ClassificationModeToPreIntegrated=None); a K that is not a setter's
    suffix is called as a method (e.g. UseJitteringOff=None). Example::

        pre = mapper_factory(vtkPreIntegratedVolumeMapper, "pre-integrated d=1",
                             ClassificationModeToPreIntegrated=None,
                             SampleDistance=1.0, AutoAdjustSampleDistances=False)
    """
    def make():
        m = cls()
        for key, value in settings.items():
            setter = getattr(m, "Set" + key, None) or getattr(m, key)
            setter() if value is None else setter(value)
        return m
    make.label = label or "%s %s" % (cls.__name__, settings)
    return make


def render_with(mapper_factory, scene, frames=1):
    """Render the scene with a new mapper from ``mapper_factory()``.

    Returns (image, ms): the (H, W, 3) uint8 frame and the median milliseconds per
    frame over ``frames`` renders after the first (the first includes setup; with
    frames=1 it is that first render's time).
    """
    mapper = mapper_factory()
    mapper.SetInputData(scene.image)
    scene.volume.SetMapper(mapper)
    clip = scene.renderer.GetActiveCamera().GetClippingRange()
    t = time.perf_counter()
    scene.window.Render()
    times = [1e3 * (time.perf_counter() - t)]
    for _ in range(max(0, frames - 1)):
        t = time.perf_counter()
        scene.renderer.GetActiveCamera().Modified()
        scene.window.Render()
        times.append(1e3 * (time.perf_counter() - t))
    if scene.renderer.GetActiveCamera().GetClippingRange() != clip:
        raise RuntimeError("the clipping range changed during the render")
    img = grab_rgb(scene.window)
    ms = float(np.median(times[1:])) if len(times) > 1 else times[0]
    return img, ms


def geometry_layer(scene):
    """(rgb uint8, z-buffer) of the scene's opaque actors alone, rendered by VTK.

    Returns (None, None) when the renderer has no visible actor.
    """
    actors = scene.renderer.GetActors()
    actors.InitTraversal()
    if not any(actors.GetNextActor().GetVisibility() for _ in range(actors.GetNumberOfItems())):
        return None, None
    scene.volume.VisibilityOff()
    try:
        scene.window.Render()
        return grab_rgb(scene.window), grab_zbuffer(scene.window)
    finally:
        scene.volume.VisibilityOn()


def reference_for(scene, step=DEFAULT_STEP, lighting="corrected", **kw):
    """The reference image (float RGB) of a scene, cached in the scene per settings.

    Opaque actors in the scene's renderer are rendered by VTK alone first; their
    colour becomes the background and their depth ends the rays. A shaded property
    is lit by the renderer's lights with the ``lighting`` model ("corrected" or
    "vtk91", see shading.py; the automatic headlight is the same in both).
    """
    cache = scene.notes.setdefault("references", {})
    kw["lighting"] = lighting
    key = (step, tuple(sorted(kw.items())))
    if key not in cache:
        t = time.perf_counter()
        bg, zb = geometry_layer(scene)
        cache[key] = render_reference(scene.renderer, scene.volume, scene.image,
                                           size=scene.size, step=step, zbuffer=zb,
                                           background=bg, **kw)
        scene.notes["reference_s"] = time.perf_counter() - t
    return cache[key]


def quality_rows(scene, factories, reference=None, frames=1, save_dir=None,
                 lighting="corrected"):
    """Render the scene with each factory and compare with the reference.

    factories: list of (label, factory). Returns a list of dicts with keys
    label, psnr, ssim, ms, image. With save_dir, writes <scene>_<i>.png files.
    Without ``reference``, the reference is reference_for(scene, lighting=lighting).
    """
    ref = reference_for(scene, lighting=lighting) if reference is None else reference
    rows = []
    for i, (label, fac) in enumerate(factories):
        img, ms = render_with(fac, scene, frames)
        rows.append({"label": label, "psnr": psnr(img, ref), "ssim": ssim(img, ref),
                     "ms": ms, "image": img})
        if save_dir:
            save_png(img, "%s/%s_%d.png" % (save_dir, scene.name, i))
    return rows


def format_table(rows, columns=(("label", "%s"), ("psnr", "%.2f"), ("ssim", "%.4f"),
                                ("ms", "%.0f")), title=None):
    """A Markdown table of rows (dicts) with the given (key, format) columns."""
    head = "| " + " | ".join(k for k, _ in columns) + " |"
    sep = "|" + "|".join(" --- " for _ in columns) + "|"
    lines = ([title, ""] if title else []) + [head, sep]
    for r in rows:
        lines.append("| " + " | ".join(f % r[k] for k, f in columns) + " |")
    return "\n".join(lines)
