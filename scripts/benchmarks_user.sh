#!/usr/bin/env bash
# Reproduces every table of BENCHMARKS.md into out/bench-user/ (each table as a .md file
# named after its section; about 15 minutes on 2 cores, one scenario at a time).
# Usage: scripts/benchmarks_user.sh [BUILD_DIR]   (default build/release; run `make build` first)
# GAPLAN_DATA=DIR passes --data DIR to the crowds and barn runs (DIR holding pedestrians/ and
# barn/; by default gaplan finds them itself). scripts/benchmarks.sh reproduces the tuning log's numbers
# (docs/tuning-log.md).
#
# Seeds: 4711 everywhere, a seed no parameter was ever tuned on (docs/tuning-log.md names
# the tuning seeds). The crowds' windows do not depend on the seed (only the sensor noise
# does), and the first 30 windows of each scene (--runs 30, 150 windows) were tuned on: the
# crowd tables run 90 windows a scene and count only windows 30-89 (--from-run 30), 300
# windows no choice was made on.
set -euo pipefail
cd "$(dirname "$0")/.."
b=${1:-build/release}
g=$b/apps/gaplan
out=out/bench-user
mkdir -p "$out"
data=()
[ -n "${GAPLAN_DATA:-}" ] && data=(--data "$GAPLAN_DATA")
t=scripts/user_tables.py
seed=4711
{ uname -srm; lscpu | grep -E 'Model name|^CPU\(s\)'; g++ --version | head -1; git rev-parse --short HEAD; } > "$out/machine.txt"

# Open worlds: table1, every planner, the paper's Table 1 beside them.
$g bench --suite table1 --runs 30 --seed $seed --planner ga,ga-paper,straight,astar,dwa,vo,oracle --jobs 1 --quiet \
  --json "$out/table1.json" > "$out/table1.txt"
$t table1 "$out/table1.json" > "$out/open-worlds.md"
# The densest row on six more seeds no choice was made on (the tuning log's fourth pass).
for s in 202 303 404 505 707 808; do
  $g bench --suite table1 --rows 200 --runs 30 --seed $s --planner ga --jobs 1 --quiet \
    --json "$out/table1-200-seed$s.json" > /dev/null
done
scripts/table1_seeds.py "$out"/table1-200-seed*.json > "$out/open-worlds-seeds.md"

# Crowds: 90 windows a scene, every planner; the 300 windows from run 30 on count.
$g bench --suite crowds --runs 90 --seed $seed --planner ga,astar,dwa,vo,straight,oracle --jobs 1 --quiet "${data[@]}" \
  --json "$out/crowds.json" > "$out/crowds.txt"
$t totals "$out/crowds.json" --from-run 30 --row students003 > "$out/crowds.md"

# Clutter: BARN's corridors, static and with 6 crossing discs; 13 worlds a fill level.
for s in clutter clutter-dynamic; do
  $g bench --suite $s --runs 13 --seed $seed --planner ga,astar,dwa,vo,straight,oracle --jobs 1 --quiet \
    --json "$out/$s.json" > "$out/$s.txt"
done
$t static "$out/clutter.json" "$out/clutter-dynamic.json" > "$out/clutter.md"

# Maps and rooms: the floor plan with a dead end (dwa left out: 8-11 ms a cycle over up to
# 1,500 steps a run).
$g bench --suite rooms --runs 13 --seed $seed --planner ga,astar,vo,straight,oracle --jobs 1 --quiet \
  --json "$out/rooms.json" > "$out/rooms.txt"
$t static "$out/rooms.json" > "$out/rooms.md"
$t static "$out/rooms.json" --row corridor > "$out/rooms-corridor.md"

# BARN: the 200 worlds of data/barn as the challenge runs them, both robot models; the
# row `report` (100 worlds, BARN index % 3 == 2) is the one BENCHMARKS.md gives (dwa left
# out, as among the static suites: its clearance queries over up to 2,000 steps a run).
for r in holonomic unicycle; do
  $g bench --suite barn --runs 100 --seed $seed --robot $r --planner ga,astar,vo,straight --jobs 1 --quiet \
    "${data[@]}" --json "$out/barn-$r.json" > "$out/barn-$r.txt"
done
$t static "$out/barn-holonomic.json" "$out/barn-unicycle.json" --row report > "$out/barn.md"

# Robot models and sensing: table1's densest row and the crowds as a unicycle and with
# noisy sensing, the static suites as a unicycle (holonomic exact: the tables above).
m=ga,dwa,vo,astar,straight
for rs in "unicycle exact" "holonomic noisy" "unicycle noisy"; do
  set -- $rs
  $g bench --suite table1 --rows 200 --runs 30 --seed $seed --robot $1 --sensing $2 --planner $m --jobs 1 --quiet \
    --json "$out/models-table1-$1-$2.json" > "$out/models-table1-$1-$2.txt"
  $g bench --suite crowds --runs 90 --seed $seed --robot $1 --sensing $2 --planner $m --jobs 1 --quiet "${data[@]}" \
    --json "$out/models-crowds-$1-$2.json" > "$out/models-crowds-$1-$2.txt"
done
# (dwa is left out of the static suites as a unicycle: its clearance queries cost 2-11 ms
# a cycle there, and 13 CPU minutes did not finish its clutter runs.)
for s in clutter clutter-dynamic rooms; do
  $g bench --suite $s --runs 13 --seed $seed --robot unicycle --planner ga,vo,astar,straight --jobs 1 --quiet \
    --json "$out/models-$s-unicycle-exact.json" > "$out/models-$s-unicycle-exact.txt"
done
$t models "$out"/models-table1-*.json "$out"/models-crowds-*.json \
  "$out"/models-{clutter,clutter-dynamic,rooms}-unicycle-exact.json --from-run 30 > "$out/models.md"

# Defaults: restarts and the wait repair, which ran only in exact open worlds until they were
# made to run everywhere, against the default (both off), on the windows they were judged on
# (crowds seed 11, runs 0-29: 150 windows; the contact classes by scripts/contact_causes.py)
# and on table1's densest row (seeds 4711, 9001, 5150).
v=ga,ga:restarts=1:skip_waits=1,ga:skip_waits=1
for rs in "holonomic exact" "holonomic noisy" "unicycle exact" "unicycle noisy"; do
  set -- $rs
  $g bench --suite crowds --runs 30 --seed 11 --robot $1 --sensing $2 --planner $v --jobs 1 --quiet "${data[@]}" \
    --json "$out/defaults-crowds-$1-$2.json" > /dev/null
  for p in ${v//,/ }; do
    scripts/contact_causes.py $g "$out/defaults-crowds-$1-$2.json" "${data[@]}" --planner $p \
      > "$out/defaults-crowds-$1-$2-$p.causes"
  done
done
for s in 4711 9001 5150; do
  $g bench --suite table1 --rows 200 --runs 30 --seed $s --planner $v --jobs 1 --quiet \
    --json "$out/defaults-table1-$s.json" > "$out/defaults-table1-$s.txt"
done
# Evolution against the initial population's best, as a unicycle with noisy sensing.
$g bench --suite crowds --runs 90 --seed $seed --robot unicycle --sensing noisy --planner ga,ga:generations=0 \
  --jobs 1 --quiet "${data[@]}" --json "$out/evolution-crowds.json" > /dev/null
$t totals "$out/evolution-crowds.json" --from-run 30 > "$out/evolution-crowds.md"

# Speed: the median planning cycle in the runs above (one scenario at a time; --p99 adds
# the p99, which other processes' time slices inflate on a shared machine), the cycle's CPU
# time with its p99, and the crossing among 1,000 and 100,000 obstacles (micro-benchmarks,
# medians of 3).
$t speed "$out/table1.json" "$out/crowds.json" "$out/clutter.json" "$out/clutter-dynamic.json" "$out/rooms.json" \
  --row 200 > "$out/speed.md"
$b/bench/gaplan_microbench --benchmark_filter='BM_Crossing|BM_PlanningCycleQuantiles' --benchmark_repetitions=3 \
  --benchmark_report_aggregates_only=true > "$out/micro.txt" 2>&1
echo "wrote $out/"
