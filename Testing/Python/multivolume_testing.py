"""Helpers of the vtkMultiVolume tests, benchmark and example (issue 18).

Owns the mapper swap (``mapper_class("ours" | "vtk")``), the support check and the
skip (exit 77 with a message while vtkPreIntegratedVolumeMapper is not a
vtkGPUVolumeRayCastMapper, i.e. before it takes vtkMultiVolume scenes), the
vtkMultiVolume scene (a renderer, an offscreen window, the mapper's input ports and the
volumes registered on them), renders and frame grabs, and the synthetic volumes the
ports of VTK 9.1's tests use in place of its data files. The float64 integral is
multivolume_reference.py's; this module renders, the reference never does.
"""
import sys
import time
from dataclasses import dataclass, field

import numpy as np
import vtk
from scipy import ndimage

import preint_reference as R

SKIP = 77
#: VTK's ray caster as the yardstick: fine steps, no jitter.
FINE_SAMPLE_DISTANCE = 0.05


def ours_class():
    """vtkPreIntegratedVolumeMapper, or None when the module does not import."""
    try:
        from preintegration import vtkPreIntegratedVolumeMapper
    except ImportError:
        return None
    return vtkPreIntegratedVolumeMapper


def ours_supports_multivolume():
    """(True, "") when our mapper takes a vtkMultiVolume, else (False, why)."""
    cls = ours_class()
    if cls is None:
        return False, "the preintegration module does not import"
    if not issubclass(cls, vtk.vtkGPUVolumeRayCastMapper):
        return False, ("vtkPreIntegratedVolumeMapper is not a vtkGPUVolumeRayCastMapper: "
                       "vtkMultiVolume is not supported yet (issue 18)")
    return True, ""


def skip(message):
    print("SKIP: " + message)
    sys.stdout.flush()
    sys.exit(SKIP)


def require_ours():
    ok, why = ours_supports_multivolume()
    if not ok:
        skip(why)


def mapper_class(name):
    """The mapper class for --mapper ours|vtk."""
    if name == "vtk":
        return vtk.vtkGPUVolumeRayCastMapper
    if name == "ours":
        ok, why = ours_supports_multivolume()
        if not ok:
            raise RuntimeError(why)
        return ours_class()
    raise ValueError("mapper must be 'ours' or 'vtk', not %r" % (name,))


def make_mapper(cls, sample_distance=None, jitter=False):
    """A mapper of class cls; with sample_distance a fixed step (no auto-adjust)."""
    m = cls()
    if hasattr(m, "SetUseJittering"):
        m.SetUseJittering(bool(jitter))
    if sample_distance is not None:
        m.SetAutoAdjustSampleDistances(False)
        if hasattr(m, "SetLockSampleDistanceToInputSpacing"):
            m.SetLockSampleDistanceToInputSpacing(False)
        m.SetSampleDistance(float(sample_distance))
    return m


def vtk_fine_mapper(sample_distance=FINE_SAMPLE_DISTANCE):
    return make_mapper(vtk.vtkGPUVolumeRayCastMapper, sample_distance)


@dataclass
class MultiScene:
    """A renderer and window showing one vtkMultiVolume."""
    renderer: object
    window: object
    multivolume: object
    ports: dict  # port -> (image or algorithm, vtkVolume)
    size: tuple
    notes: dict = field(default_factory=dict)

    def inputs(self):
        """[(image, vtkVolume)] in port order, for the reference."""
        out = []
        for port in sorted(self.ports):
            src, vol = self.ports[port]
            if isinstance(src, vtk.vtkAlgorithm):
                src.Update()
                src = src.GetOutputDataObject(0)
            out.append((src, vol))
        return out

    def bounds(self):
        """The union of the ports' world boxes (inputs with an empty extent left out)."""
        b = []
        for img, vol in self.inputs():
            e = img.GetExtent()
            if e[1] >= e[0] and e[3] >= e[2] and e[5] >= e[4]:
                b.append(R._world_bounds(img, vol)[0])
        b = np.array(b)
        return [b[:, 0].min(), b[:, 1].max(), b[:, 2].min(), b[:, 3].max(),
                b[:, 4].min(), b[:, 5].max()]


def connect(mapper, multivolume, port, source, volume):
    """mapper.SetInputConnection/SetInputDataObject(port, ...) and SetVolume(vol, port)."""
    if isinstance(source, vtk.vtkAlgorithm):
        mapper.SetInputConnection(port, source.GetOutputPort())
    else:
        mapper.SetInputDataObject(port, source)
    multivolume.SetVolume(volume, port)


def make_multi_scene(ports, size=(192, 192), background=(0.0, 0.0, 0.0), azimuth=0.0,
                     elevation=0.0, zoom=1.0, parallel=False, mapper=None):
    """A vtkMultiVolume of ``ports`` ({port: (image or algorithm, vtkVolume)}).

    The camera looks at the union box from +z turned by azimuth/elevation; the
    clipping range is set once from the box. The mapper is set later (set_mapper).
    """
    ren = vtk.vtkRenderer()
    ren.SetBackground(*background)
    win = vtk.vtkRenderWindow()
    win.SetSize(int(size[0]), int(size[1]))
    win.SetMultiSamples(0)
    win.OffScreenRenderingOn()
    win.AddRenderer(ren)
    mv = vtk.vtkMultiVolume()
    scene = MultiScene(ren, win, mv, dict(ports), (int(size[0]), int(size[1])))
    bounds = scene.bounds()
    cam = ren.GetActiveCamera()
    cam.SetParallelProjection(bool(parallel))
    ren.ResetCamera(bounds)
    cam.Azimuth(azimuth)
    cam.Elevation(elevation)
    cam.OrthogonalizeViewUp()
    cam.Zoom(zoom)
    ren.ResetCameraClippingRange(bounds)
    ren.AddVolume(mv)
    if mapper is not None:
        set_mapper(scene, mapper)
    return scene


def set_mapper(scene, mapper):
    """Give the scene's vtkMultiVolume a new mapper with the scene's ports."""
    for port in sorted(scene.ports):
        src, vol = scene.ports[port]
        connect(mapper, scene.multivolume, port, src, vol)
    scene.multivolume.SetMapper(mapper)
    scene.notes["mapper"] = mapper
    return mapper


def render(scene, mapper=None, frames=1):
    """Render (with a new mapper when given); returns (uint8 frame, median ms)."""
    if mapper is not None:
        set_mapper(scene, mapper)
    clip = scene.renderer.GetActiveCamera().GetClippingRange()
    times = []
    for _ in range(max(1, frames)):
        t = time.perf_counter()
        scene.renderer.GetActiveCamera().Modified()
        scene.window.Render()
        times.append(1e3 * (time.perf_counter() - t))
    if scene.renderer.GetActiveCamera().GetClippingRange() != clip:
        raise RuntimeError("the clipping range changed during the render")
    ms = float(np.median(times[1:])) if len(times) > 1 else times[0]
    return R.grab_rgb(scene.window), ms


def reference(scene, step=R.DEFAULT_STEP, **kw):
    """The multi-volume reference of the scene (cached per step)."""
    from multivolume_reference import render_multivolume_reference
    cache = scene.notes.setdefault("references", {})
    key = (step, tuple(sorted(kw.items())))
    if key not in cache:
        cache[key] = render_multivolume_reference(scene.renderer, scene.inputs(),
                                                  size=scene.size, step=step, **kw)
    return cache[key]


# ---- synthetic volumes -------------------------------------------------------------

def numpy_image(vol, spacing=(1, 1, 1), origin=(0, 0, 0), extent_start=(0, 0, 0),
                direction=None, cells=False):
    """A vtkImageData of a (z, y, x) array as point (or cell) scalars."""
    img = R._numpy_to_image(vol, spacing, origin, extent_start)
    if cells:
        arr = img.GetPointData().GetScalars()
        img.GetPointData().RemoveArray(arr.GetName())
        e = list(img.GetExtent())
        e[1::2] = [v + 1 for v in e[1::2]]
        img.SetExtent(*e)
        img.GetCellData().SetScalars(arr)
    if direction is not None:
        img.SetDirectionMatrix(*np.asarray(direction, dtype=float).reshape(-1))
    return img


def blob_field(dims, blobs, smooth=1.0, top=1000.0, dtype=np.float32):
    """Smooth Gaussian blobs [(centre (x,y,z) in [-1,1], radius, weight)] on dims."""
    nx, ny, nz = dims
    z, y, x = np.meshgrid(np.linspace(-1, 1, nz), np.linspace(-1, 1, ny),
                          np.linspace(-1, 1, nx), indexing="ij")
    v = np.zeros((nz, ny, nx))
    for (cx, cy, cz), r, w in blobs:
        v += w * np.exp(-((x - cx) ** 2 + (y - cy) ** 2 + (z - cz) ** 2) / (2 * r * r))
    if smooth:
        v = ndimage.gaussian_filter(v, smooth, mode="nearest")
    return (top * v / max(v.max(), 1e-12)).astype(dtype)


def vase_field(dims, top=1150.0):
    """A vase-like shell of revolution about z (stands in for VTK's vase_1comp.vti)."""
    nx, ny, nz = dims
    z, y, x = np.meshgrid(np.linspace(0, 1, nz), np.linspace(-1, 1, ny),
                          np.linspace(-1, 1, nx), indexing="ij")
    radius = 0.45 + 0.3 * np.sin(np.pi * (0.2 + 0.9 * z)) ** 2
    r = np.sqrt(x * x + y * y)
    shell = np.exp(-((r - radius) / 0.08) ** 2) * (z > 0.05)
    base = np.exp(-((z - 0.08) / 0.05) ** 2) * (r < radius)
    v = ndimage.gaussian_filter(np.maximum(shell, base), 0.8, mode="nearest")
    return (top * v / v.max()).astype(np.float32)


def head_field(dims, top=1200.0):
    """A CT-like head stand-in for VTK's headsq/quarter (0..~1150, as its TFs expect)."""
    ph = R.phantom_volume(dims, dtype="float32", smooth=1.2)
    from vtk.util import numpy_support
    a = numpy_support.vtk_to_numpy(ph.GetPointData().GetScalars()).reshape(
        dims[2], dims[1], dims[0]).astype(np.float64)
    return (a * (top / 255.0)).astype(np.float32)


def data_dir():
    """$PREINTEGRATION_DATA_DIR, else <repo>/../shared/data (may not exist)."""
    import os
    import pathlib
    env = os.environ.get("PREINTEGRATION_DATA_DIR")
    root = pathlib.Path(__file__).resolve().parent.parent.parent
    return pathlib.Path(env) if env else root.parent / "shared" / "data"


class Messages:
    """Collects a VTK object's ErrorEvent and WarningEvent texts."""

    def __init__(self, *objs):
        self.errors, self.warnings = [], []
        for obj in objs:
            obj.AddObserver("ErrorEvent", self._error)
            obj.AddObserver("WarningEvent", self._warning)

    def _error(self, obj, event, data=None):
        self.errors.append(str(data))

    def _warning(self, obj, event, data=None):
        self.warnings.append(str(data))

    _error.CallDataType = vtk.VTK_STRING
    _warning.CallDataType = vtk.VTK_STRING
