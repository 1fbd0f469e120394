"""GUI smoke test: the paraview GUI, under Xvfb, draws "Pre-integrated Volume".

paraview --script=pv_gui.py (through ParaView/pv-run, so the plugin loads by itself)
opens the phantom, picks the representation and renders in the GUI's view. Checks: the
GUI's display uses it, the view's screenshot is not blank (its centre is lit, its corner
is the background), and a grab of the whole screen (the GUI window: pipeline browser,
properties, the view) differs from a blank one. The screen grab is kept as
Temporary/ParaView/GUI/screen.png (docs/images/paraview-gui.png is one).
"""
import json
import os
import subprocess
import time

import numpy as np
from PIL import ImageGrab

import pv_testing as T
from preintegration import reference as R

T.require_plugin()
out = T.temp_dir("GUI")
T.check(bool(os.environ.get("DISPLAY")), "an X display (run under xvfb-run)")

image = R.phantom_volume((64, 64, 64))
prop = R.phantom_sharp_property(image)
vti = os.path.join(out, "volume.vti")
T.write_volume(image, vti)
prefix = os.path.join(out, "gui")
cfg = dict(T.tf_config(prop), volume=vti, array=image.GetPointData().GetScalars().GetName(),
           size=[400, 400], cameras=[dict(azimuth=30, elevation=20, zoom=1.3)], gui=True,
           output=prefix)
cfg_path = prefix + "-config.json"
with open(cfg_path, "w") as f:
    json.dump(cfg, f)

env = dict(os.environ, PREINTEGRATION_PV_BUILD=T.pv_build(), PV_GUI_CONFIG=cfg_path, PV_GUI_DIR=T.HERE)
env.pop("PYTHONPATH", None)
log_path = os.path.join(out, "paraview.log")
t0 = time.perf_counter()
with open(log_path, "w") as log:
    # --dr: no saved settings (a user's would change the layout); its own process group,
    # stopped here once the screen is grabbed.
    gui = subprocess.Popen([T.PV_RUN, "paraview", "--dr", "--script=" + os.path.join(T.HERE, "pv_gui.py")],
                           stdout=log, stderr=subprocess.STDOUT, env=env, start_new_session=True)
    try:
        deadline = time.time() + 180
        while not os.path.exists(prefix + "-gui.json"):
            text = open(log_path).read()
            if gui.poll() is not None or time.time() > deadline or "Traceback" in text:
                time.sleep(1.0)
                print(open(log_path).read()[-4000:])
                T.check(False, "the GUI ran the script (within 180 s)")
            time.sleep(0.5)
        T.check(True, "the GUI ran the script")
        time.sleep(3.0)  # the event loop repaints the window after the script
        screen = np.asarray(ImageGrab.grab(xdisplay=os.environ["DISPLAY"]).convert("RGB"))
    finally:
        if gui.poll() is None:
            os.killpg(gui.pid, 15)
            gui.wait(timeout=30)
print("GUI: %.1f s" % (time.perf_counter() - t0))
with open(prefix + "-gui.json") as f:
    res = json.load(f)
T.check(res["gui_representation"] == "Pre-integrated Volume",
        "the GUI's display uses %s" % res["gui_representation"])
shot = T.read_png(res["cameras"][0]["png"])
h, w, _ = shot.shape
centre = shot[h // 3: 2 * h // 3, w // 3: 2 * w // 3]
print("view screenshot %dx%d: centre mean %.1f max %d, corner max %d" % (
    w, h, centre.mean(), centre.max(), shot[:8, :8].max()))
T.check(centre.max() > 100 and centre.mean() > 10, "the view's centre shows the volume")
T.check(shot[:8, :8].max() < 10, "the view's corner is the black background")
R.save_png(screen, os.path.join(out, "screen.png"))
levels = len(np.unique(screen.reshape(-1, 3)[::7], axis=0))
print("screen grab %dx%d: %d distinct colours" % (screen.shape[1], screen.shape[0], levels))
T.check(screen.std() > 10 and levels > 50, "the screen shows a window, not a blank screen")
