"""CT presets of a common medical viewer (3D Slicer's, in HU; ct_presets.py) at the
default settings against the float64 reference, unshaded.

usage: TestPresetQuality.py phantom|prone [--size 128] [--no-check]

phantom: the 64^3 CT-like phantom in HU (always runs). prone: a 128 x 128 x 96 crop of
the real abdominal CT prone.mha (HU + 1024) from $PREINTEGRATION_DATA_DIR or
<repo>/../shared/data; skipped (exit 77) when it is absent.

Each preset is rendered with the default settings (two samples per voxel, the samples
per slab automatic) and, for comparison, with one sample per voxel and one per slab
(the defaults before issue 12). Asserted (issue 12's real-data target):

- the median PSNR of the default frames over the presets >= 38 dB;
- the default's median above the old default's;
- no OpenGL error and no error or warning event.
The frame times of the same comparison are in the benchmark (run.py --only presets).
"""
import argparse
import os
import statistics
import sys

import vtk
from vtkmodules.vtkIOImage import vtkMetaImageReader

from preintegration import reference as R
from preintegration import vtkPreIntegratedVolumeMapper
import ct_presets

MEDIAN_DEFAULT = 38.0  # dB
SKIP = 77


def prone_crop(path):
    reader = vtkMetaImageReader()
    reader.SetFileName(path)
    reader.Update()  # whole (VTK 9.1 crashes streaming a sub-extent of a compressed .mha)
    voi = vtk.vtkExtractVOI()
    voi.SetInputData(reader.GetOutput())
    voi.SetVOI(64, 191, 48, 175, 68, 163)  # the spine, aorta, kidneys and liver
    voi.Update()
    img = vtk.vtkImageData()
    img.DeepCopy(voi.GetOutput())
    img.SetOrigin(0, 0, 0)
    e = img.GetExtent()
    img.SetExtent(0, e[1] - e[0], 0, e[3] - e[2], 0, e[5] - e[4])
    return img


def volume(name):
    """(image, HU offset) or None when the data is absent."""
    if name == "phantom":
        return ct_presets.phantom(64), 0.0
    repo = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    data = os.environ.get("PREINTEGRATION_DATA_DIR") or os.path.join(repo, "..", "shared",
                                                                     "data")
    path = os.path.join(data, "prone.mha")
    if not os.path.exists(path):
        return None
    return prone_crop(path), 1024.0


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("volume", choices=("phantom", "prone"))
    ap.add_argument("--size", type=int, default=128)
    ap.add_argument("--no-check", action="store_true")
    args = ap.parse_args(argv)
    got = volume(args.volume)
    if got is None:
        print("SKIPPED: prone.mha not found (set PREINTEGRATION_DATA_DIR to the folder "
              "holding it; ../shared/data in the project's CI)")
        sys.exit(SKIP)
    image, offset = got
    unit = min(image.GetSpacing())
    events, gl_errors, rows = [], 0, []
    for name in sorted(ct_presets.PRESETS):
        prop = ct_presets.preset_property(name, offset, unit)
        scene = R.make_scene(image, prop, size=(args.size, args.size), azimuth=30,
                             elevation=20, name=name)
        ref = R.reference_for(scene)
        row = {"preset": name, "reference_s": scene.notes["reference_s"]}
        for key, settings in (("default", {}),
                              ("old", {"SampleDistance": unit, "SamplesPerSlab": 1})):
            def make(settings=settings):
                m = vtkPreIntegratedVolumeMapper()
                m.AutoAdjustSampleDistancesOff()
                m.CheckGLErrorsOn()
                for k, v in settings.items():
                    getattr(m, "Set" + k)(v)
                for e in ("ErrorEvent", "WarningEvent"):
                    m.AddObserver(e, lambda o, ev: events.append(ev))
                make.m = m
                return m
            r = R.quality_rows(scene, [(key, make)], ref)[0]
            row[key] = r["psnr"]
            if key == "default":
                row["k"] = make.m.GetLastSamplesPerSlab()
            gl_errors += make.m.GetGLErrorCount()
        rows.append(row)
        print("%-28s default %6.2f dB (k = %d)   1 sample/voxel, 1/slab %6.2f dB   "
              "(reference %.1f s)" % (name, row["default"], row["k"], row["old"],
                                      row["reference_s"]), flush=True)
    med = statistics.median(r["default"] for r in rows)
    old = statistics.median(r["old"] for r in rows)
    print("median over %d presets: default %.2f dB, 1 sample per voxel and slab %.2f dB"
          % (len(rows), med, old))
    checks = [("median of the defaults >= %g dB" % MEDIAN_DEFAULT, med >= MEDIAN_DEFAULT),
              ("the defaults' median above the old defaults' (%.2f > %.2f)" % (med, old),
               med > old),
              ("no OpenGL error (%d)" % gl_errors, gl_errors == 0),
              ("no error or warning event (%s)" % events, not events)]
    for what, ok in checks:
        print("%s %s" % ("ok    " if ok else "FAILED", what))
    failed = [w for w, ok in checks if not ok]
    if failed and not args.no_check:
        sys.exit("FAILED: " + "; ".join(failed))
    print("ok")


if __name__ == "__main__":
    main()
