"""vtkOIIOImageStackReader streams: RequestInformation reads headers only (a file whose
pixels are cut off passes UpdateInformation), RequestData reads only the slices of the
requested update extent (slices outside it may be missing or corrupt), one progress event
per slice, sub-extents in y too, and vtkImageDataStreamer reassembles the whole volume."""
import os

import numpy as np
import vtk

import stack_testing as st

W, H, N = 24, 18, 12
rng = np.random.RandomState(11)
out_dir = st.temp_dir("OIIOStackStreaming")
volume = rng.randint(0, 65536, size=(N, H, W, 1)).astype(np.uint16)
files = []
for k in range(N):
    files.append(os.path.join(out_dir, "s_%02d.tif" % k))
    st.write_image(files[-1], volume[k], "uint16", {"compression": "none"})
expected_vtk = st.upright(volume)  # (z, y, x, 1) in VTK index order

# Slice 9 is deleted and slice 1 is cut in the middle of its pixels.
os.remove(files[9])
with open(files[1], "r+b") as f:
    f.truncate(os.path.getsize(files[1]) // 2)

reader = st.vtkOIIOImageStackReader()
events = st.Events(reader)
reader.SetFileNames(st.string_array(files))

# Information without pixels: the whole extent is known, nothing is reported wrong.
reader.UpdateInformation()
info = reader.GetOutputInformation(0)
whole = info.Get(vtk.vtkStreamingDemandDrivenPipeline.WHOLE_EXTENT())
st.check(tuple(whole) == (0, W - 1, 0, H - 1, 0, N - 1), "whole extent %s" % (whole,))
st.check(not events.errors, "UpdateInformation read pixels? %s" % events.errors)
st.check(info.Get(vtk.vtkAlgorithm.CAN_PRODUCE_SUB_EXTENT()) == 1, "CAN_PRODUCE_SUB_EXTENT")

# Even the first slice's pixels are not read for information: with the cut-off file first,
# UpdateInformation is clean and only Update fails.
first_cut = st.vtkOIIOImageStackReader()
first_events = st.Events(first_cut)
first_cut.SetFileNames(st.string_array([files[1], files[2]]))
first_cut.UpdateInformation()
st.check(not first_events.errors, "information read pixels: %s" % first_events.errors)
st.check(tuple(first_cut.GetOutputInformation(0).Get(
    vtk.vtkStreamingDemandDrivenPipeline.WHOLE_EXTENT())) == (0, W - 1, 0, H - 1, 0, 1),
    "whole extent with a cut-off first file")
first_cut.Update()
st.check(any(files[1] in e for e in first_events.errors), "cut-off first file not reported")

# A VOI downstream: only slices 4..6 (and rows 3..10) are read.
voi = vtk.vtkExtractVOI()
voi.SetInputConnection(reader.GetOutputPort())
voi.SetVOI(2, 20, 3, 10, 4, 6)
voi.Update()
st.check(not events.errors, "errors for a sub-extent: %s" % events.errors)
got = st.to_numpy(reader.GetOutput())
st.check(reader.GetOutput().GetExtent() == (2, 20, 3, 10, 4, 6),
         "reader produced extent %s" % (reader.GetOutput().GetExtent(),))
st.check(np.array_equal(got, expected_vtk[4:7, 3:11, 2:21]), "sub-extent values differ")
st.check(np.array_equal(st.to_numpy(voi.GetOutput()), expected_vtk[4:7, 3:11, 2:21]),
         "VOI output differs")
# One progress event per slice read (1/3, 2/3, 1), apart from the executive's 0 and 1.
inner = sorted(p for p in events.progress if 0.0 < p < 1.0)
st.check(len(inner) == 2 and abs(inner[0] - 1 / 3) < 1e-9 and abs(inner[1] - 2 / 3) < 1e-9,
         "progress events %s" % events.progress)

# The same in y with FileLowerLeft (file rows map directly to y), through the executive.
reader.SetFileLowerLeft(1)
events.clear()
reader.UpdateExtent((0, W - 1, 0, 5, 10, 11))
st.check(not events.errors, "errors: %s" % events.errors)
st.check(np.array_equal(st.to_numpy(reader.GetOutput()), volume[10:12, 0:6]),
         "lower-left sub-extent differs")
reader.SetFileLowerLeft(0)

# Requesting everything reaches the broken slices: an error names the first one.
events.clear()
reader.UpdateWholeExtent()
st.check(any(files[1] in e for e in events.errors), "no error for %s: %s" % (
    files[1], events.errors))
st.check(reader.GetOutput().GetNumberOfPoints() == 0, "output not empty after the error")

# vtkImageDataStreamer over an intact stack: several executions, one exact volume.
st.write_image(files[9], volume[9], "uint16")
st.write_image(files[1], volume[1], "uint16")
reader = st.vtkOIIOImageStackReader()
reader.SetFileNames(st.string_array(files))
executions = []
reader.AddObserver("EndEvent", lambda o, e: executions.append(o.GetOutput().GetExtent()))
streamer = vtk.vtkImageDataStreamer()
streamer.SetInputConnection(reader.GetOutputPort())
streamer.SetNumberOfStreamDivisions(4)
translator = vtk.vtkExtentTranslator()
translator.SetSplitModeToZSlab()  # pieces of whole slices
streamer.SetExtentTranslator(translator)
streamer.Update()
st.check(len(executions) == 4, "reader executed %d times for 4 divisions" % len(executions))
st.check(all(e[:4] == (0, W - 1, 0, H - 1) and e[5] - e[4] + 1 == N // 4 for e in executions),
         "pieces are not slabs of %d slices: %s" % (N // 4, executions))
st.check(np.array_equal(st.to_numpy(streamer.GetOutput()), expected_vtk),
         "streamed volume differs")
print("ok: pieces %s" % executions)
