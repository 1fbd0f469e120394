"""INPUT: what it is (a VTK volume file, or an image stack: directory, pattern, list of files,
multi-page file) and reading it into a one-component vtkImageData.

Knows the readers (VTK's, vtkOIIOImageStackReader, OpenImageIO) and the input options;
knows nothing of transfer functions, rendering or the output picture."""
import os
import re

from preint_render.messages import CLIError, UsageError, capture_native_stderr

# Volume files read by VTK's own readers, by extension (longest first: .nii.gz before .gz).
VTK_EXTENSIONS = {
    ".nii.gz": "nifti", ".nii": "nifti", ".mha": "meta", ".mhd": "meta",
    ".vti": "xml", ".nrrd": "nrrd", ".nhdr": "nrrd",
}
# Image formats for stacks when OpenImageIO's Python bindings are missing (they normally
# provide the full list: oiio.get_string_attribute("extension_list")).
_FALLBACK_IMAGE_EXTENSIONS = {".png", ".tif", ".tiff", ".jpg", ".jpeg", ".exr", ".bmp", ".pgm",
                              ".ppm", ".tga", ".hdr", ".dpx", ".jp2", ".webp", ".gif"}
_CONVERSION = re.compile(r"%[-+ 0#]*\d*[diu]")


def image_extensions():
    try:
        import OpenImageIO as oiio
    except ImportError:
        return set(_FALLBACK_IMAGE_EXTENSIONS)
    extensions = set()
    for entry in oiio.get_string_attribute("extension_list").split(";"):
        _, _, exts = entry.partition(":")
        extensions.update("." + e.lower() for e in exts.split(",") if e)
    # Containers OIIO lists that are no image stack (movies, volumes, null).
    return extensions - {".avi", ".mov", ".qt", ".mp4", ".m4a", ".3gp", ".3g2", ".mj2", ".m4v",
                         ".mpg", ".vdb", ".null", ".nul", ".term"}


def extension_of(path):
    lower = path.lower()
    for ext in sorted(VTK_EXTENSIONS, key=len, reverse=True):
        if lower.endswith(ext):
            return ext
    return os.path.splitext(lower)[1]


class InputSpec:
    """What the command line names; classify() checks it without reading any data."""

    def __init__(self, kind, paths, reader=None, pattern=None, file_range=None):
        self.kind = kind          # "vtk", "directory", "pattern", "list", "multipage"
        self.paths = paths
        self.reader = reader      # for "vtk": "meta", "nifti", "xml", "nrrd"
        self.pattern = pattern
        self.file_range = file_range

    @property
    def is_stack(self):
        return self.kind != "vtk"

    def label(self):
        if self.kind == "list":
            return "%d files (%s ...)" % (len(self.paths), self.paths[0])
        return self.pattern or self.paths[0]


def _pattern_range(pattern):
    """The numbers of the files a printf pattern matches in its directory (min, max)."""
    directory = os.path.dirname(pattern) or "."
    base = os.path.basename(pattern)
    if _CONVERSION.search(os.path.dirname(pattern)):
        raise UsageError("pattern %s: the number must be in the file name, not the directory"
                         % pattern)
    parts = _CONVERSION.split(base.replace("%%", "\0"))
    if len(parts) != 2:
        raise UsageError("pattern %s: needs exactly one integer conversion (%%d, %%04d, ...)"
                         % pattern)
    regex = re.compile("^" + re.escape(parts[0]).replace("\0", "%") + r"([+-]?\d+)" +
                       re.escape(parts[1]).replace("\0", "%") + "$")
    try:
        names = os.listdir(directory)
    except OSError as e:
        raise CLIError("pattern %s: cannot list %s: %s" % (pattern, directory, e.strerror or e))
    numbers = sorted(int(m.group(1)) for m in map(regex.match, names) if m)
    if not numbers:
        raise CLIError("pattern %s: no file matches it in %s" % (pattern, directory))
    return numbers[0], numbers[-1]


def classify(inputs, file_range=None):
    """An InputSpec for the positional INPUT arguments (and --range)."""
    if len(inputs) > 1:
        known = image_extensions()
        for path in inputs:
            if not os.path.isfile(path):
                raise CLIError("no such file: %s" % path)
            if extension_of(path) not in known:
                raise UsageError("%s: a list of INPUT files must be images of one stack "
                                 "(unknown image extension '%s')" % (path, extension_of(path)))
        if file_range is not None:
            raise UsageError("--range goes with a printf pattern (e.g. slice_%04d.png), "
                             "not a list of files")
        return InputSpec("list", list(inputs))
    path = inputs[0]
    if _CONVERSION.search(path.replace("%%", "")) and not os.path.exists(path):
        if file_range is None:
            file_range = _pattern_range(path)
        return InputSpec("pattern", [path], pattern=path, file_range=tuple(file_range))
    if file_range is not None:
        raise UsageError("--range goes with a printf pattern (e.g. slice_%%04d.png); "
                         "%s has no %%d conversion" % path)
    if os.path.isdir(path):
        return InputSpec("directory", [path])
    if not os.path.exists(path):
        raise CLIError("no such file or directory: %s" % path)
    ext = extension_of(path)
    if ext in VTK_EXTENSIONS:
        return InputSpec("vtk", [path], reader=VTK_EXTENSIONS[ext])
    if ext in image_extensions():
        return InputSpec("multipage", [path])
    raise UsageError("%s: unknown input extension '%s' (volumes: %s; image stacks: a "
                     "directory, a printf pattern, several image files, or one multi-page "
                     "image such as .tif)" % (path, ext or "(none)",
                                               ", ".join(sorted(VTK_EXTENSIONS))))


class Volume:
    def __init__(self, image, user_matrix, description):
        self.image = image
        self.user_matrix = user_matrix   # vtkMatrix4x4 or None (NIfTI qform/sform)
        self.description = description

    @property
    def scalar_type(self):
        return self.image.GetScalarTypeAsString()

    @property
    def scalar_range(self):
        return self.image.GetPointData().GetScalars().GetRange(0)

    def smallest_spacing(self):
        spacing = [abs(s) for s in self.image.GetSpacing()]
        dims = self.image.GetDimensions()
        # An axis one sample thick has no meaningful spacing unless it is the only one.
        useful = [s for s, n in zip(spacing, dims) if n > 1 and s > 0] or [s for s in spacing if s > 0]
        return min(useful) if useful else 1.0


def _vtk_reader(kind):
    from vtkmodules.vtkIOImage import vtkMetaImageReader, vtkNIFTIImageReader, vtkNrrdReader
    from vtkmodules.vtkIOXML import vtkXMLImageDataReader

    # vtkmodules imports, not "import vtk": with every module loaded, Debian's MPI build
    # overrides vtkNrrdReader with vtkPNrrdReader, which fails without an MPI controller.
    return {"meta": vtkMetaImageReader, "nifti": vtkNIFTIImageReader, "xml": vtkXMLImageDataReader,
            "nrrd": vtkNrrdReader}[kind]()


def _stack_reader(spec, args):
    try:
        from preintegration import vtkOIIOImageStackReader
    except ImportError:
        raise CLIError("image stacks need vtkOIIOImageStackReader, which this build of the "
                       "preintegration package lacks (configured with "
                       "PREINTEGRATION_USE_OPENIMAGEIO=OFF?)")
    from vtkmodules.vtkCommonCore import vtkStringArray

    reader = vtkOIIOImageStackReader()
    if spec.kind == "list":
        names = vtkStringArray()
        for path in spec.paths:
            names.InsertNextValue(path)
        reader.SetFileNames(names)
    elif spec.kind == "pattern":
        reader.SetFilePattern(spec.pattern)
        reader.SetFileRange(*spec.file_range)
    else:
        reader.SetFileName(spec.paths[0])
    if args.component is not None:
        reader.SetComponent(args.component)
    if args.lower_left:
        reader.FileLowerLeftOn()
    spacing = [1.0, 1.0, 1.0]
    if args.spacing:
        spacing = list(args.spacing)
        reader.UseFileSpacingOff()      # --spacing wins over the files' resolution
    elif args.slice_spacing:
        spacing[2] = args.slice_spacing
    reader.SetDataSpacing(spacing)
    return reader


def _metaio_errors(native):
    return [line for line in native.lines()
            if re.search(r"error|not read|cannot|fail", line, re.I)]


def _with_metaio_errors(errors, metaio):
    """VTK's errors, then MetaIO's stderr lines. A truncated file: VTK 9.1 reports nothing
    (MetaIO's "data not read completely" is the only message), VTK 9.7 reports the generic
    "MetaImage cannot read data from file."; MetaIO's reason is added to it there."""
    detail = [line for line in metaio if "not read completely" in line]
    if errors and detail and detail[0] not in errors[0]:
        return ["%s (%s)" % (errors[0].rstrip(". "), detail[0])] + errors[1:] + metaio
    return errors + metaio


def read(spec, args, messages, progress):
    """Reads INPUT; returns a Volume whose scalars have one component."""
    from vtkmodules.vtkCommonCore import vtkCommand

    label = spec.label()
    reader = _stack_reader(spec, args) if spec.is_stack else _vtk_reader(spec.reader)
    if not spec.is_stack:
        reader.SetFileName(spec.paths[0])
    messages.watch(reader)
    reader.AddObserver(vtkCommand.ProgressEvent, lambda caller, event: progress.update(
        "reading %s: %3.0f%%" % (label, 100.0 * caller.GetProgress()), caller.GetProgress()))
    progress.update("reading %s ..." % label, force=True)
    with capture_native_stderr() as native:
        reader.Update()
    errors = messages.errors()
    if spec.kind == "vtk" and spec.reader == "meta":
        errors = _with_metaio_errors(errors, _metaio_errors(native))
    if errors:
        progress.clear()
        raise CLIError("cannot read %s: %s" % (label, errors[0]))
    image = reader.GetOutput()
    dims = image.GetDimensions()
    scalars = image.GetPointData().GetScalars()
    if min(dims) < 1 or image.GetNumberOfPoints() == 0 or scalars is None:
        progress.clear()
        raise CLIError("cannot read %s: no voxels (an empty or unreadable volume)" % label)

    user_matrix = None
    if spec.kind == "vtk" and spec.reader == "nifti":
        # NIfTI's orientation is not in vtkImageData (VTK 9.1): place the volume by it.
        user_matrix = reader.GetSFormMatrix() or reader.GetQFormMatrix()

    image = _select_component(image, spec, args, label)
    if not spec.is_stack and (args.spacing or args.slice_spacing):
        from vtkmodules.vtkImagingCore import vtkImageChangeInformation
        change = vtkImageChangeInformation()
        change.SetInputData(image)
        spacing = list(args.spacing) if args.spacing else list(image.GetSpacing())
        if args.slice_spacing and not args.spacing:
            spacing[2] = args.slice_spacing
        change.SetOutputSpacing(spacing)
        change.Update()
        image = change.GetOutput()

    spacing = image.GetSpacing()
    lo, hi = image.GetPointData().GetScalars().GetRange(0)
    description = "%dx%dx%d %s, spacing %s, values %g..%g" % (
        dims[0], dims[1], dims[2], image.GetScalarTypeAsString(),
        " ".join("%g" % s for s in spacing), lo, hi)
    if spec.is_stack:
        description += " (%s %s, %d slice%s)" % (reader.GetInputModeAsString(),
                                                 reader.GetFileFormatName(), dims[2],
                                                 "s" if dims[2] != 1 else "")
    return Volume(image, user_matrix, description)


def _select_component(image, spec, args, label):
    n = image.GetNumberOfScalarComponents()
    if spec.is_stack or n == 1 and args.component in (None, 0, -1):
        return image
    component = args.component
    if component == -1 and n >= 3:
        from vtkmodules.vtkImagingColor import vtkImageLuminance
        luminance = vtkImageLuminance()
        luminance.SetInputData(image)
        luminance.Update()
        return luminance.GetOutput()
    if component is None or component == -1:
        raise CLIError("%s has %d components per voxel: choose one with --component K "
                       "(0..%d)" % (label, n, n - 1))
    if component < 0 or component >= n:
        raise UsageError("--component %d: %s has %d component%s" % (
            component, label, n, "s" if n > 1 else ""))
    from vtkmodules.vtkImagingCore import vtkImageExtractComponents
    extract = vtkImageExtractComponents()
    extract.SetInputData(image)
    extract.SetComponents(component)
    extract.Update()
    return extract.GetOutput()
