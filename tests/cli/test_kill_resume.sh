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
characteristics) args=(continuity_sine --set particles.count=4000 --set time.end=3) ;;
conservation_law) args=(burgers_sine --set particles.count=400 --set
  'conservation_law.shocks="shock_particles"' --set time.end=3) ;;
finite_volume) args=(buckley_leverett_fv --set particles.count=800) ;;
shallow_water) args=(dam_break_dry --set particles.count=400) ;;
shallow_water_mls) args=(dam_break_wet --set particles.count=200 --set
  'shallow_water.scheme="mls"' --set time.end=0.1) ;;
sph_1d) args=(sod --set particles.count=160 --set time.end=0.1) ;;
sph_2d) args=(gresho_2d --set particles.count=24 --set time.end=0.05) ;;
*) echo "unknown family $family"; exit 2 ;;
esac
args+=(--set 'output.checkpoint_every="4 steps"' --set output.every="$(
  [[ $family == sph_2d ]] && echo 0.01 || echo 0.05)" --set output.diagnostics_every=3
  --set output.csv=true)
[[ $family == sph_2d ]] && args+=(--set output.vtk=true)

# The uninterrupted run, and how long it takes (the kills fall anywhere in that time).
start=$(date +%s.%N)
check "the uninterrupted run" "$particula" run "${args[@]}" -o "$tmp/ref" --threads 1
duration=$(awk -v s="$start" -v e="$(date +%s.%N)" 'BEGIN { printf "%.3f", e - s }')
echo "uninterrupted: $duration s"

dir=$tmp/killed
kills=0 resumes=0 unreadable=0
for trial in $(seq "$trials"); do
  threads=$((1 + trial % 2))
  if compgen -G "$dir/checkpoint_*.state" >/dev/null; then
    "$particula" resume "$dir" --threads $threads >/dev/null 2>"$tmp/err" &
    resumes=$((resumes + 1))
  else
    "$particula" run "${args[@]}" -o "$dir" --threads $threads >/dev/null 2>"$tmp/err" &
  fi
  pid=$!
  sleep "$(awk -v r=$RANDOM -v d="$duration" 'BEGIN { printf "%.3f", r / 32768 * d }')"
  kill -9 $pid 2>/dev/null && kills=$((kills + 1))
  wait $pid 2>/dev/null
  python3 "$here/run_files.py" check "$dir" || unreadable=$((unreadable + 1))
done
echo "$kills kills, $resumes resumes, $unreadable directories with an unreadable file"
check "every file left by a kill is complete and readable" test $unreadable -eq 0
check "the last resume completes the run" "$particula" resume "$dir" --threads 2
check "the outputs equal the uninterrupted run's bit for bit" \
  python3 "$here/run_files.py" compare "$tmp/ref" "$dir"
check "no temporary file is left" bash -c "! compgen -G '$dir/.*.tmp*'"
finish
