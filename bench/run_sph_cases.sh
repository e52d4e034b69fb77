#!/bin/sh
# Whole-run benchmark of the SPH cases: wall time, steps and particle updates per second for each
# built-in SPH case, on 1 and 2 threads, as CSV on stdout.
#   bench/run_sph_cases.sh [build/release/particula] [case ...]
set -eu
exe=${1:-build/release/particula}
[ $# -gt 0 ] && shift
cases=${*:-"sod sod_3d sedov_2d noh_2d gresho_2d"}
out=$(mktemp -d)
echo "case,threads,particles,steps,wall_s,updates_per_s"
for c in $cases; do
  for t in 1 2; do
    dir="$out/$c-$t"
    OMP_NUM_THREADS=$t "$exe" run "$c" --output "$dir" > /dev/null 2>&1
    python3 - "$dir/run.json" "$c" "$t" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
n, steps, wall = r["particles"], r["steps"], r["wall_time_s"]
print(f"{sys.argv[2]},{sys.argv[3]},{n},{steps},{wall:.3f},{n * steps / wall:.4g}")
PY
  done
done
rm -rf "$out"
