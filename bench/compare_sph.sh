#!/usr/bin/env bash
# Side-by-side SPH step benchmark of two builds of bench_sph (e.g. an old commit and this one):
# the binaries run alternately, REPS times at 32^3 and (REPS+1)/2 times at 64^3 and 128^3, with
# 1 and 2 threads; the medians of every phase are printed, then the speed-up from 1 to 2 threads
# (ratio of the median steps).  The machines are shared and noisy, so
# compare the two columns of one run, not numbers of different runs.
#   [SIZES="32 64 128"] bench/compare_sph.sh OLD/bench_sph NEW/bench_sph [REPS=5] [OUT.csv]
set -euo pipefail
old=$1 new=$2 reps=${3:-5} out=${4:-compare_sph.csv}
: >"$out"
run() { # label binary size threads min_time
  OMP_NUM_THREADS=$4 "$2" --benchmark_filter="BM_SphStep/$3/" --benchmark_min_time="$5" \
    --benchmark_format=csv 2>/dev/null | grep -E '^(name|"BM_)' | sed "s/^/$1,$3,$4,/" >>"$out"
}
# Sizes one after the other; within a size the thread counts and the builds alternate, so that
# both the old/new ratio and the 1 -> 2 thread ratio compare runs minutes apart at most.
for size in ${SIZES:-32 64 128}; do
  n=$reps min=0.3
  if [ $size -ne 32 ]; then n=$(((reps + 1) / 2)); fi
  if [ $size -eq 128 ]; then min=0.01; fi
  for ((r = 0; r < n; ++r)); do
    for threads in 1 2; do run old "$old" $size $threads $min; run new "$new" $size $threads $min; done
  done
done
python3 - "$out" <<'PY'
import csv, statistics, sys
rows = {}
column = []
for line in open(sys.argv[1]):
    label, size, threads, rest = line.rstrip("\n").split(",", 3)
    fields = next(csv.reader([rest]))
    if fields[0] == "name":  # Google Benchmark's header row, before each run's row
        column = fields
        continue
    rows.setdefault((int(size), int(threads), label), []).append(dict(zip(column, fields)))
head = "N^3 threads build reps step_ms search_ms density_ms force_ms updates/s/core"
print(head)
medians = {}
for key in sorted(rows):
    runs = rows[key]
    def med(name):
        return statistics.median(float(f[name]) for f in runs)
    step = med("real_time")
    medians[key] = step
    upd, search = med("updates_per_s_per_core"), med("search_s")
    density, force = med("density_s"), med("force_s")
    print(f"{key[0]:4d} {key[1]:7d} {key[2]:>5s} {len(runs):4d} {step:9.1f} {1e3*search:9.2f} "
          f"{1e3*density:10.1f} {1e3*force:8.1f} {upd:14.3g}")
print("N^3 build speed-up_1_to_2_threads")
for size, threads, label in sorted(medians):
    if threads == 1 and (size, 2, label) in medians:
        print(f"{size:4d} {label:>5s} {medians[(size, 1, label)] / medians[(size, 2, label)]:6.2f}")
PY
