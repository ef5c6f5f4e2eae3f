#!/usr/bin/env python3
"""Table1 at one row over several seeds: per planner, each seed's avg steps and contact
episodes, the mean over the seeds, and on how many seeds the avg is at most a bound.
Planners missing from any file are left out. With --driven, each seed's avg path length
driven and avg steps beyond it instead (time spent waiting or on short steps).

Usage: scripts/table1_seeds.py [--row 200] [--bound 91.5] [--driven] BENCH.json...   (one
bench JSON per seed; the seed is read from the file)"""
import argparse
import json
import sys

ap = argparse.ArgumentParser()
ap.add_argument("files", nargs="+")
ap.add_argument("--row", default="200")
ap.add_argument("--bound", type=float, default=91.5)
ap.add_argument("--driven", action="store_true")
a = ap.parse_args()


def row_of(path, name, p):
    for r in p["rows"]:
        if r["label"] == a.row:
            return r
    sys.exit(f"error: {path}: planner {name} has no row {a.row}")


files = [(f, json.load(open(f))) for f in a.files]
if a.driven:
    for f, d in files:
        for name, p in d["planners"].items():
            runs = row_of(f, name, p)["per_run"]
            path = sum(r["path_length"] for r in runs) / len(runs)
            beyond = sum(r["steps"] - r["path_length"] for r in runs) / len(runs)
            print(f"seed {d['seed']} {name}: driven {path:.2f}, steps beyond it {beyond:.2f}")
    raise SystemExit(0)
names = [n for n in files[0][1]["planners"] if all(n in d["planners"] for _, d in files)]
for name in names:
    rows = [row_of(f, name, d["planners"][name]) for f, d in files]
    cells = " | ".join(f"{r['steps']['avg']:.2f} / {sum(x['collisions'] for x in r['per_run'])}" for r in rows)
    mean = sum(r["steps"]["avg"] for r in rows) / len(rows)
    under = sum(r["steps"]["avg"] <= a.bound for r in rows)
    print(f"| {name} | {cells} | {mean:.2f} | {under} of {len(rows)} |")
counts = sorted({r["count"] for _, d in files for p in d["planners"].values() for r in p["rows"] if r["label"] == a.row})
print("seeds: " + " ".join(str(d["seed"]) for _, d in files) + "; runs per seed: " +
      "/".join(map(str, counts)) + "; cells: avg steps / contact episodes")
