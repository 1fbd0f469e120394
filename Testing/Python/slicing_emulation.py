"""CPU emulation of view-aligned slicing, the algorithm of vtkPreIntegratedVolumeMapper.

Not a reference of the optical model (that is ``preintegration.reference``), but of what
a slicing renderer *can* give at a slice spacing d: along each pixel's ray the scalar is
sampled (trilinearly) only where the ray meets the slice planes -- planes perpendicular
to the view direction, d apart, the first half a slab behind the box's nearest corner
(README "The mapper") -- and at the ray's entry into and exit from the box. Each slab
between two such points is then classified

* ``pre-integrated``: exactly, for the scalar linear between its two samples (the
  premise of pre-integration), through the reference's finely sampled transfer
  functions (each slab cut into ``sub`` pieces integrated as the reference does);
* ``post-classification``: by the transfer function at its front sample, opacity
  1 - (1 - alpha_u(s))^(l/u) over its length l.

So the difference between the mapper and this emulation is the mapper's own error
(tables, texture precision, geometry), and the difference between this emulation and
the reference is the algorithm's (the scalar is not linear between slices). Slow
(a Python loop over rays): for small test images.
"""
import numpy as np
from scipy import ndimage

from preintegration import reference as R


def emulate(scene, sample_distance, mode="pre-integrated", sub=16, phase=0.5):
    """The (H, W, 3) float RGB image a slicing renderer should give for the scene.

    phase: the first plane lies phase * d behind the box's nearest corner (the
    mapper: 0.5).
    """
    if mode not in ("pre-integrated", "post-classification"):
        raise ValueError("mode must be 'pre-integrated' or 'post-classification'")
    ren, vol, image = scene.renderer, scene.volume, scene.image
    width, height = scene.size
    data, ext = R._image_scalars(image)
    tables = R.TransferTables(vol.GetProperty(), (data.min(), data.max()))
    origins, dirs, lengths, _ = R.camera_rays(ren, width, height)
    dop = np.array(ren.GetActiveCamera().GetDirectionOfProjection())
    w2i = np.linalg.inv(R.index_to_world_matrix(image, vol))
    o = origins.reshape(-1, 3)
    dw = dirs.reshape(-1, 3)
    o_idx = o @ w2i[:3, :3].T + w2i[:3, 3]
    d_idx = dw @ w2i[:3, :3].T
    bmin = np.array([ext[0], ext[2], ext[4]], float)
    bmax = np.array([ext[1], ext[3], ext[5]], float)
    t0 = np.zeros(len(o))
    t1 = lengths.reshape(-1).copy()
    with np.errstate(divide="ignore", invalid="ignore"):
        for a in range(3):
            ta = (bmin[a] - o_idx[:, a]) / d_idx[:, a]
            tb = (bmax[a] - o_idx[:, a]) / d_idx[:, a]
            t0 = np.maximum(t0, np.minimum(ta, tb))
            t1 = np.minimum(t1, np.maximum(ta, tb))
    _, corners = R._world_bounds(image, vol)
    z0 = float((corners @ dop).min()) + phase * sample_distance  # the first plane
    rgb = np.zeros((len(o), 3))
    depth = np.zeros(len(o))
    frac = np.arange(sub) / float(sub)
    for r in np.nonzero(t1 > t0)[0]:
        cos = float(dw[r] @ dop)
        zo = float(o[r] @ dop)
        za, zb = zo + t0[r] * cos, zo + t1[r] * cos
        k = np.arange(np.ceil((za - z0) / sample_distance),
                      np.floor((zb - z0) / sample_distance) + 1)
        tp = (z0 + k * sample_distance - zo) / cos
        tp = tp[(tp > t0[r]) & (tp < t1[r])]
        t = np.concatenate([[t0[r]], tp, [t1[r]]])
        p = o_idx[r] + t[:, None] * d_idx[r] - bmin
        s = ndimage.map_coordinates(data, [p[:, 2], p[:, 1], p[:, 0]], order=1,
                                    mode="nearest", prefilter=False)
        h = np.diff(t)
        if mode == "pre-integrated":
            # Each slab in `sub` pieces, the scalar linear from its front to its back.
            sf = np.append((s[:-1, None] + frac * np.diff(s)[:, None]).ravel(), s[-1])
            hf = np.repeat(h / sub, sub)
            tau, active, ctau = tables.slab_means_along(sf)
            colour = np.zeros((len(hf), 3))
            colour[active] = ctau / tau[active, None]
        else:
            v = tables.values(s[:-1])  # tau, c*tau at the front samples
            tau, hf = v[:, 0], h
            colour = np.zeros((len(hf), 3))
            active = np.nonzero(tau > 0)[0]
            colour[active] = v[active, 1:] / tau[active, None]
        od = tau * hf
        before = np.concatenate([[0.0], np.cumsum(od)[:-1]])
        rgb[r] = ((-np.expm1(-od) * np.exp(-before))[:, None] * colour).sum(axis=0)
        depth[r] = od.sum()
    alpha = -np.expm1(-depth)
    bg = np.array(ren.GetBackground())
    return np.clip(rgb + (1.0 - alpha)[:, None] * bg, 0.0, 1.0).reshape(height, width, 3)
