"""preint-render on a real CT volume exported as an image stack: prone.mha (16-bit, HU +
1024, spacing 1.25 x 1.25 x 1.9957 mm) written here as 16-bit TIFF slices carrying their
pixel size (TIFF resolution, 8 px/cm), read back by the CLI through vtkOIIOImageStackReader
with a printf pattern and --range: the same volume description and the same picture as
rendering prone.mha directly; ct-bone placed in absolute HU; bone visible.
Skipped (exit 77) without the data: $PREINTEGRATION_DATA_DIR, else <repo>/../shared/data."""
import os
import sys

import numpy as np
from vtkmodules.vtkIOImage import vtkMetaImageReader
from vtkmodules.util.numpy_support import vtk_to_numpy

import cli_testing as C
from cli_testing import check

SKIP = 77
repo = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
data_dir = os.environ.get("PREINTEGRATION_DATA_DIR") or os.path.join(repo, "..", "shared",
                                                                     "data")
source = os.path.join(data_dir, "prone.mha")
if not os.path.isfile(source):
    print("SKIP: %s not found (real CT data is not part of the repository; set "
          "PREINTEGRATION_DATA_DIR to a directory holding prone.mha)" % source)
    sys.exit(SKIP)

work = C.temp_dir("CLIRealCT")
reader = vtkMetaImageReader()
reader.SetFileName(source)
reader.Update()
image = reader.GetOutput()
nx, ny, nz = image.GetDimensions()
sx, sy, sz = image.GetSpacing()
check(image.GetScalarTypeAsString() == "unsigned short" and abs(sx - 1.25) < 1e-6,
      "prone.mha is not the expected 16-bit, 1.25 mm volume")
voxels = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(nz, ny, nx)
# The export: one 16-bit TIFF per slice, numbered from 1, top row first, 1.25 mm pixels.
stack = os.path.join(work, "prone")
C.write_stack(stack, voxels, ".tif", "uint16", name="prone_%04d",
              attributes={"XResolution": 10.0 / sx, "YResolution": 10.0 / sy,
                          "ResolutionUnit": "cm"}, first=1)
view = ["--size", "160x160", "--frames", 1, "--elevation", -90, "--tf", "ct-bone"]
r_stack = C.run_ok([os.path.join(stack, "prone_%04d.tif"), "--range", 1, nz,
                    "--slice-spacing", repr(sz), "-o", os.path.join(work, "stack.png")] + view)
r_file = C.run_ok([source, "-o", os.path.join(work, "mha.png")] + view)
for r in (r_stack, r_file):
    check("HU = value - 1024 (auto" in r.stdout, "ct-bone not placed in HU:\n" + r.describe())
    check("volume: %dx%dx%d unsigned short, spacing 1.25 1.25 %g, values 0..%d" % (
        nx, ny, nz, sz, voxels.max()) in r.stdout, "volume line:\n" + r.describe())
check("FilePattern tiff, %d slices" % nz in r_stack.stdout, r_stack.describe())
picture = C.check_picture(os.path.join(work, "stack.png"), (160, 160), "CT stack")
direct = C.read_png8(os.path.join(work, "mha.png"))
check(np.array_equal(picture, direct), "the TIFF stack renders differently from prone.mha "
      "(RMSE %.3f)" % C.rmse(picture, direct))
# Bone under ct-bone: bright, warm (r >= g >= b) pixels.
p = picture.astype(int)
bone = (p[..., 0] > 150) & (p[..., 0] >= p[..., 1]) & (p[..., 1] >= p[..., 2])
check(bone.mean() > 0.02, "too little bone in the picture (%.3f)" % bone.mean())
print("ok: %s" % r_stack.stdout.strip().splitlines()[-2])
