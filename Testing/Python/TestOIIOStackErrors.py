"""Every vtkOIIOImageStackReader error: an ErrorEvent whose message names the offending file
(or pattern/directory) and the reason, an empty output (also after an earlier good read),
no crash, and recovery once the input is fixed."""
import os

import numpy as np
import vtk

import stack_testing as st

W, H = 16, 10
out_dir = st.temp_dir("OIIOStackErrors")
rng = np.random.RandomState(3)


def image(path, fmt="uint16", w=W, h=H, channels=1):
    dtype = st.NUMPY_TYPE[fmt]
    st.write_image(path, rng.randint(0, 250, size=(h, w, channels)).astype(dtype), fmt)
    return path


good = [image(os.path.join(out_dir, "good_%d.png" % k)) for k in range(3)]
missing = os.path.join(out_dir, "missing.png")
garbage = os.path.join(out_dir, "garbage.png")
with open(garbage, "wb") as f:
    f.write(rng.bytes(3000))
truncated = os.path.join(out_dir, "truncated.tif")
st.write_image(truncated, rng.randint(0, 65535, size=(H, W, 1)).astype(np.uint16), "uint16",
               {"compression": "none"})
with open(truncated, "r+b") as f:
    size = os.path.getsize(truncated)
    f.truncate(size // 2)
small = image(os.path.join(out_dir, "small.png"), w=W, h=H - 2)
rgb = image(os.path.join(out_dir, "rgb.png"), channels=3)
eight_bit = image(os.path.join(out_dir, "eight.png"), fmt="uint8")
bad_pages = os.path.join(out_dir, "bad_pages.tif")
st.write_multi_image(bad_pages, [np.zeros((H, W, 1), np.uint16), np.zeros((H + 1, W, 1),
                                 np.uint16)], "uint16")
empty_dir = os.path.join(out_dir, "no_images")
os.makedirs(empty_dir)
with open(os.path.join(empty_dir, "readme.txt"), "w") as f:
    f.write("no images here\n")


def expect_error(what, setup, *needles, code=None):
    """Runs a fresh reader configured by setup(reader); checks the error message (it holds
    every needle), the error code and the empty output."""
    reader = st.vtkOIIOImageStackReader()
    events = st.Events(reader)
    setup(reader)
    reader.Update()
    st.check(events.errors, what + ": no ErrorEvent")
    message = " | ".join(events.errors)
    for needle in needles:
        st.check(needle in message, "%s: %r not in the error %r" % (what, needle, message))
    out = reader.GetOutput()
    st.check(out.GetNumberOfPoints() == 0 and out.GetPointData().GetScalars() is None,
             "%s: output not empty (%d points)" % (what, out.GetNumberOfPoints()))
    st.check(reader.GetErrorCode() != 0, what + ": GetErrorCode() is 0")
    if code is not None:
        st.check(reader.GetErrorCode() == code, "%s: error code %s, expected %s" % (
            what, vtk.vtkErrorCode.GetStringFromErrorCode(reader.GetErrorCode()),
            vtk.vtkErrorCode.GetStringFromErrorCode(code)))
    print("ok: %s -> %s" % (what, message))
    return reader, events


def names(files):
    return lambda r: r.SetFileNames(st.string_array(files))


def pattern(p, first, last):
    def setup(r):
        r.SetFilePattern(p)
        r.SetFileRange(first, last)
    return setup


expect_error("missing FileName", lambda r: r.SetFileName(missing), missing, "no such file",
             code=vtk.vtkErrorCode.FileNotFoundError)
expect_error("first file missing", names([missing] + good), missing, "no such file",
             code=vtk.vtkErrorCode.FileNotFoundError)
expect_error("later file missing", names(good[:1] + [missing]), missing, "no such file",
             "slice 1", code=vtk.vtkErrorCode.FileNotFoundError)
expect_error("corrupt first file", names([garbage] + good), garbage,
             code=vtk.vtkErrorCode.UnrecognizedFileTypeError)
expect_error("corrupt later file", names(good + [garbage]), garbage, "slice 3")
expect_error("corrupt single file", lambda r: r.SetFileName(garbage), garbage)
expect_error("truncated pixels", names([truncated, truncated]), truncated, "slice 0",
             code=vtk.vtkErrorCode.FileFormatError)
expect_error("size differs", names(good + [small]), small, "size", "16x8", "16x10",
             code=vtk.vtkErrorCode.FileFormatError)
expect_error("channels differ", names(good[:2] + [rgb]), rgb, "channel")
expect_error("type differs", names(good[:1] + [eight_bit]), eight_bit, "pixel type", "uint8")
expect_error("subimage size differs", lambda r: r.SetFileName(bad_pages), bad_pages,
             "subimage 1", "size")
expect_error("empty list", names([]), "empty list", code=vtk.vtkErrorCode.UserError)
expect_error("empty file name in list", names([good[0], ""]), "entry 1")
expect_error("a directory in a list", names([good[0], empty_dir]), empty_dir, "directory")
nothing = os.path.join(out_dir, "nothing_%04d.png")
expect_error("pattern matches nothing", pattern(nothing, 0, 9), nothing, "matches no file",
             "nothing_0000.png")
expect_error("pattern with a gap", pattern(os.path.join(out_dir, "good_%d.png"), 0, 4),
             os.path.join(out_dir, "good_3.png"), "no such file")
for bad in ("slice_%s.png", "slice_%d_%d.png", "slice.png", "slice_%f.png", "slice_%"):
    expect_error("invalid pattern " + bad, pattern(os.path.join(out_dir, bad), 0, 1), bad,
                 "invalid")
expect_error("reversed range", pattern(os.path.join(out_dir, "good_%d.png"), 2, 0),
             "first > last")
expect_error("huge range", pattern(os.path.join(out_dir, "good_%d.png"), 0, 2 ** 30),
             "more than 2^20", code=vtk.vtkErrorCode.UserError)
expect_error("directory without images", lambda r: r.SetFileName(empty_dir), empty_dir,
             "no image file")
expect_error("no input", lambda r: None, "No input", code=vtk.vtkErrorCode.NoFileNameError)
expect_error("component out of range", lambda r: (r.SetFileNames(st.string_array([rgb])),
                                                   r.SetComponent(3)), rgb, "Component 3")

# Downstream filters run on the empty image without failing or crashing (at information
# time and at read time).
for bad_list in ([missing], good + [small]):
    reader = st.vtkOIIOImageStackReader()
    events = st.Events(reader)
    reader.SetFileNames(st.string_array(bad_list))
    shift = vtk.vtkImageShiftScale()
    shift.SetInputConnection(reader.GetOutputPort())
    shift.SetScale(2.0)
    cast = vtk.vtkImageCast()
    cast.SetInputConnection(shift.GetOutputPort())
    cast.SetOutputScalarTypeToFloat()
    downstream = st.Events(cast)
    executive = st.Events(reader.GetExecutive())
    cast.Update()
    st.check(events.errors and cast.GetOutput().GetNumberOfPoints() == 0,
             "downstream of a failed read: %s, %d points" % (
                 events.errors, cast.GetOutput().GetNumberOfPoints()))
    st.check(not downstream.errors, "downstream errors: %s" % downstream.errors)
    # A failure at information time lets the request succeed (empty whole extent); one
    # at read time fails it, so that downstream filters do not run on missing data.
    failed_request = any("returned failure" in e for e in executive.errors)
    st.check(failed_request == (bad_list != [missing]), "request failure %s: %s" % (
        bad_list, executive.errors))

# The output of an earlier good read is emptied by a failed one, and fixing the input
# recovers; the same goes for a failure at read time (not information time).
reader = st.vtkOIIOImageStackReader()
events = st.Events(reader)
reader.SetFileNames(st.string_array(good))
reader.Update()
st.check(not events.errors and reader.GetOutput().GetNumberOfPoints() == W * H * 3 and
         reader.GetErrorCode() == 0, "good read")
for bad_list, bad_file in (([missing], missing), (good + [small], small)):
    events.clear()
    reader.SetFileNames(st.string_array(bad_list))
    reader.Update()
    st.check(any(bad_file in e for e in events.errors), "error naming %s: %s" % (
        bad_file, events.errors))
    st.check(reader.GetOutput().GetNumberOfPoints() == 0, "output kept after a failure")
    st.check(reader.GetNumberOfSlices() == (0 if bad_file == missing else 4), "slice count")
    events.clear()
    reader.SetFileNames(st.string_array(good))
    reader.Update()
    st.check(not events.errors and reader.GetOutput().GetNumberOfPoints() == W * H * 3 and
             reader.GetErrorCode() == 0, "no recovery after fixing the input: %s" % events.errors)
print("ok")
