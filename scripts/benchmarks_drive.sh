#!/usr/bin/env bash
# The tables of BENCHMARKS.md's "Driven plans" section, into out/bench-drive/ (about 25
# minutes on 2 cores): ga (driven plans) beside ga:drive_arcs=0 (without the escape
# arcs), ga:drive=false (the best cells driven by the pursuit tracker after the fact, as
# before), ga:generations=0 (no evolution), dwa, vo and the oracle, for a unicycle and
# under noisy sensing.
# Usage: scripts/benchmarks_drive.sh [BUILD_DIR]   (default build/release; run `make build` first)
#
# Held out: seed 4711 everywhere, and on the crowds the windows 90-149 of each scene
# (--runs 150, counted --from-run 90: 300 windows). The driven plans were tuned on seeds
# 11, 12 and 13, windows 0-89 (the escape arcs on seeds 11-16), and on the barn suite's
# tune row; the barn tables report its report row, and both rows run (all 200 worlds).
set -euo pipefail
cd "$(dirname "$0")/.."
b=${1:-build/release}
g=$b/apps/gaplan
out=out/bench-drive
mkdir -p "$out"
t=scripts/user_tables.py
c=scripts/contact_causes.py
seed=4711
{ uname -srm; lscpu | grep -E 'Model name|^CPU\(s\)'; git rev-parse --short HEAD; } > "$out/machine.txt"

# Crowds: every setting of the issue; actionable contacts are the `seen` and `unknown-v`
# classes of contact_causes.py.
for s in "unicycle noisy" "unicycle exact" "holonomic noisy"; do
  read -r robot sensing <<< "$s"
  f=$out/crowds-$robot-$sensing.json
  $g bench --suite crowds --runs 150 --seed $seed --robot "$robot" --sensing "$sensing" \
    --planner ga,ga:drive_arcs=0,ga:drive=false,ga:generations=0,dwa,vo --jobs 2 --quiet --json "$f" > /dev/null
  {
    $t totals "$f" --from-run 90
    for p in ga ga:drive_arcs=0 ga:drive=false ga:generations=0 dwa vo; do
      echo
      /usr/bin/python3 $c "$g" "$f" --planner "$p" --from-run 90
    done
  } > "$out/crowds-$robot-$sensing.md"
done
# The holonomic oracle on the same windows (exact sensing: it reads the future).
$g bench --suite crowds --runs 150 --seed $seed --planner oracle --jobs 2 --quiet \
  --json "$out/crowds-oracle.json" > /dev/null
$t totals "$out/crowds-oracle.json" --from-run 90 > "$out/crowds-oracle.md"

# Rooms (both disc rows and the corridor), clutter and clutter-dynamic as a unicycle (the
# oracle and dwa as a unicycle among static geometry take CPU-hours: their numbers are in
# the rooms and clutter sections, holonomic).
$g bench --suite rooms --robot unicycle --sensing noisy --runs 20 --seed $seed \
  --planner ga,ga:drive_arcs=0,ga:drive=false --jobs 2 --quiet --json "$out/rooms.json" > "$out/rooms.txt"
$g bench --suite rooms --robot unicycle --runs 20 --seed $seed \
  --planner ga,ga:drive_arcs=0,ga:drive=false --jobs 2 --quiet --json "$out/rooms-exact.json" > "$out/rooms-exact.txt"
$g bench --suite clutter --robot unicycle --runs 30 --seed $seed \
  --planner ga,ga:drive_arcs=0,ga:drive=false --jobs 2 --quiet --json "$out/clutter.json" > "$out/clutter.txt"
$g bench --suite clutter-dynamic --robot unicycle --runs 30 --seed $seed \
  --planner ga,ga:drive_arcs=0,ga:drive=false --jobs 2 --quiet --json "$out/clutter-dynamic.json" > "$out/clutter-dynamic.txt"
# Holonomic in the same worlds: the 3 s horizon changes them too.
$g bench --suite clutter-dynamic --runs 30 --seed $seed --planner ga,ga:horizon=0 --jobs 2 --quiet \
  --json "$out/clutter-dynamic-holonomic.json" > "$out/clutter-dynamic-holonomic.txt"
$g bench --suite rooms --runs 20 --seed $seed --planner ga,ga:horizon=0 --jobs 2 --quiet \
  --json "$out/rooms-holonomic.json" > "$out/rooms-holonomic.txt"

# BARN: both models, both rows (the report row counts).
$g bench --suite barn --robot unicycle --runs 100 --seed $seed --planner ga,ga:drive_arcs=0,ga:drive=false --jobs 2 --quiet \
  --json "$out/barn-unicycle.json" > "$out/barn-unicycle.txt"
$g bench --suite barn --runs 100 --seed $seed --planner ga --jobs 2 --quiet \
  --json "$out/barn-holonomic.json" > "$out/barn-holonomic.txt"

# table1 as a unicycle (every row) and the speed at 200 obstacles: three runs alternating.
$g bench --suite table1 --robot unicycle --runs 30 --seed $seed --planner ga,ga:drive=false --jobs 1 --quiet \
  --json "$out/table1-unicycle.json" > "$out/table1-unicycle.txt"
for k in 1 2 3; do
  $g bench --suite table1 --rows 200 --robot unicycle --runs 30 --seed $seed --planner ga,ga:drive=false \
    --jobs 1 --quiet --json "$out/speed-$k.json" > "$out/speed-$k.txt"
done
