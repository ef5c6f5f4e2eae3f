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
# The seed reaches the planner: on 200 obstacles the GA's draws change its paths (on
# 20, every seed finds the same straight crossing, so the traces agree).
"$g" gen --suite table1 --obstacles 200 --seed 3 --run 1 > "$tmp/s200.json"
"$g" run "$tmp/s200.json" --trace "$tmp/t200a.jsonl" > /dev/null
"$g" run "$tmp/s200.json" --seed 99 --trace "$tmp/t3.jsonl" > /dev/null
check "another seed another trace" '! cmp -s "$tmp/t200a.jsonl" "$tmp/t3.jsonl"'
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
"$g" run > "$tmp/out" 2> "$tmp/err"; rc=$?
check "run without a file: exit 2, one line with a usage hint" '[ $rc -eq 2 ] && [ "$(wc -l < "$tmp/err")" -eq 1 ] && grep -q "^error: run: no scenario file; usage: gaplan run SCENARIO.json" "$tmp/err" && [ ! -s "$tmp/out" ]'
check "subcommand help shows defaults" '"$g" bench --help | grep -q -- "--runs INT:INT in \[1 - 1000000\]=30" && "$g" gen --help | grep -q -- "--obstacles INT:INT in \[0 - 1000000\]=80"'
"$g" run "$tmp/missing.json" 2> "$tmp/err"; rc=$?
check "missing file: exit 2" '[ $rc -eq 2 ] && grep -q "^error: .*missing.json: cannot read" "$tmp/err"'
"$g" run "$tmp" 2> "$tmp/err"; rc=$?
check "directory: exit 2" '[ $rc -eq 2 ] && grep -q "not a regular file" "$tmp/err"'
"$g" run /dev/zero 2> "$tmp/err"; rc=$?
check "/dev/zero: exit 2" '[ $rc -eq 2 ] && grep -q "not a regular file" "$tmp/err"'
"$g" run "$tmp/s.json" --planner nosuch 2> "$tmp/err"; rc=$?
check "unknown planner: exit 2" '[ $rc -eq 2 ] && grep -q "unknown planner" "$tmp/err"'
"$g" run "$tmp/s.json" --param nosuch=1 2> "$tmp/err"; rc=$?
check "unknown param: exit 2" '[ $rc -eq 2 ] && grep -q "^error: --param nosuch=1: unknown parameter of planner ga" "$tmp/err"'
"$g" run "$tmp/s.json" --param population=2 2> "$tmp/err"; rc=$?
check "param out of range names the flag" '[ $rc -eq 2 ] && grep -qx "error: --param population=2: must be in \[4, 1000\] (got 2)" "$tmp/err"'
"$g" run "$tmp/s.json" --param population=0x10 2> "$tmp/err"; rc=$?
check "hex param refused" '[ $rc -eq 2 ] && grep -q "population=0x10: must be an integer" "$tmp/err"'
"$g" frobnicate 2> "$tmp/err"; rc=$?
check "unknown command: exit 2" '[ $rc -eq 2 ] && grep -q "^error: " "$tmp/err"'
head -c 3000 /dev/urandom > "$tmp/junk.json"
"$g" run "$tmp/junk.json" 2> "$tmp/err"; rc=$?
check "binary junk: exit 2" '[ $rc -eq 2 ] && [ "$(wc -l < "$tmp/err")" -eq 1 ]'
python3 -c 'print("["*100000 + "]"*100000)' > "$tmp/deep.json" 2>/dev/null || printf '%*s' 100000 '' | tr ' ' '[' > "$tmp/deep.json"
"$g" run "$tmp/deep.json" 2> "$tmp/err"; rc=$?
check "deep nesting: exit 2" '[ $rc -eq 2 ] && grep -q "nested deeper" "$tmp/err"'
# Reliability (docs/bad-inputs.md): a file over the size limit is refused before it is read
# (sparse, so it takes no disk), a FIFO does not hang, and no partial trace is left.
truncate -s 1100M "$tmp/huge.json"
"$g" run "$tmp/huge.json" --trace "$tmp/huge.jsonl" 2> "$tmp/err"; rc=$?
check "huge file: exit 2" '[ $rc -eq 2 ] && grep -q "larger than the limit of 1073741824 bytes" "$tmp/err" && [ ! -e "$tmp/huge.jsonl" ]'
rm -f "$tmp/huge.json"
mkfifo "$tmp/fifo.json"
timeout 10 "$g" run "$tmp/fifo.json" 2> "$tmp/err"; rc=$?
check "fifo: exit 2" '[ $rc -eq 2 ] && grep -q "not a regular file" "$tmp/err"'
# Determinism for several planners: the same seed gives the same trace, byte for byte.
for p in ga ga-paper straight; do
  "$g" run "$tmp/s.json" --planner "$p" --trace "$tmp/p1.jsonl" > /dev/null
  "$g" run "$tmp/s.json" --planner "$p" --trace "$tmp/p2.jsonl" > /dev/null
  check "same seed same trace: $p" '[ -s "$tmp/p1.jsonl" ] && cmp -s "$tmp/p1.jsonl" "$tmp/p2.jsonl"'
done
# bench: the JSON does not depend on --jobs, apart from timings (plan_ms).
if "$g" bench --help > /dev/null 2>&1; then
  "$g" bench --runs 2 --rows 20 --planner ga,straight --jobs 1 --json "$tmp/b1.json" --quiet > /dev/null
  "$g" bench --runs 2 --rows 20 --planner ga,straight --jobs 2 --json "$tmp/b2.json" --quiet > /dev/null
  strip='import json,sys
def s(o):
    if isinstance(o, dict): return {k: s(v) for k, v in o.items() if not k.endswith("_ms") and k not in ("jobs", "wall_s", "elapsed_s", "host", "date", "checksum")}  # the checksum covers the timings
    if isinstance(o, list): return [s(v) for v in o]
    return o
print(json.dumps(s(json.load(open(sys.argv[1]))), sort_keys=True))'
  check "bench --jobs 1 and --jobs 2 agree" '[ -s "$tmp/b1.json" ] && [ "$(python3 -c "$strip" "$tmp/b1.json")" = "$(python3 -c "$strip" "$tmp/b2.json")" ]'
  # Shards merge into exactly the unsharded result (timings aside).
  "$g" bench --runs 3 --rows 20,80 --planner ga,straight --json "$tmp/all.json" --quiet > /dev/null
  "$g" bench --runs 3 --rows 20,80 --planner ga,straight --shard 0/2 --json "$tmp/s0.json" --quiet > /dev/null
  "$g" bench --runs 3 --rows 20,80 --planner ga,straight --shard 1/2 --json "$tmp/s1.json" --quiet > /dev/null
  "$g" merge "$tmp/s1.json" "$tmp/s0.json" > "$tmp/merged.json"
  check "merge of shards equals the whole sweep" '[ -s "$tmp/merged.json" ] && [ "$(python3 -c "$strip" "$tmp/all.json")" = "$(python3 -c "$strip" "$tmp/merged.json")" ]'
  "$g" merge "$tmp/s0.json" "$tmp/s0.json" > "$tmp/out" 2> "$tmp/err"; rc=$?
  check "merge refuses a shard twice" '[ $rc -eq 2 ] && grep -q "^error: .*s0.json: /shard/index: shard 0/2 is given twice" "$tmp/err" && [ ! -s "$tmp/out" ]'
  "$g" merge "$tmp/missing.json" > "$tmp/out" 2> "$tmp/err"; rc=$?
  check "merge of a missing file: exit 2" '[ $rc -eq 2 ] && grep -q "^error: " "$tmp/err"'
fi
# Static maps (issue 15): import-map, the static suites' files, shortest paths in bench.
maps="$(cd "$data/../.." && pwd)/data/maps"
"$g" import-map "$maps/rooms.yaml" --png "$tmp/rooms.png" > "$tmp/out" 2> "$tmp/err"; rc=$?
check "import-map prints the size and the shares" '[ $rc -eq 0 ] && grep -qx "size: 400 x 240 cells, 20 x 12 m, resolution 0.05 m" "$tmp/out" && grep -q "^cells: free [0-9]* ([0-9.]* %), occupied" "$tmp/out"'
check "import-map writes a PNG" '[ "$(head -c 4 "$tmp/rooms.png" | tail -c 3)" = "PNG" ]'
"$g" import-map "$data/bad/maps/thresholds.yaml" --png "$tmp/bad.png" > "$tmp/out" 2> "$tmp/err"; rc=$?
check "import-map of a bad map: exit 2, one line, no picture" '[ $rc -eq 2 ] && [ "$(wc -l < "$tmp/err")" -eq 1 ] && grep -q "^error: .*thresholds.yaml: free_thresh: must be <= occupied_thresh" "$tmp/err" && [ ! -e "$tmp/bad.png" ] && [ ! -s "$tmp/out" ]'
"$g" gen --suite clutter --row fill25 --run 2 --out "$tmp/c1.json"
"$g" gen --suite clutter --row fill25 --run 2 --out "$tmp/c2.json"
check "gen clutter writes the map beside the scenario" 'grep -q "\"static_map\": \"c1.map.yaml\"" "$tmp/c1.json" && [ -s "$tmp/c1.map.pgm" ] && grep -q "image: c1.map.pgm" "$tmp/c1.map.yaml"'
check "gen clutter: same seed, same bytes" 'cmp -s "$tmp/c1.map.pgm" "$tmp/c2.map.pgm" && [ "$(sed s/c1/c2/ "$tmp/c1.json")" = "$(cat "$tmp/c2.json")" ]'
"$g" run "$tmp/c1.json" --planner straight --json > "$tmp/out"; rc=$?
check "a generated clutter world runs" '[ $rc -eq 0 ] && grep -q "\"reached\"" "$tmp/out"'
"$g" gen --suite clutter > "$tmp/out" 2> "$tmp/err"; rc=$?
check "gen clutter without --out: exit 2" '[ $rc -eq 2 ] && grep -q "give --out FILE.json" "$tmp/err" && [ ! -s "$tmp/out" ]'
for args in "--suite table1 --row fill30" "--suite clutter --obstacles 20 --out $tmp/x.json" "--suite rooms --scene biwi_eth" \
            "--suite crowds --scene biwi_eth --maps $maps" "--suite scale --data $tmp"; do
  "$g" gen $args > "$tmp/out" 2> "$tmp/err"; rc=$?
  check "gen $args: refused, not ignored" '[ $rc -eq 2 ] && [ "$(wc -l < "$tmp/err")" -eq 1 ] && grep -q "^error: gen --suite .* is for .* only$" "$tmp/err" && [ ! -s "$tmp/out" ] && [ ! -e "$tmp/x.json" ]'
done
"$g" gen --suite rooms --row 12 --run 1 --maps "$maps" --out "$tmp/r.json"
"$g" run "$tmp/r.json" --planner straight --json > "$tmp/out"; rc=$?
check "gen rooms names the map relative to the scenario, and it runs" '[ $rc -eq 0 ] && grep -q "\"static_map\": \"[^/]*/.*rooms.yaml\"" "$tmp/r.json"'
"$g" bench --suite clutter --runs 1 --planner straight --quiet --json "$tmp/cb.json" > "$tmp/out"
check "bench clutter has the shortest path" 'grep -q "^shortest collision-free path" "$tmp/out" && grep -q "\"shortest_steps\"" "$tmp/cb.json"'
"$g" merge "$tmp/cb.json" > "$tmp/out"; rc=$?
check "a clutter bench merges" '[ $rc -eq 0 ] && grep -q "\"shortest_length\"" "$tmp/out"'
# gen --robot/--sensing write the scenario bench runs with those flags: the run of the
# file has bench's steps and contacts for that run.
"$g" gen --suite table1 --obstacles 80 --seed 7 --run 1 --robot unicycle --sensing noisy > "$tmp/un.json"
"$g" run "$tmp/un.json" --json > "$tmp/un_run.json"
"$g" bench --suite table1 --rows 80 --runs 2 --seed 7 --robot unicycle --sensing noisy --quiet --json "$tmp/un_bench.json" > /dev/null
check "gen --robot unicycle --sensing noisy is bench's run" 'grep -q "\"model\": \"unicycle\"" "$tmp/un.json" && grep -q "\"velocity\": \"estimated\"" "$tmp/un.json" && [ "$(/usr/bin/python3 -c "import json,sys; r=json.load(open(sys.argv[1])); print(r[\"steps\"], r[\"collisions\"])" "$tmp/un_run.json")" = "$(/usr/bin/python3 -c "import json,sys; r=json.load(open(sys.argv[1]))[\"planners\"][\"ga\"][\"rows\"][0][\"per_run\"][1]; print(r[\"steps\"], r[\"collisions\"])" "$tmp/un_bench.json")" ]'
"$g" gen --suite table1 --robot tank > "$tmp/out" 2> "$tmp/err"; rc=$?
check "gen --robot tank: exit 2" '[ $rc -eq 2 ] && grep -q "^error: " "$tmp/err" && [ ! -s "$tmp/out" ]'
# A NaN slips past a range check (every comparison with it is false): refused by name.
"$g" tracker-error --step nan > "$tmp/out" 2> "$tmp/err"; rc=$?
check "tracker-error --step nan: exit 2, nothing printed" '[ $rc -eq 2 ] && grep -qx "error: --step: must be a number in \[0.001, 100\] (got nan)" "$tmp/err" && [ ! -s "$tmp/out" ]'
"$g" tracker-error --noise 0,nan > "$tmp/out" 2> "$tmp/err"; rc=$?
check "tracker-error --noise nan: exit 2" '[ $rc -eq 2 ] && grep -q "^error: --noise: must be a number" "$tmp/err" && [ ! -s "$tmp/out" ]'
# A convergence row the suite does not have is refused before the runs; a run whose
# picture cannot be drawn prints no table before its error.
"$g" bench --runs 1 --jobs 1 --quiet --planner ga --rows 20 --convergence-row 99 --convergence-svg "$tmp/cv.svg" > "$tmp/out" 2> "$tmp/err"; rc=$?
check "bench --convergence-row 99: exit 2, no table" '[ $rc -eq 2 ] && grep -qx "error: --convergence-row: the suite table1 has no row \"99\" (its rows: 20)" "$tmp/err" && [ ! -s "$tmp/out" ] && [ ! -e "$tmp/cv.svg" ]'
"$g" bench --runs 1 --jobs 1 --quiet --planner straight --rows 20 --convergence-svg "$tmp/cv.svg" > "$tmp/out" 2> "$tmp/err"; rc=$?
check "bench --convergence-svg without a GA: exit 2, no table" '[ $rc -eq 2 ] && grep -q "no planner in the run has generations" "$tmp/err" && [ ! -s "$tmp/out" ] && [ ! -e "$tmp/cv.svg" ]'
# The summary line stays one line whatever the scenario's name holds.
"$g" gen --suite table1 --obstacles 20 --run 0 | /usr/bin/python3 -c "import json,sys; d=json.load(sys.stdin); d['name']='two\nlines\x1b[31m'; print(json.dumps(d))" > "$tmp/ctl.json"
"$g" run "$tmp/ctl.json" --planner straight > "$tmp/out"; rc=$?
check "run summary escapes the name" '[ $rc -eq 0 ] && [ "$(wc -l < "$tmp/out")" -eq 1 ] && grep -qF "two\\nlines\\x1b[31m: planner straight" "$tmp/out"'
# A unicycle in a 0.1 s map world that drove at a wall corner (a way on that could not
# stop) cut it by 2.4 cm; braking to rest stopped it 3 mm short, where it stayed, its
# tracker aiming past the corner. It must arrive, touching nothing.
"$g" run "$data/robot/unicycle_corner.json" --json > "$tmp/corner.json"; rc=$?
check "a unicycle at a wall corner arrives without a contact" '[ $rc -eq 0 ] && [ "$(/usr/bin/python3 -c "import json,sys; r=json.load(open(sys.argv[1])); print(r[\"reached\"], r[\"collisions\"])" "$tmp/corner.json")" = "True 0" ]'
[ $fails -eq 0 ] || { echo "$fails failures"; exit 1; }
