"""Helpers for the table tests: test transfer functions, the filter's output as numpy, and
an independent reference integration of the slab integrals (numpy, own interpolation)."""
import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

from preintegration import vtkPreIntegrationTable

# Nodes in units of table bins for 64 bins (scaled to other sizes): narrow spikes, a
# near-opaque plateau, colours changing at every node; all >= 4 bins apart, off the grid.
OPACITY_NODES = [(0, 0.0), (20.3, 0.0), (24.5, 0.9), (28.6, 0.0), (40, 0.0), (44.2, 0.5),
                 (48.3, 0.05), (56, 0.05), (60.1, 0.99), (63, 0.99)]
COLOR_NODES = [(0, (0.1, 0.2, 0.9)), (20.3, (1, 0, 0)), (24.5, (0, 1, 0)), (28.6, (0, 0, 1)),
               (44.2, (1, 1, 0)), (52, (0, 1, 1)), (60.1, (1, 0, 1)), (63, (1, 1, 1))]


class SpikyTF:
    """The same functions as VTK objects and as node arrays."""

    def __init__(self, lo, hi, n, unit_distance=1.0):
        delta = (hi - lo) / (n - 1)
        scale = (n - 1) / 64.0
        self.ox = np.array([lo + x * scale * delta for x, _ in OPACITY_NODES])
        self.oy = np.array([y for _, y in OPACITY_NODES])
        self.cx = np.array([lo + x * scale * delta for x, _ in COLOR_NODES])
        self.cy = np.array([c for _, c in COLOR_NODES], dtype=float)
        self.unit_distance = unit_distance
        self.opacity = vtk.vtkPiecewiseFunction()
        for x, y in zip(self.ox, self.oy):
            self.opacity.AddPoint(x, y)
        self.color = vtk.vtkColorTransferFunction()
        for x, c in zip(self.cx, self.cy):
            self.color.AddRGBPoint(x, *c)
        self.property = vtk.vtkVolumeProperty()
        self.property.SetScalarOpacity(self.opacity)
        self.property.SetColor(self.color)
        self.property.SetScalarOpacityUnitDistance(unit_distance)

    def alpha(self, s):
        return np.interp(s, self.ox, self.oy)

    def rgb(self, s):
        return np.stack([np.interp(s, self.cx, self.cy[:, k]) for k in range(3)], -1)


def table(prop, lo, hi, n, d, method="Exact", front=False):
    """The filter's table as float64 [sb, sf, rgba]; with front, (table, front-weighted
    table "PreIntegrationFront") computed in one execution."""
    t = vtkPreIntegrationTable()
    t.SetVolumeProperty(prop)
    t.SetScalarRange(lo, hi)
    t.SetTableSize(n)
    t.SetSampleDistance(d)
    getattr(t, "SetMethodTo" + method)()
    t.SetComputeFrontWeighted(front)
    t.Update()
    pd = t.GetOutput().GetPointData()
    scalars = pd.GetScalars()
    if scalars is None:
        raise RuntimeError("no table")
    first = vtk_to_numpy(scalars).reshape(n, n, 4).astype(np.float64)
    if not front:
        return first
    f = pd.GetArray(t.GetFrontWeightedArrayName())
    if f is None:
        raise RuntimeError("no front-weighted table")
    return first, vtk_to_numpy(f).reshape(n, n, 4).astype(np.float64)


def reference(tf, lo, hi, n, d, steps=2000, front=False):
    """Midpoint-rule compositing of `steps` constant sub-slabs per entry, [sb, sf, rgba];
    with front each step weighted by 1 - w (w its midpoint in the slab): (C_f, A_f)."""
    s_axis = lo + np.arange(n) * (hi - lo) / (n - 1)
    sf = s_axis[None, :]
    sb = s_axis[:, None]
    acc = np.zeros((n, n, 3))
    trans = np.ones((n, n))
    h = d / steps
    share = np.zeros((n, n))
    for q in range(steps):
        w = (q + 0.5) / steps
        weight = 1.0 - w if front else 1.0
        s = sf + w * (sb - sf)
        alpha_u = np.clip(tf.alpha(s), 0.0, 1.0 - 1e-30)
        a = -np.expm1(np.log1p(-alpha_u) * h / tf.unit_distance)
        acc += (weight * trans * a)[..., None] * tf.rgb(s)
        share += weight * trans * a
        trans *= 1.0 - a
    return np.concatenate([acc, (share if front else 1.0 - trans)[..., None]], -1)


def stats(a, b):
    e = np.abs(a - b)
    return float(np.sqrt(np.mean(e ** 2))), float(e.max()), np.unravel_index(np.argmax(e), e.shape)
