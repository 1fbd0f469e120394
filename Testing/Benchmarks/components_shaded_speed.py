"""Several channels shaded (issue 17): frame time and gradient memory, one run.

The rotated phantom (128^3, float, the smooth transfer function) as the 3-component
volume of TestMapperComponents.py (255 - s, s, 0.5 s + 20), in a 384 x 384 window, ours
at the defaults: one component (a lone visible one), two and three mixed components,
each unshaded and shaded (Shade(0), the headlight); median ms/frame of 7 frames after the
first, and the gradient textures' bytes. Not interleaved (run it on an idle machine, or
read the ratios of one run):

    PYTHONPATH=build/python:Testing/Python xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" \
        /usr/bin/python3 Testing/Benchmarks/components_shaded_speed.py
"""
from preintegration import reference as R
from preintegration import vtkPreIntegratedVolumeMapper as Mapper
from TestMapperComponents import component_property, three_components, with_image
from TestMapperComponentsMixed import mixed_property


def main():
    scene = R.standard_scene("rotated", "smooth", size=(384, 384), n=128, scalar_type="float32")
    base = scene.property
    multi, _ = three_components(scene.image)

    def measure(label, prop):
        with_image(scene, multi, prop)
        made = []

        def make():
            made.append(Mapper())
            return made[-1]
        _, ms = R.render_with(make, scene, frames=7)
        print("%-24s %8.1f ms/frame  gradient textures %3d MiB"
              % (label, ms, made[0].GetGradientTextureMemorySize() // 2 ** 20), flush=True)

    for shade in (0, 1):
        suffix = " shaded" if shade else ""
        prop = component_property(base, 1.0)
        prop.SetShade(0, shade)
        measure("1 component" + suffix, prop)
        for weights in ((1.0, 1.0, 0.0), (1.0, 1.0, 1.0)):
            prop = mixed_property(base, weights)
            prop.SetShade(0, shade)
            measure("%d mixed%s" % (sum(w > 0 for w in weights), suffix), prop)


if __name__ == "__main__":
    main()
