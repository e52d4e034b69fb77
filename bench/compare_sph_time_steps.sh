#!/bin/sh
# Time to solution of SPH cases with one global step against individual steps, side by side in
# one run on one thread: for each case, REPEATS rounds of (global, individual), alternating, so
# that the load of a shared machine falls on both alike.  CSV on stdout: one row per run (wall
# time from run.json, steps, relative energy change from diagnostics.csv), then per case and
# mode the median wall time and the ratio of the medians.
#   bench/compare_sph_time_steps.sh [build/release/particula] [repeats] [case[:KEY=VALUE,...] ...]
# KEY=VALUE pairs after a case apply to both modes; INDIVIDUAL_SETS (space-separated KEY=VALUE)
# to the individual runs only, e.g.
#   bench/compare_sph_time_steps.sh build/release/particula 3 sedov_3d sod_3d
#   INDIVIDUAL_SETS="sph.limiter=2" bench/compare_sph_time_steps.sh build/release/particula 1 \
#     sedov_3d:particles.count=48
set -eu
exe=${1:-build/release/particula}
repeats=${2:-3}
[ $# -gt 0 ] && shift
[ $# -gt 0 ] && shift
cases=${*:-"sedov_3d sod_3d"}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
echo "case,mode,round,particles,steps,wall_s,energy_change"
for spec in $cases; do
  c=${spec%%:*}
  sets=""
  if [ "$c" != "$spec" ]; then
    for kv in $(echo "${spec#*:}" | tr ',' ' '); do sets="$sets --set $kv"; done
  fi
  r=1
  while [ "$r" -le "$repeats" ]; do
    for mode in global individual; do
      dir="$out/$c-$mode-$r"
      extra=""
      if [ "$mode" = individual ]; then
        for kv in ${INDIVIDUAL_SETS:-}; do extra="$extra --set $kv"; done
      fi
      # shellcheck disable=SC2086
      "$exe" run "$c" $sets $extra --set sph.time_steps=$mode --threads 1 --output "$dir" \
        > /dev/null 2>&1
      python3 - "$dir" "$spec" "$mode" "$r" <<'PY'
import csv, json, sys
d = sys.argv[1]
r = json.load(open(d + "/run.json"))
rows = list(csv.DictReader(open(d + "/diagnostics.csv")))
e0, e1 = float(rows[0]["energy"]), float(rows[-1]["energy"])
print(f"{sys.argv[2]},{sys.argv[3]},{sys.argv[4]},{r['particles']},{r['steps']},"
      f"{r['wall_time_s']:.3f},{(e1 - e0) / e0:.3e}")
PY
    done
    r=$((r + 1))
  done
done | tee "$out/rows.csv"
python3 - "$out/rows.csv" <<'PY'
import csv, statistics, sys
rows = list(csv.reader(open(sys.argv[1])))
cases = dict.fromkeys(r[0] for r in rows)
for c in cases:
    med = {m: statistics.median(float(r[5]) for r in rows if r[0] == c and r[1] == m)
           for m in ("global", "individual")}
    print(f"{c},median,global {med['global']:.2f} s,individual {med['individual']:.2f} s,"
          f"speed-up {med['global'] / med['individual']:.2f}")
PY
