#!/usr/bin/env bash
# Soak: a long run holds its memory flat, and a 5,000-obstacle world runs in < 256 MiB.
# Usage: scripts/soak.sh [GAPLAN] [CYCLES]   (defaults: build/rel-h2 or build/release, 100000)
# The goal sits in a cage of static discs, so the robot never reaches it and plans
# every one of CYCLES cycles among moving discs. VmRSS (/proc/PID/status) is sampled
# every half second; after a warm-up (the first fifth of the samples) it may grow by
# at most 4 MiB. CI runs the reduced form: scripts/soak.sh GAPLAN 5000.
set -euo pipefail
cd "$(dirname "$0")/.."
g="${1:-}"
if [ -z "$g" ]; then g=build/rel-h2/apps/gaplan; [ -x "$g" ] || g=build/release/apps/gaplan; fi
cycles="${2:-100000}"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
python3 - "$cycles" > "$tmp/soak.json" <<'PY'
import json, math, random, sys
random.seed(7)
obs = []
gx, gy = 80.0, 50.0
for k in range(24):  # the cage: overlapping static discs around the goal
    a = 2 * math.pi * k / 24
    obs.append({"radius": 1.6, "position": [gx + 6 * math.cos(a), gy + 6 * math.sin(a)], "velocity": [0, 0]})
for k in range(40):
    a = random.uniform(0, 2 * math.pi); v = random.uniform(0.2, 0.6)
    obs.append({"radius": 1.0, "position": [random.uniform(2, 60), random.uniform(2, 98)],
                "velocity": [v * math.cos(a), v * math.sin(a)]})
print(json.dumps({"format": "gaplan-scenario/1", "name": "soak",
                  "world": {"min": [0, 0], "max": [100, 100], "walls": "bounce"},
                  "max_steps": int(sys.argv[1]),
                  "robot": {"start": [5.5, 50], "goal": [gx, gy]}, "obstacles": obs,
                  "planner": {"name": "ga", "seed": 1}}))
PY
start=$(date +%s)
"$g" run "$tmp/soak.json" --json > "$tmp/result.json" &
pid=$!
: > "$tmp/rss"
while kill -0 "$pid" 2> /dev/null; do
  awk '/^VmRSS:/ {print $2}' "/proc/$pid/status" 2> /dev/null >> "$tmp/rss" || true
  sleep 0.5
done
wait "$pid"
secs=$(( $(date +%s) - start ))
n=$(wc -l < "$tmp/rss")
python3 - "$tmp/rss" "$cycles" "$secs" "$tmp/result.json" <<'PY'
import json, sys
rss = [int(x) for x in open(sys.argv[1]) if x.strip()]
res = json.load(open(sys.argv[4]))
if res["reached"] or res["steps"] != int(sys.argv[2]):
    sys.exit(f"soak: FAIL: the run was meant to last {sys.argv[2]} cycles (steps {res['steps']}, reached {res['reached']})")
if len(rss) < 5:
    print(f"soak: {sys.argv[2]} cycles in {sys.argv[3]} s: too short to sample ({len(rss)} samples)"); sys.exit(0)
warm = rss[len(rss) // 5]
growth = max(rss[len(rss) // 5:]) - warm
print(f"soak: {sys.argv[2]} cycles in {sys.argv[3]} s, {len(rss)} samples: VmRSS {rss[0]} KiB at start, "
      f"{warm} KiB after warm-up, {rss[-1]} KiB at the end, max {max(rss)} KiB, growth {growth} KiB")
if growth > 4096: sys.exit("soak: FAIL: memory grew by more than 4 MiB after warm-up")
PY
# A 5,000-obstacle world in < 256 MiB (peak RSS).
"$g" gen --suite table1 --obstacles 5000 --seed 1 --run 0 > "$tmp/big.json"
/usr/bin/time -v "$g" run "$tmp/big.json" --json > /dev/null 2> "$tmp/time"
peak=$(awk -F: '/Maximum resident set size/ {gsub(/ /, "", $2); print $2}' "$tmp/time")
echo "soak: 5000 obstacles: peak RSS $peak KiB"
[ "$peak" -lt $((256 * 1024)) ] || { echo "soak: FAIL: over 256 MiB"; exit 1; }
echo "soak: ok"
