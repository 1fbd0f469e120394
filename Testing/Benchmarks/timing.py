"""Side-by-side frame times of volume mappers on one scene (interleaved).

Every mapper gets its own vtkVolume (same image, same property) in one window; they take
turns: round 1 renders mapper A's frames, then B's, ..., round 2 again, so that a busy
machine slows all of them alike. A frame is timed from Render() to a one-pixel read-back
(which waits for llvmpipe); the process CPU time (all llvmpipe threads) is recorded too.
Every mapper sees the same camera path; its first view is a warm-up (texture upload,
shader compilation, table), never timed.
"""
import resource
import statistics
import time

import vtk

import scenes

try:
    from preintegration import vtkPreIntegratedVolumeMapper
except ImportError:  # the bench CLI reports the missing build
    vtkPreIntegratedVolumeMapper = None


def clone_property(prop):
    """A fresh copy of a property's colour, scalar opacity, unit distance and
    interpolation. Not vtkVolumeProperty.DeepCopy: it calls GetGradientOpacity on the
    source, which creates a default gradient-opacity function there, and VTK's GPU ray
    caster then shades with gradient opacity (3-4 times slower). The fixed-point ray
    caster does the same to the property it renders; each mapper gets its own copy."""
    out = vtk.vtkVolumeProperty()
    otf = vtk.vtkPiecewiseFunction()
    otf.DeepCopy(prop.GetScalarOpacity(0))
    ctf = vtk.vtkColorTransferFunction()
    ctf.DeepCopy(prop.GetRGBTransferFunction(0))
    out.SetScalarOpacity(otf)
    out.SetColor(ctf)
    out.SetScalarOpacityUnitDistance(prop.GetScalarOpacityUnitDistance(0))
    out.SetInterpolationType(prop.GetInterpolationType())
    out.ShadeOff()
    return out


def shade(prop):
    """A prop_hook: ShadeOn with the shaded quality scenes' material (ka 0.2, kd 0.7, ks
    0.3, power 20: preintegration.reference.shade_property), applied to each mapper's own
    copy so that every mapper is lit alike; no gradient opacity (never GetGradientOpacity,
    which would create one)."""
    from preintegration import reference
    return reference.shade_property(prop)


class MapperSpec:
    """kind: 'post' | 'pre' (ours), 'gpu' (vtkGPUVolumeRayCastMapper), 'fixed'
    (vtkFixedPointVolumeRayCastMapper); d: sample distance along the ray (world units; 0:
    ours automatic);
    settings: extra setter calls on our mapper (e.g. {'SkipEmptySpace': 0}); image: an
    input replacing the bench's (e.g. a float copy); prop_hook(prop): edits this
    mapper's copy of the property (e.g. refine_vtk_tables)."""

    def __init__(self, kind, d, label=None, image=None, prop_hook=None, **settings):
        self.kind, self.d, self.settings = kind, float(d), settings
        self.image, self.prop_hook = image, prop_hook
        self.label = label or "%s d=%g" % (kind, d)

    def make(self):
        if self.kind == "gpu":
            m = vtk.vtkGPUVolumeRayCastMapper()
            m.SetAutoAdjustSampleDistances(False)
            m.SetLockSampleDistanceToInputSpacing(False)
            m.SetUseJittering(False)
            m.SetImageSampleDistance(1.0)
            m.SetSampleDistance(self.d)
            return m
        if self.kind == "fixed":
            m = vtk.vtkFixedPointVolumeRayCastMapper()
            m.SetAutoAdjustSampleDistances(False)
            m.SetImageSampleDistance(1.0)
            m.SetSampleDistance(self.d)
            m.SetInteractiveSampleDistance(self.d)
            return m
        m = vtkPreIntegratedVolumeMapper()
        if self.kind == "post":
            m.SetClassificationModeToPostClassification()
        elif self.kind == "pre":
            m.SetClassificationModeToPreIntegrated()
        else:
            raise ValueError("unknown mapper kind %r" % self.kind)
        m.SetSampleDistance(self.d)
        m.SetAutoAdjustSampleDistances(False)
        for key, value in self.settings.items():
            getattr(m, "Set" + key)(value)
        return m

    @property
    def ours(self):
        return self.kind in ("post", "pre")


class Bench:
    """One window and renderer for one image; a vtkVolume per mapper spec."""

    KEEP = []  # VTK 9.1's GPU mapper misbehaves when destroyed after its window's Finalize

    def __init__(self, image, prop, size):
        self.image, self.prop = image, prop
        self.window = vtk.vtkRenderWindow()
        self.window.SetSize(size, size)
        self.window.SetMultiSamples(0)
        self.window.OffScreenRenderingOn()
        self.renderer = vtk.vtkRenderer()
        self.renderer.SetBackground(0, 0, 0)
        self.window.AddRenderer(self.renderer)
        self.pixel = vtk.vtkUnsignedCharArray()
        self.volumes = {}
        Bench.KEEP.append(self)

    def volume(self, spec):
        if spec.label not in self.volumes:
            mapper = spec.make()
            mapper.SetInputData(spec.image if spec.image is not None else self.image)
            vol = vtk.vtkVolume()
            vol.SetMapper(mapper)
            prop = clone_property(self.prop)
            if spec.prop_hook is not None:
                spec.prop_hook(prop)
            vol.SetProperty(prop)
            self.volumes[spec.label] = vol
        return self.volumes[spec.label]

    def show(self, spec):
        vol = self.volume(spec)
        self.renderer.RemoveAllViewProps()
        self.renderer.AddVolume(vol)
        return vol

    def frame(self):
        """Render and wait for the result; (wall s, process CPU s)."""
        t0, c0 = time.perf_counter(), time.process_time()
        self.window.Render()
        self.window.GetPixelData(0, 0, 0, 0, 0, self.pixel, 0)
        return time.perf_counter() - t0, time.process_time() - c0

    def run(self, spec, views):
        """Warm-up on views[0], then one timed frame per further view."""
        vol = self.show(spec)
        scenes.set_view(self.renderer, views[0])
        self.frame()
        wall, cpu, slices = [], [], []
        for v in views[1:]:
            scenes.set_view(self.renderer, v)
            w, c = self.frame()
            wall.append(w)
            cpu.append(c)
            if spec.ours:
                slices.append(vol.GetMapper().GetLastNumberOfSlices())
        return wall, cpu, slices


def max_rss_mb():
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def interleaved(image, prop, specs, views, size, rounds=2, progress=None, bench=None):
    """Median ms/frame of each spec over all rounds' frames.

    Returns {label: dict(ms=median wall ms, cpu=median CPU ms, min=min wall ms,
    frames=count, slices=median slices (ours), skipped=brick fraction skipped (ours),
    memory=(volume, tables, other, gradient) graphics bytes while it was shown (ours),
    mapper=the mapper)}. Every switch of mapper releases the previous one's graphics
    resources (vtkRenderer does so when a volume is removed), so each run of a mapper
    starts with its untimed warm-up frame. bench: an existing Bench of (image, prop,
    size) to use, e.g. to render its volumes again afterwards.
    """
    bench = bench or Bench(image, prop, size)
    acc = {s.label: ([], [], []) for s in specs}
    memory = {}
    for r in range(rounds):
        for s in specs:
            wall, cpu, slices = bench.run(s, views)
            if s.ours:  # while shown: removing a volume from the renderer releases it
                m = bench.volumes[s.label].GetMapper()
                memory[s.label] = (m.GetVolumeTextureMemorySize(),
                                   m.GetTableTextureMemorySize(),
                                   m.GetOtherGraphicsMemorySize(),
                                   m.GetGradientTextureMemorySize())
            acc[s.label][0].extend(wall)
            acc[s.label][1].extend(cpu)
            acc[s.label][2].extend(slices)
            if progress:
                progress("  round %d %-28s median %7.1f ms/frame (CPU %7.1f)"
                         % (r + 1, s.label, 1e3 * statistics.median(wall),
                            1e3 * statistics.median(cpu)))
    out = {}
    for s in specs:
        wall, cpu, slices = acc[s.label]
        mapper = bench.volumes[s.label].GetMapper()
        out[s.label] = dict(
            ms=1e3 * statistics.median(wall), cpu=1e3 * statistics.median(cpu),
            min=1e3 * min(wall), frames=len(wall),
            slices=statistics.median(slices) if slices else None,
            skipped=mapper.GetLastSkippedBrickFraction() if s.ours else None,
            # (getattr: compare_builds.py also runs builds from before it existed)
            k=getattr(mapper, "GetLastSamplesPerSlab", lambda: None)() if s.ours else None,
            memory=memory.get(s.label), mapper=mapper)
    return out
