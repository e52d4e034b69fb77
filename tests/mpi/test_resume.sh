#!/usr/bin/env bash
# Checkpoints and resume of a distributed run: on 1, 2 and 3 ranks a run stopped by SIGTERM
# (sent to mpirun) mid-run, with checkpoints every few steps, is continued by
# `mpirun -np R particula resume DIR` to the outputs of the uninterrupted R-rank run bit for bit
# (snapshots, diagnostics rows), whose last snapshot is the 1-rank run's; a checkpoint resumed
# on another number of ranks, or without mpirun, is refused with exit 2 and the command that
# continues it.
# test_resume.sh PARTICULA CASE [--set KEY=VALUE]...
set -uo pipefail
particula=$(realpath "$1")
case_name=$2
shift 2
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../cli/check.sh"
export OMP_NUM_THREADS=1
python=/usr/bin/python3 # Debian's, with python3-h5py
[[ -x $python ]] || python=python3
args=(run "$case_name" --threads 1 --set 'output.checkpoint_every="3 steps"' "$@")
mpi=(mpirun --oversubscribe -q)

for np in 1 2 3; do
  check "$case_name on $np ranks, uninterrupted" "${mpi[@]}" -np "$np" "$particula" "${args[@]}" \
    --output "$tmp/ref$np"
  # SIGTERM to every rank (as a scheduler sends it to the tasks of a job; mpirun forwards its
  # own a second or two late) once the run has written its first checkpoint: the ranks stop
  # at the same step, rank 0 writes the state reached and a checkpoint of it.
  "${mpi[@]}" -np "$np" "$particula" "${args[@]}" --output "$tmp/term$np" >"$tmp/term$np.log" 2>&1 &
  launcher=$!
  for _ in $(seq 1000); do
    compgen -G "$tmp/term$np/checkpoint_*.state" >/dev/null && break
    sleep 0.01
  done
  kill -TERM $(pgrep -P "$launcher" -f particula)
  wait "$launcher"
  check "$np ranks: SIGTERM stops the run" test $? -ne 0
  check "$np ranks: it says interrupted" grep -q '"status": "interrupted"' "$tmp/term$np/run.json"
  check "$np ranks: and left a checkpoint" compgen -G "$tmp/term$np/checkpoint_*.state"
  check "$np ranks: every file it left is complete" "$python" "$here/../cli/run_files.py" check \
    "$tmp/term$np"
  check "$np ranks: mpirun -np $np particula resume finishes it" \
    "${mpi[@]}" -np "$np" "$particula" resume "$tmp/term$np" --threads 1
  check "$np ranks: to the uninterrupted run's outputs bit for bit" \
    "$python" "$here/../cli/run_files.py" compare "$tmp/ref$np" "$tmp/term$np"
  check "$np ranks: whose last snapshot is the 1-rank run's" \
    "$python" "$here/compare_runs.py" "$tmp/ref1" "$tmp/term$np"
  check "$np ranks: two checkpoints are kept" \
    test "$(ls "$tmp/term$np"/checkpoint_*.state | wc -l)" -eq 2
done

# A checkpoint continues on as many ranks as wrote it; another count is refused up front.
"${mpi[@]}" -np 2 "$particula" resume "$tmp/term3" >"$tmp/out" 2>"$tmp/err"
check "a 3-rank checkpoint on 2 ranks: exit 2" test $? -eq 2
check "naming the command that continues it" grep -q "written by a run on 3 MPI ranks: resume it on as many (mpirun -np 3" "$tmp/err"
"$particula" resume "$tmp/term2" >"$tmp/out" 2>"$tmp/err"
check "a 2-rank checkpoint without mpirun: exit 2" test $? -eq 2
check "naming the command" grep -q "on 2 MPI ranks: resume it on as many (mpirun -np 2" "$tmp/err"
"$particula" "${args[@]}" --output "$tmp/serial" >/dev/null 2>&1
"${mpi[@]}" -np 2 "$particula" resume "$tmp/serial" >"$tmp/out" 2>"$tmp/err"
check "a checkpoint of the serial program under mpirun: exit 2" test $? -eq 2
check "naming the command" grep -q "written by a run without mpirun: resume it without mpirun" "$tmp/err"
finish
