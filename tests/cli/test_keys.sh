#!/usr/bin/env bash
# `particula keys METHOD` prints a case file that runs as it is, for every method; a key that
# exists but is unused under the case's choices is refused naming the choice that enables it.
set -u
particula=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
passed=0
fail() { echo "FAIL $*"; failures=$((failures + 1)); }

methods=$("$particula" keys | awk '/^  [a-z_]+ /{print $1}')
[[ -n "$methods" ]] || fail "particula keys lists no methods"
for m in $methods; do
  if ! "$particula" keys "$m" >"$tmp/$m.toml" 2>"$tmp/err"; then
    fail "keys $m: $(cat "$tmp/err")"; continue
  fi
  grep -q "^method = \"$m\"" "$tmp/$m.toml" || { fail "keys $m: no method line"; continue; }
  grep -Eq "^# [a-z_0-9]+ = " "$tmp/$m.toml" || fail "keys $m: no commented-out key"
  if ! "$particula" run "$tmp/$m.toml" --output "$tmp/run_$m" --threads 1 >"$tmp/log" 2>&1; then
    fail "run of the keys of $m:"; tail -3 "$tmp/log"; continue
  fi
  # The run wrote its resolved case.
  [[ -s "$tmp/run_$m/case.toml" ]] || { fail "run of the keys of $m wrote no case.toml"; continue; }
  echo "ok   keys $m runs"
  passed=$((passed + 1))
done

expect_refused() { # description, expected text, args...
  local what=$1 text=$2
  shift 2
  "$particula" "$@" >"$tmp/stdout" 2>"$tmp/stderr"
  local rc=$?
  if [[ $rc -ne 2 ]]; then fail "$what: exit status $rc, expected 2"; cat "$tmp/stderr"; return; fi
  if ! grep -qF -- "$text" "$tmp/stderr"; then fail "$what: message lacks '$text'"; cat "$tmp/stderr"; return; fi
  echo "ok   $what: $(cat "$tmp/stderr")"
  passed=$((passed + 1))
}
o=(--output "$tmp/out")
expect_refused "key of an unchosen switch" \
  "sph.viscosity.alpha_min is used only when sph.viscosity.switch is morris_monaghan or cullen_dehnen (it is none)" \
  run sod "${o[@]}" --set sph.viscosity.alpha_min=0.05
expect_refused "key of another initial kind" "initial.p0 is used only when initial.kind is sedov, noh or gresho (it is riemann)" \
  run sod "${o[@]}" --set initial.p0=0.1
expect_refused "key of another equation of state" "used only when eos.kind is isothermal (it is ideal)" \
  run sod "${o[@]}" --set eos.sound_speed=2
expect_refused "key used only with a source" "time.dt is used only when source.g is given" \
  run burgers_sine "${o[@]}" --set time.dt=0.1
expect_refused "typo" "unknown key (did you mean 'sph.viscosity.alpha'?)" \
  run sod "${o[@]}" --set sph.viscosty.alpha=0.5
expect_refused "unknown method" "unknown method" keys no_such_method
[[ -e "$tmp/out" ]] && fail "an output directory was created"

echo "$passed passed, $failures failed"
[[ $failures -eq 0 ]]
