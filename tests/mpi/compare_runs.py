#!/usr/bin/env python3
"""Compares the last snapshot of a distributed run with the 1-rank run's, bit for bit.

compare_runs.py REFERENCE_DIR RUN_DIR [--momentum]: every particle dataset of the last
snapshot (particles in identifier order) must hold the same bytes, and the run directories the
same number of snapshots.  With --momentum, the total momentum of the last snapshot must equal
the first snapshot's to 1e-12 of sum m|v| (a periodic box: no wall pushes).
"""
import sys
from pathlib import Path

import h5py
import numpy as np


def snapshots(run):
    return sorted(Path(run).glob("snapshot_*.h5"))


def datasets(path):
    with h5py.File(path, "r") as f:
        return {name: np.asarray(f["PartType0"][name]) for name in f["PartType0"]
                if isinstance(f["PartType0"][name], h5py.Dataset)}


def main():
    ref, run = sys.argv[1], sys.argv[2]
    a, b = snapshots(ref), snapshots(run)
    if not a or len(a) != len(b):
        print(f"FAIL {run}: {len(b)} snapshots, the 1-rank run has {len(a)}")
        return 1
    da, db = datasets(a[-1]), datasets(b[-1])
    failures = 0
    if sorted(da) != sorted(db):
        print(f"FAIL datasets differ: {sorted(da)} vs {sorted(db)}")
        return 1
    for name in sorted(da):
        x, y = da[name], db[name]
        if x.shape != y.shape or x.tobytes() != y.tobytes():
            diff = np.max(np.abs(x.astype(float) - y.astype(float))) if x.shape == y.shape else None
            print(f"FAIL {name}: not bit-identical (largest difference {diff})")
            failures += 1
    if "--momentum" in sys.argv:
        first, last = datasets(b[0]), db
        p0 = (first["Masses"][:, None] * first["Velocities"]).sum(axis=0)
        p1 = (last["Masses"][:, None] * last["Velocities"]).sum(axis=0)
        scale = (last["Masses"] * np.linalg.norm(last["Velocities"], axis=1)).sum()
        drift = np.max(np.abs(p1 - p0)) / scale
        if not drift <= 1e-12:
            print(f"FAIL momentum drift {drift:.3e} of sum m|v|")
            failures += 1
        else:
            print(f"ok   momentum drift {drift:.3e} of sum m|v|")
    print(f"{'FAIL' if failures else 'ok  '} {run} against {ref}: {len(da)} datasets")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
