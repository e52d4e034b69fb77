#!/usr/bin/env bash
# A case run with mpirun on 1, 2, 3 and 4 ranks (oversubscribed): the last snapshot of every
# run, particles in identifier order, holds the same bytes as the 1-rank run's; with
# --momentum the total momentum is conserved to 1e-12 on every rank count.
# test_bit_identical.sh PARTICULA CASE [--momentum] [--set KEY=VALUE]...
set -uo pipefail
particula=$1
case_name=$2
shift 2
momentum=()
if [[ "${1:-}" == "--momentum" ]]; then
  momentum=(--momentum)
  shift
fi
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../cli/check.sh"
export OMP_NUM_THREADS=1
python=/usr/bin/python3 # Debian's, with python3-h5py
[[ -x $python ]] || python=python3
for np in 1 2 3 4; do
  check "$case_name on $np ranks runs" \
    mpirun --oversubscribe -np "$np" "$particula" run "$case_name" --output "$tmp/np$np" \
    --threads 1 "$@"
done
for np in 2 3 4; do
  check "$case_name: $np ranks bit-identical to 1" \
    "$python" "$here/compare_runs.py" "$tmp/np1" "$tmp/np$np" "${momentum[@]}"
done
if [[ ${#momentum[@]} -gt 0 ]]; then
  check "$case_name: momentum on 1 rank" "$python" "$here/compare_runs.py" "$tmp/np1" "$tmp/np1" --momentum
fi
check "$case_name: run.json records the ranks" grep -q '"ranks": 4' "$tmp/np4/run.json"
finish
