"""Volumes in bricks: bad inputs, the budget changed between renders, the textures released.

usage: TestMapperBricksErrors.py

On the 'geometry' standard scene (8-bit phantom 64^3 with opaque geometry), one mapper
with CheckGLErrors on, rendered in turn with:
1. the automatic budget: one texture (1 brick), the effective budget > 0;
2. the same again: nothing re-uploaded (VolumeUploadCount unchanged);
3. MaximumGraphicsMemory 300000 bytes: re-planned and re-uploaded into bricks (each
   <= the budget), the picture >= 55 dB from step 1's;
4. MaximumGraphicsMemory 1000 (smaller than any brick): a vtkErrorMacro naming the
   budget, no brick, no volume memory, nothing drawn (the frame is the geometry's alone,
   >= 60 dB), no OpenGL error;
5. MaximumBrickSize 10 (smaller than a brick of 8 voxels and its ghosts) with the budget
   automatic again: an error naming the size, nothing drawn;
6. both back to automatic: one texture again, the picture of step 1 (>= 55 dB);
7. MaximumGraphicsMemory 300000 again, then ReleaseGraphicsResources: no brick, no
   memory; the next render uploads the bricks again with the same picture;
8. shaded: a gradient texture per brick; released with the bricks (no gradient memory).
Every step asserts no OpenGL error (GetGLErrorCount, checked after failed uploads too).
"""
import sys

import vtk

from preintegration import reference as R
from preintegration import vtkPreIntegratedVolumeMapper
from TestMapperTermination import report

SAME = 55.0      # dB
NOTHING = 60.0   # dB, the frame without the volume vs the geometry's alone


class Messages:
    """Collects a vtkObject's error messages."""
    CallDataType = vtk.VTK_STRING

    def __init__(self, obj):
        self.errors = []
        obj.AddObserver("ErrorEvent", self)

    def __call__(self, obj, event, data=None):
        self.errors.append(str(data))


def main():
    scene = R.standard_scene("geometry", "smooth", (160, 160), 64)
    mapper = vtkPreIntegratedVolumeMapper()
    mapper.AutoAdjustSampleDistancesOff()
    mapper.CheckGLErrorsOn()
    messages = Messages(mapper)
    mapper.SetInputData(scene.image)
    scene.volume.SetMapper(mapper)
    checks = []

    def render():
        messages.errors.clear()
        scene.renderer.GetActiveCamera().Modified()
        scene.window.Render()
        return R.grab_rgb(scene.window)

    def check(what, ok):
        checks.append((what, bool(ok)))

    # The frame without the volume: what "nothing drawn" looks like.
    scene.volume.VisibilityOff()
    geometry_only = render()
    scene.volume.VisibilityOn()

    first = render()
    check("1: one texture", mapper.GetNumberOfVolumeBricks() == 1)
    check("1: effective budget > 0 (%d)" % mapper.GetEffectiveMaximumGraphicsMemory(),
          mapper.GetEffectiveMaximumGraphicsMemory() > 0)
    check("1: the volume drawn", R.psnr(first, geometry_only) < 40.0)
    uploads = mapper.GetVolumeUploadCount()
    render()
    check("2: nothing re-uploaded", mapper.GetVolumeUploadCount() == uploads)

    mapper.SetMaximumGraphicsMemory(300000)
    img = render()
    n = mapper.GetNumberOfVolumeBricks()
    check("3: re-planned into bricks (%d)" % n, n > 1)
    check("3: re-uploaded", mapper.GetVolumeUploadCount() == uploads + 1)
    check("3: every brick within the budget",
          all(0 < mapper.GetVolumeBrickMemorySize(i) <= 300000 for i in range(n)))
    check("3: same picture (%.2f dB)" % R.psnr(img, first), R.psnr(img, first) >= SAME)

    mapper.SetMaximumGraphicsMemory(1000)
    img = render()
    check("4: an error names the budget (%s)" % messages.errors[:1],
          any("MaximumGraphicsMemory (1000 bytes" in e and "too small for one brick" in e
              for e in messages.errors))
    check("4: no brick", mapper.GetNumberOfVolumeBricks() == 0)
    check("4: no volume memory", mapper.GetVolumeTextureMemorySize() == 0)
    check("4: nothing drawn (%.2f dB from the geometry alone)" % R.psnr(img, geometry_only),
          R.psnr(img, geometry_only) >= NOTHING)
    check("4: no slices", mapper.GetLastNumberOfSlices() == 0)

    mapper.SetMaximumGraphicsMemory(0)
    mapper.SetMaximumBrickSize(10)
    img = render()
    check("5: an error names the size (%s)" % messages.errors[:1],
          any("bricks of at most 10 texels per axis" in e for e in messages.errors))
    check("5: nothing drawn", R.psnr(img, geometry_only) >= NOTHING
          and mapper.GetNumberOfVolumeBricks() == 0)

    mapper.SetMaximumBrickSize(0)
    img = render()
    check("6: one texture again", mapper.GetNumberOfVolumeBricks() == 1 and not messages.errors)
    check("6: the first picture (%.2f dB)" % R.psnr(img, first), R.psnr(img, first) >= SAME)

    mapper.SetMaximumGraphicsMemory(300000)
    bricked = render()
    n = mapper.GetNumberOfVolumeBricks()
    mapper.ReleaseGraphicsResources(scene.window)
    check("7: released: no brick, no memory", mapper.GetNumberOfVolumeBricks() == 0
          and mapper.GetVolumeTextureMemorySize() == 0)
    img = render()
    check("7: bricks again after the release", mapper.GetNumberOfVolumeBricks() == n > 1)
    check("7: same picture (%.2f dB)" % R.psnr(img, bricked), R.psnr(img, bricked) >= SAME)

    R.shade_property(scene.volume.GetProperty())
    render()
    check("8: shaded: gradient textures (%d bytes)" % mapper.GetGradientTextureMemorySize(),
          mapper.GetGradientTextureMemorySize() > 0)
    mapper.ReleaseGraphicsResources(scene.window)
    check("8: released: no gradient memory", mapper.GetGradientTextureMemorySize() == 0
          and mapper.GetVolumeTextureMemorySize() == 0)
    check("no OpenGL error (%d)" % mapper.GetGLErrorCount(), mapper.GetGLErrorCount() == 0)

    return report(checks)


if __name__ == "__main__":
    sys.exit(main())
