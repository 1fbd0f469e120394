"""The demo (Examples/Python/demo.py, `make demo`) at a small size.

Runs demo.run() and checks: the PNG exists and is two aligned rows (unshaded, then
shaded) of three panels side by side (each panel's pixels in the PNG are exactly the
frame that was measured, under a label strip), the six labels name the panels, the
printed lines give ms/frame and PSNR for both modes in both rows, the numbers are sane,
pre-integrated beats post-classification against its row's reference in both rows, and
the shaded frames differ from the unshaded ones (the lighting is visible). Then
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
    panels = demo.PANELS
    w, h = res["size"]
    check(pic.shape[2] == 3, "RGB PNG")
    check(pic.shape[1] == 3 * w + 2 * demo.GAP, "width is three panels: %r" % (pic.shape,))
    check(len(res["positions"]) == 6, "six panel positions")
    row1_y, row2_y = res["positions"][0][1], res["positions"][3][1]
    check(pic.shape[0] == row2_y + h, "height is two rows of label strip + panel")
    check(row2_y > row1_y + h, "the shaded row is below the unshaded one")
    for i, (name, (x, y)) in enumerate(zip(panels, res["positions"])):
        check(x == (i % 3) * (w + demo.GAP), "the %s panel is in column %d" % (name, i % 3))
        check(y == (row1_y if i < 3 else row2_y), "the rows are aligned (%s)" % name)
        check(np.array_equal(pic[y:y + h, x:x + w], res["images"][name]),
              "the %s panel is the measured frame" % name)
        top = 0 if i < 3 else row1_y + h
        check(pic[top:y, x:x + w].max() > 200, "the %s panel has a label" % name)
        check(res["images"][name].max() > 50, "the %s frame shows the volume" % name)
    for suffix in ("", demo.SHADED):
        check(not np.array_equal(res["images"]["post-classification" + suffix],
                                 res["images"]["pre-integrated" + suffix]),
              "the two modes differ%s" % suffix)
    for name in panels[:3]:
        diff = np.abs(res["images"][name].astype(int)
                      - res["images"][name + demo.SHADED].astype(int)).mean()
        check(diff > 2.0, "lighting visible: %s shaded differs from unshaded by %.2f/255 "
              "on average" % (name, diff))
    check([lab[0] for lab in res["labels"]] == list(panels), "labels: %r" % res["labels"])
    text = "\n".join(lines)
    check(text.count("ms/frame") == 4 and text.count("PSNR") == 4,
          "ms/frame and PSNR printed for both modes in both rows")
    for name in panels[:2] + panels[3:5]:
        check(0 < res["ms"][name] < 60000, "%s ms/frame %r" % (name, res["ms"][name]))
        check(10 < res["psnr"][name] < 100, "%s PSNR %r" % (name, res["psnr"][name]))
        check(res["slices"][name] >= N - 1, "one slice per voxel (%d slices)" % res["slices"][name])
    for suffix in ("", demo.SHADED):
        pre = res["psnr"]["pre-integrated" + suffix]
        post = res["psnr"]["post-classification" + suffix]
        check(pre > post, "pre-integrated%s %.2f dB > post-classification%s %.2f dB" % (
            suffix, pre, suffix, post))
        print("PSNR%s: pre-integrated %.2f dB, post-classification %.2f dB" % (
            suffix, pre, post))
    print(out)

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
