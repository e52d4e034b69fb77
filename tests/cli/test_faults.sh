#!/usr/bin/env bash
# Faults injected into runs, and what each leaves in the run directory: the reader of the output
# going away (SIGPIPE), a rerun into a directory holding stale and foreign files, kill -9
# between outputs, a full disk at the start and one that fills up during a run (these two need
# root to mount a small tmpfs; skipped with a message otherwise).
set -u
particula=$1
source "$(dirname "$0")/check.sh"

slow=(sedov_3d --set particles.count=48) # several seconds a step at the start

# The reader of stderr goes away after one line: the next progress line (every 5 s when stderr
# is not a terminal) raises SIGPIPE, and the run stops as for SIGHUP: 141, state written.
broken_pipe() {
  "$particula" run "${slow[@]}" -o "$tmp/pipe" 2>&1 | head -n 1 >"$tmp/first"
  local rc=${PIPESTATUS[0]}
  [[ $rc -eq 141 ]] || { echo "exit status $rc, expected 141"; return 1; }
  grep -q '"status": "interrupted"' "$tmp/pipe/run.json" && ls "$tmp/pipe/snapshot_0001.h5" &&
    grep -q "sedov_3d" "$tmp/first"
}
check "run | head -1: exit 141, the state reached is written, run.json \"interrupted\"" broken_pipe

# A rerun replaces particula's own outputs only: stale snapshots (with or without a run.json),
# the temporaries of a killed run, and nothing of the user's.
rerun_keeps_user_files() {
  local d="$tmp/rerun"
  mkdir -p "$d"
  for f in snapshot_notes.txt exact_notes.csv my_snapshot_0001.h5 plot_final.png; do
    echo mine >"$d/$f"
  done
  for f in snapshot_0007.h5 snapshot_0007.csv exact_0007.csv plot_0007.png \
    .snapshot_0003.h5.tmp12345 .run.json.tmp999 .diagnostics.csv.tmp42; do
    echo stale >"$d/$f"
  done
  "$particula" run continuity_sine -o "$d" >/dev/null 2>&1 || return 1
  for f in snapshot_notes.txt exact_notes.csv my_snapshot_0001.h5 plot_final.png; do
    [[ $(cat "$d/$f") == mine ]] || { echo "$f was removed or changed"; return 1; }
  done
  for f in snapshot_0007.h5 snapshot_0007.csv exact_0007.csv plot_0007.png \
    .snapshot_0003.h5.tmp12345 .run.json.tmp999 .diagnostics.csv.tmp42; do
    [[ ! -e "$d/$f" ]] || { echo "stale $f left"; return 1; }
  done
  ls "$d/snapshot_0001.h5" >/dev/null
}
check "a rerun removes stale outputs and temporaries and keeps the user's files" rerun_keeps_user_files

# kill -9 between outputs: run.json (still "running") lists the snapshots on disk, and the
# diagnostics rows taken after the last output are in diagnostics.csv, each row whole.
killed_run_lists_its_files() {
  local d="$tmp/kill9"
  "$particula" run sod --set particles.count=4000 --set 'output.times=[0.001, 0.002, 0.2]' \
    --set output.diagnostics_every=1 -o "$d" >/dev/null 2>&1 &
  local pid=$!
  for _ in $(seq 300); do [[ -e "$d/snapshot_0002.h5" ]] && break; sleep 0.1; done
  sleep 1
  kill -9 "$pid"
  wait "$pid" 2>/dev/null
  python3 - "$d" <<'EOF'
import json, pathlib, sys
d = pathlib.Path(sys.argv[1])
run = json.loads((d / "run.json").read_text())
listed = {s["index"] for s in run["snapshots"]}
present = {int(p.stem.split("_")[1]) for p in d.glob("snapshot_*.h5")}
assert run["status"] == "running", run["status"]
# Only a snapshot written as the kill came may be missing from the list.
assert listed <= present and len(present - listed) <= 1, (listed, present)
assert {0, 1, 2} <= listed, listed
lines = (d / "diagnostics.csv").read_text().splitlines()
width = lines[0].count(",")
assert all(l.count(",") == width for l in lines), "a partial row"
last_output = max(s["time"] for s in run["snapshots"])
rows_after = [l for l in lines[1:] if float(l.split(",")[0]) > last_output]
assert len(rows_after) > 0, "no diagnostics row after the last output"
print(f"{len(listed)} snapshots listed, {len(rows_after)} diagnostics rows after the last output")
EOF
}
check "kill -9: run.json lists the snapshots, diagnostics rows after the last output kept" \
  killed_run_lists_its_files

# No run directory may hold a file that does not open: every snapshot reads back.
snapshots_readable() { # dir
  /usr/bin/python3 - "$1" <<'EOF'
import pathlib, sys
import h5py
d = pathlib.Path(sys.argv[1])
files = sorted(d.glob("snapshot_*.h5"))
assert files, "no snapshot"
for f in files:
    with h5py.File(f, "r") as h5:
        h5["PartType0/Coordinates"][...]
tmps = [p.name for p in d.iterdir() if ".tmp" in p.name]
assert not tmps, tmps
print(len(files), "snapshots read back, no temporary left")
EOF
}

mounted=""
if [[ $(id -u) -eq 0 ]] && mkdir -p "$tmp/fs" && mount -t tmpfs -o size=300k tmpfs "$tmp/fs" 2>/dev/null; then
  mounted="$tmp/fs"
  trap 'umount "$mounted" 2>/dev/null; rm -rf "$tmp"' EXIT
fi
sed 's/^times = .*/every = 0.005/' "$(dirname "$0")/../../cases/sod.toml" >"$tmp/sod_every.toml"

# A full disk: exit 4 with one line naming the file and the error, the snapshots written before
# intact, no partial file, run.json "failed".
disk_full() {
  "$particula" run "$tmp/sod_every.toml" -o "$mounted/full" >/dev/null 2>"$tmp/err"
  local rc=$?
  [[ $rc -eq 4 ]] || { echo "exit status $rc, expected 4"; cat "$tmp/err"; return 1; }
  grep -q "No space left on device" "$tmp/err" || { cat "$tmp/err"; return 1; }
  grep -q '"status": "failed"' "$mounted/full/run.json" || return 1
  snapshots_readable "$mounted/full"
}
# The disk fills up while the run goes on (another program takes the space left): exit 4, the
# snapshots written before intact.
fills_during_run() {
  rm -rf "${mounted:?}"/*
  mount -o remount,size=20m "$mounted"
  "$particula" run "$tmp/sod_every.toml" -o "$mounted/fill" >/dev/null 2>"$tmp/err" &
  local pid=$!
  for _ in $(seq 300); do [[ -e "$mounted/fill/snapshot_0002.h5" ]] && break; sleep 0.05; done
  dd if=/dev/zero of="$mounted/filler" bs=64k 2>/dev/null
  wait "$pid"
  local rc=$?
  rm -f "$mounted/filler"
  [[ $rc -eq 4 ]] || { echo "exit status $rc, expected 4"; cat "$tmp/err"; return 1; }
  grep -q "No space left on device" "$tmp/err" || { cat "$tmp/err"; return 1; }
  ls "$mounted/fill/snapshot_0002.h5" >/dev/null && snapshots_readable "$mounted/fill"
}
if [[ -n "$mounted" ]]; then
  check "disk full: exit 4, an error naming the file, earlier snapshots intact, no partial file" disk_full
  check "disk filled during the run: exit 4, earlier snapshots intact" fills_during_run
else
  echo "skipped: disk full (needs root to mount a tmpfs)"
fi
finish
