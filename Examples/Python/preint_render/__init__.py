"""preint-render: renders a volume file or an image stack with vtkPreIntegratedVolumeMapper.

The package behind the ``preint-render`` command (``python3 -m preint_render`` works too).
Its modules, one job each: ``cli`` (arguments, the run), ``inputs`` (readers), ``transfer``
(presets, JSON transfer functions), ``render`` (scene, float framebuffer, timing),
``output`` (panels, labels, PNG/EXR), ``messages`` (VTK errors -> one-line messages),
``progress`` (the updating line on stderr).

Holds only the version: it imports none of its modules and no VTK.
"""
__version__ = "0.1.0"
