"""preint-render's HU mapping: auto for int16 HU and uint16 HU + 1024 stacks (the same
picture), --hu SLOPE,INTERCEPT, --hu none (the HU axis spread over the window); the default
preset (auto: ct-bone for HU data, ramp otherwise)."""
import os

import numpy as np

import cli_testing as C
from cli_testing import check

SIZE = (64, 56)
work = C.temp_dir("CLIHounsfield")
pattern = C.write_png_stack(os.path.join(work, "stack"), C.phantom())
base = [pattern, "--size", "%dx%d" % SIZE, "--frames", 1, "--azimuth", 25, "--elevation", 15]


def out(name):
    return os.path.join(work, name)


# HU: the same CT-like phantom stored as int16 HU and as uint16 HU + 1024.
hu = C.phantom(np.int16, scale=8.0, offset=-1000.0)      # -1000 air, 600 ball, 1400 shell
C.write_stack(out("hu16"), hu, ".tif", "int16")
C.write_stack(out("hu_plus_1024"), (hu.astype(np.int32) + 1024).astype(np.uint16), ".tif",
              "uint16")
args_hu = [out("hu16"), "--size", "%dx%d" % SIZE, "--frames", 1, "--azimuth", 25]
args_u16 = [out("hu_plus_1024")] + args_hu[1:]
r = C.run_ok(args_hu + ["--tf", "ct-bone", "-o", out("hu16.png")])
check("HU = value (auto" in r.stdout, "int16 data not taken as HU:\n" + r.describe())
r = C.run_ok(args_u16 + ["--tf", "ct-bone", "-o", out("u16.png")])
check("HU = value - 1024 (auto" in r.stdout, "uint16 data not taken as HU + 1024:\n" +
      r.describe())
a, b = C.read_png8(out("hu16.png")), C.read_png8(out("u16.png"))
check(a.max() > 0 and C.rmse(a, b) < 0.5, "HU and HU + 1024 stacks render differently "
      "(RMSE %.3f)" % C.rmse(a, b))
r = C.run_ok(args_u16 + ["--tf", "ct-bone", "--hu=-1024", "-o", out("u16_explicit.png")])
check("HU = value - 1024 (--hu)" in r.stdout, r.describe())
check(np.array_equal(C.read_png8(out("u16_explicit.png")), b), "--hu=-1024 differs from auto")
r = C.run_ok(args_u16 + ["--tf", "ct-bone", "--hu", "none", "-o", out("u16_none.png")])
check("spread over the window" in r.stdout, r.describe())
check(C.rmse(C.read_png8(out("u16_none.png")), b) > 1.0, "--hu none changed nothing")
# The default TF is ct-bone for HU data and ramp otherwise.
r = C.run_ok(args_hu + ["-o", out("auto_hu.png")])
check("transfer function: ct-bone" in r.stdout, r.describe())
check(np.array_equal(C.read_png8(out("auto_hu.png")), a), "auto should be ct-bone here")
r = C.run_ok(base + ["-o", out("auto_u8.png")])
check("transfer function: ramp" in r.stdout, r.describe())
# Float data far below -1000 is not CT: ramp, and a picture.
C.write_stack(out("far_below"), C.phantom(np.float32, offset=-1e5), ".exr", "float")
r = C.run_ok([out("far_below")] + args_hu[1:] + ["-o", out("far_below.png")])
check("transfer function: ramp" in r.stdout and "not recognised as CT" not in r.stdout,
      r.describe())
check(C.read_png8(out("far_below.png")).max() > 0, "float data at -1e5: empty picture")
print("ok")
