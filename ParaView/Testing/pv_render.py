"""ParaView side of the ParaView tests: renders a volume as the JSON config says.

Runs in ParaView's Python (pvbatch, pvpython, paraview --script) through ParaView/pv-run,
never in the VTK 9.1 build's Python: the two VTKs cannot share a process, so the tests
exchange files (a .vti volume, this config, PNGs and JSON of what ParaView used).

    pv-run pvbatch pv_render.py CONFIG.json
    pv-run mpirun -np 2 pvbatch pv_render.py CONFIG.json
    pv-run pvpython pv_render.py CONFIG.json      (config "server": "cs://host:port")

Config keys: volume (.vti path), array, ctf ([x, r, g, b, ...]), opacity ([x, a, ...]),
unit_distance, representation, properties (set on the display), vector (optional:
{mode: "Magnitude" or "Component", component} of the colour map), size, cameras
([{azimuth, elevation, zoom}] from ParaView's reset camera), output (path prefix), server,
table (optional: {output, sample_distance} for the PreIntegration Table filter),
reader (optional: reader proxy properties, replacing the volume), gui (in the GUI: keep
the view's size).
Writes <output>-<i>.png and <output>-<i>.json per camera (the camera ParaView used and
the representation's information properties), and <output>-table.vti for the table.
"""
import json
import sys

from paraview import simple as S
from paraview import servermanager as sm


def _transfer_functions(cfg, array):
    lut = S.GetColorTransferFunction(array)
    pwf = S.GetOpacityTransferFunction(array)
    # The functions exactly as given: no rescale to the data, no discretisation, RGB
    # interpolation (ParaView's defaults are other).
    lut.AutomaticRescaleRangeMode = "Never"
    lut.Discretize = 0
    lut.ColorSpace = "RGB"
    lut.RGBPoints = cfg["ctf"]
    pts = []
    for i in range(0, len(cfg["opacity"]), 2):
        pts += [cfg["opacity"][i], cfg["opacity"][i + 1], 0.5, 0.0]
    pwf.Points = pts
    return lut, pwf


def _source(cfg):
    if "reader" in cfg:
        return S.ImagestackOpenImageIO(**cfg["reader"])
    return S.XMLImageDataReader(FileName=[cfg["volume"]])


def _camera_record(view, display):
    cam = view.GetActiveCamera()
    rec = {
        "position": list(cam.GetPosition()), "focal_point": list(cam.GetFocalPoint()),
        "view_up": list(cam.GetViewUp()), "view_angle": cam.GetViewAngle(),
        "parallel": bool(cam.GetParallelProjection()),
        "parallel_scale": cam.GetParallelScale(),
        "clipping_range": list(cam.GetClippingRange()),
        "size": list(view.ViewSize),
    }
    for name in ("PreIntegrationLastNumberOfSlices", "PreIntegrationEffectiveSampleDistance",
                 "PreIntegrationTableRange", "PreIntegrationNumberOfVolumeBricks",
                 "PreIntegrationLastNumberOfBrickUploads"):
        if display.GetProperty(name) is not None:
            display.UpdatePropertyInformation()
            rec[name] = list(display.GetProperty(name))
    rec["representation"] = display.GetProperty("Representation").GetElement(0)
    rec["available"] = list(display.GetProperty("Representation").Available)
    return rec


def _value(display, key):
    """The property's current value as plain Python data (str, number or list)."""
    v = getattr(display, key)
    data = v.GetData() if hasattr(v, "GetData") else v
    return list(data) if isinstance(data, (list, tuple)) else data


def _shot(cfg, view, display, c, png, same_as=None):
    """Renders from ParaView's reset camera turned by c (or exactly the camera of the
    record same_as); the PNG and what was used."""
    cam = view.GetActiveCamera()
    if same_as is None:
        view.ResetCamera(False)
        cam.Azimuth(c.get("azimuth", 0.0))
        cam.Elevation(c.get("elevation", 0.0))
        cam.OrthogonalizeViewUp()
        cam.Zoom(c.get("zoom", 1.0))
    else:  # (ResetCamera keeps the view angle, which Zoom changed: it would zoom again)
        cam.SetPosition(same_as["position"])
        cam.SetFocalPoint(same_as["focal_point"])
        cam.SetViewUp(same_as["view_up"])
        cam.SetViewAngle(same_as["view_angle"])
        cam.SetParallelScale(same_as["parallel_scale"])
    S.Render(view)
    S.SaveScreenshot(png, view, ImageResolution=cfg["size"], TransparentBackground=0)
    rec = _camera_record(view, display)
    rec["png"] = png
    return rec


def run(cfg):
    if cfg.get("server"):
        S.Connect(cfg["server"].split("//")[1].split(":")[0], int(cfg["server"].rsplit(":", 1)[1]))
    src = _source(cfg)
    array = cfg["array"]
    view = S.CreateView("RenderView") if cfg.get("new_view") else S.GetActiveViewOrCreate("RenderView")
    if not cfg.get("gui"):  # the GUI's view keeps its widget's size
        view.ViewSize = cfg["size"]
    view.OrientationAxesVisibility = 0
    view.UseFXAA = cfg.get("fxaa", 0)
    view.UseColorPaletteForBackground = 0
    view.Background = [0.0, 0.0, 0.0]
    display = S.Show(src, view)
    S.ColorBy(display, ("POINTS", array))
    lut, pwf = _transfer_functions(cfg, array)
    if "vector" in cfg:  # a multi-component array: the colour map's vector mode
        lut.VectorMode = cfg["vector"]["mode"]
        lut.VectorComponent = cfg["vector"].get("component", 0)
    display.SetRepresentationType(cfg.get("representation", "Pre-integrated Volume"))
    display.LookupTable = lut
    display.ScalarOpacityFunction = pwf
    display.ScalarOpacityUnitDistance = cfg.get("unit_distance", 1.0)
    for key, value in cfg.get("properties", {}).items():
        setattr(display, key, value)
    results = {}
    if "table" in cfg:
        t = cfg["table"]
        table = S.PreIntegrationTable(Input=src, LookupTable=lut, ScalarOpacityFunction=pwf,
                                      ScalarOpacityUnitDistance=cfg.get("unit_distance", 1.0),
                                      SampleDistance=t.get("sample_distance", 1.0))
        table.UpdatePipeline()
        info = table.GetDataInformation()
        results["table_points"] = info.GetNumberOfPoints()
        data = sm.Fetch(table)
        from vtkmodules.vtkIOXML import vtkXMLImageDataWriter
        w = vtkXMLImageDataWriter()
        w.SetFileName(t["output"])
        w.SetInputData(data)
        w.Write()
    src.UpdatePipeline()
    results["source_points"] = src.GetDataInformation().GetNumberOfPoints()
    results["server_ranks"] = sm.ActiveConnection.GetNumberOfDataPartitions()
    results["bounds"] = list(src.GetDataInformation().GetBounds())
    cameras = cfg.get("cameras", [])
    results["cameras"] = [_shot(cfg, view, display, c, "%s-%d.png" % (cfg["output"], i))
                          for i, c in enumerate(cameras)]
    # Variants: property changes rendered from the first camera (exactly), one at a time.
    results["variants"] = []
    for i, variant in enumerate(cfg.get("variants", [])):
        # (A copy of each value: getattr gives an enumeration property itself, which
        # would follow the change and restore nothing.)
        old = {k: _value(display, k) for k in variant}
        for key, value in variant.items():
            setattr(display, key, value)
        png = "%s-variant%d.png" % (cfg["output"], i)
        results["variants"].append(
            _shot(cfg, view, display, cameras[0], png, same_as=results["cameras"][0]))
        for key, value in old.items():
            setattr(display, key, value)
    with open(cfg["output"] + ".json", "w") as f:
        json.dump(results, f, indent=1)
    return results


if __name__ == "__main__":
    with open(sys.argv[1]) as f:
        run(json.load(f))
