"""mpirun -np N pvbatch: the volume split across N ranks equals the serial image.

    TestPVParallel.py N

The phantom (XMLImageDataReader reads one piece per rank) with one hot corner voxel (only
one piece holds the maximum), two camera directions (so the ranks' visibility order
changes). Checks: PSNR >= 50 dB against the serial pvbatch
image for each camera; every rank logged the same table (range, size, slab length,
values hash) as the serial render; the ranks really drew different pieces.

The transfer function is the phantom's sharp one (narrow opacity spikes, which show any
seam). The views have FXAA off (pv_render.py): with ParaView's default (UseFXAA on) the
np 2 image differs from serial by 33.8 dB instead of 57.7 dB (docs/paraview.md).
"""
import os
import sys

import pv_testing as T
from preintegration import reference as R

T.require_plugin()
ranks = int(sys.argv[1])
out = T.temp_dir("Parallel-np%d" % ranks)

image = R.phantom_volume((64, 64, 64))
prop = R.phantom_sharp_property(image)
T.hot_corner(image)  # the ranks must reduce the range
vti = os.path.join(out, "volume.vti")
T.write_volume(image, vti)
cfg = dict(T.tf_config(prop), volume=vti, array=image.GetPointData().GetScalars().GetName(),
           size=[200, 200], cameras=[dict(azimuth=30, elevation=20, zoom=1.3),
                                     dict(azimuth=215, elevation=-25, zoom=1.3)])


def tables(directory):
    """{rank: last table line} from the representation's PREINTEGRATION_PV_TABLE_LOG."""
    found = {}
    for name in sorted(os.listdir(directory)):
        with open(os.path.join(directory, name)) as f:
            lines = f.read().split("\n")
        found[name] = [l for l in lines if l][-1].split(" extent ")
    return found


logs = {}
results = {}
for label, n in (("serial", None), ("np%d" % ranks, ranks)):
    logs[label] = os.path.join(out, "tables-" + label)
    os.makedirs(logs[label])
    results[label] = T.render(cfg, out, label, np_=n,
                              env={"PREINTEGRATION_PV_TABLE_LOG": logs[label]})
    print("%s: %.1f s" % (label, results[label]["seconds"]))

for i in range(len(cfg["cameras"])):
    serial = T.read_png(results["serial"]["cameras"][i]["png"])
    parallel = T.read_png(results["np%d" % ranks]["cameras"][i]["png"])
    T.check(serial.max() > 100, "camera %d: the serial image is not blank" % i)
    p = T.psnr(parallel, serial)
    print("camera %d: np%d vs serial PSNR %.2f dB" % (i, ranks, p))
    T.check(p >= 50.0, "camera %d: PSNR %.2f dB >= 50 dB" % (i, p))

serial_tables = tables(logs["serial"])
parallel_tables = tables(logs["np%d" % ranks])
T.check(len(serial_tables) == 1, "the serial render logged one rank")
T.check(len(parallel_tables) == ranks, "%d ranks logged their tables" % len(parallel_tables))
reference_table = list(serial_tables.values())[0][0]
print("serial table: " + reference_table)
T.check(reference_table.startswith("range 0 255 "),
        "the table spans the whole dataset's range, hot corner included")
for name, (table, extent) in parallel_tables.items():
    print("%s: %s, piece extent %s" % (name, table, extent))
    T.check(table == reference_table, "%s: the serial render's table" % name)
extents = set(e for _, e in parallel_tables.values())
whole = "0 63 0 63 0 63"
T.check(len(extents) == ranks and whole not in extents,
        "each rank drew its own piece, none the whole volume")
