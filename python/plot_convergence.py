#!/usr/bin/env python3
"""Log-log plot of a convergence study written by `particula convergence`.

    python3 plot_convergence.py convergence.csv convergence.png

Every error series against the particle count, with reference slopes; the observed order of
each doubling is written beside the L1 series.  Errors below the round-off floor (1e-13: a few
hundred units of double round-off on a solution of size one) lie in a shaded band, and an
order between two such errors is marked "round-off" rather than given as a number: it
measures rounding, not the method.
"""
import sys

import numpy as np

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROUND_OFF = 1e-13


def order_text(err_a, err_b, order):
    """The label of one doubling's order."""
    if max(err_a, err_b) < ROUND_OFF:
        return "round-off"
    return f"{order:.2f}" if np.isfinite(order) else ""


def annotate_orders(ax, count, err, order, color):
    """The order of each doubling, at the middle of its segment."""
    for k in range(1, len(count)):
        text = order_text(err[k - 1], err[k], order[k] if order is not None else np.nan)
        if not text:
            continue
        x = np.sqrt(count[k - 1] * count[k])
        y = np.sqrt(max(err[k - 1], 1e-300) * max(err[k], 1e-300))
        ax.annotate(text, (x, y), textcoords="offset points", xytext=(0, 6), ha="center",
                    fontsize=7, color=color)


def legend_label(name, err, order):
    if err[-1] < ROUND_OFF and (len(err) < 2 or err[-2] < ROUND_OFF):
        return f"{name}  (at round-off)"
    last = order[-1] if order is not None and np.isfinite(order[-1]) else float("nan")
    return f"{name}  (order {last:.2f})"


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
    fig, ax = plt.subplots(figsize=(8.5, 5))
    markers = {"L1": "o", "L2": "s", "Linf": "^"}
    drawn, smallest = [], np.inf
    for name in series:
        err = col[name]
        if not np.all(np.isfinite(err)) or np.any(err <= 0):
            continue
        norm = name.rsplit("_", 1)[1]
        order = col.get(name + "_order")
        line, = ax.loglog(count, err, "-" + markers[norm], label=legend_label(name, err, order))
        if norm == "L1":
            annotate_orders(ax, count, err, order, line.get_color())
        drawn.append(name)
        smallest = min(smallest, err.min())
    # Reference slopes through the first point of the first series above round-off.
    above = [n for n in drawn if col[n][0] >= ROUND_OFF]
    if above:
        e0 = col[above[0]][0]
        for p, ls in ((1, ":"), (2, "--"), (4, "-.")):
            ax.loglog(count, e0 * (count / count[0]) ** (-p), "k" + ls, lw=0.8, alpha=0.6,
                      label=f"slope -{p}")
    bottom = min(smallest / 3, ROUND_OFF / 10) if drawn else ROUND_OFF / 10
    if drawn and smallest < 1e3 * ROUND_OFF:
        ax.axhspan(bottom, ROUND_OFF, color="0.5", alpha=0.15, lw=0,
                   label=f"round-off (< {ROUND_OFF:g})")
        ax.set_ylim(bottom=bottom)
    ax.set_xlabel("particles.count")
    ax.set_ylabel("error at the final time")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print(out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
