"""Gradients and gradient opacity, as VTK 9.1's GPU ray caster computes them.

Owns the on-the-fly central-difference gradient of VTK 9.1's ``computeGradient``
(six trilinear fetches at +-h voxels per axis, h = n/(n-1) for an axis of n points,
clamp-to-edge, differences divided by the spacing, no division by 2h), the
gradient-opacity magnitude in scalar units per average voxel, and the gradient
opacity table (GradientOpacity over [0, 0.25 * data range]). The formulas follow
``SHADING.md`` section 1, steps 3 and 4 (written from VTK's shader text, not copied).

Knows numpy arrays, a vtkVolumeProperty and scipy's trilinear interpolation; knows
nothing of cameras, lights, rays, compositing, windows or the mapper. It never calls
``vtkVolumeProperty::GetGradientOpacity()``: that call creates a default function and
switches VTK's gradient path on.
"""
import numpy as np
from scipy import ndimage

#: Samples of the gradient-opacity table over [0, 0.25 * range].
GRADIENT_TABLE_SAMPLES = 65537


def gradient_offsets(dims):
    """VTK 9.1's fetch offset per index axis (x, y, z), in voxels: n/(n-1).

    VTK adds ``in_cellStep = 1/(n-1)`` to texture coordinates whose texel is 1/n.
    """
    n = np.asarray(dims, dtype=float)
    return n / (n - 1.0)


def vtk_gradient(data, coords, spacing, offsets=None):
    """Central differences at index positions, as VTK 9.1's shader computes them.

    data    : the (z, y, x) float64 scalars.
    coords  : (3, m) index positions relative to the extent's first point, in the
              order (z, y, x) of ``scipy.ndimage.map_coordinates``.
    spacing : the image's spacing (x, y, z).
    offsets : the fetch offsets per axis (x, y, z) in voxels; default n/(n-1).
    Returns the (m, 3) differences (F(x + h e_a) - F(x - h e_a)) / spacing_a in the
    index axes (x, y, z), unrotated: the direction matrix and the volume's matrix are
    not applied (the lighting models do that, each as its formulas say).
    """
    nz, ny, nx = data.shape
    if offsets is None:
        offsets = gradient_offsets((nx, ny, nz))
    coords = np.asarray(coords, dtype=float)
    out = np.empty((coords.shape[1], 3))
    for a in range(3):  # index axis a (x, y, z) is array axis 2 - a
        row = 2 - a
        diff = None
        for sign in (1.0, -1.0):
            c = coords.copy()
            c[row] += sign * offsets[a]
            v = ndimage.map_coordinates(data, c, order=1, mode="nearest", prefilter=False)
            diff = v if diff is None else diff - v
        out[:, a] = diff / float(spacing[a])
    return out


def gradient_magnitude(grad, spacing):
    """|g| of VTK 9.1's gradient-opacity path: scalar units per average voxel.

    g_a = (F+ - F-) / (2 spacing_a / mean(spacing)) = grad_a * mean(spacing) / 2, with
    grad from vtk_gradient (so, like VTK's, it carries the n/(n-1) factor).
    """
    avg = float(np.mean(spacing))
    return np.linalg.norm(grad, axis=1) * (0.5 * avg)


def effective_gradient_opacity(prop):
    """The stored gradient-opacity function of component 0 that changes anything, or None.

    As the mapper's HasEffectiveGradientOpacity: none stored, or disabled (VTK then
    multiplies by a constant-1 table), means no gradient opacity. A stored function
    whose nodes are all 1 is returned: it is a multiplication by 1, which callers may
    skip or apply (tests check that both agree).
    """
    if not prop.HasGradientOpacity(0) or prop.GetDisableGradientOpacity(0):
        return None
    return prop.GetStoredGradientOpacity(0)


class GradientOpacityTable:
    """G(|g|) for |g| clamped to [0, 0.25 * (hi - lo)], (lo, hi) the data range.

    VTK 9.1 divides |g| by 0.25 * range, clamps to [0, 1] and reads a table of
    GetTable(0, 0.25 * range); this evaluates the same function from a fine table.
    """

    def __init__(self, func, scalar_range, n=GRADIENT_TABLE_SAMPLES):
        lo, hi = float(scalar_range[0]), float(scalar_range[1])
        rng = hi - lo
        self.top = 0.25 * (rng if rng != 0 else 1.0)
        self.n = int(n)
        self.table = np.zeros(self.n)
        func.GetTable(0.0, self.top, self.n, self.table)
        np.clip(self.table, 0.0, 1.0, out=self.table)

    def __call__(self, magnitude):
        x = np.clip(np.asarray(magnitude, dtype=float) / self.top, 0.0, 1.0) * (self.n - 1)
        return np.interp(x, np.arange(self.n, dtype=float), self.table)
