"""preint-render's camera: the volume fitted (black corners), --azimuth 180 looks from
behind, --elevation 90 from above, --zoom enlarges, --up z is the coronal view (the default
view at elevation -90) and --azimuth then turns about z."""
import os

import numpy as np

import cli_testing as C
from cli_testing import check

SIZE = (96, 80)
work = C.temp_dir("CLICamera")
pattern = C.write_png_stack(os.path.join(work, "stack"), C.phantom())
common = ["--size", "%dx%d" % SIZE, "--frames", "1", "--tf", "ramp"]


def out(name):
    return os.path.join(work, name)


# The camera: azimuth 180 looks from behind, elevation 90 from above; zoom enlarges;
# --up.
def mask(path):
    return C.read_png8(path).max(axis=2) > 0


masks = {}
for name, args in (("front", []), ("back", ["--azimuth", 180]), ("top", ["--elevation", 90]),
                   ("zoom", ["--zoom", 1.5])):
    C.run_ok([pattern, "-o", out("cam_%s.png" % name)] + common + args)
    C.check_picture(out("cam_%s.png" % name), SIZE, name)
    masks[name] = mask(out("cam_%s.png" % name))
# The ball is centred; the box (x max) is right of it from the front, left from behind.
def column(m):
    return np.nonzero(m)[1].mean() / m.shape[1]


check(column(masks["front"]) > 0.51 and column(masks["back"]) < 0.49,
      "azimuth 180 should move the box from right (%.3f) to left (%.3f)"
      % (column(masks["front"]), column(masks["back"])))
# The box (x max, y min, z min) is at the bottom right from the front, at the top right
# from above (view-up -z).
def box_row(m, side="right"):
    part = m[:, int(0.65 * m.shape[1]):] if side == "right" else m[:, :int(0.35 * m.shape[1])]
    rows, cols = np.nonzero(part)
    check(len(rows) > 10, "the box is not in the picture")
    return rows.mean() / m.shape[0]


check(box_row(masks["front"]) > 0.55, "front: the box should be low (%.2f)" % box_row(masks["front"]))
check(box_row(masks["top"]) < 0.45, "elevation 90: the box should be high (%.2f)"
      % box_row(masks["top"]))
check(masks["zoom"].sum() > 1.8 * masks["front"].sum(), "zoom 1.5 did not enlarge the volume")
# --up z is the view from -y with z up: the default view at elevation -90 (the box, z min,
# low on the right); azimuth then turns about z.
for name, args in (("up_z", ["--up", "z"]), ("below", ["--elevation", -90]),
                   ("up_z_turned", ["--up", "z", "--azimuth", 90])):
    C.run_ok([pattern, "-o", out("cam_%s.png" % name)] + common + args)
check(np.array_equal(C.read_png8(out("cam_up_z.png")), C.read_png8(out("cam_below.png"))),
      "--up z should equal --elevation -90")
check(box_row(mask(out("cam_up_z.png"))) > 0.55, "--up z: the box (z min) should be low")
# From +x (screen right = +y) the box (y min) is on the left, still low.
check(box_row(mask(out("cam_up_z_turned.png")), "left") > 0.55,
      "--up z --azimuth 90 should turn about z (the box low on the left)")

print("ok")
