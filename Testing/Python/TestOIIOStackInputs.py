"""The ways vtkOIIOImageStackReader finds its slices, and their precedence: an explicit
list (in its order), a printf pattern with a range (including a literal '%%'), a directory
in natural order (slice2 < slice10; non-images, hidden files and subdirectories skipped),
a multi-page TIFF and a multi-part EXR (each subimage a slice), a single image.
Precedence FileNames > FilePattern > FileName, with a warning naming what is ignored;
changing the FileNames array re-executes the reader."""
import os

import numpy as np

import stack_testing as st

W, H = 20, 12
rng = np.random.RandomState(5)
out_dir = st.temp_dir("OIIOStackInputs")


def slice_pixels():
    return rng.randint(0, 65536, size=(H, W, 1)).astype(np.uint16)


def run(reader, expected_mode):
    events = st.Events(reader)
    reader.Update()
    st.check(not events.errors, "unexpected errors: %s" % events.errors)
    st.check(reader.GetInputModeAsString() == expected_mode, "input mode %s, expected %s" % (
        reader.GetInputModeAsString(), expected_mode))
    return st.to_numpy(reader.GetOutput()), events


def check_slices(arr, expected, what):
    expected = st.upright(np.stack(expected))
    st.check(arr is not None and arr.shape == expected.shape, "%s: shape %s, expected %s" % (
        what, None if arr is None else arr.shape, expected.shape))
    for k in range(expected.shape[0]):
        st.check(np.array_equal(arr[k], expected[k]), "%s: slice %d differs" % (what, k))


# --- An explicit list, read in the given (not sorted) order. ---------------------------
pixels = {}
for n in (3, 1, 2):
    path = os.path.join(out_dir, "list_%d.tif" % n)
    pixels[path] = slice_pixels()
    st.write_image(path, pixels[path], "uint16")
order = [os.path.join(out_dir, "list_%d.tif" % n) for n in (3, 1, 2)]
reader = st.vtkOIIOImageStackReader()
reader.SetFileNames(st.string_array(order))
arr, _ = run(reader, "FileNames")
check_slices(arr, [pixels[p] for p in order], "file list")
st.check(reader.GetSliceName(1) == order[1], "GetSliceName(1) = %r" % reader.GetSliceName(1))

# Changing the array (and calling Modified) re-executes with the new list.
names = reader.GetFileNames()
names.SetValue(0, order[2])
names.Modified()
arr, _ = run(reader, "FileNames")
check_slices(arr, [pixels[order[2]], pixels[order[1]], pixels[order[2]]], "modified file list")

# --- A pattern with a range; "%%" is a literal percent sign. --------------------------
pattern_pixels = {}
for n in range(2, 8):
    path = os.path.join(out_dir, "pct%%_%03d.png" % n)
    pattern_pixels[n] = slice_pixels()
    st.write_image(path, pattern_pixels[n], "uint16")
reader = st.vtkOIIOImageStackReader()
reader.SetFilePattern(os.path.join(out_dir, "pct%%_%03d.png"))
reader.SetFileRange(3, 6)
arr, _ = run(reader, "FilePattern")
check_slices(arr, [pattern_pixels[n] for n in range(3, 7)], "pattern [3, 6]")
st.check(reader.GetSliceName(0) == os.path.join(out_dir, "pct%_003.png"),
         "pattern slice 0 is %r" % reader.GetSliceName(0))
reader.SetFileRange(7, 7)
arr, _ = run(reader, "FilePattern")
check_slices(arr, [pattern_pixels[7]], "pattern [7, 7]")

# --- A directory in natural order. ------------------------------------------------------
d = os.path.join(out_dir, "dir")
os.makedirs(os.path.join(d, "sub.png"))  # a directory named like an image: skipped
dir_pixels = {}
for leaf, number in (("slice10.png", 10), ("slice2.png", 2), ("slice1.png", 1),
                     ("Slice003.png", 3), ("slice9.png", 9)):
    dir_pixels[number] = slice_pixels()
    st.write_image(os.path.join(d, leaf), dir_pixels[number], "uint16")
with open(os.path.join(d, "notes.txt"), "w") as f:
    f.write("not an image\n")
# Hidden and of another size: reading it would be an error.
st.write_image(os.path.join(d, ".thumbnail.png"), np.zeros((4, 4, 1), np.uint16), "uint16")
reader = st.vtkOIIOImageStackReader()
reader.SetFileName(d)
arr, _ = run(reader, "Directory")
check_slices(arr, [dir_pixels[n] for n in (1, 2, 3, 9, 10)], "directory")
st.check(os.path.basename(reader.GetSliceName(4)) == "slice10.png", "natural order")

nc = st.vtkOIIOImageStackReader.NaturalCompare
for a, b in (("slice2", "slice10"), ("a1b2", "a1b10"), ("img9.png", "IMG10.png"),
             ("s01", "s1"), ("x", "x0"), ("a", "b")):
    st.check(nc(a, b) < 0 and nc(b, a) > 0, "NaturalCompare(%r, %r) = %d" % (a, b, nc(a, b)))
st.check(nc("same10", "same10") == 0, "NaturalCompare equal")

# --- Multi-page TIFF and multi-part EXR: each subimage is a slice. ----------------------
pages = [slice_pixels() for _ in range(4)]
tif = os.path.join(out_dir, "pages.tif")
st.write_multi_image(tif, pages, "uint16")
reader = st.vtkOIIOImageStackReader()
reader.SetFileName(tif)
arr, _ = run(reader, "MultiImageFile")
check_slices(arr, pages, "multi-page TIFF")
st.check(reader.GetSliceName(2) == tif + "[subimage 2]", "subimage name %r" % reader.GetSliceName(2))

parts = [rng.standard_normal((H, W, 1)).astype(np.float32) for _ in range(3)]
exr = os.path.join(out_dir, "parts.exr")
st.write_multi_image(exr, parts, "float")
reader = st.vtkOIIOImageStackReader()
reader.SetFileName(exr)
arr, _ = run(reader, "MultiImageFile")
check_slices(arr, parts, "multi-part EXR")

# A single ordinary image is a one-slice volume.
reader = st.vtkOIIOImageStackReader()
reader.SetFileName(order[0])
arr, _ = run(reader, "MultiImageFile")
check_slices(arr, [pixels[order[0]]], "single image")

# --- Precedence: FileNames > FilePattern > FileName, not silently. ---------------------
reader = st.vtkOIIOImageStackReader()
reader.SetFileName(d)
reader.SetFilePattern(os.path.join(out_dir, "pct%%_%03d.png"))
reader.SetFileRange(2, 3)
reader.SetFileNames(st.string_array(order[:1]))
arr, events = run(reader, "FileNames")
check_slices(arr, [pixels[order[0]]], "precedence: list")
st.check(len(events.warnings) == 1 and "FilePattern" in events.warnings[0] and
         "FileName" in events.warnings[0], "warning about ignored inputs: %s" % events.warnings)
reader.SetFileNames(None)
arr, events = run(reader, "FilePattern")
check_slices(arr, [pattern_pixels[2], pattern_pixels[3]], "precedence: pattern")
st.check(any("FileName" in w for w in events.warnings), "warning: %s" % events.warnings)
reader.SetFilePattern(None)
arr, events = run(reader, "Directory")
check_slices(arr, [dir_pixels[n] for n in (1, 2, 3, 9, 10)], "precedence: directory")
st.check(not events.warnings, "no warning expected: %s" % events.warnings)
print("ok")
