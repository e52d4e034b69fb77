# Shared by the CLI test scripts (sourced): a scratch directory removed at exit, and
# check DESCRIPTION COMMAND... which runs the command, prints ok/FAIL (with its output on
# failure) and counts; finish prints the plain "N passed, N failed" line and sets the status.
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
passed=0
check() { # description, command...
  local what=$1
  shift
  if "$@" >"$tmp/log" 2>&1; then
    echo "ok   $what"; passed=$((passed + 1))
  else
    echo "FAIL $what"; cat "$tmp/log"; failures=$((failures + 1))
  fi
}
finish() {
  echo "$passed passed, $failures failed"
  [[ $failures -eq 0 ]]
}
