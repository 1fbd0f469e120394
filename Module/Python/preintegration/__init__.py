"""VTK PreIntegration: pre-integrated 3D-texture slicing volume rendering for VTK.

Classes are VTK objects and interoperate with ``vtk`` / ``vtkmodules``::

    from preintegration import vtkPreIntegrationTable

Owns nothing but the version: the classes come from the wrapped extension. The float64
reference ``preintegration.reference`` (numpy, scipy) is a subpackage this file does not
import, so that ``import preintegration`` needs neither; the extension knows nothing of it.
"""
# Importing the wrapped module also imports the vtkmodules it depends on.
from .vtkPreIntegration import *  # noqa: F401,F403

__version__ = "0.1.0"
