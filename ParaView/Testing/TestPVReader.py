"""The "Image stack (OpenImageIO)" reader proxy opens a stack written here.

A 16-bit TIFF stack (24 slices of 40 x 32, written with OpenImageIO's Python bindings)
is opened in pvbatch as a directory and as a printf pattern with a range and an explicit
spacing; a 32-bit float stack (6 slices, negative values too) through an explicit file
list whose order is not the names' order. Checks: ParaView's proxy is the plugin's, the extent, spacing and
range ParaView reports, and the values (fetched, written as .vti) equal the volume
written, voxel for voxel, in its type.
"""
import json
import os

import numpy as np
import OpenImageIO as oiio
import vtk
from vtk.util import numpy_support

import pv_testing as T

T.require_plugin()
out = T.temp_dir("Reader")
stack = os.path.join(out, "stack")
os.makedirs(stack)

nx, ny, nz = 40, 32, 24
z, y, x = np.mgrid[0:nz, 0:ny, 0:nx]
volume = ((x * 1000 + y * 37 + z * 2011) % 65536).astype(np.uint16)  # VTK order (z, y, x)
for k in range(nz):
    path = os.path.join(stack, "slice_%03d.tif" % k)
    spec = oiio.ImageSpec(nx, ny, 1, "uint16")
    o = oiio.ImageOutput.create(path)
    T.check(o is not None and o.open(path, spec), "OpenImageIO opens " + path)
    # File row 0 is the top row: VTK's y = ny - 1 (the reader's default orientation).
    o.write_image(np.ascontiguousarray(volume[k, ::-1, :, None]))
    o.close()

# A float stack, read through an explicit file list (not in name order: the list's order).
fstack = os.path.join(out, "float")
os.makedirs(fstack)
fvolume = (volume[:6].astype(np.float32) / 65535.0 - 0.25) * 3.0  # negative values too
names = []
for k in range(fvolume.shape[0]):
    path = os.path.join(fstack, "f%d.tif" % (5 - k))  # names run against the order
    spec = oiio.ImageSpec(nx, ny, 1, "float")
    o = oiio.ImageOutput.create(path)
    T.check(o is not None and o.open(path, spec), "OpenImageIO opens " + path)
    o.write_image(np.ascontiguousarray(fvolume[k, ::-1, :, None]))
    o.close()
    names.append(path)

cases = {
    "list-float": dict(FileNames=names),
    "directory": dict(FileName=stack),
    "pattern": dict(FilePattern=os.path.join(stack, "slice_%03d.tif"), FileRange=[0, nz - 1],
                    DataSpacing=[0.5, 0.25, 2.0], UseFileSpacing=0),
}
cfg = {"readers": [dict(properties=p, output=os.path.join(out, name))
                   for name, p in cases.items()]}
cfg_path = os.path.join(out, "config.json")
with open(cfg_path, "w") as f:
    json.dump(cfg, f)
T.pv_run(["pvbatch", os.path.join(T.HERE, "pv_reader.py"), cfg_path])

for name, props in cases.items():
    with open(os.path.join(out, name + ".json")) as f:
        rec = json.load(f)
    print("%s: %s" % (name, rec))
    expected = fvolume if name == "list-float" else volume
    vtk_type = vtk.VTK_FLOAT if name == "list-float" else vtk.VTK_UNSIGNED_SHORT
    T.check(rec["xml_name"] == "OIIOImageStackReader", "%s: the plugin's reader proxy" % name)
    T.check(rec["extent"] == [0, nx - 1, 0, ny - 1, 0, expected.shape[0] - 1],
            "%s: extent %s" % (name, rec["extent"]))
    T.check(rec["range"] == [float(expected.min()), float(expected.max())],
            "%s: ParaView reports the range %s" % (name, rec["range"]))
    r = vtk.vtkXMLImageDataReader()
    r.SetFileName(os.path.join(out, name + ".vti"))
    r.Update()
    image = r.GetOutput()
    spacing = props.get("DataSpacing", [1.0, 1.0, 1.0])
    T.check(list(image.GetSpacing()) == spacing, "%s: spacing %s" % (name, image.GetSpacing()))
    scalars = image.GetPointData().GetScalars()
    T.check(scalars is not None and scalars.GetDataType() == vtk_type,
            "%s: %s values" % (name, vtk.vtkImageScalarTypeNameMacro(vtk_type)))
    got = numpy_support.vtk_to_numpy(scalars).reshape(expected.shape)
    T.check(np.array_equal(got, expected), "%s: every voxel as written" % name)
