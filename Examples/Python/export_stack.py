#!/usr/bin/env python3
"""Exports a volume file (.mha, .mhd, .nii, .nii.gz, .vti, .nrrd) as an image stack: one 2D
image per z slice, in the volume's own scalar type (8/16-bit, float), top row first, with the
pixel size written as the images' resolution (TIFF/PNG: pixels per cm) so that
vtkOIIOImageStackReader and preint-render read the x/y spacing back; the z spacing is
printed (pass it to preint-render --slice-spacing).

    PYTHONPATH=build/python /usr/bin/python3 Examples/Python/export_stack.py \\
        ../shared/data/prone.mha /tmp/prone_tiff --format tif
"""
# Kept out of the docstring, which is the --help text: the reading is preint_render.inputs';
# this script owns the slicing and the writing (OpenImageIO) and knows no rendering.
import argparse
import os
import sys

import numpy as np
import OpenImageIO as oiio
from vtkmodules.util.numpy_support import vtk_to_numpy

OIIO_TYPES = {np.uint8: "uint8", np.uint16: "uint16", np.int16: "int16", np.float32: "float"}


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("input")
    parser.add_argument("directory")
    parser.add_argument("--format", default="tif", choices=("tif", "png", "exr"))
    parser.add_argument("--name", default="slice_%04d", help="printf pattern (default slice_%%04d)")
    parser.add_argument("--first", type=int, default=1, help="number of the first slice")
    args = parser.parse_args(argv)

    from preint_render import inputs
    from preint_render.messages import CLIError, VTKMessages
    from preint_render.progress import Progress

    progress = Progress()
    try:
        spec = inputs.classify([args.input])
        if spec.is_stack:
            raise CLIError("%s is already an image stack" % args.input)
        options = argparse.Namespace(component=None, lower_left=False, spacing=None,
                                     slice_spacing=None)
        volume = inputs.read(spec, options, VTKMessages(progress.write_line), progress)
    except CLIError as e:
        progress.clear()
        sys.exit("export_stack: error: %s" % e)
    progress.done("read %s" % args.input)
    image = volume.image
    nx, ny, nz = image.GetDimensions()
    sx, sy, sz = image.GetSpacing()
    voxels = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(nz, ny, nx)
    fmt = OIIO_TYPES.get(voxels.dtype.type)
    if fmt is None:
        voxels, fmt = voxels.astype(np.float32), "float"
    if args.format == "png" and fmt not in ("uint8", "uint16"):
        sys.exit("export_stack: error: PNG holds 8/16-bit unsigned values, not %s" % voxels.dtype)
    os.makedirs(args.directory, exist_ok=True)
    pattern = os.path.join(args.directory, args.name + "." + args.format)
    for k in range(nz):
        spec = oiio.ImageSpec(nx, ny, 1, fmt)
        spec.attribute("XResolution", float(10.0 / sx))   # pixels per cm: spacing in mm
        spec.attribute("YResolution", float(10.0 / sy))
        spec.attribute("ResolutionUnit", "cm")
        if args.format == "tif":
            spec.attribute("compression", "zip")
        name = pattern % (args.first + k)
        out = oiio.ImageOutput.create(name)
        rows = np.ascontiguousarray(voxels[k, ::-1, :, None])   # VTK's y is up
        if out is None or not out.open(name, spec) or not out.write_image(rows):
            sys.exit("export_stack: error: cannot write %s: %s" % (
                name, out.geterror() if out else oiio.geterror()))
        out.close()
        progress.update("writing %s: %d/%d" % (pattern, k + 1, nz), (k + 1) / nz)
    progress.done("wrote %d slices %s (%d..%d)" % (nz, pattern, args.first, args.first + nz - 1))
    print("x/y spacing %g %g stored as the resolution; z spacing %r: use "
          "--slice-spacing %r" % (sx, sy, sz, sz))
    return 0


if __name__ == "__main__":
    sys.exit(main())
