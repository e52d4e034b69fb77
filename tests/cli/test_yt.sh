#!/usr/bin/env bash
# A 3D SPH snapshot opens in yt (Debian's python3-yt, SWIFT frontend) with the particles in
# their place: the blast of a small Sedov run is at the centre of yt's domain.
set -u
particula=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
python=/usr/bin/python3
[[ -x $python ]] || python=python3
"$particula" run sedov_3d --set particles.count=12 --set time.end=0.005 --set 'output.times=[0.005]' \
  --output "$tmp/run" >"$tmp/log" 2>&1 || { cat "$tmp/log"; echo "0 passed, 1 failed"; exit 1; }
if "$python" - "$tmp/run/snapshot_0001.h5" <<'PY'
import sys
import numpy as np
import yt
yt.set_log_level(40)
ds = yt.load(sys.argv[1])
assert type(ds).__name__ == "SwiftDataset", type(ds)
assert ds.dimensionality == 3
ad = ds.all_data()
pos = ad[("PartType0", "Coordinates")].d
width = ds.domain_width.d
assert np.all(pos >= 0) and np.all(pos <= width), "particles outside yt's domain"
e = ad[("PartType0", "InternalEnergies")].d
hot = pos[np.argmax(e)]
assert np.linalg.norm(hot - 0.5 * width) < 0.2 * width[0], f"blast at {hot}, not at the centre"
assert abs(ad[("PartType0", "Mass")].d.sum() - 1.0) < 1e-12
print("yt reads the snapshot:", ds, ad[("gas", "density")].d.max())
PY
then echo "1 passed, 0 failed"; else echo "0 passed, 1 failed"; exit 1; fi
