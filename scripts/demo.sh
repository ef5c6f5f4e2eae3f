#!/usr/bin/env bash
# make run: builds only the command line (target gaplan_cli), then drives the GA and the
# straight line through one dense scene and writes both pictures into one page.
# The scene (table1, 200 obstacles, seed 6, run 0) was picked by measurement over
# seeds 1-7, runs 0-3 of the 200-obstacle row: there the GA makes the largest detour
# (100 steps, 94.7 m, no contact) where driving straight has 8 contact episodes.
# Usage: scripts/demo.sh [JOBS]
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
cd "$here"
jobs="${1:-$(nproc)}"
g="$here/build/release/apps/gaplan"
out="$here/out"
scene=(--suite table1 --obstacles 200 --seed 6 --run 0)
say() { printf 'demo: %s\n' "$*"; }

say "[1/4] configure the Release build tree (build/release)"
cmake --preset release > /dev/null
say "[2/4] build the command line only (target gaplan_cli; no tests, benchmarks or Python module)"
cmake --build --preset release -j "$jobs" --target gaplan_cli | sed -u 's/^/  /'
mkdir -p "$out"
say "[3/4] scenario: gaplan gen ${scene[*]} (200 moving discs, the paper's densest row)"
"$g" gen "${scene[@]}" > "$out/demo-scenario.json"
say "[4/4] the GA, then driving straight at the goal, on the same scenario"
"$g" run "$out/demo-scenario.json" --quiet --svg "$out/demo-ga.svg" --html "$out/demo-ga.html" \
  --convergence-svg "$out/demo-convergence.svg" --trace "$out/demo-trace.jsonl" | sed 's/^/  /'
"$g" run "$out/demo-scenario.json" --quiet --planner straight --svg "$out/demo-straight.svg" \
  --html "$out/demo-straight.html" | sed 's/^/  /'

# One page with the two pictures side by side (the SVGs are files beside it).
cat > "$out/demo.html" <<'HTML'
<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>gaplan demo: ga beside straight</title>
<style>body{font-family:DejaVu Sans,Helvetica,Arial,sans-serif;margin:16px;color:#222}
.pair{display:flex;gap:12px}.pair figure{margin:0;flex:1 1 0;min-width:0}.pair img{width:100%;border:1px solid #ccc}</style>
</head><body>
<h1 style="font-size:18px">The same 200 moving obstacles: the GA (left) detours; driving straight (right) does not</h1>
<p>Scenario <code>gaplan gen --suite table1 --obstacles 200 --seed 6 --run 0</code>. Each obstacle is drawn
where it came closest to the robot, in the robot path's colour of that moment, with its velocity;
red crosses are contacts. Replay pages: <a href="demo-ga.html">ga</a>, <a href="demo-straight.html">straight</a>.</p>
<div class="pair">
<figure><img id="ga" src="demo-ga.svg" alt="the GA's run"><figcaption>planner ga</figcaption></figure>
<figure><img id="straight" src="demo-straight.svg" alt="driving straight"><figcaption>planner straight</figcaption></figure>
</div></body></html>
HTML
say "binary:   $g   (on PATH: export PATH=\"$(dirname "$g"):\$PATH\", or make install PREFIX=~/.local)"
say "pictures: $out/demo.html (ga beside straight), $out/demo-ga.svg, $out/demo-straight.svg"
say "replay:   $out/demo-ga.html, $out/demo-straight.html; GA convergence: $out/demo-convergence.svg"
