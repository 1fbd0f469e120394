"""Where the failing vtkMultiVolume tests lose their dB (docs/mapper.md "Intersecting volumes").

usage: multivolume_diagnosis.py quality SCENE [SCENE ...]   (TestMultiVolumeQuality's)
       multivolume_diagnosis.py ports                       (TestMultiVolumePorts' volumes)
       multivolume_diagnosis.py reference CASE [CASE ...]   (overlapping, clipping, celldata)
       multivolume_diagnosis.py converge [CASE ...]         (TestMultiVolumePorts' scenes)

quality: for each port of the scene alone (on port 0: drawn by the single-volume path)
and for the whole scene, sharp functions, our mapper at 1, 2 and 4 samples per voxel and
the CPU emulation of ideal slicing (slicing_emulation.py: the scalar exactly linear
between samples d apart, each slab integrated exactly) at 1 and 2, all against the float64
reference: whether the multi-volume piece adds error to what one volume reaches, and
whether any implementation of the method reaches 40 dB at that sampling.

ports: each volume of TestMultiVolumePorts' three-volume scene with its gradient opacity,
unshaded, drawn alone by VTK's vtkGPUVolumeRayCastMapper as a plain vtkVolume (d a fifth
of a voxel) and as port 0 of a vtkMultiVolume beside a transparent port 1 on the same grid
(so that the multi-volume path draws it), and ours the same two ways at its defaults.

reference: the port scenes with shading, gradient opacity, geometry and clipping planes
off (what the float64 reference integrates): ours and VTK (d = 1/10 voxel) against it,
and VTK against the reference with every point-data port's box grown by half a voxel.

converge: each frame of the port scenes as the test renders them, VTK at 1/5 voxel against
VTK at 1/10 (is the yardstick converged?) and ours at its defaults against both.
"""
import argparse
import os
import sys
import types

import numpy as np
import vtk

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "Python"))

import multivolume_reference as MR  # noqa: E402
import multivolume_testing as T  # noqa: E402
import preint_reference as R  # noqa: E402


def _transparent_twin(vol, gradient_opacity=False):
    """A vtkVolume with vol's matrix and an opacity of 0 everywhere."""
    prop = vtk.vtkVolumeProperty()
    otf = vtk.vtkPiecewiseFunction()
    otf.AddPoint(0.0, 0.0)  # within the scalars' range (VTK 9.1 draws nothing with +-1e9)
    otf.AddPoint(1000.0, 0.0)
    prop.SetScalarOpacity(otf)
    if gradient_opacity:  # VTK 9.1 draws nothing when only some ports have one
        g = vtk.vtkPiecewiseFunction()
        g.AddPoint(0.0, 1.0)
        g.AddPoint(1e6, 1.0)
        prop.SetGradientOpacity(g)
    twin = vtk.vtkVolume()
    twin.SetProperty(prop)
    twin.SetUserMatrix(vol.GetMatrix())
    return twin


def quality(names):
    import TestMultiVolumeQuality as Q
    import slicing_emulation as E
    ours = T.mapper_class("ours")
    for name in names:
        sc, voxel = Q.SCENES[name]("sharp", 128)
        parts = [("all", sc)]
        for k in sorted(sc.ports):
            s2 = T.make_multi_scene({0: sc.ports[k]}, sc.size)
            s2.renderer.SetActiveCamera(sc.renderer.GetActiveCamera())
            parts.append(("port %d alone" % k, s2))
        for label, s in parts:
            ref = T.reference(s)
            row = ["%s %-12s" % (name, label)]
            for spv in (1, 2, 4):
                img, _ = T.render(s, T.make_mapper(ours, voxel / spv))
                row.append("ours %d/voxel %.2f" % (spv, R.psnr(img, ref)))
            if label != "all":
                img, vol = s.ports[0]
                fake = types.SimpleNamespace(renderer=s.renderer, volume=vol, image=img,
                                             size=s.size)
                for spv in (1, 2):
                    em = R.to_uint8(E.emulate(fake, voxel / spv))
                    row.append("ideal %d/voxel %.2f" % (spv, R.psnr(em, ref)))
            print(" | ".join(row), flush=True)


def _single_volume_frame(src, vol, mapper, multi):
    import TestMultiVolumePorts as P
    ren = vtk.vtkRenderer()
    P._camera(ren, (41.9596, -17.9662, 78.5903), (373.891, 619.954, -53.5932),
              (-0.0358384, -0.184856, -0.982112))
    win = P._window((128, 128), [ren])
    win.Render()
    if multi:
        mv = vtk.vtkMultiVolume()
        T.connect(mapper, mv, 0, src, vol)
        T.connect(mapper, mv, 1, src, _transparent_twin(vol, True))
        mv.SetMapper(mapper)
        ren.AddVolume(mv)
    else:
        mapper.SetInputConnection(src.GetOutputPort()) if isinstance(
            src, vtk.vtkAlgorithm) else mapper.SetInputData(src)
        vol.SetMapper(mapper)
        ren.AddVolume(vol)
    win.Render()
    return R.grab_rgb(win)


def ports():
    import TestMultiVolumePorts as P
    fine = 0.2 * P._finest_spacing(P._three_volumes())
    ours = T.mapper_class("ours")
    for port in (0, 2, 4):
        frames = {}
        for who, cls, d in (("vtk", vtk.vtkGPUVolumeRayCastMapper, fine), ("ours", ours, None)):
            for multi in (False, True):
                src, vol = P._three_volumes()[port]
                frames[who, multi] = _single_volume_frame(src, vol, T.make_mapper(cls, d), multi)
        plain = frames["vtk", False]
        empty = " (VTK's port frame is empty)" if frames["vtk", True].max() == 0 else ""
        print("volume of port %d: against VTK's plain vtkVolume: VTK as a port %.2f, ours as a "
              "port %.2f, ours plain %.2f; ours vs VTK, both as ports %.2f%s" % (
                  port, R.psnr(frames["vtk", True], plain), R.psnr(frames["ours", True], plain),
                  R.psnr(frames["ours", False], plain),
                  R.psnr(frames["ours", True], frames["vtk", True]), empty), flush=True)


def reference(cases):
    import TestMultiVolumePorts as P

    def build(case):
        port = P.SCENES[case](128)
        port.render = P.Port.render.__get__(port)  # no clipping plane
        rens = list(port.window.GetRenderers())  # side by side, equal widths (celldata: 2)
        for ren in rens:
            ren.RemoveAllViewProps()  # no geometry
            ren.AddVolume(port.multivolume)
        for _, vol in port.ports.values():
            vol.GetProperty().ShadeOff()
            vol.GetProperty().DisableGradientOpacityOn()
        return port, rens

    def references(rens, inputs, size):
        w = size[0] // len(rens)
        return np.concatenate([MR.render_multivolume_reference(r, inputs, size=(w, size[1]))
                               for r in rens], axis=1)

    for case in cases:
        port, rens = build(case)
        fine = P._finest_spacing(port.ports)
        vtk_frame = port.render(T.vtk_fine_mapper(0.1 * fine))[0]
        inputs = [MR.VolumeInput(src.GetOutputDataObject(0) if isinstance(
            src, vtk.vtkAlgorithm) else src, vol) for _, (src, vol) in sorted(port.ports.items())]
        ref = references(rens, inputs, port.window.GetSize())
        for inp in inputs:
            if not inp.cells:
                e = inp.ext
                inp.ext = (e[0] - 0.5, e[1] + 0.5, e[2] - 0.5, e[3] + 0.5, e[4] - 0.5, e[5] + 0.5)
        grown = references(rens, inputs, port.window.GetSize())
        port, _ = build(case)
        ours = port.render(T.make_mapper(T.mapper_class("ours")))[0]
        print("%s, plain: ours vs reference %.2f, VTK vs reference %.2f, VTK vs the reference "
              "with boxes grown by half a voxel %.2f, ours vs VTK %.2f" % (
                  case, R.psnr(ours, ref), R.psnr(vtk_frame, ref), R.psnr(vtk_frame, grown),
                  R.psnr(ours, vtk_frame)), flush=True)


def converge(cases):
    import TestMultiVolumePorts as P
    ours = T.mapper_class("ours")
    for case in cases:
        port = P.SCENES[case](128)
        fine = port.fine or P._finest_spacing(port.ports)
        v5 = P.SCENES[case](128).render(T.vtk_fine_mapper(0.2 * fine))
        v10 = P.SCENES[case](128).render(T.vtk_fine_mapper(0.1 * fine))
        mine = P.SCENES[case](128).render(T.make_mapper(ours))
        for i, (a, b, c) in enumerate(zip(v5, v10, mine)):
            print("%s frame %d: VTK 1/5 vs 1/10 voxel %.2f; ours vs VTK 1/5 %.2f, vs 1/10 %.2f"
                  % (case, i, R.psnr(a, b), R.psnr(c, a), R.psnr(c, b)), flush=True)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("what", choices=("quality", "ports", "reference", "converge"))
    ap.add_argument("names", nargs="*")
    args = ap.parse_args(argv)
    T.require_ours()
    if args.what == "quality":
        quality(args.names or ["overlay", "parallel", "inside", "disjoint", "channels"])
    elif args.what == "ports":
        ports()
    elif args.what == "converge":
        converge(args.names or ["overlapping", "addremove", "celldata", "clipping"])
    else:
        reference(args.names or ["overlapping", "clipping", "celldata"])


if __name__ == "__main__":
    main()
