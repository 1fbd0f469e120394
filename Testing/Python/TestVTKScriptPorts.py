"""Ports of VTK's own volume-rendering test scripts, run with vtkPreIntegratedVolumeMapper.

usage: TestVTKScriptPorts.py PORT [--save]

Each port is our Python rewrite of one of VTK's test scripts (Rendering/Volume/Testing/
Python, Rendering/VolumeOpenGL2/Testing/Cxx), on synthetic data instead of VTK's data
files, written against the mapper class it receives: the script's own calls
(SetSampleDistance, UseJitteringOn, AutoAdjustSampleDistancesOn, cropping, clipping,
shader replacements, ...) go to our mapper exactly as a user's script would send them.
No call may raise. The same scene is rendered by VTK's vtkGPUVolumeRayCastMapper at fine
sampling (SampleDistance 0.05 voxel, no jitter, no auto-adjust), and the PSNR between the
two is printed; it must exceed the port's limit where the port uses only what our mapper
supports. The port that uses shader replacements (which the mapper does not apply)
only reports its PSNR and checks the warnings.
"""
import argparse
import os
import sys

import numpy as np
import vtk
from vtk.util import numpy_support

from preintegration import reference as R
from preintegration import vtkPreIntegratedVolumeMapper

FINE = 0.05  # VTK's sample distance, in voxels, for the comparison


def vtk_fine(voxel):
    """VTK's ray caster at fine sampling, whatever the script set before."""
    def settle(m):
        m.SetAutoAdjustSampleDistances(False)
        m.SetLockSampleDistanceToInputSpacing(False)
        m.SetUseJittering(False)
        m.SetImageSampleDistance(1.0)
        m.SetSampleDistance(FINE * voxel)
    return settle


def offscreen_window(w, h):
    win = vtk.vtkRenderWindow()
    win.SetSize(w, h)
    win.SetMultiSamples(0)
    win.OffScreenRenderingOn()
    return win


def volume_window(mapper, prop, w, h):
    """A vtkVolume of mapper and prop in a renderer of an offscreen w x h window, the
    camera reset to it: (window, renderer, volume)."""
    volume = vtk.vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    win = offscreen_window(w, h)
    ren = vtk.vtkRenderer()
    win.AddRenderer(ren)
    ren.AddVolume(volume)
    ren.ResetCamera()
    return win, ren, volume


def model_transform(cls, settle, on_volume=False):
    """TestGPURayCastModelTransformMatrix.cxx: RTAnalytic data selected as a point field
    array, AutoAdjustSampleDistancesOn, the camera turned by its ModelTransformMatrix.
    VTK 9.1's ray caster draws that scene wrongly (it clips the volume: 8.4 dB from the same
    scene with the rotation on the volume; the C++ test is from a later VTK), so VTK's
    reference (on_volume) puts the same rotation on the volume instead; the camera is set
    explicitly in both (not by ResetCamera)."""
    src = vtk.vtkRTAnalyticSource()
    src.SetWholeExtent(-10, 10, -10, 10, -10, 10)
    mapper = cls()
    mapper.SetInputConnection(src.GetOutputPort())
    mapper.AutoAdjustSampleDistancesOn()
    mapper.SetScalarModeToUsePointFieldData()
    mapper.SelectScalarArray("RTData")
    settle(mapper)
    ctf = vtk.vtkColorTransferFunction()
    ctf.AddRGBPoint(0, 0.23137254902, 0.298039215686, 0.752941176471)
    ctf.AddRGBPoint(125, 0.865, 0.865, 0.865)
    ctf.AddRGBPoint(250.0, 0.705882352941, 0.0156862745098, 0.149019607843)
    otf = vtk.vtkPiecewiseFunction()
    otf.AddPoint(0, 0.0)
    otf.AddPoint(250, 0.5)
    prop = vtk.vtkVolumeProperty()
    prop.SetInterpolationTypeToLinear()
    prop.SetColor(ctf)
    prop.SetScalarOpacity(otf)
    volume = vtk.vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    ren = vtk.vtkRenderer()
    ren.AddVolume(volume)
    win = offscreen_window(200, 150)
    win.AddRenderer(ren)
    transform = vtk.vtkTransform()
    transform.RotateY(60)
    cam = ren.GetActiveCamera()
    if on_volume:
        volume.SetUserMatrix(transform.GetMatrix())
    else:
        cam.SetModelTransformMatrix(transform.GetMatrix())
    # The C++ test's ResetCamera, fixed: both scenes must have the same camera.
    cam.SetFocalPoint(0, 0, 0)
    cam.SetPosition(0, 0, 60)
    cam.SetViewUp(0, 1, 0)
    cam.SetClippingRange(20, 100)
    win.Render()
    return win, [src, mapper, volume, ren]


def rotate_clip(cls, settle):
    """volRCRotateClip.py: a rotated volume with two clipping planes, an opaque sphere
    with random cell colours clipped by two others, HSV colours without clamping."""
    src = vtk.vtkRTAnalyticSource()  # headsq/quarter in VTK's script
    src.SetWholeExtent(0, 31, 0, 31, 0, 46)
    src.Update()
    image = vtk.vtkImageData()
    image.DeepCopy(src.GetOutput())
    image.SetSpacing(2, 2, 1)
    image.SetOrigin(-31, -31, -23)
    lo, hi = image.GetScalarRange()
    otf = vtk.vtkPiecewiseFunction()
    otf.AddPoint(lo + 0.3 * (hi - lo), 0.0)
    otf.AddPoint(hi, 0.2)
    ctf = vtk.vtkColorTransferFunction()
    ctf.ClampingOff()
    ctf.AddHSVPoint(lo, 0.01, 1.0, 1.0)
    ctf.AddHSVPoint(0.5 * (lo + hi), 0.50, 1.0, 1.0)
    ctf.AddHSVPoint(hi, 0.99, 1.0, 1.0)
    ctf.SetColorSpaceToHSV()
    prop = vtk.vtkVolumeProperty()
    prop.SetColor(ctf)
    prop.SetScalarOpacity(otf)
    prop.SetInterpolationTypeToLinear()
    mapper = cls()
    mapper.SetInputData(image)
    mapper.SetSampleDistance(0.3)
    settle(mapper)
    volume = vtk.vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    sphere = vtk.vtkSphereSource()
    sphere.SetRadius(33)
    sphere.SetThetaResolution(20)
    sphere.SetPhiResolution(40)
    sphere.Update()
    poly = vtk.vtkPolyData()
    poly.DeepCopy(sphere.GetOutput())
    rng = np.random.default_rng(1)
    colors = vtk.vtkFloatArray()
    for v in rng.random(poly.GetNumberOfCells()):
        colors.InsertNextValue(float(v))
    poly.GetCellData().SetScalars(colors)
    sphere_mapper = vtk.vtkPolyDataMapper()
    sphere_mapper.SetInputData(poly)
    actor = vtk.vtkActor()
    actor.SetMapper(sphere_mapper)
    planes = []
    for origin, normal in (((0, 0, -5), (0, 0, 1)), ((0, 0, 5), (0, 0, -1)),
                           ((-5, 0, 0), (1, 0, 0)), ((5, 0, 0), (-1, 0, 0))):
        p = vtk.vtkPlane()
        p.SetOrigin(*origin)
        p.SetNormal(*normal)
        planes.append(p)
    sphere_mapper.AddClippingPlane(planes[0])
    sphere_mapper.AddClippingPlane(planes[1])
    mapper.AddClippingPlane(planes[2])
    mapper.AddClippingPlane(planes[3])
    ren = vtk.vtkRenderer()
    win = offscreen_window(160, 160)
    win.AddRenderer(ren)
    ren.GetCullers().InitTraversal()
    ren.GetCullers().GetNextItem().SetSortingStyleToBackToFront()
    ren.AddViewProp(actor)
    ren.AddViewProp(volume)
    ren.SetBackground(0.1, 0.2, 0.4)
    win.Render()
    cam = ren.GetActiveCamera()
    cam.Azimuth(45)
    cam.Elevation(15)
    cam.Roll(45)
    cam.Zoom(2.0)
    for _ in range(5):
        volume.RotateY(17)
        volume.RotateZ(13)
        actor.RotateX(13)
        actor.RotateY(17)
    ren.ResetCameraClippingRange()
    win.Render()
    return win, [image, mapper, volume, actor, planes, ren]


def sphere_slc():
    """A stand-in for VTK's Data/sphere.slc: 50^3 unsigned char, 255 at the centre
    falling linearly to 0 at radius 25."""
    i = np.arange(50, dtype=float) - 24.5
    r = np.sqrt(i[:, None, None] ** 2 + i[None, :, None] ** 2 + i[None, None, :] ** 2)
    vol = np.clip(255.0 * (1.0 - r / 25.0), 0, 255).astype(np.float32)
    image = vtk.vtkImageData()
    image.SetDimensions(50, 50, 50)
    arr = numpy_support.numpy_to_vtk(vol.ravel(), deep=True)
    arr.SetName("sphere")
    image.GetPointData().SetScalars(arr)
    return image


CROP_FLAGS = {"subvolume": vtk.VTK_CROP_SUBVOLUME, "cross": vtk.VTK_CROP_CROSS,
              "inverted-cross": vtk.VTK_CROP_INVERTED_CROSS, "24600": 24600,
              "fence": vtk.VTK_CROP_FENCE, "inverted-fence": vtk.VTK_CROP_INVERTED_FENCE,
              "1": 1, "67117057": 67117057}


def crop_regions(flag_name):
    """volRCCropRegions.py, one of its eight volumes per port: cropping planes
    17..33 with the flags named, the volume turned by its user transform. VTK's script
    shades; the port does not (shading lands in a parallel branch)."""
    def build(cls, settle):
        otf = vtk.vtkPiecewiseFunction()
        otf.AddPoint(0, 0.0)
        otf.AddPoint(30, 0.0)
        otf.AddPoint(80, 0.5)
        otf.AddPoint(255, 0.5)
        ctf = vtk.vtkColorTransferFunction()
        ctf.AddRGBPoint(0.0, 0.0, 0.0, 0.0)
        ctf.AddRGBPoint(64.0, 1.0, 0.0, 0.0)
        ctf.AddRGBPoint(128.0, 0.0, 0.0, 1.0)
        ctf.AddRGBPoint(192.0, 0.0, 1.0, 0.0)
        ctf.AddRGBPoint(255.0, 0.0, 0.2, 0.0)
        prop = vtk.vtkVolumeProperty()
        prop.SetColor(ctf)
        prop.SetScalarOpacity(otf)
        prop.SetInterpolationTypeToLinear()
        mapper = cls()
        mapper.SetInputData(sphere_slc())
        mapper.SetSampleDistance(0.4)
        mapper.CroppingOn()
        mapper.SetCroppingRegionPlanes(17, 33, 17, 33, 17, 33)
        mapper.SetCroppingRegionFlags(int(CROP_FLAGS[flag_name]))
        settle(mapper)
        volume = vtk.vtkVolume()
        volume.SetMapper(mapper)
        volume.SetProperty(prop)
        user = vtk.vtkTransform()
        user.PostMultiply()
        user.Identity()
        user.Translate(-25, -25, -25)
        user.RotateX(23)
        user.RotateY(16)
        volume.SetUserTransform(user)
        ren = vtk.vtkRenderer()
        ren.SetBackground(0.1, 0.2, 0.4)
        ren.AddViewProp(volume)
        win = offscreen_window(150, 150)
        win.AddRenderer(ren)
        ren.ResetCamera()
        ren.GetActiveCamera().Zoom(1.5)
        win.Render()
        return win, [mapper, volume, ren]
    return build


def interpolation(kind):
    """The composite pattern of VTK's GPU tests with each interpolation type (nearest,
    linear) on an ellipsoid phantom: vtkImageEllipsoidSource, a smooth ramp."""
    def build(cls, settle):
        src = vtk.vtkImageEllipsoidSource()
        src.SetWholeExtent(0, 39, 0, 39, 0, 39)
        src.SetCenter(20, 20, 20)
        src.SetRadius(16, 12, 9)
        src.SetOutputScalarTypeToFloat()
        src.SetInValue(200.0)
        src.SetOutValue(0.0)
        smooth = vtk.vtkImageGaussianSmooth()
        smooth.SetInputConnection(src.GetOutputPort())
        smooth.SetStandardDeviations(2.0, 2.0, 2.0)
        smooth.Update()
        otf = vtk.vtkPiecewiseFunction()
        otf.AddPoint(20, 0.0)
        otf.AddPoint(200, 0.4)
        ctf = vtk.vtkColorTransferFunction()
        ctf.AddRGBPoint(0, 0.0, 0.0, 1.0)
        ctf.AddRGBPoint(100, 1.0, 0.5, 0.0)
        ctf.AddRGBPoint(200, 1.0, 1.0, 1.0)
        prop = vtk.vtkVolumeProperty()
        prop.SetColor(ctf)
        prop.SetScalarOpacity(otf)
        if kind == "nearest":
            prop.SetInterpolationTypeToNearest()
        else:
            prop.SetInterpolationTypeToLinear()
        mapper = cls()
        mapper.SetInputConnection(smooth.GetOutputPort())
        mapper.SetBlendModeToComposite()
        settle(mapper)
        volume = vtk.vtkVolume()
        volume.SetMapper(mapper)
        volume.SetProperty(prop)
        ren = vtk.vtkRenderer()
        ren.AddVolume(volume)
        win = offscreen_window(160, 160)
        win.AddRenderer(ren)
        ren.ResetCamera()
        ren.GetActiveCamera().Azimuth(35)
        ren.GetActiveCamera().Elevation(25)
        ren.ResetCameraClippingRange()
        win.Render()
        return win, [smooth, mapper, volume, ren]
    return build


def user_shader(cls, settle):
    """TestGPURayCastUserShader.py: shading, UseJittering(1) and fragment shader
    replacements through the volume's vtkShaderProperty (a stand-in for the tooth)."""
    src = vtk.vtkRTAnalyticSource()
    src.SetWholeExtent(-16, 15, -16, 15, -16, 15)
    src.Update()
    lo, hi = src.GetOutput().GetScalarRange()
    prop = vtk.vtkVolumeProperty()
    prop.ShadeOn()
    prop.SetInterpolationType(vtk.VTK_LINEAR_INTERPOLATION)
    ctf = vtk.vtkColorTransferFunction()
    ctf.AddRGBPoint(lo, 0.0, 0.0, 0.0)
    ctf.AddRGBPoint(lo + 0.55 * (hi - lo), 0.4, 0.4, 1.0)
    ctf.AddRGBPoint(lo + 0.7 * (hi - lo), 1.0, 1.0, 1.0)
    ctf.AddRGBPoint(hi, 0.9, 0.1, 0.1)
    pf = vtk.vtkPiecewiseFunction()
    pf.AddPoint(lo, 0.0)
    pf.AddPoint(lo + 0.55 * (hi - lo), 0.0)
    pf.AddPoint(lo + 0.7 * (hi - lo), 0.5)
    pf.AddPoint(hi, 0.4)
    prop.SetScalarOpacity(pf)
    prop.SetColor(ctf)
    prop.SetShade(1)
    mapper = cls()
    mapper.SetInputConnection(src.GetOutputPort())
    mapper.SetUseJittering(1)
    settle(mapper)
    volume = vtk.vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    sp = volume.GetShaderProperty()
    sp.AddFragmentShaderReplacement("//VTK::Base::Dec", True,
                                    "//VTK::Base::Dec\n bool l_updateDepth;", False)
    sp.AddFragmentShaderReplacement("//VTK::Base::Init", True,
                                    "//VTK::Base::Init\n l_updateDepth = true;", False)
    win = offscreen_window(160, 160)
    ren = vtk.vtkRenderer()
    win.AddRenderer(ren)
    ren.AddVolume(volume)
    ren.GetActiveCamera().Elevation(-60.0)
    ren.ResetCamera()
    ren.GetActiveCamera().Zoom(1.3)
    win.Render()
    return win, [src, mapper, volume, ren]


def jittering(cls, settle):
    """TestGPURayCastJittering.cxx: a coarse SampleDistance(2.0) with UseJitteringOn, no
    auto-adjust (a smooth blob stands in for ironProt.vtk); the left viewport only."""
    src = vtk.vtkRTAnalyticSource()
    src.SetWholeExtent(0, 67, 0, 67, 0, 67)
    src.SetCenter(34, 34, 34)
    src.SetMaximum(255.0)
    src.SetStandardDeviation(0.5)
    mapper = cls()
    mapper.SetInputConnection(src.GetOutputPort())
    mapper.SetAutoAdjustSampleDistances(0)
    mapper.SetSampleDistance(2.0)
    mapper.UseJitteringOn()
    settle(mapper)
    color = vtk.vtkColorTransferFunction()
    color.AddRGBPoint(0.0, 0.0, 0.0, 0.0)
    color.AddRGBPoint(64.0, 1.0, 0.0, 0.0)
    color.AddRGBPoint(128.0, 0.0, 0.0, 1.0)
    color.AddRGBPoint(192.0, 0.0, 1.0, 0.0)
    color.AddRGBPoint(255.0, 0.0, 0.2, 0.0)
    opacity = vtk.vtkPiecewiseFunction()
    opacity.AddPoint(0.0, 0.0)
    opacity.AddPoint(255.0, 1.0)
    prop = vtk.vtkVolumeProperty()
    prop.SetColor(color)
    prop.SetScalarOpacity(opacity)
    prop.SetInterpolationTypeToLinear()
    prop.ShadeOff()
    win, ren, volume = volume_window(mapper, prop, 160, 160)
    ren.GetActiveCamera().SetPosition(115.539, 5.50485, 89.8544)
    ren.GetActiveCamera().SetFocalPoint(32.0598, 26.5308, 28.0257)
    ren.ResetCameraClippingRange()
    win.Render()
    return win, [src, mapper, volume, ren]


def mip(cls, settle):
    """The maximum-intensity pattern of TestGPURayCastIndependentComponentMIP.py on one
    component (RTAnalytic), SetBlendModeToMaximumIntensity."""
    src = vtk.vtkRTAnalyticSource()
    src.SetWholeExtent(-16, 15, -16, 15, -16, 15)
    mapper = cls()
    mapper.SetInputConnection(src.GetOutputPort())
    mapper.SetBlendModeToMaximumIntensity()
    settle(mapper)
    ctf = vtk.vtkColorTransferFunction()
    ctf.AddRGBPoint(37, 0.0, 0.0, 0.0)
    ctf.AddRGBPoint(277, 1.0, 1.0, 1.0)
    otf = vtk.vtkPiecewiseFunction()
    otf.AddPoint(37, 0.0)
    otf.AddPoint(277, 1.0)
    prop = vtk.vtkVolumeProperty()
    prop.SetColor(ctf)
    prop.SetScalarOpacity(otf)
    prop.SetInterpolationTypeToLinear()
    win, ren, volume = volume_window(mapper, prop, 160, 160)
    win.Render()
    return win, [src, mapper, volume, ren]


def independent_vector_mode(cls, settle):
    """TestGPURayCastIndependentVectorMode.cxx (vtkSmartVolumeMapper's vector modes): a
    20^3 double 3-component field (x, 10 y, z about the centre) as three volumes, one by
    a component, one by the magnitude, one by the magnitude of its cell data, each mapper
    switched between modes and components as the test does before its last render. VTK's
    side is vtkSmartVolumeMapper (which has the vector modes) on its own property, which it
    rewrites in COMPONENT mode."""
    if cls is vtk.vtkGPUVolumeRayCastMapper:
        cls = vtk.vtkSmartVolumeMapper
    dims = 20
    image = vtk.vtkImageData()
    image.SetDimensions(dims, dims, dims)
    z, y, x = np.mgrid[0:dims, 0:dims, 0:dims].astype(np.float64) - dims / 2.0
    field = np.stack([x.ravel(), 10.0 * y.ravel(), z.ravel()], axis=1)
    arr = numpy_support.numpy_to_vtk(np.ascontiguousarray(field), deep=1)
    arr.SetName("vectors")
    image.GetPointData().SetScalars(arr)
    cells = vtk.vtkPointDataToCellData()
    cells.SetInputData(image)
    cells.Update()

    def functions(points):
        ctf, otf = vtk.vtkColorTransferFunction(), vtk.vtkPiecewiseFunction()
        for value, rgb, alpha in points:
            ctf.AddRGBPoint(value, *rgb)
            otf.AddPoint(value, alpha)
        return ctf, otf

    win = offscreen_window(200, 200)
    ren = vtk.vtkRenderer()
    ren.SetBackground(0.3176, 0.3412, 0.4314)
    win.AddRenderer(ren)
    win.Render()
    grey = (0.86, 0.86, 0.86)
    tf1 = functions([(-100, (0, 0, 1), 0.0), (0, grey, 0.5), (100, (1, 0, 0), 1.0)])
    tf2 = functions([(0, (0, 0, 1), 0.0), (50, grey, 0.3), (101, (1, 0, 0), 1.0)])
    keep = [image, cells]
    mappers = []
    for data, (ctf, otf), position in ((image, tf1, (0, 0, 0)), (image, tf2, (20, 20, 0)),
                                       (cells.GetOutput(), tf2, (20, 0, 0))):
        mapper = cls()
        mapper.SetAutoAdjustSampleDistances(False)
        mapper.SetSampleDistance(0.5)
        settle(mapper)
        mapper.SetInputData(data)
        prop = vtk.vtkVolumeProperty()
        prop.IndependentComponentsOn()
        prop.SetColor(0, ctf)
        prop.SetScalarOpacity(0, otf)
        volume = vtk.vtkVolume()
        volume.SetMapper(mapper)
        volume.SetProperty(prop)
        volume.SetPosition(*position)
        ren.AddVolume(volume)
        mappers.append(mapper)
        keep += [mapper, prop, volume]
    ren.ResetCamera()
    component, magnitude, magnitude_cells = mappers
    COMPONENT, MAGNITUDE = vtk.vtkSmartVolumeMapper.COMPONENT, vtk.vtkSmartVolumeMapper.MAGNITUDE
    component.SetVectorMode(COMPONENT)
    component.SetVectorComponent(0)
    magnitude.SetVectorMode(MAGNITUDE)
    win.Render()
    component.SetVectorMode(MAGNITUDE)
    magnitude.SetVectorMode(COMPONENT)
    magnitude.SetVectorComponent(2)
    win.Render()
    component.SetVectorMode(COMPONENT)
    component.SetVectorComponent(1)
    magnitude.SetVectorMode(MAGNITUDE)
    win.Render()
    magnitude_cells.SetVectorMode(COMPONENT)
    magnitude_cells.SetVectorComponent(2)
    win.Render()
    magnitude_cells.SetVectorMode(MAGNITUDE)
    win.Render()
    return win, keep


def independent_components(count):
    """TestGPURayCast{Two,Three}ComponentsIndependent.cxx: 2 (35^3, halves of 1 in each
    component) or 3 (100^3, three overlapping spheres of 0.33) double independent
    components, each its own colour ramp (red, green, blue) and opacity ramp (to 0.5 and 0.2),
    the property's default (nearest) interpolation, SampleDistance 0.9; the first frame."""
    def build(cls, settle):
        n = 35 if count == 2 else 100
        z, y, x = np.mgrid[0:n, 0:n, 0:n].astype(np.float64)
        if count == 2:
            left = (x < n // 2).astype(np.float64)
            field = np.stack([left.ravel(), 1.0 - left.ravel()], axis=1)
            top, opacity = 1.0, 0.5
        else:
            c1, c2 = n // 3, 2 * (n // 3)
            centres = [(c1, n // 2, n // 2), (c2, n // 2, n // 2), (n // 2, n // 3, n // 2)]
            field = np.stack([0.33 * (((x - cx) ** 2 + (y - cy) ** 2 + (z - cz) ** 2 <= c1 ** 2)
                                      .astype(np.float64)).ravel() for cx, cy, cz in centres],
                             axis=1)
            top, opacity = 1.0, 0.2
        image = vtk.vtkImageData()
        image.SetDimensions(n, n, n)
        arr = numpy_support.numpy_to_vtk(np.ascontiguousarray(field), deep=1)
        image.GetPointData().SetScalars(arr)
        mapper = cls()
        mapper.SetAutoAdjustSampleDistances(False)
        mapper.SetSampleDistance(0.9)
        settle(mapper)
        mapper.SetInputData(image)
        prop = vtk.vtkVolumeProperty()
        prop.IndependentComponentsOn()
        colours = [(1, 0, 0), (0, 0, 1)] if count == 2 else [(1, 0, 0), (0, 1, 0), (0, 0, 1)]
        keep = [image, mapper, prop]
        for i, rgb in enumerate(colours):
            ctf, otf = vtk.vtkColorTransferFunction(), vtk.vtkPiecewiseFunction()
            ctf.AddRGBPoint(0.0, 0.0, 0.0, 0.0)
            ctf.AddRGBPoint(top, *rgb)
            otf.AddPoint(0.0, 0.0)
            otf.AddPoint(top, opacity)
            prop.SetColor(i, ctf)
            prop.SetScalarOpacity(i, otf)
            keep += [ctf, otf]
        volume = vtk.vtkVolume()
        volume.SetMapper(mapper)
        volume.SetProperty(prop)
        win = offscreen_window(301, 300)
        ren = vtk.vtkRenderer()
        win.AddRenderer(ren)
        ren.AddVolume(volume)
        ren.ResetCamera()
        win.Render()
        return win, keep + [volume, ren]
    return build


def two_components_dependent(cls, settle):
    """TestGPURayCastTwoComponentsDependent.cxx: a 25^3 float LA volume (steps along x:
    component 0 = floor(x / 5), 1 = that / 5), colour from component 0 (five colours),
    opacity from component 1 (a zigzag), IndependentComponentsOff, SampleDistance 0.9."""
    n = 25
    z, y, x = np.mgrid[0:n, 0:n, 0:n].astype(np.float64)
    step = np.floor(x / 5.0).ravel()
    image = vtk.vtkImageData()
    image.SetDimensions(n, n, n)
    arr = numpy_support.numpy_to_vtk(np.stack([step, step / 5.0], axis=1).astype(np.float32),
                                     deep=1)
    image.GetPointData().SetScalars(arr)
    mapper = cls()
    mapper.SetAutoAdjustSampleDistances(False)
    mapper.SetSampleDistance(0.9)
    settle(mapper)
    mapper.SetInputData(image)
    ctf, otf = vtk.vtkColorTransferFunction(), vtk.vtkPiecewiseFunction()
    for v, rgb in ((0, (1, 0, 0)), (1, (1, 1, 0)), (2, (1, 1, 1)), (3, (0, 1, 1)), (4, (0, 0, 1))):
        ctf.AddRGBPoint(v, *rgb)
    for v, a in ((0.0, 0.1), (0.2, 1.0), (0.4, 0.1), (0.6, 1.0), (0.8, 0.1)):
        otf.AddPoint(v, a)
    prop = vtk.vtkVolumeProperty()
    prop.IndependentComponentsOff()
    prop.SetInterpolationTypeToLinear()
    prop.SetColor(ctf)
    prop.SetScalarOpacity(otf)
    win, ren, volume = volume_window(mapper, prop, 301, 300)
    win.Render()
    return win, [image, mapper, prop, ctf, otf, volume, ren]


def composite_binary_mask(cls, settle):
    """TestGPURayCastCompositeBinaryMask.cxx: VTK's headsq quarter (64 x 64 x 93, 16-bit,
    spacing 3.2, 3.2, 1.5) replaced by the 16-bit phantom of that size, shaded, the test's
    transfer functions rescaled to the phantom's range, a binary mask of the half x below
    the middle, SampleDistance half the smallest spacing."""
    image = R.phantom_volume((64, 64, 93), dtype="uint16", spacing=(3.2, 3.2, 1.5))
    nx, ny, nz = image.GetDimensions()
    mask = vtk.vtkImageData()
    mask.CopyStructure(image)
    z, y, x = np.mgrid[0:nz, 0:ny, 0:nx]
    arr = numpy_support.numpy_to_vtk((255 * (x < nx // 2)).astype(np.uint8).ravel(), deep=1)
    mask.GetPointData().SetScalars(arr)
    mapper = cls()
    mapper.SetInputData(image)
    mapper.SetMaskTypeToBinary()
    mapper.SetMaskInput(mask)
    mapper.SetAutoAdjustSampleDistances(False)
    mapper.SetSampleDistance(0.75)
    settle(mapper)
    k = 1.0  # (the phantom spans 0 .. 4095, as headsq does)
    ctf, otf = vtk.vtkColorTransferFunction(), vtk.vtkPiecewiseFunction()
    for v, rgb in ((0, (0.5, 0, 0)), (600, (1, 0.5, 0.5)), (1280, (0.9, 0.2, 0.3)),
                   (1960, (0.81, 0.27, 0.1)), (4095, (0.5, 0.5, 0.5))):
        ctf.AddRGBPoint(k * v, *rgb)
    for v, a in ((70, 0), (599, 0), (600, 0), (1195, 0), (1200, 0.2), (1300, 0.3), (2000, 0.3),
                 (4095, 1.0)):
        otf.AddPoint(k * v, a)
    prop = vtk.vtkVolumeProperty()
    prop.SetColor(ctf)
    prop.SetScalarOpacity(otf)
    prop.SetInterpolationTypeToLinear()
    prop.ShadeOn()
    win, ren, volume = volume_window(mapper, prop, 200, 200)
    ren.GetActiveCamera().Azimuth(-40)
    ren.GetActiveCamera().Elevation(20)
    ren.ResetCameraClippingRange()
    win.Render()
    return win, [image, mask, mapper, prop, ctf, otf, volume, ren]


def smart_fine(voxel):
    """vtkSmartVolumeMapper at fine sampling (it has no jittering or lock settings)."""
    def settle(m):
        m.SetAutoAdjustSampleDistances(False)
        m.SetSampleDistance(FINE * voxel)
    return settle


# name: (build, voxel size for VTK's fine sampling, PSNR limit or None (report only),
#        warnings expected from our mapper); REFERENCES: a port's own scene for VTK.
REFERENCES = {"model-transform": lambda cls, settle: model_transform(cls, settle, True)}
SMART_PORTS = {"independent-vector-mode"}  # VTK's side is vtkSmartVolumeMapper
PORTS = {
    "model-transform": (model_transform, 1.0, 40.0, ()),
    "rotate-clip": (rotate_clip, 1.0, 35.0, ()),
    "crop-subvolume": (crop_regions("subvolume"), 1.0, 38.0, ()),
    "interpolation-linear": (interpolation("linear"), 1.0, 40.0, ()),
    "interpolation-nearest": (interpolation("nearest"), 1.0, 45.0, ()),  # 53.8 (9.1)
    "jittering": (jittering, 1.0, 35.0, ("UseJittering",)),
    "user-shader": (user_shader, 1.0, None, ("shader replacements", "UseJittering")),
    # Measured 45.9 dB once the blend modes landed.
    "mip": (mip, 1.0, 40.0, ()),
    # Measured 45.2 dB; VTK stores 3-component double data at 8 bits a component
    # (shared/MULTICOMPONENT.md 2.4), which its component volume shows.
    "independent-vector-mode": (independent_vector_mode, 1.0, 42.0, ()),
    # Measured (VTK 9.1 / 9.7): 55.85 / 55.85, 56.66 / 56.66, 54.90 / 54.90, 59.92 / 60.03.
    "two-components-independent": (independent_components(2), 1.0, 45.0, ()),
    "three-components-independent": (independent_components(3), 1.0, 45.0, ()),
    "two-components-dependent": (two_components_dependent, 1.0, 45.0, ()),
    "composite-binary-mask": (composite_binary_mask, 1.5, 45.0, ()),
}
# Every cropping flag, measured 39.4-48.8 dB once all region masks landed; the limit is the
# sub-volume's less 2 dB: VTK 9.1 places its cropping planes up to half a voxel off
# (docs/mapper.md "Blend modes and cropping"), which these ports do not compensate.
for _flag in CROP_FLAGS:
    if _flag != "subvolume":
        PORTS["crop-" + _flag] = (crop_regions(_flag), 1.0, 36.0, ())


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("port", choices=sorted(PORTS))
    ap.add_argument("--save", action="store_true", help="write PNGs to PREINTEGRATION_TEMP_DIR")
    args = ap.parse_args(argv)
    build, voxel, limit, expected = PORTS[args.port]

    warnings, errors = [], []

    @vtk.calldata_type(vtk.VTK_STRING)
    def on_warning(_o, _e, text):
        warnings.append(text)

    @vtk.calldata_type(vtk.VTK_STRING)
    def on_error(_o, _e, text):
        errors.append(text)

    def ours_class():
        m = vtkPreIntegratedVolumeMapper()
        m.AddObserver("WarningEvent", on_warning)
        m.AddObserver("ErrorEvent", on_error)
        return m

    win, keep = build(ours_class, lambda m: None)
    ours = R.grab_rgb(win)
    win.Finalize()
    build_ref = REFERENCES.get(args.port, build)
    fine = smart_fine if args.port in SMART_PORTS else vtk_fine
    win_ref, keep_ref = build_ref(vtk.vtkGPUVolumeRayCastMapper, fine(voxel))
    ref = R.grab_rgb(win_ref)
    win_ref.Finalize()

    p = R.psnr(ours, ref)
    print("%s: ours (the script's settings) vs vtkGPUVolumeRayCastMapper d=%g voxel: "
          "%.2f dB (%s)" % (args.port, FINE * voxel, p,
                            "limit > %.0f dB" % limit if limit else "reported only"))
    for w in warnings:
        print("  warning:", w.strip().splitlines()[-1])
    if args.save:
        out = os.environ.get("PREINTEGRATION_TEMP_DIR", ".")
        os.makedirs(out, exist_ok=True)
        R.save_png(ours, os.path.join(out, "Port_%s_ours.png" % args.port))
        R.save_png(ref, os.path.join(out, "Port_%s_vtk.png" % args.port))

    failures = []
    if errors:
        failures.append("errors: %s" % errors)
    if np.count_nonzero(ref.astype(int).sum(-1) != ref[0, 0].astype(int).sum()) < 200:
        failures.append("VTK's picture is empty: nothing to compare")
    for text in expected:
        n = sum(text.lower() in w.lower() for w in warnings)
        if n != 1:
            failures.append("expected one warning about %r, got %d" % (text, n))
    if limit is not None and not p > limit:
        failures.append("%.2f dB <= %.0f dB" % (p, limit))
    if failures:
        sys.exit("FAILED: " + "; ".join(failures))
    print("ok")


if __name__ == "__main__":
    main()
