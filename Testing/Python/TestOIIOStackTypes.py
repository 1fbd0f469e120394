"""vtkOIIOImageStackReader keeps each format's pixel type and values: PNG, TIFF, JPEG and
OpenEXR stacks of 8/16-bit unsigned, signed 16-bit, float and half pixels with 1 to 4
channels, written here with OpenImageIO and compared voxel by voxel (JPEG: exactly against
what OIIO itself decodes, and loosely against what was written). Colour: luminance (the
default), one channel, all channels; alpha is not premultiplied; FileLowerLeft."""
import os

import numpy as np
import vtk

import stack_testing as st

W, H, SLICES = 40, 24, 3
rng = np.random.RandomState(709)


def make_stack(fmt, channels, smooth):
    """SLICES random images of OIIO type fmt, (slices, H, W, channels)."""
    shape = (SLICES, H, W, channels)
    if fmt in ("float", "half"):
        data = (rng.standard_normal(shape) * 1000.0).astype(np.float32)
        if fmt == "half":
            data = data.astype(np.float16).astype(np.float32)  # representable values
        return data
    info = np.iinfo(st.NUMPY_TYPE[fmt])
    if smooth:  # JPEG: a smooth picture keeps the codec error small
        y, x = np.mgrid[0:H, 0:W]
        base = 20 + 2 * x + 2 * y
        data = np.stack([base + 10 * k + 10 * c for k in range(SLICES)
                         for c in range(channels)], axis=-1)
        return data.reshape(H, W, SLICES, channels).transpose(2, 0, 1, 3).astype(np.uint8)
    return rng.randint(info.min, int(info.max) + 1, size=shape).astype(st.NUMPY_TYPE[fmt])


def read(files, **settings):
    reader = st.vtkOIIOImageStackReader()
    events = st.Events(reader)
    reader.SetFileNames(st.string_array(files))
    for key, value in settings.items():
        getattr(reader, "Set" + key)(value)
    reader.Update()
    st.check(not events.errors, "errors reading %s: %s" % (files[0], events.errors))
    return reader, reader.GetOutput()


def check_image(image, name, vtk_type, expected):
    arr = st.to_numpy(image)
    st.check(arr is not None, name + ": empty output")
    st.check(image.GetScalarType() == vtk_type, "%s: scalar type %s (%d), expected %d" % (
        name, image.GetScalarTypeAsString(), image.GetScalarType(), vtk_type))
    st.check(arr.shape == expected.shape, "%s: shape %s, expected %s" % (
        name, arr.shape, expected.shape))
    st.check(image.GetPointData().GetScalars().GetName() == "ImageFile", name + ": array name")
    bad = np.argwhere(arr != expected)
    st.check(bad.size == 0, "%s: %d voxels differ, first at (z,y,x,c)=%s: %r != %r" % (
        name, len(bad), tuple(bad[0]) if bad.size else None,
        arr[tuple(bad[0])] if bad.size else None, expected[tuple(bad[0])] if bad.size else None))


out_dir = st.temp_dir("OIIOStackTypes")
# (extension, OIIO type, channels)
cases = [
    ("png", "uint8", 1), ("png", "uint16", 1), ("png", "uint8", 2), ("png", "uint8", 3),
    ("png", "uint16", 4),
    ("tif", "uint8", 1), ("tif", "uint16", 1), ("tif", "int16", 1), ("tif", "float", 1),
    ("tif", "uint16", 3), ("tif", "int16", 4),
    ("exr", "float", 1), ("exr", "half", 1), ("exr", "float", 3), ("exr", "half", 4),
    ("jpg", "uint8", 1), ("jpg", "uint8", 3),
]
checked = 0
for ext, fmt, channels in cases:
    name = "%s_%s_c%d" % (ext, fmt, channels)
    lossy = ext == "jpg"
    written = make_stack(fmt, channels, smooth=lossy)
    files = []
    for k in range(SLICES):
        path = os.path.join(out_dir, "%s_%d.%s" % (name, k, ext))
        st.write_image(path, written[k], fmt)
        files.append(path)
    # What the files hold: for lossless formats what was written, for JPEG what OIIO
    # decodes (which must be close to what was written).
    stored = written
    if lossy:
        stored = np.stack([st.oiio_read(f, fmt) for f in files])
        err = np.abs(stored.astype(np.float64) - written.astype(np.float64))
        st.check(err.mean() < 3.0 and err.max() < 40, "%s: JPEG error mean %.2f max %.0f" % (
            name, err.mean(), err.max()))
    if channels == 4 and fmt != "half":
        # Alpha varies, so premultiplying it into colour would change the values.
        alpha = stored[..., 3].astype(np.float64)
        st.check(alpha.min() < 0.1 * alpha.max(), name + ": alpha range too narrow")
    vtk_type = st.VTK_TYPE[fmt]
    dtype = st.NUMPY_TYPE[fmt]

    # Default: luminance (channel 0 for 1-2 channels, Rec. 709 luma for 3+), upright.
    reader, image = read(files)
    expected = stored[..., :1] if channels < 3 else st.luma(stored, dtype)
    check_image(image, name + " luminance", vtk_type, st.upright(expected))
    st.check(reader.GetNumberOfSlices() == SLICES, name + ": GetNumberOfSlices")
    st.check(reader.GetNumberOfFileChannels() == channels, name + ": GetNumberOfFileChannels")
    format_name = {"png": "png", "tif": "tiff", "exr": "openexr", "jpg": "jpeg"}[ext]
    st.check(reader.GetFileFormatName() == format_name, "%s: format %s" % (
        name, reader.GetFileFormatName()))
    st.check(image.GetExtent() == (0, W - 1, 0, H - 1, 0, SLICES - 1), name + ": extent")

    # FileLowerLeft: file row r at y = r.
    _, image = read(files, FileLowerLeft=1)
    check_image(image, name + " lower-left", vtk_type, st.upright(expected, lower_left=True))

    # One channel, and all channels (alpha as stored, not premultiplied).
    _, image = read(files, Component=channels - 1)
    check_image(image, name + " last channel", vtk_type, st.upright(stored[..., -1:]))
    _, image = read(files, Component=st.vtkOIIOImageStackReader.AllChannels)
    check_image(image, name + " all channels", vtk_type, st.upright(stored))
    st.check(image.GetNumberOfScalarComponents() == channels, name + ": components")
    checked += 1

print("ok: %d format/type/channel cases" % checked)
