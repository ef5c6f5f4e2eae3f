#!/usr/bin/env python3
"""One table1 cycle where the GA loses its way (docs/tuning-log.md, "Restarts and the wait
repair"): table1 at 200 obstacles, seed 31337, run 29, driven by the GA as it was before
restarts and the wait repair. The robot and the obstacles it sees at step 18 become a
scenario of their own, and its first cycle is planned by 8 seeds of the default GA and of
one with 80 paths and 100 generations (a first cycle never restarts). Then the whole
run with the GA before, with 80 paths, with 80 paths and 100 generations, and the oracle.

Usage: scripts/one_cycle.py GAPLAN [OUT_DIR]"""
import json
import os
import subprocess
import sys

g = sys.argv[1]
out = sys.argv[2] if len(sys.argv) > 2 else "out/bench"
os.makedirs(out, exist_ok=True)
before = ["--param", "restarts=0", "--param", "skip_waits=0"]
big = ["--param", "population=80", "--param", "generations=100", "--param", "stall_generations=0"]
run = os.path.join(out, "one-cycle-run.json")
trace = os.path.join(out, "one-cycle-trace.jsonl")
subprocess.run([g, "gen", "--suite", "table1", "--obstacles", "200", "--seed", "31337", "--run", "29", "-o", run],
               check=True)


def gaplan_run(scenario, *args):
    r = subprocess.run([g, "run", scenario, "--quiet", "--json", *args], check=True, capture_output=True, text=True)
    return json.loads(r.stdout)


gaplan_run(run, "--planner", "ga", "--trace", trace, *before)
step = [json.loads(line) for line in open(trace)][18]
cycle = json.load(open(run))
cycle["robot"]["start"] = step["robot"]
cycle["obstacles"] = [{"id": o["id"], "position": o["p"], "radius": o["r"], "velocity": o["v"]}
                      for o in step["obstacles"]]
cycle["max_steps"] = 1
cycle_file = os.path.join(out, "one-cycle-step18.json")
json.dump(cycle, open(cycle_file, "w"))
first = os.path.join(out, "one-cycle-first.jsonl")
for label, extra in (("default GA", []), ("80 paths, 100 generations", big)):
    costs = []
    for seed in range(1, 9):
        gaplan_run(cycle_file, "--planner", "ga", "--seed", str(seed), "--trace", first, *extra)
        costs.append(round(json.loads(open(first).readline())["cost"], 1))
    print(f"step 18 of the run, best cost of the first cycle, {label}, seeds 1-8: {costs}")
for label, args in (("the GA before", ["--planner", "ga", *before]),
                    ("80 paths", ["--planner", "ga", *before, "--param", "population=80"]),
                    ("80 paths, 100 generations", ["--planner", "ga", *before, *big]),
                    ("oracle", ["--planner", "oracle"])):
    r = gaplan_run(run, *args)
    print(f"the run, {label}: {r['steps']} steps, median cycle {r['plan_ms']['median']:.3f} ms")
