#!/usr/bin/env bash
# Installs the build tree into a temporary prefix, then configures, builds and runs the project
# in consumer/ against it through find_package(particula), and checks that the installed
# program finds its installed cases before the source tree's.
# Usage: test_install.sh BUILD_DIR CMAKE CXX_COMPILER GENERATOR
set -u
build=$1 cmake=$2 cxx=$3 generator=$4
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
prefix=$tmp/prefix
failures=0
check() { # description, command...
  local what=$1
  shift
  if "$@" >"$tmp/log" 2>&1; then
    echo "ok   $what"
  else
    echo "FAIL $what"; cat "$tmp/log"; failures=$((failures + 1))
  fi
}

check "cmake --install" "$cmake" --install "$build" --prefix "$prefix"
for f in bin/particula include/particula/core/types.hpp include/particula/kernels/kernels.hpp \
         share/particula/cases/sod.toml; do
  check "installed $f" test -s "$prefix/$f"
done
# lib/ or lib/<multiarch>/, as GNUInstallDirs chose.
for f in libparticula_expr.a libparticula_sph.a libparticula_run.a particulaConfig.cmake \
         particulaTargets.cmake; do
  check "installed $f" bash -c "find '$prefix' -name '$f' | grep -q ."
done
check "configure the consumer" "$cmake" -S "$here/consumer" -B "$tmp/consumer" -G "$generator" \
  -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_COMPILER=$cxx" "-DCMAKE_PREFIX_PATH=$prefix"
check "build the consumer" "$cmake" --build "$tmp/consumer"
check "run the consumer" "$tmp/consumer/consumer"
cat "$tmp/log"

# A case that only the installed cases directory has: the installed program must list it.
cp "$prefix/share/particula/cases/sod.toml" "$prefix/share/particula/cases/installed_only.toml"
check "the installed program lists its installed cases" \
  bash -c "env -u PARTICULA_CASES_DIR '$prefix/bin/particula' list | grep -q '^installed_only '"

[[ $failures -eq 0 ]]
