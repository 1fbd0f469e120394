"""ParaView side of TestPVGUI: run by the paraview GUI (paraview --script=pv_gui.py) with
PV_GUI_CONFIG naming pv_render.py's config (and PV_GUI_DIR this directory: the GUI runs
the script without __file__). Renders it in the GUI's own view (picking
"Pre-integrated Volume" as a user would in the Representation list), then writes
<output>-gui.json (what the GUI's display and view hold) and returns to the event loop,
so that the window shows the result; TestPVGUI grabs the screen and closes it.
"""
import json
import os
import sys

sys.path.insert(0, os.environ["PV_GUI_DIR"])
import pv_render  # noqa: E402

from paraview import simple as S  # noqa: E402

with open(os.environ["PV_GUI_CONFIG"]) as f:
    cfg = json.load(f)
results = pv_render.run(cfg)
view = S.GetActiveView()
display = S.GetDisplayProperties(S.GetActiveSource(), view)
results["gui_view_class"] = view.GetXMLName()
results["gui_representation"] = display.GetProperty("Representation").GetElement(0)
S.Render(view)
# Written whole, then renamed: the test waits for the name.
with open(cfg["output"] + "-gui.json.part", "w") as f:
    json.dump(results, f, indent=1)
os.replace(cfg["output"] + "-gui.json.part", cfg["output"] + "-gui.json")
