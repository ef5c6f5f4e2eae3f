#!/usr/bin/env python3
"""Contact episodes in all per planner (and per row), arrivals and mean steps, from a
bench JSON (gaplan bench --json): the totals BENCHMARKS.md's sensing tables give.
Usage: scripts/contact_totals.py BENCH.json"""
import json
import sys

d=json.load(open(sys.argv[1]))
for p,pj in d["planners"].items():
    tot=0; reached=0; n=0; steps=0; rows=[]
    for r in pj["rows"]:
        c=sum(x["collisions"] for x in r["per_run"]); tot+=c
        reached+=sum(1 for x in r["per_run"] if x["reached"]); n+=len(r["per_run"])
        steps+=sum(x["steps"] for x in r["per_run"])
        rows.append("%s:%d"%(r["label"],c))
    print("%-28s contacts %4d  per run %.3f  reached %d/%d  mean steps %.2f  | %s"%(p,tot,tot/n,reached,n,steps/n," ".join(rows)))
