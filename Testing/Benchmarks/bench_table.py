"""Table build time of vtkPreIntegrationTable (PreIntegrationTableBenchmark)."""
import pathlib
import statistics
import subprocess

TITLE = "Table build"
TARGETS = {256: 5.0, 1024: 60.0}  # Exact, ms, on the project's 2-core machine
SIZES = (256, 1024, 4096)


def run(args):
    exe = pathlib.Path(args.build) / "bin" / "PreIntegrationTableBenchmark"
    if not exe.exists():
        raise RuntimeError("%s not built (make build)" % exe)
    cmd = [str(exe), "--sizes", ",".join(map(str, SIZES)), "--runs", str(max(10, args.runs)),
           "--max-brute-force", "1024"]
    out = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout
    rows = {}
    for line in out.splitlines()[1:]:
        f = line.split("\t")
        if len(f) >= 6 and f[3] != "skipped":
            rows[(f[0], int(f[1]))] = (int(f[2]), float(f[3]), float(f[4]), float(f[5]))
    lines = [
        "## %s" % TITLE,
        "",
        "%s." % args.machine,
        "",
        "`%s` (median of the runs, min..max in brackets; every run re-executes the filter: "
        "sampling, integration, output allocation). Transfer function: a ramp with two "
        "opacity spikes, non-zero almost everywhere; d = 1, scalar range [0, 255]." %
        " ".join(["Testing/Benchmarks/run.py --only table"]),
        "",
        "| N | Exact ms | IntegralFunctions ms | BruteForce ms | Exact / BruteForce |",
        "| ---: | ---: | ---: | ---: | ---: |",
    ]
    noisy = []
    for n in SIZES:
        cells = []
        for method in ("Exact", "IntegralFunctions", "BruteForce"):
            r = rows.get((method, n))
            if r is None:
                cells.append("skipped (O(N^3): minutes)")
                continue
            runs, median, lo, hi = r
            cells.append("%.3g (%.3g..%.3g, %d runs)" % (median, lo, hi, runs))
            if hi > 2.0 * lo and median > 1.5 * lo:
                noisy.append("%s N=%d" % (method, n))
        e, b = rows.get(("Exact", n)), rows.get(("BruteForce", n))
        ratio = "%.2g" % (e[1] / b[1]) if e and b else "-"
        lines.append("| %d | %s | %s |" % (n, " | ".join(cells), ratio))
    lines.append("")
    for n, target in TARGETS.items():
        e = rows.get(("Exact", n))
        if e:
            lines.append("- Exact %d²: %.3g ms, target ≤ %g ms: %s." % (
                n, e[1], target, "met" if e[1] <= target else "**missed**"))
    if noisy:
        lines.append("- Noisy (max > 2 min): %s; rerun on a quieter machine." % ", ".join(noisy))
    return "\n".join(lines)
