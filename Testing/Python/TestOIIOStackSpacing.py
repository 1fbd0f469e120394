"""Spacing and origin of vtkOIIOImageStackReader: x/y from the first slice's physical
resolution (TIFF XResolution/YResolution + ResolutionUnit, PNG pHYs, JPEG JFIF density),
in mm, unless UseFileSpacing is off; otherwise and always for z, DataSpacing; DataOrigin.
Reported by RequestInformation (before any pixel is read) and on the output."""
import math
import os

import numpy as np
import vtk

import stack_testing as st

out_dir = st.temp_dir("OIIOStackSpacing")
pixels = np.arange(8 * 6, dtype=np.uint8).reshape(6, 8, 1)


def stack(name, ext, attributes, fmt="uint8"):
    files = [os.path.join(out_dir, "%s_%d.%s" % (name, k, ext)) for k in range(2)]
    for f in files:
        st.write_image(f, pixels, fmt, attributes)
    return files


def spacing_of(files, data_spacing=None, use_file=True, origin=None):
    reader = st.vtkOIIOImageStackReader()
    events = st.Events(reader)
    reader.SetFileNames(st.string_array(files))
    if data_spacing:
        reader.SetDataSpacing(*data_spacing)
    if origin:
        reader.SetDataOrigin(*origin)
    reader.SetUseFileSpacing(use_file)
    reader.UpdateInformation()
    info_spacing = reader.GetOutputInformation(0).Get(vtk.vtkDataObject.SPACING())
    reader.Update()
    st.check(not events.errors, "errors: %s" % events.errors)
    out = reader.GetOutput()
    st.check(tuple(info_spacing) == out.GetSpacing(), "information spacing %s != output %s" % (
        info_spacing, out.GetSpacing()))
    return out.GetSpacing(), out.GetOrigin(), reader.GetSpacingFromFile()


def close(a, b, what):
    st.check(all(math.isclose(x, y, rel_tol=1e-6) for x, y in zip(a, b)),
             "%s: spacing %s, expected %s" % (what, a, b))


# PNG pHYs: 40 and 20 pixels per cm -> 0.25 mm x 0.5 mm (x and y kept apart).
png = stack("phys", "png", {"XResolution": 40.0, "YResolution": 20.0, "ResolutionUnit": "cm"})
spacing, origin, from_file = spacing_of(png, data_spacing=(3, 3, 2.5))
close(spacing, (0.25, 0.5, 2.5), "PNG pHYs + DataSpacing z")
st.check(from_file, "PNG: GetSpacingFromFile")
st.check(origin == (0, 0, 0), "default origin %s" % (origin,))

# TIFF in inches: 254 and 127 dpi -> 0.1 mm x 0.2 mm (OIIO needs the aspect ratio to
# write a different YResolution).
tif = stack("dpi", "tif", {"XResolution": 254.0, "YResolution": 127.0, "ResolutionUnit": "in",
                           "PixelAspectRatio": 0.5}, fmt="uint16")
spacing, _, _ = spacing_of(tif)
close(spacing, (0.1, 0.2, 1.0), "TIFF dpi")

# TIFF in cm, JPEG JFIF dots per inch.
close(spacing_of(stack("cm", "tif", {"XResolution": 8.0, "YResolution": 8.0,
                                      "ResolutionUnit": "cm"}))[0], (1.25, 1.25, 1), "TIFF cm")
close(spacing_of(stack("jfif", "jpg", {"XResolution": 72.0, "YResolution": 72.0,
                                        "ResolutionUnit": "in"}))[0],
      (25.4 / 72, 25.4 / 72, 1), "JPEG dpi")

# UseFileSpacing off: DataSpacing wins.
spacing, _, from_file = spacing_of(png, data_spacing=(0.7, 0.8, 0.9), use_file=False)
close(spacing, (0.7, 0.8, 0.9), "UseFileSpacing off")
st.check(not from_file, "UseFileSpacing off: GetSpacingFromFile")

# No physical unit (aspect ratio only) or no resolution at all: DataSpacing.
none_unit = stack("none", "tif", {"XResolution": 40.0, "YResolution": 40.0,
                                  "ResolutionUnit": "none"})
spacing, _, from_file = spacing_of(none_unit, data_spacing=(0.3, 0.4, 0.5))
close(spacing, (0.3, 0.4, 0.5), "unit none")
st.check(not from_file, "unit none: GetSpacingFromFile")
plain = stack("plain", "exr", {}, fmt="float")
spacing, origin, from_file = spacing_of(plain, data_spacing=(2, 3, 4), origin=(-1, 5, 7.5))
close(spacing, (2, 3, 4), "no resolution")
st.check(origin == (-1, 5, 7.5), "origin %s" % (origin,))
st.check(not from_file, "no resolution: GetSpacingFromFile")
print("ok")
