#!/usr/bin/env bash
# BENCHMARKS.md's laser table (section "Laser sensing"), into out/bench-laser/: every
# planner with `--sensing laser` on the crowds (windows 30-89 of each scene: --runs 90,
# counted --from-run 30) and 13 runs of each row of clutter, clutter-dynamic and rooms, as
# a holonomic robot and as a unicycle. Left out as a unicycle among static geometry: dwa
# (its clearance queries cost milliseconds a cycle there) everywhere, and the oracle in
# clutter-dynamic and rooms (its search takes CPU-hours there). Seed 4711.
# Usage: scripts/benchmarks_laser.sh [BUILD_DIR] [JOBS]   (default build/release, 2)
set -euo pipefail
cd "$(dirname "$0")/.."
g=${1:-build/release}/apps/gaplan
jobs=${2:-2}
out=out/bench-laser
mkdir -p "$out"
{ uname -srm; lscpu | grep -E 'Model name|^CPU\(s\)'; git rev-parse --short HEAD; } > "$out/machine.txt"
for r in holonomic unicycle; do
  $g bench --suite crowds --runs 90 --seed 4711 --robot $r --sensing laser \
    --planner ga,dwa,vo,astar,straight,oracle --jobs "$jobs" --quiet --json "$out/laser-crowds-$r.json" > /dev/null
done
for s in clutter clutter-dynamic rooms; do
  $g bench --suite $s --runs 13 --seed 4711 --robot holonomic --sensing laser \
    --planner ga,dwa,vo,astar,straight,oracle --jobs "$jobs" --quiet --json "$out/laser-$s-holonomic.json" > /dev/null
done
$g bench --suite clutter --runs 13 --seed 4711 --robot unicycle --sensing laser \
  --planner ga,vo,astar,straight,oracle --jobs "$jobs" --quiet --json "$out/laser-clutter-unicycle.json" > /dev/null
for s in clutter-dynamic rooms; do
  $g bench --suite $s --runs 13 --seed 4711 --robot unicycle --sensing laser \
    --planner ga,vo,astar,straight --jobs "$jobs" --quiet --json "$out/laser-$s-unicycle.json" > /dev/null
done
scripts/user_tables.py cycle "$out"/laser-*.json --from-run 30 > "$out/table.md"
cat "$out/table.md"
