"""CPU emulation of shaded view-aligned slicing with interpolated pre-integrated lighting.

The shaded counterpart of ``slicing_emulation.emulate`` (same planes, same points): what
a slicing renderer that lights each slab from its two ends *can* give, so that the
mapper's shaded error splits into the method's (this emulation against the float64
reference) and its own (the mapper against this emulation). Per slab between two
consecutive points of a ray (front f, back b):

* the scalar is linear from f to b and the slab is cut into ``sub`` pieces, each
  classified exactly through the reference's transfer-function tables, its optical
  depth times the mean of the gradient-opacity factor G at the slab's two ends (the
  mapper's rule);
* the lighting terms (A, S) of the reference's model (VTK 9.1's headlight, or the
  corrected Blinn-Phong) are evaluated at the two ends from VTK 9.1's gradient there and
  taken along the slab as

  - ``"linear"``: linear from the front to the back, which is what the front-weighted
    table (Lum, Wilson & Ma 2004) integrates exactly;
  - ``"half"``: the mean of the two ends, constant along the slab (front and back
    weighted 1/2 each, the mapper without the front-weighted table);

* the lit premultiplied colour of the slab is clamped to [0, its opacity] (the mapper's
  clamp; the reference clamps every fine sample to [0, 1] instead: ``clamp="sample"``
  does that on the pieces, to measure what the clamp's place costs).

Knows the reference's tables, gradients and lighting; knows nothing of the mapper.
"""
import numpy as np

from preintegration import reference as R
from preintegration.reference.gradients import (GradientOpacityTable, effective_gradient_opacity,
                                                gradient_magnitude, gradient_offsets,
                                                vtk_gradient)
from preintegration.reference.shading import Lighting

from slicing_emulation import Slicing

WEIGHTS = ("linear", "half")
CLAMPS = ("slab", "sample")


def emulate_shaded(scene, sample_distance, weights="linear", clamp="slab", sub=16, phase=0.5,
                   lighting="corrected", chunk_rays=1000):
    """The (H, W, 3) float RGB image of shaded slicing at spacing sample_distance."""
    if weights not in WEIGHTS:
        raise ValueError("weights must be one of %s" % (WEIGHTS,))
    if clamp not in CLAMPS:
        raise ValueError("clamp must be one of %s" % (CLAMPS,))
    sg = Slicing(scene, sample_distance, phase)
    prop = scene.volume.GetProperty()
    image = sg.image
    nz, ny, nx = sg.data.shape
    offsets = gradient_offsets((nx, ny, nz))
    spacing = np.array(image.GetSpacing(), dtype=float)
    go_func = effective_gradient_opacity(prop)
    go = None if go_func is None else GradientOpacityTable(go_func, (sg.data.min(),
                                                                     sg.data.max()))
    light = Lighting(sg.renderer, sg.volume, image, prop, lighting) if prop.GetShade(0) else None
    ray_l = None
    if light is not None and light.complexity == 1:
        t_in = np.where(sg.t1 > sg.t0, sg.t0, 0.0)
        ray_l = light.headlight_vectors(sg.o + t_in[:, None] * sg.dw)
    rgb = np.zeros((len(sg.o), 3))
    depth = np.zeros(len(sg.o))
    for rays, p, s, t, keep, first, npts in sg.chunks(chunk_rays):
        grad = vtk_gradient(sg.data, [p[:, 2], p[:, 1], p[:, 0]], spacing, offsets)
        g = np.ones(len(p)) if go is None else go(gradient_magnitude(grad, spacing))
        point_ray = np.repeat(np.arange(len(rays)), npts)
        if light is not None:
            a_t, s_t = light.terms(grad, p + sg.bmin,
                                   None if ray_l is None else ray_l[rays[point_ray]])
        else:
            a_t, s_t = np.ones((len(p), 3)), np.zeros((len(p), 3))
        front = np.nonzero(keep)[0]
        _composite_slabs(sg.tables, s, t, front, point_ray[front], len(rays), a_t, s_t, g,
                         weights, clamp, sub, rgb, depth, rays)
    return sg.finish(rgb, depth)


def _composite_slabs(tables, s, t, front, seg_ray, nrays, a_t, s_t, g, weights, clamp, sub,
                     rgb, depth, rays):
    """Lit slabs (front point index, front + 1 the back) composited along their rays."""
    back = front + 1
    seg_f, seg_b, seg_h = s[front], s[back], t[back] - t[front]
    cnt = np.where(tables.slab_means(seg_f, seg_b)[:, 0] > 0, sub, 1)
    seg_start = np.concatenate([[0], np.cumsum(cnt)[:-1]])
    piece_seg = np.repeat(np.arange(len(front)), cnt)
    q = np.arange(int(cnt.sum())) - seg_start[piece_seg]
    f, b, n = seg_f[piece_seg], seg_b[piece_seg], cnt[piece_seg]
    means = tables.slab_means(f + (b - f) * q / n, f + (b - f) * (q + 1) / n)
    tau = means[:, 0] * (0.5 * (g[front] + g[back]))[piece_seg]
    with np.errstate(divide="ignore", invalid="ignore"):
        colour = np.where(means[:, :1] > 0, means[:, 1:] / means[:, :1], 0.0)
    # The lighting at the piece's centre (linear) or the ends' mean (half).
    w = ((q + 0.5) / n if weights == "linear" else np.full(len(q), 0.5))[:, None]
    fa, fs = a_t[front][piece_seg], s_t[front][piece_seg]
    ba, bs = a_t[back][piece_seg], s_t[back][piece_seg]
    lit = ((1.0 - w) * fa + w * ba) * colour + (1.0 - w) * fs + w * bs
    if clamp == "sample":
        lit = np.clip(lit, 0.0, 1.0)
    od = tau * (seg_h / cnt)[piece_seg]
    # Within each slab: the pieces front to back.
    cod = np.cumsum(od)
    base = np.concatenate([[0.0], cod])[seg_start]
    before = cod - od - base[piece_seg]
    wp = -np.expm1(-od) * np.exp(-before)
    k = np.stack([np.bincount(piece_seg, wp * lit[:, c], minlength=len(front))
                  for c in range(3)], axis=1)
    slab_od = np.bincount(piece_seg, od, minlength=len(front))
    slab_alpha = -np.expm1(-slab_od)
    k = np.clip(k, 0.0, slab_alpha[:, None])
    # Along each ray: the slabs front to back.
    scod = np.cumsum(slab_od)
    n_slabs = np.bincount(seg_ray, minlength=nrays)
    start = np.concatenate([[0], np.cumsum(n_slabs)[:-1]])
    sbase = np.concatenate([[0.0], scod])[start]
    sbefore = scod - slab_od - sbase[seg_ray]
    ws = np.exp(-sbefore)
    for c in range(3):
        rgb[rays, c] = np.bincount(seg_ray, ws * k[:, c], minlength=nrays)
    depth[rays] = np.bincount(seg_ray, slab_od, minlength=nrays)


def method_limits(scene, sample_distance, ref=None, **kw):
    """PSNR (8-bit) against the reference of each emulation variant: {name: (dB, image)}."""
    if ref is None:
        ref = R.reference_for(scene)
    out = {}
    for weights, clamp in (("linear", "slab"), ("half", "slab"), ("linear", "sample")):
        img = R.to_uint8(emulate_shaded(scene, sample_distance, weights, clamp, **kw))
        out["%s-%s" % (weights, clamp)] = (R.psnr(img, ref), img)
    return out
