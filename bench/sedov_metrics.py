#!/usr/bin/env python3
"""Relative energy change and density-peak radius of a Sedov 3D snapshot in SWIFT's layout
(particula's or SWIFT's), against the t = 0 snapshot: prints "energy_change,peak_radius".
The peak is that of the mean density in radial bins one lattice spacing wide, around the box
centre, the nearest periodic image counting.

    sedov_metrics.py INITIAL.h5 FINAL.h5
"""
import sys

import h5py
import numpy as np


def field(group, *names):
    for n in names:
        if n in group:
            return group[n][:]
    raise KeyError(names[0])


def energy_and_peak(path):
    with h5py.File(path, "r") as f:
        g = f["PartType0"]
        x = g["Coordinates"][:]
        v = g["Velocities"][:]
        m = g["Masses"][:]
        u = field(g, "InternalEnergies", "InternalEnergy")
        rho = field(g, "Densities", "Density")
        side = float(np.ravel(f["Header"].attrs["BoxSize"])[0])
    d = x - side / 2
    d -= side * np.round(d / side)
    r = np.sqrt((d**2).sum(axis=1))
    energy = float((m * (u + 0.5 * (v**2).sum(axis=1))).sum())
    dx = side / round(len(m) ** (1 / 3))
    bins = np.arange(0, side / 2 + dx, dx)
    which = np.digitize(r, bins)
    mean = [rho[which == k].mean() if (which == k).any() else 0 for k in range(1, len(bins))]
    k = int(np.argmax(mean))
    return energy, 0.5 * (bins[k] + bins[k + 1])


def main():
    e0, _ = energy_and_peak(sys.argv[1])
    e1, peak = energy_and_peak(sys.argv[2])
    print(f"{(e1 - e0) / e0:.3e},{peak:.4f}")


if __name__ == "__main__":
    main()
