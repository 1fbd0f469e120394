"""The "PreIntegration Table" filter in ParaView equals vtkPreIntegrationTable (VTK 9.1).

    TestPVTable.py N     N = 1: pvbatch; N > 1: mpirun -np N pvbatch

The phantom volume (read one piece per rank in parallel) with one hot corner voxel (so
only one rank's piece holds the maximum and the ranks must reduce the range), its sharp
transfer functions, a slab length of 1.5. ParaView's table (fetched to the client, written as .vti) is
compared with this build's vtkPreIntegrationTable on the whole volume with the same
property: same size, same range, max abs difference <= 1e-6. ParaView counts one table
(N x N points), not one per rank.
"""
import os
import sys

import numpy as np
import vtk
from vtk.util import numpy_support

import pv_testing as T
from preintegration import reference as R
from preintegration import vtkPreIntegrationTable

T.require_plugin()
ranks = int(sys.argv[1]) if len(sys.argv) > 1 else 1
out = T.temp_dir("Table-np%d" % ranks)

image = R.phantom_volume((48, 40, 32))
prop = R.phantom_sharp_property(image)
T.hot_corner(image)
vti = os.path.join(out, "volume.vti")
T.write_volume(image, vti)
distance = 1.5
table_vti = os.path.join(out, "table.vti")
cfg = dict(T.tf_config(prop), volume=vti, array=image.GetPointData().GetScalars().GetName(),
           size=[64, 64], cameras=[], table=dict(output=table_vti, sample_distance=distance))
res = T.render(cfg, out, "table", np_=ranks if ranks > 1 else None)

ours = vtkPreIntegrationTable()
ours.SetInputData(image)
ours.SetVolumeProperty(prop)
ours.SetSampleDistance(distance)
ours.Update()
expected = ours.GetOutput()

reader = vtk.vtkXMLImageDataReader()
reader.SetFileName(table_vti)
reader.Update()
got = reader.GetOutput()
n = expected.GetDimensions()
print("vtkPreIntegrationTable: %s; ParaView: %s, %d points counted" % (
    n, got.GetDimensions(), res["table_points"]))
T.check(n[0] > 1 and got.GetDimensions() == n, "the same table size %s" % (n,))
T.check(res["table_points"] == n[0] * n[1] * n[2],
        "ParaView counts one table (%d points)" % res["table_points"])
a = numpy_support.vtk_to_numpy(expected.GetPointData().GetScalars()).astype(np.float64)
b = numpy_support.vtk_to_numpy(got.GetPointData().GetScalars()).astype(np.float64)
T.check(a.shape == b.shape, "the same components %s" % (a.shape,))
T.check(a.max() > 0.1, "the table is not empty (max %.3f)" % a.max())


def field_range(data):
    f = data.GetFieldData().GetArray("ScalarRange")
    return [f.GetValue(0), f.GetValue(1)] if f else None


T.check(field_range(expected) == [0.0, 255.0], "this build's table spans the hot corner")
T.check(field_range(got) is not None and field_range(got) == field_range(expected),
        "the range the table spans: %s" % field_range(got))
diff = float(np.abs(a - b).max())
print("max abs difference: %.3g" % diff)
T.check(diff <= 1e-6, "max abs difference %.3g <= 1e-6" % diff)
