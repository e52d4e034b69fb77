#!/usr/bin/env bash
# Figures of docs/parallel.md (not a test): strong scaling of sedov_3d and the communication
# per step.  scaling.sh PARTICULA timing N STEPS_END REPEATS | scaling.sh PARTICULA comm N RANKS...
#   timing: N^3 particles to t = STEPS_END, REPEATS times each of 1 rank x 1 thread (no mpirun),
#           1 rank x 2 threads, 2 ranks x 1 thread, 1 rank x 1 thread under mpirun, alternating;
#           prints each run's seconds per step (diagnostics.csv, set-up and output left
#           out) and the medians.
#   comm:   N^3 particles, STEPS steps of 1e-5 (default 6; environment variable STEPS), each
#           rank count: median over the steps after the first of the bytes sent per step (all
#           ranks), of the halo particles over all particles and of the largest work of a rank
#           over the mean.
set -euo pipefail
particula=$1
mode=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
python=/usr/bin/python3
per_step() { # run dir -> seconds per step between the first and the last diagnostics row (a row
  # every step), so that neither the set-up nor the output and the final checkpoint count
  "$python" - "$1/diagnostics.csv" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
a, b = rows[0], rows[-1]
print((float(b["wall_s"]) - float(a["wall_s"])) / (int(b["step"]) - int(a["step"])))
PY
}
if [[ $mode == timing ]]; then
  n=$3 t_end=$4 repeats=$5
  common=(run sedov_3d --set sph.time_steps=global --set particles.count="$n" --set time.end="$t_end" --set "output.times=[$t_end]"
          --set output.initial=false --set output.diagnostics_every=1)
  declare -A runs
  for rep in $(seq "$repeats"); do
    OMP_NUM_THREADS=1 "$particula" "${common[@]}" --output "$tmp/a$rep" --threads 1 >/dev/null 2>&1
    OMP_NUM_THREADS=2 "$particula" "${common[@]}" --output "$tmp/b$rep" --threads 2 >/dev/null 2>&1
    OMP_NUM_THREADS=1 mpirun --oversubscribe -np 2 "$particula" "${common[@]}" --output "$tmp/c$rep" --threads 1 >/dev/null 2>&1
    OMP_NUM_THREADS=1 mpirun --oversubscribe -np 1 "$particula" "${common[@]}" --output "$tmp/d$rep" --threads 1 >/dev/null 2>&1
    for k in a b c d; do runs[$k]+="$(per_step "$tmp/$k$rep") "; done
    echo "repeat $rep (s per step, so far): 1x1 ${runs[a]}| 1x2 ${runs[b]}| 2x1 ${runs[c]}| mpirun 1x1 ${runs[d]}"
  done
  "$python" - "${runs[a]}" "${runs[b]}" "${runs[c]}" "${runs[d]}" <<'PY'
import statistics, sys
names = ["1 rank x 1 thread", "1 rank x 2 threads", "2 ranks x 1 thread", "mpirun -np 1 x 1 thread"]
med = [statistics.median(map(float, a.split())) for a in sys.argv[1:]]
for name, m in zip(names, med):
    print(f"{name}: median {m*1e3:.1f} ms per step, speed-up over 1x1 {med[0]/m:.2f}")
print(f"2 ranks x 1 thread over 1 rank x 2 threads: {med[2]/med[1]:.3f} of the time")
PY
else
  n=$3
  shift 3
  t_end=$("$python" -c "print(${STEPS:-6} * 1e-5)")
  for r in "$@"; do
    OMP_NUM_THREADS=1 mpirun --oversubscribe -np "$r" "$particula" run sedov_3d --set sph.time_steps=global --set particles.count="$n" \
      --set sph.dt_max=1e-5 --set time.end="$t_end" --set "output.times=[$t_end]" \
      --set output.diagnostics_every=1 --output "$tmp/r$r" --threads 1 >/dev/null 2>&1
    "$python" - "$tmp/r$r/diagnostics.csv" "$n" "$r" <<'PY'
import csv, statistics, sys
rows = list(csv.DictReader(open(sys.argv[1])))[1:]
b = statistics.median(float(r["bytes_sent"]) for r in rows)
h = statistics.median(float(r["halo_fraction"]) for r in rows)
w = statistics.median(float(r["imbalance"]) for r in rows)
n = int(sys.argv[2]) ** 3
print(f"{sys.argv[2]}^3 R={sys.argv[3]}: {b/1e6:.2f} MB per step ({b/n:.1f} B per particle), "
      f"halo {h:.3f} of the particles, imbalance {w:.3f}, {len(rows)} steps")
PY
  done
fi
