"""preint-render's presets: each renders, and --print-tf's JSON (the preset placed on the
data) renders the same picture. (The HU mapping: TestCLIHounsfield.py.)"""
import json

import numpy as np

import cli_testing as C
from cli_testing import check

ws = C.Workspace("CLIPresets")
SIZE, work, pattern, base = ws.SIZE, ws.work, ws.pattern, ws.base
out, tf_file, render = ws.out, ws.tf_file, ws.render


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
