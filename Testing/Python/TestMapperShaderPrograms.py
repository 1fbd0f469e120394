"""The mapper's own cache of slab shader programs (issue 19 part 4): bounded, evicting the
least recently used, the frames unchanged.

usage: TestMapperShaderPrograms.py

On the 8-bit phantom (48^3, sharp TF, early ray termination off; with back-sample reuse
entry, slice and exit programs, with clipping planes entry and slice programs),
seven states that each need their own programs (0-6 clipping planes) are drawn in turn
with the default capacity, then with MaximumShaderPrograms 4 and 1 (one program: every
pass evicts the one before it, within the frame). Asserted: the default keeps the states'
programs (revisiting them compiles nothing), a smaller capacity keeps at most that many
(GetNumberOfShaderPrograms) and compiles the evicted ones again when they come back
(GetShaderProgramCompileCount), every frame identical to the default capacity's frame of
the same state, ReleaseGraphicsResources leaves no program, no OpenGL error, no warning or
error.
"""
import sys

import numpy as np
import vtk
from vtk.util import numpy_support

from preintegration import reference as R
from preintegration import vtkPreIntegratedVolumeMapper

STATES = 7  # 0..6 clipping planes


class Messages:
    """Every warning and error VTK reports (the output window's text)."""

    def __init__(self):
        self.window = vtk.vtkStringOutputWindow()
        vtk.vtkOutputWindow.SetInstance(self.window)

    def text(self):
        return self.window.GetOutput().strip()


def scene():
    img = R.phantom_volume((48, 48, 48), "uint8")
    win = vtk.vtkRenderWindow()
    win.SetSize(120, 120)
    win.SetMultiSamples(0)
    ren = vtk.vtkRenderer()
    win.AddRenderer(ren)
    m = vtkPreIntegratedVolumeMapper()
    m.AutoAdjustSampleDistancesOff()
    m.CheckGLErrorsOn()
    m.EarlyRayTerminationOff()  # (its rest after a frame changes the slice pass's variant)
    m.SetInputData(img)
    vol = vtk.vtkVolume()
    vol.SetMapper(m)
    vol.SetProperty(R.phantom_sharp_property(img))
    ren.AddVolume(vol)
    ren.ResetCamera()
    ren.GetActiveCamera().Azimuth(30)
    ren.GetActiveCamera().Elevation(20)
    ren.ResetCameraClippingRange()
    return win, m


def draw(win, m, state):
    planes = vtk.vtkPlaneCollection()
    for i in range(state):
        p = vtk.vtkPlane()
        p.SetOrigin(30 - 2 * i, 20 + i, 24)
        p.SetNormal(np.cos(1.1 * i), np.sin(1.1 * i), 0.2)
        planes.AddItem(p)
    if state:
        m.SetClippingPlanes(planes)
    else:
        m.RemoveAllClippingPlanes()
    win.Render()
    arr = vtk.vtkUnsignedCharArray()
    w, h = win.GetSize()
    win.GetPixelData(0, 0, w - 1, h - 1, 0, arr, 0)
    return numpy_support.vtk_to_numpy(arr).copy()


def main():
    messages = Messages()
    failures = []

    def check(what, ok):
        print(("ok    " if ok else "FAIL  ") + what)
        if not ok:
            failures.append(what)

    win, m = scene()
    check("default capacity 24", m.GetMaximumShaderPrograms() == 24)
    reference = [draw(win, m, s) for s in range(STATES)]
    kept, compiled = m.GetNumberOfShaderPrograms(), m.GetShaderProgramCompileCount()
    check("the default keeps every state's programs (%d kept, %d compiled)" % (kept, compiled),
          kept == compiled and kept >= STATES)
    again = [draw(win, m, s) for s in range(STATES)]
    check("revisiting compiles nothing (%d)" % m.GetShaderProgramCompileCount(),
          m.GetShaderProgramCompileCount() == compiled)
    check("revisited frames identical",
          all(np.array_equal(a, b) for a, b in zip(reference, again)))
    check("a frame shows the volume", int((reference[0] > 40).sum()) > 1000)
    for capacity in (4, 1):
        m.SetMaximumShaderPrograms(capacity)
        before = m.GetShaderProgramCompileCount()
        frames = [draw(win, m, s) for s in range(STATES)] + [draw(win, m, 0)]
        kept = m.GetNumberOfShaderPrograms()
        check("capacity %d: %d programs kept" % (capacity, kept), 1 <= kept <= capacity)
        check("capacity %d: evicted programs compiled again (%d more)"
              % (capacity, m.GetShaderProgramCompileCount() - before),
              m.GetShaderProgramCompileCount() - before >= STATES + 1)
        same = [np.array_equal(f, reference[s % STATES]) for s, f in enumerate(frames)]
        check("capacity %d: every frame identical to the default's (%s)"
              % (capacity, "".join("=" if s else "x" for s in same)), all(same))
    m.ReleaseGraphicsResources(win)
    check("no program after ReleaseGraphicsResources (%d)" % m.GetNumberOfShaderPrograms(),
          m.GetNumberOfShaderPrograms() == 0)
    check("no OpenGL error (%d)" % m.GetGLErrorCount(), m.GetGLErrorCount() == 0)
    check("no VTK warning or error%s" % (": " + messages.text()[:300] if messages.text() else ""),
          not messages.text())
    for f in failures:
        print("FAILURE: " + f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
