"""The benchmark scenes: the paper's three volume sizes, real CT data when present.

Table 1 of the paper (ATI X800, 512 x 512 window) used 128^3 (128 slices), 256x256x225
and 256x256x280 (256 slices each). Here each size is a real volume of the project's data
folder cut or resampled along z to the exact size (spacing 1, so that one voxel is one
world unit), or, without the data, the CT-like phantom of preint_reference at that size:

  128^3        hydrogen_atom (8-bit, 128^3 as is)
  256x256x225  prone (16-bit CT, 232 slices: the middle 225 kept)
  256x256x280  bonsai (8-bit CT, 256 slices resampled linearly to 280)

The data folder is $PREINTEGRATION_DATA_DIR, else <repo>/../shared/data. Each volume has
a sharp transfer function (narrow opacity spikes on its tissue/bone levels) and a smooth
one (a ramp).
"""
import os
import pathlib

import numpy as np
import vtk
from scipy import ndimage
from vtk.util import numpy_support

import preint_reference as R

ROOT = pathlib.Path(__file__).resolve().parent.parent.parent


def data_dir():
    env = os.environ.get("PREINTEGRATION_DATA_DIR")
    return pathlib.Path(env) if env else ROOT.parent / "shared" / "data"


# Spikes: (value, peak opacity, colour); half width in scalar units; smooth ramp (lo, hi,
# peak). Levels read off each volume's histogram (skin/soft tissue/bone, or the atom's
# density shells).
DATASETS = {
    "hydrogen_atom": dict(
        spikes=[(12.0, 0.15, (0.3, 0.5, 1.0)), (45.0, 0.4, (0.9, 0.6, 0.3)),
                (140.0, 0.8, (1.0, 1.0, 0.85))], half_width=2.0, ramp=(4.0, 255.0, 0.1)),
    "prone": dict(
        spikes=[(550.0, 0.15, (0.9, 0.55, 0.4)), (1090.0, 0.05, (0.8, 0.3, 0.25)),
                (1450.0, 0.8, (1.0, 1.0, 0.85))], half_width=26.0, ramp=(500.0, 2500.0, 0.08)),
    "bonsai": dict(
        spikes=[(40.0, 0.2, (0.35, 0.7, 0.3)), (100.0, 0.4, (0.7, 0.5, 0.3)),
                (200.0, 0.8, (1.0, 0.95, 0.8))], half_width=2.0, ramp=(25.0, 255.0, 0.1)),
    "foot": dict(
        spikes=[(35.0, 0.2, (0.9, 0.55, 0.4)), (80.0, 0.4, (0.8, 0.3, 0.25)),
                (160.0, 0.8, (1.0, 1.0, 0.85))], half_width=2.0, ramp=(25.0, 255.0, 0.1)),
}

#: key -> (dims, paper slice count, dataset, paper fps (slicing, pre-integrated), phantom type)
SIZES = {
    "128^3": ((128, 128, 128), 128, "hydrogen_atom", (42.8, 27.3), "uint8"),
    "256x256x225": ((256, 256, 225), 256, "prone", (29.5, 18.9), "uint16"),
    "256x256x280": ((256, 256, 280), 256, "bonsai", (24.6, 13.7), "uint8"),
}
#: the same scenes for --quick, a quarter of the size, synthetic always
QUICK_SIZES = {
    "32^3": ((32, 32, 32), 32, None, (42.8, 27.3), "uint8"),
    "64x64x56": ((64, 64, 56), 64, None, (29.5, 18.9), "uint16"),
    "64x64x70": ((64, 64, 70), 64, None, (24.6, 13.7), "uint8"),
}


class Volume:
    """One benchmark volume: its image, its two transfer functions, where it came from."""

    def __init__(self, key, image, source, sharp, smooth, slices, paper_fps):
        self.key, self.image, self.source = key, image, source
        self.props = {"sharp": sharp, "smooth": smooth}
        self.paper_slices, self.paper_fps = slices, paper_fps

    @property
    def dims(self):
        return self.image.GetDimensions()


def _to_image(vol):
    """(z, y, x) numpy array -> vtkImageData, spacing 1, origin 0."""
    nz, ny, nx = vol.shape
    img = vtk.vtkImageData()
    img.SetDimensions(nx, ny, nz)
    arr = numpy_support.numpy_to_vtk(np.ascontiguousarray(vol).reshape(-1), deep=1)
    arr.SetName("scalars")
    img.GetPointData().SetScalars(arr)
    return img


def _read(path):
    reader = vtk.vtkMetaImageReader()
    reader.SetFileName(str(path))
    reader.Update()
    img = reader.GetOutput()
    nx, ny, nz = img.GetDimensions()
    return numpy_support.vtk_to_numpy(img.GetPointData().GetScalars()).reshape(nz, ny, nx)


def _fit_z(vol, nz):
    """Cut the middle nz slices, or resample linearly to nz slices."""
    if vol.shape[0] >= nz:
        a = (vol.shape[0] - nz) // 2
        return vol[a:a + nz], "middle %d of %d slices" % (nz, vol.shape[0])
    out = ndimage.zoom(vol.astype(np.float32), (nz / vol.shape[0], 1.0, 1.0), order=1,
                       mode="nearest", grid_mode=False)
    out = np.clip(np.rint(out), np.iinfo(vol.dtype).min, np.iinfo(vol.dtype).max)
    return out.astype(vol.dtype), "%d slices resampled linearly to %d" % (vol.shape[0], nz)


def _dataset_props(name):
    spec = DATASETS[name]
    sharp = R.sharp_property(spec["spikes"], spec["half_width"])
    lo, hi, peak = spec["ramp"]
    smooth = R.smooth_property(lo, hi, peak=peak)
    return sharp, smooth


def write_vti(image, path):
    """image as a .vti that readers take fast: uncompressed, appended raw (the ParaView
    benchmarks' volumes)."""
    w = vtk.vtkXMLImageDataWriter()
    w.SetFileName(str(path))
    w.SetInputData(image)
    w.SetCompressorTypeToNone()
    w.SetDataModeToAppended()
    w.EncodeAppendedDataOff()
    if not w.Write():
        raise RuntimeError("cannot write " + str(path))


def load_dataset(name):
    """The Volume of a dataset of DATASETS at its own size (spacing set to 1); raises
    when its file is not there."""
    path = data_dir() / ("%s.mha" % name)
    if not path.exists():
        raise SystemExit("%s is not there (../shared/data)" % path)
    vol = _read(path)
    sharp, smooth = _dataset_props(name)
    nz, ny, nx = vol.shape
    return Volume(name, _to_image(vol), "%s (%dx%dx%d %s; spacing set to 1)" % (
        name, nx, ny, nz, vol.dtype), sharp, smooth, nx, None)


def load(key, spec, use_data=True):
    """The Volume of one size: real data when found (use_data), else the phantom."""
    dims, slices, dataset, fps, ptype = spec
    path = data_dir() / ("%s.mha" % dataset) if dataset else None
    if use_data and path is not None and path.exists():
        vol = _read(path)
        if vol.shape[1:] != (dims[1], dims[0]):
            raise RuntimeError("%s is %s, not %s in x, y" % (path, vol.shape, dims[:2]))
        vol, how = _fit_z(vol, dims[2])
        sharp, smooth = _dataset_props(dataset)
        source = "%s (%s, %s; spacing set to 1)" % (dataset, vol.dtype, how)
        return Volume(key, _to_image(vol), source, sharp, smooth, slices, fps)
    img = R.phantom_volume(dims, dtype=ptype)
    source = "synthetic CT-like phantom (%s)" % ptype
    return Volume(key, img, source, R.phantom_sharp_property(img),
                  R.phantom_smooth_property(img), slices, fps)


#: dense scenes (issue 19): key -> (n, dtype); every voxel classified, no empty brick
DENSE = {"dense128": (128, "uint16"), "dense192": (192, "uint16"),
         "dense256": (256, "uint16"), "dense192f": (192, "float32")}


def dense_volume(n, dtype="uint16", shift=0.0):
    """An n^3 smooth field that fills its range everywhere (simulation-like data: no
    empty space), 16-bit over 0..65535 or float32 over 0..1. About three periods per
    axis, so that every empty-space brick holds a wide range of values. shift moves the
    field along x by that many voxels (the time steps of bench_timeseries)."""
    t = (np.arange(n, dtype=np.float64) + 0.5) / n
    z, y, x = t[:, None, None], t[None, :, None], t[None, None, :] + shift / n
    f = (np.sin(2 * np.pi * (3.0 * x + 0.7 * y)) + np.cos(2 * np.pi * (2.5 * y - 0.4 * z))
         + np.sin(2 * np.pi * (3.5 * z + 0.3 * x)))
    f = 0.04 + 0.92 * (f - f.min()) / (f.max() - f.min())
    if dtype == "float32":
        return _to_image(f.astype(np.float32))
    return _to_image(np.rint(f * 65535.0).astype(np.uint16))


def dense(key):
    """The Volume of a dense scene: a sharp TF of two narrow opacity spikes of 0.6 at 35 %
    and 65 % of the range (half width 1 %), a smooth one ramping over the whole range."""
    n, dtype = DENSE[key]
    top = 1.0 if dtype == "float32" else 65535.0
    img = dense_volume(n, dtype)
    sharp = R.sharp_property([(0.35 * top, 0.6, (1.0, 0.55, 0.3)),
                              (0.65 * top, 0.6, (0.4, 0.7, 1.0))], half_width=0.01 * top)
    smooth = R.smooth_property(0.0, top, peak=0.08)
    source = "dense smooth field %d^3 (%s, no empty space)" % (n, dtype)
    return Volume(key, img, source, sharp, smooth, n, None)


def load_all(quick=False, use_data=True):
    sizes = QUICK_SIZES if quick else SIZES
    return [load(k, s, use_data and not quick) for k, s in sizes.items()]


# --------------------------------------------------------------------------
# Cameras: the same views for every mapper
# --------------------------------------------------------------------------
def camera_path(image, frames, azimuth0=20.0, elevation=10.0, step=5.0):
    """(position, focal point, view up) of frames+1 views (a warm-up, then the frames):
    the camera of ResetCamera on the volume's box turned azimuth0 + i step about the
    box's centre, elevation fixed."""
    ren = vtk.vtkRenderer()
    b = image.GetBounds()
    ren.ResetCamera(b)
    cam = ren.GetActiveCamera()
    cam.Azimuth(azimuth0)
    cam.Elevation(elevation)
    cam.OrthogonalizeViewUp()
    views = []
    for _ in range(frames + 1):
        views.append((cam.GetPosition(), cam.GetFocalPoint(), cam.GetViewUp()))
        cam.Azimuth(step)
        cam.OrthogonalizeViewUp()
    return views


def box_depths(image, views):
    """Depth of the volume's box along each view direction (world units)."""
    b = image.GetBounds()
    corners = np.array([[x, y, z] for x in b[0:2] for y in b[2:4] for z in b[4:6]])
    out = []
    for pos, foc, _ in views:
        d = np.asarray(foc) - np.asarray(pos)
        d /= np.linalg.norm(d)
        p = corners @ d
        out.append(float(p.max() - p.min()))
    return out


def set_view(renderer, view):
    cam = renderer.GetActiveCamera()
    cam.SetPosition(*view[0])
    cam.SetFocalPoint(*view[1])
    cam.SetViewUp(*view[2])
    renderer.ResetCameraClippingRange()
