"""ParaView side of paraview_scale.py: times "Pre-integrated Volume" frames in pvbatch.

    pv-run [mpirun -np N] pvbatch pv_scale_render.py CONFIG.json

Config: pv_render.py's keys (volume, array, ctf, opacity, size, output) plus frames.
Times, on rank 0 (Render is collective, so this is the composited frame; each frame is
Render() and a one-pixel read-back): reading the volume (UpdatePipeline), the first frame (delivery, bricks and texture upload, table),
then `frames` frames of a camera turning 1 degree a frame; then one screenshot from the
start camera for the image comparison. Writes <output>.png and <output>.json.
"""
import json
import os
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                                "ParaView", "Testing"))
import pv_bench  # noqa: E402

from paraview import simple as S  # noqa: E402
from paraview import servermanager as sm  # noqa: E402


def main(cfg):
    t0 = time.perf_counter()
    src = S.XMLImageDataReader(FileName=[cfg["volume"]])
    src.UpdatePipeline()
    t_read = time.perf_counter() - t0
    view, display, cam, frame = pv_bench.show(src, cfg, "Pre-integrated Volume")

    t_first = frame()
    frames = []
    for i in range(cfg["frames"]):
        cam.Azimuth(1.0)
        frames.append(frame())
    cam.Azimuth(-1.0 * cfg["frames"])
    S.SaveScreenshot(cfg["output"] + ".png", view, ImageResolution=cfg["size"],
                     TransparentBackground=0)
    display.UpdatePropertyInformation()
    out = dict(read_s=t_read, first_s=t_first, frames_s=frames,
               ranks=sm.ActiveConnection.GetNumberOfDataPartitions(),
               slices_rank0=display.GetProperty("PreIntegrationLastNumberOfSlices")[0])
    with open(cfg["output"] + ".json", "w") as f:
        json.dump(out, f, indent=1)


if __name__ == "__main__":
    with open(sys.argv[1]) as f:
        main(json.load(f))
