"""vtkPreIntegrationTable from Python against the model: an independent numpy quadrature,
the diagonal, the symmetries, BruteForce, and VTK's vtkUnstructuredGridPreIntegration; the
front-weighted table (ComputeFrontWeighted) against the weighted quadrature, BruteForce and
a closed form."""
import sys

import numpy as np
import vtk

import table_reference as ref

failures = []


def check(ok, what):
    print(("ok     " if ok else "FAILED ") + what)
    if not ok:
        failures.append(what)


N, LO, HI = 64, 10.0, 200.0
tf = ref.SpikyTF(LO, HI, N)
s_axis = LO + np.arange(N) * (HI - LO) / (N - 1)

for d in (0.25, 1.0, 4.0, 16.0):
    exact = ref.table(tf.property, LO, HI, N, d, "Exact")
    brute = ref.table(tf.property, LO, HI, N, d, "BruteForce")
    integral = ref.table(tf.property, LO, HI, N, d, "IntegralFunctions")
    quad = ref.reference(tf, LO, HI, N, d)
    rms, mx, at = ref.stats(exact, quad)
    limit = 5e-3 if d >= 16 else 2e-3
    check(rms <= 2e-4 and mx <= limit,
          "d=%g Exact vs quadrature RMS %.2e (<= 2e-4) max %.2e (<= %g) at sb,sf,c=%s"
          % (d, rms, mx, limit, at))
    _, mb, _ = ref.stats(exact, brute)
    check(mb <= 1e-5, "d=%g Exact vs BruteForce max %.2e (<= 1e-5)" % (d, mb))
    rms_i, mx_i, _ = ref.stats(integral, quad)
    print("       d=%g IntegralFunctions vs quadrature: RMS %.2e max %.2e" % (d, rms_i, mx_i))
    ia = np.abs(integral[..., 3] - exact[..., 3]).max()
    check(ia <= 1e-5, "d=%g IntegralFunctions alpha = Exact alpha: %.2e" % (d, ia))
    # Diagonal: VTK's opacity correction, with VTK's own evaluation of the functions.
    alpha_u = np.array([tf.opacity.GetValue(s) for s in s_axis])
    rgb = np.array([tf.color.GetColor(s) for s in s_axis])
    want = 1.0 - (1.0 - alpha_u) ** d
    diag = exact[np.arange(N), np.arange(N)]
    err = max(np.abs(diag[:, 3] - want).max(), np.abs(diag[:, :3] - rgb * want[:, None]).max())
    check(err <= 1e-5, "d=%g diagonal = 1-(1-alpha_u)^(d/u), colour*alpha: %.2e" % (d, err))
    for name, t in (("Exact", exact), ("BruteForce", brute), ("IntegralFunctions", integral)):
        asym = np.abs(t[..., 3] - t[..., 3].T).max()
        check(asym <= 1e-6, "d=%g %s alpha symmetric: %.2e" % (d, name, asym))
    # Colour is not symmetric where the model says it is not.
    check(np.abs(exact[..., :3] - exact.transpose(1, 0, 2)[..., :3]).max() > 0.05,
          "d=%g Exact colour is asymmetric" % d)

# The front-weighted table (C_f, A_f): same limits as the table.
for d in (0.25, 1.0, 4.0, 16.0):
    first, front = ref.table(tf.property, LO, HI, N, d, "Exact", front=True)
    _, brute = ref.table(tf.property, LO, HI, N, d, "BruteForce", front=True)
    quad = ref.reference(tf, LO, HI, N, d, front=True)
    rms, mx, at = ref.stats(front, quad)
    limit = 5e-3 if d >= 16 else 2e-3
    check(rms <= 2e-4 and mx <= limit,
          "d=%g front-weighted Exact vs quadrature RMS %.2e (<= 2e-4) max %.2e (<= %g) at "
          "sb,sf,c=%s" % (d, rms, mx, limit, at))
    _, mb, _ = ref.stats(front, brute)
    check(mb <= 1e-5, "d=%g front-weighted Exact vs BruteForce max %.2e (<= 1e-5)" % (d, mb))
    same = np.array_equal(first, ref.table(tf.property, LO, HI, N, d, "Exact"))
    check(same, "d=%g the table is bit-identical with ComputeFrontWeighted on" % d)
    # The back share (alpha - A_f) exceeds the front share where the slab runs into the
    # near-opaque plateau, and the reverse (the front hides the back) out of it.
    excess = 2.0 * front[..., 3] - first[..., 3]  # A_f - A_b
    check(excess.min() < -0.05 and excess.max() > 0.05,
          "d=%g the back share dominates somewhere (%.2f), the front share elsewhere (%.2f)"
          % (d, -excess.min(), excess.max()))

# IntegralFunctions' front-weighted analogue ignores the attenuation inside the slab, as
# its colour does: its error is O(d^2), 10x smaller d -> ~100x smaller error.
errs = []
for d in (0.01, 0.001):
    _, fi = ref.table(tf.property, LO, HI, N, d, "IntegralFunctions", front=True)
    _, fe = ref.table(tf.property, LO, HI, N, d, "Exact", front=True)
    errs.append(np.abs(fi - fe).max())
check(errs[1] <= 0.03 * errs[0] and errs[0] <= 1e-3,
      "IntegralFunctions front-weighted -> Exact as d^2: %.2e at d=0.01, %.2e at d=0.001"
      % tuple(errs))

# Colour order, closed form: constant alpha_u, colour red->blue linear in s.
otf = vtk.vtkPiecewiseFunction()
otf.AddPoint(0, 0.4)
otf.AddPoint(1, 0.4)
ctf = vtk.vtkColorTransferFunction()
ctf.AddRGBPoint(0, 1, 0, 0)
ctf.AddRGBPoint(1, 0, 0, 1)
prop = vtk.vtkVolumeProperty()
prop.SetScalarOpacity(otf)
prop.SetColor(ctf)
prop.SetScalarOpacityUnitDistance(0.5)
for d in (0.3, 3.0):
    t = ref.table(prop, 0.0, 1.0, 33, d)
    a = d * -np.log(1 - 0.4) / 0.5
    alpha = -np.expm1(-a)
    e1 = alpha / a - np.exp(-a)
    r = 1.0 - np.arange(33) / 32.0
    red = r[None, :] * (alpha - e1) + r[:, None] * e1  # [sb, sf]
    red[np.arange(33), np.arange(33)] = r * alpha
    err = np.abs(t[..., 0] - red).max()
    check(err <= 1e-5 and t[32, 0, 0] > t[0, 32, 0],
          "d=%g colour order (front hides back) matches the closed form: %.2e" % (d, err))
    # Front-weighted: int (1 - w) c(w) a exp(-a w) dw, c linear: cf (e0 - e1) + dc (e1 - e2).
    _, f = ref.table(prop, 0.0, 1.0, 33, d, front=True)
    e2 = 2.0 / a ** 2 - np.exp(-a) * (1.0 + 2.0 / a + 2.0 / a ** 2)
    red_f = r[None, :] * (alpha - e1) + (r[:, None] - r[None, :]) * (e1 - e2)
    err = max(np.abs(f[..., 0] - red_f).max(), np.abs(f[..., 3] - (alpha - e1)).max())
    check(err <= 1e-5, "d=%g front-weighted closed form (C_f, A_f): %.2e" % (d, err))

# VTK's own pre-integration on the same model: tau linear between shared nodes.
R, d = 64, 4.0
nodes = [(10, 0.0, (0.1, 0.2, 0.9)), (60, 0.0, (1, 0, 0)), (70, 2.0, (0, 1, 0)),
         (80, 0.0, (0, 0, 1)), (120, 0.1, (1, 1, 0)), (130, 0.8, (0, 1, 1)),
         (140, 0.1, (1, 0, 1)), (170, 0.05, (1, 1, 1)), (200, 0.3, (0.5, 0.5, 0.5))]
tx = np.array([p[0] for p in nodes], float)
ty = np.array([p[1] for p in nodes], float)
color = vtk.vtkColorTransferFunction()
vtk_opacity = vtk.vtkPiecewiseFunction()
for x, tau, c in nodes:
    color.AddRGBPoint(x, *c)
    vtk_opacity.AddPoint(x, tau)
our_opacity = vtk.vtkPiecewiseFunction()
for x in np.linspace(LO, HI, 4751):
    our_opacity.AddPoint(x, 1.0 - np.exp(-np.interp(x, tx, ty)))
props = []
for o in (vtk_opacity, our_opacity):
    p = vtk.vtkVolumeProperty()
    p.SetScalarOpacity(o)
    p.SetColor(color)
    props.append(p)
points = vtk.vtkPoints()
points.InsertNextPoint(0, 0, 0)
points.InsertNextPoint(2 * d, 0, 0)
grid = vtk.vtkUnstructuredGrid()
grid.SetPoints(points)
grid.InsertNextCell(vtk.VTK_LINE, 2, [0, 1])
mapper = vtk.vtkUnstructuredGridVolumeRayCastMapper()
mapper.SetInputData(grid)
volume = vtk.vtkVolume()
volume.SetMapper(mapper)
volume.SetProperty(props[0])
scalars = vtk.vtkDoubleArray()
scalars.InsertNextValue(LO)
scalars.InsertNextValue(HI)
integ = vtk.vtkUnstructuredGridPreIntegration()
integ.SetIntegrationTableScalarResolution(R)
integ.SetIntegrationTableLengthResolution(3)  # lengths 0, d, 2d
integ.IncrementalPreIntegrationOff()
integ.Initialize(volume, scalars)
lengths = vtk.vtkDoubleArray()
lengths.InsertNextValue(d)
near = vtk.vtkDoubleArray()
near.SetNumberOfTuples(1)
far = vtk.vtkDoubleArray()
far.SetNumberOfTuples(1)
theirs = np.zeros((R, R, 4))
axis = LO + np.arange(R) * (HI - LO) / (R - 1)
for j in range(R):
    for i in range(R):
        near.SetValue(0, axis[i])
        far.SetValue(0, axis[j])
        c = [0.0, 0.0, 0.0, 0.0]
        integ.Integrate(lengths, near, far, c)
        theirs[j, i] = c
ours = ref.table(props[1], LO, HI, R, d)
rms, mx, _ = ref.stats(ours, theirs)
amax = np.abs(ours[..., 3] - theirs[..., 3]).max()
check(amax <= 1e-4 and rms <= 1e-3 and mx <= 1e-2,
      "vs vtkUnstructuredGridPreIntegration: alpha %.2e (<= 1e-4), RMS %.2e (<= 1e-3), "
      "max %.2e (<= 1e-2; VTK's colour uses a 512^2 Psi table)" % (amax, rms, mx))

if failures:
    sys.exit("%d check(s) failed: %s" % (len(failures), "; ".join(failures)))
print("all checks passed")
