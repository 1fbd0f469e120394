"""The multi-volume float64 reference (multivolume_reference.py) against closed forms.

usage: TestMultiVolumeReference.py CASE [--size N] [--save]

CASE:
  single   one volume through the multi-volume reference equals the single-volume
           reference (preint_reference.render_reference) on a posed perspective and a
           parallel scene: max difference <= 1e-12.
  shaded   one shaded volume with a gradient opacity (the headlight; a light kit) through
           the multi-volume reference equals the single-volume shaded reference: max
           difference <= 1e-9 (the same rule, shaded.py's, per port).
  slabs    two homogeneous boxes, one rotated by its vtkVolume matrix, one with an image
           direction matrix and a non-zero extent start, overlapping partially, seen by a
           perspective and an orthographic camera: against the closed form (per ray, the
           pieces where 0, 1 or 2 media are present, each piece exact): max error
           <= 1e-8 (homogeneous media make every sub-slab exact: only rounding remains).
  split    a volume cut into two ports (halves sharing a plane of points) equals the
           whole volume on one port (>= 60 dB), and the port order does not matter.
  step     the reference at 1/16 voxel (default) against 1/64 on a two-volume scene with
           a sharp transfer function: >= 60 dB (it has converged).
  vtk      VTK's own vtkGPUVolumeRayCastMapper with the same vtkMultiVolume scene at
           sample distance 0.05, no jitter (two volumes of different grids, matrices and
           transfer functions; one of cell data), perspective and parallel, VTK's 1D
           tables refined (refine_vtk_tables): >= 48 dB (measured 49.4-53.7 at 80 x 80; its
           residue is the sharp spikes' sampling noise at d = 0.05, 59 dB at d = 0.025 on a 128 x 128 view of a similar scene).
"""
import argparse
import os
import sys

import numpy as np
import vtk

import multivolume_reference as MR
import multivolume_testing as T
import preint_reference as R


def _save(args, name, *imgs):
    if args.save:
        out = os.environ.get("PREINTEGRATION_TEMP_DIR", ".")
        os.makedirs(out, exist_ok=True)
        for i, img in enumerate(imgs):
            R.save_png(img, os.path.join(out, "MultiVolumeReference_%s_%d.png" % (name, i)))


def case_single(args):
    fails = []
    for name in ("rotated", "parallel"):
        scene = R.standard_scene(name, "sharp", size=(args.size, args.size), scalar_type="float32")
        a = R.reference_for(scene)
        b = MR.render_multivolume_reference(scene.renderer, [(scene.image, scene.volume)],
                                            size=scene.size)
        d = float(np.abs(a - b).max())
        print("%s: max |multi - single| = %.3g (image max %.3f)" % (name, d, a.max()))
        if not a.max() > 0.1:
            fails.append("%s: empty scene" % name)
        if not d <= 1e-12:
            fails.append("%s: differs by %.3g" % (name, d))
    return fails


def case_shaded(args):
    fails = []
    for name in ("gradient", "lightkit"):
        scene = R.shaded_scene(name, "sharp", size=(args.size, args.size), scalar_type="float32")
        if name == "lightkit":
            scene.property.SetGradientOpacity(R.phantom_gradient_opacity(scene.image))
        a = R.reference_for(scene)
        b = MR.render_multivolume_reference(scene.renderer, [(scene.image, scene.volume)],
                                            size=scene.size)
        plain = vtk.vtkVolumeProperty()
        plain.DeepCopy(scene.property)
        plain.ShadeOff()
        plain.DisableGradientOpacityOn()
        c = MR.render_multivolume_reference(scene.renderer,
                                            [(scene.image, scene.volume, plain)], size=scene.size)
        d = float(np.abs(a - b).max())
        print("%s: max |multi - single| = %.3g (image max %.3f; unlit, without gradient "
              "opacity %.2f dB from it)" % (name, d, a.max(), R.psnr(b, c)))
        if not a.max() > 0.1 or not R.psnr(b, c) < 35.0:
            fails.append("%s: empty scene, or shading changes nothing" % name)
        if not d <= 1e-9:
            fails.append("%s: differs by %.3g" % (name, d))
    return fails


def _constant_prop(alpha, rgb, unit):
    otf = vtk.vtkPiecewiseFunction()
    otf.AddPoint(0.0, 0.0)
    otf.AddPoint(100.0, alpha)
    ctf = vtk.vtkColorTransferFunction()
    ctf.AddRGBPoint(0.0, *rgb)
    ctf.AddRGBPoint(100.0, *rgb)
    prop = vtk.vtkVolumeProperty()
    prop.SetScalarOpacity(otf)
    prop.SetColor(ctf)
    prop.SetScalarOpacityUnitDistance(unit)
    prop.SetInterpolationTypeToLinear()
    return prop


def _analytic(scene, boxes):
    """Closed form: per ray, exact compositing of the pieces of constant media.

    boxes: [(i2w 4x4, index box lo, hi, kappa, rgb)]; the ray-box intersections are
    computed here, independently of the reference's clip.
    """
    o, d, L, _ = R.camera_rays(scene.renderer, *scene.size)
    o, d = o.reshape(-1, 3), d.reshape(-1, 3)
    ts = []
    for i2w, lo, hi, _, _ in boxes:
        w2i = np.linalg.inv(i2w)
        oi = o @ w2i[:3, :3].T + w2i[:3, 3]
        di = d @ w2i[:3, :3].T
        with np.errstate(divide="ignore", invalid="ignore"):
            ta, tb = (lo - oi) / di, (hi - oi) / di
        t0 = np.nanmax(np.minimum(ta, tb), axis=1).clip(0)
        t1 = np.minimum(np.nanmin(np.maximum(ta, tb), axis=1), L.reshape(-1))
        ts.append((t0, t1))
    cuts = np.sort(np.concatenate([np.stack(t, 1) for t in ts], axis=1), axis=1)
    rgb = np.zeros((len(o), 3))
    trans = np.ones(len(o))
    for k in range(cuts.shape[1] - 1):
        a, b = cuts[:, k], cuts[:, k + 1]
        mid = 0.5 * (a + b)
        kap = np.zeros(len(o))
        em = np.zeros((len(o), 3))
        for (t0, t1), (_, _, _, kappa, c) in zip(ts, boxes):
            inside = (t0 < mid) & (mid < t1) & (b > a)
            kap += inside * kappa
            em += (inside * kappa)[:, None] * np.asarray(c)[None, :]
        alpha = -np.expm1(-kap * np.maximum(b - a, 0))
        with np.errstate(invalid="ignore", divide="ignore"):
            col = np.where(kap[:, None] > 0, em / kap[:, None], 0.0)
        rgb += (trans * alpha)[:, None] * col
        trans *= 1 - alpha
    return np.clip(rgb.reshape(scene.size[1], scene.size[0], 3), 0, 1)


def case_slabs(args):
    fails = []
    a0, c0, u0 = 0.3, (0.9, 0.3, 0.1), 4.0
    a1, c1, u1 = 0.5, (0.1, 0.5, 1.0), 6.0
    img0 = T.numpy_image(np.full((16, 20, 24), 40.0, dtype=np.float32), spacing=(2.0, 1.5, 2.5),
                         origin=(-20.0, -15.0, -18.0))
    img1 = T.numpy_image(np.full((18, 12, 10), 70.0, dtype=np.float32), spacing=(3.0, 3.0, 2.0),
                         origin=(-5.0, -10.0, -12.0), extent_start=(-4, 2, 1),
                         direction=[[0, -1, 0], [1, 0, 0], [0, 0, 1]])
    p0, p1 = _constant_prop(a0 / 0.4, c0, u0), _constant_prop(a1 / 0.7, c1, u1)
    v0, v1 = vtk.vtkVolume(), vtk.vtkVolume()
    v0.SetProperty(p0)
    v1.SetProperty(p1)
    v1.RotateZ(20.0)
    v1.RotateY(-10.0)
    v1.SetPosition(6.0, 2.0, -3.0)
    boxes = []
    for img, vol, alpha, c, u in ((img0, v0, a0, c0, u0), (img1, v1, a1, c1, u1)):
        e = img.GetExtent()
        boxes.append((R.index_to_world_matrix(img, vol), np.array(e[0::2], float),
                      np.array(e[1::2], float), -np.log1p(-alpha) / u, c))
    for parallel in (False, True):
        sc = T.make_multi_scene({0: (img0, v0), 1: (img1, v1)}, size=(args.size, args.size),
                                azimuth=35.0, elevation=25.0, zoom=1.5, parallel=parallel)
        exact = _analytic(sc, boxes)
        ref = T.reference(sc)
        p, err = R.psnr(ref, exact), float(np.abs(ref - exact).max())
        print("%s: reference vs closed form %.2f dB, max error %.2e (max %.3f)"
              % ("parallel" if parallel else "perspective", p, err, exact.max()))
        _save(args, "slabs%d" % parallel, ref, exact)
        if not exact.max() > 0.2:
            fails.append("empty scene")
        if not err <= 1e-8:
            fails.append("closed form: %.2f dB, max error %.2e" % (p, err))
    return fails


def _phantom_pair():
    img = R.phantom_volume((64, 56, 48), dtype="float32", spacing=(1.0, 1.2, 1.5))
    prop = R.phantom_sharp_property(img)
    return img, prop


def case_split(args):
    img, prop = _phantom_pair()
    e = img.GetExtent()
    mid = (e[2] + e[3]) // 2
    halves = []
    for lo, hi in ((e[2], mid), (mid, e[3])):
        voi = vtk.vtkExtractVOI()
        voi.SetInputData(img)
        voi.SetVOI(e[0], e[1], lo, hi, e[4], e[5])
        voi.Update()
        halves.append(voi.GetOutput())
    vol = vtk.vtkVolume()
    vol.SetProperty(prop)
    vol.RotateX(30.0)
    vol.SetPosition(3.0, -2.0, 1.0)
    whole = T.make_multi_scene({0: (img, vol)}, size=(args.size, args.size), azimuth=20.0,
                               elevation=-15.0, zoom=1.6)
    ref_whole = T.reference(whole)
    split = MR.render_multivolume_reference(whole.renderer, [(h, vol) for h in halves],
                                            size=whole.size)
    swapped = MR.render_multivolume_reference(whole.renderer, [(h, vol) for h in halves[::-1]],
                                              size=whole.size)
    p, q = R.psnr(split, ref_whole), float(np.abs(split - swapped).max())
    print("two halves vs the whole: %.2f dB (max error %.2e); port order: max change %.2e"
          % (p, float(np.abs(split - ref_whole).max()), q))
    _save(args, "split", split, ref_whole)
    fails = []
    if not ref_whole.max() > 0.2:
        fails.append("empty scene")
    if not p >= 60.0:
        fails.append("halves vs whole %.2f dB < 60" % p)
    if not q <= 1e-12:
        fails.append("the port order changed the image by %.2e" % q)
    return fails


def _two_volume_scene(size, parallel=False, cells=False):
    img0, p0 = _phantom_pair()
    v0 = vtk.vtkVolume()
    v0.SetProperty(p0)
    blob = T.blob_field((24, 22, 20), [((0.2, -0.1, 0.0), 0.3, 1.0), ((-0.4, 0.3, 0.2), 0.2, 0.7)],
                        top=100.0)
    img1 = T.numpy_image(blob, spacing=(2.2, 2.4, 2.0), origin=(10, 12, 8), cells=cells)
    p1 = R.smooth_property(10, 100, peak=0.3, colors=((0.1, 0.9, 0.2), (0.2, 1.0, 0.4)),
                           unit_distance=2.0)
    v1 = vtk.vtkVolume()
    v1.SetProperty(p1)
    v1.RotateZ(25.0)
    v1.RotateX(-15.0)
    return T.make_multi_scene({0: (img0, v0), 2: (img1, v1)}, size=(size, size), azimuth=30.0,
                              elevation=20.0, zoom=1.7, parallel=parallel)


def case_step(args):
    sc = _two_volume_scene(args.size)
    a, b = T.reference(sc), T.reference(sc, step=1.0 / 64.0)
    p = R.psnr(a, b)
    print("step 1/16 vs 1/64 voxel: %.2f dB (max difference %.2e)" % (p, float(np.abs(a - b).max())))
    return [] if (p >= 60.0 and b.max() > 0.2) else ["not converged: %.2f dB" % p]


def _scalar_range(image):
    arr = image.GetPointData().GetScalars() or image.GetCellData().GetScalars()
    return arr.GetRange()


def case_vtk(args):
    fails = []
    for parallel, cells in ((False, False), (True, False), (False, True)):
        sc = _two_volume_scene(args.size, parallel, cells)
        # VTK's 1D tables sampled finely (one redundant node each), as in
        # TestReferenceVsGPURayCast: its texel-centre stretch otherwise costs sharp TFs dB.
        for image, vol in sc.inputs():
            MR.VolumeInput(image, vol)  # validates the input
            R.refine_vtk_tables(vol.GetProperty(), _scalar_range(image))
        img, ms = T.render(sc, T.vtk_fine_mapper(0.05))
        ref = T.reference(sc)
        p = R.psnr(img, ref)
        label = "%s%s" % ("parallel" if parallel else "perspective", ", cell data" if cells else "")
        print("%s: VTK's ray caster (d=0.05) vs reference %.2f dB (%.0f ms), SSIM %.4f"
              % (label, p, ms, R.ssim(img, ref)))
        _save(args, "vtk%d%d" % (parallel, cells), img, ref)
        if not ref.max() > 0.2:
            fails.append("%s: empty scene" % label)
        if not p >= 48.0:
            fails.append("%s: %.2f dB < 48" % (label, p))
    return fails


CASES = {"single": case_single, "shaded": case_shaded, "slabs": case_slabs, "split": case_split, "step": case_step,
         "vtk": case_vtk}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("case", choices=sorted(CASES))
    ap.add_argument("--size", type=int, default=80)
    ap.add_argument("--save", action="store_true")
    args = ap.parse_args(argv)
    fails = CASES[args.case](args)
    if fails:
        sys.exit("FAILED: " + "; ".join(fails))
    print("ok")


if __name__ == "__main__":
    main()
