#!/usr/bin/env bash
# particula verify shows the particle method's exactness: on piecewise-linear data under Burgers
# (the tent and the ramp) both tracking treatments match the closed-form Lax-Oleinik solution,
# and on the Buckley-Leverett Riemann problem (a fan to the Welge point, then a shock) every
# treatment matches the convex-hull solution, to round-off at every output.
set -u
particula=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0

check() { # case, treatment, bound
  local case=$1 shocks=$2 bound=$3
  if ! "$particula" verify "$case" --set conservation_law.shocks="$shocks" --output "$tmp/$case" \
      >"$tmp/stdout" 2>"$tmp/stderr"; then
    echo "FAIL $case $shocks: verify failed"; cat "$tmp/stderr"; failures=$((failures + 1)); return
  fi
  # Rows "time  u  L1  L2  Linf": the largest L1 over the outputs.
  local worst
  worst=$(awk '$2 == "u" && $1 ~ /^[0-9.e+-]+$/ { if ($3 + 0 > w) w = $3 + 0; n++ }
               END { if (n < 2) print "none"; else printf "%.3e\n", w }' "$tmp/stdout")
  if [[ $worst == none ]] || ! awk -v w="$worst" -v b="$bound" 'BEGIN { exit !(w <= b) }'; then
    echo "FAIL $case $shocks: largest L1 $worst, expected <= $bound"; cat "$tmp/stdout"
    failures=$((failures + 1)); return
  fi
  echo "ok   $case $shocks: largest L1 $worst <= $bound"
}

for shocks in envelope shock_particles; do
  check burgers_tent "$shocks" 1e-13
  check burgers_ramp "$shocks" 1e-13
done
for shocks in merge envelope shock_particles; do
  check buckley_leverett "$shocks" 1e-12
done
[[ $failures -eq 0 ]]
