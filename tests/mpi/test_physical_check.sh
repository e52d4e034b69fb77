#!/usr/bin/env bash
# The per-step check of a distributed run: a particle beyond the walls (injected into a
# checkpoint, as a step too large for a wall's pressure would leave it) stops the resumed run
# at its first step on every rank, with exit 3, a message naming the particle, its position
# and the wall, and a failed run.json; a negative density likewise.
# test_physical_check.sh PARTICULA
set -uo pipefail
particula=$(realpath "$1")
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../cli/check.sh"
export OMP_NUM_THREADS=1
python=/usr/bin/python3 # Debian's, with python3-h5py
[[ -x $python ]] || python=python3
args=(run sod --threads 1 --set particles.count=100 --set time.end=0.004
  --set 'output.times=[0.004]' --set output.csv=false --set 'output.checkpoint_every="2 steps"')
for np in 1 2 3; do
  check "sod on $np ranks" mpirun --oversubscribe -q -np "$np" "$particula" "${args[@]}" \
    --output "$tmp/run$np"
  newest=$(ls "$tmp/run$np"/checkpoint_*.state | tail -1)
  # Column 0 of the SPH particles is x: the fourth particle of the last rank, far beyond.
  check "$np ranks: a particle moved beyond the walls in the checkpoint" \
    "$python" "$here/patch_checkpoint.py" "$newest" $((np - 1)) sph.column.0 3 0 1.5e6
  mpirun --oversubscribe -q -np "$np" "$particula" resume "$tmp/run$np" --threads 1 \
    --set time.end=0.008 >"$tmp/out" 2>"$tmp/err"
  status=$?
  check "$np ranks: the resumed run fails with 3 (status $status)" test $status -eq 3
  check "$np ranks: naming the particle, its place and the walls" \
    grep -Eq "the run failed: sph: particle [0-9]+ at x = -?[0-9.e+]+: x is outside the walls \[-0.5, 0.5\], at step [0-9]+" "$tmp/err"
  check "$np ranks: said once" test "$(grep -c 'the run failed' "$tmp/err")" -eq 1
  check "$np ranks: run.json says failed" grep -q '"status": "failed"' "$tmp/run$np/run.json"
done
# A negative density of the continuity equation (as a step too large for it would leave): the
# next step's h stays bounded and the run stops with the particle and its density named (it
# hung in the density solve before).
for np in 1 2; do
  check "sod with continuity density on $np ranks" mpirun --oversubscribe -q -np "$np" \
    "$particula" "${args[@]}" --set 'sph.density="continuity"' --output "$tmp/cont$np"
  newest=$(ls "$tmp/cont$np"/checkpoint_*.state | tail -1)
  # Column 12 of the SPH particles is rho.
  check "$np ranks: a density made negative in the checkpoint" \
    "$python" "$here/patch_checkpoint.py" "$newest" $((np - 1)) sph.column.12 3 0 -0.5
  timeout 60 mpirun --oversubscribe -q -np "$np" "$particula" resume "$tmp/cont$np" \
    --threads 1 --set time.end=0.008 >"$tmp/out" 2>"$tmp/err"
  status=$?
  check "$np ranks: the resumed run fails with 3 (status $status; 124: it hung)" test $status -eq 3
  check "$np ranks: naming the particle and its density" \
    grep -Eq "the run failed: sph: particle [0-9]+ at x = -?[0-9.e+]+: density = -0\.(49|50)[0-9]*, must be > 0" "$tmp/err"
done
finish
