#!/usr/bin/env bash
# Plots land in output directories whose names hold a space and both kinds of quote: the plot
# scripts are started with an argument vector, never through a shell.
set -u
particula=$1
source "$(dirname "$0")/check.sh"
run_dir="$tmp/a run's \"dir\" \$HOME; x"
conv_dir="$tmp/conv 'one' \"two\""

check "run --plot into $run_dir" "$particula" run continuity_sine --output "$run_dir" --plot
check "plot_0001.png in it" test -s "$run_dir/plot_0001.png"
rm -f "$run_dir"/plot_*.png
check "particula plot of it" "$particula" plot "$run_dir"
check "plot_0000.png again" test -s "$run_dir/plot_0000.png"
rm -f "$run_dir"/plot_*.png
check "particula plot --fields rho" "$particula" plot "$run_dir" --fields rho
check "plot_0000.png of rho" test -s "$run_dir/plot_0000.png"
check "convergence into $conv_dir" "$particula" convergence continuity_sine --levels 2 \
  --output "$conv_dir"
check "convergence.png in it" test -s "$conv_dir/convergence.png"
check "nothing written beside them" bash -c '[[ $(ls -A "$1" | wc -l) -eq 3 ]]' _ "$tmp"
finish
