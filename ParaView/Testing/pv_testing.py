"""Helpers of the ParaView tests, VTK 9.1 side (the build's preintegration package).

A ParaView test is a script run by the VTK 9.1 build's Python: it writes the scene (a
.vti volume and a JSON config), runs ParaView through ParaView/pv-run (pvbatch, mpirun,
pvserver, pvpython, paraview) on pv_render.py, and checks ParaView's PNGs and JSON
against the float64 reference or vtkPreIntegrationTable of this build. The two VTKs
(9.1 here, ParaView's 9.2) never share a process.

Skips (exit 77, with the reason) where the plugin was not built: make paraview-plugin
writes <plugin build>/SKIPPED when ParaView cannot be installed on the machine.
"""
import json
import os
import shutil
import subprocess
import sys
import time

import vtk

from preintegration import reference as R

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
PV_RUN = os.path.join(REPO, "ParaView", "pv-run")
PV_RENDER = os.path.join(HERE, "pv_render.py")
SKIP = 77


def check(ok, what):
    print("%s: %s" % ("ok" if ok else "FAILED", what), flush=True)
    if not ok:
        sys.exit(1)


def skip(reason):
    print("SKIP: " + reason, flush=True)
    sys.exit(SKIP)


def pv_build():
    return os.environ.get("PREINTEGRATION_PV_BUILD") or os.path.join(REPO, "build", "paraview")


def require_plugin():
    """Exits 77 with the reason when the plugin is not there to test."""
    build = pv_build()
    reason = os.path.join(build, "SKIPPED")
    if os.path.exists(reason):
        with open(reason) as f:
            skip("ParaView could not be set up on this machine: " + f.read().strip())
    plugin = os.path.join(build, "lib", "paraview-5.11", "plugins", "PreIntegrationPV",
                          "PreIntegrationPV.so")
    if not os.path.exists(plugin):
        skip("the ParaView plugin is not built (%s missing): run 'make paraview-plugin'" % plugin)
    return plugin


def temp_dir(name):
    root = os.environ.get("PREINTEGRATION_TEMP_DIR") or os.path.join(REPO, "build", "Testing",
                                                                      "Temporary")
    d = os.path.join(root, "ParaView", name)
    shutil.rmtree(d, ignore_errors=True)
    os.makedirs(d)
    return d


def pv_run(args, timeout=400, env=None):
    """Runs ParaView/pv-run ARGS; fails the test (with the output) unless it exits 0."""
    e = dict(os.environ)
    e["PREINTEGRATION_PV_BUILD"] = pv_build()
    e.pop("PYTHONPATH", None)  # the 9.1 package must not reach ParaView's Python
    e.update(env or {})
    t0 = time.perf_counter()
    p = subprocess.run([PV_RUN] + list(args), env=e, stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, text=True, timeout=timeout)
    dt = time.perf_counter() - t0
    if p.returncode != 0:
        print(p.stdout[-6000:])
    check(p.returncode == 0, "%s (%.1f s)" % (" ".join(args[:4]), dt))
    return p.stdout, dt


def mpirun(np_):
    return ["mpirun", "-np", str(np_)]


def render(cfg, directory, name, np_=None, env=None, launcher=None):
    """pv_render.py on cfg with pvbatch (np_ ranks when given); returns its results."""
    cfg = dict(cfg, output=os.path.join(directory, name))
    path = os.path.join(directory, name + "-config.json")
    with open(path, "w") as f:
        json.dump(cfg, f)
    cmd = (launcher or ((mpirun(np_) if np_ else []) + ["pvbatch"])) + [PV_RENDER, path]
    _, dt = pv_run(cmd, env=env)
    with open(cfg["output"] + ".json") as f:
        results = json.load(f)
    results["seconds"] = dt
    return results


def write_volume(image, path):
    w = vtk.vtkXMLImageDataWriter()
    w.SetFileName(path)
    w.SetInputData(image)
    check(w.Write() == 1, "wrote " + os.path.basename(path))


def hot_corner(image, value=255):
    """Sets voxel (0, 0, 0) to value, above the rest: only the rank whose piece holds that
    corner sees the dataset's maximum, so a table built over a piece's own range (no
    reduction over the ranks) differs between ranks. Outside the transfer functions'
    last node, it draws (almost) nothing."""
    scalars = image.GetPointData().GetScalars()
    check(max(scalars.GetRange()) < value, "the corner value %g is the maximum" % value)
    scalars.SetTuple1(0, value)
    scalars.Modified()
    return image


def tf_config(prop):
    """The property's component-0 transfer functions as pv_render.py's config keys."""
    ctf, otf = prop.GetRGBTransferFunction(0), prop.GetScalarOpacity(0)
    c, o = [], []
    for i in range(ctf.GetSize()):
        v = [0.0] * 6
        ctf.GetNodeValue(i, v)
        check(v[4] == 0.5 and v[5] == 0.0, "colour node %d has default midpoint/sharpness" % i)
        c += v[:4]
    for i in range(otf.GetSize()):
        v = [0.0] * 4
        otf.GetNodeValue(i, v)
        check(v[2] == 0.5 and v[3] == 0.0, "opacity node %d has default midpoint/sharpness" % i)
        o += v[:2]
    return {"ctf": c, "opacity": o, "unit_distance": prop.GetScalarOpacityUnitDistance(0)}


read_png = R.read_png  # RGB uint8, row 0 at the top (as the reference)


def reference(image, prop, cam, mapper=None):
    """The float64 reference of image/prop seen by the camera ParaView read back (with
    mapper, a volume mapper of this build's VTK: its rendering instead)."""
    w, h = cam["size"]
    win = vtk.vtkRenderWindow()
    win.SetOffScreenRendering(1)
    win.SetSize(w, h)
    ren = vtk.vtkRenderer()
    ren.SetBackground(0, 0, 0)
    win.AddRenderer(ren)
    c = ren.GetActiveCamera()
    c.SetPosition(cam["position"])
    c.SetFocalPoint(cam["focal_point"])
    c.SetViewUp(cam["view_up"])
    c.SetViewAngle(cam["view_angle"])
    c.SetParallelProjection(cam["parallel"])
    c.SetParallelScale(cam["parallel_scale"])
    c.SetClippingRange(cam["clipping_range"])
    volume = vtk.vtkVolume()
    volume.SetProperty(prop)
    if mapper is not None:
        mapper.SetInputData(image)
        volume.SetMapper(mapper)
        ren.AddVolume(volume)
        win.Render()
        return R.grab_rgb(win)
    rgb = R.render_reference(ren, volume=volume, image=image, prop=prop, size=(w, h))
    return R.to_uint8(rgb)


def psnr(a, b):
    return R.psnr(a, b)
