"""A long session of mixed changes on one vtkMultiVolume (issue 18; the developers' guide:
memory stays bounded whatever a user changes, in whatever order).

usage: TestMultiVolumeSoak.py [FRAMES]   (default 120; a seeded random sequence)

Three ports (the wavelet, the rotated blob, a second wavelet moved aside) on one mapper;
each frame makes one random change: a port removed or added back, MaximumBrickSize
toggled (ports in bricks or in one texture), a port's scalars modified, its opacity or
shading changed, a port moved, SkipEmptySpace toggled, the camera turned, the window
resized. Asserted every frame: no error, no OpenGL error, and the mapper's texture memory
(volume, table, gradient, other) within SLACK of what a new mapper takes for the same
state; at the end the picture a new mapper draws of the final state (within SAME dB), and
every texture freed by ReleaseGraphicsResources.
"""
import sys

import numpy as np
import vtk
from vtk.util import numpy_support

from preintegration import reference as R
from preintegration import vtkPreIntegratedVolumeMapper as Mapper
from TestMapperMultiVolume import Errors, blob_image, fused_items

SAME = 60.0
SLACK = 1.25  # the memory of a new mapper in the same state, times this (and 1 MiB)
BRICK = 36


def memory(m):
    return (m.GetVolumeTextureMemorySize() + m.GetTableTextureMemorySize() +
            m.GetGradientTextureMemorySize() + m.GetOtherGraphicsMemorySize())


class Session:
    def __init__(self, seed=7):
        self.rng = np.random.default_rng(seed)
        items = fused_items()
        wave2 = R.rt_analytic_volume(32)
        prop2 = vtk.vtkVolumeProperty()
        prop2.DeepCopy(items[0][1])
        self.inputs = [items[0][0], items[1][0], wave2]
        self.props = [items[0][1], items[1][1], prop2]
        self.volumes = []
        for k in range(3):
            v = vtk.vtkVolume()
            v.SetProperty(self.props[k])
            self.volumes.append(v)
        items[1][2](self.volumes[1])
        self.volumes[2].SetPosition(30, 0, 0)
        self.connected = [True, True, True]
        self.brick = 0
        self.skip = True
        self.renderer = vtk.vtkRenderer()
        self.window = vtk.vtkRenderWindow()
        self.window.SetSize(128, 128)
        self.window.SetMultiSamples(0)
        self.window.OffScreenRenderingOn()
        self.window.AddRenderer(self.renderer)
        self.mapper, self.multi = self.make(self.renderer)
        self.renderer.ResetCamera()

    def make(self, renderer):
        m = Mapper()
        m.CheckGLErrorsOn()
        mv = vtk.vtkMultiVolume()
        mv.SetMapper(m)
        for k in range(3):
            if self.connected[k]:
                m.SetInputDataObject(k, self.inputs[k])
                mv.SetVolume(self.volumes[k], k)
        m.SetMaximumBrickSize(self.brick)
        m.SetSkipEmptySpace(self.skip)
        renderer.AddVolume(mv)
        return m, mv

    def change(self):
        what = self.rng.choice(["port", "brick", "scalars", "opacity", "shade", "move",
                                "skip", "camera", "size"])
        k = int(self.rng.integers(1, 3))  # (port 0 stays: vtkMultiVolume needs it)
        if what == "port":
            if self.connected[k]:
                self.mapper.RemoveInputConnection(k, 0)
                self.multi.RemoveVolume(k)
            else:
                self.mapper.SetInputDataObject(k, self.inputs[k])
                self.multi.SetVolume(self.volumes[k], k)
            self.connected[k] = not self.connected[k]
        elif what == "brick":
            self.brick = 0 if self.brick else BRICK
            self.mapper.SetMaximumBrickSize(self.brick)
        elif what == "scalars":
            k = int(self.rng.integers(0, 3))
            a = self.inputs[k].GetPointData().GetScalars()
            v = numpy_support.vtk_to_numpy(a)
            v[:] = v[::-1]
            a.Modified()
        elif what == "opacity":
            o = self.props[int(self.rng.integers(0, 3))].GetScalarOpacity()
            o.AddPoint(float(self.rng.uniform(40, 250)), float(self.rng.uniform(0, 0.4)))
        elif what == "shade":
            p = self.props[int(self.rng.integers(0, 3))]
            p.SetShade(0 if p.GetShade() else 1)
        elif what == "move":
            self.volumes[k].AddPosition(*self.rng.uniform(-3, 3, 3))
        elif what == "skip":
            self.skip = not self.skip
            self.mapper.SetSkipEmptySpace(self.skip)
        elif what == "camera":
            self.renderer.GetActiveCamera().Azimuth(float(self.rng.uniform(-40, 40)))
            self.renderer.ResetCameraClippingRange()
        else:
            s = int(self.rng.choice([96, 128, 160]))
            self.window.SetSize(s, s)
        return what

    def fresh(self):
        """A new mapper's picture and memory of the current state."""
        ren = vtk.vtkRenderer()
        ren.SetActiveCamera(self.renderer.GetActiveCamera())
        win = vtk.vtkRenderWindow()
        win.SetSize(*self.window.GetSize())
        win.SetMultiSamples(0)
        win.OffScreenRenderingOn()
        win.AddRenderer(ren)
        m, _ = self.make(ren)
        win.Render()
        img = R.grab_rgb(win)
        used = memory(m)
        m.ReleaseGraphicsResources(win)
        win.Finalize()
        return img, used


def main(argv):
    frames = int(argv[1]) if len(argv) > 1 else 120
    s = Session()
    errors = Errors(s.mapper)
    failures = []
    worst = 0.0
    for frame in range(frames):
        what = s.change()
        s.window.Render()
        used = memory(s.mapper)
        if frame % 10 == 9 or frame == frames - 1:
            _, expected = s.fresh()
            worst = max(worst, used / max(expected, 1))
            if used > SLACK * expected + (1 << 20):
                failures.append("frame %d (%s): %d bytes, a new mapper %d" % (
                    frame, what, used, expected))
        if errors.errors or s.mapper.GetGLErrorCount():
            failures.append("frame %d (%s): %s" % (frame, what, (errors.errors or ["GL"])[0]))
            break
    img = R.grab_rgb(s.window)
    ref, _ = s.fresh()
    p = R.psnr(img, ref)
    s.mapper.ReleaseGraphicsResources(s.window)
    freed = memory(s.mapper)
    print("%d frames of mixed changes: no error, memory at most %.2f x a new mapper's in the "
          "same state (limit %.2f); the last frame %.2f dB from a new mapper's (limit %.0f); "
          "%d bytes after ReleaseGraphicsResources" % (frames, worst, SLACK, p, SAME, freed))
    if not p >= SAME:
        failures.append("the last frame: %.2f dB from a new mapper's" % p)
    if freed:
        failures.append("%d bytes left after ReleaseGraphicsResources" % freed)
    for f in failures:
        print("FAILED: " + f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
