#!/usr/bin/env bash
# Every command honours SIGTERM and SIGINT: exit status 128 + signal (143, 130), whether a run
# loop is stepping (it writes the state reached and run.json says "interrupted"), the case is
# still being set up, or the command is verify or convergence. A second run into a directory
# another run is writing refuses with exit 2.
set -u
particula=$1
source "$(dirname "$0")/check.sh"

# expect_status STATUS SIGNAL SECONDS ARGS...: the command, sent SIGNAL after SECONDS, exits STATUS
# well before it would finish on its own.
expect_status() {
  local want=$1 sig=$2 after=$3
  shift 3
  local start=$SECONDS
  timeout --preserve-status -k 20 -s "$sig" "$after" "$particula" "$@" >/dev/null 2>"$tmp/err"
  local rc=$?
  [[ $rc -eq $want ]] || { echo "exit status $rc, expected $want"; cat "$tmp/err"; return 1; }
  [[ $((SECONDS - start)) -lt 15 ]] || { echo "took $((SECONDS - start)) s"; return 1; }
}
# signal_stepping STATUS SIGNAL DIR: a run into DIR, sent SIGNAL once its loop has started
# (run.json written), exits STATUS.
signal_stepping() {
  local want=$1 sig=$2 dir=$3
  "$particula" run "${slow[@]}" -o "$dir" >/dev/null 2>"$tmp/err" &
  local pid=$!
  for _ in $(seq 600); do [[ -e "$dir/run.json" ]] && break; sleep 0.1; done
  kill -s "$sig" "$pid"
  wait "$pid"
  local rc=$?
  [[ $rc -eq $want ]] || { echo "exit status $rc, expected $want"; cat "$tmp/err"; return 1; }
}
interrupted_state() { # dir: run.json says interrupted and the state reached was written
  grep -q '"status": "interrupted"' "$1/run.json" && ls "$1"/snapshot_0001.h5 >/dev/null
}

slow=(sedov_3d --set particles.count=48) # several seconds a step at the start
check "run, SIGTERM while stepping: 143" signal_stepping 143 TERM "$tmp/term"
check "run, SIGTERM: the state reached is written" interrupted_state "$tmp/term"
check "run, SIGINT while stepping: 130" signal_stepping 130 INT "$tmp/int"
check "run, SIGINT: the state reached is written" interrupted_state "$tmp/int"
check "run, SIGHUP while stepping: 129" signal_stepping 129 HUP "$tmp/hup"
check "run, SIGHUP: the state reached is written" interrupted_state "$tmp/hup"
check "run, SIGTERM while setting up: 143" expect_status 143 TERM 0.2 run "${slow[@]}" -o "$tmp/init"
check "verify, SIGTERM: 143" expect_status 143 TERM 2 verify "${slow[@]}"
check "verify, SIGINT: 130" expect_status 130 INT 2 verify "${slow[@]}"
check "convergence, SIGTERM: 143" expect_status 143 TERM 2 convergence "${slow[@]}" -o "$tmp/conv"
check "convergence, SIGINT: 130" expect_status 130 INT 2 convergence "${slow[@]}" -o "$tmp/conv"

second_run_refused() {
  "$particula" run "${slow[@]}" -o "$tmp/lock" >/dev/null 2>&1 &
  local first=$!
  for _ in $(seq 100); do [[ -e "$tmp/lock/run.json" ]] && break; sleep 0.1; done
  "$particula" run sod -o "$tmp/lock" >/dev/null 2>"$tmp/err2"
  local rc=$?
  kill -TERM "$first"
  wait "$first"
  [[ $rc -eq 2 ]] && grep -q "another run is writing into this directory" "$tmp/err2" &&
    grep -q '"case": "sedov_3d"' "$tmp/lock/run.json" || { echo "rc $rc"; cat "$tmp/err2"; return 1; }
}
check "a second run into a directory in use refuses (exit 2) and leaves it alone" second_run_refused
check "the directory is free again once the first run ended" \
  "$particula" run continuity_sine -o "$tmp/lock"
finish
