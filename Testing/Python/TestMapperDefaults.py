"""The default sampling: SampleDistance along the ray, samples per slab automatic.

usage: TestMapperDefaults.py

With SampleDistance <= 0 the mapper samples every ray at half the smallest voxel spacing
(two samples per voxel), and with SamplesPerSlab 0 (the default) it draws them k per
slab, k the largest of 8, 4, 2 that leaves at least 64 slices across the whole extent's
depth along the view, else 1 (docs/mapper.md "Sampling"; docs/decisions.md). Asserted on
a 64^3 volume whose z spacing is stretched, seen along each axis (160 x 160):

- the effective sample distance, samples per slab and slice spacing for each view,
  against the rule computed here from the volume's depth;
- the number of slices drawn is the depth over the slice spacing (within 2; empty-space
  skipping off, which slices only the visible sub-box);
- an explicit SamplesPerSlab and an explicit SampleDistance are used as given (the
  slices k samples apart), and post-classification draws one slice per sample;
- each default frame is identical to the frame of the same k and sample distance set
  explicitly (the automatic choice changes nothing else);
- a piece of a larger whole extent (as a ParaView rank renders) picks the k of the whole
  extent, so all pieces cut the same slices;
- in bricks an automatic k keeps the slabs within the bricks' ghost texels (a 48 x 48 x
  600 volume seen along z at one sample per voxel: k = 8 in one texture, 4 in bricks of
  at most 256 texels, which draw the slabs of one texture: >= 55 dB from the one-texture
  frame at k = 4);
- no OpenGL error and no error or warning event.
"""
import sys

import vtk

from preintegration import reference as R
from preintegration import vtkPreIntegratedVolumeMapper

N = 64
SIZE = 160
failures = []


def check(ok, what):
    print("%s %s" % ("ok    " if ok else "FAILED", what))
    if not ok:
        failures.append(what)


def rule(samples):
    """The automatic samples per slab for this many samples across the volume."""
    for k in (8, 4, 2):
        if samples / k >= 64:
            return k
    return 1


def volume(spacing):
    src = vtk.vtkRTAnalyticSource()
    src.SetWholeExtent(0, N - 1, 0, N - 1, 0, N - 1)
    cast = vtk.vtkImageShiftScale()
    cast.SetInputConnection(src.GetOutputPort())
    cast.SetOutputScalarTypeToUnsignedChar()
    cast.SetShift(-40.0)
    cast.SetScale(1.0)
    cast.ClampOverflowOn()
    cast.Update()
    img = vtk.vtkImageData()
    img.DeepCopy(cast.GetOutput())
    img.SetSpacing(spacing)
    return img


class Scene:
    def __init__(self):
        self.renderer = vtk.vtkRenderer()
        self.window = vtk.vtkRenderWindow()
        self.window.SetSize(SIZE, SIZE)
        self.window.SetOffScreenRendering(1)
        self.window.AddRenderer(self.renderer)
        self.volume = vtk.vtkVolume()
        prop = vtk.vtkVolumeProperty()
        otf = vtk.vtkPiecewiseFunction()
        otf.AddPoint(0, 0.0)
        otf.AddPoint(120, 0.0)
        otf.AddPoint(124, 0.6)
        otf.AddPoint(128, 0.0)
        otf.AddPoint(255, 0.02)
        ctf = vtk.vtkColorTransferFunction()
        ctf.AddRGBPoint(0, 0.2, 0.4, 1.0)
        ctf.AddRGBPoint(255, 1.0, 0.6, 0.2)
        prop.SetScalarOpacity(otf)
        prop.SetColor(ctf)
        prop.SetInterpolationTypeToLinear()
        self.volume.SetProperty(prop)
        self.renderer.AddVolume(self.volume)
        self.events = []

    def mapper(self, data=None, port=None, **settings):
        m = vtkPreIntegratedVolumeMapper()
        m.AutoAdjustSampleDistancesOff()
        m.SkipEmptySpaceOff()  # it slices only the visible part: the counts would vary
        m.CheckGLErrorsOn()
        for k, v in settings.items():
            getattr(m, "Set" + k)(v)
        for e in ("ErrorEvent", "WarningEvent"):
            m.AddObserver(e, lambda o, ev: self.events.append(ev))
        if port is not None:
            m.SetInputConnection(port)
        else:
            m.SetInputData(data)
        self.volume.SetMapper(m)
        return m

    def view(self, axis, bounds):
        cam = self.renderer.GetActiveCamera()
        c = [(bounds[2 * i] + bounds[2 * i + 1]) / 2 for i in range(3)]
        pos = list(c)
        pos[axis] += 400.0
        cam.SetFocalPoint(c)
        cam.SetPosition(pos)
        cam.SetViewUp((0, 0, 1) if axis != 2 else (0, 1, 0))
        cam.ParallelProjectionOn()
        self.renderer.ResetCamera(bounds)

    def render(self, m):
        self.window.Render()
        return R.grab_rgb(self.window)


def bricks(scene):
    """The automatic k in bricks; returns the OpenGL errors counted."""
    deep = vtk.vtkImageData()
    src = volume((1.0, 1.0, 1.0))
    tile = vtk.vtkImageWrapPad()  # the 64^3 volume repeated along z
    tile.SetInputData(src)
    tile.SetOutputWholeExtent(0, 47, 0, 47, 0, 599)
    tile.Update()
    deep.DeepCopy(tile.GetOutput())
    bounds = deep.GetBounds()
    scene.view(2, bounds)
    one = scene.mapper(deep, SampleDistance=1.0)
    scene.render(one)
    check(one.GetLastSamplesPerSlab() == 8 and one.GetNumberOfVolumeBricks() == 1,
          "one texture, one sample per voxel, 599 deep: k = 8 (%d)" % one.GetLastSamplesPerSlab())
    brk = scene.mapper(deep, SampleDistance=1.0, MaximumBrickSize=256)
    frame = scene.render(brk)
    print("bricks: %d, k %d, continuous %d" % (brk.GetNumberOfVolumeBricks(),
                                                brk.GetLastSamplesPerSlab(),
                                                brk.GetLastContinuousBricks()))
    check(brk.GetNumberOfVolumeBricks() > 1 and brk.GetLastSamplesPerSlab() == 4 and
          brk.GetLastContinuousBricks(),
          "in bricks: k = 4, slabs within the ghosts (%d)" % brk.GetLastSamplesPerSlab())
    same = scene.mapper(deep, SampleDistance=1.0, SamplesPerSlab=4)
    p = R.psnr(frame, scene.render(same))
    check(p >= 55.0, "in bricks the frame of one texture at k = 4 (%.1f dB)" % p)
    return one.GetGLErrorCount() + brk.GetGLErrorCount() + same.GetGLErrorCount()


def main():
    spacing = (1.0, 1.0, 4.0)
    img = volume(spacing)
    scene = Scene()
    bounds = img.GetBounds()
    d = min(spacing) / 2
    gl_errors = 0
    # Seen along x (depth 63 voxels = 126 samples: k = 1) and z (252 = 504: k = 4).
    for axis, expected in ((0, 1), (2, 4)):
        depth = bounds[2 * axis + 1] - bounds[2 * axis]
        k = rule(depth / d)
        check(k == expected, "axis %d: the rule gives k = %d (%g samples)" % (axis, k, depth / d))
        scene.view(axis, bounds)
        m = scene.mapper(img)
        frame = scene.render(m)
        print("axis %d: sample distance %g, k %d, slice spacing %g, %d slices" % (
            axis, m.GetEffectiveSampleDistance(), m.GetLastSamplesPerSlab(),
            m.GetEffectiveSliceSpacing(), m.GetLastNumberOfSlices()))
        check(m.GetEffectiveSampleDistance() == d,
              "axis %d: automatic sample distance is half the smallest spacing" % axis)
        check(m.GetLastSamplesPerSlab() == k, "axis %d: automatic samples per slab %d" % (axis, k))
        check(abs(m.GetEffectiveSliceSpacing() - k * d) < 1e-12,
              "axis %d: slices k samples apart" % axis)
        check(abs(m.GetLastNumberOfSlices() - depth / (k * d)) <= 2,
              "axis %d: slices = depth / spacing (%d)" % (axis, m.GetLastNumberOfSlices()))
        gl_errors += m.GetGLErrorCount()
        same = scene.mapper(img, SampleDistance=d, SamplesPerSlab=k)
        explicit = scene.render(same)
        check(R.psnr(frame, explicit) == float("inf"),
              "axis %d: the default frame is the explicit k = %d frame" % (axis, k))
        gl_errors += same.GetGLErrorCount()

    # Explicit settings, seen along z.
    scene.view(2, bounds)
    depth = bounds[5] - bounds[4]
    m = scene.mapper(img, SamplesPerSlab=2)
    scene.render(m)
    check(m.GetLastSamplesPerSlab() == 2 and m.GetEffectiveSliceSpacing() == 2 * d,
          "explicit SamplesPerSlab 2: slices 2 samples apart")
    m = scene.mapper(img, SampleDistance=1.0)
    scene.render(m)
    check(m.GetEffectiveSampleDistance() == 1.0 and m.GetLastSamplesPerSlab() == rule(depth)
          and m.GetEffectiveSliceSpacing() == rule(depth) * 1.0,
          "explicit SampleDistance 1: used as given, k by the rule (%d)" % rule(depth))
    m = scene.mapper(img, ClassificationMode=vtkPreIntegratedVolumeMapper.PostClassification)
    scene.render(m)
    check(m.GetLastSamplesPerSlab() == 1 and m.GetEffectiveSliceSpacing() == d and
          abs(m.GetLastNumberOfSlices() - depth / d) <= 2,
          "post-classification: one slice per sample (%d slices)" % m.GetLastNumberOfSlices())
    gl_errors += m.GetGLErrorCount()

    # A piece of a whole extent twice as deep along z (the lower half of it): k follows
    # the whole extent (8 for 1008 samples), not the piece's 504 samples (4).
    piece = vtk.vtkTrivialProducer()
    piece.SetOutput(img)
    piece.SetWholeExtent(0, N - 1, 0, N - 1, 0, 2 * N - 1)
    m = scene.mapper(port=piece.GetOutputPort())
    scene.render(m)
    whole_depth = (2 * N - 1) * spacing[2]
    check(m.GetLastSamplesPerSlab() == rule(whole_depth / d) == 8,
          "a piece picks the whole extent's k (%d)" % m.GetLastSamplesPerSlab())
    gl_errors += m.GetGLErrorCount()

    gl_errors += bricks(scene)
    check(gl_errors == 0, "no OpenGL error (%d)" % gl_errors)
    check(not scene.events, "no error or warning event (%s)" % scene.events)
    if failures:
        sys.exit("FAILED %d: %s" % (len(failures), "; ".join(failures)))
    print("ok")


if __name__ == "__main__":
    main()
