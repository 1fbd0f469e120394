#!/usr/bin/env python3
"""How pre-integrated slabs of coexisting media combine: the error of the rules (issue 18).

A float64 study, no rendering. Two media share a slab of length L (voxels; each
medium's ScalarOpacityUnitDistance one voxel), each with its own transfer functions and
a scalar linear along the slab (front sf_i, back sb_i). The exact slab is the mixed
medium: extinction kappa = kappa_0 + kappa_1, emission kappa_0 c_0 + kappa_1 c_1,
integrated in NF = 1024 sub-steps (exact exponentials) per slab; the rays' exact
integral in steps of 1/64 voxel (4 times finer moves the ray PSNRs by < 0.1 dB).
Each medium's own pre-integrated slab (C_i, alpha_i) is that integral with the medium
alone (what its table holds). The rules compared, at the same slab length:

  ours        alpha = 1 - prod(1 - alpha_i) (exact);
              C = alpha sum_i (C_i / alpha_i) D_i / sum_i D_i,  D_i = -ln(1 - alpha_i)
  pre-over    the pre-integrated slabs composited in port order: C_0 + (1 - alpha_0) C_1
  vtk         VTK 9.1's vtkMultiVolume rule: one sample per medium at the slab's end,
              alpha_i = 1 - (1 - alpha_u,i(s))^(L/u), colour c_i alpha_i, in port order

Per slab: the largest colour error (premultiplied, any channel) and opacity error over
random slabs (sf uniform over the range, sb - sf = gradient x L, gradient normal with
sd 8 scalar units per voxel), with the bound proved in docs/mapper.md
("Intersecting volumes"). Per ray: 64-voxel rays through two smooth random scalar
fields, the scalar linear between the slab ends (pre-integration's own model), each rule
composited front to back over black against the exact mixed integral of the same
scalars: PSNR (8-bit peak) over the rays and the largest error in 8-bit levels.

  /usr/bin/python3 Testing/Benchmarks/multivolume_slab_error.py [--slabs 4000] [--rays 1500]

It exits 1 if a slab of `ours` exceeds the bound or its opacity is not exact (ctest
MultiVolumeSlabBound runs it with --rays 0: the slabs only).
"""
import argparse
import sys

import numpy as np
import vtk

EPS = 1e-7
NF = 1024


def _hot():
    c = vtk.vtkColorTransferFunction()
    for s, rgb in ((0, (0, 0, 0)), (90, (0.8, 0.1, 0.0)), (170, (1.0, 0.7, 0.0)),
                   (255, (1.0, 1.0, 0.9))):
        c.AddRGBPoint(s, *rgb)
    return c


def transfer_functions():
    """name -> (opacity function, colour function): CT-like and PET-like, sharp and smooth."""
    tfs = {}
    o = vtk.vtkPiecewiseFunction()  # the project's phantom spikes (skin, organ, bone)
    c = vtk.vtkColorTransferFunction()
    for centre, a, rgb in ((51.0, 0.25, (0.9, 0.55, 0.4)), (140.25, 0.4, (0.8, 0.25, 0.2)),
                           (178.5, 0.8, (1.0, 1.0, 0.85))):
        o.AddPoint(centre - 2, 0.0)
        o.AddPoint(centre, a)
        o.AddPoint(centre + 2, 0.0)
        c.AddRGBPoint(centre, *rgb)
    tfs["CT sharp"] = (o, c)
    o = vtk.vtkPiecewiseFunction()
    o.AddPoint(38, 0.0)
    o.AddPoint(230, 0.12)
    c = vtk.vtkColorTransferFunction()
    c.AddRGBPoint(38, 0.9, 0.5, 0.3)
    c.AddRGBPoint(230, 1.0, 1.0, 0.9)
    tfs["CT smooth"] = (o, c)
    o = vtk.vtkPiecewiseFunction()  # PET: a hot colour map, opacity rising with uptake
    o.AddPoint(20, 0.0)
    o.AddPoint(255, 0.3)
    tfs["PET smooth"] = (o, _hot())
    o = vtk.vtkPiecewiseFunction()  # PET thresholded: a step at the lesion's level
    o.AddPoint(150, 0.0)
    o.AddPoint(156, 0.6)
    o.AddPoint(255, 0.6)
    tfs["PET sharp"] = (o, _hot())
    return tfs


class TF:
    """A transfer function pair as float64 tables over 0..255 (65537 samples)."""

    def __init__(self, otf, ctf, n=65537):
        self.s = np.linspace(0.0, 255.0, n)
        a = np.zeros(n)
        otf.GetTable(0.0, 255.0, n, a)
        rgb = np.zeros(3 * n)
        ctf.GetTable(0.0, 255.0, n, rgb)
        self.alpha = np.clip(a, 0, 1)
        self.rgb = np.clip(rgb.reshape(n, 3), 0, 1)
        self.kappa = -np.log1p(-np.minimum(self.alpha, 1 - EPS))  # u = 1 voxel

    def at(self, s):
        s = np.clip(s, 0.0, 255.0)
        k = np.interp(s, self.s, self.kappa)
        c = np.stack([np.interp(s, self.s, self.rgb[:, j]) for j in range(3)], axis=-1)
        a = np.interp(s, self.s, self.alpha)
        return k, c, a


def exact_slab(media, L, nf=NF):
    """Mixed-medium slab: media = [(TF, sf, sb)] with sf, sb (N,) arrays -> (C (N,3), alpha)."""
    w = (np.arange(nf) + 0.5) / nf
    K = 0.0
    E = 0.0
    for tf, sf, sb in media:
        k, c, _ = tf.at(sf[:, None] + w[None, :] * (sb - sf)[:, None])
        K = K + k
        E = E + k[..., None] * c
    dt = L / nf
    od = K * dt
    a = -np.expm1(-od)
    with np.errstate(invalid="ignore", divide="ignore"):
        col = np.where(K[..., None] > 0, E / K[..., None], 0.0)
    before = np.exp(-(np.cumsum(od, axis=1) - od))
    C = np.sum((before * a)[..., None] * col, axis=1)
    return C, -np.expm1(-od.sum(axis=1))


def combine_ours(slabs):
    """The lead's rule: exact alpha; colours weighted by each medium's optical depth."""
    alpha = 1.0 - np.prod([1.0 - a for _, a in slabs], axis=0)
    D = [-np.log1p(-np.minimum(a, 1 - 1e-12)) for _, a in slabs]
    Dsum = np.sum(D, axis=0)
    num = 0.0
    for (C, a), d in zip(slabs, D):
        with np.errstate(invalid="ignore", divide="ignore"):
            num = num + np.where(a[:, None] > 0, C / a[:, None], 0.0) * d[:, None]
    with np.errstate(invalid="ignore", divide="ignore"):
        C = np.where(Dsum[:, None] > 0, alpha[:, None] * num / Dsum[:, None], 0.0)
    return C, alpha


def combine_over(slabs):
    C, alpha = np.zeros_like(slabs[0][0]), np.zeros_like(slabs[0][1])
    for Ci, ai in slabs:
        C = C + (1 - alpha)[:, None] * Ci
        alpha = alpha + (1 - alpha) * ai
    return C, alpha


def vtk_sample(media, L):
    """VTK 9.1's per-sample port-order rule, one sample per medium at the slab's end."""
    C, alpha = np.zeros((len(media[0][2]), 3)), np.zeros(len(media[0][2]))
    for tf, _, sb in media:
        _, c, au = tf.at(sb)
        ai = 1 - (1 - np.minimum(au, 1 - EPS)) ** L
        C = C + (1 - alpha)[:, None] * c * ai[:, None]
        alpha = alpha + (1 - alpha) * ai
    return C, alpha


def bound(alpha):
    """The proved bound on the colour error of `ours` (any channel) at slab opacity alpha."""
    D = -np.log1p(-np.minimum(alpha, 1 - 1e-12))
    with np.errstate(invalid="ignore", divide="ignore"):
        a = np.where(D > 1e-9, D / np.expm1(D), 1.0)
        b = a * np.exp(D)
        return np.where(D > 1e-9, alpha * (b - 1) * (1 - a) / D, 0.0)


RULES = ("ours", "pre-over", "vtk")


def rule_slabs(media, L):
    slabs = [exact_slab([m], L) for m in media]
    return {"ours": combine_ours(slabs), "pre-over": combine_over(slabs),
            "vtk": vtk_sample(media, L)}


def slab_study(tfs, L, n, rng):
    media = []
    for tf in tfs:
        sf = rng.uniform(0, 255, n)
        sb = np.clip(sf + rng.normal(0, 8.0, n) * L, 0, 255)
        media.append((tf, sf, sb))
    Ce, ae = exact_slab(media, L)
    row = {"bound": float(bound(ae).max()), "alpha": float(ae.max())}
    for name, (C, a) in rule_slabs(media, L).items():
        row[name + " C"] = float(np.abs(C - Ce).max())
        row[name + " a"] = float(np.abs(a - ae).max())
    over = np.abs(rule_slabs(media, L)["ours"][0] - Ce).max(axis=1) - bound(ae)
    row["within"] = bool(over.max() <= 1e-9)
    return row


def _field(rng, n, length):
    x = np.linspace(0.0, length, n)
    v = np.zeros(n)
    for _ in range(4):
        v += rng.uniform(20, 60) * np.sin(2 * np.pi * x / rng.uniform(6, 40) + rng.uniform(0, 6.3))
    return np.clip(128 + v, 0, 255)


def ray_study(tfs, L, nrays, rng, length=64.0):
    nslab = int(round(length / L))
    ends = np.arange(nslab + 1) * L
    fields = [np.stack([np.interp(ends, np.linspace(0, length, 257), _field(rng, 257, length))
                        for _ in range(nrays)]) for _ in tfs]
    sub = max(8, int(NF * L / 16))  # sub-steps per slab of the exact integral: 1/64 voxel or finer
    out = {r: [np.zeros((nrays, 3)), np.ones(nrays)] for r in RULES + ("exact",)}
    for j in range(nslab):
        media = [(tf, f[:, j], f[:, j + 1]) for tf, f in zip(tfs, fields)]
        per = rule_slabs(media, L)
        per["exact"] = exact_slab(media, L, nf=sub)
        for r, (C, a) in per.items():
            acc = out[r]
            acc[0] += acc[1][:, None] * C
            acc[1] *= 1 - a
    ref = out["exact"][0]
    row = {}
    for r in RULES:
        err = 255.0 * np.abs(out[r][0] - ref)
        mse = np.mean(err ** 2)
        row[r + " psnr"] = float("inf") if mse == 0 else 10 * np.log10(255.0 ** 2 / mse)
        row[r + " max"] = float(err.max())
    return row


PAIRS = (("CT sharp", "PET smooth"), ("CT smooth", "PET smooth"), ("CT sharp", "PET sharp"))
LENGTHS = (0.25, 0.5, 1.0, 2.0, 4.0)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--slabs", type=int, default=4000)
    ap.add_argument("--rays", type=int, default=1500)
    ap.add_argument("--seed", type=int, default=18)
    args = ap.parse_args(argv)
    rng = np.random.default_rng(args.seed)
    tfs = {k: TF(*v) for k, v in transfer_functions().items()}
    print("| media | L (voxels) | max alpha | ours: max colour error | bound | pre-over "
          "| vtk (colour / alpha) | ray PSNR ours / pre-over / vtk (dB) | ray max error, levels |")
    print("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
    ok = True
    for pair in PAIRS:
        for L in LENGTHS:
            s = slab_study([tfs[p] for p in pair], L, args.slabs, rng)
            r = (ray_study([tfs[p] for p in pair], L, args.rays, rng) if args.rays else
                 {k + " " + m: float("nan") for k in RULES for m in ("psnr", "max")})
            ok &= s["within"] and s["ours a"] < 1e-12
            print("| %s + %s | %g | %.3f | %.2e | %.2e | %.2e | %.2e / %.2e | %.1f / %.1f / %.1f "
                  "| %.2f / %.2f / %.2f |" % (
                      pair[0], pair[1], L, s["alpha"], s["ours C"], s["bound"], s["pre-over C"],
                      s["vtk C"], s["vtk a"], r["ours psnr"], r["pre-over psnr"], r["vtk psnr"],
                      r["ours max"], r["pre-over max"], r["vtk max"]))
            sys.stdout.flush()
    if not ok:
        sys.exit("FAILED: a slab of `ours` beyond the bound, or its opacity not exact")


if __name__ == "__main__":
    main()
