"""Transfer functions: the presets, the JSON format, validation, and their placement on the
data's values (data values, fractions of a window, or Hounsfield units).

Builds a vtkVolumeProperty from a description and the data's range; knows nothing of
readers, the camera, the mapper or the output picture."""
import json
import math
import os

from preint_render.messages import UsageError

SPACES = ("data", "relative", "hu")
COLOR_SPACES = ("rgb", "hsv", "lab", "diverging")
INTERPOLATIONS = ("linear", "nearest")
KEYS = ("name", "description", "space", "opacity", "color", "color_space", "unit_distance",
        "interpolation")
# The HU axis of a 12-bit CT (-1024 .. 3071) is what a "hu" transfer function is spread over
# when the data's HU mapping is unknown (see HUMapping).
HU_AXIS = (-1024.0, 3071.0)

PRESETS = {
    "ct-bone": {
        "description": "CT, bone (absolute HU: bone from ~250 HU, soft tissue transparent)",
        "space": "hu",
        "opacity": [[-1024, 0], [120, 0], [250, 0.1], [500, 0.5], [1000, 0.8], [3071, 0.9]],
        "color": [[120, 0.6, 0.3, 0.2], [250, 0.85, 0.6, 0.45], [500, 0.95, 0.85, 0.7],
                  [1000, 1, 0.97, 0.9], [3071, 1, 1, 1]],
    },
    "ct-skin": {
        "description": "CT, skin surface (absolute HU: the air/tissue boundary, bone behind it)",
        "space": "hu",
        "opacity": [[-1024, 0], [-700, 0], [-450, 0.12], [-200, 0.3], [200, 0.35], [400, 0.6],
                    [3071, 0.8]],
        "color": [[-1024, 0.6, 0.4, 0.3], [-450, 0.85, 0.6, 0.5], [0, 0.95, 0.75, 0.62],
                  [300, 1, 0.9, 0.8], [3071, 1, 1, 1]],
    },
    "mri": {
        "description": "MRI (relative to the window: dark values transparent, bright tissue grey-white)",
        "space": "relative",
        "opacity": [[0, 0], [0.12, 0], [0.3, 0.04], [0.6, 0.2], [1, 0.5]],
        "color": [[0, 0, 0, 0], [0.3, 0.45, 0.4, 0.38], [0.6, 0.8, 0.76, 0.7], [1, 1, 1, 1]],
    },
    "ramp": {
        "description": "generic: opacity ramp over the window (its lowest tenth transparent), cool-to-warm colours",
        "space": "relative",
        "opacity": [[0, 0], [0.1, 0], [1, 0.2]],
        "color": [[0, 0.23, 0.299, 0.754], [0.5, 0.865, 0.865, 0.865], [1, 0.706, 0.016, 0.150]],
        "color_space": "diverging",
    },
}
AUTO = "auto"  # ct-bone where the data's HU mapping is known, else ramp


def preset_names():
    return [AUTO] + sorted(PRESETS)


class HUMapping:
    """HU = slope * value + intercept where known (`known`), else None."""

    def __init__(self, slope=None, intercept=None, reason=""):
        self.slope = slope
        self.intercept = intercept
        self.reason = reason

    @property
    def known(self):
        return self.slope is not None

    def describe(self):
        if not self.known:
            return "unknown (%s)" % self.reason
        scaled = "value" if self.slope == 1 else "%g * value" % self.slope
        offset = " %s %g" % ("-" if self.intercept < 0 else "+", abs(self.intercept)) \
            if self.intercept else ""
        return "HU = %s%s (%s)" % (scaled, offset, self.reason)


def parse_hu_option(text):
    """--hu auto | none | INTERCEPT | SLOPE,INTERCEPT."""
    text = text.strip().lower()
    if text in ("auto", "none"):
        return text
    parts = text.split(",")
    try:
        values = [float(p) for p in parts]
    except ValueError:
        values = []
    if len(values) == 1:
        values = [1.0] + values
    if len(values) != 2 or not all(math.isfinite(v) for v in values) or values[0] == 0:
        raise UsageError("bad --hu '%s': expected auto, none, INTERCEPT or SLOPE,INTERCEPT "
                         "(HU = SLOPE * value + INTERCEPT, SLOPE != 0), e.g. --hu=-1024" % text)
    return tuple(values)


def detect_hu(option, scalar_type, scalar_range):
    """The HU mapping for --hu `option` given the data (see README "Command-line renderer")."""
    if option == "none":
        return HUMapping(reason="--hu none")
    if isinstance(option, tuple):
        return HUMapping(option[0], option[1], "--hu")
    lo, hi = scalar_range
    signed_or_float = scalar_type in ("short", "int", "long", "long long", "float", "double",
                                      "signed char", "idtype")
    # Air is about -1000 HU; padding outside the scan -1024, -2048 or -3024.
    if signed_or_float and -3100 <= lo <= -900 and 0 < hi <= 32767:
        return HUMapping(1.0, 0.0, "auto: signed data %g..%g, taken as HU" % (lo, hi))
    if scalar_type == "unsigned short" and lo >= 0 and 255 < hi <= 4095:
        return HUMapping(1.0, -1024.0,
                         "auto: unsigned 16-bit data up to %g, taken as HU + 1024" % hi)
    return HUMapping(reason="auto: %s data %g..%g is not recognised as CT; pass --hu"
                     % (scalar_type, lo, hi))


class TransferFunction:
    """A validated transfer function; positions in `space`."""

    def __init__(self, name, space, opacity, color, color_space="rgb", unit_distance=None,
                 interpolation="linear", description=""):
        self.name = name
        self.description = description
        self.space = space
        self.opacity = opacity          # [(x, a)]
        self.color = color              # [(x, r, g, b)]
        self.color_space = color_space
        self.unit_distance = unit_distance  # world units; None: the smallest voxel spacing
        self.interpolation = interpolation

    def placed(self, window, hu):
        """This function with its positions in data values. `window` = (lo, hi): the data
        values that "relative" positions 0 and 1 stand for; `hu`: an HUMapping. Returns
        (function, note) where note says how a "hu" function was placed."""
        lo, hi = window
        note = ""
        if self.space == "data":
            to_data = float
        elif self.space == "relative":
            def to_data(x):
                return lo + x * (hi - lo)
        elif hu.known:
            def to_data(x):
                return (x - hu.intercept) / hu.slope
            note = hu.describe()
        else:
            a, b = HU_AXIS

            def to_data(x):
                return lo + (x - a) / (b - a) * (hi - lo)
            note = ("HU mapping %s: the HU axis %g..%g is spread over the window %g..%g"
                    % (hu.describe(), a, b, lo, hi))
        opacity = sorted((to_data(x), a) for x, a in self.opacity)
        color = sorted((to_data(c[0]),) + tuple(c[1:]) for c in self.color)
        placed = TransferFunction(self.name, "data", opacity, color, self.color_space,
                                  self.unit_distance, self.interpolation, self.description)
        return placed, note

    def to_json(self):
        out = {"name": self.name}
        if self.description:
            out["description"] = self.description
        out["space"] = self.space
        out["opacity"] = [[_num(x), _num(a)] for x, a in self.opacity]
        out["color"] = [[_num(v) for v in c] for c in self.color]
        out["color_space"] = self.color_space
        if self.unit_distance is not None:
            out["unit_distance"] = _num(self.unit_distance)
        out["interpolation"] = self.interpolation
        return out

    def volume_property(self, default_unit_distance):
        """A vtkVolumeProperty (component 0) for a function placed in data values."""
        from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
        from vtkmodules.vtkRenderingCore import vtkColorTransferFunction, vtkVolumeProperty

        assert self.space == "data"
        otf = vtkPiecewiseFunction()
        for x, a in self.opacity:
            otf.AddPoint(x, a)
        ctf = vtkColorTransferFunction()
        {"rgb": ctf.SetColorSpaceToRGB, "hsv": ctf.SetColorSpaceToHSV,
         "lab": ctf.SetColorSpaceToLab, "diverging": ctf.SetColorSpaceToDiverging}[
            self.color_space]()
        for x, r, g, b in self.color:
            ctf.AddRGBPoint(x, r, g, b)
        prop = vtkVolumeProperty()
        prop.SetScalarOpacity(otf)
        prop.SetColor(ctf)
        prop.SetScalarOpacityUnitDistance(
            self.unit_distance if self.unit_distance is not None else default_unit_distance)
        if self.interpolation == "nearest":
            prop.SetInterpolationTypeToNearest()
        else:
            prop.SetInterpolationTypeToLinear()
        prop.ShadeOff()
        return prop


def dumps(obj):
    """JSON with one point per line."""
    lines = ["{"]
    items = list(obj.items())
    for i, (key, value) in enumerate(items):
        comma = "," if i < len(items) - 1 else ""
        if isinstance(value, list):
            points = ",\n".join("    " + json.dumps(p) for p in value)
            lines.append("  %s: [\n%s\n  ]%s" % (json.dumps(key), points, comma))
        else:
            lines.append("  %s: %s%s" % (json.dumps(key), json.dumps(value), comma))
    lines.append("}")
    return "\n".join(lines)


def _num(v):
    v = float(v)
    return int(v) if v.is_integer() and abs(v) < 1e15 else round(v, 9)


def _number(value, where):
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise UsageError("%s: %r is not a number" % (where, value))
    if not math.isfinite(value):
        raise UsageError("%s: %r is not finite" % (where, value))
    return float(value)


def _points(value, key, width, source, names):
    where = "%s: \"%s\"" % (source, key)
    if not isinstance(value, list) or not value:
        raise UsageError("%s must be a non-empty list of [%s] points" % (where, ", ".join(names)))
    points = []
    for i, point in enumerate(value):
        at = "%s[%d]" % (where, i)
        if not isinstance(point, list) or len(point) != width:
            raise UsageError("%s: expected [%s], got %s" % (at, ", ".join(names),
                                                            json.dumps(point)))
        numbers = [_number(v, at) for v in point]
        for name, v in zip(names[1:], numbers[1:]):
            if not 0.0 <= v <= 1.0:
                raise UsageError("%s: %s = %g is outside [0, 1]" % (at, name, v))
        if points and numbers[0] <= points[-1][0]:
            raise UsageError("%s: x = %g does not increase (previous point at x = %g)"
                             % (at, numbers[0], points[-1][0]))
        points.append(tuple(numbers))
    return points


def _choice(obj, key, choices, default, source):
    value = obj.get(key, default)
    if value not in choices:
        raise UsageError("%s: \"%s\" must be one of %s, got %s"
                         % (source, key, ", ".join(choices), json.dumps(value)))
    return value


def from_json(obj, source, name=None):
    """Validates a decoded JSON transfer function; errors name the file and the field."""
    if not isinstance(obj, dict):
        raise UsageError("%s: the transfer function must be a JSON object" % source)
    unknown = sorted(set(obj) - set(KEYS))
    if unknown:
        raise UsageError("%s: unknown key%s %s (known: %s)" % (
            source, "s" if len(unknown) > 1 else "", ", ".join(json.dumps(k) for k in unknown),
            ", ".join(KEYS)))
    if "opacity" not in obj:
        raise UsageError("%s: \"opacity\" is missing (a list of [x, alpha] points)" % source)
    space = _choice(obj, "space", SPACES, "data", source)
    opacity = _points(obj["opacity"], "opacity", 2, source, ["x", "alpha"])
    if "color" in obj:
        color = _points(obj["color"], "color", 4, source, ["x", "r", "g", "b"])
    else:
        color = [(opacity[0][0], 1.0, 1.0, 1.0)]
    if space == "relative":
        for key, points in (("opacity", opacity), ("color", color if "color" in obj else [])):
            for point in points:
                if not 0.0 <= point[0] <= 1.0:
                    raise UsageError("%s: a \"relative\" %s point at x = %g is outside [0, 1]"
                                     % (source, key, point[0]))
    color_space = _choice(obj, "color_space", COLOR_SPACES, "rgb", source)
    interpolation = _choice(obj, "interpolation", INTERPOLATIONS, "linear", source)
    unit_distance = obj.get("unit_distance", "voxel")
    if unit_distance == "voxel":
        unit_distance = None
    else:
        unit_distance = _number(unit_distance, "%s: \"unit_distance\"" % source)
        if unit_distance <= 0:
            raise UsageError("%s: \"unit_distance\" must be > 0 (world units) or \"voxel\""
                             % source)
    for key in ("name", "description"):
        if key in obj and not isinstance(obj[key], str):
            raise UsageError("%s: \"%s\" must be a string" % (source, key))
    return TransferFunction(obj.get("name", name or source), space, opacity, color, color_space,
                            unit_distance, interpolation, obj.get("description", ""))


def load(spec):
    """--tf PRESET or a JSON file. Returns a TransferFunction, or AUTO."""
    if spec == AUTO:
        return AUTO
    if spec in PRESETS:
        return from_json(PRESETS[spec], "preset " + spec, name=spec)
    if not spec.lower().endswith(".json") and not os.path.exists(spec):
        raise UsageError("unknown transfer function '%s': a preset (%s) or a .json file"
                         % (spec, ", ".join(preset_names())))
    try:
        with open(spec, "r", encoding="utf-8") as f:
            text = f.read()
    except OSError as e:
        raise UsageError("cannot read transfer function %s: %s" % (spec, e.strerror or e))
    try:
        obj = json.loads(text)
    except json.JSONDecodeError as e:
        raise UsageError("%s: invalid JSON at line %d, column %d: %s"
                         % (spec, e.lineno, e.colno, e.msg))
    return from_json(obj, spec, name=os.path.splitext(os.path.basename(spec))[0])


def resolve_auto(tf, hu):
    if tf == AUTO:
        name = "ct-bone" if hu.known else "ramp"
        return from_json(PRESETS[name], "preset " + name, name=name)
    return tf
