"""preint-render's presets: each renders, and --print-tf's JSON (the preset placed on the
data) renders the same picture. (The HU mapping: TestCLIHounsfield.py.)"""
import json
import os

import numpy as np

import cli_testing as C
from cli_testing import check

SIZE = (64, 56)
work = C.temp_dir("CLIPresets")
pattern = C.write_png_stack(os.path.join(work, "stack"), C.phantom())
base = [pattern, "--size", "%dx%d" % SIZE, "--frames", 1, "--azimuth", 25, "--elevation", 15]


def out(name):
    return os.path.join(work, name)


def tf_file(name, obj):
    path = out(name + ".json")
    with open(path, "w") as f:
        json.dump(obj, f, indent=1)
    return path


def render(name, extra, args=None):
    C.run_ok((args or base) + ["-o", out(name + ".png")] + extra)
    return C.read_png8(out(name + ".png"))


# 1. Every preset renders, and --print-tf's JSON (placed on the data) renders the same.
for preset in ("ct-bone", "ct-skin", "mri", "ramp"):   # auto: section 2
    r = C.run_ok(base + ["--tf", preset, "--print-tf"])
    printed = json.loads(r.stdout)
    check(printed["space"] == "data" and len(printed["opacity"]) >= 2, "--print-tf %s" % preset)
    again = render("printed_" + preset, ["--tf", tf_file("printed_" + preset, printed)])
    direct = render("preset_" + preset, ["--tf", preset])
    check(np.array_equal(again, direct), "--print-tf JSON of %s renders differently (RMSE %.3f)"
          % (preset, C.rmse(again, direct)))

print("ok")
