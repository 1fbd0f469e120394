"""A label map over CT (issue 17): ours vs VTK's ray caster, equal sampling, time to 40 dB.

The scene of Examples/Python/channels.py's third row (channels.labelmap_scene): the
CT-like phantom (16-bit, n^3) with a label map of an organ, the bone of one side and a
lesion, each its own colour and scalar opacity (SetLabelColor, SetLabelScalarOpacity), the
unlabelled voxels a soft-tissue function. Ours (pre-integrated, one table per label) and
vtkGPUVolumeRayCastMapper (its label opacities corrected for its step on the CPU, so that
both render the same medium: VTK 9.1 applies a label's opacity uncorrected per sample) at
sample distances 2, 1, 0.5 and 0.25 voxel, in one window, interleaved: median ms/frame
and PSNR against VTK at 0.1 voxel; "time to 40 dB": the fastest frame of each at >= 40 dB.
Graphics memory: ours' volume texture, table textures and the rest (the mask texture and
the label tables are in the rest). The machine is shared: the ratios of one run are the
measurement.
"""
import os
import sys
import time

import numpy as np
import vtk

from preintegration import reference as R
from preintegration import vtkPreIntegratedVolumeMapper

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                                "Examples", "Python"))
import channels  # noqa: E402

TITLE = "A label map over CT"
DISTANCES = (2.0, 1.0, 0.5, 0.25)
REFERENCE = 0.1
TARGET = 40.0


def make(kind, d, mask):
    if kind == "ours":
        m = vtkPreIntegratedVolumeMapper()
        m.SetAutoAdjustSampleDistances(False)
    else:
        m = vtk.vtkGPUVolumeRayCastMapper()
        m.SetAutoAdjustSampleDistances(False)
        m.SetLockSampleDistanceToInputSpacing(False)
        m.SetUseJittering(False)
        m.SetImageSampleDistance(1.0)
    m.SetSampleDistance(d)
    m.SetMaskTypeToLabelMap()
    m.SetMaskInput(mask)
    return m


def run(args):
    n, size = (48, 128) if args.quick else (192, 512)
    image, mask, make_property = channels.labelmap_scene(n)
    window = vtk.vtkRenderWindow()
    window.SetSize(size, size)
    window.SetMultiSamples(0)
    window.OffScreenRenderingOn()
    ren = vtk.vtkRenderer()
    window.AddRenderer(ren)
    volumes = {}
    for kind in ("ours", "vtk"):
        for d in DISTANCES + ((REFERENCE,) if kind == "vtk" else ()):
            vol = vtk.vtkVolume()
            m = make(kind, d, mask)
            m.SetInputData(image)
            vol.SetMapper(m)
            vol.SetProperty(make_property(None if kind == "ours" else d))
            volumes[(kind, d)] = vol
    ren.AddVolume(volumes[("vtk", REFERENCE)])
    ren.ResetCamera()
    cam = ren.GetActiveCamera()
    cam.Azimuth(30)
    cam.Elevation(20)
    cam.Zoom(1.4)
    ren.ResetCameraClippingRange()

    def show(key):
        ren.RemoveAllViewProps()
        ren.AddVolume(volumes[key])
        window.Render()  # (warm-up: upload, tables, shaders)
        return R.grab_rgb(window)

    ref = show(("vtk", REFERENCE))
    keys = [(k, d) for d in DISTANCES for k in ("ours", "vtk")]
    pictures = {key: show(key) for key in keys}
    times = {key: [] for key in keys}
    for _ in range(args.rounds):
        for key in keys:
            ren.RemoveAllViewProps()
            ren.AddVolume(volumes[key])
            for _ in range(args.frames):
                cam.Azimuth(0.5)
                t = time.perf_counter()
                window.Render()
                window.GetPixelData(0, 0, 0, 0, 0, vtk.vtkUnsignedCharArray(), 0)
                times[key].append(1e3 * (time.perf_counter() - t))
            cam.Azimuth(-0.5 * args.frames)
    ours_mapper = volumes[("ours", 0.5)].GetMapper()
    ren.RemoveAllViewProps()
    ren.AddVolume(volumes[("ours", 0.5)])
    window.Render()
    memory = (ours_mapper.GetVolumeTextureMemorySize(), ours_mapper.GetTableTextureMemorySize(),
              ours_mapper.GetOtherGraphicsMemorySize())
    rows = []
    for d in DISTANCES:
        row = [d]
        for kind in ("ours", "vtk"):
            row += [float(np.median(times[(kind, d)])), R.psnr(pictures[(kind, d)], ref)]
        rows.append(row)
    window.Finalize()
    return _report(args, n, size, rows, memory)


def _report(args, n, size, rows, memory):
    mb = 1.0 / (1024.0 * 1024.0)

    def to_target(col):
        ok = [r[col] for r in rows if r[col + 1] >= TARGET]
        return min(ok) if ok else float("nan")
    out = ["## %s" % TITLE, "", "%s." % args.machine, "",
           "`Testing/Benchmarks/run.py --only labelmap%s`: the CT-like phantom %d^3 (16-bit) "
           "with a label map (organ, bone of one side, lesion: 3 labels, each its own colour "
           "and opacity; Examples/Python/channels.py's third row), %d x %d window, median "
           "wall-clock ms/frame of %d frames x %d rounds (interleaved), PSNR against "
           "vtkGPUVolumeRayCastMapper at %.2g voxel (label opacities corrected for each "
           "step on VTK's side: the same medium)." % (
               " --quick" if args.quick else "", n, size, size, args.frames, args.rounds,
               REFERENCE), "",
           "| d (voxels) | ours ms | ours dB | VTK ms | VTK dB | ours / VTK (time) |",
           "| ---: | ---: | ---: | ---: | ---: | ---: |"]
    for d, t_o, p_o, t_v, p_v in rows:
        out.append("| %g | %.1f | %.1f | %.1f | %.1f | %.2f |" % (d, t_o, p_o, t_v, p_v,
                                                                  t_o / t_v))
    t_o, t_v = to_target(1), to_target(3)
    out += ["", "Time to %.0f dB: ours %.1f ms, VTK %.1f ms (ours / VTK %.2f). Ours' graphics "
            "memory: volume %.1f MiB, tables %.1f MiB, the rest (mask, label tables, target) "
            "%.1f MiB." % (TARGET, t_o, t_v, t_o / t_v, memory[0] * mb, memory[1] * mb,
                           memory[2] * mb)]
    if args.quick:
        out.append("(--quick: a smoke test of a tiny scene; its times are not measurements.)")
    return "\n".join(out)
