#!/usr/bin/env bash
# Goal knowledge "bearing" and "none" in a 100 x 100 world with 40 moving obstacles:
# 20 runs on each of two seeds, max 2,500 steps. Prints reached, avg steps, collisions.
# Usage: scripts/goal_knowledge.sh [GAPLAN] [RUNS]
set -euo pipefail
g=${1:-build/release/apps/gaplan}
runs=${2:-20}
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
for k in position bearing none; do
  for seed in 1 2; do
    for run in $(seq 0 $((runs - 1))); do
      "$g" gen --suite table1 --obstacles 40 --seed $seed --run $run --goal-knowledge $k --max-steps 2500 > "$tmp/s.json"
      "$g" run "$tmp/s.json" --json --quiet >> "$tmp/$k-$seed.jsonl"
    done
    /usr/bin/python3 - "$tmp/$k-$seed.jsonl" "$k" "$seed" <<'PY'
import json, sys
rows = [json.loads(l) for l in open(sys.argv[1])]
steps = [r["steps"] for r in rows]
print(f"goal_knowledge {sys.argv[2]:<8} seed {sys.argv[3]}: reached {sum(r['reached'] for r in rows)}/{len(rows)}, "
      f"avg steps {sum(steps) / len(steps):.1f} (worst {max(steps)}), collisions {sum(r['collisions'] for r in rows)}")
PY
  done
done
