"""Classification: the volume property's transfer functions as float64 tables.

Owns TransferTables (alpha_u, colour, extinction tau and their cumulative integrals
over the data's scalar range, and the sub-slab means the integrator asks for) and
the emulation of VTK 9.1's GPU 1D textures (diagnostics only: a formula, not a call
into VTK's mapper). Knows a vtkVolumeProperty and scalars, and nothing of cameras,
rays, images or windows; like the whole reference it knows nothing of the mapper.
"""
import math

import numpy as np
import vtk

#: Opacities are clamped to 1 - eps before tau = -ln(1 - alpha) (as the table filter).
DEFAULT_EPSILON = 1e-7
#: Number of transfer-function samples over the scalar range.
DEFAULT_TF_SAMPLES = 65537


class TransferTables:
    """The property's transfer functions sampled finely, with their integrals.

    Over ``n`` equally spaced scalars s_i in ``scalar_range`` it holds alpha_u(s_i),
    c(s_i), tau(s_i) and the cumulative trapezoid integrals T(s) = int tau ds and
    K(s) = int c tau ds, so that the mean of tau (and of c tau) over any scalar
    interval is a difference quotient.
    """

    def __init__(self, prop, scalar_range, n=DEFAULT_TF_SAMPLES, epsilon=DEFAULT_EPSILON,
                 emulate_vtk_tables=False):
        if prop is None:
            raise ValueError("no vtkVolumeProperty")
        lo, hi = float(scalar_range[0]), float(scalar_range[1])
        if not (math.isfinite(lo) and math.isfinite(hi)):
            raise ValueError("scalar range is not finite: %r" % (scalar_range,))
        if hi - lo < 1e-6 * max(1.0, abs(lo)):  # (nearly) constant data
            lo, hi = lo - 0.5, hi + 0.5
        self.lo, self.hi, self.n = lo, hi, int(n)
        self.delta = (hi - lo) / (self.n - 1)
        self.unit_distance = float(prop.GetScalarOpacityUnitDistance(0))
        if not self.unit_distance > 0:
            raise ValueError("ScalarOpacityUnitDistance must be > 0")
        self.s = np.linspace(lo, hi, self.n)

        alpha = np.zeros(self.n)
        prop.GetScalarOpacity(0).GetTable(lo, hi, self.n, alpha)
        rgb = np.zeros(3 * self.n)
        if prop.GetColorChannels(0) == 1:
            gray = np.zeros(self.n)
            prop.GetGrayTransferFunction(0).GetTable(lo, hi, self.n, gray)
            rgb = np.repeat(gray[:, None], 3, axis=1)
        else:
            ctf = prop.GetRGBTransferFunction(0)
            ctf.GetTable(lo, hi, self.n, rgb)
            rgb = rgb.reshape(self.n, 3)
            # VTK 9.1's vtkColorTransferFunction::GetTable returns black for a table
            # entry exactly at the first node when the table starts below it;
            # GetColor is right there.
            for i in np.nonzero(~rgb.any(axis=1))[0]:
                rgb[i] = ctf.GetColor(self.s[i])
        if emulate_vtk_tables:
            alpha = _vtk_texture_lookup(prop.GetScalarOpacity(0), lo, hi, self.s, 1)
            if prop.GetColorChannels(0) == 1:
                g = _vtk_texture_lookup(prop.GetGrayTransferFunction(0), lo, hi, self.s, 1)
                rgb = np.repeat(g[:, None], 3, axis=1)
            else:
                rgb = _vtk_texture_lookup(prop.GetRGBTransferFunction(0), lo, hi, self.s, 3)
        self.alpha_u = np.clip(alpha, 0.0, 1.0)
        self.rgb = np.clip(rgb, 0.0, 1.0)
        self.tau = -np.log1p(-np.minimum(self.alpha_u, 1.0 - epsilon)) / self.unit_distance
        ctau = self.rgb * self.tau[:, None]
        f = np.concatenate([self.tau[:, None], ctau], axis=1)  # (n, 4): tau, c*tau
        cum = np.zeros_like(f)
        cum[1:] = np.cumsum(0.5 * (f[1:] + f[:-1]) * self.delta, axis=0)
        self.f = f
        self.cum = cum  # (n, 4): T, K_r, K_g, K_b
        self._tables = {"f": (f, np.diff(f, axis=0)), "cum": (cum, np.diff(cum, axis=0))}

    def _lookup(self, which, s):
        table, slope = self._tables[which]
        x = (np.asarray(s, dtype=float) - self.lo) / self.delta
        np.clip(x, 0.0, self.n - 1.0, out=x)
        i0 = np.minimum(x.astype(np.int64), self.n - 2)
        x -= i0
        out = slope[i0]
        out *= x[..., None]
        out += table[i0]
        return out

    def values(self, s):
        """(tau, c*tau) at scalars s, shape s.shape + (4,)."""
        return self._lookup("f", s)

    def integrals(self, s):
        """(T, K_r, K_g, K_b) at scalars s, shape s.shape + (4,)."""
        return self._lookup("cum", s)

    def _lookup1(self, col, x, i0):
        """Column col of the integral table at grid positions (i0, fraction x)."""
        c = self.cum[:, col]
        return c[i0] + (c[i0 + 1] - c[i0]) * x

    def slab_means_along(self, s, exclude=None):
        """Means over the sub-slabs [s[j], s[j+1]] of consecutive samples s.

        Returns (tau_mean, active, ctau_mean): tau_mean for every sub-slab (0 for the
        indices in ``exclude``), the indices of the sub-slabs with tau_mean > 0, and
        the mean of c*tau (active, 3) for those only (a transparent sub-slab needs
        no colour).
        """
        x = (np.asarray(s, dtype=float) - self.lo) / self.delta
        np.clip(x, 0.0, self.n - 1.0, out=x)
        i0 = np.minimum(x.astype(np.int64), self.n - 2)
        x -= i0
        T = self._lookup1(0, x, i0)
        ds = np.diff(s)
        small = np.abs(ds) < 1e-4 * self.delta
        ds_safe = np.where(small, 1.0, ds)
        tau = np.diff(T) / ds_safe
        small_idx = np.nonzero(small)[0]
        if len(small_idx):
            tau[small_idx] = self.values(0.5 * (s[small_idx] + s[small_idx + 1]))[:, 0]
        if exclude is not None:
            tau[exclude] = 0.0
        active = np.nonzero(tau > 0)[0]
        a, b = active, active + 1
        ctau = np.empty((len(active), 3))
        for c in range(3):
            ctau[:, c] = self._lookup1(c + 1, x[b], i0[b]) - self._lookup1(c + 1, x[a], i0[a])
        ctau /= ds_safe[active, None]
        sm = np.nonzero(small[active])[0]
        if len(sm):
            j = active[sm]
            ctau[sm] = self.values(0.5 * (s[j] + s[j + 1]))[:, 1:]
        return tau, active, ctau

    def slab_means(self, sa, sb):
        """Mean of (tau, c*tau) over the scalar interval [sa, sb] (either order)."""
        ds = sb - sa
        small = np.abs(ds) < 1e-4 * self.delta
        safe = np.where(small, 1.0, ds)
        mean = (self.integrals(sb) - self.integrals(sa)) / safe[..., None]
        if np.any(small):
            mean[small] = self.values(0.5 * (sa[small] + sb[small]))
        return mean


def _vtk_texture_lookup(func, lo, hi, s, ncomp):
    """func at s as vtkOpenGLGPUVolumeRayCastMapper 9.1 applies it (diagnostics only).

    Its 1D texture holds GetTable(lo, hi, W), W = max(1024, NearestPowerOfTwo(
    EstimateMinNumberOfSamples(lo, hi))), read linearly at x = (s - lo)/(hi - lo) with
    the texel-centre convention, i.e. at table position x W - 1/2 (clamped).
    """
    w = max(1024, vtk.vtkMath.NearestPowerOfTwo(int(func.EstimateMinNumberOfSamples(lo, hi))))
    table = np.zeros(w * ncomp)
    func.GetTable(lo, hi, w, table)
    table = table.reshape(w, ncomp)
    pos = np.clip((s - lo) / (hi - lo) * w - 0.5, 0.0, w - 1.0)
    out = np.stack([np.interp(pos, np.arange(w), table[:, c]) for c in range(ncomp)], axis=1)
    return out[:, 0] if ncomp == 1 else out
