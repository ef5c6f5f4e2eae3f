#!/usr/bin/env bash
# The resource budget (issue 14, items 4 and 6; docs/bad-inputs.md#the-resource-budget):
# every attack ends with exit 0, or exit 2 and one line naming the limit and the value,
# and within 2 GB where /usr/bin/time can tell. Usage: run_budget_tests.sh GAPLAN
set -u
g="$1"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fails=0
check() { if ! eval "$2"; then echo "FAIL: $1"; fails=$((fails+1)); else echo "ok: $1"; fi; }
timed=""; [ -x /usr/bin/time ] && timed="/usr/bin/time -f %M -o $tmp/rss"
# Under AddressSanitizer the peak RSS holds its shadow memory and quarantine, not the
# program's own: the 2 GB check is for plain builds (the sanitizer presets set these).
if [ -n "${ASAN_OPTIONS:-}${TSAN_OPTIONS:-}" ]; then timed=""; echo "sanitized build: peak RSS not checked"; fi
# ran NAME ARGS...: exit 0 and a peak RSS below 2 GB.
ran() {
  local name="$1"; shift
  rm -f "$tmp/rss"
  timeout 120 $timed "$g" "$@" > "$tmp/out" 2> "$tmp/err"; local rc=$?
  check "$name: exit 0" "[ $rc -eq 0 ] || { cat $tmp/err; false; }"
  [ -s "$tmp/rss" ] && check "$name: below 2 GB ($(tail -1 "$tmp/rss") KB)" '[ "$(tail -1 "$tmp/rss")" -lt 2000000 ]'
}
# refused NAME WANT ARGS...: exit 2, one error line holding WANT, nothing on stdout.
refused() {
  local name="$1" want="$2"; shift 2
  timeout 60 "$g" "$@" > "$tmp/out" 2> "$tmp/err"; local rc=$?
  check "$name: exit 2" "[ $rc -eq 2 ]"
  check "$name: one error line" '[ "$(wc -l < "$tmp/err")" -eq 1 ] && grep -q "^error: " "$tmp/err"'
  check "$name: message '$want'" 'grep -qF -- "$want" "$tmp/err" || { cat "$tmp/err"; false; }'
  check "$name: nothing on stdout" '[ ! -s "$tmp/out" ]'
}
w='"world": {"min": [0, 0], "max": [100, 100]}, '
scenario() { printf '{"format": "gaplan-scenario/1", %s}' "$2" > "$tmp/$1.json"; }

# Item 4: the oracle. An empty 5000 x 5000 world took 4.1 GB (30 steps) and ran out at
# 6.6 GB (100 steps) in grid offsets; a disc of radius 1e9 re-searched 4M nodes a cycle.
scenario empty30 '"world": {"min": [0, 0], "max": [5000, 5000]}, "robot": {"start": [1, 1], "goal": [4999, 4999]}, "max_steps": 30, "planner": {"name": "oracle"}'
ran "oracle, empty 5000 x 5000 world, 30 steps" run "$tmp/empty30.json" --quiet
scenario empty100 '"world": {"min": [0, 0], "max": [5000, 5000]}, "robot": {"start": [1, 1], "goal": [4999, 4999]}, "max_steps": 100, "planner": {"name": "oracle"}'
ran "oracle, empty 5000 x 5000 world, 100 steps" run "$tmp/empty100.json" --quiet
scenario disc "$w"'"robot": {"start": [5.5, 50], "goal": [94.5, 50]}, "obstacles": [{"id": 1, "position": [50, 50], "radius": 1e9, "velocity": [0, 0]}], "planner": {"name": "oracle"}'
ran "oracle, inside a disc of radius 1e9" run "$tmp/disc.json" --quiet
# The scale suite's own 10^5-obstacle scenario (5.6 GB before).
"$g" gen --suite scale --obstacles 100000 --seed 1 --run 0 > "$tmp/scale.json"
ran "oracle, scale suite, 10^5 obstacles" run "$tmp/scale.json" --planner oracle --quiet --json
check "oracle, scale suite: reaches the goal" 'grep -q "\"reached\": *true" "$tmp/out"'
refused "oracle, scale suite under a 1 GB budget" "planner oracle: 401 cycles x 100000 obstacles" \
  run "$tmp/scale.json" --planner oracle --max-memory 1000000000

# Item 6: steps, dwa's rollout, the GA's map and plan, bench rows.
scenario long "$w"'"robot": {"start": [5.5, 50], "goal": [94.5, 50]}, "obstacles": [{"id": 1, "position": [94.5, 50], "radius": 5, "velocity": [0, 0]}], "max_steps": 10000000'
refused "max_steps 10^7, unreachable goal" "/max_steps: 10000000 steps, more than the step budget of 20000 (--max-steps-budget raises it)" \
  run "$tmp/long.json" --trace "$tmp/long.jsonl" --html "$tmp/long.html"
check "max_steps 10^7: no output" '[ ! -e "$tmp/long.jsonl" ] && [ ! -e "$tmp/long.html" ]'
refused "max_steps 10^7 with the step budget raised: the replay page" "the recording for pictures and the replay page: 10000000 steps" \
  run "$tmp/long.json" --max-steps-budget 10000000 --html "$tmp/long.html"
scenario dwa '"world": {"min": [0, 0], "max": [20000, 100]}, "time_step": 1e-5, "robot": {"start": [5.5, 50], "goal": [19000, 50], "max_speed": 3000}, "max_steps": 50, "planner": {"name": "dwa"}'
ran "dwa, time_step 1e-5 (a 186 MB trace before)" run "$tmp/dwa.json" --quiet --trace "$tmp/dwa.jsonl"
check "dwa, time_step 1e-5: 1001 points a plan at most" \
  '[ "$(head -1 "$tmp/dwa.jsonl" | grep -o "\],\[" | wc -l)" -le 1001 ] && [ "$(wc -c < "$tmp/dwa.jsonl")" -lt 5000000 ]'
scenario layers '"world": {"min": [0, 0], "max": [2000, 2000]}, "robot": {"start": [1000, 1000], "goal": [1900, 1000], "sensor_range": 500}, "max_steps": 5, "planner": {"name": "ga", "params": {"layers": 0}}'
refused "ga layers=0, sensor / step 500" "planner ga: a map of 1001 x 1001 cells x 502 layers" run "$tmp/layers.json"
scenario coarse "$w"'"robot": {"start": [5.5, 50], "goal": [94.5, 50], "max_speed": 1e-9, "sensor_range": 1e-7}, "max_steps": 5, "planner": {"name": "ga", "params": {"resolution": 1}}'
ran "ga resolution=1 over a 1e-9 step" run "$tmp/coarse.json" --quiet --trace "$tmp/coarse.jsonl" --html "$tmp/coarse.html"
scenario coarse1k "$w"'"robot": {"start": [5.5, 50], "goal": [94.5, 50], "max_speed": 1e-9, "sensor_range": 1e-7}, "max_steps": 1000, "planner": {"name": "ga", "params": {"resolution": 1}}'
refused "ga resolution=1 over a 1e-9 step, 1000 steps of replay" "1000 steps of up to 65536 plan points" \
  run "$tmp/coarse1k.json" --html "$tmp/coarse1k.html"
refused "ga resolution=1 over a 1e-9 step, 1000 steps of trace" "the trace would take up to" \
  run "$tmp/coarse1k.json" --trace "$tmp/coarse1k.jsonl"
# A trace whose obstacles pass the output limit stops when it does.
"$g" gen --suite table1 --obstacles 10000 --seed 1 --run 0 > "$tmp/dense.json"
refused "trace past the output limit" "the trace passed the output limit of 4000000 bytes at step" \
  run "$tmp/dense.json" --planner straight --max-memory 4000000 --trace "$tmp/dense.jsonl"
check "trace past the output limit: no trace" '[ ! -e "$tmp/dense.jsonl" ]'
if "$g" bench --help > /dev/null 2>&1; then
  refused "bench --rows 1000000" "row 1000000: 1000000 obstacles, more than the limit of 10000" \
    bench --rows 1000000 --runs 1 --quiet
  refused "bench, oracle over the budget" "--planner oracle:max_nodes=50000000: row 20: the run would need" \
    bench --rows 20 --runs 1 --planner oracle:max_nodes=50000000 --quiet
  refused "bench, steps over the budget" "/max_steps: 400 steps, more than the step budget of 100 (--max-steps-budget raises it)" \
    bench --rows 20 --runs 1 --max-steps-budget 100 --quiet
fi
echo "$fails failures"
[ "$fails" -eq 0 ]
