"""preint-render's JSON transfer functions: a file's colours, opacity (in data values), unit
distance and interpolation reach the picture; relative functions span --window; --list-tfs.
(Presets and the HU mapping: TestCLIPresets.py.)"""

import numpy as np

import cli_testing as C
from cli_testing import check

ws = C.Workspace("CLITransferFunctions")
SIZE, work, pattern, base = ws.SIZE, ws.work, ws.pattern, ws.base
out, tf_file, render = ws.out, ws.tf_file, ws.render


# 1. A JSON TF in data values: pure red where the ball is (100), transparent elsewhere.
red = tf_file("red", {"opacity": [[0, 0], [90, 0], [100, 0.3], [110, 0], [255, 0]],
                      "color": [[0, 1, 0, 0], [255, 1, 0, 0]]})
picture = render("red", ["--tf", red])
visible = picture.max(axis=2) > 0
check(visible.mean() > 0.05, "the JSON TF shows nothing")
check(int(picture[..., 1:].max()) == 0 and int(picture[..., 0].max()) > 100,
      "the JSON colour (pure red) did not reach the picture")
# 2. Opacity points are placed in data values: the box (150) shows under a TF opaque at
# 150 and not under one opaque only above 180 (the shell, 200).
def right_part(p):
    return int(p.max(axis=2)[:, int(0.75 * SIZE[0]):].max())


box = render("box", ["--tf", tf_file("box", {"opacity": [[0, 0], [140, 0], [150, 0.5],
                                                         [160, 0], [255, 0]]})])
shell = render("shell", ["--tf", tf_file("shell", {"opacity": [[0, 0], [180, 0], [200, 0.5],
                                                               [255, 0.5]]})])
check(right_part(box) > 0, "the 150 box is missing")
check(right_part(shell) == 0, "a TF opaque above 180 should not show the 150 box")
check(shell.max(axis=2).mean() > 5, "the shell TF shows nothing")
# 3. unit_distance 4 (default: the voxel, 1): a quarter of the optical depth, fainter.
faint = render("faint", ["--tf", tf_file("faint", {
    "opacity": [[0, 0], [90, 0], [100, 0.3], [110, 0], [255, 0]],
    "color": [[0, 1, 0, 0], [255, 1, 0, 0]], "unit_distance": 4.0})])
check(faint[..., 0].mean() < 0.8 * picture[..., 0].mean(),
      "unit_distance 4 should be fainter than the voxel default (%.2f vs %.2f)"
      % (faint[..., 0].mean(), picture[..., 0].mean()))
# 4. interpolation "nearest" differs from "linear" (blocky).
nearest = render("nearest", ["--tf", tf_file("nearest", {
    "opacity": [[0, 0], [90, 0], [100, 0.3], [110, 0], [255, 0]],
    "color": [[0, 1, 0, 0], [255, 1, 0, 0]], "interpolation": "nearest"})])
check(C.rmse(nearest, picture) > 1.0, "interpolation nearest changed nothing")

# 5. Relative TFs span --window (default: the data's range 0..200).
full = render("ramp_default", ["--tf", "ramp"])
same = render("ramp_window", ["--tf", "ramp", "--window", 0, 200])
narrow = render("ramp_narrow", ["--tf", "ramp", "--window", 90, 160])
check(np.array_equal(full, same), "--window 0 200 should equal the data range default")
check(C.rmse(full, narrow) > 2.0, "--window changed nothing")

r = C.run_ok(["--list-tfs"])
for preset in ("auto", "ct-bone", "ct-skin", "mri", "ramp"):
    check(preset + ":" in r.stdout, "--list-tfs lacks " + preset)
print("ok")
