#!/usr/bin/env bash
# Bad input gives one line on stderr naming the file and key, exit status 2, and no output.
set -u
particula=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
passed=0

expect_input_error() { # description, expected text, args...
  local what=$1 text=$2
  shift 2
  local out="$tmp/out"
  rm -rf "$out"
  "$particula" "$@" >"$tmp/stdout" 2>"$tmp/stderr"
  local rc=$?
  local lines
  lines=$(wc -l <"$tmp/stderr")
  if [[ $rc -ne 2 ]]; then
    echo "FAIL $what: exit status $rc, expected 2"; cat "$tmp/stderr"; failures=$((failures + 1)); return
  fi
  if [[ $lines -ne 1 ]]; then
    echo "FAIL $what: $lines lines on stderr, expected 1"; cat "$tmp/stderr"; failures=$((failures + 1)); return
  fi
  if ! grep -qF -- "$text" "$tmp/stderr"; then
    echo "FAIL $what: message lacks '$text'"; cat "$tmp/stderr"; failures=$((failures + 1)); return
  fi
  if [[ -e "$out" ]]; then
    echo "FAIL $what: output directory was created"; failures=$((failures + 1)); return
  fi
  echo "ok   $what: $(cat "$tmp/stderr")"
  passed=$((passed + 1))
}

case=continuity_sine
o=(--output "$tmp/out")
expect_input_error "unknown key" "time.edn" run $case "${o[@]}" --set time.edn=1
expect_input_error "wrong type" "particles.count" run $case "${o[@]}" --set 'particles.count="ten"'
expect_input_error "negative count" "particles.count" run $case "${o[@]}" --set particles.count=-5
expect_input_error "zero count" "particles.count" run $case "${o[@]}" --set particles.count=0
expect_input_error "bad expression" "velocity.v" run $case "${o[@]}" --set 'velocity.v="sin(x"'
expect_input_error "unknown name in expression" "velocity.v" run $case "${o[@]}" --set 'velocity.v="sin(y)"'
expect_input_error "negative end time" "time.end" run $case "${o[@]}" --set time.end=-1
expect_input_error "unknown method" "method" run $case "${o[@]}" --set method=nonsense
expect_input_error "missing file" "nofile.toml" run "$tmp/nofile.toml" "${o[@]}"
expect_input_error "unknown case" "no_such_case" run no_such_case "${o[@]}"
printf 'method = "characteristics"\n[time\nend = 1\n' >"$tmp/bad.toml"
expect_input_error "TOML syntax" "bad.toml" run "$tmp/bad.toml" "${o[@]}"
expect_input_error "unwritable output" "/proc/particula" run $case --output /proc/particula/out
expect_input_error "missing argument" "case" run
expect_input_error "bad option value" "threads" run $case "${o[@]}" --threads -3
long=$(printf 'n%.0s' $(seq 300)) # longer than NAME_MAX
expect_input_error "output name beyond NAME_MAX" "File name too long" run $case --output "$tmp/$long"
expect_input_error "case name beyond NAME_MAX" "File name too long" run "$tmp/$long.toml" "${o[@]}"
expect_input_error "verify, case path beyond NAME_MAX" "File name too long" verify "$tmp/$long/$long"
expect_input_error "plot, run directory beyond NAME_MAX" "File name too long" plot "$tmp/$long"
deep=$(printf "$long/%.0s" $(seq 16)) # beyond PATH_MAX
expect_input_error "output path beyond PATH_MAX" "File name too long" run $case --output "$tmp/$deep"
expect_input_error "verify without an exact solution, before running" "no exact solution" \
  verify kelvin_helmholtz_2d

# Sizes and limits refused before anything runs.
expect_input_error "integer beyond int64" "out of range" run $case "${o[@]}" \
  --set particles.count=9223372036854775808
expect_input_error "integer beyond int64 for a real key" "out of range" run $case "${o[@]}" \
  --set time.end=9223372036854775808
python3 -c "print('method = ' + '[' * 5000 + ']' * 5000)" >"$tmp/deep.toml"
expect_input_error "arrays nested 5000 deep" "nested deeper than 64 levels" run "$tmp/deep.toml" "${o[@]}"
expect_input_error "inline tables nested 3000 deep in --set" "nested deeper than 64 levels" \
  run $case "${o[@]}" --set "velocity.v=$(python3 -c "print('{a=' * 3000 + '1' + '}' * 3000)")"
expect_input_error "a string over 64 KB" "strings may hold at most" run $case "${o[@]}" \
  --set "description=\"$(head -c 70000 /dev/zero | tr '\0' a)\""
sed 's/^right = /rigth = /' "$(dirname "$0")/../../cases/sod.toml" >"$tmp/typo.toml"
expect_input_error "a misspelled key in a table" "unknown key 'rigth'; did you mean 'right'?" \
  run "$tmp/typo.toml" "${o[@]}"
sed '/^times = /d' "$(dirname "$0")/../../cases/$case.toml" >"$tmp/every.toml"
for every in 1e-14 1e-20 1e-7; do
  expect_input_error "output.every = $every" "at most 100000 are allowed" \
    run "$tmp/every.toml" "${o[@]}" --set output.every=$every
done

# Sizes derived from other keys, checked against the memory available before allocating.
expect_input_error "sedov_3d lattice of 4194304^3 points" "more than the" \
  run sedov_3d "${o[@]}" --set particles.count=4194304
expect_input_error "sod_3d right density 1e300" "sph: the initial lattice would hold" \
  run sod_3d "${o[@]}" --set initial.right.rho=1e300
expect_input_error "sod_3d left density 1e-300" "particles.count smaller" \
  run sod_3d "${o[@]}" --set initial.left.rho=1e-300
# Every method checks its particle count against the memory available before allocating.
for spec in continuity_sine:1000000000000 burgers_sine:1000000000 buckley_leverett_fv:1000000000 \
  dam_break_dry:100000000; do
  expect_input_error "${spec%%:*} with ${spec#*:} particles" "make particles.count smaller" \
    run "${spec%%:*}" "${o[@]}" --set "particles.count=${spec#*:}"
done
expect_input_error "a case that cannot start (both pressures 0)" "the case cannot start" \
  run sod "${o[@]}" --set initial.left.p=0 --set initial.right.p=0
expect_input_error "a negative density" "initial.rho" run $case "${o[@]}" --set 'initial.rho="-1"'
expect_input_error "a flux with a kink is not linear" "has a kink (f' jumps) between u = " \
  run burgers_sine "${o[@]}" --set 'equation.flux="abs(u-0.5)"'
expect_input_error "bathymetry 1/0" "key 'bathymetry'" run lake_at_rest "${o[@]}" --set 'bathymetry="1/0"'
expect_input_error "a dry initial.depth is named as such" "key 'initial.depth'" run lake_at_rest \
  "${o[@]}" --set initial.kind=expression --set 'initial.depth="0"' --set 'initial.velocity="0"'

echo "$passed passed, $failures failed"
[[ $failures -eq 0 ]]
