"""preint-render's bad inputs and failed renders: exit status 1, one line
"preint-render: error: ..." naming the file and the reason (the readers' ErrorEvents, MetaIO's
stderr, the mapper's refusal), no traceback, no picture written."""
import os
import shutil

import numpy as np

import cli_testing as C
from cli_testing import check

work = C.temp_dir("CLIInputErrors")
out = os.path.join(work, "out.png")
volume = C.phantom()[:4]
stack = os.path.dirname(C.write_png_stack(os.path.join(work, "stack"), volume))
pattern = os.path.join(stack, "slice_%03d.png")


def path(name):
    return os.path.join(work, name)


def garbage(name, text="this is not an image\n"):
    with open(path(name), "w") as f:
        f.write(text)
    return path(name)


cases = [
    ([path("missing.mha")], "no such file or directory: " + path("missing.mha")),
    ([path("missing_%03d.png")], "no file matches it"),
    ([pattern, "--range", 0, 9], "slice_004.png"),
    ([pattern % 0, path("missing.png")], "no such file: " + path("missing.png")),
]
# A corrupt slice, a slice of another size, an empty directory.
corrupt = os.path.dirname(C.write_png_stack(path("corrupt"), volume))
shutil.copy(garbage("bad.png"), os.path.join(corrupt, "slice_002.png"))
cases.append(([corrupt], "slice_002.png"))
mixed = os.path.dirname(C.write_png_stack(path("mixed"), volume))
C.write_image(os.path.join(mixed, "slice_003.png"), np.zeros((10, 12), np.uint8), "uint8")
cases.append(([mixed], "slice_003.png"))
os.makedirs(path("empty"), exist_ok=True)
cases.append(([path("empty")], path("empty")))
# Corrupt and truncated volume files.
cases += [
    ([garbage("bad.mha")], "MetaImage cannot parse file"),
    ([garbage("truncated.mha", "ObjectType = Image\nNDims = 3\nDimSize = 10 10 10\n"
              "ElementType = MET_UCHAR\nElementDataFile = LOCAL\nabc")], "data not read completely"),
    ([garbage("bad.nii")], "Bad NIfTI header"),
    ([garbage("bad.vti")], "Error parsing input file"),
    ([garbage("bad.nrrd")], "not a nrrd file"),
    ([garbage("bad.tif")], path("bad.tif")),
]
# Three components per voxel in a volume file: --component is needed (and checked).
from vtkmodules.vtkImagingSources import vtkImageCanvasSource2D  # noqa: E402
from vtkmodules.vtkIOXML import vtkXMLImageDataWriter  # noqa: E402
canvas = vtkImageCanvasSource2D()
canvas.SetExtent(0, 15, 0, 15, 0, 0)
canvas.SetNumberOfScalarComponents(3)
canvas.SetScalarTypeToUnsignedChar()
writer = vtkXMLImageDataWriter()
writer.SetInputConnection(canvas.GetOutputPort())
writer.SetFileName(path("rgb.vti"))
writer.Write()
cases.append(([path("rgb.vti")], "has 3 components per voxel: choose one with --component"))
# Render failures, reported by the mapper: NaN voxels (a float EXR stack). (A volume wider
# than GL_MAX_3D_TEXTURE_SIZE, once refused, renders in bricks: checked below.)
nan = C.phantom().astype(np.float32)[:4]
nan[1, 10, 10] = np.nan
nan_stack = os.path.dirname(C.write_stack(path("nan"), nan, ".exr", "float"))
cases.append(([nan_stack], "rendering failed (pre-integrated)"))
wide = np.zeros((8, 64, 2100), np.uint8)
wide[:, 16:48, 900:1200] = 200
wide_stack = os.path.dirname(C.write_png_stack(path("wide"), wide))

for args, expected in cases:
    line = C.check_error(list(args) + ["-o", out, "--size", "32x32", "--frames", 1], 1,
                         expected)
    print(line)
check(not os.path.exists(out), "an error case wrote %s" % out)
# 2100 voxels wide (beyond llvmpipe's GL_MAX_3D_TEXTURE_SIZE, 2048): rendered in bricks.
wide_out = path("wide.png")
C.run_ok([wide_stack, "--tf", "ramp", "-o", wide_out, "--size", "128x128", "--frames", 1])
check(os.path.exists(wide_out) and int(C.read_png8(wide_out).max()) > 0,
      "the 2100-voxel-wide volume: no picture, or a black one")
print("ok: %d cases" % len(cases))
