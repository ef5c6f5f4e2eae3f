#!/usr/bin/env bash
# ga-paper: every choice the paper leaves open, each measured on table1 (30 runs per
# row) against the chosen reading (GaParams::paper()). One variant changes one choice.
# Prints a Markdown table: avg steps and contact episodes per row, and their totals.
# Usage: scripts/ga_paper_readings.sh [GAPLAN] [SEED]   (default build/release, seed 1:
# a tuning seed; the reading is picked on it, then checked on another seed)
set -euo pipefail
g=${1:-build/release/apps/gaplan}
seed=${2:-1}
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
# name|variant (ga-paper plus parameters). Path(p): on each cell (path_weight, the
# chosen reading) or on the end cell only (border_weight).
variants=(
  "chosen: GaParams::paper()|ga-paper"
  "Path(p) on the end cell only (the first reading)|ga-paper:path_weight=0:border_weight=1"
  "Path(p) per cell and again on the end cell|ga-paper:border_weight=1"
  "no chord in the initial population|ga-paper:seed_chord=false"
  "Gaussian height 0|ga-paper:gauss_height=0"
  "Gaussian height 1|ga-paper:gauss_height=1"
  "Gaussian height 5|ga-paper:gauss_height=5"
  "Gaussian height 10|ga-paper:gauss_height=10"
  "Gaussian sigma 2|ga-paper:gauss_sigma=2"
  "Gaussian lookahead 2|ga-paper:gauss_lookahead=2"
  "N = 20|ga-paper:population=20:elite=10"
  "N = 80|ga-paper:population=80"
  "t = 10|ga-paper:generations=10"
  "t = 50|ga-paper:generations=50"
  "n = 5|ga-paper:elite=5"
  "n = 20|ga-paper:elite=20"
  "MAX_ITER = 5|ga-paper:max_iter=5"
  "MAX_ITER = 20|ga-paper:max_iter=20"
  "k = 0|ga-paper:taboo=0"
  "k = 10|ga-paper:taboo=10"
  "mutation radius 2|ga-paper:mutation_radius=2"
  "mutation radius 8|ga-paper:mutation_radius=8"
)
planners=""
for v in "${variants[@]}"; do planners="$planners,${v#*|}"; done
"$g" bench --suite table1 --runs 30 --seed "$seed" --planner "${planners#,}" --jobs 2 --quiet --json "$tmp/r.json" > /dev/null
printf '%s\n' "${variants[@]}" > "$tmp/names"
/usr/bin/python3 - "$tmp/r.json" "$tmp/names" "$seed" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
names = [l.rstrip("\n").split("|", 1) for l in open(sys.argv[2])]
print(f"table1, seed {sys.argv[3]}, 30 runs per row: avg steps (avg contact episodes) per row")
print()
print("| reading | variant | 20 | 80 | 200 | all: steps | all: contacts |")
print("|---|---|---|---|---|---|---|")
for label, planner in names:
    rows = d["planners"][planner]["rows"]
    cells = [f"{r['steps']['avg']:.1f} ({r['collisions']['avg']:.2f})" for r in rows]
    runs = [x for r in rows for x in r["per_run"]]
    steps = sum(x["steps"] for x in runs) / len(runs)
    contacts = sum(x["collisions"] for x in runs)
    print(f"| {label} | `{planner}` | " + " | ".join(cells) + f" | {steps:.2f} | {contacts} |")
PY
