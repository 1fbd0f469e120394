"""Float64 reference of several intersecting volumes (a vtkMultiVolume scene).

Owns the mixed-media integral of issue 18: several volumes, each with its own
vtkImageData grid (origin, spacing, extent, direction matrix), its own vtkVolume matrix
(position, orientation, scale, origin, user matrix), its own vtkVolumeProperty
(colour, scalar opacity, ScalarOpacityUnitDistance) and its own scalar range, seen
along the rays of a vtkRenderer's camera (orthographic or perspective, through the
single-volume reference's camera_rays). Where volumes overlap they are two media
sharing the same space: the extinctions add, kappa = sum_i kappa_i, and so do the
emissions, sum_i kappa_i c_i (trilinear scalars; outside its box a volume contributes
nothing). Each ray is cut at every volume's entry and exit, so that within a segment
the set of present media is constant, and each segment is integrated in sub-slabs of
at most ``step`` voxels of the finest volume present (default 1/16) with the pre-
integrated means of the single-volume reference's TransferTables (exact opacity for a
linear scalar in each sub-slab and medium; colour the extinction-weighted mean). With
one volume it is the single-volume render_reference, operation for operation.

Point data and cell data: cell scalars sit at cell centres and are interpolated
linearly between them, clamped at the box (the box is the points' box), which is what
VTK's GPU ray caster does with a cell-data texture.

Knows VTK data objects, vtkVolume/vtkMultiVolume placement and the reference package
(preint_reference); it never renders a window and knows nothing of any mapper beyond
reading a mapper's input connections.
"""
import numpy as np
import vtk
from scipy import ndimage
from vtk.util import numpy_support

import preint_reference as R
from preintegration.reference.gradients import (GradientOpacityTable, effective_gradient_opacity,
                                                gradient_magnitude, gradient_offsets,
                                                vtk_gradient)
from preintegration.reference.integrate import _clip_to_box
from preintegration.reference.shading import Lighting

DEFAULT_STEP = R.DEFAULT_STEP


class VolumeInput:
    """One port: scalars, their box in index space, world-to-index, transfer tables."""

    def __init__(self, image, volume, prop=None, tf_samples=R.DEFAULT_TF_SAMPLES,
                 epsilon=R.DEFAULT_EPSILON):
        if image is None or not isinstance(image, vtk.vtkImageData):
            raise ValueError("input must be a vtkImageData")
        prop = prop if prop is not None else (volume.GetProperty() if volume else None)
        if prop is None:
            raise ValueError("a volume without a property")
        arr = image.GetPointData().GetScalars()
        self.cells = arr is None
        if self.cells:
            arr = image.GetCellData().GetScalars()
        if arr is None:
            raise ValueError("input has no point or cell scalars")
        if arr.GetNumberOfComponents() != 1:
            raise ValueError("only single-component scalars (got %d)" % arr.GetNumberOfComponents())
        ext = image.GetExtent()
        dims = [ext[1] - ext[0] + 1, ext[3] - ext[2] + 1, ext[5] - ext[4] + 1]
        if self.cells:
            dims = [max(1, d - 1) for d in dims]
        elif min(dims) < 2:
            raise ValueError("the volume must be at least 2 points thick: %r" % dims)
        self.data = numpy_support.vtk_to_numpy(arr).astype(np.float64).reshape(
            dims[2], dims[1], dims[0])
        self.ext = ext
        self.image, self.volume = image, volume
        self.lit = None  # the shading of a render (shade_for)
        self.i2w = R.index_to_world_matrix(image, volume)
        self.w2i = np.linalg.inv(self.i2w)
        self.prop = prop
        self.tables = R.TransferTables(prop, (self.data.min(), self.data.max()),
                                       tf_samples, epsilon)
        # Index coordinates of the sampled array: points at ext_min; cells half a voxel in.
        self.offset = np.array([ext[0], ext[2], ext[4]], dtype=float) + (0.5 if self.cells else 0)

    def shade_for(self, renderer, entry_world, lighting="corrected"):
        """Prepares this port's shading for a render (None where it neither shades nor
        has a gradient opacity): its gradient opacity, lighting (its own frame, as one
        volume's) and the headlight vector of each ray entering it at entry_world."""
        go = effective_gradient_opacity(self.prop)
        shade = bool(self.prop.GetShade(0))
        self.lit = None
        if not shade and go is None:
            return
        light = Lighting(renderer, self.volume, self.image, self.prop, lighting) if shade else None
        ray_l = light.headlight_vectors(entry_world) if light and light.complexity == 1 else None
        nz, ny, nx = self.data.shape
        self.lit = dict(light=light, ray_l=ray_l, offsets=gradient_offsets((nx, ny, nz)),
                        spacing=np.array(self.image.GetSpacing(), dtype=float),
                        go=None if go is None else GradientOpacityTable(
                            go, (self.data.min(), self.data.max())))

    def shade(self, o_idx, d_idx, t, rays, tau, active, ctau):
        """The shaded integrator's rule (shaded.py) on this port's sub-slabs between
        consecutive points o_idx + t d_idx: tau (all sub-slabs) times the mean gradient
        opacity of their two ends; returns the active sub-slabs' tau * lit colour, the
        colour lit at each end and clamped, the two ends averaged."""
        ctx = self.lit
        need = np.unique(np.concatenate([active, active + 1]))
        ia, ib = np.searchsorted(need, active), np.searchsorted(need, active + 1)
        coords = np.stack([o_idx[need, a] - self.offset[a] + t[need] * d_idx[need, a]
                           for a in (2, 1, 0)])
        grad = vtk_gradient(self.data, coords, ctx["spacing"], ctx["offsets"])
        cbar = ctau / tau[active, None]
        if ctx["go"] is not None:
            g = ctx["go"](gradient_magnitude(grad, ctx["spacing"]))
            tau[active] *= 0.5 * (g[ia] + g[ib])
        lit = cbar
        if ctx["light"] is not None:
            index = o_idx[need] + t[need, None] * d_idx[need]
            ray_l = None if ctx["ray_l"] is None else ctx["ray_l"][rays[need]]
            a_t, s_t = ctx["light"].terms(grad, index, ray_l)
            lit = 0.5 * (np.clip(a_t[ia] * cbar + s_t[ia], 0.0, 1.0) +
                         np.clip(a_t[ib] * cbar + s_t[ib], 0.0, 1.0))
        return tau[active, None] * lit

    def world_bounds(self):
        e = self.ext
        c = np.array([[i, j, k, 1.0] for i in e[0:2] for j in e[2:4] for k in e[4:6]]) @ self.i2w.T
        c = c[:, :3] / c[:, 3:4]
        lo, hi = c.min(axis=0), c.max(axis=0)
        return [lo[0], hi[0], lo[1], hi[1], lo[2], hi[2]]

    def scalars(self, o_idx, d_idx, t):
        """Trilinear scalars at index points o_idx + t d_idx (per point arrays)."""
        coords = [o_idx[:, a] - self.offset[a] + t * d_idx[:, a] for a in (2, 1, 0)]
        return ndimage.map_coordinates(self.data, coords, order=1, mode="nearest",
                                       prefilter=False)


def inputs_from_multivolume(multivolume, mapper=None):
    """[(port, image, vtkVolume)] of a vtkMultiVolume whose mapper has inputs on ports."""
    mapper = mapper or multivolume.GetMapper()
    out = []
    for port in range(mapper.GetNumberOfInputPorts()):
        if mapper.GetNumberOfInputConnections(port) < 1:
            continue
        alg = mapper.GetInputAlgorithm(port, 0)
        if alg is not None:
            alg.Update()
        image = mapper.GetInputDataObject(port, 0)
        out.append((port, image, multivolume.GetVolume(port)))
    return out


def _segments(t0, t1, speeds, step):
    """Cut every ray at each volume's entry and exit.

    t0, t1: (V, R) entries and exits (t1 <= t0 where the ray misses volume i);
    speeds: (V, R) voxels per world unit. Returns (ray, a, b, n, present) per segment,
    in ray order and front to back within a ray; present is (S, V) bool.
    """
    V, nr = t0.shape
    hit = t1 > t0
    lo = np.where(hit, t0, np.inf).min(axis=0)
    lo = np.where(np.isfinite(lo), lo, 0.0)
    pts = np.concatenate([np.where(hit, t0, lo), np.where(hit, t1, lo)], axis=0)  # (2V, R)
    pts = np.sort(pts, axis=0)
    a, b = pts[:-1].T, pts[1:].T  # (R, 2V-1)
    mid = 0.5 * (a + b)
    present = (hit.T[:, None, :] & (t0.T[:, None, :] < mid[..., None])
               & (mid[..., None] < t1.T[:, None, :]))  # (R, 2V-1, V)
    keep = (b > a) & present.any(axis=2)
    ray = np.nonzero(keep)[0]
    present = present[keep]
    a, b = a[keep], b[keep]
    speed = np.where(present, speeds.T[ray], 0.0).max(axis=1)
    n = np.maximum(1, np.ceil((b - a) * speed / step)).astype(np.int64)
    return ray, a, b, n, present


def _integrate_chunk(inputs, o_idx, d_idx, seg, out_rgb, out_depth):
    """Integrate whole rays given by their segments into out_rgb / out_depth."""
    ray, a, b, n, present = seg
    npts = n + 1
    m = int(npts.sum())
    first = np.zeros(len(ray), dtype=np.int64)
    np.cumsum(npts[:-1], out=first[1:])
    h = (b - a) / n
    k = np.arange(m, dtype=np.float64) - np.repeat(first, npts)
    t = np.repeat(a, npts) + k * np.repeat(h, npts)
    pray = np.repeat(ray, npts)
    tau = np.zeros(m - 1)
    ctau = np.zeros((m - 1, 3))
    for i, inp in enumerate(inputs):
        mask = np.repeat(present[:, i], npts)
        g = np.nonzero(mask)[0]
        if len(g) < 2:
            continue
        s = inp.scalars(o_idx[i][pray[g]], d_idx[i][pray[g]], t[g])
        seg_i = np.nonzero(present[:, i])[0]
        last_local = np.cumsum(npts[seg_i]) - 1  # each segment's last point, local
        tau_i, act, ctau_i = inp.tables.slab_means_along(s, exclude=last_local[:-1])
        if inp.lit is not None and len(act):
            ctau_i = inp.shade(o_idx[i][pray[g]], d_idx[i][pray[g]], t[g], pray[g], tau_i,
                               act, ctau_i)
        tau[g[:-1]] += tau_i
        ctau[g[act]] += ctau_i
    tau[(first + n)[:-1]] = 0.0  # pairs that straddle two segments
    od = tau * np.repeat(h, npts)[:-1]
    # Rays own consecutive segments: optical depth in front of each sub-slab, per ray.
    sub_ray = pray[:-1]
    cod = np.cumsum(od)
    ray_first = np.searchsorted(sub_ray, sub_ray, side="left")
    base = np.concatenate([[0.0], cod])[ray_first]
    before = cod - od - base
    active = np.nonzero(tau > 0)[0]
    alpha = -np.expm1(-od[active])
    colour = ctau[active] / tau[active, None]
    colour *= (alpha * np.exp(-before[active]))[:, None]
    nrays = out_rgb.shape[0]
    for c in range(3):
        out_rgb[:, c] += np.bincount(sub_ray[active], colour[:, c], minlength=nrays)
    out_depth += np.bincount(sub_ray, od, minlength=nrays)


def render_multivolume_reference(renderer, inputs, size=None, step=DEFAULT_STEP,
                                 background=None, zbuffer=None, return_alpha=False,
                                 chunk_points=1_000_000, tf_samples=R.DEFAULT_TF_SAMPLES,
                                 clip_planes=None, lighting="corrected"):
    """Reference image of several volumes seen by ``renderer``'s active camera.

    inputs: a vtkMultiVolume, or a list of (image, vtkVolume) / (image, vtkVolume,
    vtkVolumeProperty) / VolumeInput, in port order (the order does not change the
    result: the media add). step: sub-slab length in voxels of the finest volume
    present. zbuffer/background as in preint_reference.render_reference. clip_planes:
    (origin, normal) world planes, the side the normal points to kept (a mapper's
    clipping planes). A port that shades or has a gradient opacity is lit as one volume
    (shaded.py's rule, in its own frame, lighting its model), each medium's emission
    lit before the media add. Returns an (H, W, 3) float64 RGB image in [0, 1] (and the
    (H, W) opacity if return_alpha).
    """
    if isinstance(inputs, vtk.vtkMultiVolume):
        inputs = [(img, vol) for _, img, vol in inputs_from_multivolume(inputs)]
    vins = [x if isinstance(x, VolumeInput) else VolumeInput(*x, tf_samples=tf_samples)
            for x in inputs]
    if not vins:
        raise ValueError("no volume")
    if size is None:
        size = renderer.GetSize()
    width, height = int(size[0]), int(size[1])
    if not float(step) > 0:
        raise ValueError("step must be > 0")
    origins, dirs, lengths, inv = R.camera_rays(renderer, width, height)
    o_w, d_w = origins.reshape(-1, 3), dirs.reshape(-1, 3)
    t_max = lengths.reshape(-1).copy()
    if zbuffer is not None:
        zb = np.asarray(zbuffer, dtype=float)
        if zb.shape != (height, width):
            raise ValueError("zbuffer must be %dx%d" % (height, width))
        t_max = np.minimum(t_max, R._depth_to_distance(zb, origins, inv, width, height).reshape(-1))
    t_min = np.zeros_like(t_max)
    for origin, normal in clip_planes or ():
        # Kept where (o + t d - origin) . n >= 0.
        n = np.asarray(normal, dtype=float)
        f0 = (o_w - np.asarray(origin, dtype=float)) @ n
        dn = d_w @ n
        with np.errstate(divide="ignore", invalid="ignore"):
            tc = -f0 / dn
        t_min = np.where(dn > 0, np.maximum(t_min, tc), t_min)
        t_max = np.where(dn < 0, np.minimum(t_max, tc), t_max)
        t_max = np.where((dn == 0) & (f0 < 0), 0.0, t_max)
    o_idx, d_idx, t0s, t1s, speeds = [], [], [], [], []
    for inp in vins:
        oi = o_w @ inp.w2i[:3, :3].T + inp.w2i[:3, 3]
        di = d_w @ inp.w2i[:3, :3].T
        _, t0, t1 = _clip_to_box(oi, di, t_max, inp.ext)
        t0 = np.maximum(t0, t_min)
        inp.shade_for(renderer, o_w + np.where(t1 > t0, t0, 0.0)[:, None] * d_w, lighting)
        o_idx.append(oi)
        d_idx.append(di)
        t0s.append(t0)
        t1s.append(t1)
        speeds.append(np.linalg.norm(di, axis=1))
    t0s, t1s, speeds = np.array(t0s), np.array(t1s), np.array(speeds)
    nrays = len(t_max)
    rgb = np.zeros((nrays, 3))
    depth = np.zeros(nrays)
    seg = _segments(t0s, t1s, speeds, float(step))
    ray, a, b, n, present = seg
    # Chunks of whole rays with about chunk_points samples.
    cum = np.cumsum(n + 1)
    start = 0
    while start < len(ray):
        limit = (cum[start - 1] if start else 0) + chunk_points
        stop = max(start + 1, int(np.searchsorted(cum, limit, side="right")))
        while stop < len(ray) and ray[stop] == ray[stop - 1]:
            stop += 1
        sl = slice(start, stop)
        _integrate_chunk(vins, o_idx, d_idx, (ray[sl], a[sl], b[sl], n[sl], present[sl]),
                         rgb, depth)
        start = stop
    alpha_img = (-np.expm1(-depth)).reshape(height, width)
    rgb = rgb.reshape(height, width, 3)
    if background is None:
        background = renderer.GetBackground()
    bg = np.asarray(background)
    if bg.dtype == np.uint8:
        bg = bg.astype(float) / 255.0
    bg = np.broadcast_to(np.asarray(bg, dtype=float), (height, width, 3))
    out = np.clip(rgb + (1.0 - alpha_img)[..., None] * bg, 0.0, 1.0)
    return (out, alpha_img) if return_alpha else out

