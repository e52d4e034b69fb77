#!/usr/bin/env python3
"""Plot bench_conservation_law results: wall time against L1 error per case and method, and the
time each method needs to reach a given error (log-log interpolation between measured runs).

    bench_conservation_law --benchmark_format=json > cl.json
    python3 bench/plot_conservation_law.py cl.json -o conservation_law.png
"""
import argparse
import json
import math
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def load(path):
    with open(path) as f:
        data = json.load(f)
    runs = defaultdict(list)
    for b in data["benchmarks"]:
        case, method, _ = b["name"].split("/", 2)
        ms = b["real_time"] * {"ms": 1.0, "us": 1e-3, "ns": 1e-6, "s": 1e3}[b["time_unit"]]
        runs[(case, method)].append((int(b["N"]), ms / 1e3, b.get("L1", float("nan"))))
    for k in runs:
        runs[k].sort()
    return runs


def time_for_error(points, target):
    """Seconds to reach L1 = target, interpolating log(time) against log(error); beyond the
    measured range the nearest two runs are extrapolated (flagged)."""
    pts = [(e, t) for _, t, e in points if math.isfinite(e) and e > 0]
    if len(pts) < 2:
        return float("nan"), False
    for (e0, t0), (e1, t1) in zip(pts, pts[1:]):
        if (e0 - target) * (e1 - target) <= 0 and e0 != e1:
            s = (math.log(target) - math.log(e0)) / (math.log(e1) - math.log(e0))
            return math.exp(math.log(t0) + s * (math.log(t1) - math.log(t0))), False
    (e0, t0), (e1, t1) = (pts[0], pts[1]) if target > pts[0][0] else (pts[-2], pts[-1])
    if e0 == e1:
        return float("nan"), True
    s = (math.log(target) - math.log(e0)) / (math.log(e1) - math.log(e0))
    return math.exp(math.log(t0) + s * (math.log(t1) - math.log(t0))), True


def growth(points):
    """Exponent p of time ~ N^p from the two largest runs."""
    if len(points) < 2:
        return float("nan")
    (n0, t0, _), (n1, t1, _) = points[-2], points[-1]
    return math.log(t1 / t0) / math.log(n1 / n0) if t0 > 0 and t1 > 0 else float("nan")


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("json")
    ap.add_argument("-o", "--output", default="conservation_law_bench.png")
    args = ap.parse_args()
    runs = load(args.json)
    cases = sorted({c for c, _ in runs})
    fig, axes = plt.subplots(1, len(cases), figsize=(6 * len(cases), 4.5), squeeze=False)
    for ax, case in zip(axes[0], cases):
        for (c, m), pts in sorted(runs.items()):
            if c != case:
                continue
            good = [(t, e) for _, t, e in pts if math.isfinite(e)]
            if good:
                ax.loglog([e for _, e in good], [t for t, _ in good], "o-", label=m)
        ax.set_xlabel("L1 error at the final time")
        ax.set_ylabel("wall time [s]")
        ax.set_title(case)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend()
    fig.tight_layout()
    fig.savefig(args.output, dpi=120)
    print(f"wrote {args.output}")

    print("| case | method | N | time [s] | L1 | time ~ N^p (last two) |")
    print("|---|---|---|---|---|---|")
    for (c, m), pts in sorted(runs.items()):
        for n, t, e in pts:
            print(f"| {c} | {m} | {n} | {t:.4g} | {e:.3e} | |")
        print(f"| {c} | {m} | | | | p = {growth(pts):.2f} |")
    print()
    print("| case | target L1 | method | time to reach it [s] | finite volume / method |")
    print("|---|---|---|---|---|")
    for case in cases:
        fv = runs.get((case, "finite_volume"), [])
        errs = [e for _, _, e in fv if math.isfinite(e)]
        if not errs:
            continue
        target = min(errs)  # the best error the finite-volume runs reached
        t_fv, _ = time_for_error(fv, target)
        for (c, m), pts in sorted(runs.items()):
            if c != case:
                continue
            t, extra = time_for_error(pts, target) if m != "finite_volume" else (t_fv, False)
            ratio = t_fv / t if math.isfinite(t) and t > 0 else float("nan")
            note = " (extrapolated)" if extra else ""
            print(f"| {case} | {target:.3e} | {m} | {t:.4g}{note} | {ratio:.3g} |")


if __name__ == "__main__":
    main()
