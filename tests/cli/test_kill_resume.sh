#!/usr/bin/env bash
# kill -9 at random moments, then `particula resume`: every file left in the run directory is
# complete and readable after each kill, and the run resumed (again and again, on 1 or 2
# threads) ends with the same outputs as an uninterrupted run, bit for bit.
#   test_kill_resume.sh PARTICULA FAMILY [TRIALS]   (FAMILY: characteristics, conservation_law,
#   finite_volume, shallow_water, shallow_water_mls, sph_1d, sph_2d; TRIALS: kills, default 20)
set -u
particula=$(realpath "$1")
family=$2
trials=${3:-20}
here=$(dirname "$(realpath "$0")")
source "$here/check.sh"

case $family in
characteristics) end=2 args=(continuity_sine --set particles.count=100 --set time.dt=0.005) ;;
conservation_law) end=3 args=(burgers_sine --set particles.count=200 --set
  'conservation_law.shocks="shock_particles"') ;;
finite_volume) end=0.5 args=(buckley_leverett_fv --set particles.count=800) ;;
shallow_water) end=0.25 args=(dam_break_dry --set particles.count=400) ;;
shallow_water_mls) end=10 args=(dam_break_wet --set particles.count=200 --set
  'shallow_water.scheme="mls"') ;;
sph_1d) end=0.1 args=(sod --set particles.count=100) ;;
sph_2d) end=0.05 args=(gresho_2d --set particles.count=24 --set output.vtk=true) ;;
*) echo "unknown family $family"; exit 2 ;;
esac
# Four outputs, a diagnostics row every 3 steps, a checkpoint every 4.
times=$(awk -v e=$end 'BEGIN { printf "[%.17g,%.17g,%.17g,%.17g]", e/4, e/2, 3*e/4, e }')
args+=(--set time.end=$end --set "output.times=$times" --set output.diagnostics_every=3
  --set 'output.checkpoint_every="4 steps"' --set output.csv=true)

# The uninterrupted run, and how long it takes (the kills fall anywhere in that time, which
# includes the start of the program).
start=$(date +%s.%N)
check "the uninterrupted run" "$particula" run "${args[@]}" -o "$tmp/ref" --threads 1
duration=$(awk -v s="$start" -v e="$(date +%s.%N)" 'BEGIN { printf "%.3f", e - s }')
echo "uninterrupted: $duration s"

# Chains of runs: start, kill -9 at a random moment, resume, kill again, ... until a chain
# completes; its outputs must then equal the uninterrupted run's.  After each kill the run
# directory is copied as it was left, and every copy is checked at the end.
dir=$tmp/killed
kills=0 chains=0 launches=0
rm -rf "$dir"
while ((kills < trials && launches < 10 * trials)); do
  launches=$((launches + 1))
  threads=$((1 + launches % 2))
  if compgen -G "$dir/checkpoint_*.state" >/dev/null; then
    "$particula" resume "$dir" --threads $threads >/dev/null 2>>"$tmp/err" &
  else
    "$particula" run "${args[@]}" -o "$dir" --threads $threads >/dev/null 2>>"$tmp/err" &
  fi
  pid=$!
  sleep "$(awk -v r=$RANDOM -v d="$duration" 'BEGIN { printf "%.3f", r / 32768 * d }')"
  if kill -9 $pid 2>/dev/null; then
    kills=$((kills + 1))
    wait $pid 2>/dev/null
    [[ -d "$dir" ]] && cp -r "$dir" "$tmp/left_$kills"
  else
    wait $pid 2>/dev/null
  fi
  if grep -qs '"status": "completed"' "$dir/run.json"; then
    chains=$((chains + 1))
    mv "$dir" "$tmp/chain_$chains"
  fi
done
if [[ -e "$dir" ]]; then # the last chain, resumed to its end (started again if killed early)
  if compgen -G "$dir/checkpoint_*.state" >/dev/null; then
    check "the last resume completes the run" "$particula" resume "$dir" --threads 2
  else
    check "the last run, killed before its first checkpoint, runs again" \
      "$particula" run "${args[@]}" -o "$dir" --threads 2
  fi
  check "and leaves no temporary file" bash -c "! compgen -G '$dir/.*.tmp*'"
  chains=$((chains + 1))
  mv "$dir" "$tmp/chain_$chains"
fi
echo "$family: $kills kills in $launches starts, $chains chains resumed to the end"
check "at least $trials kills" test $kills -ge "$trials"
check "every file left by a kill is complete and readable" \
  /usr/bin/python3 "$here/run_files.py" check "$tmp"/left_*
/usr/bin/python3 "$here/run_files.py" compare "$tmp/ref" "$tmp"/chain_* >"$tmp/compare" 2>&1
equal=$?
tail -1 "$tmp/compare"
check "every chain's outputs equal the uninterrupted run's bit for bit" \
  bash -c "[[ $equal -eq 0 ]] || { cat '$tmp/compare'; false; }"
finish
