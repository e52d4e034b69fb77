#!/usr/bin/env bash
# Runs one shard of the fuzz corpus (scripts/fuzz_corpus) through `particula run`:
#
#   bash tests/fuzz/run_corpus.sh PARTICULA CORPUS_DIR [SHARD SHARDS]
#
# Input k (the case files in name order, then the lines of sets.tsv) belongs to shard k % SHARDS.
# Each runs on one thread for at most PARTICULA_FUZZ_LIMIT seconds (default 4), then gets SIGTERM
# and 5 s more before SIGKILL.  Allowed: 0 (ran), 2 (refused: one line on stderr, no output
# directory made), 3 (failed: run.json says "failed"), 143 when the limit's SIGTERM stopped a run
# (run.json says "interrupted" once the run had started).  Anything else fails the shard: another
# status, a signal, a hang (still running 5 s after SIGTERM), a sanitizer report.  Prints the count
# of each outcome.
set -u
particula=$(realpath "$1")
corpus=$(realpath "$2")
shard=${3:-0}
shards=${4:-1}
limit=${PARTICULA_FUZZ_LIMIT:-4}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# Huge allocations become std::bad_alloc under AddressSanitizer too, as without it.
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}allocator_may_return_null=1"

declare -A outcomes=()
failures=0
inputs=()
for f in "$corpus"/*.toml; do inputs+=("file:$f"); done
if [[ -f "$corpus/sets.tsv" ]]; then
  n=0
  while IFS= read -r line; do inputs+=("set:$n:$line"); n=$((n + 1)); done <"$corpus/sets.tsv"
fi

fail() {
  failures=$((failures + 1))
  echo "FAIL $1: $2"
  sed 's/^/    /' "$tmp/err" | cut -c1-300 | tail -n 8
}

run_one() { # label args...: one input
  local label=$1
  shift
  local out="$tmp/out"
  rm -rf "$out"
  local start=$SECONDS
  (cd "$tmp" && timeout --preserve-status -k 5 -s TERM "$limit" "$particula" run "$@" --threads 1 -o "$out" \
    >/dev/null 2>"$tmp/err")
  local rc=$?
  local took=$((SECONDS - start))
  if grep -qE 'Sanitizer|runtime error:' "$tmp/err"; then
    fail "$label" "sanitizer report (exit $rc)"
    return
  fi
  case $rc in
  0) outcomes[ran]=$((${outcomes[ran]:-0} + 1)) ;;
  2)
    if [[ $(wc -l <"$tmp/err") -ne 1 ]]; then
      fail "$label" "refused with $(wc -l <"$tmp/err") lines on stderr, not one"
    elif [[ -e "$out" ]]; then
      fail "$label" "refused but the output directory was made"
    else
      outcomes[refused]=$((${outcomes[refused]:-0} + 1))
    fi
    ;;
  3)
    if grep -q '"status": "failed"' "$out/run.json" 2>/dev/null; then
      outcomes[failed]=$((${outcomes[failed]:-0} + 1))
    else
      fail "$label" "exit 3 without a failed run.json"
    fi
    ;;
  143)
    if [[ $took -lt $limit ]]; then
      fail "$label" "exit 143 before the time limit"
    elif [[ -e "$out/run.json" ]] && ! grep -q '"status": "interrupted"' "$out/run.json"; then
      fail "$label" "stopped at the time limit, run.json not \"interrupted\""
    else
      outcomes[time_limit]=$((${outcomes[time_limit]:-0} + 1))
    fi
    ;;
  137) fail "$label" "hang: still running 5 s after SIGTERM" ;;
  *) fail "$label" "exit status $rc" ;;
  esac
}

k=0
for input in "${inputs[@]}"; do
  if [[ $((k % shards)) -eq $shard ]]; then
    case $input in
    file:*) run_one "$(basename "${input#file:}")" "${input#file:}" ;;
    set:*)
      rest=${input#set:}
      IFS=$'\t' read -r -a args <<<"${rest#*:}"
      run_one "sets.tsv line $((${rest%%:*} + 1))" "${args[@]}"
      ;;
    esac
  fi
  k=$((k + 1))
done

summary=""
for o in ran refused failed time_limit; do summary+=" $o ${outcomes[$o]:-0},"; done
echo "fuzz shard $shard/$shards (${#inputs[@]} inputs in all):${summary} failures $failures"
[[ $failures -eq 0 ]]
