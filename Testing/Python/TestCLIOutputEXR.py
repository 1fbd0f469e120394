"""preint-render -o out.exr keeps the float values the mapper composited (a float
framebuffer read back as float, not the window's 8 bits): RGBA float channels, most volume
pixels off the 8-bit grid, the PNG of the same render equal to the EXR rounded, alpha 0 on
the background, premultiplied colour (rgb <= alpha); --compare as EXR."""
import os

import numpy as np

import cli_testing as C
from cli_testing import check

SIZE = (80, 64)
work = C.temp_dir("CLIOutputEXR")
pattern = C.write_png_stack(os.path.join(work, "stack"), C.phantom())
args = [pattern, "--size", "%dx%d" % SIZE, "--frames", 1, "--azimuth", 20, "--tf", "ramp"]

r = C.run_ok(args + ["-o", os.path.join(work, "out.exr")])
check("float RGBA" in r.stdout, r.describe())
exr, fmt, channels = C.read_picture(os.path.join(work, "out.exr"))
check(fmt == "float", "EXR pixel format %s, expected float" % fmt)
check(channels == ("R", "G", "B", "A"), "EXR channels %s" % (channels,))
w, h = SIZE
check(exr.shape == (h, w, 4), "EXR shape %s" % (exr.shape,))

alpha = exr[..., 3]
inside = alpha > 0.05
check(inside.mean() > 0.1, "too few volume pixels in the EXR (%.3f)" % inside.mean())
check(float(np.abs(exr[:3, :3]).max()) == 0.0 and float(np.abs(exr[-3:, -3:]).max()) == 0.0,
      "EXR corners are not 0 (background colour and alpha)")
rgb = exr[inside][:, :3]
off_grid = np.abs(rgb * 255.0 - np.round(rgb * 255.0)) > 0.02
print("EXR: %.1f %% of the volume pixels' channels are off the 8-bit grid; %d distinct values"
      % (100.0 * off_grid.mean(), len(np.unique(rgb))))
check(off_grid.mean() > 0.5, "the EXR looks quantised to 8 bits (%.3f off the grid)"
      % off_grid.mean())
check(len(np.unique(rgb)) > 2 * len(np.unique(np.round(rgb * 255))),
      "the EXR has no more distinct values than 8 bits would")
check(np.all(exr[..., :3] <= exr[..., 3:] + 1e-5), "colour exceeds alpha: not premultiplied")
check(np.all(exr >= -1e-6) and np.all(exr <= 1.0 + 1e-6), "EXR values outside [0, 1]")

# The PNG of the same render is the EXR rounded to 8 bits.
C.run_ok(args + ["-o", os.path.join(work, "out.png")])
png = C.read_png8(os.path.join(work, "out.png")).astype(int)
rounded = np.round(np.clip(exr[..., :3], 0, 1) * 255).astype(int)
diff = np.abs(png - rounded)
check(diff.max() <= 1 and (diff > 0).mean() < 0.01,
      "the PNG is not the EXR rounded (max diff %d, %.3f differ)" % (diff.max(), (diff > 0).mean()))

# --compare as EXR: two float panels.
C.run_ok(args + ["--compare", "-o", os.path.join(work, "compare.exr")])
both, fmt, _ = C.read_picture(os.path.join(work, "compare.exr"))
check(fmt == "float" and both.shape == (h, 2 * w + 2, 4), "compare EXR %s %s" % (fmt, both.shape))
check(np.allclose(both[30:, w + 2:], exr[30:], atol=1e-6), "the compare EXR's pre panel differs")
print("ok")
