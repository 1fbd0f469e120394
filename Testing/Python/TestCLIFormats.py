"""preint-render reads the same phantom from every kind of INPUT and renders the same
picture: VTK's volume files (.mha, .mhd, .nii.gz, .vti, .nrrd) and image stacks (8-bit PNG,
16-bit PNG, float EXR, grey RGB PNG through luminance and --component, a multi-page TIFF);
--spacing and --slice-spacing scale the volume alike for files and stacks."""
import os

import numpy as np
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOImage import vtkMetaImageWriter, vtkNIFTIImageWriter
from vtkmodules.vtkIOXML import vtkXMLImageDataWriter
from vtkmodules.util.numpy_support import numpy_to_vtk

import cli_testing as C
from cli_testing import check
from stack_testing import write_multi_image

SIZE = (64, 56)
work = C.temp_dir("CLIFormats")
volume = C.phantom()
nz, ny, nx = volume.shape
view = ["--size", "%dx%d" % SIZE, "--frames", 1, "--azimuth", 35, "--elevation", 25,
        "--tf", "ramp"]


def path(name):
    return os.path.join(work, name)


def vtk_image(v):
    image = vtkImageData()
    image.SetDimensions(nx, ny, nz)
    array = numpy_to_vtk(np.ascontiguousarray(v).ravel(), deep=True)
    array.SetName("scalars")
    image.GetPointData().SetScalars(array)
    return image


def write_vtk(writer, name, v=volume):
    writer.SetInputData(vtk_image(v))
    writer.SetFileName(path(name))
    writer.Write()
    return path(name)


def write_nrrd(name, v):
    with open(path(name), "wb") as f:
        f.write(("NRRD0004\ntype: uint8\ndimension: 3\nsizes: %d %d %d\nspacings: 1 1 1\n"
                 "encoding: raw\n\n" % (nx, ny, nz)).encode("ascii"))
        f.write(np.ascontiguousarray(v).tobytes())
    return path(name)


def render(name, args):
    r = C.run_ok(args + ["-o", path(name + ".png")] + view)
    return C.read_png8(path(name + ".png")), r


reference, r = render("png8", [os.path.dirname(C.write_png_stack(path("png8"), volume))])
check(reference.max() > 0, "empty reference picture")
mhd = vtkMetaImageWriter()
mhd.SetCompression(False)
inputs = {
    "mha": [write_vtk(vtkMetaImageWriter(), "v.mha")],
    "mhd": [write_vtk(mhd, "v.mhd")],
    "nii.gz": [write_vtk(vtkNIFTIImageWriter(), "v.nii.gz")],
    "vti": [write_vtk(vtkXMLImageDataWriter(), "v.vti")],
    "nrrd": [write_nrrd("v.nrrd", volume)],
    "multi-page tif": [path("v.tif")],
    "rgb luminance": [os.path.dirname(C.write_png_stack(
        path("rgb"), np.repeat(volume[..., None], 3, axis=3)))],
    "rgb --component 1": [path("rgb"), "--component", 1],
}
write_multi_image(path("v.tif"), [volume[k, ::-1] for k in range(nz)], "uint8")
for name, args in inputs.items():
    picture, r = render(name.replace(" ", "_"), args)
    check("volume: 48x40x36 " in r.stdout, "%s: %s" % (name, r.describe()))
    check(np.array_equal(picture, reference), "%s renders differently from the PNG stack "
          "(RMSE %.3f)" % (name, C.rmse(picture, reference)))
# Other scalar types: the same values, textures of another precision.
for name, args in (
        ("png16", [os.path.dirname(C.write_png_stack(path("png16"),
                                                     volume.astype(np.uint16)))]),
        ("exr", [os.path.dirname(C.write_stack(path("exr"), volume.astype(np.float32),
                                                ".exr", "float"))])):
    picture, r = render(name, args)
    check(C.rmse(picture, reference) < 0.5 and np.abs(picture.astype(int) - reference).max() <= 3,
          "%s renders differently from the 8-bit stack (RMSE %.3f)" % (
              name, C.rmse(picture, reference)))

# Spacing: --spacing on a volume file, --slice-spacing on a stack; not the unit picture.
file_scaled, r = render("mha_spacing", [inputs["mha"][0], "--spacing", 1, 1, 2])
check("spacing 1 1 2" in r.stdout, r.describe())
stack_scaled, r = render("stack_spacing", [path("png8"), "--slice-spacing", 2])
check("spacing 1 1 2" in r.stdout, r.describe())
check(np.array_equal(file_scaled, stack_scaled), "--spacing on .mha and --slice-spacing on the "
      "stack differ (RMSE %.3f)" % C.rmse(file_scaled, stack_scaled))
check(C.rmse(file_scaled, reference) > 1.0, "--spacing changed nothing")
print("ok")
