#!/usr/bin/env python3
"""Sod's shock tube in PySPH and in particula on the same set-up, side by side.

PySPH's example pysph.examples.gas_dynamics.sod_shocktube: x in [-0.5, 0.5], x0 = 0, gamma 1.4,
(rho, p) = (1, 1) | (0.125, 0.1), 640 | 80 equal-mass particles, t = 0.15.  particula runs its
`sod` case with time.end = 0.15 (the same particle numbers).  Both are scored the same way here:
L1 = mean over particles of |rho_i - rho_exact(x_i)| against Toro's exact solution, and the wall
time of the whole run (start-up included).

Usage: python3 python/compare_pysph.py [--particula build/release/particula] [--scheme mpm]
PySPH is optional (Debian: apt-get install python3-pysph); without it only particula runs.
"""
import argparse
import glob
import math
import os
import subprocess
import sys
import tempfile
import time

import numpy as np


def riemann_exact(x, t, left=(1.0, 0.0, 1.0), right=(0.125, 0.0, 0.1), gamma=1.4, x0=0.0):
    """Toro's exact solution (ch. 4) sampled at x; returns rho."""
    g = gamma
    rl, ul, pl = left
    rr, ur, pr = right
    cl, cr = math.sqrt(g * pl / rl), math.sqrt(g * pr / rr)

    def f(p, rk, pk, ck):
        if p > pk:
            a, b = 2 / ((g + 1) * rk), (g - 1) / (g + 1) * pk
            q = math.sqrt(a / (p + b))
            return (p - pk) * q, q * (1 - 0.5 * (p - pk) / (b + p))
        return (2 * ck / (g - 1) * ((p / pk) ** ((g - 1) / (2 * g)) - 1),
                1 / (rk * ck) * (p / pk) ** (-(g + 1) / (2 * g)))

    p = max(1e-10, 0.5 * (pl + pr) - 0.125 * (ur - ul) * (rl + rr) * (cl + cr))
    for _ in range(100):
        fl, dl = f(p, rl, pl, cl)
        fr, dr = f(p, rr, pr, cr)
        pn = max(1e-14, p - (fl + fr + ur - ul) / (dl + dr))
        done = 2 * abs(pn - p) / (pn + p) < 1e-14
        p = pn
        if done:
            break
    fl, _ = f(p, rl, pl, cl)
    fr, _ = f(p, rr, pr, cr)
    us = 0.5 * (ul + ur) + 0.5 * (fr - fl)
    G = (g - 1) / (g + 1)
    out = np.empty_like(x)
    for i, xi in enumerate((x - x0) / t):
        if xi <= us:
            if p > pl:
                sl = ul - cl * math.sqrt((g + 1) / (2 * g) * p / pl + (g - 1) / (2 * g))
                out[i] = rl if xi < sl else rl * (p / pl + G) / (G * p / pl + 1)
            else:
                csl = cl * (p / pl) ** ((g - 1) / (2 * g))
                if xi < ul - cl:
                    out[i] = rl
                elif xi > us - csl:
                    out[i] = rl * (p / pl) ** (1 / g)
                else:
                    out[i] = rl * (2 / (g + 1) + (g - 1) / ((g + 1) * cl) * (ul - xi)) ** (2 / (g - 1))
        else:
            if p > pr:
                sr = ur + cr * math.sqrt((g + 1) / (2 * g) * p / pr + (g - 1) / (2 * g))
                out[i] = rr if xi > sr else rr * (p / pr + G) / (G * p / pr + 1)
            else:
                csr = cr * (p / pr) ** ((g - 1) / (2 * g))
                if xi > ur + cr:
                    out[i] = rr
                elif xi < us + csr:
                    out[i] = rr * (p / pr) ** (1 / g)
                else:
                    out[i] = rr * (2 / (g + 1) - (g - 1) / ((g + 1) * cr) * (ur - xi)) ** (2 / (g - 1))
    return out


def l1(x, rho, t):
    return float(np.mean(np.abs(rho - riemann_exact(x, t))))


def run_particula(exe, t_end, threads):
    out = tempfile.mkdtemp(prefix="particula_sod_")
    env = dict(os.environ, OMP_NUM_THREADS=str(threads))
    cmd = [exe, "run", "sod", "--set", f"time.end={t_end}", "--set", f"output.times=[{t_end}]",
           "--output", out]
    t0 = time.perf_counter()
    subprocess.run(cmd, check=True, env=env, stdout=subprocess.DEVNULL)
    wall = time.perf_counter() - t0
    last = sorted(glob.glob(os.path.join(out, "snapshot_*.csv")))[-1]
    data = np.genfromtxt(last, delimiter=",", names=True)
    return l1(data["x"], data["rho"], t_end), wall, len(data)


def run_pysph(scheme, t_end, threads):
    try:
        import pysph  # noqa: F401
    except ImportError:
        return None
    out = tempfile.mkdtemp(prefix="pysph_sod_")
    base = [sys.executable, "-m", "pysph.examples.gas_dynamics.sod_shocktube", "--scheme", scheme,
            "--pfreq", "1000000000"]
    if threads > 1:
        base.append("--openmp")
    env = dict(os.environ, OMP_NUM_THREADS=str(threads))
    # PySPH generates and compiles its loops on first use: do that outside the timing.
    subprocess.run(base + ["--tf", "0.0002", "-d", out + "_warm"], env=env,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    cmd = base + ["--tf", str(t_end), "-d", out]
    t0 = time.perf_counter()
    res = subprocess.run(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    wall = time.perf_counter() - t0
    if res.returncode != 0:
        print(res.stdout[-2000:])
        return None
    from pysph.solver.utils import load, get_files
    files = get_files(out)
    data = load(files[-1])
    fluid = data["arrays"]["fluid"]
    t = data["solver_data"]["t"]
    return l1(fluid.x, fluid.rho, t), wall, len(fluid.x)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--particula", default="build/release/particula")
    ap.add_argument("--scheme", default="mpm", help="PySPH scheme (mpm is its grad-h scheme)")
    ap.add_argument("--tf", type=float, default=0.15)
    ap.add_argument("--threads", type=int, default=1)
    args = ap.parse_args()
    rows = []
    pe, pw, pn = run_particula(args.particula, args.tf, args.threads)
    rows.append(("particula sph (gradh)", pn, pe, pw))
    py = run_pysph(args.scheme, args.tf, args.threads)
    if py is None:
        print("PySPH not available (apt-get install python3-pysph); particula only")
    else:
        rows.append((f"PySPH {args.scheme}", py[2], py[0], py[1]))
    print(f"{'code':24s} {'particles':>9s} {'L1(rho)':>11s} {'wall [s]':>9s}")
    for name, n, e, w in rows:
        print(f"{name:24s} {n:9d} {e:11.4e} {w:9.2f}")
    if len(rows) == 2:
        print(f"speed-up particula / PySPH: {rows[1][3] / rows[0][3]:.1f}x")


if __name__ == "__main__":
    main()
