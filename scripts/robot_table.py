#!/usr/bin/env python3
"""The robot-model table of docs/tuning-log.md: per planner and row, runs that reached the
goal, mean steps and contact episodes (summed over the runs), for each bench JSON given
(gaplan bench --json, e.g. --robot holonomic and --robot unicycle of one sweep), side by side.
Usage: scripts/robot_table.py A.json [B.json ...]"""
import json
import sys

benches = [json.load(open(p)) for p in sys.argv[1:]]
heads = [f"{b.get('robot', 'holonomic')}: reached, steps, contacts" for b in benches]
print("| planner | row | " + " | ".join(heads) + " |")
print("|---|---|" + "---|" * len(benches))
first = benches[0]
for name, planner in first["planners"].items():
    for i, row in enumerate(planner["rows"]):
        cells = []
        for b in benches:
            runs = b["planners"][name]["rows"][i]["per_run"]
            reached = sum(r["reached"] for r in runs)
            steps = sum(r["steps"] for r in runs) / len(runs)
            contacts = sum(r["collisions"] for r in runs)
            cells.append(f"{reached}/{len(runs)}, {steps:.1f}, {contacts}")
        print(f"| {name} | {row['label']} | " + " | ".join(cells) + " |")
