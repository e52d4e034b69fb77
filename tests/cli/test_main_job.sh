#!/usr/bin/env bash
# The README's main job end to end: run, verify, convergence, plot, and the files they write.
set -u
particula=$1
source "$(dirname "$0")/check.sh"
python=/usr/bin/python3
[[ -x $python ]] || python=python3
case=${PARTICULA_MAIN_CASE:-continuity_sine}

check "list shows the case" bash -c "'$particula' list | grep -q '^$case '"
check "version" "$particula" --version
check "run with plot" "$particula" run $case --output "$tmp/run" --plot
for f in case.toml run.json diagnostics.csv snapshot_0000.h5 snapshot_0000.csv exact_0000.csv plot_0000.png; do
  check "run wrote $f" test -s "$tmp/run/$f"
done
check "no temporary files (.lock is the directory's lock)" bash -c "! ls -A '$tmp/run' | grep -v '^\\.lock$' | grep -q '^\\.'"
check "run.json says completed" grep -q '"status": "completed"' "$tmp/run/run.json"
check "the resolved case.toml runs again" "$particula" run "$tmp/run/case.toml" --output "$tmp/rerun"
check "h5py reads the SWIFT layout" "$python" -c "
import h5py, sys
f = h5py.File('$tmp/run/snapshot_0001.h5', 'r')
assert f['Header'].attrs['Code'] == b'SWIFT'
n = int(f['Header'].attrs['NumPart_ThisFile'][0])
assert f['PartType0/Coordinates'].shape == (n, 3)
for g in ('Units', 'RuntimePars', 'Policy', 'Parameters', 'HydroScheme', 'SubgridScheme', 'Cosmology'):
    assert g in f, g
"
check "verify prints errors" bash -c "'$particula' verify $case | grep -q 'Linf'"
check "convergence writes table and plot" "$particula" convergence $case --levels 3 --output "$tmp/conv"
check "convergence.csv" test -s "$tmp/conv/convergence.csv"
check "convergence.png" test -s "$tmp/conv/convergence.png"
check "plot of a run directory" "$particula" plot "$tmp/run"
finish
