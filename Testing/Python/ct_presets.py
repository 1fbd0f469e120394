"""CT transfer-function presets of a common medical viewer, and a CT-like phantom in HU.

The presets' opacity and colour points are those of 3D Slicer's volume-rendering presets
(Modules/Loadable/VolumeRendering/Resources/presets.xml), in Hounsfield units: sharp
opacity ramps a few to a few tens of HU wide. Shading and gradient opacity are left off
(the issue's real-data quality target is unshaded). ``hu_offset`` places them on data
stored as HU + offset (prone.mha: HU + 1024).

MICRO_CT_PRESETS: gradient-opacity presets for 8-bit micro-CT (engine.mha, bonsai.mha),
in stored values 0..255. Slicer's presets.xml (as stored for this project) holds no
micro-CT preset, and every gradientOpacity there is the constant 1 ("4 0 1 255 1"), so
"uCT-GO" is reproduced, not copied: a CT-Bone-like ramp to an opacity of exactly 1 (as
Slicer's CT-Soft-Tissue, CT-MIP, MR-MIP), a gradient opacity from 0 at 0 to 1 at 255 in
Slicer's x range (VTK clamps |g| to a quarter of the data range, so G <= 0.25 on 8-bit
data), and Slicer's CT shading (ambient 0.1, diffuse 0.9, specular 0.2, power 10).

phantom(): a 64^3 int16 CT-like volume in HU (air, fat, soft tissue, organs, contrast
vessels, lungs, cortical and trabecular bone), smoothed like a CT's partial volume.
"""
import numpy as np
import vtk
from vtkmodules.util.numpy_support import numpy_to_vtk

# name: (opacity [(HU, a)], colour [(HU, r, g, b)]), from Slicer's presets.xml.
PRESETS = {
    "CT-AAA": ([(-3024, 0), (143.556, 0), (166.222, 0.686275), (214.389, 0.696078),
                (419.736, 0.833333), (3071, 0.803922)],
               [(-3024, 0, 0, 0), (143.556, 0.615686, 0.356863, 0.184314),
                (166.222, 0.882353, 0.603922, 0.290196), (214.389, 1, 1, 1),
                (419.736, 1, 0.937033, 0.954531), (3071, 0.827451, 0.658824, 1)]),
    "CT-Bone": ([(-3024, 0), (-16.4458, 0), (641.385, 0.715686), (3071, 0.705882)],
                [(-3024, 0, 0, 0), (-16.4458, 0.729412, 0.254902, 0.301961),
                 (641.385, 0.905882, 0.815686, 0.552941), (3071, 1, 1, 1)]),
    "CT-Cardiac": ([(-3024, 0), (-77.6875, 0), (94.9518, 0.285714), (179.052, 0.553571),
                    (260.439, 0.848214), (3071, 0.875)],
                   [(-3024, 0, 0, 0), (-77.6875, 0.54902, 0.25098, 0.14902),
                    (94.9518, 0.882353, 0.603922, 0.290196), (179.052, 1, 0.937033, 0.954531),
                    (260.439, 0.615686, 0, 0), (3071, 0.827451, 0.658824, 1)]),
    "CT-Chest-Contrast-Enhanced": (
        [(-3024, 0), (67.0106, 0), (251.105, 0.446429), (439.291, 0.625), (3071, 0.616071)],
        [(-3024, 0, 0, 0), (67.0106, 0.54902, 0.25098, 0.14902),
         (251.105, 0.882353, 0.603922, 0.290196), (439.291, 1, 0.937033, 0.954531),
         (3071, 0.827451, 0.658824, 1)]),
    "CT-Coronary-Arteries-2": (
        [(-2048, 0), (142.677, 0), (145.016, 0.116071), (192.174, 0.5625), (217.24, 0.776786),
         (384.347, 0.830357), (3661, 0.830357)],
        [(-2048, 0, 0, 0), (142.677, 0, 0, 0), (145.016, 0.615686, 0, 0.0156863),
         (192.174, 0.909804, 0.454902, 0), (217.24, 0.972549, 0.807843, 0.611765),
         (384.347, 0.909804, 0.909804, 1), (3661, 1, 1, 1)]),
    "CT-Fat": ([(-1000, 0), (-100, 0), (-99, 0.15), (-60, 0.15), (-59, 0), (101.2, 0), (952, 0)],
               [(-1000, 0.3, 0.3, 1), (-497.5, 0.3, 1, 0.3), (-99, 0, 0, 1), (-76.946, 0, 1, 0),
                (-65.481, 0.835431, 0.888889, 0.0165387), (83.89, 1, 0, 0), (463.28, 1, 0, 0),
                (659.15, 1, 0.912535, 0.0374849), (2952, 1, 0.300267, 0.299886)]),
    "CT-Liver-Vasculature": (
        [(-2048, 0), (149.113, 0), (157.884, 0.482143), (339.96, 0.660714), (388.526, 0.830357),
         (1197.95, 0.839286), (3661, 0.848214)],
        [(-2048, 0, 0, 0), (149.113, 0, 0, 0), (157.884, 0.501961, 0.25098, 0),
         (339.96, 0.695386, 0.59603, 0.36886), (388.526, 0.854902, 0.85098, 0.827451),
         (1197.95, 1, 1, 1), (3661, 1, 1, 1)]),
    "CT-Lung": ([(-1000, 0), (-600, 0), (-599, 0.15), (-400, 0.15), (-399, 0), (2952, 0)],
                [(-1000, 0.3, 0.3, 1), (-600, 0, 0, 1), (-530, 0.134704, 0.781726, 0.0724558),
                 (-460, 0.929244, 1, 0.109473), (-400, 0.888889, 0.254949, 0.0240258),
                 (2952, 1, 0.3, 0.3)]),
    "CT-Muscle": ([(-3024, 0), (-155.407, 0), (217.641, 0.676471), (419.736, 0.833333),
                   (3071, 0.803922)],
                  [(-3024, 0, 0, 0), (-155.407, 0.54902, 0.25098, 0.14902),
                   (217.641, 0.882353, 0.603922, 0.290196), (419.736, 1, 0.937033, 0.954531),
                   (3071, 0.827451, 0.658824, 1)]),
    "CT-Soft-Tissue": ([(-2048, 0), (-167.01, 0), (-160, 1), (240, 1), (3661, 1)],
                       [(-2048, 0, 0, 0), (-167.01, 0, 0, 0), (-160, 0.0556356, 0.0556356, 0.0556356),
                        (240, 1, 1, 1), (3661, 1, 1, 1)]),
}

# name: (opacity [(v, a)], colour [(v, r, g, b)], gradient opacity [(|g|, G)]), 8-bit values.
MICRO_CT_PRESETS = {
    "uCT-GO": ([(0, 0), (60, 0), (100, 1), (255, 1)],
               [(0, 0, 0, 0), (60, 0.729412, 0.254902, 0.301961),
                (100, 0.905882, 0.815686, 0.552941), (255, 1, 1, 1)],
               [(0, 0), (255, 1)]),
}
MICRO_CT_SHADING = (0.1, 0.9, 0.2, 10.0)  # ambient, diffuse, specular, specular power


def micro_ct_property(name, shade=True, gradient_opacity=True):
    """A vtkVolumeProperty of a MICRO_CT_PRESETS preset (8-bit values)."""
    opacity, colour, gradient = MICRO_CT_PRESETS[name]
    prop = vtk.vtkVolumeProperty()
    otf = vtk.vtkPiecewiseFunction()
    for v, a in opacity:
        otf.AddPoint(v, a)
    ctf = vtk.vtkColorTransferFunction()
    for v, r, g, b in colour:
        ctf.AddRGBPoint(v, r, g, b)
    prop.SetScalarOpacity(otf)
    prop.SetColor(ctf)
    if gradient_opacity:
        gtf = vtk.vtkPiecewiseFunction()
        for m, a in gradient:
            gtf.AddPoint(m, a)
        prop.SetGradientOpacity(gtf)
    prop.SetInterpolationTypeToLinear()
    if shade:
        ka, kd, ks, power = MICRO_CT_SHADING
        prop.ShadeOn()
        prop.SetAmbient(ka)
        prop.SetDiffuse(kd)
        prop.SetSpecular(ks)
        prop.SetSpecularPower(power)
    return prop


def preset_property(name, hu_offset=0.0, unit_distance=1.0):
    """A vtkVolumeProperty of the preset on data stored as HU + hu_offset (unshaded)."""
    opacity, colour = PRESETS[name]
    otf = vtk.vtkPiecewiseFunction()
    for hu, a in opacity:
        otf.AddPoint(hu + hu_offset, a)
    ctf = vtk.vtkColorTransferFunction()
    for hu, r, g, b in colour:
        ctf.AddRGBPoint(hu + hu_offset, r, g, b)
    prop = vtk.vtkVolumeProperty()
    prop.SetScalarOpacity(otf)
    prop.SetColor(ctf)
    prop.SetScalarOpacityUnitDistance(unit_distance)
    prop.SetInterpolationTypeToLinear()
    prop.ShadeOff()
    return prop


def phantom(n=64):
    """An n^3 int16 CT-like phantom in HU (1 mm voxels)."""
    z, y, x = np.mgrid[0:n, 0:n, 0:n].astype(np.float64)
    u, v, w = (2 * x / (n - 1) - 1, 2 * y / (n - 1) - 1, 2 * z / (n - 1) - 1)
    hu = np.full((n, n, n), -1000.0)                        # air
    body = (u / 0.9) ** 2 + (v / 0.7) ** 2 <= 1.0
    hu[body] = -100.0                                       # subcutaneous fat
    inner = (u / 0.8) ** 2 + (v / 0.6) ** 2 <= 1.0
    hu[inner] = 40.0                                        # soft tissue
    for cx in (-0.4, 0.4):                                  # lungs, upper half
        lung = ((u - cx) / 0.3) ** 2 + ((v + 0.05) / 0.4) ** 2 + ((w - 0.35) / 0.6) ** 2 <= 1
        hu[lung] = -850.0
        vessel = ((u - cx) ** 2 + (v + 0.05) ** 2 <= 0.06 ** 2) & lung
        hu[vessel] = 40.0                                   # pulmonary vessels
    liver = ((u + 0.3) / 0.4) ** 2 + ((v + 0.1) / 0.35) ** 2 + ((w + 0.5) / 0.35) ** 2 <= 1
    hu[liver] = 60.0
    aorta = (u - 0.05) ** 2 + (v - 0.25) ** 2 <= 0.09 ** 2
    hu[aorta] = 300.0                                       # contrast-filled aorta
    spine = u ** 2 + (v - 0.5) ** 2 <= 0.16 ** 2
    hu[spine] = 1200.0                                      # cortical bone
    hu[u ** 2 + (v - 0.5) ** 2 <= 0.1 ** 2] = 300.0         # trabecular bone
    ribs = (np.abs(np.sqrt((u / 0.83) ** 2 + (v / 0.63) ** 2) - 1.0) < 0.04) & \
        (np.cos(w * 14.0) > 0.6)
    hu[ribs] = 900.0
    img = vtk.vtkImageData()
    img.SetDimensions(n, n, n)
    arr = numpy_to_vtk(hu.astype(np.float32).ravel(), deep=True)
    arr.SetName("HU")
    img.GetPointData().SetScalars(arr)
    smooth = vtk.vtkImageGaussianSmooth()                   # a CT's partial volume
    smooth.SetInputData(img)
    smooth.SetStandardDeviations(0.8, 0.8, 0.8)
    smooth.SetRadiusFactors(3.0, 3.0, 3.0)
    cast = vtk.vtkImageCast()
    cast.SetInputConnection(smooth.GetOutputPort())
    cast.SetOutputScalarTypeToShort()
    cast.Update()
    out = vtk.vtkImageData()
    out.DeepCopy(cast.GetOutput())
    out.GetPointData().GetScalars().SetName("HU")
    return out
