#!/usr/bin/env bash
# Threads: a warning (one line on stderr, the run goes on) when --threads exceeds the cores; the
# passive OpenMP wait policy unless the user chose one; results the same for any thread count.
set -u
particula=$1
source "$(dirname "$0")/check.sh"
cores=$(nproc)
case=sod
small=(--set particles.count=64 --set time.end=0.02 --set 'output.times=[0.02]')

warns_once() { # threads: exit 0, exactly one warning line naming the threads and the cores
  "$particula" run $case "${small[@]}" --output "$tmp/many" --threads "$1" 2>"$tmp/err" >/dev/null ||
    return 1
  cat "$tmp/err"
  [[ $(grep -c 'warning' "$tmp/err") -eq 1 ]] &&
    grep -qF -- "--threads $1 exceeds the $cores cores" "$tmp/err"
}
no_warning() { # output directory, args...: no warning on stderr
  local out=$1
  shift
  "$particula" run $case "${small[@]}" --output "$out" "$@" 2>"$tmp/err" >/dev/null || return 1
  ! grep -q 'warning' "$tmp/err"
}
same_results() { # the snapshots of --threads 1 and of more threads than cores are identical
  for f in "$tmp/one"/snapshot_*.csv; do cmp "$f" "$tmp/many/$(basename "$f")" || return 1; done
}
displays() { # env assignments...: the wait policies OpenMP reports at its start, one per line
  env "$@" OMP_DISPLAY_ENV=true "$particula" list 2>&1 >/dev/null | grep -o "OMP_WAIT_POLICY = '[A-Z]*'"
}
started_again_passive() { # two starts (the program restarts itself), the last one passive
  local d
  d=$(displays)
  echo "$d"
  [[ $(wc -l <<<"$d") -eq 2 ]] && [[ $(tail -1 <<<"$d") == *PASSIVE* ]]
}
user_policy_kept() { # one start, with the user's policy
  local d
  d=$(displays "$@")
  echo "$d"
  [[ $(wc -l <<<"$d") -eq 1 ]]
}

check "--threads $((cores + 1)) warns once and runs" warns_once $((cores + 1))
check "--threads 1 does not warn" no_warning "$tmp/one" --threads 1
check "the default does not warn" no_warning "$tmp/default"
check "--threads $cores does not warn" no_warning "$tmp/cores" --threads "$cores"
check "results identical at 1 and $((cores + 1)) threads" same_results
check "passive wait policy by default" started_again_passive
check "OMP_WAIT_POLICY=active kept" user_policy_kept OMP_WAIT_POLICY=active
check "GOMP_SPINCOUNT kept" user_policy_kept GOMP_SPINCOUNT=1000
finish
