"""Ports of VTK 9.1's mask tests with vtkPreIntegratedVolumeMapper (docs/mapper.md "Masks").

usage: TestVTKMaskPorts.py PORT [--save]      (PORT: one of PORTS, or "refusals")

Rendering/Volume/Testing/Cxx at v9.1.0: TestGPURayCastCompositeMask, ...CompositeMaskBlend,
...MIPBinaryMask, ...LabelMap, ...LabelMap1Label, their data (vase_1comp.vti, headsq,
tooth.nhdr) replaced by the CT-like phantom at the original sizes and ranges, each
script's calls sent to our mapper as they are. The same scene is rendered by VTK's
vtkGPUVolumeRayCastMapper at fine sampling (0.05 voxel); where the scene has labels,
VTK's side gets each label's scalar opacity corrected for its step on the CPU (VTK 9.1
applies a label's opacity uncorrected at each sample, so its own picture changes with the
sample distance; ours takes it per ScalarOpacityUnitDistance as every other opacity,
and this makes VTK's fine picture the limit of the same medium). Ours at the script's
settings must be >= LIMIT dB from it, and the picture lit; "composite-mask" is also compared
with its regression baseline (Testing/Data/Baseline/TestVTKMaskPorts_composite-mask.png).
"refusals": a mask of another size, a label function without points, a label-map mask on
RGBA, more labels than supported or than one texture holds, a label gradient opacity
without points -> one clear error
each, a black picture, no OpenGL error, and the good scene renders again after.
"""
import argparse
import os
import sys

import numpy as np
import vtk
from vtk.util import numpy_support

from preintegration import reference as R
from preintegration import vtkPreIntegratedVolumeMapper as Mapper

FINE = 0.05
LIMIT = 45.0
MAXIMUM_LABELS = 63  # vtkPreIntegrationLabelMap::MaximumLabels


def phantom(dims, top, spacing=(1.0, 1.0, 1.0), dtype="uint16"):
    """The phantom (uint16 0..4095) rescaled to 0..top, as dtype."""
    image = R.phantom_volume(dims, dtype="uint16", spacing=spacing)
    s = numpy_support.vtk_to_numpy(image.GetPointData().GetScalars()).astype(np.float64)
    arr = numpy_support.numpy_to_vtk((s * top / 4095.0).round().astype(dtype).ravel(), deep=1)
    image.GetPointData().SetScalars(arr)
    return image


def with_values(image, values):
    out = vtk.vtkImageData()
    out.CopyStructure(image)
    out.GetPointData().SetScalars(numpy_support.numpy_to_vtk(values.ravel(), deep=1))
    return out


def grid_mask(dims):
    """The tests' mask: vtkImageGridSource lines of 1 (spacing 5) and 2 (spacing 6) in a
    vtkImageCheckerboard, as the C++ tests make it."""
    grids = []
    for value, step in ((1, 5), (2, 6)):
        g = vtk.vtkImageGridSource()
        g.SetDataScalarTypeToUnsignedChar()
        g.SetDataExtent(0, dims[0] - 1, 0, dims[1] - 1, 0, dims[2] - 1)
        g.SetLineValue(value)
        g.SetFillValue(0)
        g.SetGridSpacing(step, step, step)
        grids.append(g)
    board = vtk.vtkImageCheckerboard()
    board.SetInputConnection(0, grids[0].GetOutputPort())
    board.SetInputConnection(1, grids[1].GetOutputPort())
    board.Update()
    return board.GetOutput()


def composite_mask(blend):
    """TestGPURayCastCompositeMask(Blend): vase_1comp.vti (8-bit) -> the phantom 0..255
    at 64 x 64 x 80, the grid checkerboard as a label map (labels 1 yellow, 2 red, both
    with the main opacity), MaskBlendFactor blend (the Blend test: 0.1)."""
    def build(cls, settle):
        image = phantom((64, 64, 80), 255, dtype="uint8")
        mapper = cls()
        mapper.SetInputData(image)
        mapper.SetAutoAdjustSampleDistances(0)
        mapper.SetSampleDistance(0.5)
        ctf, otf = vtk.vtkColorTransferFunction(), vtk.vtkPiecewiseFunction()
        prop = vtk.vtkVolumeProperty()
        prop.SetIndependentComponents(True)
        prop.SetColor(ctf)
        prop.SetScalarOpacity(otf)
        prop.SetInterpolationTypeToLinear()
        level, window = 120.0, 240.0
        ctf.AddRGBSegment(level - 0.5 * window, 0, 0, 0, level + 0.5 * window, 1, 1, 1)
        otf.AddSegment(level - 0.5 * window, 0.0, level + 0.5 * window, 1.0)
        mapper.SetBlendModeToComposite()
        prop.ShadeOff()
        mask = grid_mask(image.GetDimensions())
        mapper.SetMaskInput(mask)
        if blend is not None:
            mapper.SetMaskBlendFactor(blend)
        yellow, red = vtk.vtkColorTransferFunction(), vtk.vtkColorTransferFunction()
        yellow.AddRGBSegment(level - 0.5 * window, 0, 1, 0, level + 0.5 * window, 1, 1, 0)
        red.AddRGBSegment(level - 0.5 * window, 0.5, 0, 0, level + 0.5 * window, 1, 0, 0)
        prop.SetLabelColor(1, yellow)
        prop.SetLabelScalarOpacity(1, otf)
        prop.SetLabelColor(2, red)
        prop.SetLabelScalarOpacity(2, otf)
        settle(mapper)
        win, ren = window_for(mapper, prop, 300, 300, (0.1, 0.4, 0.2))
        ren.GetActiveCamera().Zoom(1.5)
        return win, ren, mapper, prop, [image, mask, ctf, otf, yellow, red]
    return build


def mip_binary_mask(cls, settle):
    """TestGPURayCastMIPBinaryMask: headsq quarter (64 x 64 x 93, spacing 3.2 3.2 1.5,
    0..4095) -> the 16-bit phantom; a 7 cm sphere of 255 as a binary mask; MIP."""
    image = phantom((64, 64, 93), 4095, spacing=(3.2, 3.2, 1.5))
    mapper = cls()
    mapper.SetInputData(image)
    mapper.SetMaskTypeToBinary()
    mapper.SetAutoAdjustSampleDistances(0)
    mapper.SetSampleDistance(0.75)
    ctf, otf = vtk.vtkColorTransferFunction(), vtk.vtkPiecewiseFunction()
    prop = vtk.vtkVolumeProperty()
    prop.SetIndependentComponents(True)
    prop.SetColor(ctf)
    prop.SetScalarOpacity(otf)
    prop.SetInterpolationTypeToLinear()
    ctf.AddRGBPoint(0.0, 0, 0, 0)
    ctf.AddRGBPoint(4095.0, 1, 1, 1)
    otf.AddPoint(0.0, 0.0)
    otf.AddPoint(4095.0, 1.0)
    mapper.SetBlendModeToMaximumIntensity()
    nx, ny, nz = image.GetDimensions()
    sp = image.GetSpacing()
    z, y, x = np.mgrid[0:nz, 0:ny, 0:nx].astype(np.float64)
    c = [0.5 * (n - 1) * s for n, s in zip((nx, ny, nz), sp)]
    d2 = (x * sp[0] - c[0]) ** 2 + (y * sp[1] - c[1]) ** 2 + (z * sp[2] - c[2]) ** 2
    mask = with_values(image, np.where(d2 < 70.0 ** 2, 255, 0).astype(np.uint8))
    mapper.SetMaskInput(mask)
    settle(mapper)
    win, ren = window_for(mapper, prop, 300, 300)
    cam = ren.GetActiveCamera()
    cam.SetPosition(-484.648, 261.986, 144.52)
    cam.SetViewUp(-0.078112, 0.176042, -0.981279)
    ren.ResetCamera()
    cam.Zoom(1.5)
    return win, ren, mapper, prop, [image, mask, ctf, otf]


def label_map(cls, settle, gradient=True):
    """TestGPURayCastLabelMap: tooth.nhdr (16-bit, 0..~1400) -> the phantom 0..1400 at
    94 x 94 x 160; label 1 a sphere of radius 35 voxels, label 2 the voxels below 375 in
    the bottom half (the test's rules); the test's functions, label 1's gradient opacity
    gf_1 included (unless not gradient)."""
    image = phantom((94, 94, 160), 1400)
    nx, ny, nz = image.GetDimensions()
    s = numpy_support.vtk_to_numpy(image.GetPointData().GetScalars()).reshape(nz, ny, nx)
    z, y, x = np.mgrid[0:nz, 0:ny, 0:nx].astype(np.float64)
    sphere = (x - 48.23) ** 2 + (y - 48.5) ** 2 + (z - 98.7) ** 2 < 35.0 ** 2
    labels = np.where(sphere, 1, np.where((s < 375) & (z < nz // 2), 2, 0)).astype(np.uint8)
    mask = with_values(image, labels)
    ctf = vtk.vtkColorTransferFunction()
    ctf.SetColorSpaceToDiverging()
    ctf.AddRGBPoint(500, 0.5, 0.1, 0.5)
    ctf.AddRGBPoint(900, 0.9, 0.4, 0.3)
    ctf.AddRGBPoint(1300, 1.0, 0.9, 0.5)
    pf = vtk.vtkPiecewiseFunction()
    for v, a in ((0, 0.0), (500, 0.0), (900, 0.05), (1300, 0.0)):
        pf.AddPoint(v, a)
    ctf_1 = vtk.vtkColorTransferFunction()
    ctf_1.SetColorSpaceToDiverging()
    ctf_1.AddRGBSegment(0, 0, 0, 0, 500, 0.97, 1.0, 0.98)
    ctf_1.AddRGBSegment(500, 0.97, 1.0, 0.98, 1300, 0.97, 1.0, 0.98)
    gf_1 = vtk.vtkPiecewiseFunction()
    gf_1.AddPoint(0, 0)
    gf_1.AddPoint(50, 1.0)
    ctf_2 = vtk.vtkColorTransferFunction()
    ctf_2.SetColorSpaceToDiverging()
    ctf_2.AddRGBPoint(0, 0.01, 0.62, 1.00)
    ctf_2.AddRGBPoint(500, 0.01, 0.62, 1.00)
    ctf_2.AddRGBPoint(1300, 1, 1, 1)
    pf_2 = vtk.vtkPiecewiseFunction()
    pf_2.AddPoint(0, 0.0)
    pf_2.AddPoint(0.0, 1.0, 0.0, 0.0)
    pf_2.AddPoint(375, 0.0)
    pf_2.AddPoint(1300, 0.0)
    prop = vtk.vtkVolumeProperty()
    mapper = cls()
    mapper.SetInputData(image)
    mapper.SetMaskInput(mask)
    mapper.SetMaskTypeToLabelMap()
    mapper.SetUseJittering(1)
    prop.SetColor(ctf)
    prop.SetScalarOpacity(pf)
    prop.SetInterpolationTypeToLinear()
    prop.SetShade(0)
    prop.SetLabelColor(1, ctf_1)
    prop.SetLabelScalarOpacity(1, pf)
    if gradient:
        prop.SetLabelGradientOpacity(1, gf_1)
    prop.SetLabelColor(2, ctf_2)
    prop.SetLabelScalarOpacity(2, pf_2)
    settle(mapper)
    win, ren = window_for(mapper, prop, 301, 300, reset=False)
    cam = ren.GetActiveCamera()
    cam.SetPosition(0, 0, 0)
    cam.SetFocalPoint(0, 1, 0)
    cam.SetViewUp(0, 0, 1)
    ren.ResetCamera()
    cam.Zoom(1.3)
    return win, ren, mapper, prop, [image, mask, ctf, pf, ctf_1, gf_1, ctf_2, pf_2]


def label_map_1label(cls, settle):
    """TestGPURayCastLabelMap1Label (synthetic in VTK too: a vtkSampleFunction sphere,
    127^3, shifted and scaled to 0..255 as short), shaded; the whole volume label 1
    (green), the label's opacity the main one."""
    # vtkSampleFunction's sphere (x^2 + y^2 + z^2 - r^2 at -1 + i * 2/126) computed here:
    # the same doubles, bit for bit (checked against VTK 9.1's vtkSampleFunction), without
    # VTK::ImagingHybrid, which the headless VTK 9.7 build (scripts/build-vtk.sh) leaves out.
    n = 127
    c = -1.0 + np.arange(n) * (2.0 / (n - 1))
    z, y, x = np.meshgrid(c, c, c, indexing="ij")
    sampled = vtk.vtkImageData()
    sampled.SetDimensions(n, n, n)
    sampled.SetOrigin(-1.0, -1.0, -1.0)
    sampled.SetSpacing(2.0 / (n - 1), 2.0 / (n - 1), 2.0 / (n - 1))
    values = numpy_support.numpy_to_vtk((x * x + y * y + z * z - 0.1 * 0.1).ravel(), deep=1)
    sampled.GetPointData().SetScalars(values)
    lo, hi = values.GetRange()
    shift = vtk.vtkImageShiftScale()
    shift.SetInputData(sampled)
    shift.SetShift(-lo)
    shift.SetScale(255.0 / (hi - lo))
    shift.SetOutputScalarTypeToShort()
    shift.Update()
    image = vtk.vtkImageData()
    image.DeepCopy(shift.GetOutput())
    mapper = cls()
    mapper.SetBlendModeToComposite()
    mapper.SetInputData(image)
    mapper.SetAutoAdjustSampleDistances(True)
    otf = vtk.vtkPiecewiseFunction()
    for v, a in ((0.0, 0.0), (80.0, 1.0), (80.1, 0.0), (255.0, 0.0)):
        otf.AddPoint(v, a)
    ctf = vtk.vtkColorTransferFunction()
    ctf.AddRGBPoint(0.0, 1.0, 0.0, 0.0)
    ctf.AddRGBPoint(40.0, 1.0, 0.0, 0.0)
    ctf.AddRGBPoint(255.0, 1.0, 0.0, 1.0)
    prop = vtk.vtkVolumeProperty()
    prop.SetShade(True)
    prop.SetIndependentComponents(True)
    prop.SetColor(ctf)
    prop.SetScalarOpacity(otf)
    prop.SetInterpolationTypeToLinear()
    labels = with_values(image, np.ones(image.GetNumberOfPoints(), dtype=np.uint8))
    green = vtk.vtkColorTransferFunction()
    for v in (0.0, 40.0, 255.0):
        green.AddRGBPoint(v, 0.0, 1.0, 0.0)
    prop.SetLabelColor(1, green)
    prop.SetLabelScalarOpacity(1, otf)
    mapper.SetMaskInput(labels)
    settle(mapper)
    win, ren = window_for(mapper, prop, 301, 300, (0.3, 0.3, 0.3))
    return win, ren, mapper, prop, [image, labels, otf, ctf, green]


def window_for(mapper, prop, w, h, background=(0.0, 0.0, 0.0), reset=True):
    volume = vtk.vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    win = vtk.vtkRenderWindow()
    win.SetSize(w, h)
    win.SetMultiSamples(0)
    win.OffScreenRenderingOn()
    ren = vtk.vtkRenderer()
    ren.SetBackground(*background)
    win.AddRenderer(ren)
    ren.AddVolume(volume)
    if reset:
        ren.ResetCamera()
    ren._keep = volume
    return win, ren


def corrected(f, step, unit):
    """f's opacity corrected for a step (1 - (1 - a)^(step / unit)), finely sampled."""
    out = vtk.vtkPiecewiseFunction()
    lo, hi = f.GetRange()
    xs = set(np.linspace(lo, hi, 2049))
    node = [0.0] * 4
    for i in range(f.GetSize()):
        f.GetNodeValue(i, node)
        xs.add(node[0])
    for x in sorted(xs):
        a = min(max(f.GetValue(x), 0.0), 1.0)
        out.AddPoint(x, 1.0 - (1.0 - a) ** (step / unit) if a < 1.0 else 1.0)
    return out


def vtk_fine(voxel):
    def settle(m):
        m.SetAutoAdjustSampleDistances(False)
        m.SetLockSampleDistanceToInputSpacing(False)
        m.SetUseJittering(False)
        m.SetImageSampleDistance(1.0)
        m.SetSampleDistance(FINE * voxel)
    return settle


def vtk_labels_corrected(prop, step):
    """VTK's label opacities as per unit distance (see the module's comment)."""
    unit = prop.GetScalarOpacityUnitDistance()
    keep = []
    labels = [k for k in range(1, 256) if prop.GetLabelColor(k) is not None or
              prop.GetLabelScalarOpacity(k) is not None]  # (GetLabelMapLabels: not wrapped)
    for label in labels:
        own = prop.GetLabelScalarOpacity(label)
        c = corrected(own if own is not None else prop.GetScalarOpacity(), step, unit)
        prop.SetLabelScalarOpacity(label, c)
        keep.append(c)
    return keep


def vtk_as_main(voxel):
    """VTK at fine sampling with label 1's functions as the main ones and no mask: for a
    volume that is all label 1, VTK's rule where its label tables resolve the functions
    (they are 1024 nearest-sampled bins over the range: the 1 -> 0 drop over 0.1 of
    255 of label-map-1label's opacity falls between two, and VTK's own label picture is
    26.5 dB from this one with the same functions)."""
    fine = vtk_fine(voxel)

    def settle(m):
        fine(m)
        m.SetMaskInput(None)
    return settle


# name: (build, the smallest spacing: VTK's fine step is FINE times it)
PORTS = {
    "composite-mask": (composite_mask(None), 1.0),
    "composite-mask-blend": (composite_mask(0.1), 1.0),
    "mip-binary-mask": (mip_binary_mask, 1.5),
    "label-map": (label_map, 1.0),
    "label-map-1label": (label_map_1label, 2.0 / 126.0),
}
BASELINE = {"composite-mask": "TestVTKMaskPorts_composite-mask.png"}
AS_MAIN = {"label-map-1label"}  # compared with vtk_as_main


class Events:
    def __init__(self, mapper):
        self.errors, self.warnings = [], []

        @vtk.calldata_type(vtk.VTK_STRING)
        def on_error(_o, _e, text):
            self.errors.append(text)

        @vtk.calldata_type(vtk.VTK_STRING)
        def on_warning(_o, _e, text):
            self.warnings.append(text)
        self.handlers = (on_error, on_warning)
        mapper.AddObserver("ErrorEvent", on_error)
        mapper.AddObserver("WarningEvent", on_warning)


def lit(img, background):
    return int(np.count_nonzero(np.abs(img.astype(int) - background).sum(-1) > 3))


def run_port(name, save):
    build, voxel = PORTS[name]
    win, ren, mapper, prop, keep = build(Mapper, lambda m: None)
    events = Events(mapper)
    win.Render()
    ours = R.grab_rgb(win)
    bg = ours[0, 0].astype(int)
    win_v, ren_v, m_v, prop_v, keep_v = build(vtk.vtkGPUVolumeRayCastMapper, vtk_fine(voxel))
    keep_v.append(vtk_labels_corrected(prop_v, m_v.GetSampleDistance()))
    win_v.Render()
    ref = R.grab_rgb(win_v)
    if name in AS_MAIN:
        own = R.psnr(ours, ref)
        win_v, ren_v, m_v, prop_v, keep_v = build(
            vtk.vtkGPUVolumeRayCastMapper, vtk_as_main(voxel))
        prop_v.SetColor(prop_v.GetLabelColor(1))
        win_v.Render()
        ref_own, ref = ref, R.grab_rgb(win_v)
        print("  (VTK's own label-map picture: %.2f dB from ours, %.2f from VTK's with the "
              "label's functions as the main ones)" % (own, R.psnr(ref_own, ref)))
    p = R.psnr(ours, ref)
    print("%s: ours (the script's settings; %d slices, d = %.4g) vs vtkGPUVolumeRayCastMapper "
          "at d = %.4g: %.2f dB (limit %.0f); %d pixels lit" % (
              name, mapper.GetLastNumberOfSlices(), mapper.GetEffectiveSampleDistance(),
              m_v.GetSampleDistance(), p, LIMIT, lit(ours, bg)))
    failures = []
    if save:
        out = os.environ.get("PREINTEGRATION_TEMP_DIR", ".")
        os.makedirs(out, exist_ok=True)
        R.save_png(ours, os.path.join(out, "MaskPort_%s_ours.png" % name))
        R.save_png(ref, os.path.join(out, "MaskPort_%s_vtk.png" % name))
    if name in BASELINE:
        base_dir = os.environ.get("PREINTEGRATION_BASELINE_DIR", os.path.join(
            os.path.dirname(os.path.abspath(__file__)), "..", "Data", "Baseline"))
        path = os.path.join(base_dir, BASELINE[name])
        if not os.path.exists(path):
            out = os.environ.get("PREINTEGRATION_TEMP_DIR", ".")
            R.save_png(ours, os.path.join(out, BASELINE[name]))
            failures.append("no baseline %s (written to %s)" % (path, out))
        else:
            r = vtk.vtkPNGReader()
            r.SetFileName(path)
            r.Update()
            o = r.GetOutput()
            w, h, _ = o.GetDimensions()
            base = numpy_support.vtk_to_numpy(o.GetPointData().GetScalars()).reshape(
                h, w, -1)[::-1, :, :3]
            pb = R.psnr(ours, np.ascontiguousarray(base))
            print("  vs its baseline %s: %.2f dB (limit 50)" % (BASELINE[name], pb))
            if not pb >= 50.0:
                failures.append("%.2f dB from the baseline" % pb)
    for w in events.warnings:
        print("  warning:", w.strip().splitlines()[-1])
    if events.errors or mapper.GetGLErrorCount():
        failures.append("errors: %s" % events.errors)
    if lit(ref, ref[0, 0].astype(int)) < 500 or lit(ours, bg) < 500:
        failures.append("a picture is (nearly) empty")
    if not p >= LIMIT:
        failures.append("%.2f dB < %.0f dB" % (p, LIMIT))
    return failures


def refusals():
    """Each bad input: one error naming it, nothing drawn, no GL error; then good again."""
    failures = []
    good = composite_mask(None)

    def too_small(win, mapper, prop, keep):
        small = vtk.vtkImageData()
        small.SetDimensions(16, 16, 16)
        small.AllocateScalars(vtk.VTK_UNSIGNED_CHAR, 1)
        keep.append(small)
        mapper.SetMaskInput(small)

    def no_points(win, mapper, prop, keep):
        empty = vtk.vtkPiecewiseFunction()
        keep.append(empty)
        prop.SetLabelScalarOpacity(2, empty)

    def rgba(win, mapper, prop, keep):
        image = mapper.GetInput()
        s = numpy_support.vtk_to_numpy(image.GetPointData().GetScalars())
        four = vtk.vtkImageData()
        four.CopyStructure(image)
        four.GetPointData().SetScalars(numpy_support.numpy_to_vtk(
            np.stack([s, s, s, s], axis=1).astype(np.uint8), deep=1))
        keep.append(four)
        mapper.SetInputData(four)
        prop.IndependentComponentsOff()

    def too_many(win, mapper, prop, keep):
        for label in range(3, 3 + MAXIMUM_LABELS):
            prop.SetLabelColor(label, prop.GetLabelColor(1))

    def beyond_texture(win, mapper, prop, keep):
        # 40 labels of 1024 x 1024 tables: 41984 rows, beyond any GL_MAX_TEXTURE_SIZE here
        mapper.GetPreIntegrationTable().SetTableSize(1024)
        for label in range(3, 3 + 38):
            prop.SetLabelColor(label, prop.GetLabelColor(1))

    def gradient_no_points(win, mapper, prop, keep):
        empty = vtk.vtkPiecewiseFunction()
        keep.append(empty)
        prop.SetLabelGradientOpacity(1, empty)

    cases = (("a mask of another size", too_small, "not the volume's"),
             ("a label function without points", no_points, "has no points"),
             ("a label map on RGBA", rgba, "several components"),
             ("more labels than supported", too_many, "at most"),
             ("more labels than the texture holds", beyond_texture, "texture size limit"),
             ("a label gradient opacity without points", gradient_no_points,
              "gradient opacity function of label 1 has no points"))
    for what, spoil, message in cases:
        win, ren, mapper, prop, keep = good(Mapper, lambda m: None)
        events = Events(mapper)
        spoil(win, mapper, prop, keep)
        win.Render()
        img = R.grab_rgb(win)
        bg = np.array([int(0.1 * 255 + 0.5), int(0.4 * 255 + 0.5), int(0.2 * 255 + 0.5)])
        ok = (len(events.errors) >= 1 and message in events.errors[0] and
              lit(img, bg) == 0 and mapper.GetGLErrorCount() == 0)
        print("%s: %s: %s" % ("ok" if ok else "FAILED", what,
                              events.errors[0].strip().splitlines()[-1][:160]
                              if events.errors else "no error"))
        if not ok:
            failures.append(what)
    # After bad input the good scene again.
    win, ren, mapper, prop, keep = good(Mapper, lambda m: None)
    events = Events(mapper)
    mapper.SetMaskInput(None)
    win.Render()
    mapper.SetMaskInput(grid_mask(mapper.GetInput().GetDimensions()))
    win.Render()
    img = R.grab_rgb(win)
    if events.errors or lit(img, img[0, 0].astype(int)) < 500:
        failures.append("the good scene after bad input")
    return failures


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("port", choices=sorted(PORTS) + ["refusals"])
    ap.add_argument("--save", action="store_true")
    args = ap.parse_args(argv)
    failures = refusals() if args.port == "refusals" else run_port(args.port, args.save)
    if failures:
        sys.exit("FAILED: " + "; ".join(failures))
    print("ok")


if __name__ == "__main__":
    main()
