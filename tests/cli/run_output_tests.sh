#!/usr/bin/env bash
# Outputs and messages under attack (issue 14, items 3 and 8; docs/cli.md "Outputs"):
# devices, FIFOs and symlinks as outputs, an output that is the input or another
# output, signals during a run, and control characters in messages.
# Usage: run_output_tests.sh GAPLAN
set -u
g="$1"; case "$g" in */*) g=$(cd "$(dirname "$g")" && pwd)/$(basename "$g");; esac  # the tests change folder
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fails=0
check() { if ! eval "$2"; then echo "FAIL: $1"; fails=$((fails+1)); else echo "ok: $1"; fi; }
one_error() { [ "$(wc -l < "$tmp/err")" -eq 1 ] && grep -q "^error: " "$tmp/err"; }
no_temps() { [ -z "$(find "$tmp" -name '*.tmp*' -print -quit)" ]; }

"$g" gen --suite table1 --obstacles 20 --seed 3 --run 1 > "$tmp/s.json"
"$g" run "$tmp/s.json" --quiet --trace "$tmp/t.jsonl" > /dev/null
check "reference trace" '[ -s "$tmp/t.jsonl" ]'

# Write-through: a character device stays one, a FIFO gets the trace as it is made.
# The devices are the test's own (a null device made with mknod as root, and a link
# like /dev/stdout), so a binary with the old bug cannot replace the machine's.
if [ "$(id -u)" -eq 0 ] && mknod -m 666 "$tmp/null" c 1 3 2> /dev/null; then null="$tmp/null"; else null=/dev/null; fi
ln -s /proc/self/fd/1 "$tmp/stdout_link"
"$g" run "$tmp/s.json" --quiet --trace "$null" > /dev/null 2> "$tmp/err"; rc=$?
check "trace to a null device: exit 0, still a device" '[ $rc -eq 0 ] && [ -c "$null" ] && [ ! -s "$tmp/err" ]'
check "trace to a null device: no temporary beside it" '[ -z "$(find "$(dirname "$null")" -maxdepth 1 -name ".null.tmp*" -print -quit)" ]'
mkfifo "$tmp/fifo"
timeout 60 cat "$tmp/fifo" > "$tmp/from_fifo" & reader=$!  # ends if gaplan never opens it
timeout 60 "$g" run "$tmp/s.json" --quiet --trace "$tmp/fifo" > /dev/null 2> "$tmp/err"; rc=$?
wait $reader
check "trace to a FIFO: written through" '[ $rc -eq 0 ] && [ -p "$tmp/fifo" ] && cmp -s "$tmp/t.jsonl" "$tmp/from_fifo"'
"$g" run "$tmp/s.json" --quiet --trace - > "$tmp/stdout" 2> "$tmp/err"; rc=$?
check "trace to -: stdout holds the trace, then the report" \
  '[ $rc -eq 0 ] && head -n -1 "$tmp/stdout" | cmp -s - "$tmp/t.jsonl" && tail -n 1 "$tmp/stdout" | grep -q "planner"'
"$g" run "$tmp/s.json" --quiet --trace "$tmp/stdout_link" > "$tmp/stdout" 2> "$tmp/err"; rc=$?
check "trace to /dev/stdout (a link to /proc/self/fd/1) sent to a file: the file keeps the report too" \
  '[ $rc -eq 0 ] && head -n -1 "$tmp/stdout" | cmp -s - "$tmp/t.jsonl" && tail -n 1 "$tmp/stdout" | grep -q "planner"'
"$g" run "$tmp/s.json" --quiet --svg - --html - > "$tmp/stdout" 2> "$tmp/err"; rc=$?
check "--svg - --html -: refused" '[ $rc -eq 2 ] && one_error && grep -q "the same file" "$tmp/err" && [ ! -s "$tmp/stdout" ]'
"$g" run "$tmp/s.json" --quiet --svg "$null" --html "$null" > /dev/null 2> "$tmp/err"; rc=$?
check "two outputs may share a null device" '[ $rc -eq 0 ] && [ -c "$null" ]'

# A regular file is replaced whole, keeping its permissions.
echo old > "$tmp/keep.svg"; chmod 640 "$tmp/keep.svg"
"$g" run "$tmp/s.json" --quiet --svg "$tmp/keep.svg" > /dev/null
check "replaced file keeps its mode" '[ "$(stat -c %a "$tmp/keep.svg")" = 640 ] && grep -q "<svg" "$tmp/keep.svg"'

# Symlinks are followed: the file they lead to is replaced and the link stays.
mkdir "$tmp/real"
echo old > "$tmp/real/target.jsonl"
ln -s "$tmp/real/target.jsonl" "$tmp/link.jsonl"
"$g" run "$tmp/s.json" --quiet --trace "$tmp/link.jsonl" > /dev/null 2> "$tmp/err"; rc=$?
check "symlink output: link kept, target written" \
  '[ $rc -eq 0 ] && [ -L "$tmp/link.jsonl" ] && cmp -s "$tmp/real/target.jsonl" "$tmp/t.jsonl"'
ln -s "$tmp/nowhere.jsonl" "$tmp/dangling.jsonl"
"$g" run "$tmp/s.json" --quiet --trace "$tmp/dangling.jsonl" > "$tmp/out" 2> "$tmp/err"; rc=$?
check "symlink to nothing: refused" '[ $rc -eq 2 ] && one_error && grep -q "symbolic link to a missing file" "$tmp/err" && [ -L "$tmp/dangling.jsonl" ] && [ ! -e "$tmp/nowhere.jsonl" ] && [ ! -s "$tmp/out" ]'

# An output that is the input: refused before anything is read or written.
cp "$tmp/s.json" "$tmp/s.orig"
ln -s "$tmp/s.json" "$tmp/s_link.json"
ln "$tmp/s.json" "$tmp/s_hard.json"
for spelling in "$tmp/s.json" "$tmp/real/../s.json" "$tmp/s_link.json" "$tmp/s_hard.json"; do
  "$g" run "$tmp/s.json" --quiet --trace "$spelling" > "$tmp/out" 2> "$tmp/err"; rc=$?
  check "output = input ($spelling): refused, input unchanged" \
    '[ $rc -eq 2 ] && one_error && grep -q "names the input file" "$tmp/err" && cmp -s "$tmp/s.json" "$tmp/s.orig" && [ ! -s "$tmp/out" ]'
done
(cd "$tmp" && "$g" run s.json --quiet --html ./s.json > "$tmp/out" 2> "$tmp/err"); rc=$?
check "output = input (relative): refused" '[ $rc -eq 2 ] && one_error && cmp -s "$tmp/s.json" "$tmp/s.orig"'

# Two outputs on one file: refused, the file untouched or not made.
echo precious > "$tmp/x"; cp "$tmp/x" "$tmp/x.orig"
"$g" run "$tmp/s.json" --quiet --svg "$tmp/x" --html "$tmp/x" > "$tmp/out" 2> "$tmp/err"; rc=$?
check "--svg X --html X (X exists): exit 2, X unchanged" \
  '[ $rc -eq 2 ] && one_error && grep -q "names the same file as --svg" "$tmp/err" && cmp -s "$tmp/x" "$tmp/x.orig" && no_temps'
"$g" run "$tmp/s.json" --quiet --svg "$tmp/new" --trace "$tmp/real/../new" > "$tmp/out" 2> "$tmp/err"; rc=$?
check "two outputs on one new path: exit 2, nothing made" '[ $rc -eq 2 ] && one_error && [ ! -e "$tmp/new" ] && no_temps'
"$g" run "$tmp/s.json" --quiet --trace "$tmp/real" > "$tmp/out" 2> "$tmp/err"; rc=$?
check "output is a folder: refused" '[ $rc -eq 2 ] && one_error && grep -q "is a directory" "$tmp/err"'
"$g" run "$tmp/s.json" --quiet --trace "$tmp/no/such/t.jsonl" > "$tmp/out" 2> "$tmp/err"; rc=$?
check "output in a missing folder: refused" '[ $rc -eq 2 ] && one_error && grep -q "no such folder" "$tmp/err" && [ ! -s "$tmp/out" ]'
if "$g" bench --help > /dev/null 2>&1; then
  "$g" bench --runs 1 --rows 20 --planner straight --quiet --json "$tmp/b.json" --convergence-svg "$tmp/b.json" \
    > "$tmp/out" 2> "$tmp/err"; rc=$?
  check "bench --json X --convergence-svg X: refused before the runs" \
    '[ $rc -eq 2 ] && one_error && [ ! -e "$tmp/b.json" ] && [ ! -s "$tmp/out" ]'
  "$g" bench --runs 1 --rows 20 --planner straight --quiet --json "$null" > /dev/null 2> "$tmp/err"; rc=$?
  check "bench --json to a null device" '[ $rc -eq 0 ] && [ -c "$null" ]'
fi

# A signal during a run removes the temporary files and leaves the targets alone.
# (env resets SIGINT, which a shell ignores in background jobs; an ignored signal stays ignored.)
python3 - "$tmp/long.json" <<'EOF'
import json, sys
# The goal is inside a standing disc: the run lasts its max_steps.
s = {"format": "gaplan-scenario/1", "world": {"min": [0, 0], "max": [100, 100]},
     "robot": {"start": [5, 50], "goal": [90, 50]}, "time_step": 0.1, "max_steps": 10000000,
     "obstacles": [{"radius": 6, "position": [90, 50], "velocity": [0, 0]}]}
json.dump(s, open(sys.argv[1], "w"))
EOF
for sig in INT TERM; do
  echo precious > "$tmp/sig.html"; cp "$tmp/sig.html" "$tmp/sig.orig"
  env --default-signal=INT "$g" run "$tmp/long.json" --quiet --trace "$tmp/sig.jsonl" --html "$tmp/sig.html" \
    --svg "$tmp/sig.svg" --max-steps-budget 10000000 --max-memory 1125899906842624 > /dev/null 2>&1 & pid=$!
  sleep 1.5
  temps_during=$(find "$tmp" -name '*.tmp*' | wc -l)
  kill -s $sig $pid; wait $pid; rc=$?
  check "SIG$sig: killed by it, no temporaries, outputs untouched" \
    '[ $rc -gt 128 ] && [ "$temps_during" -eq 3 ] && no_temps && cmp -s "$tmp/sig.html" "$tmp/sig.orig" && [ ! -e "$tmp/sig.jsonl" ] && [ ! -e "$tmp/sig.svg" ]'
done

# Messages: control characters in keys, names and paths are escaped, one line each.
printf '{"format": "gaplan-scenario/1", "world": {"min": [0, 0], "max": [100, 100]}, "robot": {"start": [5, 50], "goal": [90, 50]}, "bad\\nerror: fake": 1}' > "$tmp/nl_key.json"
"$g" run "$tmp/nl_key.json" 2> "$tmp/err"; rc=$?
check "newline in a key: one line" '[ $rc -eq 2 ] && one_error && grep -qF "/bad\\nerror: fake: unknown key" "$tmp/err"'
printf '{"format": "gaplan-scenario/1", "world": {"min": [0, 0], "max": [100, 100]}, "robot": {"start": [5, 50], "goal": [90, 50]}, "a\\u0000tail": 1}' > "$tmp/nul_key.json"
"$g" run "$tmp/nul_key.json" 2> "$tmp/err"; rc=$?
check "NUL in a key: not cut" '[ $rc -eq 2 ] && one_error && grep -qF "/a\\x00tail: unknown key" "$tmp/err"'
printf '{"format": "gaplan-scenario/1", "world": {"min": [0, 0], "max": [100, 100]}, "robot": {"start": [5, 50], "goal": [90, 50]}, "tab\\there\\u001b[2J": 1}' > "$tmp/ctl_key.json"
"$g" run "$tmp/ctl_key.json" 2> "$tmp/err"; rc=$?
check "tab and ESC in a key: escaped" '[ $rc -eq 2 ] && one_error && grep -qF "/tab\\x09here\\x1b[2J: unknown key" "$tmp/err"'
"$g" run "$tmp/s.json" --param $'no\nerror: fake=1' 2> "$tmp/err"; rc=$?
check "newline in a --param name: one line" '[ $rc -eq 2 ] && one_error && grep -qF "no\\nerror: fake" "$tmp/err"'
"$g" run "$tmp/s.json" --planner $'no\nerror: fake' 2> "$tmp/err"; rc=$?
check "newline in a --planner name: one line" '[ $rc -eq 2 ] && one_error && grep -qF "no\\nerror: fake" "$tmp/err"'
"$g" run "$tmp/"$'a\nerror: fake.json' 2> "$tmp/err"; rc=$?
check "newline in a path: one line" '[ $rc -eq 2 ] && one_error && grep -qF "a\\nerror: fake.json" "$tmp/err"'
"$g" run "$tmp/s.json" --trace "$tmp/no/"$'x\ny' 2> "$tmp/err"; rc=$?
check "newline in an output path: one line" '[ $rc -eq 2 ] && one_error'
"$g" run "$tmp/s.json" --seed $'1\nerror: fake' 2> "$tmp/err"; rc=$?
check "newline in a flag's value: one line" '[ $rc -eq 2 ] && one_error'
if "$g" bench --help > /dev/null 2>&1; then
  "$g" bench --runs 1 --rows 20 --planner $'no\nerror: fake' 2> "$tmp/err" > /dev/null; rc=$?
  check "newline in a bench --planner: one line" '[ $rc -eq 2 ] && one_error'
fi

# Out of memory names the input. Under a 1 GB address-space limit (skipped where the
# binary cannot start under one, as with ASan) the GA's map of 1001 x 1001 cells x 502
# layers (2 GB, admitted by a raised --max-memory) cannot be had.
printf '{"format": "gaplan-scenario/1", "world": {"min": [0, 0], "max": [2000, 2000]}, "robot": {"start": [1000, 1000], "goal": [1900, 1000], "sensor_range": 500}, "max_steps": 5, "planner": {"name": "ga", "params": {"layers": 0}}}' > "$tmp/oom.json"
if (ulimit -v 1000000 && "$g" --version) > /dev/null 2>&1; then
  (ulimit -v 1000000 && timeout 120 "$g" run "$tmp/oom.json" --quiet --max-memory 100000000000) > /dev/null 2> "$tmp/err"; rc=$?
  check "out of memory names the file" '[ $rc -eq 2 ] && one_error && grep -q "^error: .*oom.json: " "$tmp/err"'
fi

check "no temporary file left anywhere" no_temps
echo "$fails failures"
[ "$fails" -eq 0 ]
