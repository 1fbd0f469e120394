"""The demo (Examples/Python/demo.py, `make demo`) at a small size.

Runs demo.run() and checks: the PNG exists and is three panels side by side (each
panel's pixels in the PNG are exactly the frame that was measured, under a label
strip), the labels name the modes, the printed lines give ms/frame and PSNR, the numbers
are sane and pre-integrated beats post-classification against the reference. Then
the --table option (the pre-integration table picture) through demo.main().
"""
import os
import sys

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "Examples", "Python"))
import demo  # noqa: E402

SIZE, N = 96, 64


def read_png(path):
    r = vtk.vtkPNGReader()
    r.SetFileName(path)
    r.Update()
    img = r.GetOutput()
    w, h, _ = img.GetDimensions()
    c = img.GetNumberOfScalarComponents()
    return vtk_to_numpy(img.GetPointData().GetScalars()).reshape(h, w, c)[::-1]


def main():
    temp = os.environ.get("PREINTEGRATION_TEMP_DIR", ".")
    os.makedirs(temp, exist_ok=True)
    out = os.path.join(temp, "TestDemo.png")
    if os.path.exists(out):
        os.remove(out)
    lines = []
    res = demo.run(out, size=SIZE, n=N, frames=3, warmup=1, log=lines.append)
    print("\n".join(lines))
    failures = []

    def check(ok, what):
        if not ok:
            failures.append(what)

    check(os.path.exists(out), "no PNG written")
    pic = read_png(out)
    panels = ("post-classification", "pre-integrated", "reference")
    w, h = res["size"]
    check(pic.shape[2] == 3, "RGB PNG")
    check(pic.shape[1] == 3 * w + 2 * demo.GAP, "width is three panels: %r" % (pic.shape,))
    check(len(res["positions"]) == 3, "three panel positions")
    for name, (x, y) in zip(panels, res["positions"]):
        check(pic.shape[0] == y + h, "height is the label strip + one panel")
        check(np.array_equal(pic[y:y + h, x:x + w], res["images"][name]),
              "the %s panel is the measured frame" % name)
        check(pic[:y, x:x + w].max() > 200, "the %s panel has a label" % name)
        check(res["images"][name].max() > 50, "the %s frame shows the volume" % name)
    check(not np.array_equal(res["images"]["post-classification"], res["images"]["pre-integrated"]),
          "the two modes differ")
    check([lab[0] for lab in res["labels"]] == list(panels), "labels: %r" % res["labels"])
    text = "\n".join(lines)
    check(text.count("ms/frame") == 2 and text.count("PSNR") == 2,
          "ms/frame and PSNR printed for both modes")
    for name in panels[:2]:
        check(0 < res["ms"][name] < 60000, "%s ms/frame %r" % (name, res["ms"][name]))
        check(10 < res["psnr"][name] < 100, "%s PSNR %r" % (name, res["psnr"][name]))
        check(res["slices"][name] >= N - 1, "one slice per voxel (%d slices)" % res["slices"][name])
    pre, post = res["psnr"]["pre-integrated"], res["psnr"]["post-classification"]
    check(pre > post, "pre-integrated %.2f dB > post-classification %.2f dB" % (pre, post))
    print("PSNR pre-integrated %.2f dB, post-classification %.2f dB; %s" % (pre, post, out))

    table = os.path.join(temp, "TestDemoTable.png")
    if os.path.exists(table):
        os.remove(table)
    demo.main(["--table", "--output", table])
    check(os.path.exists(table) and read_png(table).shape[:2] == (256, 256),
          "--table writes the 256x256 table picture")
    if failures:
        sys.exit("FAILED: " + "; ".join(failures))
    print("ok")


if __name__ == "__main__":
    main()
