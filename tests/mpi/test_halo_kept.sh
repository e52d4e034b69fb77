#!/usr/bin/env bash
# Between rebuilds a distributed run keeps its halo and refreshes it in place: in a 2D run on
# two ranks some steps send exactly the refresh (positions and velocities, 32 bytes, then what
# the force loop reads, 64 bytes: 96 bytes a halo particle) and no particle migrates, and some
# steps are rebuilds (the halo chosen again, 48 + 64 bytes a halo particle, and migration).
# test_halo_kept.sh PARTICULA
set -uo pipefail
particula=$1
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../cli/check.sh"
export OMP_NUM_THREADS=1
python=/usr/bin/python3
[[ -x $python ]] || python=python3
check "kelvin_helmholtz_2d on 2 ranks runs" \
  mpirun --oversubscribe -np 2 "$particula" run kelvin_helmholtz_2d --output "$tmp/run" --threads 1 \
  --set particles.count=24 --set time.end=0.02 --set "output.times=[0.02]" \
  --set output.diagnostics_every=1 --set output.csv=false
count_steps() { # kind -> steps of that kind
  "$python" - "$tmp/run/diagnostics.csv" "$1" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))[1:]
kind = sys.argv[2]
count = 0
for r in rows:
    halo = round(float(r["halo_fraction"]) * float(r["particles"]))
    sent, migrated = float(r["bytes_sent"]), float(r["migrated"])
    if kind == "refresh" and halo > 0 and sent == 96 * halo and migrated == 0:
        count += 1
    if kind == "rebuild" and sent > 96 * halo and migrated > 0:
        count += 1
print(count)
PY
}
refreshes=$(count_steps refresh)
rebuilds=$(count_steps rebuild)
check "steps that only refresh the halo ($refreshes)" test "$refreshes" -ge 3
check "steps that rebuild with migration ($rebuilds)" test "$rebuilds" -ge 1
finish
