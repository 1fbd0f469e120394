"""Intersecting volumes (issue 18): a CT with a PET-like overlay, and six channels.

1. Fusion: the 256x256x225 CT of scenes.py (prone, 16-bit; without the data the CT-like
   phantom) with its sharp transfer function on port 0 of a vtkMultiVolume, and on port
   1 a PET-like overlay: smooth blobs at a 2.5x coarser voxel, rotated (15 deg about z,
   -10 about x), a hot colour map. At 512 x 512: ours and vtkGPUVolumeRayCastMapper on
   the same scene at equal sampling (1 and 1/2 CT voxel), interleaved; then at 256 x 256
   the time to reach 40 dB against a fine VTK render (d = 0.1 voxel, no jitter), sampling
   2, 1, 1/2, 1/4 voxel. Graphics memory: ours' getters; VTK's is the volumes' bytes.
2. Six channels of 256^3 (8-bit, on one grid) at 512 x 512, d = 1/2 voxel: six ports of a
   vtkMultiVolume; six separate vtkVolumes in one renderer (each its own mapper, drawn
   one after the other); four of the channels as independent components of one volume.
Medians over the frames of a short camera path, ratios within one run. (A build whose
mapper does not take a vtkMultiVolume reports its rows as "ours: unsupported".)
"""
import statistics
import time

import numpy as np
import vtk
from vtk.util import numpy_support

import multivolume_testing as T
import preint_reference as R
import scenes
import timing

TITLE = "Intersecting volumes (vtkMultiVolume)"
HOT = ((0.0, (0.2, 0.0, 0.0)), (0.4, (0.9, 0.15, 0.0)), (0.75, (1.0, 0.75, 0.0)),
       (1.0, (1.0, 1.0, 0.8)))


def pet_property(top=100.0, peak=0.3, unit=2.5):
    otf = vtk.vtkPiecewiseFunction()
    otf.AddPoint(0.15 * top, 0.0)
    otf.AddPoint(top, peak)
    ctf = vtk.vtkColorTransferFunction()
    for s, rgb in HOT:
        ctf.AddRGBPoint(s * top, *rgb)
    prop = vtk.vtkVolumeProperty()
    prop.SetScalarOpacity(otf)
    prop.SetColor(ctf)
    prop.SetScalarOpacityUnitDistance(unit)
    prop.SetInterpolationTypeToLinear()
    return prop


def fusion_inputs(quick):
    """[(image, vtkVolume)]: the CT (port 0) and the PET-like overlay (port 1), and the source."""
    key = "64x64x56" if quick else "256x256x225"
    spec = (scenes.QUICK_SIZES if quick else scenes.SIZES)[key]
    ct = scenes.load(key, spec, use_data=not quick)
    nx, ny, nz = ct.dims
    f = 2.5
    dims = (int(nx / f), int(ny / f), int(nz / f))
    blobs = [((0.15, -0.2, 0.1), 0.22, 1.0), ((-0.3, 0.25, -0.1), 0.15, 0.8),
             ((0.35, 0.3, 0.3), 0.1, 0.6), ((0.0, 0.0, 0.0), 0.5, 0.25)]
    c = np.array([nx - 1, ny - 1, nz - 1], float) / 2  # the CT's centre (spacing 1)
    pet = T.numpy_image(T.blob_field(dims, blobs, top=100.0), spacing=(f, f, f),
                        origin=c - (np.array(dims, float) - 1) * f / 2)
    v0, v1 = vtk.vtkVolume(), vtk.vtkVolume()
    v0.SetProperty(ct.props["sharp"])
    v1.SetProperty(pet_property())
    v1.SetOrigin(*c)  # rotated about the CT's centre
    v1.RotateZ(15.0)
    v1.RotateX(-10.0)
    return [(ct.image, v0), (pet, v1)], ct.source


def _mapper(kind, d):
    cls = vtk.vtkGPUVolumeRayCastMapper if kind == "vtk" else T.ours_class()
    return T.make_mapper(cls, d)


def _views(scene, frames):
    cam = scene.renderer.GetActiveCamera()
    views = []
    for _ in range(frames + 1):
        views.append((cam.GetPosition(), cam.GetFocalPoint(), cam.GetViewUp()))
        cam.Azimuth(4.0)
        cam.OrthogonalizeViewUp()
    scenes.set_view(scene.renderer, views[0])
    return views


def _time(window, renderer, views):
    """ms per frame of views[1:] after an untimed first frame at views[0]."""
    out = []
    for i, v in enumerate(views):
        scenes.set_view(renderer, v)
        t = time.perf_counter()
        window.Render()
        if i:
            out.append(1e3 * (time.perf_counter() - t))
    return out


def _memory(mapper):
    if not hasattr(mapper, "GetVolumeTextureMemorySize"):
        return None
    return sum(getattr(mapper, g)() for g in ("GetVolumeTextureMemorySize",
                                               "GetTableTextureMemorySize",
                                               "GetOtherGraphicsMemorySize",
                                               "GetGradientTextureMemorySize"))


def _data_bytes(inputs):
    return sum(img.GetPointData().GetScalars().GetNumberOfValues()
               * img.GetPointData().GetScalars().GetDataTypeSize() for img, _ in inputs)


def equal_sampling(args, inputs, size, ours_ok):
    """{(kind, d): dict(ms, memory)} on the fusion scene at size x size."""
    sc = T.make_multi_scene({i: x for i, x in enumerate(inputs)}, (size, size), azimuth=20.0,
                            elevation=10.0, zoom=1.3)
    T.set_mapper(sc, _mapper("vtk", 1.0))  # a vtkMultiVolume without a mapper has no bounds
    views = _views(sc, args.frames)
    kinds = ["vtk"] + (["ours"] if ours_ok else [])
    acc, mem = {}, {}
    for _ in range(args.rounds):
        for d in (1.0, 0.5):
            for kind in kinds:
                m = _mapper(kind, d)
                T.set_mapper(sc, m)
                acc.setdefault((kind, d), []).extend(_time(sc.window, sc.renderer, views))
                mem[(kind, d)] = _memory(m)
    return {k: dict(ms=statistics.median(v), memory=mem[k]) for k, v in acc.items()}


def time_to_40(inputs, size, ours_ok, steps=(2.0, 1.0, 0.5, 0.25)):
    """{kind: [(d, psnr, ms)]} against VTK at d = 0.1, and the first d reaching 40 dB."""
    sc = T.make_multi_scene({i: x for i, x in enumerate(inputs)}, (size, size), azimuth=20.0,
                            elevation=10.0, zoom=1.3)
    fine, _ = T.render(sc, T.vtk_fine_mapper(0.1))
    out = {}
    for kind in ["vtk"] + (["ours"] if ours_ok else []):
        rows = []
        for d in steps:
            img, ms = T.render(sc, _mapper(kind, d), frames=3)
            rows.append((d, R.psnr(img, fine), ms))
        out[kind] = rows
    return out


def channel_images(n_side, quick):
    """Six 8-bit channels on one grid: the phantom and shifted or complemented copies."""
    base = R.phantom_volume((n_side,) * 3, dtype="uint8")
    s = numpy_support.vtk_to_numpy(base.GetPointData().GetScalars()).reshape((n_side,) * 3)
    chans = [s, 255 - s, np.roll(s, n_side // 4, 2), np.roll(s, n_side // 4, 1),
             np.roll(s, n_side // 5, 0), np.roll(255 - s, n_side // 3, 2)]
    return [T.numpy_image(np.ascontiguousarray(c.astype(np.uint8))) for c in chans]


COLOURS = ((1, 0.3, 0.2), (0.2, 1, 0.3), (0.3, 0.4, 1), (1, 1, 0.3), (1, 0.3, 1), (0.3, 1, 1))


def channel_prop(k):
    return R.smooth_property(90.0, 255.0, peak=0.04, colors=(COLOURS[k], COLOURS[k]))


def _components_image(images):
    arr = np.stack([numpy_support.vtk_to_numpy(i.GetPointData().GetScalars())
                    for i in images[:4]], axis=1)
    out = vtk.vtkImageData()
    out.CopyStructure(images[0])
    a = numpy_support.numpy_to_vtk(np.ascontiguousarray(arr), deep=1)
    a.SetName("channels")
    out.GetPointData().SetScalars(a)
    prop = vtk.vtkVolumeProperty()
    prop.IndependentComponentsOn()
    for k in range(4):
        p = channel_prop(k)
        prop.SetScalarOpacity(k, p.GetScalarOpacity(0))
        prop.SetColor(k, p.GetRGBTransferFunction(0))
    prop.SetInterpolationTypeToLinear()
    return out, prop


def six_channels(args, size, quick, ours_ok):
    """{label: ms} for six ports, six vtkVolumes and four components; both mappers."""
    n = 40 if quick else 256
    images = channel_images(n, quick)
    out = {}
    for kind in ("vtk", "ours"):
        # six ports
        if kind == "vtk" or ours_ok:
            sc = T.make_multi_scene({k: (img, _vol(channel_prop(k))) for k, img in enumerate(images)},
                                    (size, size), azimuth=25.0, elevation=15.0)
            T.set_mapper(sc, _mapper(kind, 0.5))
            views = _views(sc, args.frames)
            out[(kind, "6 ports")] = statistics.median(_time(sc.window, sc.renderer, views))
        # six separate volumes, and four components, in a plain renderer
        for label, vols in (("6 vtkVolumes", [(img, channel_prop(k)) for k, img in enumerate(images)]),
                            ("4 components", [_components_image(images)])):
            ren = vtk.vtkRenderer()
            win = vtk.vtkRenderWindow()
            win.SetSize(size, size)
            win.SetMultiSamples(0)
            win.OffScreenRenderingOn()
            win.AddRenderer(ren)
            for img, prop in vols:
                v = _vol(prop)
                m = _mapper(kind, 0.5)
                m.SetInputData(img)
                v.SetMapper(m)
                ren.AddVolume(v)
            ren.ResetCamera(images[0].GetBounds())
            ren.GetActiveCamera().Azimuth(25.0)
            ren.GetActiveCamera().Elevation(15.0)
            ren.GetActiveCamera().OrthogonalizeViewUp()
            views = _views(type("S", (), {"renderer": ren})(), args.frames)
            out[(kind, label)] = statistics.median(_time(win, ren, views))
    return out


def _vol(prop):
    v = vtk.vtkVolume()
    v.SetProperty(prop)
    return v


def run(args):
    quick = getattr(args, "quick", False)
    ours_ok, why = T.ours_supports_multivolume()
    size, size40 = (96, 64) if quick else (512, 256)
    inputs, source = fusion_inputs(quick)
    eq = equal_sampling(args, inputs, size, ours_ok)
    t40 = time_to_40(inputs, size40, ours_ok, (2.0, 1.0, 0.5, 0.25)[:3 if quick else 4])
    ch = six_channels(args, size, quick, ours_ok)
    return report(args, source, inputs, size, size40, eq, t40, ch, ours_ok, why)


def _ms(v):
    return "%.1f" % v if v is not None else "unsupported"


def report(args, source, inputs, size, size40, eq, t40, ch, ours_ok, why):
    mb = 1.0 / (1 << 20)
    lines = ["%s. %s" % (args.machine, "" if ours_ok else "ours: unsupported (%s)." % why), "",
             "CT: %s; overlay: %d x %d x %d blobs at voxel 2.5, rotated. `Testing/Benchmarks/"
             "run.py --only multivolume`, %d frames x %d rounds, medians." % (
                 source, *inputs[1][0].GetDimensions(), args.frames, args.rounds), "",
             "| %d x %d, vtkMultiVolume CT + PET | d = 1 voxel, ms/frame | d = 1/2 voxel, ms/frame "
             "| memory, MiB |" % (size, size), "| --- | ---: | ---: | ---: |"]
    for kind, label in (("ours", "ours"), ("vtk", "vtkGPUVolumeRayCastMapper")):
        a, b = eq.get((kind, 1.0)), eq.get((kind, 0.5))
        mem = (a or {}).get("memory")
        memtxt = ("%.1f" % (mem * mb)) if mem else ("%.1f (the scalars)" % (_data_bytes(inputs) * mb)
                                                     if kind == "vtk" else "unsupported")
        lines.append("| %s | %s | %s | %s |" % (label, _ms(a and a["ms"]), _ms(b and b["ms"]), memtxt))
    if ours_ok:
        lines.append("| ours / VTK | %.2fx | %.2fx | |" % (eq[("ours", 1.0)]["ms"] / eq[("vtk", 1.0)]["ms"],
                                                       eq[("ours", 0.5)]["ms"] / eq[("vtk", 0.5)]["ms"]))
    nd = len(next(iter(t40.values())))
    lines += ["", "| %d x %d, PSNR against VTK at d = 0.1 (dB) / ms | %s | time to 40 dB, ms |" % (
        size40, size40, " | ".join("d = %s" % d for d in ("2", "1", "1/2", "1/4")[:nd])),
        "| --- |" + " ---: |" * (nd + 1)]
    for kind in ("ours", "vtk"):
        rows = t40.get(kind)
        if rows is None:
            lines.append("| ours | unsupported |" + " |" * nd)
            continue
        reach = next((ms for _, p, ms in rows if p >= 40.0), None)
        lines.append("| %s | %s | %s |" % (kind, " | ".join("%.1f / %.0f" % (p, ms) for _, p, ms in rows),
                                          "%.0f" % reach if reach else "never (%.1f dB)" % rows[-1][1]))
    lines += ["", "| %d x %d, 6 channels (d = 1/2 voxel), ms/frame | 6 ports (vtkMultiVolume) "
              "| 6 vtkVolumes | 4 components |" % (size, size), "| --- | ---: | ---: | ---: |"]
    for kind in ("ours", "vtk"):
        lines.append("| %s | %s | %s | %s |" % (kind, _ms(ch.get((kind, "6 ports"))),
                                                 _ms(ch.get((kind, "6 vtkVolumes"))),
                                                 _ms(ch.get((kind, "4 components")))))
    lines.append("")
    lines.append("Process peak RSS %.0f MiB." % timing.max_rss_mb())
    return "\n".join(lines)
