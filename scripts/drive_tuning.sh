#!/usr/bin/env bash
# How the driven plans' settings were chosen (BENCHMARKS.md, "Driven plans": the tuning
# table), on the tuning seeds only: crowds seeds 11 and 12, windows 0-89 (--runs 90), as
# a unicycle with noisy sensing; table1's densest row (seed 11) and the barn suite's tune
# row as a unicycle. Prints one line a variant: actionable contact episodes (the `seen`
# and `unknown-v` classes of contact_causes.py), all contact episodes, arrivals, mean
# steps. About 20 minutes on 2 cores.
# Usage: scripts/drive_tuning.sh [BUILD_DIR]   (default build/release)
set -euo pipefail
cd "$(dirname "$0")/.."
g=${1:-build/release}/apps/gaplan
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
variants=(ga:drive=false ga ga:drive_profiles=1 ga:drive_paths=1 ga:drive_profiles=8:clearance_cost=2)
for seed in 11 12; do
  for v in "${variants[@]}"; do
    $g bench --suite crowds --robot unicycle --sensing noisy --runs 90 --seed $seed --planner "$v" --jobs 2 \
      --quiet --json "$tmp/c.json" > /dev/null
    act=$(scripts/contact_causes.py "$g" "$tmp/c.json" --planner "$v" | awk '/unknown-v|seen/ {s += $2} END {print s}')
    echo "crowds seed $seed $v: actionable $act $(scripts/user_tables.py totals "$tmp/c.json" | grep '`' | cut -d'|' -f3-5)"
  done
done
$g bench --suite table1 --robot unicycle --rows 200 --runs 30 --seed 11 --jobs 2 --quiet \
  --planner ga:drive=false,ga,ga:drive_profiles=1 | grep -E '^planner|^200 '
$g bench --suite barn --robot unicycle --runs 67 --seed 4711 --jobs 2 --quiet \
  --planner ga:drive=false,ga,ga:horizon=0,ga:drive_profiles=1 | grep -E '^planner|^tune '
