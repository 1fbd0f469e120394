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
    sizes = (256,) if args.quick else SIZES
    cmd = [str(exe), "--sizes", ",".join(map(str, sizes)),
           "--runs", str(args.runs if args.quick else max(10, args.runs)),
           "--max-brute-force", "1024"]
    out = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout
    # Exact with the front-weighted table (ComputeFrontWeighted), printed as "Exact+Front".
    out += subprocess.run(cmd + ["--methods", "0", "--front-weighted", "1"],
                          capture_output=True, text=True, check=True).stdout
    rows = {}
    for line in out.splitlines()[1:]:
        f = line.split("\t")
        if len(f) >= 6 and f[0] != "method" and f[3] != "skipped":
            rows[(f[0], int(f[1]))] = (int(f[2]), float(f[3]), float(f[4]), float(f[5]),
                                       float(f[6]))
    lines = [
        "## %s" % TITLE,
        "",
        "%s." % args.machine,
        "",
        "`Testing/Benchmarks/run.py --only table`: wall-clock ms, median of the runs "
        "(min..max; CPU ms of all threads after the slash: a busy machine shows as wall > "
        "CPU / 2). Every run re-executes the filter: sampling, integration, output "
        "allocation. Transfer function: a ramp with two opacity spikes, non-zero almost "
        "everywhere; d = 1, scalar range [0, 255].",
        "",
        "| N | Exact ms | IntegralFunctions ms | BruteForce ms | Exact / BruteForce "
        "| Exact + front-weighted ms | front-weighted cost |",
        "| ---: | ---: | ---: | ---: | ---: | ---: | ---: |",
    ]
    noisy = []
    for n in sizes:
        cells = []
        for method in ("Exact", "IntegralFunctions", "BruteForce", "Exact+Front"):
            r = rows.get((method, n))
            if r is None:
                cells.append("skipped (O(N^3): minutes)")
                continue
            runs, median, lo, hi, cpu = r
            cells.append("%.3g (%.3g..%.3g) / %.3g, %d runs" % (median, lo, hi, cpu, runs))
            if hi > 2.0 * lo and median > 1.5 * lo:
                noisy.append("%s N=%d" % (method, n))
        e, b = rows.get(("Exact", n)), rows.get(("BruteForce", n))
        ratio = "%.2g" % (e[1] / b[1]) if e and b else "-"
        f = rows.get(("Exact+Front", n))
        cost = "%.2g×" % (f[1] / e[1]) if e and f else "-"
        lines.append("| %d | %s | %s | %s | %s |"
                     % (n, " | ".join(cells[:3]), ratio, cells[3], cost))
    lines.append("")
    for n, target in TARGETS.items():
        e = rows.get(("Exact", n))
        if e:
            lines.append("- Exact %d²: %.3g ms, target ≤ %g ms: %s." % (
                n, e[1], target, "met" if e[1] <= target else "**missed**"))
    lines += [
        "- What limits Exact (perf, N = 1024): ~78 % in the kernel: per (bin interval, slab "
        "length) one closed-form sub-slab (an expm1, ~7 %, and a few multiply-adds per "
        "colour-depth part) plus the block prefix/suffix composites; the interval model and "
        "the transfer-function sampling are ~3 %. The entries are written by groups of 8 "
        "slab lengths so that stores are contiguous (scattered diagonal stores cost 30 % "
        "before). At N = 4096 the 256 MB output adds page faults (~4 %).",
        "- IntegralFunctions is bound by one expm1 and three divisions per entry; BruteForce "
        "composites every sampled piece (16 per bin) of every entry: O(N^3 x 16).",
    ]
    if noisy:
        lines.append("- Noisy (max > 2 min): %s; rerun on a quieter machine." % ", ".join(noisy))
    return "\n".join(lines)
