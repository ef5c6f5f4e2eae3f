#!/usr/bin/env python3
"""Are two bench JSON files (gaplan bench --json) the same results? Timings and
what names the build are left out: plan_ms, checksum, version, shard, and the keys
given with --ignore (robot, when one file predates robot models).
Usage: scripts/bench_equal.py A.json B.json [--ignore KEY,...]; exit 0 when equal."""
import json
import sys

args = sys.argv[1:]
ignore = {"plan_ms", "checksum", "version", "shard"}
if "--ignore" in args:
    i = args.index("--ignore")
    ignore |= set(args[i + 1].split(","))
    del args[i : i + 2]
a_path, b_path = args


def strip(v):
    if isinstance(v, dict):
        return {k: strip(x) for k, x in v.items() if k not in ignore}
    if isinstance(v, list):
        return [strip(x) for x in v]
    return v


a, b = (strip(json.load(open(p))) for p in (a_path, b_path))
if a == b:
    print(f"equal: {a_path} and {b_path} (ignoring {', '.join(sorted(ignore))})")
    sys.exit(0)


def first_difference(x, y, at=""):
    if type(x) is not type(y):
        return at or "/", x, y
    if isinstance(x, dict):
        for k in sorted(set(x) | set(y)):
            if k not in x or k not in y:
                return f"{at}/{k}", x.get(k), y.get(k)
            d = first_difference(x[k], y[k], f"{at}/{k}")
            if d:
                return d
        return None
    if isinstance(x, list):
        if len(x) != len(y):
            return f"{at} (length)", len(x), len(y)
        for i, (p, q) in enumerate(zip(x, y)):
            d = first_difference(p, q, f"{at}/{i}")
            if d:
                return d
        return None
    return None if x == y else (at, x, y)


where, x, y = first_difference(a, b)
print(f"differ at {where}: {json.dumps(x)[:200]} vs {json.dumps(y)[:200]}")
sys.exit(1)
