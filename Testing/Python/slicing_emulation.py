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
the reference is the algorithm's (the scalar is not linear between slices).
"""
import numpy as np
from scipy import ndimage

from preintegration import reference as R

MODES = ("pre-integrated", "post-classification")


class Slicing:
    """The planes of a slicing renderer at spacing d and the rays that meet the box.

    Attributes used by the emulations: renderer, image, data (z, y, x), tables, o and
    dw (world ray origins and directions, one per pixel), o_idx / d_idx (the same in
    index units), bmin, t0 / t1 (box entry / exit per pixel ray), hit (the pixels whose
    ray meets the box), size (width, height).
    """

    def __init__(self, scene, sample_distance, phase=0.5):
        d = float(sample_distance)
        if not d > 0:
            raise ValueError("sample_distance must be > 0")
        self.d = d
        ren, vol, image = scene.renderer, scene.volume, scene.image
        self.renderer, self.volume, self.image = ren, vol, image
        self.size = scene.size
        width, height = scene.size
        data, ext = R._image_scalars(image)
        self.data = data
        self.tables = R.TransferTables(vol.GetProperty(), (data.min(), data.max()))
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
        self.z0 = float((corners @ dop).min()) + phase * d  # the first plane
        self.hit = np.nonzero(t1 > t0)[0]
        self.cos = dw[self.hit] @ dop
        self.zo = o[self.hit] @ dop
        self.k_first = np.ceil((self.zo + t0[self.hit] * self.cos - self.z0) / d)
        k_last = np.floor((self.zo + t1[self.hit] * self.cos - self.z0) / d)
        self.planes = np.maximum(0, k_last - self.k_first + 1).astype(np.int64)
        self.o, self.dw, self.o_idx, self.d_idx = o, dw, o_idx, d_idx
        self.bmin, self.t0, self.t1 = bmin, t0, t1

    def chunks(self, chunk_rays=2000):
        """Per chunk of rays: (rays, p, s, t, keep, first, npts).

        rays: the pixels; p: (m, 3) the points (entry, the planes, exit) in index units
        relative to bmin (x, y, z); s: their trilinear scalars; t: their ray parameters;
        keep: the segments [j, j + 1] between consecutive points of one ray; first,
        npts: each ray's first point and count.
        """
        d, hit, t0, t1 = self.d, self.hit, self.t0, self.t1
        for c0 in range(0, len(hit), chunk_rays):
            sl = slice(c0, c0 + chunk_rays)
            rays = hit[sl]
            npts = self.planes[sl] + 2  # entry, the planes, exit
            first = np.concatenate([[0], np.cumsum(npts)[:-1]])
            j = np.arange(int(npts.sum())) - np.repeat(first, npts)
            ta, tb = np.repeat(t0[rays], npts), np.repeat(t1[rays], npts)
            tp = (self.z0 + (np.repeat(self.k_first[sl], npts) + j - 1) * d
                  - np.repeat(self.zo[sl], npts)) / np.repeat(self.cos[sl], npts)
            t = np.clip(np.where(j == 0, ta, np.where(j == np.repeat(npts, npts) - 1, tb, tp)),
                        ta, tb)
            p = np.repeat(self.o_idx[rays], npts, axis=0) \
                + t[:, None] * np.repeat(self.d_idx[rays], npts, axis=0)
            p -= self.bmin
            s = ndimage.map_coordinates(self.data, [p[:, 2], p[:, 1], p[:, 0]], order=1,
                                        mode="nearest", prefilter=False)
            # Segments between consecutive points of a ray (the pair across two rays dropped).
            keep = np.ones(len(s) - 1, dtype=bool)
            keep[(first + npts - 1)[:-1]] = False
            yield rays, p, s, t, keep, first, npts

    def finish(self, rgb, depth):
        """The (H, W, 3) image over the renderer's background."""
        width, height = self.size
        alpha = -np.expm1(-depth)
        bg = np.array(self.renderer.GetBackground())
        return np.clip(rgb + (1.0 - alpha)[:, None] * bg, 0.0, 1.0).reshape(height, width, 3)


def emulate(scene, sample_distance, mode="pre-integrated", sub=16, phase=0.5,
            chunk_rays=2000):
    """The (H, W, 3) float RGB image a slicing renderer should give for the scene.

    phase: the first plane lies phase * d behind the box's nearest corner (the
    mapper: 0.5). No opaque geometry (the scene's actors are ignored).
    """
    if mode not in MODES:
        raise ValueError("mode must be one of %s" % (MODES,))
    sg = Slicing(scene, sample_distance, phase)
    tables = sg.tables
    rgb = np.zeros((len(sg.o), 3))
    depth = np.zeros(len(sg.o))
    for rays, p, s, t, keep, first, npts in sg.chunks(chunk_rays):
        seg_f, seg_b, seg_h = s[:-1][keep], s[1:][keep], np.diff(t)[keep]
        seg_ray = np.repeat(np.arange(len(rays)), npts - 1)
        if mode == "pre-integrated":
            # sub pieces per visible segment, the scalar linear from its front to its
            # back (a segment whose mean extinction is 0 is one empty piece).
            cnt = np.where(tables.slab_means(seg_f, seg_b)[:, 0] > 0, sub, 1)
            seg_start = np.concatenate([[0], np.cumsum(cnt)[:-1]])
            q = np.arange(int(cnt.sum())) - np.repeat(seg_start, cnt)
            f, b, n = np.repeat(seg_f, cnt), np.repeat(seg_b, cnt), np.repeat(cnt, cnt)
            tau = np.zeros(len(q))
            ctau = np.zeros((len(q), 3))
            vis = np.nonzero(n > 1)[0]
            means = tables.slab_means(f[vis] + (b[vis] - f[vis]) * q[vis] / sub,
                                      f[vis] + (b[vis] - f[vis]) * (q[vis] + 1) / sub)
            tau[vis], ctau[vis] = means[:, 0], means[:, 1:]
            h = np.repeat(seg_h / cnt, cnt)
            piece_ray = np.repeat(seg_ray, cnt)
        else:
            v = tables.values(seg_f)
            tau, ctau, h, piece_ray = v[:, 0], v[:, 1:], seg_h, seg_ray
        od = tau * h
        cod = np.cumsum(od)
        n_pieces = np.bincount(piece_ray, minlength=len(rays))
        start = np.concatenate([[0], np.cumsum(n_pieces)[:-1]])
        base = np.concatenate([[0.0], cod])[start]
        before = cod - od - np.repeat(base, n_pieces)
        with np.errstate(divide="ignore", invalid="ignore"):
            colour = np.where(tau[:, None] > 0, ctau / tau[:, None], 0.0)
        w = -np.expm1(-od) * np.exp(-before)
        for c in range(3):
            rgb[rays, c] = np.bincount(piece_ray, w * colour[:, c], minlength=len(rays))
        depth[rays] = np.bincount(piece_ray, od, minlength=len(rays))
    return sg.finish(rgb, depth)
