"""The float64 reference and quality harness, under its historical test-module name.

The implementation is ``preintegration.reference`` (the package Module/Python/preintegration/
reference/, installed with the package so that the demo and users can measure
quality without the source tree). This alias makes ``import preint_reference`` return
that very module (private helpers included): there is one implementation.
"""
import sys

from preintegration import reference as _reference

sys.modules[__name__] = _reference
