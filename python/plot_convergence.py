#!/usr/bin/env python3
"""Log-log plot of a convergence study written by `particula convergence`.

    python3 plot_convergence.py convergence.csv convergence.png
"""
import sys

import numpy as np

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    if len(sys.argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    src, out = sys.argv[1], sys.argv[2]
    with open(src) as f:
        names = f.readline().strip().split(",")
    data = np.atleast_2d(np.genfromtxt(src, delimiter=",", skip_header=1))
    col = {n: data[:, i] for i, n in enumerate(names)}
    count = col["count"]
    series = [n for n in names if n.endswith(("_L1", "_L2", "_Linf"))]
    fig, ax = plt.subplots(figsize=(6.5, 5))
    markers = {"L1": "o", "L2": "s", "Linf": "^"}
    for name in series:
        err = col[name]
        if not np.all(np.isfinite(err)) or np.any(err <= 0):
            continue
        norm = name.rsplit("_", 1)[1]
        order = col.get(name + "_order")
        last = order[-1] if order is not None and np.isfinite(order[-1]) else float("nan")
        ax.loglog(count, err, "-" + markers[norm], label=f"{name}  (order {last:.2f})")
    # Reference slopes through the first point of the first series.
    if series:
        e0 = col[series[0]][0]
        for p, ls in ((1, ":"), (2, "--"), (4, "-.")):
            ax.loglog(count, e0 * (count / count[0]) ** (-p), "k" + ls, lw=0.8, alpha=0.6,
                      label=f"slope -{p}")
    ax.set_xlabel("particles.count")
    ax.set_ylabel("error at the final time")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print(out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
