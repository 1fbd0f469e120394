"""Real label atlases rendered directly, nearest interpolation and smooth labels (issue 17,
item 5).

Debian's mricron-data atlases (/usr/share/mricron/templates: aal, brodmann,
JHU-WhiteMatter-labels-1mm; or $PREINTEGRATION_ATLAS_DIR): the label volume as the
input scalars, every other label visible with its own colour (categorical functions,
+-0.45 around each label), nearest interpolation. With nearest interpolation the scalar
along a ray is piecewise constant, and a pre-integrated slab between two labels must
show those two, not the labels between their values (docs/mapper.md, nearest
interpolation). Ours at the defaults against VTK's ray caster with nearest interpolation
at d = 0.1 (>= 45 dB; VTK's own d = 0.5 against 0.1 is printed beside). Skipped (77) with
a message when no atlas is installed (apt-get install mricron-data). SmoothLabelsOn on
each atlas, unlit and shaded (smooth_labels).
"""
import os
import sys

import numpy as np
import vtk
from vtk.util import numpy_support

from preintegration import reference as R
from preintegration import vtkPreIntegratedVolumeMapper as Mapper

ATLASES = ("aal", "brodmann", "JHU-WhiteMatter-labels-1mm")
LIMIT = 45.0
SMOOTH_LIMIT = 30.0


def label_property(labels, seed=3):
    rng = np.random.default_rng(seed)
    prop = vtk.vtkVolumeProperty()
    prop.SetInterpolationTypeToNearest()
    otf, ctf = vtk.vtkPiecewiseFunction(), vtk.vtkColorTransferFunction()
    otf.AddPoint(0.0, 0.0)
    ctf.AddRGBPoint(0.0, 0.0, 0.0, 0.0)
    for label in labels:
        rgb = rng.uniform(0.2, 1.0, 3)
        alpha = 0.25 if label % 2 else 0.0
        for x, a in ((label - 0.46, 0.0), (label - 0.45, alpha), (label + 0.45, alpha),
                     (label + 0.46, 0.0)):
            otf.AddPoint(float(x), a)
            ctf.AddRGBPoint(float(x), *rgb)
    prop.SetScalarOpacity(otf)
    prop.SetColor(ctf)
    return prop


def main():
    folder = os.environ.get("PREINTEGRATION_ATLAS_DIR", "/usr/share/mricron/templates")
    found = [a for a in ATLASES if os.path.exists(os.path.join(folder, a + ".nii.gz"))]
    if not found:
        print("SKIP: no label atlas in %s (apt-get install mricron-data, or set "
              "PREINTEGRATION_ATLAS_DIR)" % folder)
        return 77
    failures = 0
    for name in found:
        reader = vtk.vtkNIFTIImageReader()
        reader.SetFileName(os.path.join(folder, name + ".nii.gz"))
        reader.Update()
        image = vtk.vtkImageData()
        image.DeepCopy(reader.GetOutput())
        values = numpy_support.vtk_to_numpy(image.GetPointData().GetScalars())
        labels = [int(v) for v in np.unique(values) if v > 0]
        scene = R.make_scene(image, label_property(labels), (256, 256), azimuth=40,
                             elevation=20)
        ref, _ = R.render_with(R.gpu_raycast_factory(0.1), scene)
        coarse, _ = R.render_with(R.gpu_raycast_factory(0.5), scene)
        made = []

        def ours():
            m = Mapper()
            m.CheckGLErrorsOn()
            made.append(m)
            return m
        img, _ = R.render_with(ours, scene)
        p = R.psnr(img, ref)
        ok = p >= LIMIT and made[0].GetGLErrorCount() == 0 and int(img.max()) > 40
        failures += 0 if ok else 1
        print("%s: %s, %d labels: ours %.2f dB vs VTK nearest at d = 0.1 (limit %.0f; VTK at "
              "0.5: %.2f)" % ("ok" if ok else "FAILED", name, len(labels), p, LIMIT,
                              R.psnr(coarse, ref)))
        failures += smooth_labels(name, scene, img)
        scene.window.Finalize()
    return 1 if failures else 0


def smooth_labels(name, scene, nearest):
    """SmoothLabelsOn on the atlas: the same labels with boundaries moved by less than a
    voxel (>= SMOOTH_LIMIT dB from nearest labels, yet another picture), and lit by each
    label's occupancy gradient with ShadeOn (another picture again); no error."""
    made = []

    def ours():
        m = Mapper()
        m.CheckGLErrorsOn()
        m.SmoothLabelsOn()
        made.append(m)
        return m
    smooth, _ = R.render_with(ours, scene)
    scene.property.ShadeOn()
    lit, _ = R.render_with(ours, scene)
    scene.property.ShadeOff()
    p, q = R.psnr(smooth, nearest), R.psnr(lit, smooth)
    ok = SMOOTH_LIMIT <= p < 60.0 and q < 30.0 and all(m.GetGLErrorCount() == 0 for m in made)
    print("%s: %s, smooth labels %.2f dB from nearest labels (limit %.0f, and another "
          "picture), shaded %.2f dB from unlit" % ("ok" if ok else "FAILED", name, p,
                                                     SMOOTH_LIMIT, q))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
