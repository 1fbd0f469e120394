"""preint-render's bad command lines and transfer-function files: exit status 2, one line
"preint-render: error: ...", no traceback, nothing written."""
import json
import os

import cli_testing as C
from cli_testing import check

work = C.temp_dir("CLIUsageErrors")
pattern = C.write_png_stack(os.path.join(work, "stack"), C.phantom()[:4])
out = os.path.join(work, "out.png")
ok = [pattern, "-o", out]


def tf(name, obj, raw=None):
    path = os.path.join(work, name + ".json")
    with open(path, "w") as f:
        f.write(raw if raw is not None else json.dumps(obj))
    return path


good_opacity = [[0, 0], [255, 1]]
cases = [
    ([], "required: INPUT"),
    (ok + ["--size", "abc"], "bad size 'abc': expected WxH"),
    (ok + ["--size", "0x10"], "width and height must be in 16..8192"),
    (ok + ["--size", "10x"], "bad size '10x'"),
    (ok + ["--size", "9000x100"], "must be in 16..8192"),
    (ok + ["--slices-per-voxel", "0"], "must be > 0"),
    (ok + ["--slices-per-voxel", "nan"], "not a finite number"),
    (ok + ["--slices-per-voxel", "abc"], "'abc' is not a number"),
    (ok + ["--slices-per-voxel", "1000"], "must be in (0, 64]"),
    (ok + ["--azimuth", "inf"], "not a finite number"),
    (ok + ["--mode", "fast"], "invalid choice: 'fast'"),
    (ok + ["--frames", "0"], "must be in 1..1000"),
    (ok + ["--zoom", "-1"], "must be > 0"),
    (ok + ["--window", "5", "5"], "LO must be below HI"),
    (ok + ["--spacing", "1", "1", "0"], "must be > 0"),
    (ok + ["--spacing", "1", "1", "1", "--slice-spacing", "2"], "exclude each other"),
    (ok + ["--component", "red"], "expected a channel number >= 0 or 'luminance'"),
    (ok + ["--hu", "abc"], "bad --hu 'abc'"),
    (ok + ["--hu", "0,5"], "SLOPE != 0"),
    (ok + ["--bogus"], "unrecognized arguments: --bogus"),
    ([pattern, "-o", os.path.join(work, "out.jpg")], "unsupported output extension '.jpg'"),
    ([pattern, "-o", os.path.join(work, "out")], "unsupported output extension '(none)'"),
    ([pattern, "-o", os.path.join(work, "no", "such", "dir", "out.png")], "does not exist"),
    ([pattern, "--range", "5", "2", "-o", out], "FIRST must not exceed LAST"),
    ([os.path.dirname(pattern), "--range", "0", "3", "-o", out], "--range goes with a printf"),
    (ok + ["--tf", "nosuch"], "unknown transfer function 'nosuch'"),
    (ok + ["--tf", os.path.join(work, "missing.json")], "cannot read transfer function"),
    (ok + ["--tf", tf("syntax", None, '{"opacity": [[0, 0], [1, 1]')],
     "invalid JSON at line 1, column"),
    (ok + ["--tf", tf("list", [1, 2])], "must be a JSON object"),
    (ok + ["--tf", tf("alpha", {"opacity": [[0, 0], [100, 1.5]]})],
     "\"opacity\"[1]: alpha = 1.5 is outside [0, 1]"),
    (ok + ["--tf", tf("order", {"opacity": [[0, 0], [100, 1], [50, 0]]})],
     "\"opacity\"[2]: x = 50 does not increase"),
    (ok + ["--tf", tf("typo", {"opacty": good_opacity})], "unknown key \"opacty\""),
    (ok + ["--tf", tf("noopacity", {"color": [[0, 1, 1, 1]]})], "\"opacity\" is missing"),
    (ok + ["--tf", tf("empty", {"opacity": []})], "must be a non-empty list"),
    (ok + ["--tf", tf("width", {"opacity": good_opacity, "color": [[0, 1, 1]]})],
     "\"color\"[0]: expected [x, r, g, b]"),
    (ok + ["--tf", tf("string", {"opacity": [[0, "a"]]})], "'a' is not a number"),
    (ok + ["--tf", tf("unit", {"opacity": good_opacity, "unit_distance": -1})],
     "\"unit_distance\" must be > 0"),
    (ok + ["--tf", tf("interp", {"opacity": good_opacity, "interpolation": "cubic"})],
     "\"interpolation\" must be one of linear, nearest"),
    (ok + ["--tf", tf("space", {"opacity": good_opacity, "space": "mm"})],
     "\"space\" must be one of data, relative, hu"),
    (ok + ["--tf", tf("rel", {"opacity": [[0, 0], [2, 1]], "space": "relative"})],
     "outside [0, 1]"),
]
unknown = os.path.join(work, "volume.xyz")
with open(unknown, "w") as f:
    f.write("not a volume")
cases.append(([unknown, "-o", out], "unknown input extension '.xyz'"))
cases.append(([pattern % 0, unknown, "-o", out], "unknown image extension '.xyz'"))

for args, expected in cases:
    C.check_error(args, 2, expected)
check(not os.path.exists(out), "an error case wrote %s" % out)
print("ok: %d cases" % len(cases))
