#!/usr/bin/env python3
"""ctest's smoke test of the benchmarks (label Benchmark): `run.py --quick` end to end.

Runs every benchmark on tiny synthetic scenes (build/bench/RESULTS-quick.md and
build/bench/bench-quality.png, never RESULTS.md) and checks that the report is whole:
each section present, the mapper table has its six scene rows and its shaded table
three (ours shaded pre and post, VTK's shaded GPU ray caster, the gradient texture's
memory), the quality sweep has its shaded scene, the early-ray-termination table its five transfer
functions, the first-frame table its three scenes, the bricks section its bricked large volume
(one row per brick, no OpenGL error) and three forced-brick scenes >= 55 dB from one
texture, and the samples-per-slab table its
three scenes with a PSNR spread under 2 dB (the same samples; up to 1.2 dB apart on these
tiny scenes, where the slices' lattice moves the samples by a fraction of a voxel, and
under 0.3 dB on the real ones), the plot is a fresh PNG,
and the quality sweep says what the product is for (pre-integrated well above
post-classification at one slice per voxel). Times are not judged: tiny scenes measure
overheads, not rendering.

usage: smoke_test.py BUILD_DIR
"""
import pathlib
import re
import subprocess
import sys
import time

HERE = pathlib.Path(__file__).resolve().parent


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def main():
    build = pathlib.Path(sys.argv[1]).resolve()
    t0 = time.time()
    proc = subprocess.run([sys.executable, str(HERE / "run.py"), "--quick", "--build", str(build)],
                          capture_output=True, text=True)
    print(proc.stdout[-6000:])
    if proc.returncode != 0:
        print(proc.stderr[-4000:])
        fail("run.py --quick exited with %d" % proc.returncode)
    report = (build / "bench" / "RESULTS-quick.md").read_text()
    for name in ("table", "mapper", "quality", "termination", "firstframe", "slabs", "bricks",
                 "multivolume"):
        if "<!-- BEGIN %s -->" % name not in report:
            fail("section %s missing" % name)
    def section(name):
        return report.split("<!-- BEGIN %s -->" % name, 1)[1].split("<!-- END %s -->" % name, 1)[0]

    rows = re.findall(r"^\| (?:32\^3|64x64x56|64x64x70) \| (?:sharp|smooth) \|", section("mapper"),
                      re.M)
    if len(rows) != 12:  # the d = 1 table and the defaults-vs-before table, 6 rows each
        fail("mapper tables: %d scene rows, expected 12" % len(rows))
    shaded = report.split("### Shaded, sharp TF", 1)
    if len(shaded) != 2:
        fail("mapper: shaded table missing")
    srows = re.findall(r"^\| (?:32\^3|64x64x56|64x64x70) \| [0-9.]+ \| [0-9.]+ \| [0-9.]+ \| "
                       r"[0-9.]+× \| [0-9.]+× \| [-+0-9]+ % \| [-+0-9]+ % \| ([0-9.]+) MB \|",
                       shaded[1], re.M)
    if len(srows) != 3:
        fail("mapper: %d shaded scene rows, expected 3" % len(srows))
    if not all(float(mb) > 0 for mb in srows):
        fail("mapper: a shaded row without a gradient texture (%s MB)" % ", ".join(srows))
    if not re.search(r"^### 32\^3 .*, shaded$", report, re.M):
        fail("quality: shaded scene missing")
    plot = build / "bench" / "bench-quality.png"
    if not plot.exists() or plot.stat().st_mtime < t0 or plot.read_bytes()[:8] != b"\x89PNG\r\n\x1a\n":
        fail("no fresh PNG plot at %s" % plot)

    def psnr_at_1(label):
        m = re.search(r"^\| %s \|(.*)$" % re.escape(label), report, re.M)
        header = re.search(r"^\| series \|(.*)$", report, re.M)
        if not m or not header:
            fail("quality row %r missing" % label)
        cols = [c.strip() for c in header.group(1).split("|")]
        cells = [c.strip() for c in m.group(1).split("|")]
        return float(cells[cols.index("×1")].split("/")[0])

    # Early ray termination: its five TF rows (on, off, ratio); the first frame: three scenes.
    trows = re.findall(r"^\| [^|]+ \| (?:opaque|transparent) \| [0-9.]+ \| [0-9.]+ \| [0-9.]+ \|",
                       report, re.M)
    if len(trows) != 5:
        fail("termination table: %d rows, expected 5" % len(trows))
    frows = re.findall(r"^\| (?:32\^3|64x64x56|64x64x70) \(\w[\w ]*\) \| [0-9]+ \|", report, re.M)
    if len(frows) != 3:
        fail("first-frame table: %d rows, expected 3" % len(frows))
    # Samples per slab: the three scenes, each at one sampling, nearly the same picture
    # (a k that drew wrong would be tens of dB off).
    spreads = re.findall(r"^\| (?:32\^3|64x64x56|64x64x70) \| sharp \| 1 \| .* \| ([0-9.]+) dB \|$",
                         section("slabs"), re.M)
    if len(spreads) != 3:
        fail("samples-per-slab table: %d rows, expected 3" % len(spreads))
    if not all(float(x) < 2.0 for x in spreads):
        fail("samples per slab: the same samples differ by %s dB" % ", ".join(spreads))
    # Volumes of any size: the large volume bricked (--quick: a 1 MiB budget) without OpenGL
    # error, a row per brick, and the three forced-brick scenes the same picture (>= 55 dB).
    big = re.findall(r"^\| [0-9]+ ms \| [0-9]+ ms \| ([0-9]+) \| [0-9.]+ MiB \| [0-9]+ \| "
                     r"(?:yes|no) \| (?:yes|no) \| ([0-9]+) \|", section("bricks"), re.M)
    if len(big) != 1 or int(big[0][0]) < 2 or int(big[0][1]) != 0:
        fail("bricks: the large volume's row %s (expected bricks >= 2, no OpenGL error)" % big)
    brows = re.findall(r"^\| [0-9]+ \| [0-9]+-[0-9]+ x ", section("bricks"), re.M)
    if len(brows) != int(big[0][0]):
        fail("bricks: %d brick rows for %s bricks" % (len(brows), big[0][0]))
    forced = re.findall(r"^\| (?:32\^3|64x64x56|64x64x70) \| [0-9]+ \| 8 \| .* \| "
                        r"(identical|[0-9.]+) \|$", section("bricks"), re.M)
    if len(forced) != 3 or not all(p == "identical" or float(p) >= 55.0 for p in forced):
        fail("bricks: forced-brick rows %s (expected 3, each >= 55 dB)" % forced)
    pre, post = psnr_at_1("ours pre-integrated (samples per slab automatic, the default)"), psnr_at_1("ours post-classification")
    print("quick sweep at 1 slice/voxel: pre-integrated %.2f dB, post-classification %.2f dB"
          % (pre, post))
    if not pre >= post + 6.0:
        fail("pre-integrated is not clearly better than post-classification")
    print("ok (%.0f s)" % (time.time() - t0))


if __name__ == "__main__":
    main()
