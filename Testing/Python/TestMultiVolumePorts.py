"""Python ports of VTK 9.1's vtkMultiVolume tests, the mapper swapped (issue 18).

usage: TestMultiVolumePorts.py CASE [--mapper ours|vtk] [--size N] [--save]

Each case builds the scene of one of VTK 9.1's tests (Rendering/Volume/Testing/Cxx and
Rendering/VolumeOpenGL2/Testing/Cxx) and renders it with the mapper under test at its
defaults; after each frame, the float64 reference of that frame (multivolume_reference:
the ports connected then, each shaded and with its gradient opacity as one volume, the
clipping planes, over the geometry drawn without the volumes, renderer by renderer).
Ours must reach 45 dB PSNR against it (issue 18's limit). VTK's vtkGPUVolumeRayCastMapper
at fine sampling (SampleDistance a fifth of the finest voxel, no jitter) draws each
scene too, reported beside (ours against it, it against the reference), not asserted:
its multi-volume ray cast is not the scene's picture (it grows each point-data box by
half a voxel and draws some gradient-opacity scenes wrongly: docs/mapper.md,
"Intersecting volumes"). --mapper vtk puts VTK's ray caster at its own defaults in
ours' place and asserts only that the pictures show the volumes. VTK's data files are not
here: CT-like, vase-like and blob volumes of the same scalar ranges stand in for
headsq/quarter, vase_1comp.vti and hncma-atlas.vti; tooth.mha of <repo>/../shared/data
(or $PREINTEGRATION_DATA_DIR) for tooth.nhdr (skipped, 77, without it).

  overlapping  TestGPURayCastMultiVolumeOverlapping: three volumes (ports 0, 2, 4), each
               posed by its vtkVolume (rotations, translations, a scale), volume 0 shaded,
               gradient opacities, a cone and axes (opaque geometry), white background.
               The original puts pf2's points on pf1 (a typo leaving pf2 empty, volume 2
               invisible): here pf2 gets them.
  addremove    TestGPURayCastMultiVolumeAddRemove: ports connected out of order (4, 0,
               2), rendered, port 4 removed, port 2 removed, port 4 added back; every
               frame compared.
  celldata     TestGPURayCastMultiVolumeCellData: the head as cell data (port 0) and the
               tooth (port 3), two renderers in one window, the right one's camera inside
               the volumes. The original's 2D transfer function (a PNG not here; the
               mapper refuses 2D transfer functions) becomes a 1D one, with a constant
               gradient opacity (VTK 9.1 disables a vtkMultiVolume where some volumes have
               a gradient opacity and others not).
  clipping     TestGPURayCastMultiVolumeClipping: two halves of vtkRTAnalyticSource
               (ports 0, 2; one rotated), shaded, gradient opacities, one clipping plane.
               Half the resolution at twice the spacing (the same world box).
Bad input (ours only: a clear vtkErrorMacro, no crash, nothing drawn wrong):
  no-data      a port with a vtkVolume and no data (an empty vtkImageData);
  components   ports of 1 and 2 components;
  no-volume    a port with data and no vtkVolume registered on it;
  no-property  a port's vtkVolume with SetProperty(None): vtkVolume makes a default property
               when asked (VTK's ray caster renders with it), so either a clear error or
               the picture of VTK's ray caster on the same scene (>= 45 dB).
While vtkPreIntegratedVolumeMapper is not a vtkGPUVolumeRayCastMapper (vtkMultiVolume not
supported yet) the cases of ours exit 77 with a message.

Shading: VTK 9.1's multi-volume ray cast shades every port when port 0's property shades,
with port 0's material (ambient, diffuse, specular, specular power), under the headlight
only; ours shades each port by its own property (docs/mapper.md "Intersecting volumes").
So that both mappers render the same intended scene, every port here is given port 0's
shade flag and material (_shade_as_vtk) and the renderers keep their default light, the
headlight: the picture VTK draws is then the one each port's property asks for.
"""
import argparse
import os
import sys

import numpy as np
import vtk

import multivolume_reference as MV
import multivolume_testing as T
import preint_reference as R

LIMIT = 45.0


def _prop(otf_points, ctf_points, gof_points=None, shade=False):
    prop = vtk.vtkVolumeProperty()
    otf = vtk.vtkPiecewiseFunction()
    for p in otf_points:
        otf.AddPoint(*p)
    ctf = vtk.vtkColorTransferFunction()
    for p in ctf_points:
        ctf.AddRGBPoint(*p)
    prop.SetScalarOpacity(otf)
    prop.SetColor(ctf)
    if gof_points:
        gof = vtk.vtkPiecewiseFunction()
        for p in gof_points:
            gof.AddPoint(*p)
        prop.SetGradientOpacity(gof)
    prop.SetInterpolationTypeToLinear()
    prop.SetShade(bool(shade))
    return prop


def _volume(prop):
    v = vtk.vtkVolume()
    v.SetProperty(prop)
    return v


def _head(cells=False, size=(64, 64, 93)):
    """headsq/quarter's stand-in (64 x 64 x 93 at 3.2 x 3.2 x 1.5) resized to 96^3."""
    img = T.numpy_image(T.head_field(size), spacing=(3.2, 3.2, 1.5))
    resize = vtk.vtkImageResize()
    resize.SetInputData(img)
    resize.SetResizeMethodToOutputDimensions()
    resize.SetOutputDimensions(96, 96, 96)
    if not cells:
        return resize
    p2c = vtk.vtkPointDataToCellData()
    p2c.SetInputConnection(resize.GetOutputPort())
    p2c.Update()
    return p2c


def _three_volumes():
    head = _head()
    head_prop = _prop([(0, 0.0), (500, 0.15), (1000, 0.15), (1150, 0.85)],
                      [(0, 0, 0, 0), (500, 1.0, 0.5, 0.3), (1000, 1.0, 0.5, 0.3),
                       (1150, 1.0, 1.0, 0.9)], [(0, 0.0), (90, 0.1), (100, 0.7)])
    vase = T.numpy_image(T.vase_field((48, 48, 56)), spacing=(2.0, 2.0, 2.0))
    vase_prop = _prop([(0, 0.0), (500, 1.0)],
                      [(0, 0, 0, 0), (500, 0.1, 1.0, 0.3), (1000, 0.1, 1.0, 0.3),
                       (1150, 1.0, 1.0, 0.9)], [(0, 0.0), (550, 1.0)])
    brain = T.numpy_image(T.blob_field((64, 72, 56), [((0.0, 0.0, 0.0), 0.45, 1.0),
                                                      ((0.3, -0.2, 0.1), 0.2, 0.5)],
                                       top=5022.0), spacing=(1.5, 1.5, 1.5))
    brain_prop = _prop([(0, 0.0), (5022, 0.09)],
                       [(0, 1.0, 0.3, 0.2), (2511, 0.3, 0.2, 0.9), (5022, 0.5, 0.6, 1.0)],
                       [(0, 0.0), (550, 0.5)])
    v0, v1, v2 = _volume(head_prop), _volume(vase_prop), _volume(brain_prop)
    v1.RotateX(-55.0)
    v1.SetPosition(80.0, 50.0, 130.0)
    v2.SetScale(0.8, 0.8, 0.8)
    v2.SetPosition(210.0, 200.0, -90.0)
    v2.RotateX(90.0)
    v2.RotateY(-95.0)
    v2.RotateZ(-5.0)
    return {0: (head, v0), 2: (vase, v1), 4: (brain, v2)}


def _shade_as_vtk(ports):
    """Every port's property shaded as port 0's, with its material (what VTK 9.1 applies)."""
    first = ports[min(ports)][1].GetProperty()
    for _, vol in ports.values():
        prop = vol.GetProperty()
        prop.SetShade(first.GetShade())
        prop.SetAmbient(first.GetAmbient())
        prop.SetDiffuse(first.GetDiffuse())
        prop.SetSpecular(first.GetSpecular())
        prop.SetSpecularPower(first.GetSpecularPower())
    return ports


def _window(size, renderers):
    win = vtk.vtkRenderWindow()
    win.SetSize(*size)
    win.SetMultiSamples(0)
    win.OffScreenRenderingOn()
    for r in renderers:
        win.AddRenderer(r)
    return win


def _camera(ren, focal, position, up):
    cam = ren.GetActiveCamera()
    cam.SetFocalPoint(*focal)
    cam.SetPosition(*position)
    cam.SetViewUp(*up)


class Port:
    """One port's scene: a window, a vtkMultiVolume, its ports, and how frames are taken."""

    def __init__(self, ports, window, multivolume, frames=None, fine=None):
        self.ports, self.window, self.multivolume = ports, window, multivolume
        self.frames = frames or (lambda mapper: [self.frame()])
        self.fine = fine

    def frame(self):
        self.window.Render()
        return R.grab_rgb(self.window)

    def render(self, mapper):
        for port in sorted(self.ports):
            T.connect(mapper, self.multivolume, port, *self.ports[port])
        self.multivolume.SetMapper(mapper)
        return self.frames(mapper)


def _finest_spacing(ports):
    out = []
    for src, vol in ports.values():
        if isinstance(src, vtk.vtkAlgorithm):
            src.Update()
            src = src.GetOutputDataObject(0)
        out.append(min(src.GetSpacing()))
    return min(out)


def scene_overlapping(size):
    ports = _three_volumes()
    ren = vtk.vtkRenderer()
    ren.SetBackground(1.0, 1.0, 1.0)
    cone_src = vtk.vtkConeSource()
    cone_src.SetRadius(30.0)
    cone_src.SetHeight(50.0)
    cone_src.SetResolution(40)
    cone_mapper = vtk.vtkPolyDataMapper()
    cone_mapper.SetInputConnection(cone_src.GetOutputPort())
    cone = vtk.vtkActor()
    cone.SetMapper(cone_mapper)
    cone.RotateX(35.0)
    cone.RotateY(-245.0)
    cone.SetPosition(160.0, 90.0, -30.0)
    axes = vtk.vtkAxesActor()
    axes.SetTotalLength(100.0, 100.0, 100.0)
    axes.SetNormalizedTipLength(0.1, 0.1, 0.1)
    axes.SetNormalizedShaftLength(1.0, 1.0, 1.0)
    axes.AxisLabelsOff()
    axes.SetConeRadius(0.5)
    ren.AddActor(axes)
    ren.AddActor(cone)
    mv = vtk.vtkMultiVolume()
    ports[0][1].GetProperty().ShadeOn()
    _shade_as_vtk(ports)
    ren.AddVolume(mv)
    _camera(ren, (41.9596, -17.9662, 78.5903), (373.891, 619.954, -53.5932),
            (-0.0358384, -0.184856, -0.982112))
    return Port(ports, _window((size, size), [ren]), mv)


def scene_addremove(size):
    ports = _shade_as_vtk(_three_volumes())
    ren = vtk.vtkRenderer()
    ren.SetBackground(0.0, 0.0, 0.0)
    _camera(ren, (41.9596, -17.9662, 78.5903), (373.891, 619.954, -53.5932),
            (-0.0358384, -0.184856, -0.982112))
    win = _window((size, size), [ren])
    win.Render()  # as the original: the window first renders empty
    mv = vtk.vtkMultiVolume()
    port = Port({}, win, mv)

    def frames(mapper):
        for p in (4, 0, 2):
            T.connect(mapper, mv, p, *ports[p])
        mv.SetMapper(mapper)
        ren.AddVolume(mv)
        out = [port.frame()]
        mapper.RemoveInputConnection(4, 0)
        mv.RemoveVolume(4)
        out.append(port.frame())
        mapper.RemoveInputConnection(2, 0)
        mv.RemoveVolume(2)
        out.append(port.frame())
        T.connect(mapper, mv, 4, *ports[4])
        out.append(port.frame())
        ren.RemoveVolume(mv)
        return out
    port.frames = frames
    port.fine = _finest_spacing(ports)
    return port


def _tooth():
    path = T.data_dir() / "tooth.mha"
    if not path.exists():
        T.skip("%s not found (set PREINTEGRATION_DATA_DIR to a folder with tooth.mha)" % path)
    reader = vtk.vtkMetaImageReader()
    reader.SetFileName(str(path))
    reader.Update()
    return reader


def scene_celldata(size):
    head = _head(cells=True)
    head_prop = _prop([(0, 0.0), (500, 0.15), (1000, 0.15), (1150, 0.85)],
                      [(0, 0, 0, 0), (500, 0.1, 0.6, 0.3), (1000, 0.1, 0.6, 0.3),
                       (1150, 1.0, 1.0, 0.9)], [(0, 0.0), (90, 0.07), (100, 0.7)])
    tooth = _tooth()
    lo, hi = tooth.GetOutput().GetScalarRange()
    tooth_prop = _prop([(lo, 0.0), (lo + 0.35 * (hi - lo), 0.0), (lo + 0.45 * (hi - lo), 0.06),
                        (hi, 0.15)],
                       [(lo, 0.8, 0.6, 0.4), (lo + 0.5 * (hi - lo), 0.9, 0.8, 0.6), (hi, 1, 1, 1)],
                       [(0, 1.0), (1, 1.0)])  # VTK 9.1 draws nothing unless all or none have one
    v0, v1 = _volume(head_prop), _volume(tooth_prop)
    v1.RotateX(180.0)
    v1.RotateZ(90.0)
    v1.SetScale(1.8, 1.8, 1.8)
    v1.SetPosition(175.0, 190.0, 210.0)
    mv = vtk.vtkMultiVolume()
    left, right = vtk.vtkRenderer(), vtk.vtkRenderer()
    for ren, vp in ((left, (0.0, 0.0, 0.5, 1.0)), (right, (0.5, 0.0, 1.0, 1.0))):
        ren.SetBackground(1.0, 1.0, 1.0)
        ren.SetViewport(*vp)
        ren.AddVolume(mv)
    axes = vtk.vtkAxesActor()
    axes.SetTotalLength(100.0, 100.0, 100.0)
    axes.AxisLabelsOff()
    left.AddActor(axes)
    _camera(left, (85.7721, 88.4044, 33.8576), (-173.392, 611.09, -102.892),
            (0.130638, -0.194997, -0.972065))
    _camera(right, (97.8834, 78.0104, 31.3285), (99.8672, 68.0964, 91.3188),
            (-0.00395866, 0.986589, 0.163175))
    ports = _shade_as_vtk({0: (head, v0), 3: (tooth, v1)})
    return Port(ports, _window((2 * size, size), [left, right]), mv)


def scene_clipping(size):
    srcs = []
    for ext in ((-50, 50, -50, 0, -50, 50), (-50, 50, 0, 50, -50, 50)):
        rt = vtk.vtkRTAnalyticSource()
        rt.SetWholeExtent(*ext)
        info = vtk.vtkImageChangeInformation()
        info.SetInputConnection(rt.GetOutputPort())
        info.SetOutputSpacing(2.0, 2.0, 2.0)
        info.Update()
        srcs.append(info)
    p1 = _prop([(220, 1.0), (190, 0.6), (150, 0.2)],
               [(220, 0, 1, 0), (140, 0, 1, 1), (80, 1, 1, 0)], [(0, 0.0), (25, 1.0)], True)
    p2 = _prop([(220, 1.0), (150, 0.2), (190, 0.6)],
               [(220, 0, 1, 0), (140, 0, 1, 1), (80, 1, 0, 1)], [(0, 0.0), (25, 1.0), (50, 0.0)],
               True)
    v1, v2 = _volume(p1), _volume(p2)
    v1.RotateX(-75.0)
    ren = vtk.vtkRenderer()
    ren.SetBackground(0.0, 0.0, 0.0)
    mv = vtk.vtkMultiVolume()
    ren.AddVolume(mv)
    ren.GetActiveCamera().SetPosition(-1000, 0, 0)
    port = Port(_shade_as_vtk({0: (srcs[0], v1), 2: (srcs[1], v2)}), _window((size, size), [ren]), mv)
    plane = vtk.vtkPlane()
    plane.SetOrigin(0.0, 0.0, 0.0)
    plane.SetNormal(0.0, 1.0, 0.0)
    base = port.render

    def render(mapper):
        mapper.AddClippingPlane(plane)
        return base(mapper)
    port.render = render
    return port


SCENES = {"overlapping": scene_overlapping, "addremove": scene_addremove,
          "celldata": scene_celldata, "clipping": scene_clipping}


def _planes(mapper):
    """The mapper's clipping planes as (origin, normal) world planes."""
    c = mapper.GetClippingPlanes()
    return [(c.GetItem(i).GetOrigin(), c.GetItem(i).GetNormal())
            for i in range(c.GetNumberOfItems() if c else 0)]


def reference_frame(port, mapper):
    """The float64 reference of the frame just drawn (multivolume_reference: the ports
    connected now, each lit and with its gradient opacity as one volume, the clipping
    planes), over the geometry and background drawn without the volumes (their depth
    ends the rays), renderer by renderer (each its viewport and camera)."""
    win, mv = port.window, port.multivolume
    rens = [win.GetRenderers().GetItemAsObject(i)
            for i in range(win.GetRenderers().GetNumberOfItems())]
    inputs = [(img, vol) for _, img, vol in MV.inputs_from_multivolume(mv, mapper)]
    mv.VisibilityOff()
    win.Render()
    rgb, z = R.grab_rgb(win), R.grab_zbuffer(win)
    mv.VisibilityOn()
    width, height = win.GetSize()
    out = rgb.astype(float) / 255.0
    for ren in rens:
        x0, y0, x1, y1 = ren.GetViewport()
        c0, c1 = int(round(x0 * width)), int(round(x1 * width))
        r0, r1 = int(round((1 - y1) * height)), int(round((1 - y0) * height))
        out[r0:r1, c0:c1] = MV.render_multivolume_reference(
            ren, inputs, size=(c1 - c0, r1 - r0), background=rgb[r0:r1, c0:c1],
            zbuffer=z[r0:r1, c0:c1], clip_planes=_planes(mapper))
    return R.to_uint8(out)


def run_port(args):
    port = SCENES[args.case](args.size)
    fine = port.fine or _finest_spacing(port.ports)
    vtk_frames = port.render(T.vtk_fine_mapper(0.2 * fine))
    port.multivolume.VisibilityOff()
    empty = port.frame()  # the geometry and background alone
    # A new scene for the mapper under test (no state shared with the first), and the
    # reference of each of its frames, taken right after it.
    port = SCENES[args.case](args.size)
    mapper = T.make_mapper(T.mapper_class("ours") if args.mapper == "ours"
                           else vtk.vtkGPUVolumeRayCastMapper)
    refs = []
    draw = port.frame

    def frame():
        img = draw()
        refs.append(reference_frame(port, mapper))
        return img
    port.frame = frame
    frames = port.render(mapper)
    fails = []
    for i, (a, ref, b) in enumerate(zip(frames, refs, vtk_frames)):
        p, q = R.psnr(a, ref), R.psnr(b, ref)
        print("%s frame %d: %s vs the float64 reference %.2f dB (limit %.0f; SSIM %.4f); "
              "vs VTK's ray caster d=%g %.2f dB, which is %.2f dB from the reference"
              % (args.case, i, args.mapper, p, LIMIT, R.ssim(a, ref), 0.2 * fine,
                 R.psnr(a, b), q))
        if args.save:
            out = os.environ.get("PREINTEGRATION_TEMP_DIR", ".")
            os.makedirs(out, exist_ok=True)
            R.save_png(np.concatenate([a, ref, b], axis=1),
                       os.path.join(out, "MultiVolumePorts_%s_%d.png" % (args.case, i)))
        for name, img in (("the reference", ref), ("ours" if args.mapper == "ours" else "VTK's",
                                                   a)):
            if empty.shape == img.shape and not R.psnr(img, empty) < 35.0:
                fails.append("frame %d: %s shows no volume" % (i, name))
        if args.mapper == "ours" and not p >= LIMIT:
            fails.append("frame %d: %.2f dB < %.0f" % (i, p, LIMIT))
    if not len(frames) == len(refs) == len(vtk_frames):
        fails.append("%d frames, %d references, VTK %d" % (len(frames), len(refs), len(vtk_frames)))
    return fails


def _bad_scene(size, kind):
    img = R.phantom_volume((48, 48, 48), dtype="float32")
    prop = R.phantom_smooth_property(img)
    v0 = _volume(prop)
    ports = {0: (img, v0)}
    if kind == "no-data":
        ports[1] = (vtk.vtkImageData(), _volume(R.phantom_smooth_property(img)))
    elif kind == "components":
        two = vtk.vtkImageData()
        two.SetDimensions(16, 16, 16)
        two.AllocateScalars(vtk.VTK_FLOAT, 2)
        two.GetPointData().GetScalars().Fill(100.0)
        ports[1] = (two, _volume(R.phantom_smooth_property(img)))
    elif kind == "no-property":
        small = R.phantom_volume((32, 32, 32), dtype="float32", origin=(20.0, 20.0, 20.0))
        bare = vtk.vtkVolume()
        bare.SetProperty(None)
        ports[1] = (small, bare)
    return T.make_multi_scene(ports, size=(size, size), zoom=1.5), ports


def run_bad(args):
    """A clear error, no crash, and nothing drawn wrong: background, or the good port."""
    sc, ports = _bad_scene(args.size, args.case)
    mapper = T.make_mapper(T.mapper_class(args.mapper))
    msgs = T.Messages(mapper, sc.multivolume)
    T.set_mapper(sc, mapper)
    if args.case == "no-volume":
        mapper.SetInputDataObject(2, ports[0][0])  # data on port 2, no vtkVolume there
    frame, _ = T.render(sc)
    frame2, _ = T.render(sc)  # a second frame: still no crash, same answer
    kept = ports if args.case == "no-property" else {0: ports[0]}
    good = T.make_multi_scene(kept, size=(args.size, args.size), zoom=1.5)
    good_frame, _ = T.render(good, T.vtk_fine_mapper(0.1))
    bg = np.zeros_like(frame)
    ok_frame = R.psnr(frame, good_frame) >= LIMIT or R.psnr(frame, bg) == float("inf")
    print("%s: errors %r; frame vs the good port alone %.2f dB, max level %d"
          % (args.case, msgs.errors, R.psnr(frame, good_frame), int(frame.max())))
    fails = []
    if args.case == "no-property" and not msgs.errors:
        if not R.psnr(frame, good_frame) >= LIMIT:
            fails.append("no error, and not VTK's picture with the default property")
    elif not msgs.errors:
        fails.append("no error reported")
    elif not any(w in " ".join(msgs.errors).lower() for w in ("port", "input", "component",
                                                             "volume")):
        fails.append("the error does not say what is wrong: %r" % msgs.errors[0])
    if not ok_frame:
        fails.append("the frame is neither the background nor the good port's picture")
    if not np.array_equal(frame, frame2):
        fails.append("the second frame differs")
    return fails


BAD = ("no-data", "components", "no-volume", "no-property")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("case", choices=sorted(SCENES) + list(BAD))
    ap.add_argument("--mapper", choices=("ours", "vtk"), default="ours")
    ap.add_argument("--size", type=int, default=128)
    ap.add_argument("--save", action="store_true")
    args = ap.parse_args(argv)
    if args.case in BAD and args.mapper == "vtk":
        # VTK 9.1's own mapper is no yardstick here: it crashes on no-volume (SIGSEGV).
        sys.exit("the bad-input cases test our mapper only")
    if args.mapper == "ours":
        T.require_ours()
    fails = run_bad(args) if args.case in BAD else run_port(args)
    if fails:
        sys.exit("FAILED: " + "; ".join(fails))
    print("ok")


if __name__ == "__main__":
    main()
