"""The picture: side-by-side panels with labels, written as 8-bit PNG or float EXR.

Gets float frames (numpy arrays) and labels; knows nothing of the volume, the camera, the
mapper or the command line."""
import os

import numpy as np

from preint_render.messages import CLIError, UsageError

OUTPUT_EXTENSIONS = (".png", ".exr")
GAP = 2            # pixels of grey between --compare panels
GAP_VALUE = 0.5
LABEL_MARGIN = 6   # the label's distance from the panel's top-left corner


def check_output_path(path):
    """Before any work: a known extension, an existing writable directory, OIIO for EXR."""
    ext = os.path.splitext(path)[1].lower()
    if ext not in OUTPUT_EXTENSIONS:
        raise UsageError("-o %s: unsupported output extension '%s' (use .png for 8-bit RGB or "
                         ".exr for float RGBA)" % (path, ext or "(none)"))
    directory = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(directory):
        raise UsageError("-o %s: the directory %s does not exist" % (path, directory))
    if not os.access(directory, os.W_OK):
        raise UsageError("-o %s: the directory %s is not writable" % (path, directory))
    if os.path.isdir(path):
        raise UsageError("-o %s: is a directory" % path)
    if ext == ".exr":
        try:
            import OpenImageIO  # noqa: F401
        except ImportError:
            raise UsageError("-o %s: EXR output needs OpenImageIO's Python bindings "
                             "(Debian: python3-openimageio)" % path)
    return ext


def draw_label(rgba, text, font_size=None):
    """Draws white text at the top-left of a float RGBA panel (in place)."""
    from vtkmodules.vtkCommonDataModel import vtkImageData
    from vtkmodules.vtkRenderingCore import vtkTextProperty, vtkTextRenderer
    import vtkmodules.vtkRenderingFreeType  # noqa: F401 (the text renderer's backend)
    from vtkmodules.util.numpy_support import vtk_to_numpy

    h, w = rgba.shape[:2]
    prop = vtkTextProperty()
    prop.SetFontFamilyToArial()
    prop.SetFontSize(font_size or max(10, min(24, h // 22)))
    prop.SetColor(1.0, 1.0, 1.0)
    prop.BoldOn()
    image = vtkImageData()
    extent = [0, 0]
    if not vtkTextRenderer.GetInstance().RenderString(prop, text, image, extent, 72):
        return
    dims = image.GetDimensions()
    alpha = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(dims[1], dims[0], -1)
    alpha = alpha[::-1, :, -1].astype(np.float32) / 255.0   # VTK rows bottom up
    alpha = alpha[alpha.shape[0] - extent[1]:, :extent[0]] if extent[1] > 0 else alpha
    th = min(alpha.shape[0], h - LABEL_MARGIN)
    tw = min(alpha.shape[1], w - LABEL_MARGIN)
    if th <= 0 or tw <= 0:
        return
    a = alpha[:th, :tw, None]
    region = rgba[LABEL_MARGIN:LABEL_MARGIN + th, LABEL_MARGIN:LABEL_MARGIN + tw]
    region[..., :3] = region[..., :3] * (1.0 - a) + a
    region[..., 3:] = region[..., 3:] * (1.0 - a) + a


def side_by_side(panels):
    """Panels (equal sizes) left to right with GAP grey columns between them."""
    h = panels[0].shape[0]
    gap = np.zeros((h, GAP, 4), np.float32)
    gap[...] = GAP_VALUE
    gap[..., 3] = 1.0
    parts = []
    for i, panel in enumerate(panels):
        if i:
            parts.append(gap)
        parts.append(panel)
    return np.concatenate(parts, axis=1)


def to_8bit(rgba):
    return np.round(np.clip(rgba[..., :3], 0.0, 1.0) * 255.0).astype(np.uint8)


def write(path, rgba, metadata, messages):
    ext = os.path.splitext(path)[1].lower()
    if ext == ".exr":
        _write_exr(path, rgba, metadata)
    else:
        _write_png(path, rgba, metadata, messages)


def _write_png(path, rgba, metadata, messages):
    from vtkmodules.vtkCommonDataModel import vtkImageData
    from vtkmodules.vtkIOImage import vtkPNGWriter
    from vtkmodules.util.numpy_support import numpy_to_vtk

    h, w = rgba.shape[:2]
    rgb = to_8bit(rgba)[::-1]  # VTK images are bottom up
    image = vtkImageData()
    image.SetDimensions(w, h, 1)
    array = numpy_to_vtk(np.ascontiguousarray(rgb).reshape(-1, 3), deep=True)
    array.SetName("rgb")
    image.GetPointData().SetScalars(array)
    writer = messages.watch(vtkPNGWriter())
    writer.SetInputData(image)
    writer.SetFileName(path)
    for key, value in metadata.items():
        writer.AddText(key, value)
    writer.Write()
    messages.check("cannot write %s" % path)
    if not os.path.isfile(path):
        raise CLIError("cannot write %s" % path)


def _write_exr(path, rgba, metadata):
    import OpenImageIO as oiio

    h, w = rgba.shape[:2]
    spec = oiio.ImageSpec(w, h, 4, "float")
    spec.channelnames = ("R", "G", "B", "A")
    spec.alpha_channel = 3
    spec.attribute("compression", "zip")
    for key, value in metadata.items():
        spec.attribute(key if key != "Description" else "ImageDescription", value)
    out = oiio.ImageOutput.create(path)
    if out is None:
        raise CLIError("cannot write %s: %s" % (path, oiio.geterror()))
    try:
        if not out.open(path, spec) or not out.write_image(np.ascontiguousarray(rgba)):
            raise CLIError("cannot write %s: %s" % (path, out.geterror()))
    finally:
        out.close()
