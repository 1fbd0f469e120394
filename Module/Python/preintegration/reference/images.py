"""Image utilities: grabbing frames and depth from a window, metrics and PNG output.

Owns the image conventions of the reference (float RGB in [0, 1] or uint8, H x W x 3,
row 0 at the top): grab_rgb / grab_zbuffer, to_uint8, PSNR, SSIM and save_png.
Knows numpy arrays and a vtkRenderWindow to read back; knows nothing of volumes,
transfer functions, rays or the mapper.
"""
import math

import numpy as np
import vtk
from scipy import ndimage
from vtk.util import numpy_support


def grab_rgb(render_window):
    """The window's back buffer as an (H, W, 3) uint8 array, row 0 at the top."""
    w2i = vtk.vtkWindowToImageFilter()
    w2i.SetInput(render_window)
    w2i.SetInputBufferTypeToRGB()
    w2i.ReadFrontBufferOff()
    w2i.ShouldRerenderOff()
    w2i.Update()
    img = w2i.GetOutput()
    w, h, _ = img.GetDimensions()
    a = numpy_support.vtk_to_numpy(img.GetPointData().GetScalars()).reshape(h, w, 3)
    return np.ascontiguousarray(a[::-1])


def grab_zbuffer(render_window):
    """The window's depth buffer as (H, W) floats in [0, 1], row 0 at the top."""
    w, h = render_window.GetSize()
    z = vtk.vtkFloatArray()
    render_window.GetZbufferData(0, 0, w - 1, h - 1, z)
    return np.ascontiguousarray(numpy_support.vtk_to_numpy(z).reshape(h, w)[::-1]).astype(float)


def _as255(img):
    a = np.asarray(img)
    if a.dtype == np.uint8:
        return a.astype(np.float64)
    return np.asarray(a, dtype=np.float64) * 255.0


def to_uint8(img):
    """A float [0, 1] image rounded to uint8 (as OpenGL stores it)."""
    return np.clip(np.rint(_as255(img)), 0, 255).astype(np.uint8)


def psnr(a, b):
    """PSNR in dB (peak 255) of two images (uint8 in 0..255, floats in [0, 1])."""
    a, b = _as255(a), _as255(b)
    if a.shape != b.shape:
        raise ValueError("shapes differ: %r vs %r" % (a.shape, b.shape))
    mse = np.mean((a - b) ** 2)
    return float("inf") if mse == 0 else 10.0 * math.log10(255.0 ** 2 / mse)


def ssim(a, b, sigma=1.5):
    """Mean SSIM (Wang et al. 2004, Gaussian window) over the RGB channels."""
    a, b = _as255(a), _as255(b)
    c1, c2 = (0.01 * 255) ** 2, (0.03 * 255) ** 2
    vals = []
    for ch in range(a.shape[-1]):
        x, y = a[..., ch], b[..., ch]
        g = lambda z: ndimage.gaussian_filter(z, sigma, truncate=3.5)  # noqa: E731
        mx, my = g(x), g(y)
        sxx = g(x * x) - mx * mx
        syy = g(y * y) - my * my
        sxy = g(x * y) - mx * my
        m = ((2 * mx * my + c1) * (2 * sxy + c2)) / ((mx * mx + my * my + c1) * (sxx + syy + c2))
        vals.append(m.mean())
    return float(np.mean(vals))


def read_png(path):
    """A PNG as RGB uint8, row 0 at the top (as grab_rgb and save_png)."""
    r = vtk.vtkPNGReader()
    r.SetFileName(str(path))
    r.Update()
    im = r.GetOutput()
    w, h, _ = im.GetDimensions()
    a = numpy_support.vtk_to_numpy(im.GetPointData().GetScalars()).reshape(h, w, -1)
    return np.ascontiguousarray(a[::-1, :, :3])


def save_png(img, path):
    """Write an image (uint8 or float [0, 1], row 0 at the top) as PNG."""
    a = to_uint8(img)
    h, w = a.shape[:2]
    vimg = vtk.vtkImageData()
    vimg.SetDimensions(w, h, 1)
    arr = numpy_support.numpy_to_vtk(np.ascontiguousarray(a[::-1]).reshape(-1, a.shape[2]))
    vimg.GetPointData().SetScalars(arr)
    wr = vtk.vtkPNGWriter()
    wr.SetFileName(str(path))
    wr.SetInputData(vimg)
    wr.Write()
