"""ParaView side of paraview_timeseries.py: plays a time series in pvbatch with ParaView's
"Volume" and with "Pre-integrated Volume", interleaved.

    pv-run pvbatch pv_timeseries_render.py CONFIG.json

Config: pv_render.py's transfer-function keys (ctf, opacity) plus files (one .vti per
time step, a time series for XMLImageDataReader), array, size, rounds, output. Per
representation and round: steady frames (the same step drawn again: one per step),
then the steps in order, each read (UpdatePipeline at its time) and then drawn
(ViewTime, Render() and a one-pixel read-back, which waits for llvmpipe). Writes
<output>.json: per representation the frame times of each kind and the read times, and
a screenshot of the last step per representation (<output>-<n>.png).
"""
import json
import os
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                                "ParaView", "Testing"))
import pv_bench  # noqa: E402

from paraview import simple as S  # noqa: E402

REPRESENTATIONS = ["Volume", "Pre-integrated Volume"]


def main(cfg):
    src = S.XMLImageDataReader(FileName=cfg["files"])
    src.UpdatePipelineInformation()
    times = list(src.TimestepValues) or [0.0]
    src.UpdatePipeline(times[0])
    view, display, cam, frame = pv_bench.show(src, cfg)
    view.ViewTime = times[0]

    out = {r: {"steady": [], "step": [], "read": []} for r in REPRESENTATIONS}
    for rep in REPRESENTATIONS:  # warm both up: shaders, first upload
        display.SetRepresentationType(rep)
        frame()
        frame()
    for rnd in range(cfg["rounds"]):
        for rep in REPRESENTATIONS:
            display.SetRepresentationType(rep)
            res = out[rep]
            view.ViewTime = times[0]
            src.UpdatePipeline(times[0])
            frame()
            for _ in times:
                res["steady"].append(frame())
            for t in times[1:] + times[:1]:
                t0 = time.perf_counter()
                src.UpdatePipeline(t)
                res["read"].append(time.perf_counter() - t0)
                view.ViewTime = t
                res["step"].append(frame())
            if rnd == cfg["rounds"] - 1:
                S.SaveScreenshot("%s-%d.png" % (cfg["output"], REPRESENTATIONS.index(rep)), view,
                                 ImageResolution=cfg["size"], TransparentBackground=0)
    out["steps"] = len(times)
    with open(cfg["output"] + ".json", "w") as f:
        json.dump(out, f, indent=1)


if __name__ == "__main__":
    with open(sys.argv[1]) as f:
        main(json.load(f))
