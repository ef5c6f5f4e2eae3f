#!/usr/bin/env python3
"""How many contacts of a bench run began just after the disc bounced.

For each run of a bench JSON that had a contact, the scenario is made again (gaplan
gen) and driven again with a trace (gaplan run --trace). A spell is a run of steps in
contact (the bench counts an episode per obstacle met, so its totals can be higher). At
the first step of each spell the nearest visible disc (within 0.15 of touching) is the one met, and
the spell counts as "after a bounce" when that disc's observed velocity changed in
the 20 cycles before (a bounce off the static geometry or the world's walls; with
noisy sensing, also the estimate's noise, so use exact sensing for this count).
Spells with no disc that near are "static" (the walls or the static map).

  scripts/contact_bounces.py GAPLAN BENCH.json --sensing exact [--planner ga]

The suite, seed and robot are read from the JSON; --sensing must be the bench's.
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile


def episodes(trace):
    steps = [json.loads(line) for line in open(trace)]
    before = False
    for i, s in enumerate(steps):
        if s["contact"] and not before:
            yield i, steps
        before = s["contact"]


def classify(i, steps, robot_radius):
    s = steps[i]
    r = s["robot"]
    near = [(math.dist(r, o["p"]) - o["r"] - robot_radius, o) for o in s["obstacles"]]
    near.sort(key=lambda x: x[0])
    if not near or near[0][0] >= 0.15:
        return "static"
    oid = near[0][1]["id"]
    seen = {tuple(round(v, 3) for v in o["v"])
            for past in steps[max(0, i - 20):i + 1] for o in past["obstacles"] if o["id"] == oid}
    return "after a bounce" if len(seen) > 1 else "disc, no bounce"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("gaplan")
    ap.add_argument("bench")
    ap.add_argument("--sensing", required=True, choices=["exact", "noisy", "laser"])
    ap.add_argument("--planner", default="ga")
    a = ap.parse_args()
    d = json.load(open(a.bench))
    if a.planner not in d["planners"]:
        sys.exit(f"error: no planner {a.planner} in {a.bench}")
    counts = {}
    with tempfile.TemporaryDirectory() as tmp:
        for row in d["planners"][a.planner]["rows"]:
            for run in row["per_run"]:
                if run["collisions"] == 0:
                    continue
                f = os.path.join(tmp, "s.json")
                subprocess.run([a.gaplan, "gen", "--suite", d["suite"], "--robot", d["robot"],
                                "--sensing", a.sensing, "--seed", str(d["seed"]), "--row",
                                row["label"], "--run", str(run["run"]), "-o", f], check=True)
                robot_radius = json.load(open(f))["robot"].get("radius", 0.0)
                trace = os.path.join(tmp, "t.jsonl")
                subprocess.run([a.gaplan, "run", f, "--planner", a.planner, "--quiet", "--trace",
                                trace], check=True, capture_output=True)
                for i, steps in episodes(trace):
                    k = classify(i, steps, robot_radius)
                    counts[k] = counts.get(k, 0) + 1
    total = sum(counts.values())
    print(f"{a.bench}: {total} spells in contact")
    for k in ("after a bounce", "disc, no bounce", "static"):
        print(f"  {k}: {counts.get(k, 0)}")


if __name__ == "__main__":
    main()
