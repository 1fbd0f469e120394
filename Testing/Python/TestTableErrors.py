"""Bad input from Python: an ErrorEvent naming the problem, an empty output, no crash."""
import math
import sys

import vtk

from preintegration import vtkPreIntegrationTable


def good_property():
    otf = vtk.vtkPiecewiseFunction()
    otf.AddPoint(0, 0.0)
    otf.AddPoint(255, 0.5)
    ctf = vtk.vtkColorTransferFunction()
    ctf.AddRGBPoint(0, 1, 1, 1)
    prop = vtk.vtkVolumeProperty()
    prop.SetScalarOpacity(otf)
    prop.SetColor(ctf)
    return prop


def volume(kind, values):
    img = vtk.vtkImageData()
    img.SetDimensions(2, 2, 1)
    img.AllocateScalars(kind, 1)
    s = img.GetPointData().GetScalars()
    for i in range(4):
        s.SetComponent(i, 0, values[i % len(values)])
    return img


def no_scalars():
    img = vtk.vtkImageData()
    img.SetDimensions(2, 2, 2)
    return img


CASES = [
    ("no property", "No volume property", lambda t: t.SetVolumeProperty(None)),
    ("empty opacity", "scalar opacity transfer function has no points",
     lambda t: t.GetVolumeProperty().SetScalarOpacity(vtk.vtkPiecewiseFunction())),
    ("empty colour", "color transfer function has no points",
     lambda t: t.GetVolumeProperty().SetColor(vtk.vtkColorTransferFunction())),
    ("empty gray", "gray transfer function has no points",
     lambda t: t.GetVolumeProperty().SetColor(vtk.vtkPiecewiseFunction())),
    ("unit distance -1", "ScalarOpacityUnitDistance",
     lambda t: t.GetVolumeProperty().SetScalarOpacityUnitDistance(-1.0)),
    ("N = 1", "out of range", lambda t: t.SetTableSize(1)),
    ("N = 10000", "out of range", lambda t: t.SetTableSize(10000)),
    ("d = 0", "SampleDistance", lambda t: t.SetSampleDistance(0.0)),
    ("d = NaN", "SampleDistance", lambda t: t.SetSampleDistance(math.nan)),
    ("lo = hi", "need lo < hi", lambda t: t.SetScalarRange(3, 3)),
    ("lo > hi", "need lo < hi", lambda t: t.SetScalarRange(3, 1)),
    ("range -inf", "not finite", lambda t: t.SetScalarRange(-math.inf, 1)),
    ("input without scalars", "no point scalars", lambda t: t.SetInputData(no_scalars())),
    ("input all NaN", "no finite values",
     lambda t: t.SetInputData(volume(vtk.VTK_FLOAT, [math.nan]))),
    ("input with inf", "not finite",
     lambda t: t.SetInputData(volume(vtk.VTK_DOUBLE, [0.0, math.inf]))),
]

failures = []
for name, expected, breaker in CASES:
    table = vtkPreIntegrationTable()
    table.SetVolumeProperty(good_property())
    table.SetTableSize(16)
    messages = []

    @vtk.calldata_type(vtk.VTK_STRING)
    def on_error(obj, event, message, messages=messages):
        messages.append(message)

    table.AddObserver("ErrorEvent", on_error)
    breaker(table)
    table.Update()
    out = table.GetOutput()
    ok = (len(messages) == 1 and expected in messages[0] and out.GetNumberOfPoints() == 0
          and out.GetPointData().GetScalars() is None)
    print(("ok     " if ok else "FAILED ") + "%s: %s" % (name, messages[0].strip().splitlines()[-1]
                                                       if messages else "no error"))
    if not ok:
        failures.append(name)

if failures:
    sys.exit("bad input not reported: " + ", ".join(failures))
print("all bad inputs reported")
