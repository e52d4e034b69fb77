#!/usr/bin/env bash
# The resolved case.toml of a run reproduces it: re-running it gives the same case.toml, the same
# diagnostics (apart from the wall-clock column) and the same CSV snapshots, bit for bit, for
# every built-in case. The slow SPH and 2D shallow-water cases run to a shorter end time.
set -u
particula=$1
shift
cases=("$@") # the cases to check (default: every built-in case)
source "$(dirname "$0")/check.sh"

declare -A short_end=([gresho_2d]=0.05 [kelvin_helmholtz_2d]=0.05 [noh_2d]=0.03 [sedov_2d]=0.005
  [sedov_3d]=0.002 [sod_3d]=0.01 [dam_break_2d_channel]=5 [dam_break_radial]=0.02
  [thacker_2d]=0.3)

same_run() { # case, extra args...
  local c=$1
  shift
  local a="$tmp/$c/a" b="$tmp/$c/b"
  "$particula" run "$c" -o "$a" --set output.csv=true "$@" 2>"$tmp/$c.log" || return 1
  "$particula" run "$a/case.toml" -o "$b" 2>>"$tmp/$c.log" || return 1
  diff <(tail -n +2 "$a/case.toml") <(tail -n +2 "$b/case.toml") || return 1
  diff <(rev "$a/diagnostics.csv" | cut -d, -f2- | rev) \
    <(rev "$b/diagnostics.csv" | cut -d, -f2- | rev) >/dev/null || return 1
  local n=0 f
  for f in "$a"/snapshot_*.csv; do
    cmp -s "$f" "$b/$(basename "$f")" || { echo "$(basename "$f") differs"; return 1; }
    n=$((n + 1))
  done
  [[ $n -gt 0 ]]
}

if [[ ${#cases[@]} -eq 0 ]]; then
  for file in "$(dirname "$0")"/../../cases/*.toml; do cases+=("$(basename "$file" .toml)"); done
fi
for c in "${cases[@]}"; do
  mkdir -p "$tmp/$c"
  if [[ -n ${short_end[$c]:-} ]]; then
    check "$c: the resolved case.toml reproduces the run" same_run "$c" \
      --set time.end="${short_end[$c]}" --set output.times="[${short_end[$c]}]"
  else
    check "$c: the resolved case.toml reproduces the run" same_run "$c"
  fi
done
finish
