"""pvbatch: a 3-component array in "Pre-integrated Volume", by the colour map's vector mode.

    TestPVVectors.py N

ParaView volume-renders a multi-component array by its colour map's vector mode
(Magnitude, or Component k), as vtkImageVolumeRepresentation tells vtkSmartVolumeMapper;
the plugin's representation tells our mapper the same and builds the table over the
range of what is drawn (the magnitude's or the component's, reduced over the ranks). The
volume: three float fields from the phantom's scalars s (s, 255 - s, 0.5 s + 20), one
corner voxel of component 1 and of the magnitude above the rest (only one piece holds
it). For Magnitude and Component 1, each with the phantom's smooth TF remapped to that
field's range: serial pvbatch against the float64 reference of the one-component field
(>= 40 dB, ParaView's camera), mpirun -np N against serial (>= 50 dB), the table's range
the field's range. Then an 8-bit RGBA array with "Map Scalars" off (dependent components,
serial) against VTK's ray caster at fine sampling (>= 45 dB); the dependent cases in
parallel are TestPVComponents.py's.
"""
import os
import sys

import numpy as np
import vtk
from vtk.util import numpy_support

import pv_testing as T
from preintegration import reference as R

T.require_plugin()
ranks = int(sys.argv[1]) if len(sys.argv) > 1 else 2
out = T.temp_dir("Vectors-np%d" % ranks)

phantom = R.phantom_volume((64, 64, 64))
s = numpy_support.vtk_to_numpy(phantom.GetPointData().GetScalars()).astype(np.float32)
data = np.stack([s, 255.0 - s, 0.5 * s + 20.0], axis=1)
data[0] = (10.0, 300.0, 20.0)  # the corner: component 1's and the magnitude's maximum
magnitude = np.sqrt((data.astype(np.float64) ** 2).sum(axis=1)).astype(np.float32)


def image_of(values, name):
    img = vtk.vtkImageData()
    img.CopyStructure(phantom)
    arr = numpy_support.numpy_to_vtk(np.ascontiguousarray(values), deep=1)
    arr.SetName(name)
    img.GetPointData().SetScalars(arr)
    return img


def remapped_smooth(lo, hi):
    """The phantom's smooth TF with its nodes moved from [0, 255] to [lo, hi]."""
    base = R.phantom_smooth_property(phantom)
    prop = vtk.vtkVolumeProperty()
    otf, ctf = vtk.vtkPiecewiseFunction(), vtk.vtkColorTransferFunction()
    a, b = (hi - lo) / 255.0, lo
    node = [0.0] * 6
    for i in range(base.GetRGBTransferFunction(0).GetSize()):
        base.GetRGBTransferFunction(0).GetNodeValue(i, node)
        ctf.AddRGBPoint(a * node[0] + b, *node[1:4])
    node = [0.0] * 4
    for i in range(base.GetScalarOpacity(0).GetSize()):
        base.GetScalarOpacity(0).GetNodeValue(i, node)
        otf.AddPoint(a * node[0] + b, node[1])
    prop.SetColor(ctf)
    prop.SetScalarOpacity(otf)
    prop.SetScalarOpacityUnitDistance(base.GetScalarOpacityUnitDistance(0))
    prop.SetInterpolationTypeToLinear()
    return prop


vti = os.path.join(out, "vectors.vti")
T.write_volume(image_of(data, "vectors"), vti)
cases = {
    "Magnitude": (dict(mode="Magnitude"), magnitude),
    "Component1": (dict(mode="Component", component=1), data[:, 1].copy()),
}
for label, (vector, field) in cases.items():
    field_image = image_of(field, "field")
    lo, hi = float(field.min()), float(field.max())
    prop = remapped_smooth(float(field[1:].min()), float(field[1:].max()))  # (not the corner)
    cfg = dict(T.tf_config(prop), volume=vti, array="vectors", vector=vector,
               size=[160, 160], cameras=[dict(azimuth=30, elevation=20, zoom=1.3)])
    results = {name: T.render(cfg, out, "%s-%s" % (label, name), np_=n)
               for name, n in (("serial", None), ("np%d" % ranks, ranks))}
    cam = results["serial"]["cameras"][0]
    T.check(np.allclose(cam["PreIntegrationTableRange"], [lo, hi], rtol=1e-6),
            "%s: the table spans the field's range %s (%.6g, %.6g)"
            % (label, cam["PreIntegrationTableRange"], lo, hi))
    serial = T.read_png(cam["png"])
    parallel = T.read_png(results["np%d" % ranks]["cameras"][0]["png"])
    T.check(serial.max() > 60, "%s: the serial image is not blank" % label)
    ref = T.reference(field_image, prop, cam)
    p = T.psnr(serial, ref)
    T.check(p >= 40.0, "%s: pvbatch vs the float64 reference of the field %.2f dB (>= 40)"
            % (label, p))
    p = T.psnr(parallel, serial)
    T.check(p >= 50.0, "%s: np%d vs serial %.2f dB (>= 50)" % (label, ranks, p))

# RGBA colour, "Map Scalars" off (dependent components: the data's colour, the opacity
# function over the alpha channel), serial: against VTK 9.1's ray caster at d = 0.05 on the
# same camera (the float64 reference has no RGBA). (Dependent components in parallel, with
# the ranges reduced over the ranks: TestPVComponents.py.)
t = s / 255.0
rgba = np.stack([255.0 * t, 255.0 * (1.0 - t), 255.0 * (0.5 + 0.5 * np.sin(6.0 * t)),
                 20.0 + 180.0 * t], axis=1).astype(np.uint8)
rgba_image = image_of(rgba, "rgba")
vti = os.path.join(out, "rgba.vti")
T.write_volume(rgba_image, vti)
prop = remapped_smooth(20.0 + 180.0 * 20.0 / 255.0, 20.0 + 180.0 * 200.0 / 255.0)
prop.IndependentComponentsOff()
cfg = dict(T.tf_config(prop), volume=vti, array="rgba", size=[160, 160],
           properties=dict(MapScalars=0), cameras=[dict(azimuth=30, elevation=20, zoom=1.3)])
cam = T.render(cfg, out, "RGBA-serial")["cameras"][0]
serial = T.read_png(cam["png"])
T.check(serial.max() > 60, "RGBA: the serial image is not blank")
gpu = vtk.vtkGPUVolumeRayCastMapper()
gpu.SetAutoAdjustSampleDistances(False)
gpu.SetSampleDistance(0.05)
gpu.SetUseJittering(False)
prop.SetScalarOpacityUnitDistance(0, cfg["unit_distance"])  # what ParaView sets
p = T.psnr(serial, T.reference(rgba_image, prop, cam, mapper=gpu))
T.check(p >= 45.0, "RGBA, Map Scalars off: pvbatch vs VTK's ray caster at d = 0.05 %.2f dB "
        "(>= 45)" % p)

