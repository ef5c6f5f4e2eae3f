#!/usr/bin/env bash
# Command-line tests: exit codes, messages, determinism. Usage: run_cli_tests.sh GAPLAN DATA_DIR
set -u
g="$1"; data="$2"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fails=0
check() { if ! eval "$2"; then echo "FAIL: $1"; fails=$((fails+1)); else echo "ok: $1"; fi; }
"$g" gen --suite table1 --obstacles 20 --seed 3 --run 1 > "$tmp/s.json"
check "gen writes a scenario" '[ -s "$tmp/s.json" ]'
"$g" run "$tmp/s.json" --trace "$tmp/t1.jsonl" --json > "$tmp/r1.json"
check "run exits 0" '[ $? -eq 0 ]'
"$g" run "$tmp/s.json" --trace "$tmp/t2.jsonl" --json > "$tmp/r2.json"
check "same seed same trace" 'cmp -s "$tmp/t1.jsonl" "$tmp/t2.jsonl"'
check "json has the fields" 'grep -q "\"reached\"" "$tmp/r1.json" && grep -q "\"plan_ms\"" "$tmp/r1.json" && grep -q "\"min_clearance\"" "$tmp/r1.json"'
"$g" run "$tmp/s.json" --seed 99 --trace "$tmp/t3.jsonl" > /dev/null
check "another seed another trace" '! cmp -s "$tmp/t1.jsonl" "$tmp/t3.jsonl"'
# Every bad input: exit 2, one error line, no output file.
for f in "$data"/bad/*.json; do
  want=$(head -c 200 "${f%.json}.expect")
  "$g" run "$f" --trace "$tmp/bad.jsonl" > "$tmp/out" 2> "$tmp/err"; rc=$?
  got=$(cat "$tmp/err")
  check "bad $(basename "$f"): exit 2" '[ $rc -eq 2 ]'
  check "bad $(basename "$f"): one error line" '[ "$(wc -l < "$tmp/err")" -eq 1 ] && grep -q "^error: " "$tmp/err"'
  check "bad $(basename "$f"): message '"'$want'"'" 'grep -qF -- "$want" "$tmp/err"'
  check "bad $(basename "$f"): no output" '[ ! -e "$tmp/bad.jsonl" ] && [ ! -s "$tmp/out" ]'
done
"$g" run "$tmp/missing.json" 2> "$tmp/err"; rc=$?
check "missing file: exit 2" '[ $rc -eq 2 ] && grep -q "^error: .*missing.json: cannot read" "$tmp/err"'
"$g" run "$tmp" 2> "$tmp/err"; rc=$?
check "directory: exit 2" '[ $rc -eq 2 ] && grep -q "not a regular file" "$tmp/err"'
"$g" run /dev/zero 2> "$tmp/err"; rc=$?
check "/dev/zero: exit 2" '[ $rc -eq 2 ] && grep -q "not a regular file" "$tmp/err"'
"$g" run "$tmp/s.json" --planner nosuch 2> "$tmp/err"; rc=$?
check "unknown planner: exit 2" '[ $rc -eq 2 ] && grep -q "unknown planner" "$tmp/err"'
"$g" run "$tmp/s.json" --param nosuch=1 2> "$tmp/err"; rc=$?
check "unknown param: exit 2" '[ $rc -eq 2 ] && grep -q "nosuch: unknown parameter" "$tmp/err"'
"$g" frobnicate 2> "$tmp/err"; rc=$?
check "unknown command: exit 2" '[ $rc -eq 2 ] && grep -q "^error: " "$tmp/err"'
head -c 3000 /dev/urandom > "$tmp/junk.json"
"$g" run "$tmp/junk.json" 2> "$tmp/err"; rc=$?
check "binary junk: exit 2" '[ $rc -eq 2 ] && [ "$(wc -l < "$tmp/err")" -eq 1 ]'
python3 -c 'print("["*100000 + "]"*100000)' > "$tmp/deep.json" 2>/dev/null || printf '%*s' 100000 '' | tr ' ' '[' > "$tmp/deep.json"
"$g" run "$tmp/deep.json" 2> "$tmp/err"; rc=$?
check "deep nesting: exit 2" '[ $rc -eq 2 ] && grep -q "nested deeper" "$tmp/err"'
[ $fails -eq 0 ] || { echo "$fails failures"; exit 1; }
