"""Float64 CPU reference for the emission-absorption volume rendering model.

``preintegration.reference`` (needs numpy and scipy) is the yardstick of the project's
quality tests, benchmarks and demo; the tests import it as ``preint_reference``, an
alias of this very module. Typical use::

    from preintegration import reference as R
    scene = R.standard_scene("rotated", "sharp")
    ref = R.reference_for(scene)                    # (H, W, 3) float RGB in [0, 1]
    img, ms = R.render_with(my_mapper_factory, scene)
    print(R.psnr(img, ref))

It
integrates the optical model of ``DESIGN.md`` section 1 along one ray per pixel
centre, independently of OpenGL:

* extinction per unit length   tau(s) = -ln(1 - min(alpha_u(s), 1 - eps)) / u,
  with alpha_u the property's scalar opacity and u its ScalarOpacityUnitDistance
  (world units);
* emission c(s) tau(s), premultiplied colour, front-to-back "over" compositing,
  the result composited over the renderer's background (or a given image);
* rays from VTK's own camera: the inverse of
  ``camera.GetCompositeProjectionTransformMatrix(aspect, -1, 1)`` unprojects each
  pixel centre at NDC z = -1 (near plane, where the ray starts, so a camera inside
  the volume works) and z = +1 (far plane);
* the volume's box is VTK's point-data box (first to last point centre, in index
  space ``[extent_min, extent_max]``), placed in the world by the image's origin,
  spacing, direction matrix and extent and by the vtkVolume's matrix (position,
  orientation, scale, origin, user matrix);
* trilinear scalars (``scipy.ndimage.map_coordinates``, order 1) at steps of at
  most ``step`` voxels (default 1/16) along each ray;
* transfer functions evaluated as VTK evaluates them: ``GetTable`` of the
  vtkPiecewiseFunction / vtkColorTransferFunction at 65537 values over the data's
  scalar range. Between two consecutive samples the scalar is taken as linear, and
  the sub-slab is integrated through the cumulative integrals T(s) = int tau ds
  and K(s) = int c tau ds of that table, so a narrow opacity spike between two
  samples is neither missed nor over-weighted: each sub-slab's opacity is exact
  for that linear scalar; only its colour is the tau-weighted mean colour, without
  the attenuation inside the sub-slab (a second-order error at 1/16 voxel);
* VTK 9.1's vtkColorTransferFunction::GetTable returns black for an entry exactly
  at the first node when the table starts below it: those entries use GetColor;
* optional opaque geometry: a z-buffer (window depth in [0, 1]) ends each ray at
  the surface, and a background image supplies the surface's colour.

Conventions: float images are RGB in [0, 1], uint8 images in 0..255; every image
is H x W x 3 with row 0 at the TOP (as written to PNG), which is what
:func:`grab_rgb` returns too.

How it compares with VTK's vtkGPUVolumeRayCastMapper (9.1), measured in
``Testing/Python/TestReferenceVsGPURayCast.py`` (see README "Measuring quality"):
VTK's ray caster is a right-endpoint Riemann sum of the same model (first sample
one step after the entry point, the last partial step dropped, each sample's
opacity corrected as 1 - (1 - alpha_u)^(d/u)), so it converges to this reference as
its sample distance shrinks. Known VTK deviations, kept out of the reference:

* its 1D colour/opacity textures hold ``GetTable(lo, hi, W)`` (W = max(1024, next
  power of two of EstimateMinNumberOfSamples)) but are read with the texel-centre
  convention, so the transfer functions it applies are stretched by W/(W-1) about
  the middle of the scalar range (a shift of up to half a table entry);
* it stops a ray when its opacity exceeds 254/255 (early ray termination);
* its step is ``SampleDistance`` in the dataset's coordinates, before the
  vtkVolume's matrix: for a vtkVolume with a scale k it therefore behaves as if
  ScalarOpacityUnitDistance were k*u (this reference uses world units).
"""
from __future__ import annotations

import math
import sys
import time
from dataclasses import dataclass, field

import numpy as np
import vtk
from scipy import ndimage
from vtk.util import numpy_support

__all__ = [
    "DEFAULT_STEP", "DEFAULT_EPSILON", "TransferTables", "index_to_world_matrix",
    "camera_rays", "render_reference", "grab_rgb", "grab_zbuffer", "to_uint8",
    "psnr", "ssim", "phantom_volume", "rt_analytic_volume", "sharp_property",
    "smooth_property", "Scene", "make_scene", "gpu_raycast_factory", "mapper_factory",
    "standard_scene", "STANDARD_SCENES", "refine_vtk_tables", "as_scalar_type",
    "geometry_layer",
    "render_with", "reference_for", "quality_rows", "format_table", "save_png",
]

#: Default ray step, in voxels (index-space length along the ray).
DEFAULT_STEP = 1.0 / 16.0
#: Opacities are clamped to 1 - eps before tau = -ln(1 - alpha) (as the table filter).
DEFAULT_EPSILON = 1e-7
#: Number of transfer-function samples over the scalar range.
DEFAULT_TF_SAMPLES = 65537


# --------------------------------------------------------------------------
# Transfer functions
# --------------------------------------------------------------------------
def _vtk_mat(m):
    return np.array([[m.GetElement(i, j) for j in range(4)] for i in range(4)], dtype=float)


class TransferTables:
    """The property's transfer functions sampled finely, with their integrals.

    Over ``n`` equally spaced scalars s_i in ``scalar_range`` it holds alpha_u(s_i),
    c(s_i), tau(s_i) and the cumulative trapezoid integrals T(s) = int tau ds and
    K(s) = int c tau ds, so that the mean of tau (and of c tau) over any scalar
    interval is a difference quotient.
    """

    def __init__(self, prop, scalar_range, n=DEFAULT_TF_SAMPLES, epsilon=DEFAULT_EPSILON,
                 emulate_vtk_tables=False):
        if prop is None:
            raise ValueError("no vtkVolumeProperty")
        lo, hi = float(scalar_range[0]), float(scalar_range[1])
        if not (math.isfinite(lo) and math.isfinite(hi)):
            raise ValueError("scalar range is not finite: %r" % (scalar_range,))
        if hi - lo < 1e-6 * max(1.0, abs(lo)):  # (nearly) constant data
            lo, hi = lo - 0.5, hi + 0.5
        if prop.GetShade():
            raise ValueError("the reference has no shading: turn Shade off")
        if prop.HasGradientOpacity(0):
            raise ValueError("the reference has no gradient opacity")
        self.lo, self.hi, self.n = lo, hi, int(n)
        self.delta = (hi - lo) / (self.n - 1)
        self.unit_distance = float(prop.GetScalarOpacityUnitDistance(0))
        if not self.unit_distance > 0:
            raise ValueError("ScalarOpacityUnitDistance must be > 0")
        self.s = np.linspace(lo, hi, self.n)

        alpha = np.zeros(self.n)
        prop.GetScalarOpacity(0).GetTable(lo, hi, self.n, alpha)
        rgb = np.zeros(3 * self.n)
        if prop.GetColorChannels(0) == 1:
            gray = np.zeros(self.n)
            prop.GetGrayTransferFunction(0).GetTable(lo, hi, self.n, gray)
            rgb = np.repeat(gray[:, None], 3, axis=1)
        else:
            ctf = prop.GetRGBTransferFunction(0)
            ctf.GetTable(lo, hi, self.n, rgb)
            rgb = rgb.reshape(self.n, 3)
            # VTK 9.1's vtkColorTransferFunction::GetTable returns black for a table
            # entry exactly at the first node when the table starts below it;
            # GetColor is right there.
            for i in np.nonzero(~rgb.any(axis=1))[0]:
                rgb[i] = ctf.GetColor(self.s[i])
        if emulate_vtk_tables:
            alpha = _vtk_texture_lookup(prop.GetScalarOpacity(0), lo, hi, self.s, 1)
            if prop.GetColorChannels(0) == 1:
                g = _vtk_texture_lookup(prop.GetGrayTransferFunction(0), lo, hi, self.s, 1)
                rgb = np.repeat(g[:, None], 3, axis=1)
            else:
                rgb = _vtk_texture_lookup(prop.GetRGBTransferFunction(0), lo, hi, self.s, 3)
        self.alpha_u = np.clip(alpha, 0.0, 1.0)
        self.rgb = np.clip(rgb, 0.0, 1.0)
        self.tau = -np.log1p(-np.minimum(self.alpha_u, 1.0 - epsilon)) / self.unit_distance
        ctau = self.rgb * self.tau[:, None]
        f = np.concatenate([self.tau[:, None], ctau], axis=1)  # (n, 4): tau, c*tau
        cum = np.zeros_like(f)
        cum[1:] = np.cumsum(0.5 * (f[1:] + f[:-1]) * self.delta, axis=0)
        self.f = f
        self.cum = cum  # (n, 4): T, K_r, K_g, K_b
        self._tables = {"f": (f, np.diff(f, axis=0)), "cum": (cum, np.diff(cum, axis=0))}

    def _lookup(self, which, s):
        table, slope = self._tables[which]
        x = (np.asarray(s, dtype=float) - self.lo) / self.delta
        np.clip(x, 0.0, self.n - 1.0, out=x)
        i0 = np.minimum(x.astype(np.int64), self.n - 2)
        x -= i0
        out = slope[i0]
        out *= x[..., None]
        out += table[i0]
        return out

    def values(self, s):
        """(tau, c*tau) at scalars s, shape s.shape + (4,)."""
        return self._lookup("f", s)

    def integrals(self, s):
        """(T, K_r, K_g, K_b) at scalars s, shape s.shape + (4,)."""
        return self._lookup("cum", s)

    def _lookup1(self, col, x, i0):
        """Column col of the integral table at grid positions (i0, fraction x)."""
        c = self.cum[:, col]
        return c[i0] + (c[i0 + 1] - c[i0]) * x

    def slab_means_along(self, s, exclude=None):
        """Means over the sub-slabs [s[j], s[j+1]] of consecutive samples s.

        Returns (tau_mean, active, ctau_mean): tau_mean for every sub-slab (0 for the
        indices in ``exclude``), the indices of the sub-slabs with tau_mean > 0, and
        the mean of c*tau (active, 3) for those only (a transparent sub-slab needs
        no colour).
        """
        x = (np.asarray(s, dtype=float) - self.lo) / self.delta
        np.clip(x, 0.0, self.n - 1.0, out=x)
        i0 = np.minimum(x.astype(np.int64), self.n - 2)
        x -= i0
        T = self._lookup1(0, x, i0)
        ds = np.diff(s)
        small = np.abs(ds) < 1e-4 * self.delta
        ds_safe = np.where(small, 1.0, ds)
        tau = np.diff(T) / ds_safe
        small_idx = np.nonzero(small)[0]
        if len(small_idx):
            tau[small_idx] = self.values(0.5 * (s[small_idx] + s[small_idx + 1]))[:, 0]
        if exclude is not None:
            tau[exclude] = 0.0
        active = np.nonzero(tau > 0)[0]
        a, b = active, active + 1
        ctau = np.empty((len(active), 3))
        for c in range(3):
            ctau[:, c] = self._lookup1(c + 1, x[b], i0[b]) - self._lookup1(c + 1, x[a], i0[a])
        ctau /= ds_safe[active, None]
        sm = np.nonzero(small[active])[0]
        if len(sm):
            j = active[sm]
            ctau[sm] = self.values(0.5 * (s[j] + s[j + 1]))[:, 1:]
        return tau, active, ctau

    def slab_means(self, sa, sb):
        """Mean of (tau, c*tau) over the scalar interval [sa, sb] (either order)."""
        ds = sb - sa
        small = np.abs(ds) < 1e-4 * self.delta
        safe = np.where(small, 1.0, ds)
        mean = (self.integrals(sb) - self.integrals(sa)) / safe[..., None]
        if np.any(small):
            mean[small] = self.values(0.5 * (sa[small] + sb[small]))
        return mean


def _vtk_texture_lookup(func, lo, hi, s, ncomp):
    """func at s as vtkOpenGLGPUVolumeRayCastMapper 9.1 applies it (diagnostics only).

    Its 1D texture holds GetTable(lo, hi, W), W = max(1024, NearestPowerOfTwo(
    EstimateMinNumberOfSamples(lo, hi))), read linearly at x = (s - lo)/(hi - lo) with
    the texel-centre convention, i.e. at table position x W - 1/2 (clamped).
    """
    w = max(1024, vtk.vtkMath.NearestPowerOfTwo(int(func.EstimateMinNumberOfSamples(lo, hi))))
    table = np.zeros(w * ncomp)
    func.GetTable(lo, hi, w, table)
    table = table.reshape(w, ncomp)
    pos = np.clip((s - lo) / (hi - lo) * w - 0.5, 0.0, w - 1.0)
    out = np.stack([np.interp(pos, np.arange(w), table[:, c]) for c in range(ncomp)], axis=1)
    return out[:, 0] if ncomp == 1 else out


# --------------------------------------------------------------------------
# Geometry
# --------------------------------------------------------------------------
def index_to_world_matrix(image, volume=None):
    """4x4 matrix taking VTK structured indices (i, j, k) to world coordinates.

    Indices are absolute (as in the extent, which need not start at 0): point (i,j,k)
    sits at origin + D (spacing * ijk), D the image's direction matrix, then the
    vtkVolume's matrix (position, orientation, scale, origin, user matrix) applies.
    """
    m = np.eye(4)
    spacing = np.array(image.GetSpacing(), dtype=float)
    direction = np.eye(3)
    if hasattr(image, "GetDirectionMatrix"):
        d = image.GetDirectionMatrix()
        direction = np.array([[d.GetElement(i, j) for j in range(3)] for i in range(3)])
    m[:3, :3] = direction * spacing[None, :]
    m[:3, 3] = image.GetOrigin()
    if volume is not None:
        m = _vtk_mat(volume.GetMatrix()) @ m
    return m


def camera_rays(renderer, width=None, height=None):
    """Rays through the pixel centres of the renderer's viewport.

    Returns (origins, directions, lengths, ndc_to_world) with origins on the near
    plane (H, W, 3), unit directions (H, W, 3), the distance to the far plane
    (H, W), and the inverse composite projection; row 0 is the top row.
    """
    if width is None or height is None:
        width, height = renderer.GetSize()
    aspect = renderer.GetTiledAspectRatio() if hasattr(renderer, "GetTiledAspectRatio") \
        else width / float(height)
    cam = renderer.GetActiveCamera()
    comp = _vtk_mat(cam.GetCompositeProjectionTransformMatrix(aspect, -1, 1))
    inv = np.linalg.inv(comp)
    x = 2.0 * (np.arange(width) + 0.5) / width - 1.0
    y = 2.0 * (np.arange(height)[::-1] + 0.5) / height - 1.0  # top row first
    X, Y = np.meshgrid(x, y)
    ones = np.ones_like(X)

    def unproject(z):
        p = np.stack([X, Y, z * ones, ones], axis=-1) @ inv.T
        return p[..., :3] / p[..., 3:4]

    near, far = unproject(-1.0), unproject(1.0)
    d = far - near
    length = np.linalg.norm(d, axis=-1)
    return near, d / length[..., None], length, inv


def _depth_to_distance(zbuffer, origins, inv, width, height):
    """World distance from the near-plane origin to the z-buffer depth per pixel."""
    x = 2.0 * (np.arange(width) + 0.5) / width - 1.0
    y = 2.0 * (np.arange(height)[::-1] + 0.5) / height - 1.0
    X, Y = np.meshgrid(x, y)
    z = 2.0 * np.asarray(zbuffer, dtype=float) - 1.0
    p = np.stack([X, Y, z, np.ones_like(X)], axis=-1) @ inv.T
    p = p[..., :3] / p[..., 3:4]
    return np.linalg.norm(p - origins, axis=-1)


def _image_scalars(image):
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


# --------------------------------------------------------------------------
# The integrator
# --------------------------------------------------------------------------
def render_reference(renderer, volume=None, image=None, prop=None, size=None,
                     step=DEFAULT_STEP, zbuffer=None, background=None,
                     tf_samples=DEFAULT_TF_SAMPLES, epsilon=DEFAULT_EPSILON,
                     chunk_points=1_000_000, progress=None, return_alpha=False,
                     emulate_vtk_tables=False):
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
    Returns an (H, W, 3) float64 RGB image in [0, 1] (and the (H, W) opacity if
    return_alpha).
    """
    t_start = time.perf_counter()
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

    # Clip each ray to the box [ext_min, ext_max] (slab method) and to [0, t_max].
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
    hit = np.nonzero(t1 > t0)[0]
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
        rays = hit[start:stop]
        n = nsteps[start:stop]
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
        done += m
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


# --------------------------------------------------------------------------
# Images and metrics
# --------------------------------------------------------------------------
def grab_rgb(render_window):
    """The window's back buffer as an (H, W, 3) uint8 array, row 0 at the top."""
    w2i = vtk.vtkWindowToImageFilter()
    w2i.SetInput(render_window)
    w2i.SetInputBufferTypeToRGB()
    w2i.ReadFrontBufferOff()
    w2i.ShouldRerenderOff()
    w2i.Update()
    img = w2i.GetOutput()
    w, h, _ = img.GetDimensions()
    a = numpy_support.vtk_to_numpy(img.GetPointData().GetScalars()).reshape(h, w, 3)
    return np.ascontiguousarray(a[::-1])


def grab_zbuffer(render_window):
    """The window's depth buffer as (H, W) floats in [0, 1], row 0 at the top."""
    w, h = render_window.GetSize()
    z = vtk.vtkFloatArray()
    render_window.GetZbufferData(0, 0, w - 1, h - 1, z)
    return np.ascontiguousarray(numpy_support.vtk_to_numpy(z).reshape(h, w)[::-1]).astype(float)


def _as255(img):
    a = np.asarray(img)
    if a.dtype == np.uint8:
        return a.astype(np.float64)
    return np.asarray(a, dtype=np.float64) * 255.0


def to_uint8(img):
    """A float [0, 1] image rounded to uint8 (as OpenGL stores it)."""
    return np.clip(np.rint(_as255(img)), 0, 255).astype(np.uint8)


def psnr(a, b):
    """PSNR in dB (peak 255) of two images (uint8 in 0..255, floats in [0, 1])."""
    a, b = _as255(a), _as255(b)
    if a.shape != b.shape:
        raise ValueError("shapes differ: %r vs %r" % (a.shape, b.shape))
    mse = np.mean((a - b) ** 2)
    return float("inf") if mse == 0 else 10.0 * math.log10(255.0 ** 2 / mse)


def ssim(a, b, sigma=1.5):
    """Mean SSIM (Wang et al. 2004, Gaussian window) over the RGB channels."""
    a, b = _as255(a), _as255(b)
    c1, c2 = (0.01 * 255) ** 2, (0.03 * 255) ** 2
    vals = []
    for ch in range(a.shape[-1]):
        x, y = a[..., ch], b[..., ch]
        g = lambda z: ndimage.gaussian_filter(z, sigma, truncate=3.5)  # noqa: E731
        mx, my = g(x), g(y)
        sxx = g(x * x) - mx * mx
        syy = g(y * y) - my * my
        sxy = g(x * y) - mx * my
        m = ((2 * mx * my + c1) * (2 * sxy + c2)) / ((mx * mx + my * my + c1) * (sxx + syy + c2))
        vals.append(m.mean())
    return float(np.mean(vals))


def save_png(img, path):
    """Write an image (uint8 or float [0, 1], row 0 at the top) as PNG."""
    a = to_uint8(img)
    h, w = a.shape[:2]
    vimg = vtk.vtkImageData()
    vimg.SetDimensions(w, h, 1)
    arr = numpy_support.numpy_to_vtk(np.ascontiguousarray(a[::-1]).reshape(-1, a.shape[2]))
    vimg.GetPointData().SetScalars(arr)
    wr = vtk.vtkPNGWriter()
    wr.SetFileName(str(path))
    wr.SetInputData(vimg)
    wr.Write()


# --------------------------------------------------------------------------
# Synthetic volumes and transfer functions
# --------------------------------------------------------------------------
def _numpy_to_image(vol, spacing=(1, 1, 1), origin=(0, 0, 0), extent_start=(0, 0, 0)):
    nz, ny, nx = vol.shape
    img = vtk.vtkImageData()
    e = extent_start
    img.SetExtent(e[0], e[0] + nx - 1, e[1], e[1] + ny - 1, e[2], e[2] + nz - 1)
    img.SetSpacing(*spacing)
    img.SetOrigin(*origin)
    arr = numpy_support.numpy_to_vtk(np.ascontiguousarray(vol).reshape(-1), deep=1)
    arr.SetName("scalars")
    img.GetPointData().SetScalars(arr)
    return img


#: Phantom levels as fractions of the full range: air, soft tissue, organ, bone.
PHANTOM_LEVELS = {"air": 0.0, "tissue": 0.40, "organ": 0.55, "bone": 0.85}


def phantom_volume(dims=(64, 64, 64), dtype="uint8", spacing=(1.0, 1.0, 1.0),
                   origin=(0.0, 0.0, 0.0), extent_start=(0, 0, 0), smooth=1.5):
    """A smooth CT-like phantom as a vtkImageData.

    An ellipsoidal 'soft tissue' body with gently varying density, two 'organs',
    and 'bone' (an ellipsoidal shell and a spine-like rod), blurred by a Gaussian of
    ``smooth`` voxels so that edges span a few voxels. dtype 'uint8' gives values in
    0..255, 'uint16' in 0..4095 (12-bit CT-like). Levels: PHANTOM_LEVELS times the top.
    """
    nx, ny, nz = dims
    z, y, x = np.meshgrid(np.linspace(-1, 1, nz), np.linspace(-1, 1, ny),
                          np.linspace(-1, 1, nx), indexing="ij")
    L = PHANTOM_LEVELS
    body = (x / 0.88) ** 2 + (y / 0.72) ** 2 + (z / 0.85) ** 2 <= 1.0
    v = np.where(body, L["tissue"] + 0.04 * np.sin(3.1 * x + 1.3) * np.cos(2.3 * y - 0.4)
                 + 0.03 * np.sin(2.7 * z + 0.7), L["air"])
    organ1 = ((x + 0.3) / 0.25) ** 2 + ((y - 0.1) / 0.2) ** 2 + ((z + 0.1) / 0.3) ** 2 <= 1
    organ2 = ((x - 0.32) / 0.2) ** 2 + ((y + 0.05) / 0.28) ** 2 + ((z - 0.15) / 0.25) ** 2 <= 1
    v = np.where(organ1 | organ2, L["organ"], v)
    r = np.sqrt((x / 0.7) ** 2 + (y / 0.58) ** 2 + (z / 0.72) ** 2)
    # Half-thickness 0.12 (about 5 voxels thick at 64^3): thick enough that after the blur the
    # bone still reaches its level (0.07 peaked at 0.71 < 0.85, and the bone spike sat
    # on the ridge of a 3-voxel shell, a case no slab sampling resolves).
    shell = (np.abs(r - 1.0) < 0.12) & (np.abs(z) < 0.55)
    spine = (x ** 2 + ((y + 0.42) / 1.3) ** 2 < 0.09 ** 2)
    v = np.where(shell | spine, L["bone"], v)
    v = ndimage.gaussian_filter(v, smooth, mode="nearest")
    if dtype in ("uint8", np.uint8):
        out = np.clip(np.rint(v * 255.0), 0, 255).astype(np.uint8)
    elif dtype in ("uint16", np.uint16):
        out = np.clip(np.rint(v * 4095.0), 0, 4095).astype(np.uint16)
    elif dtype in ("float32", np.float32):
        out = (v * 255.0).astype(np.float32)
    else:
        raise ValueError("dtype must be uint8, uint16 or float32")
    return _numpy_to_image(out, spacing, origin, extent_start)


def phantom_top(image):
    """The full-scale value of a phantom's type (255 or 4095)."""
    return 4095.0 if image.GetScalarType() == vtk.VTK_UNSIGNED_SHORT else 255.0


def rt_analytic_volume(n=64):
    """vtkRTAnalyticSource on the extent [-n/2, n/2 - 1]^3 (float scalars)."""
    src = vtk.vtkRTAnalyticSource()
    h = n // 2
    src.SetWholeExtent(-h, n - h - 1, -h, n - h - 1, -h, n - h - 1)
    src.Update()
    img = vtk.vtkImageData()
    img.DeepCopy(src.GetOutput())
    return img


def rt_analytic_uchar(n=64):
    """vtkRTAnalyticSource on [-n/2, n/2 - 1]^3 mapped into unsigned char as the C++
    tests' preint_test::Wavelet(VTK_UNSIGNED_CHAR): (v - 37) * 255/240, clamped.
    Returns the vtkImageShiftScale (not updated), for pipelines and copies alike."""
    src = vtk.vtkRTAnalyticSource()
    h = n // 2
    src.SetWholeExtent(-h, n - h - 1, -h, n - h - 1, -h, n - h - 1)
    ss = vtk.vtkImageShiftScale()
    ss.SetInputConnection(src.GetOutputPort())
    ss.SetShift(-37.0)
    ss.SetScale(255.0 / 240.0)
    ss.ClampOverflowOn()
    ss.SetOutputScalarTypeToUnsignedChar()
    return ss


def sharp_property(spikes, half_width=2.0, unit_distance=1.0, interpolation="linear"):
    """Narrow opacity spikes: spikes = [(centre, peak_opacity, (r, g, b)), ...].

    Each spike rises linearly from 0 at centre - half_width to its peak at the
    centre and falls back to 0 at centre + half_width (scalar units). The colour
    function has each spike's colour at its centre, linear in between.
    """
    otf = vtk.vtkPiecewiseFunction()
    ctf = vtk.vtkColorTransferFunction()
    for c, a, col in sorted(spikes):
        otf.AddPoint(c - half_width, 0.0)
        otf.AddPoint(c, a)
        otf.AddPoint(c + half_width, 0.0)
        ctf.AddRGBPoint(c, *col)
    return _property(otf, ctf, unit_distance, interpolation)


def smooth_property(lo, hi, peak=0.25, colors=((0.9, 0.5, 0.3), (1.0, 1.0, 0.9)),
                    unit_distance=1.0, interpolation="linear"):
    """A ramp: opacity 0 at ``lo`` rising linearly to ``peak`` at ``hi``."""
    otf = vtk.vtkPiecewiseFunction()
    otf.AddPoint(lo, 0.0)
    otf.AddPoint(hi, peak)
    ctf = vtk.vtkColorTransferFunction()
    ctf.AddRGBPoint(lo, *colors[0])
    ctf.AddRGBPoint(hi, *colors[1])
    return _property(otf, ctf, unit_distance, interpolation)


def refine_vtk_tables(prop, scalar_range, samples=8192):
    """Make VTK's GPU ray caster sample the property's functions ``samples`` times.

    vtkGPUVolumeRayCastMapper sizes its 1D textures by EstimateMinNumberOfSamples,
    i.e. by the closest pair of nodes. This adds to the opacity and colour functions
    one node that lies on the function's own linear segment (so the function is
    unchanged) (hi - lo)/samples after its first node, (lo, hi) = scalar_range the
    data's range, which raises VTK's table width to ``samples`` (and so
    shrinks its texel-centre stretch, see _vtk_texture_lookup). Used to validate the
    reference against VTK at VTK's best.
    """
    funcs = [prop.GetScalarOpacity(0)]
    funcs.append(prop.GetGrayTransferFunction(0) if prop.GetColorChannels(0) == 1
                 else prop.GetRGBTransferFunction(0))
    lo, hi = float(scalar_range[0]), float(scalar_range[1])
    for f in funcs:
        x = f.GetRange()[0] + (hi - lo) / samples
        if isinstance(f, vtk.vtkColorTransferFunction):
            f.AddRGBPoint(x, *f.GetColor(x))
        else:
            f.AddPoint(x, f.GetValue(x))
    return prop


def _property(otf, ctf, unit_distance, interpolation):
    prop = vtk.vtkVolumeProperty()
    prop.SetScalarOpacity(otf)
    prop.SetColor(ctf)
    prop.SetScalarOpacityUnitDistance(unit_distance)
    prop.ShadeOff()
    if interpolation == "linear":
        prop.SetInterpolationTypeToLinear()
    else:
        prop.SetInterpolationTypeToNearest()
    return prop


def phantom_sharp_property(image, half_width=None):
    """Spikes on the phantom's skin (air/tissue edge), organs and bone."""
    top = phantom_top(image)
    if half_width is None:
        half_width = 2.0 * top / 255.0
    L = PHANTOM_LEVELS
    return sharp_property([(0.2 * top, 0.25, (0.9, 0.55, 0.4)),
                           (L["organ"] * top, 0.4, (0.8, 0.25, 0.2)),
                           (0.7 * top, 0.8, (1.0, 1.0, 0.85))], half_width)


def phantom_smooth_property(image):
    top = phantom_top(image)
    return smooth_property(0.15 * top, 0.9 * top, peak=0.12)


# --------------------------------------------------------------------------
# Scenes and the harness
# --------------------------------------------------------------------------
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


def reference_for(scene, step=DEFAULT_STEP, **kw):
    """The reference image (float RGB) of a scene, cached in the scene per settings.

    Opaque actors in the scene's renderer are rendered by VTK alone first; their
    colour becomes the background and their depth ends the rays.
    """
    cache = scene.notes.setdefault("references", {})
    key = (step, tuple(sorted(kw.items())))
    if key not in cache:
        t = time.perf_counter()
        bg, zb = geometry_layer(scene)
        cache[key] = render_reference(scene.renderer, scene.volume, scene.image,
                                           size=scene.size, step=step, zbuffer=zb,
                                           background=bg, **kw)
        scene.notes["reference_s"] = time.perf_counter() - t
    return cache[key]


def quality_rows(scene, factories, reference=None, frames=1, save_dir=None):
    """Render the scene with each factory and compare with the reference.

    factories: list of (label, factory). Returns a list of dicts with keys
    label, psnr, ssim, ms, image. With save_dir, writes <scene>_<i>.png files.
    """
    ref = reference_for(scene) if reference is None else reference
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


# --------------------------------------------------------------------------
# The standard scenes of the quality tests and benchmarks
# --------------------------------------------------------------------------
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
