"""vtkPreIntegratedVolumeMapper from Python, as a drop-in for vtkSmartVolumeMapper.

The same small scene (8-bit vtkRTAnalyticSource volume, smooth transfer function) is
rendered by a function that only receives the mapper class: with vtkSmartVolumeMapper and
with vtkPreIntegratedVolumeMapper (both modes), which must agree to > 40 dB PSNR; errors
are reported through ErrorEvent observers; the Python API round-trips.
"""
import math
import sys

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

from preintegration import reference as R

from preintegration import vtkPreIntegratedVolumeMapper, vtkPreIntegrationTable

SIZE = 160


def volume_data():
    return R.rt_analytic_uchar(48)


def smooth_property():
    opacity = vtk.vtkPiecewiseFunction()
    opacity.AddPoint(0, 0.0)
    opacity.AddPoint(255, 0.3)
    color = vtk.vtkColorTransferFunction()
    color.AddRGBPoint(0, 0.1, 0.3, 1.0)
    color.AddRGBPoint(128, 1.0, 0.6, 0.2)
    color.AddRGBPoint(255, 1.0, 1.0, 1.0)
    prop = vtk.vtkVolumeProperty()
    prop.SetScalarOpacity(opacity)
    prop.SetColor(color)
    prop.SetInterpolationTypeToLinear()
    return prop


def render(mapper):
    """The application code: nothing in it depends on the mapper's class."""
    source = volume_data()  # kept alive while rendering: a connection does not own it
    mapper.SetInputConnection(source.GetOutputPort())
    volume = vtk.vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(smooth_property())
    renderer = vtk.vtkRenderer()
    renderer.AddVolume(volume)
    window = vtk.vtkRenderWindow()
    window.SetSize(SIZE, SIZE)
    window.SetMultiSamples(0)
    window.AddRenderer(renderer)
    renderer.ResetCamera()
    renderer.GetActiveCamera().Azimuth(30)
    renderer.GetActiveCamera().Elevation(20)
    renderer.ResetCameraClippingRange()
    window.Render()
    grab = vtk.vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.SetInputBufferTypeToRGB()
    grab.ReadFrontBufferOff()
    grab.Update()
    pixels = vtk_to_numpy(grab.GetOutput().GetPointData().GetScalars()).astype(float)
    window.Finalize()
    return pixels.reshape(SIZE, SIZE, 3)


def psnr(a, b):
    mse = np.mean((a - b) ** 2)
    return 99.0 if mse == 0 else 10.0 * math.log10(255.0 ** 2 / mse)


def main():
    failures = []

    def check(ok, what):
        if not ok:
            failures.append(what)
            print("FAILED:", what)

    errors = []
    smart = vtk.vtkSmartVolumeMapper()
    reference = render(smart)
    check(np.count_nonzero(reference.sum(-1) > 8) > 2000, "vtkSmartVolumeMapper draws the volume")

    for mode in (vtkPreIntegratedVolumeMapper.PreIntegrated,
                 vtkPreIntegratedVolumeMapper.PostClassification):
        mapper = vtkPreIntegratedVolumeMapper()
        mapper.SetClassificationMode(mode)
        mapper.CheckGLErrorsOn()
        mapper.AddObserver("ErrorEvent", lambda obj, ev: errors.append(ev))
        image = render(mapper)
        p = psnr(image, reference)
        print("%s vs vtkSmartVolumeMapper: %.2f dB, %d slices at %g"
              % (mapper.GetClassificationModeAsString(), p, mapper.GetLastNumberOfSlices(),
                 mapper.GetEffectiveSampleDistance()))
        check(p > 40.0, "%s agrees with vtkSmartVolumeMapper" % mapper.GetClassificationModeAsString())
        check(mapper.GetVolumeUploadCount() == 1 and mapper.GetTableUploadCount() == 1,
              "one upload of each texture")
        check(mapper.GetGLErrorCount() == 0, "no OpenGL error")
    check(not errors, "no error events")

    # The API from Python.
    mapper = vtkPreIntegratedVolumeMapper()
    check(isinstance(mapper, vtk.vtkVolumeMapper), "a vtkVolumeMapper")
    check(mapper.GetClassificationMode() == 0 and
          mapper.GetClassificationModeAsString() == "PreIntegrated", "default mode")
    mapper.SetClassificationModeToPostClassification()
    check(mapper.GetClassificationModeAsString() == "PostClassification", "mode setter")
    mapper.SetClassificationMode(7)
    check(mapper.GetClassificationMode() == 1, "the mode is clamped")
    mapper.SetSampleDistance(0.5)
    check(mapper.GetSampleDistance() == 0.5, "sample distance")
    mapper.AutoAdjustSampleDistancesOn()
    check(mapper.GetAutoAdjustSampleDistances() == 1, "auto adjust")
    check(isinstance(mapper.GetPreIntegrationTable(), vtkPreIntegrationTable), "the table filter")

    # Bad input from Python: an ErrorEvent, no exception, nothing drawn.
    bad = vtkPreIntegratedVolumeMapper()
    seen = []
    bad.AddObserver("ErrorEvent", lambda obj, ev: seen.append(ev))
    rgb = vtk.vtkImageData()
    rgb.SetDimensions(8, 8, 8)
    rgb.AllocateScalars(vtk.VTK_UNSIGNED_CHAR, 3)
    bad.SetInputData(rgb)
    volume = vtk.vtkVolume()
    volume.SetMapper(bad)
    dependent = smooth_property()
    dependent.IndependentComponentsOff()  # 3 dependent components: refused (as by VTK)
    volume.SetProperty(dependent)
    renderer = vtk.vtkRenderer()
    renderer.AddVolume(volume)
    window = vtk.vtkRenderWindow()
    window.SetSize(64, 64)
    window.AddRenderer(renderer)
    renderer.ResetCamera()
    window.Render()
    window.Finalize()
    check(len(seen) >= 1, "3 dependent components raise an ErrorEvent")

    if failures:
        sys.exit("FAILED: " + "; ".join(failures))
    print("ok")


if __name__ == "__main__":
    main()
