"""preint-render: the command line and the run (read, classify, render, write).

Owns the options, their checks and the order of the run; the reading, the transfer
functions, the rendering and the writing are inputs.py, transfer.py, render.py and
output.py, which it calls and which never import it."""
import argparse
import math
import os
import re
import shutil
import sys
import time

from preint_render import __version__
from preint_render.messages import (EXIT_FAILURE, EXIT_USAGE, PROGRAM, CLIError, UsageError)

DESCRIPTION = """\
Renders a volume with vtkPreIntegratedVolumeMapper (3D-texture slicing with pre-integrated
transfer functions) into a PNG (8-bit RGB) or EXR (float RGBA) picture.

INPUT is a volume file read by VTK (.mha .mhd .nii .nii.gz .vti .nrrd .nhdr) or an image
stack read by vtkOIIOImageStackReader: a directory of slices, a printf pattern such as
slices/ct_%04d.tif (with --range FIRST LAST, or every matching file), several image files
(in the order given), or one multi-page image (.tif, multi-part .exr)."""

EPILOG = """\
transfer functions (--tf): %s, or a JSON file (see README.md, "Command-line
renderer"). --list-tfs describes the presets; --print-tf prints the function used, as JSON.

exit status: 0 on success, 2 for a bad command line (arguments, transfer function file),
1 when the input cannot be read or the rendering fails.

examples:
  preint-render foot.mha -o foot.png --tf ct-bone --elevation -60
  preint-render ct_slices/ --slice-spacing 2 --compare -o compare.png
  preint-render 'ct/slice_%%04d.tif' --range 1 240 --size 800x600 -o ct.exr"""


class Parser(argparse.ArgumentParser):
    """argparse, but an error is one line (no usage dump)."""

    def error(self, message):
        raise UsageError("%s (see %s --help)" % (message, PROGRAM))


def _size(text):
    match = re.fullmatch(r"\s*(\d+)\s*[xX]\s*(\d+)\s*", text)
    if not match:
        raise argparse.ArgumentTypeError("bad size '%s': expected WxH, e.g. 512x512" % text)
    w, h = int(match.group(1)), int(match.group(2))
    if not (16 <= w <= 8192 and 16 <= h <= 8192):
        raise argparse.ArgumentTypeError("bad size '%s': width and height must be in 16..8192"
                                         % text)
    return w, h


def _finite(text):
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError("'%s' is not a number" % text)
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError("'%s' is not a finite number" % text)
    return value


def _positive(text):
    value = _finite(text)
    if value <= 0:
        raise argparse.ArgumentTypeError("'%s' must be > 0" % text)
    return value


def _slices_per_voxel(text):
    value = _positive(text)
    if value > 64:
        raise argparse.ArgumentTypeError("'%s' must be in (0, 64]" % text)
    return value


def _frames(text):
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError("'%s' is not an integer" % text)
    if not 1 <= value <= 1000:
        raise argparse.ArgumentTypeError("'%s' must be in 1..1000" % text)
    return value


def _component(text):
    if text.lower() == "luminance":
        return -1
    try:
        value = int(text)
    except ValueError:
        value = -2
    if value < 0:
        raise argparse.ArgumentTypeError("'%s': expected a channel number >= 0 or 'luminance'"
                                         % text)
    return value


def _hu(text):
    from preint_render.transfer import parse_hu_option
    try:
        return parse_hu_option(text)
    except UsageError as e:
        raise argparse.ArgumentTypeError(str(e))


def make_parser():
    from preint_render.transfer import preset_names

    p = Parser(prog=PROGRAM, description=DESCRIPTION, epilog=EPILOG % ", ".join(preset_names()),
               formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("inputs", nargs="*", metavar="INPUT", help="volume file or image stack")
    p.add_argument("-o", "--output", metavar="FILE",
                   help="the picture, .png or .exr (default: INPUT's name + .png, here)")
    p.add_argument("--mode", choices=("pre", "post"), default="pre",
                   help="pre-integrated (default) or post-classification slabs")
    p.add_argument("--compare", action="store_true",
                   help="post | pre side by side, labelled (each panel --size)")
    p.add_argument("--slices-per-voxel", type=_slices_per_voxel, default=1.0, metavar="F",
                   help="slices per smallest voxel spacing (default 1): the sample distance "
                        "is the smallest spacing / F")
    p.add_argument("--size", type=_size, default=(512, 512), metavar="WxH",
                   help="picture size (default 512x512)")
    p.add_argument("--up", choices=("x", "y", "z", "-x", "-y", "-z"), default="y",
                   help="the data axis pointing up before --azimuth/--elevation: y (default, "
                        "looking down -z) or z (looking along +y: a coronal view of CT/MRI)")
    p.add_argument("--azimuth", type=_finite, default=0.0, metavar="A",
                   help="degrees about the up axis (default 0)")
    p.add_argument("--elevation", type=_finite, default=0.0, metavar="E",
                   help="degrees towards the view-up axis, after the azimuth")
    p.add_argument("--zoom", type=_positive, default=1.0, metavar="F",
                   help="camera zoom after fitting the volume (default 1)")
    tf = p.add_argument_group("transfer function")
    tf.add_argument("--tf", default="auto", metavar="PRESET|FILE.json",
                    help="a preset or a JSON file (default auto: ct-bone for CT data in a "
                         "known HU scale, else ramp)")
    tf.add_argument("--hu", type=_hu, default="auto", metavar="auto|none|[SLOPE,]INTERCEPT",
                    help="how data values map to Hounsfield units for HU transfer functions: "
                         "HU = SLOPE * value + INTERCEPT (default auto, see README)")
    tf.add_argument("--window", type=_finite, nargs=2, metavar=("LO", "HI"),
                    help="the data values that relative transfer functions span "
                         "(default: the data's range)")
    tf.add_argument("--list-tfs", action="store_true", help="describe the presets and exit")
    tf.add_argument("--print-tf", action="store_true",
                    help="print the transfer function as placed on the data (JSON) and exit")
    stack = p.add_argument_group("image stacks")
    stack.add_argument("--range", type=int, nargs=2, metavar=("FIRST", "LAST"),
                       help="numbers for a printf pattern, inclusive (default: every "
                            "matching file)")
    stack.add_argument("--slice-spacing", type=_positive, metavar="Z",
                       help="distance between slices (default 1); x/y from the files' "
                            "resolution where they have one, else 1")
    stack.add_argument("--spacing", type=_positive, nargs=3, metavar=("X", "Y", "Z"),
                       help="voxel spacing, overriding the files' (also for volume files)")
    stack.add_argument("--component", type=_component, metavar="K|luminance",
                       help="for colour images: a channel, or luminance (default for stacks)")
    stack.add_argument("--lower-left", action="store_true",
                       help="slice files store their bottom row first")
    run = p.add_argument_group("run")
    run.add_argument("--frames", type=_frames, default=3, metavar="N",
                     help="frames rendered per mode (default 3); the first includes the "
                          "upload and table build, ms/frame is the median of the others")
    run.add_argument("--no-labels", action="store_true", help="no labels on --compare panels")
    run.add_argument("-q", "--quiet", action="store_true", help="no progress line")
    run.add_argument("--version", action="store_true",
                     help="print the version and where the packages come from, and exit")
    return p


def _default_output(inputs):
    path = inputs[0].rstrip("/\\")
    name = os.path.basename(path) or "volume"
    name = re.sub(r"%[-+ 0#]*\d*[diu]", "", name)
    for ext in (".nii.gz",):
        if name.lower().endswith(ext):
            name = name[:-len(ext)]
    name = os.path.splitext(name)[0].strip("_-. ") or "volume"
    return name + ".png"


def list_presets():
    from preint_render.transfer import PRESETS
    lines = ["auto: ct-bone where the data's HU mapping is known (see --hu), else ramp"]
    for name in sorted(PRESETS):
        preset = PRESETS[name]
        lines.append("%s: %s [%s positions]" % (name, preset["description"], preset["space"]))
    return "\n".join(lines)


def version_text():
    import preint_render
    try:
        import preintegration
        from vtkmodules.vtkCommonCore import vtkVersion
        module = "preintegration %s: %s (VTK %s)" % (
            preintegration.__version__, os.path.dirname(preintegration.__file__),
            vtkVersion.GetVTKVersion())
    except ImportError as e:
        module = "preintegration: not importable (%s)" % e
    return "%s %s\npreint_render: %s\n%s" % (PROGRAM, __version__,
                                             os.path.dirname(preint_render.__file__), module)


def display_needed():
    """Whether VTK renders through X11 here (Debian's VTK) and no X display opens."""
    from vtkmodules.vtkRenderingCore import vtkRenderWindow
    import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (the render window factory)

    if "XOpenGL" not in vtkRenderWindow().GetClassName():
        return False
    if not os.environ.get("DISPLAY"):
        return True
    try:
        import ctypes
        import ctypes.util
        xlib = ctypes.CDLL(ctypes.util.find_library("X11") or "libX11.so.6")
        xlib.XOpenDisplay.restype = ctypes.c_void_p
        xlib.XOpenDisplay.argtypes = [ctypes.c_char_p]
        display = xlib.XOpenDisplay(None)
        if display:
            xlib.XCloseDisplay.argtypes = [ctypes.c_void_p]
            xlib.XCloseDisplay(display)
            return False
        return True
    except (OSError, AttributeError):
        return False


def ensure_display(argv):
    """Debian's VTK needs an X server even off screen: without one, run again under
    xvfb-run (once; PREINT_RENDER_XVFB marks the second run)."""
    if not display_needed():
        return
    if os.environ.get("PREINT_RENDER_XVFB"):
        raise CLIError("cannot open the X display inside xvfb-run")
    xvfb = shutil.which("xvfb-run")
    if not xvfb:
        raise CLIError("no X display (DISPLAY=%s) and no xvfb-run: VTK here renders through "
                       "X11; run under xvfb-run or install xvfb" % os.environ.get("DISPLAY", ""))
    os.environ["PREINT_RENDER_XVFB"] = "1"
    sys.stdout.flush()
    sys.stderr.flush()
    script = os.path.abspath(sys.argv[0])
    if os.path.isfile(script) and os.path.basename(script) != "__main__.py":
        command = [sys.executable, script]           # the launcher
    else:                                            # python3 -m preint_render
        command = [sys.executable, "-m", "preint_render"]
    os.execv(xvfb, [xvfb, "-a", "-s", "-screen 0 1280x1024x24"] + command + list(argv))


def run(argv):
    parser = make_parser()
    args = parser.parse_args(argv)
    if args.version:
        print(version_text())
        return 0
    if args.list_tfs:
        print(list_presets())
        return 0
    if not args.inputs:
        parser.error("the following arguments are required: INPUT")
    if args.spacing and args.slice_spacing:
        parser.error("--spacing and --slice-spacing exclude each other")
    if args.range and args.range[0] > args.range[1]:
        parser.error("--range %d %d: FIRST must not exceed LAST" % tuple(args.range))
    if args.window and not args.window[0] < args.window[1]:
        parser.error("--window %g %g: LO must be below HI" % tuple(args.window))

    from preint_render import inputs, output, transfer
    from preint_render.progress import Progress

    output_path = args.output or _default_output(args.inputs)
    if not args.print_tf:
        output.check_output_path(output_path)
    tf_choice = transfer.load(args.tf)
    spec = inputs.classify(args.inputs, args.range)
    if not args.print_tf:
        ensure_display(argv)

    from preint_render.messages import VTKMessages
    progress = Progress(enabled=not args.quiet)
    messages = VTKMessages(lambda text: progress.write_line("%s: warning: %s" % (PROGRAM, text)))

    start = time.perf_counter()
    volume = inputs.read(spec, args, messages, progress)
    progress.done("read %s in %.2f s" % (spec.label(), time.perf_counter() - start))
    if not args.print_tf:   # --print-tf: stdout is the JSON alone
        print("volume: %s" % volume.description)

    hu = transfer.detect_hu(args.hu, volume.scalar_type, volume.scalar_range)
    tf = transfer.resolve_auto(tf_choice, hu)
    window = tuple(args.window) if args.window else volume.scalar_range
    if window[0] >= window[1]:   # a constant volume
        window = (window[0] - 0.5, window[0] + 0.5)
    placed, note = tf.placed(window, hu)
    unit_distance = volume.smallest_spacing()
    if args.print_tf:
        obj = placed.to_json()
        obj["unit_distance"] = placed.unit_distance or unit_distance
        obj["description"] = "%s (%s positions placed on %s%s)" % (
            tf.description or tf.name, tf.space, volume.description,
            "; " + note if note else "; window %g..%g" % window if tf.space == "relative"
            else "")
        print(transfer.dumps(obj))
        return 0
    print("transfer function: %s (%s positions%s), unit distance %g" % (
        tf.name, tf.space, "; " + note if note else "",
        placed.unit_distance or unit_distance))

    from preint_render.render import MODES, Scene
    sample_distance = unit_distance / args.slices_per_voxel
    scene = Scene(volume, placed.volume_property(unit_distance), args.size, sample_distance,
                  messages)
    scene.set_camera(args.azimuth, args.elevation, args.zoom, args.up)
    modes = ["post", "pre"] if args.compare else [args.mode]
    panels = []
    for mode in modes:
        rgba, stats = scene.render(mode, args.frames, progress)
        print("%s: %d slices, sample distance %g, first frame %.1f ms, %.1f ms/frame "
              "(median of %d)" % (stats["mode"], stats["slices"], stats["sample_distance"],
                                  stats["first_ms"], stats["ms_per_frame"],
                                  stats["timed_frames"]))
        if not args.compare and float(rgba[..., 3].max()) <= 0.0:
            progress.write_line("%s: warning: the picture is empty: nothing is opaque under "
                                "this transfer function (see --tf, --window, --hu)" % PROGRAM)
        if args.compare and not args.no_labels:
            output.draw_label(rgba, MODES[mode])
        panels.append(rgba)
    scene.release()
    picture = output.side_by_side(panels) if args.compare else panels[0]

    metadata = {"Software": "%s %s" % (PROGRAM, __version__),
                "Description": "%s; %s; tf %s; sample distance %g" % (
                    " | ".join(MODES[m] for m in modes), volume.description, tf.name,
                    sample_distance)}
    output.write(output_path, picture, metadata, messages)
    print("wrote %s (%dx%d%s)" % (output_path, picture.shape[1], picture.shape[0],
                                  ", float RGBA" if output_path.lower().endswith(".exr")
                                  else ", 8-bit RGB"))
    return 0


def main(argv=None):
    from preint_render.progress import clear_active

    argv = sys.argv[1:] if argv is None else list(argv)
    try:
        return run(argv)
    except CLIError as e:
        clear_active()
        sys.stdout.flush()
        sys.stderr.write("%s: error: %s\n" % (PROGRAM, e))
        return e.code
    except BrokenPipeError:   # stdout closed early (| head): stop quietly
        try:
            os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        except OSError:
            pass
        return EXIT_FAILURE
    except KeyboardInterrupt:
        clear_active()
        sys.stderr.write("\n%s: interrupted\n" % PROGRAM)
        return 130
    except SystemExit:
        raise
    except BaseException as e:  # a bug: still one line, the details on demand
        clear_active()
        if os.environ.get("PREINT_RENDER_DEBUG"):
            raise
        sys.stderr.write("%s: error: internal error: %s: %s (set PREINT_RENDER_DEBUG=1 for "
                         "the traceback)\n" % (PROGRAM, type(e).__name__, e))
        return EXIT_FAILURE


__all__ = ["main", "run", "make_parser", "EXIT_USAGE"]
