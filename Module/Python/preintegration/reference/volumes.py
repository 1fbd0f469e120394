"""Synthetic test volumes and transfer functions.

Owns the CT-like phantom (PHANTOM_LEVELS, phantom_volume and its sharp and smooth
properties), vtkRTAnalyticSource volumes, the spike and ramp vtkVolumeProperty
builders, and refine_vtk_tables. Builds VTK data objects only: knows nothing of
cameras, rays, the integrator, windows or the mapper.
"""
import numpy as np
import vtk
from scipy import ndimage
from vtk.util import numpy_support


def _numpy_to_image(vol, spacing=(1, 1, 1), origin=(0, 0, 0), extent_start=(0, 0, 0)):
    nz, ny, nx = vol.shape
    img = vtk.vtkImageData()
    e = extent_start
    img.SetExtent(e[0], e[0] + nx - 1, e[1], e[1] + ny - 1, e[2], e[2] + nz - 1)
    img.SetSpacing(*spacing)
    img.SetOrigin(*origin)
    arr = numpy_support.numpy_to_vtk(np.ascontiguousarray(vol).reshape(-1), deep=1)
    arr.SetName("scalars")
    img.GetPointData().SetScalars(arr)
    return img


#: Phantom levels as fractions of the full range: air, soft tissue, organ, bone.
PHANTOM_LEVELS = {"air": 0.0, "tissue": 0.40, "organ": 0.55, "bone": 0.85}


def phantom_volume(dims=(64, 64, 64), dtype="uint8", spacing=(1.0, 1.0, 1.0),
                   origin=(0.0, 0.0, 0.0), extent_start=(0, 0, 0), smooth=1.5):
    """A smooth CT-like phantom as a vtkImageData.

    An ellipsoidal 'soft tissue' body with gently varying density, two 'organs',
    and 'bone' (an ellipsoidal shell and a spine-like rod), blurred by a Gaussian of
    ``smooth`` voxels so that edges span a few voxels. dtype 'uint8' gives values in
    0..255, 'uint16' in 0..4095 (12-bit CT-like). Levels: PHANTOM_LEVELS times the top.
    """
    nx, ny, nz = dims
    z, y, x = np.meshgrid(np.linspace(-1, 1, nz), np.linspace(-1, 1, ny),
                          np.linspace(-1, 1, nx), indexing="ij")
    L = PHANTOM_LEVELS
    body = (x / 0.88) ** 2 + (y / 0.72) ** 2 + (z / 0.85) ** 2 <= 1.0
    v = np.where(body, L["tissue"] + 0.04 * np.sin(3.1 * x + 1.3) * np.cos(2.3 * y - 0.4)
                 + 0.03 * np.sin(2.7 * z + 0.7), L["air"])
    organ1 = ((x + 0.3) / 0.25) ** 2 + ((y - 0.1) / 0.2) ** 2 + ((z + 0.1) / 0.3) ** 2 <= 1
    organ2 = ((x - 0.32) / 0.2) ** 2 + ((y + 0.05) / 0.28) ** 2 + ((z - 0.15) / 0.25) ** 2 <= 1
    v = np.where(organ1 | organ2, L["organ"], v)
    r = np.sqrt((x / 0.7) ** 2 + (y / 0.58) ** 2 + (z / 0.72) ** 2)
    # Half-thickness 0.12 (about 5 voxels thick at 64^3): thick enough that after the blur the
    # bone still reaches its level (0.07 peaked at 0.71 < 0.85, and the bone spike sat
    # on the ridge of a 3-voxel shell, a case no slab sampling resolves).
    shell = (np.abs(r - 1.0) < 0.12) & (np.abs(z) < 0.55)
    spine = (x ** 2 + ((y + 0.42) / 1.3) ** 2 < 0.09 ** 2)
    v = np.where(shell | spine, L["bone"], v)
    v = ndimage.gaussian_filter(v, smooth, mode="nearest")
    if dtype in ("uint8", np.uint8):
        out = np.clip(np.rint(v * 255.0), 0, 255).astype(np.uint8)
    elif dtype in ("uint16", np.uint16):
        out = np.clip(np.rint(v * 4095.0), 0, 4095).astype(np.uint16)
    elif dtype in ("float32", np.float32):
        out = (v * 255.0).astype(np.float32)
    else:
        raise ValueError("dtype must be uint8, uint16 or float32")
    return _numpy_to_image(out, spacing, origin, extent_start)


def phantom_top(image):
    """The full-scale value of a phantom's type (255 or 4095)."""
    return 4095.0 if image.GetScalarType() == vtk.VTK_UNSIGNED_SHORT else 255.0


def rt_analytic_volume(n=64):
    """vtkRTAnalyticSource on the extent [-n/2, n/2 - 1]^3 (float scalars)."""
    src = vtk.vtkRTAnalyticSource()
    h = n // 2
    src.SetWholeExtent(-h, n - h - 1, -h, n - h - 1, -h, n - h - 1)
    src.Update()
    img = vtk.vtkImageData()
    img.DeepCopy(src.GetOutput())
    return img


def rt_analytic_uchar(n=64):
    """vtkRTAnalyticSource on [-n/2, n/2 - 1]^3 mapped into unsigned char as the C++
    tests' preint_test::Wavelet(VTK_UNSIGNED_CHAR): (v - 37) * 255/240, clamped.
    Returns the vtkImageShiftScale (not updated), for pipelines and copies alike."""
    src = vtk.vtkRTAnalyticSource()
    h = n // 2
    src.SetWholeExtent(-h, n - h - 1, -h, n - h - 1, -h, n - h - 1)
    ss = vtk.vtkImageShiftScale()
    ss.SetInputConnection(src.GetOutputPort())
    ss.SetShift(-37.0)
    ss.SetScale(255.0 / 240.0)
    ss.ClampOverflowOn()
    ss.SetOutputScalarTypeToUnsignedChar()
    return ss


def sharp_property(spikes, half_width=2.0, unit_distance=1.0, interpolation="linear"):
    """Narrow opacity spikes: spikes = [(centre, peak_opacity, (r, g, b)), ...].

    Each spike rises linearly from 0 at centre - half_width to its peak at the
    centre and falls back to 0 at centre + half_width (scalar units). The colour
    function has each spike's colour at its centre, linear in between.
    """
    otf = vtk.vtkPiecewiseFunction()
    ctf = vtk.vtkColorTransferFunction()
    for c, a, col in sorted(spikes):
        otf.AddPoint(c - half_width, 0.0)
        otf.AddPoint(c, a)
        otf.AddPoint(c + half_width, 0.0)
        ctf.AddRGBPoint(c, *col)
    return _property(otf, ctf, unit_distance, interpolation)


def smooth_property(lo, hi, peak=0.25, colors=((0.9, 0.5, 0.3), (1.0, 1.0, 0.9)),
                    unit_distance=1.0, interpolation="linear"):
    """A ramp: opacity 0 at ``lo`` rising linearly to ``peak`` at ``hi``."""
    otf = vtk.vtkPiecewiseFunction()
    otf.AddPoint(lo, 0.0)
    otf.AddPoint(hi, peak)
    ctf = vtk.vtkColorTransferFunction()
    ctf.AddRGBPoint(lo, *colors[0])
    ctf.AddRGBPoint(hi, *colors[1])
    return _property(otf, ctf, unit_distance, interpolation)


def refine_vtk_tables(prop, scalar_range, samples=8192):
    """Make VTK's GPU ray caster sample the property's functions ``samples`` times.

    vtkGPUVolumeRayCastMapper sizes its 1D textures by EstimateMinNumberOfSamples,
    i.e. by the closest pair of nodes. This adds to the opacity and colour functions
    one node that lies on the function's own linear segment (so the function is
    unchanged) (hi - lo)/samples after its first node, (lo, hi) = scalar_range the
    data's range, which raises VTK's table width to ``samples`` (and so
    shrinks its texel-centre stretch, see _vtk_texture_lookup). Used to validate the
    reference against VTK at VTK's best.
    """
    funcs = [prop.GetScalarOpacity(0)]
    funcs.append(prop.GetGrayTransferFunction(0) if prop.GetColorChannels(0) == 1
                 else prop.GetRGBTransferFunction(0))
    lo, hi = float(scalar_range[0]), float(scalar_range[1])
    for f in funcs:
        x = f.GetRange()[0] + (hi - lo) / samples
        if isinstance(f, vtk.vtkColorTransferFunction):
            f.AddRGBPoint(x, *f.GetColor(x))
        else:
            f.AddPoint(x, f.GetValue(x))
    return prop


def _property(otf, ctf, unit_distance, interpolation):
    prop = vtk.vtkVolumeProperty()
    prop.SetScalarOpacity(otf)
    prop.SetColor(ctf)
    prop.SetScalarOpacityUnitDistance(unit_distance)
    prop.ShadeOff()
    if interpolation == "linear":
        prop.SetInterpolationTypeToLinear()
    else:
        prop.SetInterpolationTypeToNearest()
    return prop


def phantom_sharp_property(image, half_width=None):
    """Spikes on the phantom's skin (air/tissue edge), organs and bone."""
    top = phantom_top(image)
    if half_width is None:
        half_width = 2.0 * top / 255.0
    L = PHANTOM_LEVELS
    return sharp_property([(0.2 * top, 0.25, (0.9, 0.55, 0.4)),
                           (L["organ"] * top, 0.4, (0.8, 0.25, 0.2)),
                           (0.7 * top, 0.8, (1.0, 1.0, 0.85))], half_width)


def phantom_smooth_property(image):
    top = phantom_top(image)
    return smooth_property(0.15 * top, 0.9 * top, peak=0.12)
