#!/usr/bin/env python3
"""Contact episodes in all per planner (and per row), arrivals and mean steps, from a
bench JSON (gaplan bench --json): the totals docs/tuning-log.md's sensing tables give, and the
contact-free arrivals. With --from-run K only the runs numbered K and up count (the windows
of a longer crowds bench that a shorter one does not hold).
Usage: scripts/contact_totals.py BENCH.json [--from-run K]"""
import json
import sys

args = sys.argv[1:]
first = 0
if "--from-run" in args:
    i = args.index("--from-run")
    if i + 1 >= len(args):
        sys.exit("error: --from-run needs a run number")
    first = int(args[i + 1])
    del args[i : i + 2]
d=json.load(open(args[0]))
for p,pj in d["planners"].items():
    tot=0; reached=0; n=0; steps=0; free=0; rows=[]
    for r in pj["rows"]:
        runs=[x for x in r["per_run"] if x["run"]>=first]
        c=sum(x["collisions"] for x in runs); tot+=c
        reached+=sum(1 for x in runs if x["reached"]); n+=len(runs)
        free+=sum(1 for x in runs if x["reached"] and x["collisions"]==0)
        steps+=sum(x["steps"] for x in runs)
        rows.append("%s:%d"%(r["label"],c))
    if n == 0:
        sys.exit("error: no run numbered %d or more" % first)
    print("%-28s contacts %4d  per run %.3f  reached %d/%d  mean steps %.2f  contact-free %d  | %s"%(p,tot,tot/n,reached,n,steps/n,free," ".join(rows)))
