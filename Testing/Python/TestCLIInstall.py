"""`make install` puts preint-render into <prefix>/bin and it runs from there, through a
symbolic link too, without PYTHONPATH: it finds <prefix>/lib/python3/dist-packages (the
preint_render and preintegration packages) relative to itself.
Arguments: CMAKE_COMMAND BUILD_DIR."""
import os
import shutil
import subprocess
import sys

import numpy as np
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOImage import vtkMetaImageWriter
from vtkmodules.util.numpy_support import numpy_to_vtk


def check(condition, message):
    if not condition:
        sys.exit("FAIL: " + message)


cmake, build = sys.argv[1], sys.argv[2]
work = os.path.join(os.environ.get("PREINTEGRATION_TEMP_DIR", os.getcwd()), "CLIInstall")
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
prefix = os.path.join(work, "prefix")
done = subprocess.run([cmake, "--install", build, "--prefix", prefix], capture_output=True,
                      text=True)
check(done.returncode == 0, "cmake --install failed:\n%s%s" % (done.stdout, done.stderr))
cli = os.path.join(prefix, "bin", "preint-render")
check(os.access(cli, os.X_OK), "not installed (or not executable): " + cli)
with open(cli) as f:
    shebang = f.readline().strip()
check(shebang.startswith("#!/") and os.access(shebang[2:], os.X_OK), "shebang " + shebang)

env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
link = os.path.join(work, "elsewhere", "preint-render")
os.makedirs(os.path.dirname(link))
os.symlink(cli, link)
packages = os.path.realpath(os.path.join(prefix, "lib", "python3", "dist-packages"))
for launcher in (cli, link):
    done = subprocess.run([launcher, "--version"], capture_output=True, text=True, env=env,
                          cwd="/")
    check(done.returncode == 0, "%s --version failed:\n%s%s" % (launcher, done.stdout,
                                                                done.stderr))
    lines = done.stdout.splitlines()
    check(len(lines) == 3 and lines[0].startswith("preint-render "), done.stdout)
    for line in lines[1:]:
        where = line.split(": ", 1)[1]
        check(os.path.realpath(where.split(" (")[0]).startswith(packages),
              "%s uses a package outside the prefix: %s" % (launcher, line))

# A render with the installed command.
v = np.zeros((16, 20, 24), np.uint8)
v[4:12, 5:15, 6:18] = 200
image = vtkImageData()
image.SetDimensions(24, 20, 16)
image.GetPointData().SetScalars(numpy_to_vtk(v.ravel(), deep=True))
writer = vtkMetaImageWriter()
writer.SetInputData(image)
writer.SetFileName(os.path.join(work, "box.mha"))
writer.Write()
out = os.path.join(work, "box.png")
done = subprocess.run([link, os.path.join(work, "box.mha"), "-o", out, "--size", "48x40",
                       "--frames", "1"], capture_output=True, text=True, env=env, cwd=work)
check(done.returncode == 0 and os.path.isfile(out), "the installed preint-render failed:\n%s%s"
      % (done.stdout, done.stderr))
print(done.stdout)
print("ok")
