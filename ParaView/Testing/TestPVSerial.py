"""pvbatch, serial: "Pre-integrated Volume" against the float64 reference (>= 40 dB).

    TestPVSerial.py phantom     the built-in CT-like phantom (64^3, 8-bit), sharp TF
    TestPVSerial.py ct          the real CT tooth.mha from $PREINTEGRATION_DATA_DIR or
                                <repo>/../shared/data (skipped, 77, without it)

The reference is the module's (preintegration.reference) fed the camera ParaView read
back. Also checks that the representation is listed beside "Volume", that the plugin's
properties reach the mapper (slice count, classification mode) and that the table covers
the data's range.
"""
import os
import sys

import vtk

import pv_testing as T
from preintegration import reference as R

T.require_plugin()
case = sys.argv[1] if len(sys.argv) > 1 else "phantom"
out = T.temp_dir("Serial-" + case)

if case == "ct":
    data_dir = os.environ.get("PREINTEGRATION_DATA_DIR") or os.path.join(
        T.REPO, "..", "shared", "data")
    source = os.path.join(data_dir, "tooth.mha")
    if not os.path.exists(source):
        T.skip("no real CT: %s is missing (set PREINTEGRATION_DATA_DIR to a directory "
               "holding tooth.mha)" % source)
    reader = vtk.vtkMetaImageReader()
    reader.SetFileName(source)
    reader.Update()
    image = vtk.vtkImageData()
    image.DeepCopy(reader.GetOutput())
    image.GetPointData().GetScalars().SetName("scalars")
    lo, hi = image.GetScalarRange()
    # Narrow spikes on the soft edge, the dentine and the enamel.
    prop = R.sharp_property([(lo + 0.25 * (hi - lo), 0.2, (0.9, 0.6, 0.4)),
                             (lo + 0.45 * (hi - lo), 0.5, (0.9, 0.9, 0.8)),
                             (lo + 0.75 * (hi - lo), 0.9, (1.0, 1.0, 1.0))],
                            2.0 * (hi - lo) / 255.0)
    size = [220, 220]
else:
    image = R.phantom_volume((64, 64, 64))
    prop = R.phantom_sharp_property(image)
    size = [200, 200]

# The volume texture's MiB (8-bit data is held as 16-bit).
volume_mib = image.GetNumberOfPoints() * 2 / 1048576.0
vti = os.path.join(out, "volume.vti")
T.write_volume(image, vti)
cfg = dict(T.tf_config(prop), volume=vti, array=image.GetPointData().GetScalars().GetName(),
           size=size, cameras=[dict(azimuth=30, elevation=20, zoom=1.3)],
           # Two samples per slab at the default two samples per voxel: one slice per
           # voxel (at one sample per voxel the module's own quality on sharp spikes is
           # ~40 dB, docs/quality.md; at two ~47 dB).
           properties=dict(PreIntegrationSamplesPerSlab=2),
           variants=[dict(PreIntegrationSampleDistance=2.0),
                     dict(PreIntegrationClassificationMode="Post-classification"),
                     # Bricks of at most a fifth of the volume, two of them resident.
                     dict(PreIntegrationMaximumGraphicsMemory=0.2 * volume_mib,
                          PreIntegrationMaxMemory=0.4 * volume_mib / 0.75)])
res = T.render(cfg, out, "serial")
cam = res["cameras"][0]
T.check("Pre-integrated Volume" in cam["available"] and "Volume" in cam["available"],
        "the representation is listed beside Volume")
T.check(cam["representation"] == "Pre-integrated Volume", "the display uses it")
slices = cam["PreIntegrationLastNumberOfSlices"][0]
T.check(slices > 50, "the mapper drew %d slices" % slices)
T.check(cam["PreIntegrationEffectiveSampleDistance"][0] == min(image.GetSpacing()) / 2,
        "two samples per voxel by default (d = %g)" % cam["PreIntegrationEffectiveSampleDistance"][0])
T.check(cam["PreIntegrationTableRange"] == list(image.GetScalarRange()),
        "the table covers the data's range %s" % cam["PreIntegrationTableRange"])

picture = T.read_png(cam["png"])
ref = T.reference(image, prop, cam)
R.save_png(ref, os.path.join(out, "reference.png"))
p = T.psnr(picture, ref)
print("PSNR pvbatch vs float64 reference: %.2f dB" % p)
T.check(p >= 40.0, "PSNR %.2f dB >= 40 dB" % p)

# The plugin's properties arrive: 4x the sample distance gives ~1/4 of the slices; the
# post-classification picture is another (and worse) one.
coarse, post, bricked = res["variants"]
n4 = coarse["PreIntegrationLastNumberOfSlices"][0]
# (Empty-space skipping slices only the visible part, whose depth is not the box's.)
T.check(slices / 5.0 < n4 < slices / 3.0,
        "SampleDistance 2 (slices 4 apart): %d slices, about a quarter of the default's %d"
        % (n4, slices))
p_post = T.psnr(T.read_png(post["png"]), ref)
print("PSNR post-classification vs reference: %.2f dB" % p_post)
T.check(p_post < p, "post-classification differs from pre-integration and is worse")

# The memory properties arrive: the volume in bricks (>= 5), streamed (uploads in the
# frame), the same picture as one texture (>= 55 dB: issue 12's bound for bricks).
bricks = bricked["PreIntegrationNumberOfVolumeBricks"][0]
uploads = bricked["PreIntegrationLastNumberOfBrickUploads"][0]
T.check(cam["PreIntegrationNumberOfVolumeBricks"][0] == 1, "one texture by default")
T.check(bricks >= 5, "a budget of a fifth of the volume: %d bricks" % bricks)
T.check(uploads > 0, "two bricks resident: %d brick uploads in the frame" % uploads)
p_bricks = T.psnr(T.read_png(bricked["png"]), picture)
print("PSNR streamed bricks vs one texture: %.2f dB" % p_bricks)
T.check(p_bricks >= 55.0, "streamed bricks %.2f dB >= 55 dB from one texture" % p_bricks)
