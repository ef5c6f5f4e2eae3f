#!/usr/bin/env python3
"""Per planner of a bench JSON file: contact-free arrivals, their average steps, and the
shortest collision-free path's average steps where the suite has one (static worlds).

Usage: scripts/contact_free.py BENCH.json   (the figures of docs/tuning-log.md's static-map tables)"""
import json
import sys

d = json.load(open(sys.argv[1]))
shortest = []
for name, p in d["planners"].items():
    runs = [run for row in p["rows"] for run in row["per_run"]]
    ok = [run["steps"] for run in runs if run["reached"] and run["collisions"] == 0]
    contacts = sum(run["collisions"] for run in runs)
    med = "/".join(f"{row['plan_ms']['median']:.2f}" for row in p["rows"])
    avg = f"{sum(ok) / len(ok):.2f}" if ok else "-"
    print(f"| {name} | {len(ok)} / {len(runs)} | {avg} | {contacts} | {med} |")
    if not shortest:
        shortest = [run["shortest_steps"] for run in runs if run.get("shortest_steps", -1) >= 0]
if shortest:
    print(f"| shortest path | {len(shortest)} worlds | {sum(shortest) / len(shortest):.2f} | - | - |")
