"""The package imports with Debian's vtk and its objects interoperate with vtk's."""
import sys

import vtk
from preintegration import vtkPreIntegrationTable

prop = vtk.vtkVolumeProperty()
otf = vtk.vtkPiecewiseFunction()
otf.AddPoint(0, 0.0)
otf.AddPoint(255, 1.0)
prop.SetScalarOpacity(otf)

table = vtkPreIntegrationTable()
table.SetVolumeProperty(prop)
table.Update()
out = table.GetOutput()
if not isinstance(out, vtk.vtkImageData):
    sys.exit("output is not a vtk.vtkImageData: %r" % type(out))
if out.GetDimensions() != (256, 256, 1):
    sys.exit("unexpected dimensions %r" % (out.GetDimensions(),))
if table.GetVolumeProperty() is not prop:
    sys.exit("the property does not round-trip as the same Python object")
print("ok")
