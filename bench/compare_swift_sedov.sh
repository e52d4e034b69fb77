#!/bin/sh
# particula against SWIFT (built separately from its public source) on the Sedov blast in 3D,
# one thread each, from the same initial particles (particula's t = 0 snapshot, which is in
# SWIFT's layout), alternating the runs so that a shared machine's load falls on both alike.
# Each code runs at two time-step criteria that are equal between the codes: particula's
# dt = C h / v_sig with C = 4 x SWIFT's C in dt = 2 C H / v_sig (its kernel radius H = 2 h).
# SWIFT runs minimal SPH with the cubic spline, 58 neighbours (particula's eta 1.2), its
# time-step limiter and synchronisation (without them its energy grows by 15-18 %).
# CSV on stdout: code, CFL (its own convention), round, CPU seconds (user + sys), relative
# energy change and the density peak's radius (bench/sedov_metrics.py).
#   bench/compare_swift_sedov.sh PARTICULA SWIFT [count] [repeats]   (PYTHON: one with h5py)
# SWIFT configured with: --with-hydro=minimal --with-kernel=cubic-spline --disable-mpi
#   --disable-optimization CFLAGS="-O3 -march=native -ffast-math -funroll-loops"
set -eu
particula=$(realpath "$1")
swift=$(realpath "$2")
count=${3:-32}
repeats=${4:-3}
here=$(cd "$(dirname "$0")" && pwd)
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$dir"
"$particula" run sedov_3d -j 1 -o ic --set particles.count="$count" --set time.end=1e-12 \
  --set 'output.times=[1e-12]' > /dev/null
cp ic/snapshot_0000.h5 sedov.hdf5
for c in 0.1 0.025; do
  cat > "swift_$c.yml" <<YML
InternalUnitSystem:
  UnitMass_in_cgs: 1
  UnitLength_in_cgs: 1
  UnitVelocity_in_cgs: 1
  UnitCurrent_in_cgs: 1
  UnitTemp_in_cgs: 1
TimeIntegration:
  time_begin: 0.
  time_end: 5e-2
  dt_min: 1e-9
  dt_max: 1e-2
Snapshots:
  basename: swift_$c
  time_first: 0.
  delta_time: 5e-2
Statistics:
  delta_time: 1e-2
SPH:
  resolution_eta: 1.3145
  CFL_condition: $c
InitialConditions:
  file_name: ./sedov.hdf5
  periodic: 1
  smoothing_length_scaling: 1.0954
  shift: [0., 0., 0.]
YML
done
cpu() { /usr/bin/time -f "%U %S" "$@" 2>&1 > /dev/null | tail -1 | awk '{print $1 + $2}'; }
echo "code,cfl,round,cpu_s,energy_change,peak_radius"
round=1
while [ "$round" -le "$repeats" ]; do
  for run in "swift 0.1" "particula 0.4" "swift 0.025" "particula 0.1"; do
    set -- $run
    if [ "$1" = swift ]; then
      t=$(cpu "$swift" --hydro --limiter --sync --threads=1 "swift_$2.yml")
      snap=swift_$2_0001.hdf5
    else
      rm -rf "p_$2"
      t=$(cpu "$particula" run sedov_3d -j 1 -o "p_$2" --set particles.count="$count" \
        --set sph.cfl="$2" --set 'output.times=[0.05]')
      snap=p_$2/snapshot_0001.h5
    fi
    echo "$1,$2,$round,$t,$(${PYTHON:-python3} "$here/sedov_metrics.py" sedov.hdf5 "$snap")"
  done
  round=$((round + 1))
done
