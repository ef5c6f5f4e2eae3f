#!/usr/bin/env bash
# BENCHMARKS.md's "Bounced predictions" table, into out/bench-bounce/ (about 5 minutes on
# 2 cores): ga beside ga:bounce_prediction=false (discs predicted straight on through the
# static geometry, as before commit b6624f5) on the held-out seeds, as a unicycle:
# clutter-dynamic (exact and noisy sensing, seeds 4711 and 27182), the rooms
# (exact and noisy), and the laser rows of clutter-dynamic and the rooms (13 runs a row,
# as the laser table's). Without static geometry (the crowds, table1) the two are the
# same bit for bit, so they are not run.
# Usage: scripts/benchmarks_bounce.sh [BUILD_DIR]   (default build/release)
set -euo pipefail
cd "$(dirname "$0")/.."
g=${1:-build/release}/apps/gaplan
out=out/bench-bounce
mkdir -p "$out"
p=ga,ga:bounce_prediction=false
{ uname -srm; lscpu | grep -E 'Model name|^CPU\(s\)'; git rev-parse --short HEAD; } > "$out/machine.txt"
for sensing in exact noisy; do
  $g bench --suite clutter-dynamic --robot unicycle --sensing $sensing --runs 30 --seed 4711 \
    --planner $p --jobs 2 --quiet --json "$out/clutter-dynamic-$sensing.json" > /dev/null
  $g bench --suite rooms --robot unicycle --sensing $sensing --runs 20 --seed 4711 \
    --planner $p --jobs 2 --quiet --json "$out/rooms-$sensing.json" > /dev/null
done
for sensing in exact noisy; do
  $g bench --suite clutter-dynamic --robot unicycle --sensing $sensing --runs 30 --seed 27182 \
    --planner $p --jobs 2 --quiet --json "$out/clutter-dynamic-$sensing-27182.json" > /dev/null
done
for s in clutter-dynamic rooms; do
  for r in unicycle holonomic; do
    $g bench --suite $s --robot $r --sensing laser --runs 13 --seed 4711 \
      --planner $p --jobs 2 --quiet --json "$out/laser-$s-$r.json" > /dev/null
  done
done
for f in "$out"/*.json; do
  echo "== $(basename "$f" .json)"
  /usr/bin/python3 scripts/contact_totals.py "$f"
done | tee "$out/totals.txt"
