"""Per-pixel ray bounds of a vtkMultiVolume (issue 18 item 2, empty-space skipping per
volume; docs/mapper.md "Intersecting volumes").

Two ports whose visible parts are small and far apart in their boxes (port 0: two blobs
at opposite corners of a 64^3 volume, so the box of its visible bricks is nearly the
whole box; port 1: a coarser blob, rotated), where only per-pixel bounds leave much out.
Asserted:
1. the bounds are drawn (GetLastRayBounds) and the picture is that without empty-space
   skipping within SAME dB; also from the far side (azimuth 180);
2. after a change of a port's scalars (one blob made invisible), of a port's matrix,
   and with a port removed, each frame is a new mapper's picture of the scene
   within SAME dB (the surfaces follow); ReleaseGraphicsResources frees them;
3. with the camera inside the union box the near bound is not used and the picture is
   still the one without skipping.
"""
import sys

import numpy as np
import vtk
from vtk.util import numpy_support

from preintegration import reference as R
from preintegration import vtkPreIntegratedVolumeMapper as Mapper
from TestMapperMultiVolume import Errors, MultiScene, blob_image

SAME = 60.0
failures = []


def check(ok, what):
    print("%s: %s" % ("ok" if ok else "FAILED", what))
    if not ok:
        failures.append(what)


def corner_blobs(n=64):
    z, y, x = np.mgrid[0:n, 0:n, 0:n].astype(np.float64)
    v = np.zeros((n, n, n))
    for c in ((8, 8, 8), (n - 9, n - 9, n - 9)):
        v += 255.0 * np.exp(-((x - c[0]) ** 2 + (y - c[1]) ** 2 + (z - c[2]) ** 2) / 18.0)
    img = vtk.vtkImageData()
    img.SetDimensions(n, n, n)
    img.GetPointData().SetScalars(numpy_support.numpy_to_vtk(v.astype(np.float32).ravel(),
                                                             deep=1))
    return img


def blob_property(rgb, top=0.6):
    p = vtk.vtkVolumeProperty()
    c = vtk.vtkColorTransferFunction()
    c.AddRGBPoint(0, *rgb)
    c.AddRGBPoint(255, 1.0, 1.0, 1.0)
    o = vtk.vtkPiecewiseFunction()
    o.AddPoint(0, 0.0)
    o.AddPoint(60, 0.0)
    o.AddPoint(255, top)
    p.SetColor(c)
    p.SetScalarOpacity(o)
    p.SetInterpolationTypeToLinear()
    return p


def items():
    def place(v):
        v.SetOrigin(18.4, 18.4, 18.4)
        v.RotateZ(30)
        v.SetPosition(20, 5, 10)
    return [(corner_blobs(), blob_property((1.0, 0.4, 0.1)), None),
            (blob_image(24, 1.6), blob_property((0.2, 0.5, 1.0), 0.3), place)]


def frame(s, azimuth=25.0):
    s.renderer.ResetCamera()
    cam = s.renderer.GetActiveCamera()
    cam.Azimuth(azimuth)
    cam.Elevation(15)
    s.renderer.ResetCameraClippingRange()


def fresh(s):
    """A new mapper's picture of s's scene (its ports, properties and camera)."""
    other = MultiScene(Mapper(), [(s.mapper.GetInputDataObject(i, 0), s.volumes[i].GetProperty(),
                                   None) for i in range(len(s.volumes))
                                  if s.multi.GetVolume(i) is not None], size=160)
    for i, v in enumerate(s.volumes):
        if s.multi.GetVolume(i) is not None:
            other.volumes[i].SetUserMatrix(v.GetMatrix())
    other.renderer.SetActiveCamera(s.renderer.GetActiveCamera())
    return other.render()


def unskipped(s):
    s.mapper.SkipEmptySpaceOff()
    img = s.render()
    s.mapper.SkipEmptySpaceOn()
    return img


def main():
    s = MultiScene(Mapper(), items(), size=160)
    errors = Errors(s.mapper)
    for label, azimuth in (("the front", 25.0), ("the far side", 180.0)):
        frame(s, azimuth)
        a = s.render()
        bounds = s.mapper.GetLastRayBounds()
        fraction = s.mapper.GetLastSkippedBrickFraction()
        p = R.psnr(a, unskipped(s))
        check(bounds and p >= SAME and float(a.max()) > 60 and not errors.errors and
              s.mapper.GetGLErrorCount() == 0,
              "from %s: per-pixel ray bounds %s, %.2f dB from the frame without skipping "
              "(limit %.0f), %.0f %% of the bricks skipped" % (
                  label, bounds, p, SAME, 100 * fraction))
    frame(s)
    memory = s.mapper.GetOtherGraphicsMemorySize()
    # One blob made invisible (its scalars below the opacity's ramp): port 0's bricks and
    # visible set change, its surface with them.
    corner = s.mapper.GetInputDataObject(0, 0)
    v = numpy_support.vtk_to_numpy(corner.GetPointData().GetScalars())
    v[: v.size // 2] *= 0.2
    corner.GetPointData().GetScalars().Modified()
    a = s.render()
    p = R.psnr(a, fresh(s))
    check(s.mapper.GetLastRayBounds() and p >= SAME,
          "one blob made invisible: %.2f dB from a new mapper's picture" % p)
    s.volumes[1].SetPosition(5, 25, 0)
    a = s.render()
    p = R.psnr(a, fresh(s))
    check(p >= SAME, "port 1 moved: %.2f dB from a new mapper's picture" % p)
    s.mapper.RemoveInputConnection(1, 0)
    s.multi.RemoveVolume(1)
    a = s.render()
    p = R.psnr(a, unskipped(s))
    check(p >= SAME, "port 1 removed: %.2f dB from the frame without skipping" % p)
    s.mapper.ReleaseGraphicsResources(s.window)
    check(memory > 0 and s.mapper.GetOtherGraphicsMemorySize() == 0,
          "ReleaseGraphicsResources frees the surfaces with the rest (other memory %d -> %d "
          "bytes)" % (memory, s.mapper.GetOtherGraphicsMemorySize()))

    inside = MultiScene(Mapper(), items(), size=160)
    frame(inside)
    cam = inside.renderer.GetActiveCamera()
    cam.SetPosition(40.0, 40.0, 40.0)
    cam.SetFocalPoint(10.0, 10.0, 10.0)
    inside.renderer.ResetCameraClippingRange()
    cam.SetClippingRange(0.1, 500.0)
    a = inside.render()
    p = R.psnr(a, unskipped(inside))
    check(p >= SAME and inside.mapper.GetGLErrorCount() == 0,
          "the camera inside: %.2f dB from the frame without skipping (bounds %s)"
          % (p, inside.mapper.GetLastRayBounds()))
    print("%d failure(s)" % len(failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
