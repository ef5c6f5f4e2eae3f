#!/usr/bin/env python3
"""Table1 at one row over several seeds: per planner, each seed's avg steps and contact
episodes, the mean over the seeds, and on how many seeds the avg is at most a bound.
With --driven, each seed's avg path length driven and avg steps beyond it instead (time
spent waiting or on short steps).

Usage: scripts/table1_seeds.py [--row 200] [--bound 91.5] [--driven] BENCH.json...   (one
bench JSON per seed, each with the same planners; the seed is read from the file)"""
import argparse
import json

ap = argparse.ArgumentParser()
ap.add_argument("files", nargs="+")
ap.add_argument("--row", default="200")
ap.add_argument("--bound", type=float, default=91.5)
ap.add_argument("--driven", action="store_true")
a = ap.parse_args()
if a.driven:
    for f in a.files:
        d = json.load(open(f))
        for name, p in d["planners"].items():
            runs = next(r for r in p["rows"] if r["label"] == a.row)["per_run"]
            path = sum(r["path_length"] for r in runs) / len(runs)
            beyond = sum(r["steps"] - r["path_length"] for r in runs) / len(runs)
            print(f"seed {d['seed']} {name}: driven {path:.2f}, steps beyond it {beyond:.2f}")
    raise SystemExit(0)
table = {}  # planner -> [(seed, avg, contacts, runs)]
for f in a.files:
    d = json.load(open(f))
    for name, p in d["planners"].items():
        row = next(r for r in p["rows"] if r["label"] == a.row)
        contacts = sum(run["collisions"] for run in row["per_run"])
        table.setdefault(name, []).append((d["seed"], row["steps"]["avg"], contacts, row["count"]))
for name, rows in table.items():
    cells = " | ".join(f"{avg:.2f} / {c}" for _, avg, c, _ in rows)
    mean = sum(avg for _, avg, _, _ in rows) / len(rows)
    under = sum(avg <= a.bound for _, avg, _, _ in rows)
    print(f"| {name} | {cells} | {mean:.2f} | {under} of {len(rows)} |")
print("seeds: " + " ".join(str(s) for s, _, _, _ in next(iter(table.values()))) +
      f"; runs per seed: {next(iter(table.values()))[0][3]}; cells: avg steps / contact episodes")
