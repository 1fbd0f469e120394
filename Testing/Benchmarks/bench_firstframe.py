"""The first frame (issue 12, part 4): from Render() on a new volume to its first image.

For each scene of scenes.py (the paper's three sizes), sharp TF, ours pre-integrated with
the defaults, at 512 x 512, every time being Render() plus a one-pixel read-back (which
waits for llvmpipe), median of --rounds repetitions, each in a window whose GL context
already exists (an empty frame was rendered first):

  first frame, new window     a new mapper in a new window: everything below, and the
                              shaders compiled (that window's shader cache is empty);
  first frame, shaders cached a new mapper in the same window after another mapper drew
                              there (the window's shader cache holds the programs);
  upload                      the same mapper given a new copy of the scalars (same
                              values, so the table is kept): volume texture and bricks;
  table                       the same mapper after its opacity function was modified:
                              the table computed (vtkPreIntegrationTable) and uploaded;
  frame                       a frame with nothing new (the median of a few).

The phases are the differences: shader build = new window - shaders cached, upload and
table = their frame - frame, other = shaders cached - upload - table - frame (the render
targets, the extension query, the one-time set-up). The counters
GetVolumeUploadCount / GetTableUploadCount are checked to say what each frame did.
"""
import statistics
import time

import vtk

import scenes
import timing

TITLE = "First frame"


def _window(size):
    win = vtk.vtkRenderWindow()
    win.SetSize(size, size)
    win.SetMultiSamples(0)
    win.OffScreenRenderingOn()
    ren = vtk.vtkRenderer()
    win.AddRenderer(ren)
    win.Render()  # the context, never timed
    return win, ren


def _volume(image, prop):
    m = timing.vtkPreIntegratedVolumeMapper()
    m.SetInputData(image)
    vol = vtk.vtkVolume()
    vol.SetMapper(m)
    vol.SetProperty(timing.clone_property(prop))
    return vol


def _frame(win):
    t = time.perf_counter()
    win.Render()
    win.GetPixelData(0, 0, 0, 0, 0, vtk.vtkUnsignedCharArray(), 0)
    return 1e3 * (time.perf_counter() - t)


def _copy(image):
    out = vtk.vtkImageData()
    out.DeepCopy(image)
    return out


def _once(v, size, view):
    """One repetition: the five times (ms) and the counters."""
    win, ren = _window(size)
    scenes.set_view(ren, view)
    vol = _volume(v.image, v.props["sharp"])
    ren.AddVolume(vol)
    t = {"new window": _frame(win)}
    m = vol.GetMapper()
    t["frame"] = statistics.median(_frame(win) for _ in range(3))
    ren.RemoveVolume(vol)  # releases its GL objects; the window's shaders stay
    vol2 = _volume(v.image, v.props["sharp"])
    ren.AddVolume(vol2)
    t["shaders cached"] = _frame(win)
    m2 = vol2.GetMapper()
    uploads = m2.GetVolumeUploadCount(), m2.GetTableUploadCount()
    m2.SetInputData(_copy(v.image))
    t["upload"] = _frame(win)
    after_upload = m2.GetVolumeUploadCount(), m2.GetTableUploadCount()
    vol2.GetProperty().GetScalarOpacity().Modified()
    t["table"] = _frame(win)
    after_table = m2.GetVolumeUploadCount(), m2.GetTableUploadCount()
    win.Finalize()
    return t, (uploads, after_upload, after_table)


def run(args):
    size = 128 if args.quick else 512
    rows = []
    for v in scenes.load_all(quick=args.quick):
        view = scenes.camera_path(v.image, 1)[1]
        reps = [_once(v, size, view) for _ in range(max(args.rounds, 1))]
        med = {k: statistics.median(r[0][k] for r in reps) for k in reps[0][0]}
        rows.append((v, med, reps[-1][1]))
        print("%s: %s" % (v.key, ", ".join("%s %.1f ms" % kv for kv in med.items())), flush=True)
    return _report(args, size, rows)


def _report(args, size, rows):
    out = [
        "## %s" % TITLE,
        "",
        "%s." % args.machine,
        "",
        "`Testing/Benchmarks/run.py --only firstframe%s`: %d x %d window, ours "
        "pre-integrated with the defaults, sharp TF; each time is Render() plus a one-pixel "
        "read-back, the median of %d repetitions (a new window each). Phases are "
        "differences of those frames (see the module's docstring): shaders = new window − "
        "shaders cached; upload = the frame after SetInputData(new copy) − a frame; table = "
        "the frame after the opacity function's Modified() − a frame; other = shaders "
        "cached − upload − table − frame."
        % (" --quick" if args.quick else "", size, size, max(args.rounds, 1)),
        "",
        "| scene | first frame, new window | shaders | upload | table | other | frame | "
        "first frame, shaders cached |",
        "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |",
    ]
    notes = []
    for v, t, counts in rows:
        upload, table = t["upload"] - t["frame"], t["table"] - t["frame"]
        other = t["shaders cached"] - upload - table - t["frame"]
        out.append("| %s (%s) | %.0f | %.0f | %.0f | %.0f | %.0f | %.0f | %.0f |" % (
            v.key, v.image.GetScalarTypeAsString(), t["new window"],
            t["new window"] - t["shaders cached"], upload, table, other, t["frame"],
            t["shaders cached"]))
        (vu0, tu0), (vu1, tu1), (vu2, tu2) = counts
        if (vu0, tu0) != (1, 1) or (vu1 - vu0, tu1 - tu0) != (1, 0) or (vu2 - vu1, tu2 - tu1) != (0, 1):
            notes.append("%s: uploads (volume, table) %s, then %s, then %s: not one of each"
                         % (v.key, (vu0, tu0), (vu1, tu1), (vu2, tu2)))
    out.append("")
    out.append("Notes: " + "; ".join(notes) + "." if notes else
               "Each first frame uploaded the volume and one table once; the upload frame "
               "only the volume, the table frame only the table.")
    return "\n".join(out)
