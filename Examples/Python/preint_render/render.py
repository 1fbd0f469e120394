"""The scene (one vtkVolume with vtkPreIntegratedVolumeMapper, black background), the camera,
rendering into a float framebuffer and reading it back unquantised, frame timing.

Knows VTK's rendering and the mapper; knows nothing of the command line, of readers and
file formats, or of how the picture is laid out and written (output.py)."""
import math
import statistics
import time

import numpy as np

from preint_render.messages import CLIError

MODES = {"pre": "pre-integrated", "post": "post-classification"}


# The view before --azimuth/--elevation for each --up axis: (toward the camera, view-up).
# y: VTK's default (camera on +z); z: a coronal view of a medical volume (camera on -y).
BASE_VIEWS = {
    "y": ((0, 0, 1), (0, 1, 0)), "-y": ((0, 0, 1), (0, -1, 0)),
    "z": ((0, -1, 0), (0, 0, 1)), "-z": ((0, 1, 0), (0, 0, -1)),
    "x": ((0, 0, 1), (1, 0, 0)), "-x": ((0, 0, 1), (-1, 0, 0)),
}


def camera_vectors(azimuth, elevation, up="y"):
    """Direction (focal point -> camera) and view-up: the --up base view turned by
    `azimuth` degrees about the up axis, then `elevation` degrees towards it. Unlike
    vtkCamera::Elevation the view-up turns too, so +-90 is well defined."""
    d0, u0 = (np.array(v, dtype=float) for v in BASE_VIEWS[up])
    r0 = np.cross(u0, d0)
    a, e = math.radians(azimuth), math.radians(elevation)
    toward = math.cos(a) * d0 + math.sin(a) * r0
    direction = math.cos(e) * toward + math.sin(e) * u0
    view_up = -math.sin(e) * toward + math.cos(e) * u0
    return direction, view_up


class Scene:
    def __init__(self, volume, prop, size, sample_distance, messages):
        from preintegration import vtkPreIntegratedVolumeMapper
        from vtkmodules.vtkRenderingCore import vtkRenderer, vtkRenderWindow, vtkVolume
        from vtkmodules.vtkRenderingOpenGL2 import (vtkFramebufferPass, vtkRenderStepsPass,
                                                    vtkTextureObject)

        self.size = size
        self.messages = messages
        self.mapper = messages.watch(vtkPreIntegratedVolumeMapper())
        self.mapper.SetInputData(volume.image)
        self.mapper.SetSampleDistance(sample_distance)
        self.mapper.AutoAdjustSampleDistancesOff()
        self.mapper.CheckGLErrorsOn()
        self.volume = vtkVolume()
        self.volume.SetMapper(self.mapper)
        self.volume.SetProperty(prop)
        if volume.user_matrix is not None:
            self.volume.SetUserMatrix(volume.user_matrix)
        self.renderer = messages.watch(vtkRenderer())
        self.renderer.SetBackground(0.0, 0.0, 0.0)
        self.renderer.SetBackgroundAlpha(0.0)
        self.renderer.AddVolume(self.volume)
        # Render into a float RGBA texture: the window's framebuffer has 8 bits per channel,
        # the texture keeps what the mapper composited (read back in read_float()).
        self.passes = vtkFramebufferPass()
        self.passes.SetDelegatePass(vtkRenderStepsPass())
        self.passes.SetColorFormat(vtkTextureObject.Float32)
        self.renderer.SetPass(self.passes)
        self.window = messages.watch(vtkRenderWindow())
        self.window.SetOffScreenRendering(1)
        self.window.SetMultiSamples(0)
        self.window.SetSize(*size)
        self.window.AddRenderer(self.renderer)

    def set_camera(self, azimuth, elevation, zoom, up="y"):
        direction, view_up = camera_vectors(azimuth, elevation, up)
        camera = self.renderer.GetActiveCamera()
        camera.SetFocalPoint(0.0, 0.0, 0.0)
        camera.SetPosition(*direction)
        camera.SetViewUp(*view_up)
        self.renderer.ResetCamera()   # fits the volume, keeps the direction
        camera.Zoom(zoom)
        self.renderer.ResetCameraClippingRange()

    def render(self, mode, frames, progress):
        """Renders `frames` frames in `mode` ("pre"/"post"); returns (rgba, stats) with rgba a
        float32 (height, width, 4) array, top row first, colour premultiplied (= over black)."""
        if mode == "pre":
            self.mapper.SetClassificationModeToPreIntegrated()
        else:
            self.mapper.SetClassificationModeToPostClassification()
        name = MODES[mode]
        w, h = self.size
        times = []
        for i in range(frames):
            progress.update("rendering %s %dx%d: frame %d/%d%s" % (
                name, w, h, i + 1, frames,
                ", %.0f ms/frame" % statistics.median(times[1:] or times) if times else ""),
                force=True)
            start = time.perf_counter()
            self.window.Render()
            self.window.WaitForCompletion()
            times.append(1e3 * (time.perf_counter() - start))
            errors = self.messages.errors()
            if errors:
                progress.clear()
                raise CLIError("rendering failed (%s): %s" % (name, errors[0]))
            if self.mapper.GetGLErrorCount():
                progress.clear()
                raise CLIError("rendering failed (%s): OpenGL errors" % name)
        rgba = self.read_float()
        steady = times[1:] or times
        stats = {
            "mode": name,
            "first_ms": times[0],
            "ms_per_frame": statistics.median(steady),
            "timed_frames": len(steady),
            "slices": self.mapper.GetLastNumberOfSlices(),
            "sample_distance": self.mapper.GetEffectiveSampleDistance(),
        }
        progress.done("rendered %s %dx%d: %d frames, first %.0f ms, %.1f ms/frame" % (
            name, w, h, frames, stats["first_ms"], stats["ms_per_frame"]))
        return rgba, stats

    def read_float(self):
        from vtkmodules.vtkCommonCore import VTK_FLOAT

        self.window.MakeCurrent()
        texture = self.passes.GetColorTexture()
        w, h = self.size
        if texture is None or texture.GetWidth() != w or texture.GetHeight() != h:
            raise CLIError("rendering failed: no %dx%d float colour buffer to read" % (w, h))
        buffer = texture.Download()
        rgba = np.zeros((h, w, 4), np.float32)
        if buffer is None or not buffer.Download3D(VTK_FLOAT, rgba, [w, h, 1], 4, [0, 0, 0]):
            raise CLIError("rendering failed: cannot read the float colour buffer back")
        self.messages.check("rendering failed")
        return np.ascontiguousarray(rgba[::-1])  # OpenGL's rows are bottom up

    def release(self):
        self.renderer.RemoveAllViewProps()
        self.window.Finalize()
