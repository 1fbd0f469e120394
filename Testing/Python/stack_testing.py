"""Helpers for the vtkOIIOImageStackReader tests: write slices with OpenImageIO's own
Python bindings, read them back, collect a reader's error/warning/progress events."""
import os
import shutil
import sys

import numpy as np
import OpenImageIO as oiio
import vtk
from vtk.util.numpy_support import vtk_to_numpy

from preintegration import vtkOIIOImageStackReader  # noqa: F401 (re-exported)

# OIIO type names -> VTK scalar types the reader must produce (half is read as float).
VTK_TYPE = {
    "uint8": vtk.VTK_UNSIGNED_CHAR,
    "uint16": vtk.VTK_UNSIGNED_SHORT,
    "int16": vtk.VTK_SHORT,
    "float": vtk.VTK_FLOAT,
    "half": vtk.VTK_FLOAT,
}
NUMPY_TYPE = {
    "uint8": np.uint8,
    "uint16": np.uint16,
    "int16": np.int16,
    "float": np.float32,
    "half": np.float32,
}


def check(condition, message):
    if not condition:
        sys.exit("FAIL: " + message)


def temp_dir(name):
    """A fresh, empty directory for one test under the build's Testing/Temporary."""
    base = os.environ.get("PREINTEGRATION_TEMP_DIR", os.path.join(os.getcwd(), "Temporary"))
    path = os.path.join(base, name)
    shutil.rmtree(path, ignore_errors=True)
    os.makedirs(path)
    return path


def _as_hwc(pixels):
    # OIIO's write_image misreads 2D arrays: always hand it (height, width, channels).
    pixels = np.ascontiguousarray(pixels)
    if pixels.ndim == 2:
        pixels = pixels[:, :, None]
    return pixels


def write_image(path, pixels, fmt, attributes=None):
    """Writes one image (height, width[, channels]) of OIIO type fmt, with extra spec
    attributes (e.g. resolution)."""
    pixels = _as_hwc(pixels)
    h, w, c = pixels.shape
    spec = oiio.ImageSpec(w, h, c, fmt)
    # The values given are the stored ones: OIIO must not un-premultiply colour by alpha.
    spec.attribute("oiio:UnassociatedAlpha", 1)
    for key, value in (attributes or {}).items():
        spec.attribute(key, value)
    out = oiio.ImageOutput.create(path)
    check(out is not None, "OIIO cannot create %s: %s" % (path, oiio.geterror()))
    check(out.open(path, spec), "OIIO cannot open %s: %s" % (path, out.geterror()))
    check(out.write_image(pixels), "OIIO cannot write %s: %s" % (path, out.geterror()))
    out.close()


def write_multi_image(path, images, fmt):
    """Writes several images as the subimages of one file (multi-page TIFF, multi-part EXR)."""
    images = [_as_hwc(p) for p in images]
    specs = [oiio.ImageSpec(p.shape[1], p.shape[0], p.shape[2], fmt) for p in images]
    for spec in specs:
        spec.attribute("oiio:UnassociatedAlpha", 1)
    out = oiio.ImageOutput.create(path)
    check(out is not None and out.supports("multiimage"), "no multi-image support for " + path)
    check(out.open(path, specs), "OIIO cannot open %s: %s" % (path, out.geterror()))
    for i, pixels in enumerate(images):
        if i > 0:
            check(out.open(path, specs[i], "AppendSubimage"), "append: " + out.geterror())
        check(out.write_image(pixels), "OIIO cannot write %s: %s" % (path, out.geterror()))
    out.close()


def oiio_read(path, fmt, subimage=0):
    """What OIIO itself reads from a file, as (height, width, channels), alpha not
    premultiplied into colour (as the reader does)."""
    config = oiio.ImageSpec()
    config.attribute("oiio:UnassociatedAlpha", 1)
    inp = oiio.ImageInput.open(path, config)
    check(inp is not None, "OIIO cannot open %s: %s" % (path, oiio.geterror()))
    pixels = inp.read_image(subimage, 0, 0, inp.spec().nchannels, fmt)
    inp.close()
    return np.asarray(pixels)


def string_array(names):
    array = vtk.vtkStringArray()
    for n in names:
        array.InsertNextValue(n)
    return array


def to_numpy(image):
    """The image's scalars as (z, y, x, components), VTK index order; None when empty."""
    scalars = image.GetPointData().GetScalars()
    if scalars is None or image.GetNumberOfPoints() == 0:
        return None
    nx, ny, nz = image.GetDimensions()
    return vtk_to_numpy(scalars).reshape(nz, ny, nx, -1)


def upright(stack, lower_left=False):
    """A (slices, rows, columns, channels) stack of file pixels in the VTK index order the
    reader promises: file row 0 at y = height - 1 unless FileLowerLeft."""
    stack = np.asarray(stack)
    return stack if lower_left else stack[:, ::-1, :, :]


def luma(stack, dtype):
    """Rec. 709 luma of channels 0-2 as the reader computes it (double, rounded half away
    from zero for integers)."""
    s = stack.astype(np.float64)
    v = 0.2126 * s[..., 0] + 0.7152 * s[..., 1] + 0.0722 * s[..., 2]
    if np.issubdtype(dtype, np.integer):
        info = np.iinfo(dtype)
        v = np.clip(np.sign(v) * np.floor(np.abs(v) + 0.5), info.min, info.max)
    return v.astype(dtype)[..., None]


class Events:
    """Records the ErrorEvent / WarningEvent messages and progress values of an object."""

    def __init__(self, obj):
        self.errors = []
        self.warnings = []
        self.progress = []

        @vtk.calldata_type(vtk.VTK_STRING)
        def on_error(caller, event, message):
            self.errors.append(message)

        @vtk.calldata_type(vtk.VTK_STRING)
        def on_warning(caller, event, message):
            self.warnings.append(message)

        def on_progress(caller, event):
            self.progress.append(caller.GetProgress())

        self._callbacks = (on_error, on_warning, on_progress)
        obj.AddObserver("ErrorEvent", on_error)
        obj.AddObserver("WarningEvent", on_warning)
        obj.AddObserver("ProgressEvent", on_progress)

    def clear(self):
        del self.errors[:]
        del self.warnings[:]
        del self.progress[:]
