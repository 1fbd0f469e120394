"""vtkMultiVolume scenes against the multi-volume float64 reference (issue 18).

usage: TestMultiVolumeQuality.py SCENE [--mapper ours|vtk] [--size N] [--samples 1,2] [--save]
                                 [--baseline NAME.png]

Each scene renders with the mapper at 1 and at 2 samples per voxel of its finest
volume (SampleDistance that voxel / k, no auto-adjust, otherwise the defaults) and with
a sharp and a smooth pair of transfer functions, against multivolume_reference.py:
ours must reach 40 dB on the sharp functions and 50 dB on the smooth ones (issue 18).
Ours also renders each frame without empty-space skipping: the same within 60 dB, and
on overlay and parallel under the sharp functions (the phantom's air around the tissue)
> 20 % of the bricks skipped and fewer slices. With --baseline, ours' sharp frame at the last sampling is also the regression image
Testing/Data/Baseline/NAME (vtkTesting, and >= 45 dB from it: regression_images.py).
--mapper vtk renders VTK's vtkGPUVolumeRayCastMapper at the same sampling and only
reports (its per-sample rule is far below these limits on sharp functions). A mapper
that does not take a vtkMultiVolume makes the ours cases exit 77.

  overlay    a CT-like phantom (64^3, voxel 1) and a PET-like blob field at a coarser
             voxel (2.6), rotated, overlapping part of it (perspective)
  parallel   the same, parallel projection
  inside     a small blob volume (voxel 1.5) wholly inside the CT
  disjoint   two volumes side by side, one with a direction matrix, no overlap
  channels   three ports on the same grid (the phantom, its complement, a blob field),
             each its own transfer functions (issue 18 part 3)
"""
import argparse
import os
import sys

import numpy as np
import vtk
from vtk.util import numpy_support

import multivolume_testing as T
import preint_reference as R
import regression_images

LIMITS = {"sharp": 40.0, "smooth": 50.0}
SAME_WITHOUT_SKIPPING = 60.0
SKIPS = ("overlay", "parallel")  # scenes whose ports' transparent air is cut away


def _ct(tf, dims=(64, 64, 64), **kw):
    img = R.phantom_volume(dims, dtype="float32", **kw)
    prop = R.phantom_sharp_property(img) if tf == "sharp" else R.phantom_smooth_property(img)
    return img, prop


def _pet_prop(tf, top=100.0, unit=2.0):
    otf = vtk.vtkPiecewiseFunction()
    if tf == "sharp":  # a thresholded uptake: a step of 3 % of the range
        otf.AddPoint(0.55 * top, 0.0)
        otf.AddPoint(0.58 * top, 0.5)
        otf.AddPoint(top, 0.5)
    else:
        otf.AddPoint(0.1 * top, 0.0)
        otf.AddPoint(top, 0.35)
    ctf = vtk.vtkColorTransferFunction()
    for s, rgb in ((0.0, (0.2, 0.0, 0.0)), (0.4, (0.9, 0.15, 0.0)), (0.75, (1.0, 0.75, 0.0)),
                   (1.0, (1.0, 1.0, 0.8))):
        ctf.AddRGBPoint(s * top, *rgb)
    prop = vtk.vtkVolumeProperty()
    prop.SetScalarOpacity(otf)
    prop.SetColor(ctf)
    prop.SetScalarOpacityUnitDistance(unit)
    prop.SetInterpolationTypeToLinear()
    return prop


def _pet(dims, spacing, origin=(0, 0, 0), blobs=None, **kw):
    blobs = blobs or [((0.25, -0.1, 0.0), 0.3, 1.0), ((-0.35, 0.3, 0.2), 0.2, 0.7)]
    return T.numpy_image(T.blob_field(dims, blobs, top=100.0), spacing=spacing, origin=origin,
                         **kw)


def _vol(prop, rotate=(), position=None):
    v = vtk.vtkVolume()
    v.SetProperty(prop)
    for axis, angle in rotate:
        getattr(v, "Rotate" + axis)(angle)
    if position is not None:
        v.SetPosition(*position)
    return v


def scene_overlay(tf, size, parallel=False):
    ct, ctp = _ct(tf)
    pet = _pet((20, 22, 18), (2.6, 2.6, 2.6), origin=(12.0, 8.0, 10.0))
    ports = {0: (ct, _vol(ctp)), 1: (pet, _vol(_pet_prop(tf), (("Z", 20.0), ("X", -12.0))))}
    return T.make_multi_scene(ports, (size, size), azimuth=30.0, elevation=20.0, zoom=1.6,
                              parallel=parallel), 1.0


def scene_inside(tf, size):
    ct, ctp = _ct(tf)
    pet = _pet((16, 16, 16), (1.5, 1.5, 1.5), origin=(20.0, 22.0, 20.0),
               blobs=[((0.0, 0.0, 0.0), 0.35, 1.0)])
    ports = {0: (ct, _vol(ctp)), 3: (pet, _vol(_pet_prop(tf, unit=1.0), (("Y", 30.0),)))}
    return T.make_multi_scene(ports, (size, size), azimuth=-25.0, elevation=15.0,
                              zoom=1.6), 1.0


def scene_disjoint(tf, size):
    a, ap = _ct(tf, dims=(48, 48, 48))
    b, bp = _ct(tf, dims=(40, 44, 48), spacing=(1.2, 1.1, 1.0), origin=(60.0, 0.0, 0.0))
    b.SetDirectionMatrix(0, -1, 0, 1, 0, 0, 0, 0, 1)
    ports = {0: (a, _vol(ap)), 1: (b, _vol(bp, (("Z", 15.0),)))}
    return T.make_multi_scene(ports, (size, size), azimuth=10.0, elevation=30.0,
                              zoom=1.3), 1.0


def scene_channels(tf, size):
    ct, ctp = _ct(tf, dims=(56, 56, 56))
    s = numpy_support.vtk_to_numpy(ct.GetPointData().GetScalars()).reshape(56, 56, 56)
    comp = T.numpy_image((255.0 - s).astype(np.float32) * (s > 20))
    blob = T.numpy_image(T.blob_field((56, 56, 56), [((0.2, 0.1, -0.1), 0.3, 1.0)], top=100.0))
    comp_prop = R.smooth_property(150.0, 255.0, peak=0.05 if tf == "smooth" else 0.1,
                                  colors=((0.1, 0.3, 0.9), (0.5, 0.7, 1.0)))
    if tf == "sharp":
        comp_prop = R.sharp_property([(200.0, 0.3, (0.2, 0.4, 1.0))], 2.0)
    ports = {0: (ct, _vol(ctp)), 1: (comp, _vol(comp_prop)), 2: (blob, _vol(_pet_prop(tf)))}
    return T.make_multi_scene(ports, (size, size), azimuth=35.0, elevation=-20.0,
                              zoom=1.6), 1.0


SCENES = {"overlay": scene_overlay, "parallel": lambda tf, n: scene_overlay(tf, n, True),
          "inside": scene_inside, "disjoint": scene_disjoint, "channels": scene_channels}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("scene", choices=sorted(SCENES))
    ap.add_argument("--mapper", choices=("ours", "vtk"), default="ours")
    ap.add_argument("--size", type=int, default=128)
    ap.add_argument("--save", action="store_true")
    ap.add_argument("--samples", default="1,2",
                    help="samples per voxel to test, comma-separated (default 1,2)")
    ap.add_argument("--baseline", help="the regression image of the sharp frame")
    args = ap.parse_args(argv)
    samples = [int(k) for k in args.samples.split(",")]
    if args.mapper == "ours":
        T.require_ours()
    cls = T.mapper_class(args.mapper)
    fails = []
    for tf in ("sharp", "smooth"):
        sc, voxel = SCENES[args.scene](tf, args.size)
        ref = T.reference(sc)
        if not ref.max() > 0.2:
            fails.append("%s: the reference is empty" % tf)
        for k in samples:
            mapper = T.make_mapper(cls, voxel / k)
            img, ms = T.render(sc, mapper)
            p = R.psnr(img, ref)
            if args.mapper == "ours":
                # Empty-space skipping (the box of the ports' visible bricks) changes
                # nothing: the frame without it within SAME_WITHOUT_SKIPPING dB.
                skipped = mapper.GetLastSkippedBrickFraction()
                slices = mapper.GetLastNumberOfSlices()
                bounds = mapper.GetLastRayBounds()
                mapper.SkipEmptySpaceOff()
                plain, _ = T.render(sc)
                same = R.psnr(img, plain)
                print("%s %s, %d sample(s)/voxel: %.0f %% of the ports' bricks skipped, %d "
                      "slices (%d without)%s, %.1f dB from the frame without skipping"
                      % (args.scene, tf, k, 100 * skipped, slices,
                         mapper.GetLastNumberOfSlices(), ", per-pixel ray bounds" if bounds
                         else "", same))
                if not same >= SAME_WITHOUT_SKIPPING:
                    fails.append("%s %d/voxel: %.1f dB from the frame without skipping"
                                 % (tf, k, same))
                if args.scene in SKIPS and tf == "sharp" and not (
                        skipped > 0.2 and slices < mapper.GetLastNumberOfSlices()):
                    fails.append("%s %d/voxel: nothing skipped" % (tf, k))
            print("%s %s, %d sample(s)/voxel: %s %.2f dB (SSIM %.4f, %.0f ms), limit %.0f"
                  % (args.scene, tf, k, args.mapper, p, R.ssim(img, ref), ms, LIMITS[tf]))
            if args.save:
                out = os.environ.get("PREINTEGRATION_TEMP_DIR", ".")
                os.makedirs(out, exist_ok=True)
                R.save_png(np.concatenate([img, R.to_uint8(ref)], axis=1), os.path.join(
                    out, "MultiVolumeQuality_%s_%s_%s_%d.png" % (args.scene, tf, args.mapper, k)))
            if args.mapper == "ours" and not p >= LIMITS[tf]:
                fails.append("%s %d/voxel: %.2f dB < %.0f" % (tf, k, p, LIMITS[tf]))
            if args.baseline and args.mapper == "ours" and tf == "sharp" and k == samples[-1]:
                ok, text = regression_images.compare(sc.window, img, args.baseline)
                print(text)
                if not ok:
                    fails.append(text)
    if fails:
        sys.exit("FAILED: " + "; ".join(fails))
    print("ok")


if __name__ == "__main__":
    main()
