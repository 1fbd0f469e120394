"""The integrator: render_reference, one float64 ray per pixel through the volume.

Owns the ray set-up in index space (clipping each ray to the volume's point box, the
z-buffer's end of the rays), trilinear sampling of the scalars, the sub-slab
integration of the emission-absorption model with the pre-integrated means of
transfer.py, front-to-back compositing and the composite over the background.
Reads a vtkRenderer (its size, background and camera, through camera.py), a vtkVolume
and its vtkImageData; it never renders a window, knows no VTK rendering and nothing of
the mapper.
"""
import sys
import time

import numpy as np
import vtk
from scipy import ndimage
from vtk.util import numpy_support

from .camera import _depth_to_distance, camera_rays, index_to_world_matrix
from .gradients import effective_gradient_opacity
from .shaded import ShadingContext, integrate_rays_shaded
from .shading import LIGHTING_MODELS, Lighting
from .transfer import DEFAULT_EPSILON, DEFAULT_TF_SAMPLES, TransferTables

#: Default ray step, in voxels (index-space length along the ray).
DEFAULT_STEP = 1.0 / 16.0


def _image_scalars(image):
    """The point scalars as a float64 (z, y, x) array, and the image's extent."""
    if image is None or not isinstance(image, vtk.vtkImageData):
        raise ValueError("input must be a vtkImageData")
    arr = image.GetPointData().GetScalars()
    if arr is None:
        raise ValueError("input has no point scalars (cell data is not supported)")
    if arr.GetNumberOfComponents() != 1:
        raise ValueError("only single-component scalars are supported (got %d)"
                         % arr.GetNumberOfComponents())
    ext = image.GetExtent()
    dims = [ext[1] - ext[0] + 1, ext[3] - ext[2] + 1, ext[5] - ext[4] + 1]
    if min(dims) < 2:
        raise ValueError("the volume must be at least 2 points thick on every axis: %r" % dims)
    data = numpy_support.vtk_to_numpy(arr).astype(np.float64).reshape(dims[2], dims[1], dims[0])
    if not np.all(np.isfinite(data)):
        raise ValueError("scalars contain NaN or infinity")
    return data, ext


def _scene_inputs(renderer, volume, image, prop):
    """The vtkVolume, vtkVolumeProperty and (updated) vtkImageData to integrate."""
    if volume is None:
        vols = renderer.GetVolumes()
        vols.InitTraversal()
        found = [vols.GetNextVolume() for _ in range(vols.GetNumberOfItems())]
        if len(found) != 1:
            raise ValueError("pass the volume: the renderer holds %d volumes" % len(found))
        volume = found[0]
    if prop is None:
        prop = volume.GetProperty()
    if image is None:
        mapper = volume.GetMapper()
        if mapper is None:
            raise ValueError("the volume has no mapper: pass image=")
        alg = mapper.GetInputAlgorithm()
        if alg is not None:
            alg.Update()
        image = mapper.GetInput()
    return volume, prop, image


def _clip_to_box(o_idx, d_idx, t_max, ext):
    """Clip each ray to the box [ext_min, ext_max] (slab method) and to [0, t_max].

    Returns (bmin, t0, t1): the box's lower corner and each ray's entry and exit.
    """
    bmin = np.array([ext[0], ext[2], ext[4]], dtype=float)
    bmax = np.array([ext[1], ext[3], ext[5]], dtype=float)
    t0 = np.zeros(len(t_max))
    t1 = t_max.copy()
    with np.errstate(divide="ignore", invalid="ignore"):
        for a in range(3):
            da, oa = d_idx[:, a], o_idx[:, a]
            par = np.abs(da) < 1e-15
            ta = (bmin[a] - oa) / da
            tb = (bmax[a] - oa) / da
            lo_t = np.where(par, -np.inf, np.minimum(ta, tb))
            hi_t = np.where(par, np.inf, np.maximum(ta, tb))
            outside = par & ((oa < bmin[a]) | (oa > bmax[a]))
            lo_t[outside] = np.inf
            t0 = np.maximum(t0, lo_t)
            t1 = np.minimum(t1, hi_t)
    return bmin, t0, t1


def _integrate_rays(data, tables, o_idx, d_idx, bmin, t0, t1, rays, n, rgb, depth):
    """Integrate the whole rays ``rays`` (n[i] sub-slabs each) into rgb and depth.

    Returns the number of samples taken.
    """
    npts = n + 1
    m = int(npts.sum())
    first = np.zeros(len(rays), dtype=np.int64)
    np.cumsum(npts[:-1], out=first[1:])
    h = (t1[rays] - t0[rays]) / n  # world length of one sub-slab, per ray
    k = np.arange(m, dtype=np.float64) - np.repeat(first, npts)
    t = np.repeat(t0[rays], npts) + k * np.repeat(h, npts)
    coords = [np.repeat(o_idx[rays, a] - bmin[a], npts) + t * np.repeat(d_idx[rays, a], npts)
              for a in (2, 1, 0)]
    s = ndimage.map_coordinates(data, coords, order=1, mode="nearest", prefilter=False)
    del coords, t, k
    # Sub-slab j lies between samples j and j + 1; the pair that straddles two
    # rays (j = a ray's last sample) is zeroed.
    tau, active, ctau = tables.slab_means_along(s, exclude=(first + n)[:-1])
    od = tau * np.repeat(h, npts)[:-1]  # optical depth of each sub-slab
    # Optical depth in front of each sub-slab, within its ray.
    cod = np.cumsum(od)
    base = np.concatenate([[0.0], cod])[first]  # depth accumulated before each ray
    before = (cod - od)[active] - np.repeat(base, n + 1)[active]
    alpha = -np.expm1(-od[active])
    # Colour of a sub-slab: its tau-weighted mean colour times its opacity.
    colour = ctau / tau[active, None]
    colour *= (alpha * np.exp(-before))[:, None]
    ray_idx = np.searchsorted(first, active, side="right") - 1
    for c in range(3):
        rgb[rays, c] = np.bincount(ray_idx, colour[:, c], minlength=len(rays))
    depth[rays] = np.add.reduceat(od, first)
    return m


def render_reference(renderer, volume=None, image=None, prop=None, size=None,
                     step=DEFAULT_STEP, zbuffer=None, background=None,
                     tf_samples=DEFAULT_TF_SAMPLES, epsilon=DEFAULT_EPSILON,
                     chunk_points=1_000_000, progress=None, return_alpha=False,
                     emulate_vtk_tables=False, lighting="corrected", lights=None,
                     gradient_offset=None):
    """Reference image of ``volume`` seen by ``renderer``'s active camera.

    renderer   : the vtkRenderer (camera, clipping range, viewport size, background).
    volume     : the vtkVolume (its matrix and property); default: the renderer's only volume.
    image      : the vtkImageData; default: the volume mapper's (updated) input.
    prop       : a vtkVolumeProperty overriding the volume's.
    size       : (width, height) in pixels; default: the renderer's size.
    step       : ray step in voxels (index-space length), default 1/16.
    zbuffer    : optional (H, W) window depths in [0, 1] (row 0 at the top) of opaque
                 geometry: each ray ends there.
    background : RGB in [0, 1], or an (H, W, 3) image (float [0, 1] or uint8)
                 behind the volume; default: the renderer's background colour.
    progress   : True/False to force a progress line on stderr; None: only for long runs.
    emulate_vtk_tables : evaluate the transfer functions as VTK 9.1's GPU ray caster
                 does (its 1D textures; see _vtk_texture_lookup), for diagnostics.
    lighting   : "corrected" (default) or "vtk91": the lighting model of a shaded
                 property (prop.GetShade(0)) for light sets other than the automatic
                 headlight (the headlight is VTK 9.1's in both; see shading.py).
    lights     : a list of vtkLight to use instead of the renderer's lights.
    gradient_offset : the gradients' fetch offset in voxels, for diagnostics; default
                 (None) VTK 9.1's n/(n-1) per axis.
    A shaded property or an effective gradient opacity (HasGradientOpacity, not
    disabled) takes the shaded integrator (shaded.py); otherwise the unshaded one.
    Returns an (H, W, 3) float64 RGB image in [0, 1] (and the (H, W) opacity if
    return_alpha).
    """
    t_start = time.perf_counter()
    if lighting not in LIGHTING_MODELS:
        raise ValueError("lighting must be one of %s, not %r" % (LIGHTING_MODELS, lighting))
    volume, prop, image = _scene_inputs(renderer, volume, image, prop)
    data, ext = _image_scalars(image)
    if size is None:
        size = renderer.GetSize()
    width, height = int(size[0]), int(size[1])
    if width < 1 or height < 1:
        raise ValueError("empty viewport %r" % (size,))
    step = float(step)
    if not step > 0:
        raise ValueError("step must be > 0")

    tables = TransferTables(prop, (data.min(), data.max()), tf_samples, epsilon,
                            emulate_vtk_tables)

    origins, dirs, lengths, inv = camera_rays(renderer, width, height)
    w2i = np.linalg.inv(index_to_world_matrix(image, volume))
    o_idx = origins.reshape(-1, 3) @ w2i[:3, :3].T + w2i[:3, 3]
    d_idx = dirs.reshape(-1, 3) @ w2i[:3, :3].T  # index units per world unit
    t_max = lengths.reshape(-1).copy()
    if zbuffer is not None:
        zb = np.asarray(zbuffer, dtype=float)
        if zb.shape != (height, width):
            raise ValueError("zbuffer must be %dx%d" % (height, width))
        t_max = np.minimum(t_max, _depth_to_distance(zb, origins, inv, width, height).reshape(-1))

    bmin, t0, t1 = _clip_to_box(o_idx, d_idx, t_max, ext)
    hit = np.nonzero(t1 > t0)[0]
    integrate = _integrate_rays
    go_func = effective_gradient_opacity(prop)
    if prop.GetShade(0) or go_func is not None:
        light = None
        ray_l = None
        if prop.GetShade(0):
            light = Lighting(renderer, volume, image, prop, lighting, lights)
            if light.complexity == 1:
                t_in = np.where(t1 > t0, t0, 0.0)  # rays that miss the box: any finite value
                entry = origins.reshape(-1, 3) + t_in[:, None] * dirs.reshape(-1, 3)
                ray_l = light.headlight_vectors(entry)
        ctx = ShadingContext(data, image, light, go_func, (data.min(), data.max()), ray_l,
                             gradient_offset)

        def integrate(*args):
            return integrate_rays_shaded(data, tables, ctx, *args[2:])
    speed = np.linalg.norm(d_idx, axis=1)  # voxels per world unit
    nsteps = np.maximum(1, np.ceil((t1[hit] - t0[hit]) * speed[hit] / step)).astype(np.int64)

    rgb = np.zeros((len(t_max), 3))
    depth = np.zeros(len(t_max))  # total optical depth
    total = int(nsteps.sum() + len(hit))
    show = progress if progress is not None else total > 40_000_000
    tty = hasattr(sys.stderr, "isatty") and sys.stderr.isatty()
    last_report = 0.0
    done = 0
    start = 0
    while start < len(hit):
        # A chunk of whole rays with at most chunk_points samples.
        cum = np.cumsum(nsteps[start:start + chunk_points] + 1)
        stop = start + max(1, int(np.searchsorted(cum, chunk_points, side="right")))
        done += integrate(data, tables, o_idx, d_idx, bmin, t0, t1,
                                hit[start:stop], nsteps[start:stop], rgb, depth)
        start = stop
        if show:
            el = time.perf_counter() - t_start
            if el - last_report > 2.0 or done == total:
                last_report = el
                sys.stderr.write("%sreference: %3.0f%% of %.1fM samples, %.1f s%s"
                                 % ("\r" if tty else "", 100.0 * done / total, total / 1e6,
                                    el, "" if tty else "\n"))
                sys.stderr.flush()
    if show and tty:
        sys.stderr.write("\n")

    alpha_img = (-np.expm1(-depth)).reshape(height, width)
    rgb = rgb.reshape(height, width, 3)
    if background is None:
        background = renderer.GetBackground()
    bg = np.asarray(background)
    if bg.dtype == np.uint8:
        bg = bg.astype(float) / 255.0
    bg = np.broadcast_to(np.asarray(bg, dtype=float), (height, width, 3))
    out = np.clip(rgb + (1.0 - alpha_img)[..., None] * bg, 0.0, 1.0)
    if return_alpha:
        return out, alpha_img
    return out
