"""pvbatch: dependent components (LA, RGBA) in "Pre-integrated Volume", serial and np N.

    TestPVComponents.py N

ParaView 5.11's "Volume" sends a 2- or 4-component array to vtkSmartVolumeMapper as
dependent components (IndependentComponents off, vector mode COMPONENT 0) when "Map
Scalars" is off or "Multi Components Mapping" is on (vtkImageVolumeRepresentation::
UpdateMapperParameters); the plugin's representation tells our mapper the same, and gives
it the whole dataset's range of every component (reduced over the ranks:
vtkPreIntegrationComponentRanges), since the dependent tables and the texture's
normalisation span the components' ranges. Each volume has one corner voxel outside the
rest's range in every component (only one piece holds it), so a rank drawing over its
own piece's ranges would differ from serial. Cases: 8-bit RGBA with Map Scalars off, float
LA and float RGBA with Multi Components Mapping. Each: serial pvbatch against our mapper in
the VTK 9.1 build at the same scene (ParaView's camera, WorldSliceLattice on as in the
plugin) >= 50 dB; mpirun -np N against serial >= 50 dB (FXAA off); the table the
representation reports over the opacity component's whole range. Then three components
with Map Scalars off (dependent, refused as VTK refuses them): the error, nothing drawn.
"""
import json
import os
import sys

import numpy as np
import vtk
from vtk.util import numpy_support

import pv_testing as T
from preintegration import reference as R
from preintegration import vtkPreIntegratedVolumeMapper as Mapper

T.require_plugin()
ranks = int(sys.argv[1]) if len(sys.argv) > 1 else 2
out = T.temp_dir("Components-np%d" % ranks)

phantom = R.phantom_volume((48, 48, 48))
s = numpy_support.vtk_to_numpy(phantom.GetPointData().GetScalars()).astype(np.float64)
t = s / 255.0


def image_of(values, name):
    img = vtk.vtkImageData()
    img.CopyStructure(phantom)
    arr = numpy_support.numpy_to_vtk(np.ascontiguousarray(values), deep=1)
    arr.SetName(name)
    img.GetPointData().SetScalars(arr)
    return img


def property_over(color_range, opacity_range):
    """The phantom's smooth TF: its colour nodes moved from [0, 255] to color_range, its
    opacity nodes to opacity_range (dependent components: the colour function is of
    component 0, the opacity function of the last)."""
    base = R.phantom_smooth_property(phantom)
    prop = vtk.vtkVolumeProperty()
    otf, ctf = vtk.vtkPiecewiseFunction(), vtk.vtkColorTransferFunction()
    node = [0.0] * 6
    lo, hi = color_range
    for i in range(base.GetRGBTransferFunction(0).GetSize()):
        base.GetRGBTransferFunction(0).GetNodeValue(i, node)
        ctf.AddRGBPoint(lo + (hi - lo) * node[0] / 255.0, *node[1:4])
    node = [0.0] * 4
    lo, hi = opacity_range
    for i in range(base.GetScalarOpacity(0).GetSize()):
        base.GetScalarOpacity(0).GetNodeValue(i, node)
        otf.AddPoint(lo + (hi - lo) * node[0] / 255.0, node[1])
    prop.SetColor(ctf)
    prop.SetScalarOpacity(otf)
    prop.SetScalarOpacityUnitDistance(base.GetScalarOpacityUnitDistance(0))
    prop.SetInterpolationTypeToLinear()
    prop.IndependentComponentsOff()
    return prop


rgba8 = np.stack([255.0 * t, 255.0 * (1.0 - t), 255.0 * (0.5 + 0.5 * np.sin(6.0 * t)),
                  20.0 + 180.0 * t], axis=1).astype(np.uint8)
rgba8[0] = (255, 255, 0, 255)  # the corner: alpha's maximum (the rest 20-200)
la = np.stack([s, 0.5 * s + 30.0], axis=1).astype(np.float32)
la[0] = (-60.0, 400.0)  # the corner: component 0's minimum, 1's maximum
rgbaf = np.stack([t, 1.0 - t, 0.5 + 0.5 * np.cos(5.0 * t), 0.1 + 0.6 * t],
                 axis=1).astype(np.float32)
rgbaf[0] = (1.0, 1.0, 1.0, 0.95)  # the corner: alpha's maximum (the rest 0.1-0.7)
cases = {
    # name: (array, display properties, colour function's range, opacity function's range)
    "RGBA8-MapScalarsOff": (rgba8, dict(MapScalars=0), (0.0, 255.0), (20.0, 200.0)),
    "LA-MultiComponentsMapping": (la, dict(MapScalars=1, MultiComponentsMapping=1),
                                  (0.0, 255.0), (30.0, 157.5)),
    "RGBAfloat-MultiComponentsMapping": (rgbaf, dict(MapScalars=1, MultiComponentsMapping=1),
                                         (0.0, 1.0), (0.1, 0.7)),
}
for label, (values, properties, crange, orange) in cases.items():
    image = image_of(values, "channels")
    vti = os.path.join(out, label + ".vti")
    T.write_volume(image, vti)
    prop = property_over(crange, orange)
    cfg = dict(T.tf_config(prop), volume=vti, array="channels", size=[128, 128],
               properties=properties, cameras=[dict(azimuth=30, elevation=20, zoom=1.3)])
    results = {name: T.render(cfg, out, "%s-%s" % (label, name), np_=n)
               for name, n in (("serial", None), ("np%d" % ranks, ranks))}
    cam = results["serial"]["cameras"][0]
    last = values.shape[1] - 1
    whole = (float(values[:, last].min()), float(values[:, last].max()))
    for name, result in results.items():
        got = result["cameras"][0]["PreIntegrationTableRange"]
        T.check(np.allclose(got, whole, rtol=1e-6),
                "%s %s: the table spans the opacity component's whole range %s (%.6g, %.6g)"
                % (label, name, got, whole[0], whole[1]))
    serial = T.read_png(cam["png"])
    parallel = T.read_png(results["np%d" % ranks]["cameras"][0]["png"])
    T.check(serial.max() > 60, "%s: the serial image is not blank" % label)
    mapper = Mapper()
    mapper.WorldSliceLatticeOn()  # as the plugin's representation
    mapper.SetVectorMode(Mapper.COMPONENT)  # what ParaView gives dependent components
    mapper.SetVectorComponent(0)
    prop.SetScalarOpacityUnitDistance(0, cfg["unit_distance"])  # what ParaView sets
    p = T.psnr(serial, T.reference(image, prop, cam, mapper=mapper))
    T.check(p >= 50.0, "%s: pvbatch vs our mapper in VTK at the same scene %.2f dB (>= 50)"
            % (label, p))
    p = T.psnr(parallel, serial)
    T.check(p >= 50.0, "%s: np%d vs serial %.2f dB (>= 50)" % (label, ranks, p))

# Three components with Map Scalars off: dependent, which VTK refuses (its GPU mapper under
# "Volume" too): our mapper's error in pvbatch's output, nothing drawn.
rgb = image_of(rgba8[:, :3].copy(), "channels")
vti = os.path.join(out, "RGB.vti")
T.write_volume(rgb, vti)
prop = property_over((0.0, 255.0), (0.0, 255.0))
cfg = dict(T.tf_config(prop), volume=vti, array="channels", size=[64, 64],
           properties=dict(MapScalars=0), cameras=[dict(azimuth=30)],
           output=os.path.join(out, "RGB-serial"))
path = os.path.join(out, "RGB-serial-config.json")
with open(path, "w") as f:
    json.dump(cfg, f)
text, _ = T.pv_run(["pvbatch", T.PV_RENDER, path])
T.check("either 2 or 4 component scalars" in text,
        "RGB, Map Scalars off: the mapper's error is in pvbatch's output")
with open(cfg["output"] + ".json") as f:
    png = json.load(f)["cameras"][0]["png"]
T.check(T.read_png(png).max() == 0, "RGB, Map Scalars off: nothing is drawn")
