"""preint-render end to end: a PNG stack written here in (pattern, --range, directory, list
of files), a PNG out; its content; pre vs post against a finely sampled reference; --compare;
progress and timing output; the default output name; no X display (runs itself under
xvfb-run with an X11 VTK, directly with a headless one). (The camera options:
TestCLICamera.py.)"""
import json
import os
import shutil

import numpy as np

import cli_testing as C
from cli_testing import check

SIZE = (96, 80)
work = C.temp_dir("CLIRender")
volume = C.phantom()
pattern = C.write_png_stack(os.path.join(work, "stack"), volume)
nz = volume.shape[0]
common = ["--size", "%dx%d" % SIZE, "--frames", "2", "--tf", "ramp"]


def out(name):
    return os.path.join(work, name)


# 1. A printf pattern (every matching file), its output content, progress and timing.
r = C.run_ok([pattern, "-o", out("pattern.png")] + common)
picture = C.check_picture(out("pattern.png"), SIZE, "pattern")
check("volume: 48x40x36 unsigned char" in r.stdout, "volume line:\n" + r.describe())
ms = C.stdout_number(r, r"([0-9.]+) ms/frame")
check(ms > 0, "ms/frame not positive:\n" + r.describe())
check("\r" in r.stderr and "reading" in r.stderr and "%" in r.stderr,
      "no updating progress line while reading:\n" + r.describe())
check(r.stderr.count("rendering pre-integrated") >= 2,
      "no updating progress line while rendering:\n" + r.describe())
check("frame 2/2" in r.stderr, "render progress lacks frames:\n" + r.describe())
shown = r.screen_lines()
check(len(shown) == 2 and shown[0].startswith("read ") and shown[1].startswith("rendered"),
      "progress should leave one line per phase: %r" % shown)
check("wrote %s (96x80, 8-bit RGB)" % out("pattern.png") in r.stdout, r.describe())

# 2. The same stack given as --range, a directory and a list of files: the same picture.
for name, args in (("range", [pattern, "--range", 0, nz - 1]),
                   ("directory", [os.path.dirname(pattern)]),
                   ("list", [pattern % k for k in range(nz)])):
    C.run_ok(args + ["-o", out(name + ".png")] + common)
    other = C.read_png8(out(name + ".png"))
    check(np.array_equal(other, picture), "%s input renders differently from the pattern "
          "(RMSE %.3f)" % (name, C.rmse(other, picture)))
# A sub-range is a thinner volume: a different picture.
C.run_ok([pattern, "--range", 0, nz // 2, "-o", out("half.png")] + common)
check(C.rmse(C.read_png8(out("half.png")), picture) > 1.0, "--range did not select slices")

# 3. pre vs post on a narrow opacity spike at one slice per voxel, against post-classification
# at 16 slices per voxel (which converges to the exact integral): post misses the spike
# between samples (darker, holes), pre-integration does not.
spike = out("spike.json")
with open(spike, "w") as f:
    json.dump({"opacity": [[0, 0], [140, 0], [150, 0.8], [160, 0], [255, 0]],
               "color": [[0, 1, 0.5, 0.2], [255, 1, 0.5, 0.2]]}, f)
view = ["--azimuth", 30, "--elevation", 20, "--tf", spike, "--size", "%dx%d" % SIZE,
        "--frames", 1]
renders = {}
for mode, spv in (("post", 1), ("pre", 1), ("post", 16)):
    name = out("%s_%d.png" % (mode, spv))
    r = C.run_ok([pattern, "-o", name, "--mode", mode, "--slices-per-voxel", spv] + view)
    label = "pre-integrated" if mode == "pre" else "post-classification"
    check(label + ":" in r.stdout, "mode not reported:\n" + r.describe())
    d = C.stdout_number(r, r"sample distance ([0-9.]+)")
    check(abs(d - 1.0 / spv) < 1e-6, "sample distance %g, expected %g" % (d, 1.0 / spv))
    renders[(mode, spv)] = C.read_png8(name)
reference = renders[("post", 16)]
e_pre = C.rmse(renders[("pre", 1)], reference)
e_post = C.rmse(renders[("post", 1)], reference)
print("RMSE against post x16: pre %.2f, post %.2f" % (e_pre, e_post))
check(e_pre < 0.6 * e_post, "pre-integration (%.2f) should be much closer to the reference "
      "than post-classification (%.2f)" % (e_pre, e_post))
check(renders[("post", 1)].mean() < 0.9 * reference.mean(),
      "post-classification should miss part of the spike")
check(C.rmse(renders[("pre", 1)], renders[("post", 1)]) > 2.0, "pre and post look the same")

# 4. --compare: post | pre, labelled, each panel --size, a grey gap.
r = C.run_ok([pattern, "-o", out("compare.png"), "--compare", "--mode", "post"] + view[:-2] +
             ["--frames", 1])
both = C.read_png8(out("compare.png"))
w, h = SIZE
check(both.shape == (h, 2 * w + 2, 3), "compare shape %s" % (both.shape,))
check("post-classification:" in r.stdout and "pre-integrated:" in r.stdout, r.describe())
left, gap, right = both[:, :w], both[:, w:w + 2], both[:, w + 2:]
check(np.all(gap == 128), "no grey gap between the panels")
label_rows = slice(0, 30)
for name, panel, alone in (("left", left, renders[("post", 1)]),
                           ("right", right, renders[("pre", 1)])):
    check(np.array_equal(panel[30:], alone[30:]),
          "%s panel differs from its single render below the label (RMSE %.3f)"
          % (name, C.rmse(panel[30:], alone[30:])))
    text = panel[label_rows].astype(int) - alone[label_rows].astype(int)
    check((text.max(axis=2) > 100).sum() > 20, "%s panel has no label" % name)
    check(int(panel[-3:, :3].max()) == 0 and int(panel[-3:, -3:].max()) == 0,
          "%s panel: bottom corners not black" % name)
check((np.abs(left[label_rows].astype(int) - right[label_rows].astype(int)).max(axis=2)
       > 100).sum() > 20, "the two labels are the same")
r = C.run_ok([pattern, "-o", out("nolabels.png"), "--compare", "--no-labels"] + view)
plain = C.read_png8(out("nolabels.png"))
check(np.array_equal(plain[:, :w], renders[("post", 1)]) and
      np.array_equal(plain[:, w + 2:], renders[("pre", 1)]), "--no-labels panels differ")

# 5. The default output name: INPUT's name + .png in the current directory.
C.run_ok([os.path.dirname(pattern)] + common, cwd=work)
check(os.path.isfile(os.path.join(work, "stack.png")), "no default output stack.png")

# 6. Without an X display: with Debian's VTK (X11 only) it runs itself under xvfb-run; with a
# headless VTK (OSMesa, scripts/build-vtk.sh) it renders directly and never calls xvfb-run
# (a PATH whose only xvfb-run fails proves it).
from vtkmodules.vtkRenderingCore import vtkRenderWindow  # noqa: E402
import vtkmodules.vtkRenderingOpenGL2  # noqa: E402,F401 (the render window factory)

window_class = vtkRenderWindow().GetClassName()
if "XOpenGL" not in window_class:
    fake_bin = os.path.join(work, "fake-bin")
    os.makedirs(fake_bin, exist_ok=True)
    with open(os.path.join(fake_bin, "xvfb-run"), "w") as f:
        f.write("#!/bin/sh\necho 'xvfb-run called' >&2\nexit 99\n")
    os.chmod(os.path.join(fake_bin, "xvfb-run"), 0o755)
    env = C.clean_env()
    env.pop("DISPLAY", None)
    env["PATH"] = fake_bin + os.pathsep + env.get("PATH", "")
    r = C.run_ok([pattern, "-o", out("nodisplay.png")] + common, env=env)
    check("xvfb-run called" not in r.stderr, "%s: xvfb-run was called" % window_class)
    check(np.array_equal(C.read_png8(out("nodisplay.png")), picture),
          "the picture without DISPLAY (%s) differs" % window_class)
elif shutil.which("xvfb-run"):
    env = C.clean_env()
    env.pop("DISPLAY", None)
    r = C.run_ok([pattern, "-o", out("nodisplay.png")] + common, env=env)
    check(np.array_equal(C.read_png8(out("nodisplay.png")), picture),
          "the xvfb-run picture differs")
else:
    print("xvfb-run not found: the no-display case is not tested")
print("ok")
