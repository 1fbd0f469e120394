"""Client-server: pvpython connected to `mpirun -np 2 pvserver` renders the serial image.

The phantom on its sharp transfer function, one camera. The server's two ranks each
read a piece; the client gets the composited image. Checks: the image equals the serial
pvbatch image to >= 50 dB (the bound of the parallel tests: the ranks' pieces meet
without seams) and is not blank; the server had two ranks and loaded the plugin by
itself (PV_PLUGIN_PATH, set by ParaView/pv-run; the script has no LoadPlugin).
"""
import os
import socket
import subprocess
import time

import pv_testing as T
from preintegration import reference as R

T.require_plugin()
out = T.temp_dir("ClientServer")

image = R.phantom_volume((64, 64, 64))
prop = R.phantom_sharp_property(image)
T.hot_corner(image)  # the ranks must reduce the range
vti = os.path.join(out, "volume.vti")
T.write_volume(image, vti)
cfg = dict(T.tf_config(prop), volume=vti, array=image.GetPointData().GetScalars().GetName(),
           size=[200, 200], cameras=[dict(azimuth=30, elevation=20, zoom=1.3)])
serial = T.render(cfg, out, "serial")

with socket.socket() as s:  # a free port (a race with other programs is unlikely)
    s.bind(("localhost", 0))
    port = s.getsockname()[1]
log_path = os.path.join(out, "pvserver.log")
log = open(log_path, "w")
env = dict(os.environ, PREINTEGRATION_PV_BUILD=T.pv_build())
env.pop("PYTHONPATH", None)
# Its own process group, so that it (mpirun, its ranks) can be stopped as one if the
# client fails; it exits by itself when the client disconnects.
server = subprocess.Popen([T.PV_RUN, "mpirun", "-np", "2", "pvserver", "--server-port=%d" % port],
                          stdout=log, stderr=subprocess.STDOUT, env=env, start_new_session=True)
try:
    deadline = time.time() + 120
    while "Accepting connection" not in open(log_path).read():
        if server.poll() is not None or time.time() > deadline:
            print(open(log_path).read()[-4000:])
            T.check(False, "pvserver accepts connections within 120 s")
        time.sleep(0.5)
    T.check(True, "pvserver accepts connections")
    cs = T.render(dict(cfg, server="cs://localhost:%d" % port), out, "client-server",
                  launcher=["pvpython", "--force-offscreen-rendering"])
    server.wait(timeout=60)
finally:
    if server.poll() is None:
        os.killpg(server.pid, 15)
        server.wait(timeout=30)
    log.close()
text = open(log_path).read()
print("pvserver: " + " | ".join(l for l in text.split("\n") if l.strip())[:600])
T.check(server.returncode == 0, "pvserver exited cleanly after the client left")
T.check(cs["server_ranks"] == 2, "the server had %s ranks" % cs["server_ranks"])
T.check(cs["cameras"][0]["representation"] == "Pre-integrated Volume",
        "the client-server display uses Pre-integrated Volume")
a = T.read_png(serial["cameras"][0]["png"])
b = T.read_png(cs["cameras"][0]["png"])
T.check(b.max() > 100, "the client-server image is not blank")
p = T.psnr(b, a)
print("client-server (2 server ranks) vs serial pvbatch: PSNR %.2f dB (%.1f s vs %.1f s)" % (
    p, cs["seconds"], serial["seconds"]))
T.check(p >= 50.0, "PSNR %.2f dB >= 50 dB" % p)
