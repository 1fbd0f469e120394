"""Every vtkOIIOImageStackReader error: an ErrorEvent whose message names the offending file
(or pattern/directory) and the reason, an empty output (also after an earlier good read),
no crash, and recovery once the input is fixed."""
import os

import numpy as np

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


def expect_error(what, setup, *needles):
    """Runs a fresh reader configured by setup(reader); checks the error and empty output."""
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
    print("ok: %s -> %s" % (what, message))
    return reader, events


def names(files):
    return lambda r: r.SetFileNames(st.string_array(files))


def pattern(p, first, last):
    def setup(r):
        r.SetFilePattern(p)
        r.SetFileRange(first, last)
    return setup


expect_error("missing FileName", lambda r: r.SetFileName(missing), missing, "no such file")
expect_error("first file missing", names([missing] + good), missing, "no such file")
expect_error("later file missing", names(good[:1] + [missing]), missing, "no such file",
             "slice 1")
expect_error("corrupt first file", names([garbage] + good), garbage)
expect_error("corrupt later file", names(good + [garbage]), garbage, "slice 3")
expect_error("corrupt single file", lambda r: r.SetFileName(garbage), garbage)
expect_error("truncated pixels", names([truncated, truncated]), truncated, "slice 0")
expect_error("size differs", names(good + [small]), small, "size", "16x8", "16x10")
expect_error("channels differ", names(good[:2] + [rgb]), rgb, "channel")
expect_error("type differs", names(good[:1] + [eight_bit]), eight_bit, "pixel type", "uint8")
expect_error("subimage size differs", lambda r: r.SetFileName(bad_pages), bad_pages,
             "subimage 1", "size")
expect_error("empty list", names([]), "empty list")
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
expect_error("directory without images", lambda r: r.SetFileName(empty_dir), empty_dir,
             "no image file")
expect_error("no input", lambda r: None, "No input")
expect_error("component out of range", lambda r: (r.SetFileNames(st.string_array([rgb])),
                                                   r.SetComponent(3)), rgb, "Component 3")

# The output of an earlier good read is emptied by a failed one, and fixing the input
# recovers; the same goes for a failure at read time (not information time).
reader = st.vtkOIIOImageStackReader()
events = st.Events(reader)
reader.SetFileNames(st.string_array(good))
reader.Update()
st.check(not events.errors and reader.GetOutput().GetNumberOfPoints() == W * H * 3, "good read")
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
    st.check(not events.errors and reader.GetOutput().GetNumberOfPoints() == W * H * 3,
             "no recovery after fixing the input: %s" % events.errors)
print("ok")
