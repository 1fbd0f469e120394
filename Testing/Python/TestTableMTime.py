"""The table re-executes when, and only when, one of its inputs changes."""
import sys

import vtk

from preintegration import vtkPreIntegrationTable

otf = vtk.vtkPiecewiseFunction()
otf.AddPoint(0, 0.0)
otf.AddPoint(255, 0.7)
ctf = vtk.vtkColorTransferFunction()
ctf.AddRGBPoint(0, 0, 0, 1)
ctf.AddRGBPoint(255, 1, 1, 0)
prop = vtk.vtkVolumeProperty()
prop.SetScalarOpacity(otf)
prop.SetColor(ctf)

table = vtkPreIntegrationTable()
table.SetVolumeProperty(prop)
table.SetTableSize(24)
runs = [0]
table.AddObserver("StartEvent", lambda obj, event: runs.__setitem__(0, runs[0] + 1))

failures = []
expected = [0]


def step(what, action, reexecutes):
    action()
    table.Update()
    expected[0] += 1 if reexecutes else 0
    ok = runs[0] == expected[0]
    print(("ok     " if ok else "FAILED ") + "%s: %d executions" % (what, runs[0]))
    if not ok:
        failures.append(what)
        expected[0] = runs[0]


other = vtk.vtkPiecewiseFunction()
step("first Update", lambda: None, True)
step("second Update", lambda: None, False)
step("unrelated object modified", lambda: other.AddPoint(1, 1), False)
step("opacity point added", lambda: otf.AddPoint(100, 0.2), True)
step("colour point added", lambda: ctf.AddRGBPoint(100, 1, 0, 0), True)
step("unit distance", lambda: prop.SetScalarOpacityUnitDistance(3.0), True)
step("sample distance", lambda: table.SetSampleDistance(0.5), True)
step("same sample distance", lambda: table.SetSampleDistance(0.5), False)
step("table size", lambda: table.SetTableSize(40), True)
step("scalar range", lambda: table.SetScalarRange(-5, 5), True)
step("method", lambda: table.SetMethodToBruteForce(), True)
step("new property", lambda: table.SetVolumeProperty(vtk.vtkVolumeProperty()), True)
step("Update after default functions were created", lambda: None, False)

if failures:
    sys.exit("MTime failures: " + ", ".join(failures))
print("MTime ok")
