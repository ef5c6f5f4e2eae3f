#!/usr/bin/env bash
# gaplan merge against hostile shards (issue 14, item 7): each attack exits 2 with one
# line "error: FILE: /json/pointer: what" and nothing on stdout, within 60 s.
# Usage: run_merge_tests.sh GAPLAN
set -u
g="$1"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fails=0
check() { if ! eval "$2"; then echo "FAIL: $1"; fails=$((fails+1)); else echo "ok: $1"; fi; }
# refused NAME WANT FILES...: exit 2, one error line holding WANT, empty stdout.
refused() {
  local name="$1" want="$2"; shift 2
  timeout 60 "$g" merge "$@" > "$tmp/out" 2> "$tmp/err"; local rc=$?
  check "$name: exit 2" "[ $rc -eq 2 ]"
  check "$name: one error line" '[ "$(wc -l < "$tmp/err")" -eq 1 ] && grep -q "^error: " "$tmp/err"'
  check "$name: message '$want'" 'grep -qF -- "$want" "$tmp/err" || { cat "$tmp/err"; false; }'
  check "$name: nothing on stdout" '[ ! -s "$tmp/out" ]'
}
sweep="--runs 3 --rows 20,80 --planner straight,dwa --seed 5 --quiet"
"$g" bench $sweep --json "$tmp/all.json" > /dev/null
"$g" bench $sweep --shard 0/2 --json "$tmp/s0.json" > /dev/null
"$g" bench $sweep --shard 1/2 --json "$tmp/s1.json" > /dev/null
"$g" bench $sweep --shard 1/4 --json "$tmp/q1.json" > /dev/null
"$g" merge "$tmp/s1.json" "$tmp/s0.json" > "$tmp/merged.json"
check "real shards merge" '[ $? -eq 0 ] && [ -s "$tmp/merged.json" ]'
# Edits (python: the file is one line of JSON).
edit() {  # edit IN OUT PYTHON-STATEMENT-ON-d
  python3 -c 'import json,sys
d=json.load(open(sys.argv[1]))
exec(sys.argv[3])
open(sys.argv[2],"w").write(json.dumps(d))' "$1" "$2" "$3"
}
row='d["planners"]["straight"]["rows"][0]'
refused "one shard alone" "s0.json: /shard: shard 1/2 is missing" "$tmp/s0.json"
refused "shard 0/2 with 1/4" "q1.json: /shard/count: 4 shards, but $tmp/s0.json is shard 0/2" "$tmp/s0.json" "$tmp/q1.json"
refused "a shard twice" "s0.json: /shard/index: shard 0/2 is given twice" "$tmp/s0.json" "$tmp/s0.json"
edit "$tmp/s1.json" "$tmp/empty.json" "$row[\"per_run\"] = []"
refused "empty per_run" "empty.json: /planners/straight/rows/0/per_run: has 0 runs; shard 1/2 of 3 runs holds 1" "$tmp/s0.json" "$tmp/empty.json"
edit "$tmp/s1.json" "$tmp/steps.json" "$row[\"per_run\"][0][\"steps\"] += 5"
refused "edited steps" "steps.json: /planners/straight/rows/0/steps/" "$tmp/s0.json" "$tmp/steps.json"
edit "$tmp/s1.json" "$tmp/coll.json" "$row[\"collisions\"][\"avg\"] = 0.5"
refused "edited collisions" "coll.json: /planners/straight/rows/0/collisions/avg: does not match per_run" "$tmp/s0.json" "$tmp/coll.json"
edit "$tmp/s1.json" "$tmp/r99.json" "$row[\"per_run\"][0][\"run\"] = 99"
refused "run 99" "r99.json: /planners/straight/rows/0/per_run/0/run: must be an integer in [0, 2] (got 99)" "$tmp/s0.json" "$tmp/r99.json"
edit "$tmp/s1.json" "$tmp/rm3.json" "$row[\"per_run\"][0][\"run\"] = -3"
refused "run -3" "rm3.json: /planners/straight/rows/0/per_run/0/run: must be an integer in [0, 2] (got -3)" "$tmp/s0.json" "$tmp/rm3.json"
"$g" bench ${sweep/20,80/20,81} --shard 1/2 --json "$tmp/meta.json" > /dev/null  # another sweep's rows
refused "changed row metadata" "meta.json: /planners/straight/rows/1/label: \"81\" is another sweep" "$tmp/s0.json" "$tmp/meta.json"
sed 's/^{/{"seed":5,/' "$tmp/s1.json" > "$tmp/dup.json"
refused "duplicate key" "dup.json: /seed: duplicate key" "$tmp/s0.json" "$tmp/dup.json"
edit "$tmp/s1.json" "$tmp/e300.json" "$row[\"per_run\"][0][\"steps\"] = 1e300"
refused "steps 1e300" "e300.json: /planners/straight/rows/0/per_run/0/steps: must be an integer in [0, 10000000], not 1e+300" "$tmp/s0.json" "$tmp/e300.json"
edit "$tmp/s1.json" "$tmp/r40.json" 'd["runs"] = 2**40'
refused "runs 2^40" "r40.json: /runs: must be an integer in [1, 1000000] (got 1099511627776)" "$tmp/s0.json" "$tmp/r40.json"
"$g" bench ${sweep/--seed 5/--seed 6} --shard 1/2 --json "$tmp/seed.json" > /dev/null  # (an edited seed breaks the checksum)
refused "another seed" "seed.json: /seed: 6 is another sweep" "$tmp/s0.json" "$tmp/seed.json"
# Other sweeps, whole files as gaplan wrote them.
"$g" bench ${sweep/straight,dwa/straight} --shard 1/2 --json "$tmp/planners.json" > /dev/null
refused "another planner list" "planners.json: /planners: planners straight are another sweep" "$tmp/s0.json" "$tmp/planners.json"
"$g" bench ${sweep/--runs 3/--runs 4} --shard 1/2 --json "$tmp/runs4.json" > /dev/null
refused "another run count" "runs4.json: /runs: 4 is another sweep ($tmp/s0.json has 3)" "$tmp/s0.json" "$tmp/runs4.json"
# The checksum: a number no summary holds (a run's min_clearance), edited by hand.
edit "$tmp/s1.json" "$tmp/clear.json" "$row[\"per_run\"][0][\"min_clearance\"] = 1.5"
refused "an edit only the checksum sees" "clear.json: /checksum: fnv1a64:" "$tmp/s0.json" "$tmp/clear.json"
edit "$tmp/s1.json" "$tmp/nosum.json" 'del d["checksum"]'
refused "no checksum" "nosum.json: /checksum: missing" "$tmp/s0.json" "$tmp/nosum.json"
# The same file re-spaced keeps its checksum (it is of the values, not the bytes).
python3 -c 'import json,sys; json.dump(json.load(open(sys.argv[1])), open(sys.argv[2], "w"), indent=2)' "$tmp/s1.json" "$tmp/spaced.json"
"$g" merge "$tmp/s0.json" "$tmp/spaced.json" > /dev/null
check "a re-indented shard still merges" '[ $? -eq 0 ]'
# gaplan report: the table of a merged sweep; a lone shard is refused.
"$g" report "$tmp/merged.json" > "$tmp/report.txt"
check "report prints the merged table" '[ $? -eq 0 ] && grep -q "^planner straight" "$tmp/report.txt" && grep -q "^planner dwa" "$tmp/report.txt" && grep -q "runs 3" "$tmp/report.txt"'
"$g" bench $sweep > "$tmp/bench.txt"
check "report's steps and episodes equal bench's" 'diff <(cut -c1-95 "$tmp/bench.txt") <(cut -c1-95 "$tmp/report.txt") > /dev/null'
timeout 60 "$g" report "$tmp/s0.json" > "$tmp/out" 2> "$tmp/err"; rc=$?
check "report of one shard: exit 2" '[ $rc -eq 2 ] && grep -q "^error: .*s0.json: /shard: shard 0/2 holds part of the sweep; merge the shards first" "$tmp/err" && [ ! -s "$tmp/out" ]'
# Files that are not regular or too large: refused before a byte is read.
mkfifo "$tmp/fifo.json"
refused "a FIFO" "fifo.json: cannot read: not a regular file" "$tmp/s0.json" "$tmp/fifo.json"
refused "/dev/zero" "/dev/zero: cannot read: not a regular file" /dev/zero
refused "a directory" "cannot read: not a regular file" "$tmp"
refused "a missing file" "missing.json: cannot read: no such file" "$tmp/missing.json"
truncate -s 300M "$tmp/huge.json"  # sparse: no disk
refused "a file over 256 MiB" "huge.json: cannot read: larger than the limit of 268435456 bytes" "$tmp/huge.json"
rm -f "$tmp/huge.json"
# 17 million numbers in 34 MB: refused while parsing (peak 540 MB).
python3 -c 'import sys; sys.stdout.write("[" + "0," * 17000000 + "0]")' > "$tmp/values.json"
refused "too many values" "values.json: /15999999: more than 16000000 JSON values in the files of this merge" "$tmp/values.json"
printf '{"suite":"table1","runs":1,"seed":1,"x\\nerror: injected":1}' > "$tmp/newline.json"
refused "a newline in a key" 'newline.json: /x\x0aerror: injected: unknown key' "$tmp/newline.json"
[ $fails -eq 0 ] || { echo "$fails failures"; exit 1; }
