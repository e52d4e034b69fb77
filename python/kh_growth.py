#!/usr/bin/env python3
"""Growth of the seeded Kelvin-Helmholtz mode in a particula run directory.

    python3 kh_growth.py RUN_DIR [RUN_DIR ...] [--csv OUT.csv] [--plot OUT.png] [--maps OUT.png]

For every snapshot_NNNN.h5 (SWIFT layout: PartType0/Coordinates relative to Header/BoxOrigin,
Velocities, Densities, Masses) prints the time, the mode amplitude of v_y and the width of the
density step.

Mode amplitude: McNally, Lyra & Passy, ApJS 201 (2012) 18, eqs. (10)-(13), for interfaces at
y = 1/4 and 3/4 of the box and the seeded wavelength lambda = Lx/2 (k = 4 pi / Lx):
    s = sum v_y V sin(k x) w,  c = sum v_y V cos(k x) w,  d = sum V w,
    w = exp(-k |y - 1/4|) for y < 1/2,  exp(-k |(1 - y) - 1/4|) otherwise,
    M = 2 sqrt((s/d)^2 + (c/d)^2),
with V = m/rho the particle volume and x, y in units of the box side.

Density-step width: the area of the particles whose density lies between 10% and 90% of the
jump (rho_out + 0.1 drho < rho < rho_out + 0.9 drho) divided by the length of the two flat
interfaces (2 Lx).  For a sharp step resolved by the kernel it is about one kernel radius; once
the interfaces roll up it also grows with their length, so compare it before the roll-up.

Linear theory (Chandrasekhar 1961, incompressible limit): omega = k dv sqrt(rho1 rho2)/(rho1+rho2).
"""
import argparse
import glob
import math
import os
import re
import sys

import numpy as np

try:
    import h5py
except ImportError:
    sys.exit("kh_growth.py needs h5py (use /usr/bin/python3)")


def read(path):
    with h5py.File(path, "r") as f:
        head = f["Header"].attrs
        time = float(np.ravel(head["Time"])[0])
        box = np.array(head["BoxSize"], dtype=float).ravel()
        lo = np.array(head["BoxOrigin"], dtype=float).ravel() if "BoxOrigin" in head else np.zeros(3)
        g = f["PartType0"]
        x = np.array(g["Coordinates"], dtype=float)
        v = np.array(g["Velocities"], dtype=float)
        rho = np.array(g["Densities"], dtype=float)
        m = np.array(g["Masses"], dtype=float)
    if box.size == 1:
        box = np.repeat(box, 3)
    # Coordinates relative to the box origin, in units of the box side.
    X = (x[:, 0] - lo[0]) / box[0]
    Y = (x[:, 1] - lo[1]) / box[1]
    return time, X % 1.0, Y % 1.0, v[:, 1], rho, m, box


def amplitude(X, Y, vy, V):
    k = 4 * math.pi
    w = np.where(Y < 0.5, np.exp(-k * np.abs(Y - 0.25)), np.exp(-k * np.abs((1 - Y) - 0.25)))
    s = np.sum(vy * V * np.sin(k * X) * w)
    c = np.sum(vy * V * np.cos(k * X) * w)
    d = np.sum(V * w)
    return 2 * math.sqrt((s / d) ** 2 + (c / d) ** 2)


def band_width(rho, V, box, rho_out, rho_in):
    drho = rho_in - rho_out
    mid = (rho > rho_out + 0.1 * drho) & (rho < rho_out + 0.9 * drho)
    return float(np.sum(V[mid])) / (2 * box[0]) if box[0] > 0 else float("nan")


def analyse(run):
    files = sorted(glob.glob(os.path.join(run, "snapshot_*.h5")),
                   key=lambda p: int(re.findall(r"snapshot_(\d+)", os.path.basename(p))[0]))
    if not files:
        sys.exit(f"no snapshot_*.h5 in {run}")
    rows = []
    rho_out = rho_in = None
    for p in files:
        t, X, Y, vy, rho, m, box = read(p)
        V = m / rho
        if rho_out is None:
            # Densities of the two states from the first snapshot (far from the interfaces).
            far = (np.abs(Y - 0.5) > 0.4)
            inner = (np.abs(Y - 0.5) < 0.1)
            rho_out = float(np.median(rho[far]))
            rho_in = float(np.median(rho[inner]))
        rows.append((t, amplitude(X, Y, vy, V), band_width(rho, V, box, rho_out, rho_in)))
    return rows, rho_out, rho_in


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--csv", help="write time,amplitude,width of the (first) run here")
    ap.add_argument("--plot", help="plot the amplitude of every run against time")
    ap.add_argument("--dv", type=float, default=1.0, help="velocity jump (default 1)")
    ap.add_argument("--maps", help="density maps of every run (one row each) at --map-times")
    ap.add_argument("--map-times", default="0.5,1,1.5,2", help="times of the maps (nearest output)")
    ap.add_argument("--theory-from", type=float, default=0.1,
                    help="start the linear-theory lines at this output time (default 0.1)")
    ap.add_argument("--layer-factor", type=float, default=0.0,
                    help="also draw growth at this fraction of omega (e.g. 0.63: Rayleigh's "
                         "linear shear layer one kernel radius thick at 64 per side)")
    args = ap.parse_args()
    results = []
    for run in args.runs:
        rows, rho_out, rho_in = analyse(run)
        k = 4 * math.pi
        omega = k * args.dv * math.sqrt(rho_out * rho_in) / (rho_out + rho_in)
        print(f"# {run}: rho {rho_out:.3f} | {rho_in:.3f}, linear growth rate omega = {omega:.3f}"
              f" (e-folding time {1 / omega:.3f})")
        print(f"{'t':>6} {'M_vy':>10} {'width':>8}")
        for t, a, wdt in rows:
            print(f"{t:6.3f} {a:10.4e} {wdt:8.4f}")
        results.append((run, rows, omega))
    if args.csv:
        with open(args.csv, "w") as f:
            f.write("t,amplitude,width\n")
            for t, a, wdt in results[0][1]:
                f.write(f"{t:.6g},{a:.6g},{wdt:.6g}\n")
    if args.plot:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(figsize=(6, 4))
        for run, rows, omega in results:
            t = np.array([r[0] for r in rows])
            a = np.array([r[1] for r in rows])
            ax.semilogy(t, a, "o-", ms=3, label=os.path.basename(os.path.normpath(run)))
        run, rows, omega = results[0]
        # From --theory-from on (the seed is not the eigenmode: M first drops).
        start = next((r for r in rows if r[0] >= args.theory_from - 1e-9), rows[0])
        t0, a0 = start[0], start[1]
        tt = np.linspace(t0, t0 + math.log(10) / omega, 20)
        ax.semilogy(tt, a0 * np.exp(omega * (tt - t0)), "k--", lw=1,
                    label=rf"vortex sheet $e^{{\omega t}}$, $\omega$ = {omega:.2f}")
        if args.layer_factor > 0:
            f = args.layer_factor
            tt = np.linspace(t0, t0 + math.log(10) / (f * omega), 20)
            ax.semilogy(tt, a0 * np.exp(f * omega * (tt - t0)), "k:", lw=1,
                        label=rf"shear layer, {f:.2f} $\omega$")
        ax.set_xlabel("t")
        ax.set_ylabel(r"mode amplitude of $v_y$")
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(args.plot, dpi=120)
    if args.maps:
        density_maps(args.runs, [float(t) for t in args.map_times.split(",")], args.maps)


def density_maps(runs, times, out):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axs = plt.subplots(len(runs), len(times), figsize=(2.2 * len(times), 2.3 * len(runs)),
                            squeeze=False)
    for r, run in enumerate(runs):
        files = glob.glob(os.path.join(run, "snapshot_*.h5"))
        stamped = []
        for p in files:
            with h5py.File(p, "r") as f:
                stamped.append((float(np.ravel(f["Header"].attrs["Time"])[0]), p))
        for c, want in enumerate(times):
            t, p = min(stamped, key=lambda tp: abs(tp[0] - want))
            _, X, Y, _, rho, _, _ = read(p)
            ax = axs[r][c]
            # Markers that tile the panel whatever the resolution.
            ax.scatter(X, Y, c=rho, s=30000 / len(X), vmin=1, vmax=2, cmap="viridis",
                       linewidths=0)
            ax.set_aspect("equal")
            ax.set_xlim(0, 1)
            ax.set_ylim(0, 1)
            ax.set_xticks([])
            ax.set_yticks([])
            ax.set_title(f"{os.path.basename(os.path.normpath(run))}, t = {t:g}", fontsize=7)
    fig.tight_layout()
    fig.savefig(out, dpi=70)


if __name__ == "__main__":
    main()
