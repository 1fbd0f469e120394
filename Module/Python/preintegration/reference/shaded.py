"""The shaded integrator: sub-slab integration with lighting and gradient opacity.

Owns the ray loop's body when the property shades (ShadeOn) or has an effective
gradient opacity: the same samples and sub-slab means as integrate.py's unshaded path
(which stays unchanged), plus, at both ends of every non-transparent sub-slab, VTK
9.1's gradient (gradients.py), the gradient-opacity factor G and the lighting terms
(shading.py). Continuum limit of VTK's per-sample model:

* extinction tau(s) G(|grad|): G multiplies the opacity after the opacity correction
  in VTK, i.e. the extinction as the sample distance shrinks; a sub-slab's optical
  depth is its exact tau mean times the mean of G at its two ends;
* emission: the sub-slab's tau-weighted mean colour c, lit and clamped to [0, 1] at
  each end (clamp(A c + S, 0, 1), VTK's per-sample clamp before premultiplication),
  the two ends averaged.

Knows the integrator's arrays, gradients.py and shading.py; knows nothing of cameras'
set-up, windows or the mapper.
"""
import numpy as np
from scipy import ndimage

from .gradients import GradientOpacityTable, gradient_magnitude, gradient_offsets, vtk_gradient


class ShadingContext:
    """What the shaded integrator needs besides the unshaded one's arrays.

    lighting : a shading.Lighting, or None (ShadeOff: colours are not lit).
    go_func  : the effective gradient-opacity vtkPiecewiseFunction, or None.
    ray_l    : (rays, 3) headlight vectors per ray (complexity 1), or None.
    offset   : the gradients' fetch offset in voxels (diagnostics); None: n/(n-1).
    """

    def __init__(self, data, image, lighting, go_func, scalar_range, ray_l=None, offset=None):
        nz, ny, nx = data.shape
        self.offsets = gradient_offsets((nx, ny, nz))
        if offset is not None:
            self.offsets = np.full(3, float(offset))
        self.spacing = np.array(image.GetSpacing(), dtype=float)
        self.lighting = lighting
        self.go = None if go_func is None else GradientOpacityTable(go_func, scalar_range)
        self.ray_l = ray_l


def integrate_rays_shaded(data, tables, ctx, o_idx, d_idx, bmin, t0, t1, rays, n, rgb, depth):
    """Shaded counterpart of integrate._integrate_rays (same arguments, plus ctx)."""
    npts = n + 1
    m = int(npts.sum())
    first = np.zeros(len(rays), dtype=np.int64)
    np.cumsum(npts[:-1], out=first[1:])
    h = (t1[rays] - t0[rays]) / n
    k = np.arange(m, dtype=np.float64) - np.repeat(first, npts)
    t = np.repeat(t0[rays], npts) + k * np.repeat(h, npts)
    coords = np.stack([np.repeat(o_idx[rays, a] - bmin[a], npts) + t * np.repeat(d_idx[rays, a], npts)
                       for a in (2, 1, 0)])
    s = ndimage.map_coordinates(data, coords, order=1, mode="nearest", prefilter=False)
    del t, k
    tau, active, ctau = tables.slab_means_along(s, exclude=(first + n)[:-1])
    cbar = ctau / tau[active, None]  # tau-weighted mean colour of each sub-slab
    # Samples at either end of a non-transparent sub-slab: their gradients.
    need = np.unique(np.concatenate([active, active + 1]))
    ia = np.searchsorted(need, active)
    ib = np.searchsorted(need, active + 1)
    grad = vtk_gradient(data, coords[:, need], ctx.spacing, ctx.offsets)
    if ctx.go is not None:
        g = ctx.go(gradient_magnitude(grad, ctx.spacing))
        tau[active] *= 0.5 * (g[ia] + g[ib])
    if ctx.lighting is not None:
        index = coords[::-1, need].T + bmin[None, :]
        ray_of = np.searchsorted(first, need, side="right") - 1
        ray_l = None if ctx.ray_l is None else ctx.ray_l[rays[ray_of]]
        a_t, s_t = ctx.lighting.terms(grad, index, ray_l)
        lit = np.clip(a_t[ia] * cbar + s_t[ia], 0.0, 1.0)
        lit += np.clip(a_t[ib] * cbar + s_t[ib], 0.0, 1.0)
        lit *= 0.5
    else:
        lit = cbar
    del coords
    od = tau * np.repeat(h, npts)[:-1]
    cod = np.cumsum(od)
    base = np.concatenate([[0.0], cod])[first]
    before = (cod - od)[active] - np.repeat(base, n + 1)[active]
    alpha = -np.expm1(-od[active])
    colour = lit * (alpha * np.exp(-before))[:, None]
    ray_idx = np.searchsorted(first, active, side="right") - 1
    for c in range(3):
        rgb[rays, c] = np.bincount(ray_idx, colour[:, c], minlength=len(rays))
    depth[rays] = np.add.reduceat(od, first)
    return m
