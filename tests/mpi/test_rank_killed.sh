#!/usr/bin/env bash
# A distributed run with one rank killed (SIGKILL) mid-run: every rank ends within seconds and
# mpirun fails, instead of the other ranks waiting for the dead one.
# test_rank_killed.sh PARTICULA
set -uo pipefail
particula=$1
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../cli/check.sh"
export OMP_NUM_THREADS=1
mpirun --oversubscribe -np 3 "$particula" run sedov_2d --output "$tmp/run" --threads 1 \
  --set particles.count=48 --set time.end=100 >"$tmp/out" 2>&1 &
launcher=$!
started() { # the run is stepping: run.json written
  for _ in $(seq 600); do
    [[ -f "$tmp/run/run.json" ]] && return 0
    sleep 0.1
  done
  return 1
}
check "the 3-rank run starts" started
ranks=$(pgrep -P "$launcher" -f particula | tr '\n' ' ')
victim=$(echo "$ranks" | awk '{print $NF}')
check "its 3 ranks are found ($ranks)" test "$(echo "$ranks" | wc -w)" -eq 3
kill -KILL "$victim"
ended() { # within 15 s of the kill
  for _ in $(seq 150); do
    kill -0 "$launcher" 2>/dev/null || return 0
    sleep 0.1
  done
  return 1
}
check "every rank ends within 15 s of one rank killed" ended
if kill -0 "$launcher" 2>/dev/null; then
  kill -KILL $ranks 2>/dev/null
  kill -KILL "$launcher"
fi
wait "$launcher"
status=$?
check "mpirun fails (status $status)" test "$status" -ne 0
check "no rank is left" bash -c "! pgrep -P $launcher"
finish
