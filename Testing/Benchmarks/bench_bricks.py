"""Volumes of any size (issue 12, part 3): a 1 GB volume in bricks, and what bricks cost.

1. A synthetic 1024 x 1024 x 512 uint16 volume (1 GiB; numpy, a CT-like body with a
   semi-transparent tissue and an opaque shell) at 512 x 512, ours pre-integrated at one
   slice per voxel with the defaults otherwise (the automatic memory budget: 512 MiB per
   texture where the context reports no video memory, as llvmpipe): the first frame
   (Render() on a new mapper in a window whose context exists: the bricks copied and
   uploaded, the table, the shaders) and the steady frame time (median over a camera
   path), the bricks, their memory, the process's peak resident memory; then streamed:
   the same mapper with MaxMemoryInBytes about half its bricks (MaxMemoryFraction 1),
   its frame time, brick uploads per frame, resident peak and PSNR against the resident
   frame of the same view.
2. Forced bricks against one texture on the benchmark scenes (scenes.py, sharp TF, 512 x
   512, d = 1): MaximumBrickSize half the largest axis plus 9 (2 x 2 x 2 bricks), the two
   mappers interleaved (timing.interleaved): median ms per frame, their ratio, and the
   PSNR between the two frames of the last view.
--quick: a 128 x 128 x 64 volume (with a 1 MiB budget: bricked) and the small scenes at
128 x 128.
"""
import statistics
import time

import numpy as np
import vtk
from vtk.util import numpy_support

import scenes
import timing

TITLE = "Volumes of any size"


def big_volume(shape):
    """(nx, ny, nz) uint16 CT-like body, made one z slice at a time (no float64 copy)."""
    nx, ny, nz = shape
    out = np.empty((nz, ny, nx), dtype=np.uint16)
    y, x = np.meshgrid(np.linspace(-1, 1, ny, dtype=np.float32),
                       np.linspace(-1, 1, nx, dtype=np.float32), indexing="ij")
    wave = np.float32(200.0) * np.sin(6.0 * x) * np.cos(5.0 * y)
    for k, z in enumerate(np.linspace(-1, 1, nz, dtype=np.float32)):
        r2 = (x / 0.9) ** 2 + (y / 0.8) ** 2 + (z / 0.9) ** 2
        body = np.clip((1.0 - r2) * 20.0, 0.0, 1.0)
        shell = np.clip(1.0 - np.abs(np.sqrt(r2) - 0.6) / 0.05, 0.0, 1.0) * (abs(z) < 0.5)
        out[k] = np.clip(100.0 + body * (1100.0 + wave) + 2500.0 * shell, 0, 4095)
    image = vtk.vtkImageData()
    image.SetDimensions(nx, ny, nz)
    arr = numpy_support.numpy_to_vtk(out.reshape(-1), deep=0)
    arr.SetName("scalars")
    image.GetPointData().SetScalars(arr)
    image._keep = out  # the VTK array points into it
    return image


def big_property():
    otf = vtk.vtkPiecewiseFunction()
    for s, a in ((0, 0.0), (800, 0.0), (1300, 0.03), (2000, 0.03), (2600, 0.8), (4095, 0.8)):
        otf.AddPoint(s, a)
    ctf = vtk.vtkColorTransferFunction()
    ctf.AddRGBPoint(800, 0.8, 0.4, 0.3)
    ctf.AddRGBPoint(1300, 0.9, 0.6, 0.5)
    ctf.AddRGBPoint(2600, 1.0, 1.0, 0.9)
    prop = vtk.vtkVolumeProperty()
    prop.SetScalarOpacity(otf)
    prop.SetColor(ctf)
    prop.SetInterpolationTypeToLinear()
    return prop


def _large(args, shape, size):
    t0 = time.perf_counter()
    image = big_volume(shape)
    made = time.perf_counter() - t0
    bench = timing.Bench(image, big_property(), size)
    views = scenes.camera_path(image, max(args.frames, 2))
    # --quick: a 1 MiB budget, so that the small volume is bricked too.
    budget = {"MaximumGraphicsMemory": 1 << 20} if args.quick else {}
    spec = timing.MapperSpec("pre", 1.0, "bricked", **budget)
    vol = bench.show(spec)
    scenes.set_view(bench.renderer, views[0])
    first = bench.frame()[0]
    m = vol.GetMapper()
    wall = []
    for v in views[1:]:
        scenes.set_view(bench.renderer, v)
        wall.append(bench.frame()[0])
    bricks = []
    for i in range(m.GetNumberOfVolumeBricks()):
        e = [0] * 6
        m.GetVolumeBrickExtent(i, e)
        bricks.append((e, m.GetVolumeBrickMemorySize(i)))
    total = m.GetVolumeTextureMemorySize()
    stream = _streamed(bench, m, views, sum(b for _, b in bricks))
    out = dict(stream=stream, made=made, first=1e3 * first, ms=1e3 * statistics.median(wall),
               frames=len(wall), bricks=bricks, total=total,
               budget=m.GetEffectiveMaximumGraphicsMemory(),
               continuous=m.GetLastContinuousBricks(), slices=m.GetLastNumberOfSlices(),
               terminated=m.GetLastEarlyRayTermination(), errors=m.GetGLErrorCount(),
               rss=timing.max_rss_mb(), bytes=image.GetPointData().GetScalars().GetNumberOfValues() * 2)
    bench.window.Finalize()
    return out


def _streamed(bench, m, views, total):
    """The same mapper streamed through a resident budget of 55 % of its bricks."""
    from preintegration import reference as R
    scenes.set_view(bench.renderer, views[-1])
    bench.frame()
    resident = R.grab_rgb(bench.window)
    m.SetMaxMemoryInBytes(int(0.55 * total))
    m.SetMaxMemoryFraction(1.0)
    scenes.set_view(bench.renderer, views[0])
    bench.frame()  # re-planned and uploaded (untimed)
    wall, uploads, peak = [], [], []
    for v in views[1:4]:
        scenes.set_view(bench.renderer, v)
        wall.append(bench.frame()[0])
        uploads.append(m.GetLastNumberOfBrickUploads())
        peak.append(m.GetLastResidentMemory())
    scenes.set_view(bench.renderer, views[-1])
    bench.frame()
    psnr = R.psnr(R.grab_rgb(bench.window), resident)
    return dict(budget=m.GetEffectiveMaxMemoryInBytes(), ms=1e3 * statistics.median(wall),
                frames=len(wall), uploads=statistics.median(uploads), peak=max(peak),
                bricks=m.GetNumberOfVolumeBricks(), psnr=psnr, errors=m.GetGLErrorCount())


def _forced(args, size):
    from preintegration import reference as R
    rows = []
    for v in scenes.load_all(quick=args.quick):
        limit = max(v.dims) // 2 + 9  # half an axis + 1 point + 8 ghost texels
        one = timing.MapperSpec("pre", 1.0, "one texture")
        cut = timing.MapperSpec("pre", 1.0, "bricks", MaximumBrickSize=limit)
        views = scenes.camera_path(v.image, args.frames)
        bench = timing.Bench(v.image, v.props["sharp"], size)
        res = timing.interleaved(v.image, v.props["sharp"], [one, cut], views, size,
                                 rounds=args.rounds, bench=bench)
        images = {}
        for spec in (one, cut):
            vol = bench.show(spec)
            scenes.set_view(bench.renderer, views[-1])
            bench.window.Render()
            images[spec.label] = R.grab_rgb(bench.window)
            if spec is cut:
                bricks = vol.GetMapper().GetNumberOfVolumeBricks()
        rows.append((v, limit, bricks, res[one.label]["ms"], res[cut.label]["ms"],
                     R.psnr(images["bricks"], images["one texture"])))
        print("%s: one texture %.1f ms, %d bricks %.1f ms" % (
            v.key, rows[-1][3], bricks, rows[-1][4]), flush=True)
    return rows


def run(args):
    shape = (128, 128, 64) if args.quick else (1024, 1024, 512)
    size = 128 if args.quick else 512
    big = _large(args, shape, size)
    print("large: first %.0f ms, frame %.0f ms, %d bricks" % (
        big["first"], big["ms"], len(big["bricks"])), flush=True)
    forced = _forced(args, size)
    return _report(args, shape, size, big, forced)


def _report(args, shape, size, big, forced):
    mib = 1024.0 * 1024.0
    out = [
        "## %s" % TITLE,
        "",
        "%s. The machine has 2 cores and was shared with other work while this ran: "
        "take the times as indications." % args.machine,
        "",
        "`Testing/Benchmarks/run.py --only bricks%s` (see the module's docstring).",
        "",
        "### A %d x %d x %d uint16 volume (%.0f MiB), %d x %d" % (
            shape[0], shape[1], shape[2], big["bytes"] / mib, size, size),
        "",
        "Ours pre-integrated, one sample per voxel (d = 1; samples per slab automatic: halved "
        "in bricks until the slabs stay within the ghosts), the defaults otherwise (early ray "
        "termination on); memory budget %.0f MiB per texture (%s); the volume made "
        "by numpy in %.1f s (not timed below)." % (
            big["budget"] / mib, "forced" if args.quick else "automatic", big["made"]),
        "",
        "| first frame | steady frame (median of %d) | bricks | volume textures | slices | "
        "continuous | rays terminated | OpenGL errors | peak resident memory |" % big["frames"],
        "| ---: | ---: | ---: | ---: | ---: | --- | --- | ---: | ---: |",
        "| %.0f ms | %.0f ms | %d | %.1f MiB | %d | %s | %s | %d | %.0f MiB |" % (
            big["first"], big["ms"], len(big["bricks"]), big["total"] / mib, big["slices"],
            ("yes" if big["continuous"] else "no") if len(big["bricks"]) > 1 else "n/a", "yes" if big["terminated"] else "no",
            big["errors"], big["rss"]),
        "",
        "| brick | extent (texels, ghosts included) | memory |",
        "| ---: | --- | ---: |",
    ]
    out[4] = out[4] % (" --quick" if args.quick else "")
    for i, (e, b) in enumerate(big["bricks"]):
        out.append("| %d | %d-%d x %d-%d x %d-%d | %.1f MiB |" % (i, *e, b / mib))
    st = big["stream"]
    out += [
        "",
        "Streamed: MaxMemoryInBytes %.1f MiB (55 %% of the bricks), MaxMemoryFraction 1, on "
        "the same mapper (re-planned: %d bricks), median of %d frames:" % (
            st["budget"] / mib, st["bricks"], st["frames"]),
        "",
        "| frame | brick uploads a frame | resident peak | PSNR vs resident (same view) | "
        "OpenGL errors |",
        "| ---: | ---: | ---: | ---: | ---: |",
        "| %.0f ms | %g | %.1f MiB | %s | %d |" % (
            st["ms"], st["uploads"], st["peak"] / mib,
            "identical" if st["psnr"] == float("inf") else "%.1f dB" % st["psnr"], st["errors"]),
    ]
    out += [
        "",
        "### Forced bricks against one texture, %d x %d, sharp TF, d = 1" % (size, size),
        "",
        "Interleaved (%d rounds of %d frames each): MaximumBrickSize = half the largest "
        "axis + 9 (2 x 2 x 2 bricks) against the same mapper in one texture; PSNR between "
        "the two frames of the last view." % (args.rounds, args.frames),
        "",
        "| scene | brick size | bricks | one texture (ms) | bricks (ms) | bricks / one | "
        "PSNR (dB) |",
        "| --- | ---: | ---: | ---: | ---: | ---: | ---: |",
    ]
    for v, limit, bricks, one, cut, psnr in forced:
        out.append("| %s | %d | %d | %.1f | %.1f | %.2f× | %s |" % (
            v.key, limit, bricks, one, cut, cut / one,
            "identical" if psnr == float("inf") else "%.1f" % psnr))
    return "\n".join(out)
