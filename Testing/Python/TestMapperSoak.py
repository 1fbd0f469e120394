"""Memory stays bounded under any sequence of changes (issue 19 part 4): one window, one
mapper, N frames, each after a random (seeded) combination of the changes a user makes.

usage: TestMapperSoak.py [--frames N] [--warmup W] [--every K] [--seed S]
                         [--growth MB] [--json FILE]

Changed at random, a few at a time: the transfer functions (a new vtkVolumeProperty or
new points on the old one), shading and gradient opacity, the renderer's lights, the
blend mode (composite, maximum, minimum, average, additive, isosurface with 1-4 values),
the classification mode, the sample distance and samples per slab, cropping (on, off, a
random 27-bit region mask, the region planes), 0-6 clipping planes, the window size,
parallel projection and the camera inside the volume, a new input (8-bit, 16-bit
unsigned and signed, float; other sizes, spacings and origins), the memory budgets that
force bricks and streaming (MaximumGraphicsMemory, MaxMemoryInBytes), early ray
termination, empty-space skipping and back-sample reuse, and a mask (none, binary, or a
label map with functions and gradient opacities of its own per label and a MaskBlendFactor;
in the composite mode, where masks apply without a message; in bricks too).
Asserted: the resident memory (VmRSS) after the warm-up grows by less than --growth MB
(a leak of 0.6 MB a frame, as reported, exceeds it several times over); the mapper's
memory reports (volume, tables, gradient, other, resident) stay within bounds computed
from the largest input and window; every K frames a canonical state (fixed input,
property, camera, window, settings) renders the same frame as the first time; no VTK
warning or error, no OpenGL error; and the mapper's own shader programs stay within
its bound (GetNumberOfShaderPrograms <= GetMaximumShaderPrograms), where it has one.
"""
import argparse
import json
import random
import sys
import time

import numpy as np
import vtk
from vtk.util import numpy_support

from preintegration import reference as R
from preintegration import vtkPreIntegratedVolumeMapper

PRE = vtkPreIntegratedVolumeMapper.PreIntegrated
POST = vtkPreIntegratedVolumeMapper.PostClassification
VM = vtk.vtkVolumeMapper
SIZES = [(40, 40, 40), (48, 36, 30), (32, 44, 40), (36, 36, 52)]
TYPES = ["uint8", "uint16", "int16", "float32"]
WINDOWS = [(128, 128), (160, 120), (200, 160), (96, 144), (224, 224)]
CANONICAL_PSNR = 60.0  # dB: llvmpipe has differed by a level in a few pixels before
CANONICAL_SIZE = (160, 160)


class Messages:
    """Every warning and error VTK reports, from any object (the output window's)."""

    def __init__(self):
        self.messages = []
        self.seen = 0
        self.window = vtk.vtkStringOutputWindow()
        vtk.vtkOutputWindow.SetInstance(self.window)

    def take(self):
        """The text since the last take (stays empty while nothing is said)."""
        whole = self.window.GetOutput()
        text, self.seen = whole[self.seen:], len(whole)
        if text.strip():
            self.messages.append(text.strip())
        return text.strip()


def rss_mb():
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024.0
    raise RuntimeError("no VmRSS in /proc/self/status")


def make_input(rng, dims, dtype, spacing, origin):
    """The phantom at dims, as dtype (signed: shifted below 0), with spacing and origin."""
    base = R.phantom_volume(dims, "uint16" if dtype != "uint8" else "uint8")
    data = numpy_support.vtk_to_numpy(base.GetPointData().GetScalars())
    if dtype == "int16":
        data = data.astype(np.int16) - 1024
    elif dtype == "float32":
        data = data.astype(np.float32) * 0.25
    img = vtk.vtkImageData()
    img.SetDimensions(dims)
    img.SetSpacing(spacing)
    img.SetOrigin(origin)
    arr = numpy_support.numpy_to_vtk(np.ascontiguousarray(data), deep=1)
    arr.SetName("scalars")
    img.GetPointData().SetScalars(arr)
    return img


def fill_property(prop, rng, lo, hi, blend):
    """Random sharp or smooth functions over [lo, hi]; shading and gradient opacity."""
    otf = vtk.vtkPiecewiseFunction()
    ctf = vtk.vtkColorTransferFunction()
    w = hi - lo
    if rng.random() < 0.5:
        for _ in range(rng.randint(1, 3)):
            c = lo + w * rng.uniform(0.3, 0.9)
            half = w * rng.uniform(0.005, 0.03)
            otf.AddPoint(c - half, 0.0)
            otf.AddPoint(c, rng.uniform(0.2, 0.9))
            otf.AddPoint(c + half, 0.0)
            ctf.AddRGBPoint(c, rng.random(), rng.random(), rng.random())
    else:
        otf.AddPoint(lo + 0.3 * w, 0.0)
        otf.AddPoint(hi, rng.uniform(0.05, 0.4))
        ctf.AddRGBPoint(lo, 0.9, 0.5, 0.3)
        ctf.AddRGBPoint(hi, 1.0, 1.0, 0.9)
    prop.SetScalarOpacity(otf)
    prop.SetColor(ctf)
    prop.SetInterpolationTypeToLinear()
    prop.SetScalarOpacityUnitDistance(rng.choice([0.5, 1.0, 2.0]))
    prop.SetShade(rng.random() < 0.5)
    prop.SetAmbient(0.2)
    prop.SetDiffuse(0.7)
    prop.SetSpecular(rng.choice([0.0, 0.3]))
    prop.SetSpecularPower(20.0)
    # A gradient opacity warns (by design) in maximum and minimum intensity modes.
    if rng.random() < 0.4 and blend not in (VM.MAXIMUM_INTENSITY_BLEND,
                                            VM.MINIMUM_INTENSITY_BLEND):
        g = vtk.vtkPiecewiseFunction()
        g.AddPoint(0.0, 0.2)
        g.AddPoint(0.1 * w, 1.0)
        prop.SetGradientOpacity(g)
        prop.DisableGradientOpacityOff()
    else:
        prop.DisableGradientOpacityOn()
    iso = prop.GetIsoSurfaceValues()
    n = rng.randint(1, 4)
    iso.SetNumberOfContours(n)
    for i in range(n):
        iso.SetValue(i, lo + w * rng.uniform(0.3, 0.9))


class Soak:
    def __init__(self, seed):
        self.rng = random.Random(seed)
        self.win = vtk.vtkRenderWindow()
        self.win.SetMultiSamples(0)
        self.ren = vtk.vtkRenderer()
        self.ren.SetBackground(0.1, 0.1, 0.15)
        self.win.AddRenderer(self.ren)
        self.mapper = vtkPreIntegratedVolumeMapper()
        self.mapper.AutoAdjustSampleDistancesOff()  # (timing-dependent)
        self.mapper.CheckGLErrorsOn()
        self.volume = vtk.vtkVolume()
        self.volume.SetMapper(self.mapper)
        self.ren.AddVolume(self.volume)
        self.clip = vtk.vtkPlaneCollection()
        self.lights = []
        self.budget, self.resident = 0, False
        self.mask_kind = None
        self.largest_voxels = max(d[0] * d[1] * d[2] for d in SIZES)
        self.largest_pixels = max(w * h for w, h in WINDOWS + [CANONICAL_SIZE])
        # The canonical state's own input and property (never changed).
        self.canon_input = make_input(self.rng, (40, 40, 40), "uint8", (1, 1, 1), (0, 0, 0))
        self.canon_prop = R.phantom_sharp_property(self.canon_input)
        self.canon_prop.ShadeOn()
        self.new_input()
        self.blend = VM.COMPOSITE_BLEND
        self.new_property()

    # --- the changes -------------------------------------------------------------------
    def new_input(self):
        rng = self.rng
        dims = rng.choice(SIZES)
        spacing = tuple(rng.choice([0.6, 1.0, 1.3]) for _ in range(3))
        origin = tuple(rng.uniform(-20, 20) for _ in range(3))
        self.input = make_input(rng, dims, rng.choice(TYPES), spacing, origin)
        self.mapper.SetInputData(self.input)
        self.range = self.input.GetPointData().GetScalars().GetRange()
        self.apply_budget()

    def apply_budget(self):
        """Budget fractions of the input's texture: 0.5 and 0.7 cut it into 2-8 bricks
        (33-29 texels a side with their ghosts, above the smallest brick); the resident
        budget holds one brick with its gradient (6 bytes a texel) and streams the rest."""
        texel = 4 if self.input.GetScalarType() == vtk.VTK_FLOAT else 2
        texture = texel * self.input.GetNumberOfPoints()
        self.mapper.SetMaximumGraphicsMemory(int(self.budget * texture))
        self.mapper.SetMaxMemoryInBytes(4 * int(self.budget * texture) if self.resident else 0)
        self.mapper.SetMaxMemoryFraction(1.0)

    def new_property(self):
        prop = vtk.vtkVolumeProperty()
        fill_property(prop, self.rng, self.range[0], self.range[1], self.blend)
        self.volume.SetProperty(prop)

    def change(self, what):
        rng, m = self.rng, self.mapper
        prop = self.volume.GetProperty()
        if what == "input":
            self.new_input()
            self.new_property()  # its functions follow the new range
            self.set_mask(self.mask_kind)  # (the new input's size)
        elif what == "property":
            self.new_property()
        elif what == "functions":
            fill_property(prop, rng, self.range[0], self.range[1], self.blend)
        elif what == "shade":
            prop.SetShade(not prop.GetShade())
        elif what == "lights":
            for light in self.lights:
                self.ren.RemoveLight(light)
            self.lights = []
            for _ in range(rng.choice([0, 0, 1, 2, 3])):
                light = vtk.vtkLight()
                light.SetLightTypeToSceneLight()
                light.SetPosition(rng.uniform(-200, 200), rng.uniform(-200, 200), 200)
                light.SetFocalPoint(0, 0, 0)
                light.SetIntensity(rng.uniform(0.3, 1.0))
                self.lights.append(light)
                self.ren.AddLight(light)
            self.ren.SetAutomaticLightCreation(not self.lights)
            if not self.lights:
                self.ren.RemoveAllLights()  # the automatic headlight comes back
        elif what == "blend":
            self.blend = rng.choice([VM.COMPOSITE_BLEND, VM.MAXIMUM_INTENSITY_BLEND,
                                     VM.MINIMUM_INTENSITY_BLEND,
                                     VM.AVERAGE_INTENSITY_BLEND,
                                     VM.ADDITIVE_BLEND, VM.ISOSURFACE_BLEND])
            if self.blend in (VM.MAXIMUM_INTENSITY_BLEND, VM.MINIMUM_INTENSITY_BLEND):
                prop.DisableGradientOpacityOn()
            m.SetBlendMode(self.blend)
            if self.blend != VM.COMPOSITE_BLEND:
                self.set_mask(None)
        elif what == "classification":
            m.SetClassificationMode(rng.choice([PRE, POST]))
        elif what == "sampling":
            m.SetSampleDistance(rng.choice([0.0, 0.5, 0.8, 1.0, 1.7]))
            m.SetSamplesPerSlab(rng.randint(0, 8))
        elif what == "cropping":
            m.SetCropping(rng.random() < 0.7)
            m.SetCroppingRegionFlags(int(rng.choice(
                [vtk.VTK_CROP_SUBVOLUME, vtk.VTK_CROP_FENCE, vtk.VTK_CROP_INVERTED_FENCE,
                 vtk.VTK_CROP_CROSS, vtk.VTK_CROP_INVERTED_CROSS,
                 rng.randint(1, (1 << 27) - 1)])))
            b = self.input.GetBounds()
            planes = []
            for k in range(3):
                lo, hi = b[2 * k], b[2 * k + 1]
                a, c = sorted(rng.uniform(lo, hi) for _ in range(2))
                planes += [a, c]
            m.SetCroppingRegionPlanes(planes)
        elif what == "clipping":
            self.clip.RemoveAllItems()
            centre = self.input.GetCenter()
            for _ in range(rng.randint(0, 6)):
                p = vtk.vtkPlane()
                p.SetOrigin([c + rng.uniform(-8, 8) for c in centre])
                n = np.array([rng.gauss(0, 1) for _ in range(3)])
                p.SetNormal(*(n / (np.linalg.norm(n) + 1e-9)))
                self.clip.AddItem(p)
            if self.clip.GetNumberOfItems():
                m.SetClippingPlanes(self.clip)
            else:
                m.RemoveAllClippingPlanes()
        elif what == "window":
            self.win.SetSize(*rng.choice(WINDOWS))
        elif what == "camera":
            self.place_camera(rng.random() < 0.4, rng.random() < 0.3)
        elif what == "budget":
            self.budget = rng.choice([0, 0, 0.5, 0.7])
            self.resident = rng.random() < 0.5
            self.apply_budget()
        elif what == "termination":
            m.SetEarlyRayTermination(rng.random() < 0.5)
        elif what == "skip":
            m.SetSkipEmptySpace(rng.random() < 0.5)
        elif what == "reuse":
            m.SetReuseBackSamples(rng.random() < 0.5)
        elif what == "mask":
            kind = rng.choice([None, "binary", "labels", "labels"])
            if kind and self.blend != VM.COMPOSITE_BLEND:
                self.blend = VM.COMPOSITE_BLEND  # (where masks apply without a message)
                m.SetBlendMode(self.blend)
            self.set_mask(kind)
        else:
            raise ValueError(what)

    CHANGES = ["input", "property", "functions", "shade", "lights", "blend",
               "classification", "sampling", "cropping", "clipping", "window", "camera",
               "budget", "termination", "skip", "reuse", "mask"]

    def set_mask(self, kind):
        """No mask, a binary one or a label map (labels 0-3 on a coarse random grid of the
        input's size) with random functions for labels 1 and 2 on the current property."""
        m, rng = self.mapper, self.rng
        self.mask_kind = kind
        if kind is None:
            m.SetMaskInput(None)
            return
        nx, ny, nz = self.input.GetDimensions()
        cells = np.array([rng.randint(0, 3) for _ in range(27)]).reshape(3, 3, 3)
        z, y, x = np.mgrid[0:nz, 0:ny, 0:nx]
        values = cells[(3 * z) // nz, (3 * y) // ny, (3 * x) // nx].astype(np.uint8)
        if kind == "binary":
            values = (values > 0).astype(np.uint8) * 255
        mask = vtk.vtkImageData()
        mask.CopyStructure(self.input)
        mask.GetPointData().SetScalars(numpy_support.numpy_to_vtk(values.ravel(), deep=1))
        self.mask = mask
        m.SetMaskInput(mask)
        if kind == "binary":
            m.SetMaskTypeToBinary()
            return
        m.SetMaskTypeToLabelMap()
        m.SetMaskBlendFactor(rng.choice([1.0, 1.0, 0.6]))
        prop = self.volume.GetProperty()
        lo, hi = self.range
        for label in (1, 2):
            if rng.random() < 0.7:
                c = vtk.vtkColorTransferFunction()
                c.AddRGBPoint(lo, rng.random(), rng.random(), rng.random())
                c.AddRGBPoint(hi, rng.random(), rng.random(), rng.random())
                prop.SetLabelColor(label, c)
                o = vtk.vtkPiecewiseFunction()
                o.AddPoint(lo, 0.0)
                o.AddPoint(lo + rng.uniform(0.2, 0.8) * (hi - lo), rng.uniform(0.05, 1.0))
                o.AddPoint(hi, rng.uniform(0.0, 1.0))
                prop.SetLabelScalarOpacity(label, o)
            if rng.random() < 0.5:
                g = vtk.vtkPiecewiseFunction()
                g.AddPoint(0.0, rng.uniform(0.0, 0.5))
                g.AddPoint(rng.uniform(0.05, 0.25) * (hi - lo), 1.0)
                prop.SetLabelGradientOpacity(label, g)

    def place_camera(self, parallel, inside):
        cam = self.ren.GetActiveCamera()
        cam.SetParallelProjection(parallel)
        self.ren.ResetCamera()
        cam.Azimuth(self.rng.uniform(-180, 180))
        cam.Elevation(self.rng.uniform(-60, 60))
        cam.OrthogonalizeViewUp()
        if inside:
            c = self.input.GetCenter()
            d = np.array(cam.GetDirectionOfProjection())
            cam.SetPosition(*(np.array(c) - 3.0 * d))
            cam.SetFocalPoint(*(np.array(c) + 10.0 * d))
        self.ren.ResetCameraClippingRange()

    def canonical(self):
        """Every setting to its canonical value; returns the frame (uint8 RGB)."""
        m = self.mapper
        m.SetInputData(self.canon_input)
        self.volume.SetProperty(self.canon_prop)
        m.SetBlendMode(VM.COMPOSITE_BLEND)
        m.SetClassificationMode(PRE)
        m.SetSampleDistance(0.0)
        m.SetSamplesPerSlab(0)
        m.SetCropping(True)
        m.SetCroppingRegionFlags(int(vtk.VTK_CROP_CROSS))
        m.SetCroppingRegionPlanes(8, 30, 6, 32, 10, 28)
        self.clip.RemoveAllItems()
        p = vtk.vtkPlane()
        p.SetOrigin(20, 20, 20)
        p.SetNormal(0.3, -0.4, 0.866)
        self.clip.AddItem(p)
        m.SetClippingPlanes(self.clip)
        m.SetMaximumGraphicsMemory(0)
        m.SetMaxMemoryInBytes(0)
        m.SetMaskInput(None)
        self.mask_kind = None
        m.SetEarlyRayTermination(False)  # (its rest follows the frames before)
        m.SetSkipEmptySpace(True)
        m.SetReuseBackSamples(True)
        for light in self.lights:
            self.ren.RemoveLight(light)
        self.lights = []
        self.ren.RemoveAllLights()
        self.ren.SetAutomaticLightCreation(True)
        self.win.SetSize(*CANONICAL_SIZE)
        cam = self.ren.GetActiveCamera()
        cam.SetParallelProjection(False)
        cam.SetFocalPoint(19.5, 19.5, 19.5)
        cam.SetPosition(19.5 + 60, 19.5 - 90, 19.5 + 70)
        cam.SetViewUp(0, 0, 1)
        cam.SetViewAngle(30)
        self.ren.ResetCameraClippingRange()
        self.win.Render()
        frame = self.pixels()
        # Back to the random state: a new input and property.
        self.new_input()
        self.new_property()
        return frame

    def pixels(self):
        w, h = self.win.GetSize()
        arr = vtk.vtkUnsignedCharArray()
        self.win.GetPixelData(0, 0, w - 1, h - 1, 0, arr, 0)
        return numpy_support.vtk_to_numpy(arr).reshape(h, w, 3).copy()

    def reports(self):
        m = self.mapper
        return {"volume": m.GetVolumeTextureMemorySize(), "tables": m.GetTableTextureMemorySize(),
                "gradient": m.GetGradientTextureMemorySize(),
                "other": m.GetOtherGraphicsMemorySize(), "resident": m.GetLastResidentMemory()}

    def report_bounds(self):
        """The most each memory report may say, from the largest input and window: a
        brick has at least 8 voxel intervals per cut axis and at most 16 ghost texels,
        at most 3 times its voxels per axis; 4 bytes a texel (float), 6 a gradient
        texel; at most 8 cached tables of N^2 RGBA floats, each with its front table;
        16 + 8 + 4 bytes a pixel of target, 8 of depth copy, and the vertex buffer; a mask
        (a byte a texel, its bricks' ghosts included), its label tables (at most 4 cached sets of 3 layers of N^2 RGBA
        floats, each a front table) and their gradient opacities (3 rows of 1024 floats)."""
        n = self.mapper.GetPreIntegrationTable().GetEffectiveTableSize()
        texels = 27 * self.largest_voxels
        return {"volume": 4 * texels, "tables": 8 * 2 * 16 * n * n, "gradient": 6 * texels,
                "other": 36 * self.largest_pixels + (64 << 20) + texels +
                4 * 3 * 16 * n * n + 3 * 4096, "resident": 10 * texels}


def psnr(a, b):
    mse = np.mean((a.astype(np.float64) - b.astype(np.float64)) ** 2)
    return float("inf") if mse == 0 else 10.0 * np.log10(255.0 ** 2 / mse)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--frames", type=int, default=300)
    parser.add_argument("--warmup", type=int, default=100,
                        help="frames before the memory baseline")
    parser.add_argument("--every", type=int, default=50, help="canonical frame every K frames")
    parser.add_argument("--seed", type=int, default=19)
    parser.add_argument("--growth", type=float, default=60.0,
                        help="MB the resident memory may grow after the warm-up")
    parser.add_argument("--json", help="write the measurements to this file")
    parser.add_argument("--verbose", action="store_true", help="print each frame's changes")
    args = parser.parse_args(argv)

    messages = Messages()
    soak = Soak(args.seed)
    m = soak.mapper
    soak.win.SetSize(*CANONICAL_SIZE)
    soak.place_camera(False, False)
    failures = []
    first = None
    canon_psnr = []
    samples = []  # (frame, VmRSS MB)
    peaks = dict.fromkeys(soak.reports(), 0)
    programs_peak = 0
    has_programs = hasattr(m, "GetNumberOfShaderPrograms")
    baseline = None
    masked = {"binary": 0, "labels": 0, "bricks": 0}
    t0 = time.time()
    for frame in range(1, args.frames + 1):
        changes = soak.rng.sample(Soak.CHANGES, soak.rng.randint(1, 4))
        for what in changes:
            soak.change(what)
        if args.verbose:
            print("frame %d: %s" % (frame, " ".join(changes)), flush=True)
        soak.win.Render()
        if soak.mask_kind:
            masked[soak.mask_kind] += 1
            masked["bricks"] += m.GetNumberOfVolumeBricks() > 1
        text = messages.take()
        if text:
            failures.append("frame %d: VTK said: %s" % (frame, text[:400]))
        for k, v in soak.reports().items():
            peaks[k] = max(peaks[k], v)
        if has_programs:
            programs_peak = max(programs_peak, m.GetNumberOfShaderPrograms())
        if frame % args.every == 0:
            image = soak.canonical()
            if first is None:
                first = image
            else:
                canon_psnr.append(psnr(first, image))
            text = messages.take()
            if text:
                failures.append("frame %d (canonical): VTK said: %s" % (frame, text[:400]))
        if frame == args.warmup:
            baseline = rss_mb()
        if frame % 10 == 0:
            samples.append((frame, rss_mb()))
        if frame % 100 == 0:
            print("frame %d: VmRSS %.1f MB, %.1f s" % (frame, rss_mb(), time.time() - t0),
                  flush=True)
    elapsed = time.time() - t0
    after = [r for f, r in samples if f > args.warmup]
    growth = (max(after) - baseline) if after and baseline is not None else 0.0
    slope = 0.0
    pts = [(f, r) for f, r in samples if f > args.warmup]
    if len(pts) >= 2:
        slope = float(np.polyfit([f for f, _ in pts], [r for _, r in pts], 1)[0])

    bounds = soak.report_bounds()

    def check(what, ok):
        print(("ok    " if ok else "FAIL  ") + what)
        if not ok:
            failures.append(what)

    print("%d frames in %.1f s (%.1f ms a frame); VmRSS at frame %d: %.1f MB, at the end "
          "%.1f MB, most after the warm-up %.1f MB; slope %.3f MB/frame"
          % (args.frames, elapsed, 1000 * elapsed / args.frames, args.warmup,
             baseline or 0, rss_mb(), max(after) if after else 0, slope))
    check("VmRSS growth after the warm-up %.1f MB < %.1f MB" % (growth, args.growth),
          growth < args.growth)
    for k, v in peaks.items():
        check("memory report %s: peak %d <= bound %d bytes" % (k, v, bounds[k]), v <= bounds[k])
    check("canonical frames identical to the first (PSNR >= %.0f dB): %s"
          % (CANONICAL_PSNR, ", ".join("%.1f" % p for p in canon_psnr)),
          len(canon_psnr) >= 1 and all(p >= CANONICAL_PSNR for p in canon_psnr))
    check("no OpenGL error (%d)" % m.GetGLErrorCount(), m.GetGLErrorCount() == 0)
    check("masks exercised: %d frames with a binary mask, %d with a label map, %d of them "
          "in bricks" % (masked["binary"], masked["labels"], masked["bricks"]),
          masked["binary"] > 0 and masked["labels"] > 0 and masked["bricks"] > 0 or
          args.frames < 100)
    if has_programs:
        check("shader programs: peak %d <= %d" % (programs_peak, m.GetMaximumShaderPrograms()),
              0 < programs_peak <= m.GetMaximumShaderPrograms())
    compiles = m.GetShaderProgramCompileCount() if has_programs else -1
    print("VTK messages: %d; slab programs compiled: %d" % (len(messages.messages), compiles))
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"frames": args.frames, "warmup": args.warmup, "seed": args.seed,
                       "seconds": elapsed, "baseline_mb": baseline, "growth_mb": growth,
                       "slope_mb_per_frame": slope, "samples": samples, "peaks": peaks,
                       "programs_peak": programs_peak, "compiles": compiles,
                       "rss_end_mb": rss_mb(), "canonical_psnr": canon_psnr,
                       "failures": failures}, f, indent=1)
    for f in failures:
        print("FAILURE: " + f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
