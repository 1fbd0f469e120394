"""A new input every frame (a time series) and a transfer function changed every frame.

usage: TestMapperTimeSeries.py

A time step of the texture's size and type is written into the texture the mapper has,
and a changed transfer function's table into the table texture it has (issue 19: a new
texture cost llvmpipe an allocation whose pages the kernel zeroed, most of a step's
cost); 8-bit data is widened a few slices at a time. None of that may change a picture.
On the phantom (48^3, 120 x 120), asserted for unsigned char (widened to 16 bits, and
kept 8-bit), short, unsigned short, float and double (converted to float):

- five time steps, each a new vtkImageData (the phantom shifted by a voxel per step), and
  a step of another size, then of another type, rendered by one mapper: each frame is the
  picture of a new mapper given that step alone, exactly;
- a transfer function alternated between two opacity peaks for six frames: each frame is
  the picture of a new mapper with that function, exactly (with early ray termination as
  that frame had it: where few rays end, a change keeps termination resting up to 3
  frames), and the table textures take the same memory throughout (nothing piles up);
- the volume texture's memory is that of one step after the series, and after
  ReleaseGraphicsResources the mapper holds none of the steps' arrays;
- no OpenGL error, no VTK error or warning but the double input's conversion warning.
"""
import sys

import numpy as np
import vtk
from vtk.util import numpy_support

from preintegration import reference as R
from preintegration import vtkPreIntegratedVolumeMapper
from TestMapperSoak import Messages

N = 48
SIZE = (120, 120)
TYPES = ("uint8", "uint8-8bit", "int16", "uint16", "float32", "float64")


def step(base, shift, n=None):
    """The phantom shifted by shift voxels along x (a new image), or n^3 if n is given."""
    if n is not None:
        return R.as_scalar_type(R.phantom_volume((n, n, n)), str(
            numpy_support.vtk_to_numpy(base.GetPointData().GetScalars()).dtype))
    dims = base.GetDimensions()
    a = numpy_support.vtk_to_numpy(base.GetPointData().GetScalars())
    a = np.roll(a.reshape(dims[2], dims[1], dims[0]), shift, axis=2)
    out = vtk.vtkImageData()
    out.CopyStructure(base)
    arr = numpy_support.numpy_to_vtk(np.ascontiguousarray(a).reshape(-1), deep=1,
                                     array_type=base.GetPointData().GetScalars().GetDataType())
    arr.SetName("scalars")
    out.GetPointData().SetScalars(arr)
    return out


def mapper(eight_bit):
    m = vtkPreIntegratedVolumeMapper()
    m.AutoAdjustSampleDistancesOff()
    m.CheckGLErrorsOn()
    if eight_bit:
        m.PromoteEightBitScalarsOff()
    return m


def fresh(scene, image, eight_bit, terminate=True):
    """The picture of a new mapper given image alone (early ray termination on or off)."""
    m = mapper(eight_bit)
    m.SetEarlyRayTermination(terminate)
    m.SetInputData(image)
    scene.volume.SetMapper(m)
    scene.window.Render()
    img = R.grab_rgb(scene.window)
    errors = m.GetGLErrorCount()
    scene.volume.SetMapper(None)
    m.ReleaseGraphicsResources(scene.window)
    return img, errors


def run_type(name, checks):
    eight_bit = name.endswith("-8bit")
    dtype = name.split("-")[0]
    base = R.standard_scene("rt", "sharp", SIZE, N)
    base.image = R.as_scalar_type(R.phantom_volume((N, N, N)), dtype)
    prop = R.phantom_sharp_property(base.image)
    base.volume.SetProperty(prop)
    steps = [step(base.image, s) for s in range(5)]
    steps.append(step(base.image, 0, n=40))  # another size
    other = "int16" if dtype != "int16" else "uint16"
    steps.append(R.as_scalar_type(steps[0], other))  # another type
    counts = [s.GetPointData().GetScalars().GetReferenceCount() for s in steps]
    m = mapper(eight_bit)
    series, errors = [], 0
    for s in steps:
        m.SetInputData(s)
        base.volume.SetMapper(m)
        base.window.Render()
        series.append(R.grab_rgb(base.window))
    errors += m.GetGLErrorCount()
    volume_bytes = m.GetVolumeTextureMemorySize()
    base.volume.SetMapper(None)
    m.ReleaseGraphicsResources(base.window)
    after = [s.GetPointData().GetScalars().GetReferenceCount() for s in steps]
    checks.append(("%s: after ReleaseGraphicsResources the mapper holds no step's scalars "
                   "(references %s, before %s)" % (name, after, counts), after == counts))
    worst = min(R.psnr(a, fresh(base, s, eight_bit)[0]) for a, s in zip(series, steps))
    print("%-10s time steps: worst frame vs a new mapper %.2f dB" % (name, worst))
    checks.append(("%s: every time step is a new mapper's picture" % name,
                   worst == float("inf")))
    last = steps[-1]
    texel = 1 if (eight_bit and other == "uint8") else {"int16": 2, "uint16": 2}.get(other, 4)
    expected = last.GetNumberOfPoints() * texel
    checks.append(("%s: the volume texture is one step's (%d bytes, expected %d)"
                   % (name, volume_bytes, expected), volume_bytes == expected))

    # The transfer function alternated: each frame a new mapper's picture with it.
    otf = prop.GetScalarOpacity()
    node = [0.0] * 4
    otf.GetNodeValue(1, node)
    peaks = (node[1], 0.5 * node[1])
    m = mapper(eight_bit)
    m.SetInputData(steps[0])
    base.volume.SetMapper(m)
    frames, table_bytes = [], []
    for i in range(6):
        node[1] = peaks[i % 2]
        otf.SetNodeValue(1, node)
        base.window.Render()
        frames.append((R.grab_rgb(base.window), m.GetLastEarlyRayTermination()))
        table_bytes.append(m.GetTableTextureMemorySize())
    errors += m.GetGLErrorCount()
    base.volume.SetMapper(None)
    m.ReleaseGraphicsResources(base.window)
    worst = float("inf")
    for i in range(2):
        node[1] = peaks[i]
        otf.SetNodeValue(1, node)
        for terminate in (True, False):
            ref, e = fresh(base, steps[0], eight_bit, terminate)
            errors += e
            worst = min([worst] + [R.psnr(f, ref) for f, t in frames[i::2] if t == terminate])
    print("%-10s transfer function changes: worst frame %.2f dB, table bytes %s"
          % (name, worst, table_bytes))
    checks.append(("%s: every changed function is a new mapper's picture" % name,
                   worst == float("inf")))
    checks.append(("%s: the table textures do not pile up" % name,
                   len(set(table_bytes)) == 1 and table_bytes[0] > 0))
    checks.append(("%s: no OpenGL error" % name, errors == 0))


def main():
    messages = Messages()
    checks = []
    for name in TYPES:
        run_type(name, checks)
        text = messages.take()
        expected = (name == "float64" and "converted to float" in text and
                    "error" not in text.lower())
        print("%-10s VTK messages: %d lines" % (name, len(text.splitlines())))
        checks.append(("%s: no VTK message%s" % (
            name, " but the conversion warning" if name == "float64" else ""),
            not text or expected))
    for c, ok in checks:
        print("%-4s %s" % ("ok" if ok else "FAIL", c))
    return 0 if all(ok for _, ok in checks) else 1


if __name__ == "__main__":
    sys.exit(main())
