"""The pvbatch side shared by the ParaView benchmarks (pv_scale_render.py,
pv_timeseries_render.py): a source shown in a render view as the benchmarks see it, and a
timed frame.
"""
import time

import pv_render

from paraview import simple as S  # noqa: E402
from vtkmodules.vtkCommonCore import vtkUnsignedCharArray  # noqa: E402


def show(src, cfg, representation=None):
    """src in the active render view: cfg's size and transfer functions (pv_render.py's
    keys) on cfg's point array, no FXAA, black background, no axes, the camera reset and
    turned 30 degrees in azimuth and 20 in elevation. Returns (view, display, camera,
    frame), frame() timing Render() and a one-pixel read-back (which waits for llvmpipe
    to finish the frame)."""
    view = S.GetActiveViewOrCreate("RenderView")
    view.ViewSize = cfg["size"]
    view.OrientationAxesVisibility = 0
    view.UseFXAA = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [0.0, 0.0, 0.0]
    display = S.Show(src, view)
    S.ColorBy(display, ("POINTS", cfg["array"]))
    lut, pwf = pv_render._transfer_functions(cfg, cfg["array"])
    if representation:
        display.SetRepresentationType(representation)
    display.LookupTable = lut
    display.ScalarOpacityFunction = pwf
    view.ResetCamera(False)
    cam = view.GetActiveCamera()
    cam.Azimuth(30)
    cam.Elevation(20)
    cam.OrthogonalizeViewUp()
    window = view.GetRenderWindow()
    pixel = vtkUnsignedCharArray()

    def frame():
        t0 = time.perf_counter()
        S.Render(view)
        window.GetPixelData(0, 0, 0, 0, 0, pixel, 0)
        return time.perf_counter() - t0
    return view, display, cam, frame
