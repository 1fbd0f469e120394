"""VTK PreIntegration: pre-integrated 3D-texture slicing volume rendering for VTK.

Classes are VTK objects and interoperate with ``vtk`` / ``vtkmodules``::

    from preintegration import vtkPreIntegrationTable
"""
# Importing the wrapped module also imports the vtkmodules it depends on.
from .vtkPreIntegration import *  # noqa: F401,F403

__version__ = "0.1.0"
