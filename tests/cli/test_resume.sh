#!/usr/bin/env bash
# particula resume: a run stopped by SIGTERM continues to the same outputs; a damaged newest
# checkpoint is passed over (and said so) for the older; --set time.end extends a finished run;
# any other --set is refused with exit 2; at most two checkpoints are kept.
set -u
particula=$(realpath "$1")
here=$(dirname "$(realpath "$0")")
source "$here/check.sh"

args=(continuity_sine --set particles.count=400 --set time.dt=0.002 --set time.end=1
  --set 'output.times=[0.25,0.5,0.75]' --set 'output.checkpoint_every="0.1"' --set output.csv=true)
"$particula" run "${args[@]}" -o "$tmp/ref" >/dev/null 2>&1

# SIGTERM while stepping: a checkpoint of the state reached, exit 143, and resume finishes it.
"$particula" run "${args[@]}" -o "$tmp/term" >/dev/null 2>&1 &
pid=$!
for _ in $(seq 300); do compgen -G "$tmp/term/checkpoint_*.state" >/dev/null && break; sleep 0.05; done
kill -TERM $pid
wait $pid
check "SIGTERM stops the run with 143" test $? -eq 143
check "the stopped run left a checkpoint" compgen -G "$tmp/term/checkpoint_*.state"
check "resume finishes it" "$particula" resume "$tmp/term"
check "to the outputs of the uninterrupted run" /usr/bin/python3 "$here/run_files.py" compare "$tmp/ref" "$tmp/term"
check "two checkpoints are kept" test "$(ls "$tmp/term"/checkpoint_*.state | wc -l)" -eq 2

# A finished run: nothing to do; other keys refused; time.end extends it.
check "resume of a finished run has nothing to do" "$particula" resume "$tmp/term"
"$particula" resume "$tmp/term" --set particles.count=10 >/dev/null 2>"$tmp/err"
check "another key is refused with 2" test $? -eq 2
check "naming the key" grep -q "particles.count=10: a resumed run keeps its case" "$tmp/err"
"$particula" resume "$tmp/term" --set time.end=0.5 >/dev/null 2>"$tmp/err"
check "an earlier end is refused with 2" test $? -eq 2
# The extended run equals a run to the later end that also stops at the first end.
"$particula" run "${args[@]}" --set time.end=1.5 --set 'output.times=[0.25,0.5,0.75,1]' \
  -o "$tmp/long" >/dev/null 2>&1
cp -r "$tmp/term" "$tmp/extended"
check "time.end extends a finished run" "$particula" resume "$tmp/extended" --set time.end=1.5
check "to the outputs of a run to the later end" \
  /usr/bin/python3 "$here/run_files.py" compare --ignore-case "$tmp/long" "$tmp/extended"

# A damaged newest checkpoint: the older one is used, and the program says so.
cp -r "$tmp/term" "$tmp/damaged"
newest=$(ls "$tmp/damaged"/checkpoint_*.state | tail -1)
printf 'X' | dd of="$newest" bs=1 seek=200 conv=notrunc 2>/dev/null
"$particula" resume "$tmp/damaged" >/dev/null 2>"$tmp/err"
check "a damaged checkpoint is passed over" test $? -eq 0
check "and named" grep -q "checksum does not match); resuming from the older" "$tmp/err"
check "the older one gives the same run" /usr/bin/python3 "$here/run_files.py" compare "$tmp/ref" "$tmp/damaged"
truncate -s 100 "$tmp/damaged"/checkpoint_*.state
"$particula" resume "$tmp/damaged" >/dev/null 2>"$tmp/err"
check "no valid checkpoint: exit 2" test $? -eq 2
mkdir "$tmp/empty"
"$particula" resume "$tmp/empty" >/dev/null 2>"$tmp/err"
check "no checkpoint at all: exit 2" test $? -eq 2
finish
