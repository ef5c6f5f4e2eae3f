#!/usr/bin/env python3
"""The rooms' corridor row with the robot's top speed cut: does a slower unicycle meet the
people walking down the corridor less often? (docs/tuning-log.md, "Three people abreast
in the corridor".)

Each run of the row (gaplan gen --suite rooms --row corridor --robot unicycle) is made
for each seed, its robot's max_speed set to each speed, and driven by the scenario's
planner (gaplan run --json), two at a time. Prints, per speed, the contact episodes, the
arrivals and the mean steps over every run.

Usage: scripts/corridor_speeds.py GAPLAN SENSING [--seeds 11,12,13] [--runs 20]
       [--speeds 2,1.5,1]"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor


def fail(msg):
    """Bad input or a failed gaplan: one error line, exit 2."""
    print(f"error: {msg}", file=sys.stderr)
    sys.exit(2)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("gaplan")
    ap.add_argument("sensing", choices=["exact", "noisy", "laser"])
    ap.add_argument("--seeds", default="11,12,13")
    ap.add_argument("--runs", type=int, default=20)
    ap.add_argument("--speeds", default="2,1.5,1")
    a = ap.parse_args()
    try:
        seeds = [int(x) for x in a.seeds.split(",")]
        speeds = [float(x) for x in a.speeds.split(",")]
    except ValueError:
        fail("--seeds and --speeds are comma-separated numbers")
    if a.runs < 1 or not seeds or any(v <= 0 for v in speeds):
        fail("--runs must be at least 1 and every speed above 0")
    tmp = tempfile.mkdtemp(prefix="corridor-speeds-")
    jobs = []
    for seed in seeds:
        for run in range(a.runs):
            gen = subprocess.run([a.gaplan, "gen", "--suite", "rooms", "--row", "corridor",
                                  "--run", str(run), "--seed", str(seed), "--robot", "unicycle",
                                  "--sensing", a.sensing], capture_output=True, text=True)
            if gen.returncode != 0:
                fail(f"gaplan gen failed: {gen.stderr.strip()}")
            scenario = json.loads(gen.stdout)
            for v in speeds:
                scenario["robot"]["max_speed"] = v
                path = os.path.join(tmp, f"{seed}-{run}-{v}.json")
                with open(path, "w") as f:
                    json.dump(scenario, f)
                jobs.append((v, path))

    def drive(job):
        v, path = job
        out = subprocess.run([a.gaplan, "run", path, "--json", "--quiet"], capture_output=True,
                             text=True)
        if out.returncode != 0:
            fail(f"gaplan run {path} failed: {out.stderr.strip()}")
        return v, json.loads(out.stdout)

    totals = {v: [0, 0, 0, 0] for v in speeds}  # episodes, reached, steps, runs
    with ThreadPoolExecutor(2) as ex:
        for v, r in ex.map(drive, jobs):
            t = totals[v]
            t[0] += r["collisions"]
            t[1] += 1 if r["reached"] else 0
            t[2] += r["steps"]
            t[3] += 1
    shutil.rmtree(tmp, ignore_errors=True)
    for v in speeds:
        e, reached, steps, n = totals[v]
        print(f"{a.sensing} max_speed {v:g}: {e} contact episodes, reached {reached}/{n}, "
              f"mean steps {steps / n:.1f}")


if __name__ == "__main__":
    main()
