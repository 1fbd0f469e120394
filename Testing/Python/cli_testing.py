"""Helpers for the preint-render tests: run the command as a subprocess (argv[1] is the
launcher), write phantom volumes as image stacks and volume files, read pictures back."""
import json
import os
import re
import subprocess
import sys

import numpy as np
import OpenImageIO as oiio

from stack_testing import check, temp_dir, write_image  # noqa: F401 (re-exported)

if len(sys.argv) < 2:
    sys.exit("usage: %s PATH/TO/preint-render" % sys.argv[0])
CLI = os.path.abspath(sys.argv[1])
check(os.access(CLI, os.X_OK), "not executable: " + CLI)

PHANTOM_DIMS = (48, 40, 36)  # x, y, z


def clean_env(**extra):
    """The environment without PYTHONPATH: the launcher must find its packages itself."""
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env.update(extra)
    return env


class Result:
    def __init__(self, args, completed):
        self.args = args
        self.rc = completed.returncode
        # Bytes decoded here: text mode would turn the progress line's "\r" into "\n".
        self.stdout = completed.stdout.decode("utf-8", "replace")
        self.stderr = completed.stderr.decode("utf-8", "replace")

    def screen_lines(self):
        """stderr as a terminal shows it: every "\\r" rewrites its line."""
        lines = []
        for raw in self.stderr.split("\n"):
            shown = raw.split("\r")[-1].rstrip() if "\r" in raw else raw.rstrip()
            if shown.strip():
                lines.append(shown)
        return lines

    def describe(self):
        return "preint-render %s -> %d\nstdout:\n%s\nstderr:\n%s" % (
            " ".join(self.args), self.rc, self.stdout, self.stderr.replace("\r", "\\r\n"))


def run(args, env=None, cwd=None, timeout=120):
    args = [str(a) for a in args]
    completed = subprocess.run([CLI] + args, capture_output=True, timeout=timeout,
                               env=env if env is not None else clean_env(), cwd=cwd)
    return Result(args, completed)


def run_ok(args, **kwargs):
    result = run(args, **kwargs)
    check(result.rc == 0, "expected success:\n" + result.describe())
    check("Traceback" not in result.stderr + result.stdout, "traceback:\n" + result.describe())
    return result


def phantom(dtype=np.uint8, scale=1.0, offset=0.0):
    """(z, y, x) volume: a ball of 100 with a 2-voxel shell of 200 and, apart from it near
    the (x max, y min, z min) corner, a box of 150 (so that views from different sides
    differ), background 0; value * scale + offset."""
    nx, ny, nz = PHANTOM_DIMS
    z, y, x = np.mgrid[0:nz, 0:ny, 0:nx].astype(np.float64)
    r = np.sqrt((x - 23.5) ** 2 + (y - 19.5) ** 2 + (z - 17.5) ** 2)
    v = np.where(r < 15, 100.0, 0.0)
    v = np.where((r >= 13) & (r < 15), 200.0, v)
    v[1:11, 1:9, 38:47] = 150.0
    return (v * scale + offset).astype(dtype)


def write_png_stack(directory, volume, name="slice_%03d.png", fmt=None):
    """One PNG per z slice, file row 0 = the top row (y = height - 1). Returns the pattern."""
    fmt = fmt or ("uint16" if volume.dtype == np.uint16 else "uint8")
    os.makedirs(directory, exist_ok=True)
    pattern = os.path.join(directory, name)
    for k in range(volume.shape[0]):
        write_image(pattern % k, volume[k, ::-1], fmt)
    return pattern


def write_stack(directory, volume, ext, fmt, name="slice_%03d", attributes=None, first=0):
    """One image of OIIO type fmt per z slice, numbered from `first`, top row first."""
    os.makedirs(directory, exist_ok=True)
    pattern = os.path.join(directory, name + ext)
    for k in range(volume.shape[0]):
        write_image(pattern % (first + k), volume[k, ::-1], fmt, attributes)
    return pattern


def read_picture(path):
    """A picture as float (height, width, channels) via OpenImageIO, and its format."""
    inp = oiio.ImageInput.open(path)
    check(inp is not None, "cannot open %s: %s" % (path, oiio.geterror()))
    spec = inp.spec()
    pixels = np.asarray(inp.read_image(0, 0, 0, spec.nchannels, "float"))
    fmt = str(spec.format)
    channels = tuple(spec.channelnames)
    inp.close()
    return pixels.reshape(spec.height, spec.width, spec.nchannels), fmt, channels


def read_png8(path):
    """A PNG's stored 8-bit values, (height, width, channels) uint8."""
    inp = oiio.ImageInput.open(path)
    check(inp is not None, "cannot open %s: %s" % (path, oiio.geterror()))
    spec = inp.spec()
    check(str(spec.format) == "uint8", "%s is not 8-bit: %s" % (path, spec.format))
    pixels = np.asarray(inp.read_image(0, 0, 0, spec.nchannels, "uint8"))
    inp.close()
    return pixels.reshape(spec.height, spec.width, spec.nchannels)


def check_picture(path, size, what):
    """Content checks for a single render: size, volume pixels in the centre, black corners.
    Returns the picture (uint8)."""
    picture = read_png8(path)
    w, h = size
    check(picture.shape == (h, w, 3), "%s: shape %s, expected %s" % (what, picture.shape,
                                                                     (h, w, 3)))
    c = picture[h // 2 - h // 8:h // 2 + h // 8, w // 2 - w // 8:w // 2 + w // 8]
    check(float(c.mean()) > 10 and (c.max(axis=2) > 0).mean() > 0.9,
          "%s: the centre is not the volume (mean %.1f)" % (what, c.mean()))
    for name, corner in (("top-left", picture[:3, :3]), ("top-right", picture[:3, -3:]),
                         ("bottom-left", picture[-3:, :3]), ("bottom-right", picture[-3:, -3:])):
        check(int(corner.max()) == 0, "%s: %s corner not black (max %d)" % (what, name,
                                                                           corner.max()))
    return picture


def rmse(a, b):
    return float(np.sqrt(np.mean((a.astype(np.float64) - b.astype(np.float64)) ** 2)))


def stdout_number(result, regex):
    match = re.search(regex, result.stdout)
    check(match is not None, "no /%s/ in stdout:\n%s" % (regex, result.describe()))
    return float(match.group(1))


def check_error(args, code, expected, **kwargs):
    """The command fails with exit `code`, no traceback, and stderr (as a terminal shows it:
    an unfinished progress line is cleared) ends with ONE line "preint-render: error:
    ...expected..."; before it only the finished progress lines of earlier phases."""
    result = run(args, **kwargs)
    shown = result.screen_lines()
    check(result.rc == code, "exit %d, expected %d:\n%s" % (result.rc, code, result.describe()))
    check("Traceback" not in result.stderr + result.stdout, "traceback:\n" + result.describe())
    check(shown and shown[-1].startswith("preint-render: error: "),
          "stderr does not end with an error line:\n" + result.describe())
    others = shown[:-1]
    check(all(line.startswith(("read ", "rendered ")) for line in others),
          "more than one message line on stderr:\n" + result.describe())
    check(expected in shown[-1], "the message lacks %r: %r" % (expected, shown[-1]))
    return shown[-1]


class Workspace:
    """A test's folder with a PNG stack of the phantom, and the CLI rendering it."""

    SIZE = (64, 56)

    def __init__(self, name):
        self.work = temp_dir(name)
        self.pattern = write_png_stack(os.path.join(self.work, "stack"), phantom())
        self.base = [self.pattern, "--size", "%dx%d" % self.SIZE, "--frames", 1,
                     "--azimuth", 25, "--elevation", 15]

    def out(self, name):
        return os.path.join(self.work, name)

    def tf_file(self, name, obj):
        path = self.out(name + ".json")
        with open(path, "w") as f:
            json.dump(obj, f, indent=1)
        return path

    def render(self, name, extra, args=None):
        run_ok((args or self.base) + ["-o", self.out(name + ".png")] + extra)
        return read_png8(self.out(name + ".png"))

