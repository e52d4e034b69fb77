#!/usr/bin/env bash
# An error that rank 0 meets alone stops every rank: a distributed run whose disk is full when
# rank 0 writes the first outputs ends within seconds with exit 4 (the serial program's status
# for an output that cannot be written), its run.json "failed", instead of the other ranks
# waiting for rank 0 in their next collective.  Needs root to mount a small tmpfs; skipped with
# a message otherwise.
# test_disk_full.sh PARTICULA
set -uo pipefail
particula=$1
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../cli/check.sh"
export OMP_NUM_THREADS=1
if ! { [[ $(id -u) -eq 0 ]] && mkdir -p "$tmp/fs" && mount -t tmpfs -o size=300k tmpfs "$tmp/fs" 2>/dev/null; }; then
  echo "skipped: disk full under mpirun (needs root to mount a tmpfs)"
  finish
  exit
fi
trap 'umount "$tmp/fs" 2>/dev/null; rm -rf "$tmp"' EXIT
sed 's/^times = .*/every = 0.005/' "$here/../../cases/sod.toml" >"$tmp/sod_every.toml"
full() {
  local start=$SECONDS
  timeout 60 mpirun --oversubscribe -q -np 2 "$particula" run "$tmp/sod_every.toml" \
    -o "$tmp/fs/run" --threads 1 >"$tmp/out" 2>&1
  local rc=$?
  cat "$tmp/out"
  [[ $rc -eq 4 ]] || { echo "exit status $rc, expected 4 (124: it hung)"; return 1; }
  (( SECONDS - start < 30 )) || { echo "took $((SECONDS - start)) s"; return 1; }
  grep -q "No space left on device" "$tmp/out" && grep -q '"status": "failed"' "$tmp/fs/run/run.json"
}
check "disk full on rank 0's first write: every rank ends, exit 4, run.json failed" full
finish
