"""Regression images for the Python tests: a window's frame against
Testing/Data/Baseline/<name> with VTK's own comparison (vtkTesting, threshold 0.15) and a
PSNR floor, as the C++ tests' vtkRegressionTestImage does. VTK 9.1's comparison is very
tolerant, so each test that uses it also checks its picture against an independent
reference.

PREINTEGRATION_BASELINE_DIR and PREINTEGRATION_TEMP_DIR (set by the CMake tests) override
the baseline and output folders.
"""
import os

import vtk
from preintegration import reference as R

BASELINE_DIR = os.environ.get("PREINTEGRATION_BASELINE_DIR", os.path.join(
    os.path.dirname(os.path.abspath(__file__)), "..", "Data", "Baseline"))


def compare(window, frame, name, min_psnr=45.0):
    """(ok, text): the frame window shows now (frame: its grab_rgb) against the baseline
    name. Without a baseline the frame is written to the temp folder and ok is False."""
    baseline = os.path.join(BASELINE_DIR, name)
    temp_dir = os.environ.get("PREINTEGRATION_TEMP_DIR", ".")
    if not os.path.exists(baseline):
        os.makedirs(temp_dir, exist_ok=True)
        out = os.path.join(temp_dir, name)
        R.save_png(frame, out)
        return False, "no baseline %s (frame written to %s)" % (baseline, out)
    testing = vtk.vtkTesting()
    for a in ("-V", baseline, "-T", temp_dir):
        testing.AddArgument(a)
    testing.SetRenderWindow(window)
    result = testing.RegressionTest(0.15)
    p = R.psnr(frame, R.read_png(baseline))
    return (result == vtk.vtkTesting.PASSED and p >= min_psnr,
            "regression image %s: vtkTesting %s, %.2f dB vs the baseline (floor %.0f)"
            % (name, "passed" if result == vtk.vtkTesting.PASSED else "FAILED", p, min_psnr))
