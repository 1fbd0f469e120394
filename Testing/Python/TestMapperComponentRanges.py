"""vtkPreIntegrationComponentRanges: per-component ranges replacing the data's.

A renderer that draws a volume in pieces (ParaView in parallel) gives every piece the
whole dataset's component ranges (mapper.GetComponentRanges().SetRange). Here a dependent
LA and an 8-bit RGBA volume A have one corner voxel below the rest's range in the
opacity component (and in LA's colour component), invisible: opacity 0 below the
function's first node, and every value between it and its neighbours below that node
too. B is A with the corner set to its neighbour's value, so B's data ranges are the
narrower ones a piece without the corner sees. Asserts: A with its own ranges set equals
A (0 difference); B with A's ranges set equals A (>= 60 dB: the same normalisation and
tables); B with its own ranges differs from A: for RGBA8 by far (< 45 dB: VTK's rule looks
the raw alpha up at lo + a (hi - lo), so the range moves the opacity), for LA only by the
tables' and texture's sampling (not identical, above 80 dB: the functions are in data
units);
RemoveAllRanges gives the data's again; a range not finite or inverted is not set.
"""
import numpy as np
import vtk
from vtk.util import numpy_support

from preintegration import reference as R
from preintegration import vtkPreIntegratedVolumeMapper as Mapper


def check(ok, what):
    print("%s: %s" % ("ok" if ok else "FAILED", what), flush=True)
    if not ok:
        raise SystemExit(1)


phantom = R.phantom_volume((48, 48, 48))
s = numpy_support.vtk_to_numpy(phantom.GetPointData().GetScalars()).astype(np.float64)
t = s / 255.0


def image_of(values):
    img = vtk.vtkImageData()
    img.CopyStructure(phantom)
    arr = numpy_support.numpy_to_vtk(np.ascontiguousarray(values), deep=1)
    arr.SetName("channels")
    img.GetPointData().SetScalars(arr)
    return img


def prop_over(crange, orange):
    base = R.phantom_smooth_property(phantom)
    prop = vtk.vtkVolumeProperty()
    otf, ctf = vtk.vtkPiecewiseFunction(), vtk.vtkColorTransferFunction()
    node = [0.0] * 6
    for i in range(base.GetRGBTransferFunction(0).GetSize()):
        base.GetRGBTransferFunction(0).GetNodeValue(i, node)
        ctf.AddRGBPoint(crange[0] + (crange[1] - crange[0]) * node[0] / 255.0, *node[1:4])
    node = [0.0] * 4
    for i in range(base.GetScalarOpacity(0).GetSize()):
        base.GetScalarOpacity(0).GetNodeValue(i, node)
        otf.AddPoint(orange[0] + (orange[1] - orange[0]) * node[0] / 255.0, node[1])
    check(otf.GetValue(orange[0]) == 0.0, "the opacity is 0 at the function's first node")
    prop.SetColor(ctf)
    prop.SetScalarOpacity(otf)
    prop.SetInterpolationTypeToLinear()
    prop.IndependentComponentsOff()
    return prop


def render(image, prop, ranges=None):
    win = vtk.vtkRenderWindow()
    win.SetOffScreenRendering(1)
    win.SetSize(128, 128)
    ren = vtk.vtkRenderer()
    win.AddRenderer(ren)
    mapper = Mapper()
    mapper.SetInputData(image)
    if ranges is not None:
        for k, r in enumerate(ranges):
            mapper.GetComponentRanges().SetRange(k, *r)
    volume = vtk.vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    ren.AddVolume(volume)
    ren.ResetCamera()
    ren.GetActiveCamera().Azimuth(30)
    ren.GetActiveCamera().Elevation(20)
    ren.GetActiveCamera().OrthogonalizeViewUp()
    win.Render()
    return R.grab_rgb(win), mapper


def ranges_of(values):
    return [(float(values[:, k].min()), float(values[:, k].max()))
            for k in range(values.shape[1])]


la = np.stack([s, 0.5 * s + 30.0], axis=1).astype(np.float32)
rgba = np.stack([255.0 * t, 255.0 * (1.0 - t), 255.0 * (0.5 + 0.5 * np.sin(6.0 * t)),
                 20.0 + 180.0 * t], axis=1).astype(np.uint8)
check(s[0] == s.min() and s[1] == s[0], "the phantom's corner is at its minimum")
for label, a_values, low, prop, own_limits in (
        ("LA", la, (-60.0, 0.0), prop_over((0.0, 255.0), (30.0, 157.5)), (80.0, float("inf"))),
        ("RGBA8", rgba, (None, None, None, 0), prop_over((0.0, 255.0), (20.0, 200.0)),
         (0.0, 45.0))):
    b_values = a_values.copy()
    a_values = a_values.copy()
    for k, v in enumerate(low):
        if v is not None:
            a_values[0, k] = v  # below the rest: only A's ranges hold it
    a_ranges, b_ranges = ranges_of(a_values), ranges_of(b_values)
    check(a_ranges[-1][0] < b_ranges[-1][0], "%s: A's opacity range is the wider" % label)
    a = image_of(a_values)
    b = image_of(b_values)
    ref, _ = render(a, prop)
    check(ref.max() > 60, "%s: A is drawn" % label)
    same, _ = render(a, prop, a_ranges)
    d = int(np.abs(same.astype(int) - ref.astype(int)).max())
    check(d == 0, "%s: A with its own ranges set equals A (max difference %d)" % (label, d))
    p = R.psnr(render(b, prop, a_ranges)[0], ref)
    check(p >= 60.0, "%s: B with A's ranges vs A %.2f dB (>= 60)" % (label, p))
    p = R.psnr(render(b, prop)[0], ref)
    check(own_limits[0] <= p < own_limits[1], "%s: B with its own ranges vs A %.2f dB "
          "(in [%g, %g): the ranges are the data's)" % (label, p, own_limits[0], own_limits[1]))

# The unit's own rules.
ranges = Mapper().GetComponentRanges()
check(not ranges.HasRange(0), "no range set by default")
ranges.SetRange(1, 2.0, 5.0)
r = [0.0, 0.0]
ranges.GetRange(1, r)
check(ranges.HasRange(1) and r == [2.0, 5.0], "SetRange(1, 2, 5) is held: %s" % r)
m = ranges.GetMTime()
ranges.SetRange(1, 2.0, 5.0)
check(ranges.GetMTime() == m, "the same range again does not modify")
ranges.SetRange(2, 5.0, 2.0)
ranges.SetRange(3, float("nan"), 1.0)
check(not ranges.HasRange(2) and not ranges.HasRange(3), "inverted or NaN ranges are not set")
ranges.RemoveAllRanges()
check(not ranges.HasRange(1), "RemoveAllRanges gives the data's ranges again")
