#!/bin/sh
# Time to solution of SPH cases with one global step against individual steps, side by side in
# one run on one thread: for each case, REPEATS rounds of (global, individual), alternating, so
# that the load of a shared machine falls on both alike.  CSV on stdout: one row per run (wall
# time from run.json, steps, relative energy change from diagnostics.csv), then per case and
# mode the median wall time and the ratio of the medians.
#   bench/compare_sph_time_steps.sh [build/release/particula] [repeats] [case[:KEY=VALUE,...] ...]
# KEY=VALUE pairs after a case apply to both modes; INDIVIDUAL_SETS (space-separated KEY=VALUE)
# to the individual runs only; MODES (default "global individual") and THREADS (default 1,
# e.g. "1 2": each mode on each thread count, alternating) choose the runs of a round, e.g.
#   bench/compare_sph_time_steps.sh build/release/particula 3 sedov_3d sod_3d
#   INDIVIDUAL_SETS="sph.limiter=2" bench/compare_sph_time_steps.sh build/release/particula 1 \
#     sedov_3d:particles.count=48
#   MODES=individual THREADS="1 2" bench/compare_sph_time_steps.sh build/release/particula 3
set -eu
exe=${1:-build/release/particula}
repeats=${2:-3}
[ $# -gt 0 ] && shift
[ $# -gt 0 ] && shift
cases=${*:-"sedov_3d sod_3d"}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
modes=${MODES:-"global individual"}
threads=${THREADS:-1}
echo "case,mode,threads,round,particles,steps,wall_s,energy_change"
for spec in $cases; do
  c=${spec%%:*}
  sets=""
  if [ "$c" != "$spec" ]; then
    for kv in $(echo "${spec#*:}" | tr ',' ' '); do sets="$sets --set $kv"; done
  fi
  r=1
  while [ "$r" -le "$repeats" ]; do
    for run in $(for m in $modes; do for t in $threads; do echo "$m:$t"; done; done); do
      mode=${run%%:*}
      t=${run#*:}
      dir="$out/$c-$mode-$t-$r"
      extra=""
      if [ "$mode" = individual ]; then
        for kv in ${INDIVIDUAL_SETS:-}; do extra="$extra --set $kv"; done
      fi
      # shellcheck disable=SC2086
      "$exe" run "$c" $sets $extra --set sph.time_steps=$mode --threads "$t" --output "$dir" \
        > /dev/null 2>&1
      python3 - "$dir" "$spec" "$mode" "$t" "$r" <<'PY'
import csv, json, sys
d = sys.argv[1]
r = json.load(open(d + "/run.json"))
rows = list(csv.DictReader(open(d + "/diagnostics.csv")))
e0, e1 = float(rows[0]["energy"]), float(rows[-1]["energy"])
print(f"{sys.argv[2]},{sys.argv[3]},{sys.argv[4]},{sys.argv[5]},{r['particles']},"
      f"{r['steps']},{r['wall_time_s']:.3f},{(e1 - e0) / e0:.3e}")
PY
    done
    r=$((r + 1))
  done
done | tee "$out/rows.csv"
python3 - "$out/rows.csv" <<'PY'
import csv, statistics, sys
rows = list(csv.reader(open(sys.argv[1])))
for c in dict.fromkeys(r[0] for r in rows):
    med = {}
    for r in rows:
        if r[0] == c:
            med.setdefault((r[1], r[2]), []).append(float(r[6]))
    med = {k: statistics.median(v) for k, v in med.items()}
    print(f"{c},median," + ",".join(f"{m} {t} threads {s:.2f} s" for (m, t), s in med.items()))
    base = min(med)  # global before individual, fewest threads first
    for k, s in med.items():
        if k != base:
            print(f"{c},speed-up,{k[0]} {k[1]} threads against {base[0]} {base[1]} threads,"
                  f"{med[base] / s:.2f}")
PY
