"""The API of vtkGPUVolumeRayCastMapper / vtkSmartVolumeMapper on vtkPreIntegratedVolumeMapper.

Scripts written for VTK's mappers call methods that a drop-in must have. This test checks
that every public method of those two classes (beyond vtkVolumeMapper's, which ours
inherits) is either provided or in the short list of those deliberately left out
(NOT_PROVIDED, each with its reason; docs/mapper.md "Compatibility with VTK's mappers"),
and that each behaves as documented: values round-trip with VTK's defaults and clamps,
IsRenderSupported is 1 here and 0 for 3 dependent components, the settings that do not
apply warn once (never an exception), a shader replacement warns once, a mask input is
kept and removed, FinalColorWindow/Level is applied as VTK applies it, and
LockSampleDistanceToInputSpacing / InteractiveAdjustSampleDistances change the spacing.
"""
import sys

import numpy as np
import vtk

from preintegration import reference as R
from preintegration import vtkPreIntegratedVolumeMapper as Mapper
from TestPreIntegratedVolumeMapper import smooth_property  # the same small scene's TF

# Public methods of VTK's two mappers that ours does not provide, and why.
NOT_PROVIDED = {
    "DepthPass": "VTK's internal render pass enum",
    "RenderPass": "VTK's internal render pass enum",
    "Passes": "VTK's internal render pass enum",
    "GetCurrentPass": "VTK's internal render pass",
    "PreLoadData": "ours uploads at the first render",
    "GetColorTexture": "VTK's RenderToImage textures (not supported)",
    "GetDepthTexture": "VTK's RenderToImage textures (not supported)",
    "SetSharedDepthTexture": "VTK's RenderToImage textures (not supported)",
}


# vtkGPUVolumeRayCastMapper's, inherited (the mapper derives from it, so that vtkMultiVolume
# takes it): the ports (GetBoundsFromPort, GetInputCount, GetTransformedInput; GetPorts and
# SetPorts from VTK 9.6) are what vtkMultiVolume reads; these two do nothing useful here.
INHERITED_UNUSED = {
    "CreateCanonicalView": "VTK's thumbnail helper; render to a window and grab it instead",
    "GPURender": "VTK's internal render entry point, empty here (Render is the one to call)",
}


def listed(name):
    """Whether name is in NOT_PROVIDED, or is the snake-case property (VTK 9.4 on) of a
    method that is (VTK 9.4 on)."""
    if name in NOT_PROVIDED:
        return True
    camel = "".join(w[:1].upper() + w[1:] for w in name.split("_"))
    return name.islower() and any(p + camel in NOT_PROVIDED for p in ("Get", "Set"))

SIZE = 96


def vtk_api():
    base = set(dir(vtk.vtkVolumeMapper))
    names = set()
    for cls in (vtk.vtkGPUVolumeRayCastMapper, vtk.vtkSmartVolumeMapper):
        names |= {n for n in dir(cls) if not n.startswith("_") and n not in base}
    return names


class Events:
    """Collects the warning and error messages a VTK object sends."""

    def __init__(self, obj):
        self.warnings, self.errors = [], []

        @vtk.calldata_type(vtk.VTK_STRING)
        def on_warning(_obj, _event, text):
            self.warnings.append(text)

        @vtk.calldata_type(vtk.VTK_STRING)
        def on_error(_obj, _event, text):
            self.errors.append(text)

        self._keep = (on_warning, on_error)
        obj.AddObserver("WarningEvent", on_warning)
        obj.AddObserver("ErrorEvent", on_error)

    def count(self, text):
        return sum(text in w for w in self.warnings)


class Scene:
    """A small offscreen scene of one volume; render() returns the RGB frame."""

    def __init__(self, mapper, image=None):
        self.source = R.rt_analytic_uchar(32)
        self.mapper = mapper
        if image is None:
            mapper.SetInputConnection(self.source.GetOutputPort())
        else:
            mapper.SetInputData(image)
        self.volume = vtk.vtkVolume()
        self.volume.SetMapper(mapper)
        self.volume.SetProperty(smooth_property())
        self.renderer = vtk.vtkRenderer()
        self.renderer.AddVolume(self.volume)
        self.window = vtk.vtkRenderWindow()
        self.window.SetSize(SIZE, SIZE)
        self.window.SetMultiSamples(0)
        self.window.OffScreenRenderingOn()
        self.window.AddRenderer(self.renderer)
        self.renderer.ResetCamera()
        self.renderer.GetActiveCamera().Azimuth(30)
        self.renderer.GetActiveCamera().Elevation(20)
        self.renderer.ResetCameraClippingRange()

    def render(self):
        self.window.Render()
        return R.grab_rgb(self.window)  # uint8, as R.psnr expects


def main():
    failures = []

    def check(ok, what):
        print("%s: %s" % ("ok" if ok else "FAILED", what))
        if not ok:
            failures.append(what)

    # 1. The inventory: every method of VTK's mappers exists on ours, or is listed.
    ours = set(dir(Mapper))
    missing = sorted(n for n in vtk_api() if n not in ours and not listed(n))
    check(not missing, "every method of VTK's mappers is provided or listed (missing: %s)"
          % ", ".join(missing))
    check(not [n for n in NOT_PROVIDED if n in ours], "NOT_PROVIDED lists only absent methods")
    check(Mapper().IsA("vtkGPUVolumeRayCastMapper") and
          all(n in ours for n in INHERITED_UNUSED) and
          all(n in ours for n in ("GetBoundsFromPort", "GetInputCount", "GetTransformedInput")),
          "a vtkGPUVolumeRayCastMapper: its port methods, for vtkMultiVolume")

    # 2. Defaults and clamps as VTK's, and round trips.
    m, gpu, smart = Mapper(), vtk.vtkGPUVolumeRayCastMapper(), vtk.vtkSmartVolumeMapper()
    same_as_gpu = ["UseJittering", "LockSampleDistanceToInputSpacing", "UseDepthPass",
                   "ImageSampleDistance", "MinimumImageSampleDistance",
                   "MaximumImageSampleDistance", "FinalColorWindow", "FinalColorLevel",
                   "MaxMemoryFraction", "ReportProgress", "MaskType", "MaskBlendFactor",
                   "RenderToImage", "DepthImageScalarType", "ClampDepthToBackface",
                   "ColorRangeType", "ScalarOpacityRangeType", "GradientOpacityRangeType",
                   "Transfer2DYAxisArray"]
    # (VectorComponent is left uninitialised by vtkSmartVolumeMapper 9.1: ours is 0.)
    same_as_smart = ["RequestedRenderMode", "LastUsedRenderMode", "InterpolationMode",
                     "InteractiveUpdateRate", "VectorMode"]
    if hasattr(smart, "GetLowResMode"):  # VTK 9.3 on
        same_as_smart.append("LowResMode")
    for names, ref in ((same_as_gpu, gpu), (same_as_smart, smart)):
        for n in names:
            a, b = getattr(m, "Get" + n)(), getattr(ref, "Get" + n)()
            check(a == b, "default %s = %r (VTK: %r)" % (n, a, b))
            for bound in ("MinValue", "MaxValue"):
                if hasattr(ref, "Get%s%s" % (n, bound)):
                    a, b = getattr(m, "Get%s%s" % (n, bound))(), getattr(ref, "Get%s%s" % (n, bound))()
                    check(abs(a - b) < 1e-6 * max(1.0, abs(b)), "%s %s %r (VTK: %r)" % (n, bound, a, b))
    for cls_name, ref in (("GPU", gpu), ("smart", smart)):
        for enum in ("BinaryMaskType", "LabelMapMaskType", "SCALAR", "NATIVE", "DefaultRenderMode",
                     "RayCastRenderMode", "GPURenderMode", "OSPRayRenderMode",
                     "AnariRenderMode", "UndefinedRenderMode", "InvalidRenderMode",
                     "DISABLED", "MAGNITUDE", "COMPONENT", "LowResModeDisabled",
                     "LowResModeResample"):
            if hasattr(ref, enum):
                check(int(getattr(Mapper, enum)) == int(getattr(ref, enum)),
                      "%s.%s has VTK's value" % (cls_name, enum))
    values = {"UseJittering": 1, "LockSampleDistanceToInputSpacing": 1, "UseDepthPass": 1,
              "ImageSampleDistance": 2.0, "MinimumImageSampleDistance": 0.5,
              "MaximumImageSampleDistance": 20.0, "FinalColorWindow": 0.5,
              "FinalColorLevel": 0.25, "MaxMemoryInBytes": 1 << 20, "MaxMemoryFraction": 0.5,
              "ReportProgress": False, "MaskType": 0, "MaskBlendFactor": 0.5,
              "RenderToImage": 1, "DepthImageScalarType": vtk.VTK_UNSIGNED_CHAR,
              "ClampDepthToBackface": 1, "ColorRangeType": 1, "ScalarOpacityRangeType": 1,
              "GradientOpacityRangeType": 1, "Transfer2DYAxisArray": "gradient",
              "InteractiveUpdateRate": 5.0, "InteractiveAdjustSampleDistances": 1,
              "InterpolationMode": vtk.VTK_NEAREST_INTERPOLATION, "VectorMode": 1,
              "VectorComponent": 2, "GlobalIlluminationReach": 0.5,
              "VolumetricScatteringBlending": 1.5, "RequestedRenderMode": 2,
              "LowResMode": Mapper.LowResModeResample}
    for n, v in values.items():
        m2 = Mapper()
        getattr(m2, "Set" + n)(v)
        check(getattr(m2, "Get" + n)() == v, "%s round-trips" % n)
    m2 = Mapper()
    m2.SetImageSampleDistance(1000.0)
    m2.SetVolumetricScatteringBlending(5.0)
    check(m2.GetImageSampleDistance() == 100.0 and m2.GetVolumetricScatteringBlending() == 2.0,
          "clamped as VTK clamps")
    m2.SetPartitions(2, 3, 4)
    check(tuple(m2.GetPartitions()) == (2, 3, 4), "Partitions round-trip")
    ratio = [0.0, 0.0, 0.0]
    m2.GetReductionRatio(ratio)
    check(ratio == [1.0, 1.0, 1.0], "GetReductionRatio is 1, 1, 1")
    check(m2.GetDepthPassContourValues() is not None, "GetDepthPassContourValues")
    m2.GetDepthPassContourValues().SetValue(0, 100.0)
    check(m2.GetDepthPassContourValues().GetValue(0) == 100.0, "depth pass values kept")
    contours = vtk.vtkContourValues()
    contours.SetValue(0, 42.0)
    m2.SetDepthPassContourValues(contours)
    check(m2.GetDepthPassContourValues() is contours and contours.GetReferenceCount() == 2,
          "SetDepthPassContourValues keeps the object, as VTK's (9.6 on)")
    m2.SetLowResMode(7)
    check(m2.GetLowResMode() == Mapper.LowResModeResample, "LowResMode clamped to Resample")
    if hasattr(smart, "SetRequestedRenderModeToAnari"):  # VTK 9.4 on: the modes renumbered
        m2.SetRequestedRenderModeToAnari()
        check(m2.GetRequestedRenderMode() == smart.AnariRenderMode, "SetRequestedRenderModeToAnari")
    else:
        check(not hasattr(m2, "SetRequestedRenderModeToAnari"), "no Anari before VTK 9.4")
    for setter, getter, value in (("SetRequestedRenderModeToRayCast", "GetRequestedRenderMode", 1),
                                  ("SetRequestedRenderModeToOSPRay", "GetRequestedRenderMode", 3),
                                  ("SetRequestedRenderModeToGPU", "GetRequestedRenderMode", 2),
                                  ("SetRequestedRenderModeToDefault", "GetRequestedRenderMode", 0),
                                  ("SetMaskTypeToBinary", "GetMaskType", 0),
                                  ("SetMaskTypeToLabelMap", "GetMaskType", 1),
                                  ("SetInterpolationModeToCubic", "GetInterpolationMode", 2),
                                  ("SetInterpolationModeToNearestNeighbor", "GetInterpolationMode", 0),
                                  ("SetInterpolationModeToLinear", "GetInterpolationMode", 1),
                                  ("SetDepthImageScalarTypeToFloat", "GetDepthImageScalarType",
                                   vtk.VTK_FLOAT)):
        getattr(m2, setter)()
        check(getattr(m2, getter)() == value, setter)
    ev = Events(m2)
    m2.SetRequestedRenderMode(9)
    m2.SetVectorMode(7)
    check(len(ev.errors) == 2 and m2.GetRequestedRenderMode() == 0 and m2.GetVectorMode() == -1,
          "invalid render / vector modes are errors and not kept")
    printed = str(m2)
    check(all(n in printed for n in values), "PrintSelf prints every compatibility setting")

    # 3. IsRenderSupported.
    probe = vtk.vtkRenderWindow()
    probe.OffScreenRenderingOn()
    check(Mapper().IsRenderSupported(probe, vtk.vtkVolumeProperty()) == 1,
          "IsRenderSupported before the window's first render (no input)")
    check(Mapper().IsRenderSupported(None, None) == 0, "IsRenderSupported without a window")
    scene = Scene(Mapper())
    default_events = Events(scene.mapper)
    check(scene.mapper.GetLastUsedRenderMode() == Mapper.UndefinedRenderMode,
          "LastUsedRenderMode undefined before a render")
    scene.render()
    check(scene.mapper.IsRenderSupported(scene.window, scene.volume.GetProperty()) == 1,
          "IsRenderSupported with a one-component volume")
    check(scene.mapper.GetLastUsedRenderMode() == Mapper.GPURenderMode,
          "LastUsedRenderMode GPU after a render")
    rgb = vtk.vtkImageData()
    rgb.SetDimensions(8, 8, 8)
    rgb.AllocateScalars(vtk.VTK_UNSIGNED_CHAR, 3)
    bad = Scene(Mapper(), image=rgb)
    bad.volume.GetProperty().IndependentComponentsOff()  # dependent: VTK refuses 3 too
    bad_events = Events(bad.mapper)
    check(bad.mapper.IsRenderSupported(scene.window, bad.volume.GetProperty()) == 0,
          "IsRenderSupported is 0 for 3 dependent components")
    bad.render()
    check(bad.mapper.GetLastUsedRenderMode() == Mapper.InvalidRenderMode and bad_events.errors,
          "a refused render: an error and LastUsedRenderMode invalid")
    bad.window.Finalize()

    # 4. The settings that do not apply: one warning each over two renders, same picture.
    plain = scene.render()
    m3 = Mapper()
    s3 = Scene(m3)
    ev3 = Events(m3)
    m3.UseJitteringOn()
    m3.SetImageSampleDistance(2.0)
    m3.UseDepthPassOn()
    m3.SetRequestedRenderModeToRayCast()
    m3.SetColorRangeType(Mapper.NATIVE)
    m3.SetMaxMemoryInBytes(1024)
    m3.SetReportProgress(False)
    m3.SetPartitions(2, 2, 2)
    m3.SetLowResMode(Mapper.LowResModeResample)
    s3.volume.GetShaderProperty().AddShaderReplacement(
        vtk.vtkShader.Fragment, "//VTK::Base::Dec", True, "//VTK::Base::Dec\n", False)
    first = s3.render()
    second = s3.render()
    for text in ("UseJittering", "ImageSampleDistance", "UseDepthPass", "RequestedRenderMode",
                 "NATIVE", "MaxMemoryInBytes", "shader replacements", "LowResMode"):
        check(ev3.count(text) == 1, "one warning for %s (%d)" % (text, ev3.count(text)))
    check(not ev3.errors, "no error for settings that do not apply")
    check(np.array_equal(first, second) and np.array_equal(first, plain),
          "the settings that do not apply leave the picture unchanged")
    s3.window.Finalize()
    check(not default_events.warnings and not default_events.errors,
          "no warning or error with the default settings")

    # 5. A mask is kept (as VTK's; rendering with one: TestMapperMask.py); None removes it.
    m4 = Mapper()
    ev4 = Events(m4)
    s4 = Scene(m4)
    mask = vtk.vtkImageData()
    mask.SetDimensions(32, 32, 32)
    mask.AllocateScalars(vtk.VTK_UNSIGNED_CHAR, 1)
    m4.SetMaskInput(mask)
    check(not ev4.errors and m4.GetMaskInput() is mask, "a mask input is kept")
    m4.SetMaskInput(None)
    check(not ev4.errors and m4.GetMaskInput() is None, "SetMaskInput(None) removes it")
    masked = s4.render()
    check(np.array_equal(masked, plain), "without a mask the volume renders unmasked")
    img = vtk.vtkImageData()
    m4.GetColorImage(img)
    m4.GetDepthImage(img)
    check(len(ev4.errors) == 2, "GetColorImage / GetDepthImage are errors")
    s4.window.Finalize()

    # 6. FinalColorWindow / Level: as VTK applies them (vs VTK at fine sampling).
    def with_window_level(mapper, w, l):
        mapper.SetFinalColorWindow(w)
        mapper.SetFinalColorLevel(l)
        s = Scene(mapper)
        img = s.render()
        s.window.Finalize()
        return img

    def vtk_mapper():
        g = vtk.vtkGPUVolumeRayCastMapper()
        g.SetAutoAdjustSampleDistances(False)
        g.SetSampleDistance(0.05)
        return g

    for w, l in ((1.0, 0.5), (0.5, 0.4), (2.0, 0.8)):
        ours_wl, vtk_wl = with_window_level(Mapper(), w, l), with_window_level(vtk_mapper(), w, l)
        p = R.psnr(ours_wl, vtk_wl)
        check(p > 48.0, "FinalColorWindow %g Level %g vs VTK: %.2f dB > 48" % (w, l, p))
    check(not np.array_equal(with_window_level(Mapper(), 0.5, 0.4), plain),
          "FinalColorWindow / Level change the picture")

    # 7. LockSampleDistanceToInputSpacing: VTK's spacing-adjusted distance.
    m5 = Mapper()
    m5.LockSampleDistanceToInputSpacingOn()
    s5 = Scene(m5)
    s5.render()
    # vtkVolumeMapper::SpacingAdjustedSampleDistance for 32^3 points at unit spacing.
    expected = 0.5 * (0.01 + 0.99 * (31.0 ** 3) ** 0.333 / 100.0)
    check(abs(m5.GetEffectiveSampleDistance() - expected) < 1e-6 * expected,
          "LockSampleDistanceToInputSpacing: %g (VTK's %g)" % (m5.GetEffectiveSampleDistance(),
                                                               expected))
    s5.window.Finalize()

    # 8. InteractiveAdjustSampleDistances: coarser interactive renders, full still ones.
    m6 = Mapper()
    m6.InteractiveAdjustSampleDistancesOn()
    s6 = Scene(m6)
    s6.render()
    full = m6.GetEffectiveSampleDistance()
    s6.window.SetDesiredUpdateRate(1e6)
    for _ in range(3):
        s6.render()
    coarse = m6.GetEffectiveSampleDistance()
    check(coarse > full, "InteractiveAdjustSampleDistances coarsens interactive renders "
          "(%g > %g)" % (coarse, full))
    m6.SetInteractiveUpdateRate(1e9)  # the render is no longer interactive
    s6.render()
    check(m6.GetEffectiveSampleDistance() == full, "InteractiveUpdateRate sets the threshold")
    s6.window.Finalize()
    scene.window.Finalize()

    if failures:
        sys.exit("FAILED: " + "; ".join(failures))
    print("ok")


if __name__ == "__main__":
    main()
