"""The C++ regression-image scene of vtkPreIntegratedVolumeMapper, from Python.

usage: TestMapperRegressionImage.py {pre-integrated,post-classification}

The scene of Testing/Cxx/PreIntegrationMapperSharpScene.h (TestPreIntegratedVolumeMapper
and TestPreIntegratedVolumeMapperPostClassification): vtkRTAnalyticSource 64^3 shifted
and scaled into unsigned char, two +-2-unit opacity spikes (at 0.45 and 0.62 of
0..255), a 200x200 window, camera reset then azimuth 30, elevation 20, the mapper's
sampling set as the C++ scene sets it (SampleDistance 1 voxel, SamplesPerSlab 1: one
slice per voxel, the defaults before issue 12). The frame is compared with the C++ test's
baseline PNG through vtkTesting (VTK's own regression test, threshold 0.15 as
vtkRegressionTestImage), and, since that comparison tolerates a lot, numerically:

* against the same baseline: PSNR >= 45 dB (the C++ test renders the same pixels, to
  1 level: 83-87 dB; vtkTesting alone would accept +-105 levels);
* against slicing_emulation (the algorithm on the CPU, same planes, exact transfer
  functions): pre-integrated >= 52 dB, post-classification >= 42 dB. Measured 59.6 and
  47.0 with the automatic 512-entry table (50.0 and 37.1 with 256 entries, one per
  scalar unit: post-classification's point samples of +-2-unit spikes are sensitive to
  how the table is interpolated; 63.6 dB for both modes with SetTableSize(4096)); planes
  a quarter slab off give 41.8 and 20.1 dB;
* against the float64 reference: printed, and pre-integrated at least 6 dB better than
  post-classification (the quality tests, TestMapperQuality.py, assert the targets).
"""
import os
import sys

import vtk

from preintegration import reference as R
from preintegration import vtkPreIntegratedVolumeMapper
import regression_images
import slicing_emulation

SIZE = 200
MODES = {"pre-integrated": (vtkPreIntegratedVolumeMapper.PreIntegrated,
                            "TestPreIntegratedVolumeMapper.png", 52.0),
         "post-classification": (vtkPreIntegratedVolumeMapper.PostClassification,
                                 "TestPreIntegratedVolumeMapperPostClassification.png", 42.0)}


def wavelet_uchar():
    """preint_test::Wavelet(VTK_UNSIGNED_CHAR) of PreIntegrationMapperTestUtilities.h."""
    ss = R.rt_analytic_uchar(64)
    ss.Update()
    img = vtk.vtkImageData()
    img.DeepCopy(ss.GetOutput())
    return img


def sharp_property(lo=0.0, hi=255.0, w=2.0, peak=0.8):
    """preint_test::SharpProperty(0, 255)."""
    s1, s2 = lo + 0.45 * (hi - lo), lo + 0.62 * (hi - lo)
    otf = vtk.vtkPiecewiseFunction()
    for s, a in ((lo, 0.0), (s1 - w, 0.0), (s1, 0.5 * peak), (s1 + w, 0.0), (s2 - w, 0.0),
                 (s2, peak), (s2 + w, 0.0), (hi, 0.0)):
        otf.AddPoint(s, a)
    ctf = vtk.vtkColorTransferFunction()
    ctf.AddRGBPoint(lo, 0.2, 0.4, 1.0)
    ctf.AddRGBPoint(s1, 0.3, 0.9, 0.5)
    ctf.AddRGBPoint(s2, 1.0, 0.6, 0.2)
    ctf.AddRGBPoint(hi, 1.0, 1.0, 1.0)
    prop = vtk.vtkVolumeProperty()
    prop.SetScalarOpacity(otf)
    prop.SetColor(ctf)
    prop.SetInterpolationTypeToLinear()
    return prop


def scene(image, prop, mode):
    """preint_test::Scene with Ours(img, mode): the renderer set up as in C++."""
    mapper = vtkPreIntegratedVolumeMapper()
    mapper.SetInputData(image)
    mapper.SetClassificationMode(mode)
    mapper.SetSampleDistance(1.0)
    mapper.SetSamplesPerSlab(1)
    mapper.CheckGLErrorsOn()
    volume = vtk.vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    ren = vtk.vtkRenderer()
    ren.AddVolume(volume)
    ren.SetBackground(0.0, 0.0, 0.0)
    win = vtk.vtkRenderWindow()
    win.SetSize(SIZE, SIZE)
    win.SetMultiSamples(0)
    win.AddRenderer(ren)
    ren.ResetCamera()
    ren.GetActiveCamera().Azimuth(30.0)
    ren.GetActiveCamera().Elevation(20.0)
    ren.ResetCameraClippingRange()
    return R.Scene("regression", image, prop, ren, win, volume, (SIZE, SIZE)), mapper


def render(mode_name):
    mode = MODES[mode_name][0]
    sc, mapper = scene(wavelet_uchar(), sharp_property(), mode)
    errors = []
    mapper.AddObserver("ErrorEvent", lambda o, e: errors.append(e))
    mapper.AddObserver("WarningEvent", lambda o, e: errors.append(e))
    sc.window.Render()
    return sc, mapper, R.grab_rgb(sc.window), errors


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) != 1 or argv[0] not in MODES:
        sys.exit("usage: TestMapperRegressionImage.py {%s}" % ",".join(MODES))
    mode_name = argv[0]
    _, baseline_name, emulation_min = MODES[mode_name]
    temp_dir = os.environ.get("PREINTEGRATION_TEMP_DIR", ".")

    sc, mapper, img, events = render(mode_name)
    other_name = [m for m in MODES if m != mode_name][0]
    _, _, other, _ = render(other_name)
    ref = R.reference_for(sc)
    emulated = slicing_emulation.emulate(sc, mapper.GetEffectiveSampleDistance(), mode_name)

    passed, regression = regression_images.compare(sc.window, img, baseline_name)
    print(regression)

    p_emu = R.psnr(img, emulated)
    p_ref, p_other = R.psnr(img, ref), R.psnr(other, ref)
    pre, post = (p_ref, p_other) if mode_name == "pre-integrated" else (p_other, p_ref)
    print(R.format_table([
        {"what": "%s vs CPU slicing emulation (same planes)" % mode_name, "psnr": p_emu},
        {"what": "%s vs float64 reference" % mode_name, "psnr": p_ref},
        {"what": "%s vs float64 reference" % other_name, "psnr": p_other}],
        columns=(("what", "%s"), ("psnr", "%.2f")),
        title="C++ regression scene from Python, %d slices, d = %g" % (
            mapper.GetLastNumberOfSlices(), mapper.GetEffectiveSampleDistance())))

    failures = []
    if not passed:
        failures.append(regression)
    if not p_emu >= emulation_min:
        failures.append("PSNR vs the slicing emulation %.2f < %g dB" % (p_emu, emulation_min))
    if not pre >= post + 6.0:
        failures.append("pre-integrated (%.2f dB) not >= 6 dB better than post-classification "
                        "(%.2f dB)" % (pre, post))
    if events or mapper.GetGLErrorCount():
        failures.append("errors/warnings %r, %d OpenGL errors" % (events, mapper.GetGLErrorCount()))
    if failures:
        out = os.path.join(temp_dir, "Python-" + baseline_name)
        R.save_png(img, out)
        sys.exit("FAILED: %s (frame written to %s)" % ("; ".join(failures), out))
    print("ok")


if __name__ == "__main__":
    main()
