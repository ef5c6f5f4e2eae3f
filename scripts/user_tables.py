#!/usr/bin/env python3
"""The tables of BENCHMARKS.md, in Markdown, from bench JSON files (gaplan bench --json).

  table1 FILE          per row, each planner's avg steps / contact episodes per run, the
                       paper's Table 1 beside them (a run that misses counts max_steps;
                       "reached" is shown where a planner missed)
  totals FILE... [--from-run K] [--row LABEL]
                       per planner: contact episodes, reached, mean steps, contact-free
                       arrivals and their mean steps; with --from-run only the runs numbered
                       K and up (the crowd windows no choice was made on); with --row, that
                       row's contact episodes and mean steps beside them
  static FILE...       per planner, for each file (suite) side by side: contact-free
                       arrivals, their avg steps, contact episodes; and the shortest path
  models FILE... [--from-run K]
                       one line per file (world, robot, sensing), one cell per planner:
                       contact episodes, reached / runs, mean steps; --from-run applies to
                       the crowds' files only
  cycle FILE... [--from-run K]
                       as models, with the contact-free arrivals and the median planning ms
                       (the oracle's: "-") in each cell: contact episodes, contact-free
                       arrivals / runs, mean steps, median ms
  speed FILE... [--from-run K] [--p99]
                       per planner, each file's median (and p99) planning ms over every cycle
                       (the oracle left out: it searches a few times a run and replays)

Usage: scripts/user_tables.py KIND FILE... [--from-run K] [--row LABEL] [--p99]"""
import argparse
import json
import statistics

PAPER = {"20": (91.2, 0.0), "80": (120.4, 0.2), "200": (211.3, 9.1)}

ap = argparse.ArgumentParser()
ap.add_argument("kind", choices=["table1", "totals", "static", "models", "cycle", "speed"])
ap.add_argument("files", nargs="+")
ap.add_argument("--from-run", type=int, default=0)
ap.add_argument("--p99", action="store_true", help="speed: the p99 beside the median")
ap.add_argument("--row", default="", help="only this row where a file has it (speed: table1's 200)")
a = ap.parse_args()
docs = [json.load(open(f)) for f in a.files]


def runs_of(p):
    rows = [row for row in p["rows"] if row["label"] == a.row] or p["rows"]
    return [r for row in rows for r in row["per_run"] if r["run"] >= a.from_run]


def planner_header(docs):
    """Every planner of the files, in order, printed as a table's header (its first column
    the world, robot and sensing)."""
    names = []
    for d in docs:
        names += [n for n in d["planners"] if n not in names]
    print("| world, robot, sensing | " + " | ".join(f"`{n}`" for n in names) + " |")
    print("|---" * (len(names) + 1) + "|")
    return names


def totals(runs):
    free = [r["steps"] for r in runs if r["reached"] and r["collisions"] == 0]
    return {
        "n": len(runs),
        "contacts": sum(r["collisions"] for r in runs),
        "reached": sum(r["reached"] for r in runs),
        "steps": sum(r["steps"] for r in runs) / len(runs),
        "free": len(free),
        "free_steps": sum(free) / len(free) if free else float("nan"),
    }


def what(d):
    robot = d.get("robot", "holonomic")
    sensing = d.get("sensing", "exact")
    return f"{d['suite']}, {robot}, {sensing}"


if a.kind == "table1":
    d = docs[0]
    names = list(d["planners"])
    print("| row (density) | paper's GA (its world) | " + " | ".join(f"`{n}`" for n in names) + " |")
    print("|---" * (len(names) + 2) + "|")
    for i, row in enumerate(next(iter(d["planners"].values()))["rows"]):
        ps = PAPER.get(row["label"])
        cells = [f"{row['label']} ({row['density']:g})", f"{ps[0]:.1f} / {ps[1]:.1f}" if ps else "-"]
        for n in names:
            r = d["planners"][n]["rows"][i]
            c = f"{r['steps']['avg']:.2f} / {r['collisions']['avg']:.2f}"
            if r["reached"] < r["count"]:
                c += f" ({r['reached']}/{r['count']} reached)"
            cells.append(c)
        print("| " + " | ".join(cells) + " |")
    print(f"\nseed {d['seed']}, {d['runs']} runs a row; cells: avg steps / contact episodes per run")
elif a.kind == "totals":
    extra = f" | {a.row}: contact episodes, mean steps" if a.row else ""
    print("| planner | contact episodes (per run) | reached | mean steps | contact-free arrivals | "
          "their mean steps" + extra + " |")
    print("|---" * (7 if a.row else 6) + "|")
    for d in docs:
        for n, p in d["planners"].items():
            t = totals([r for row in p["rows"] for r in row["per_run"] if r["run"] >= a.from_run])
            cells = (f"`{n}` | {t['contacts']} ({t['contacts'] / t['n']:.2f}) | {t['reached']} / {t['n']} | "
                     f"{t['steps']:.2f} | {t['free']} | {t['free_steps']:.2f}")
            if a.row:
                rt = totals(runs_of(p))
                cells += f" | {rt['contacts']}, {rt['steps']:.2f}"
            print("| " + cells + " |")
    d = docs[0]
    print(f"\nseed {d['seed']}, runs {a.from_run} to {d['runs'] - 1} of each row ({', '.join(what(d) for d in docs)})")
elif a.kind == "static":
    names = [n for n in docs[0]["planners"] if all(n in d["planners"] for d in docs)]
    print("| planner | " + " | ".join(f"{d['suite']}: contact-free arrivals, their avg steps, contact episodes"
                                       for d in docs) + " |")
    print("|---" * (len(docs) + 1) + "|")
    for n in names:
        cells = []
        for d in docs:
            t = totals(runs_of(d["planners"][n]))
            steps = f"{t['free_steps']:.2f}" if t["free"] else "-"
            cells.append(f"{t['free']} / {t['n']}, {steps}, {t['contacts']}")
        print(f"| `{n}` | " + " | ".join(cells) + " |")
    cells = []
    for d in docs:
        sh = [r["shortest_steps"] for r in runs_of(next(iter(d["planners"].values())))
              if r.get("shortest_steps", -1) >= 0]
        cells.append(f"{sum(sh) / len(sh):.2f} steps over {len(sh)} worlds" if sh else "-")
    print("| shortest path | " + " | ".join(cells) + " |")
    print("\n" + "; ".join(f"{d['suite']} seed {d['seed']}, {d['runs']} runs a row" for d in docs))
elif a.kind == "cycle":
    names = planner_header(docs)
    for d in docs:
        cells = []
        for n in names:
            if n not in d["planners"]:
                cells.append("-")
                continue
            first = a.from_run if d["suite"] == "crowds" else 0
            runs = [r for row in d["planners"][n]["rows"] for r in row["per_run"] if r["run"] >= first]
            t = totals(runs)
            ms = [x for r in runs for x in r["plan_ms"]]
            med = f"{statistics.median(ms):.3f}" if ms and n != "oracle" else "-"
            cells.append(f"{t['contacts']}, {t['free']} / {t['n']}, {t['steps']:.1f}, {med}")
        print(f"| {what(d)} | " + " | ".join(cells) + " |")
    print("\n" + "; ".join(sorted({f"seed {d['seed']}, {d['runs']} runs a row" for d in docs})) +
          (f"; the crowds' runs {a.from_run} and up" if a.from_run else "") +
          "; cells: contact episodes, contact-free arrivals / runs, mean steps, median ms a cycle")
elif a.kind == "models":
    names = planner_header(docs)
    for d in docs:
        cells = []
        for n in names:
            if n not in d["planners"]:
                cells.append("-")
                continue
            first = a.from_run if d["suite"] == "crowds" else 0
            rows = [row for row in d["planners"][n]["rows"] if row["label"] == a.row] or d["planners"][n]["rows"]
            t = totals([r for row in rows for r in row["per_run"] if r["run"] >= first])
            cells.append(f"{t['contacts']}, {t['reached']} / {t['n']}, {t['steps']:.1f}")
        print(f"| {what(d)} | " + " | ".join(cells) + " |")
    print("\n" + "; ".join(sorted({f"seed {d['seed']}, {d['runs']} runs a row" for d in docs})) +
          (f"; the crowds' runs {a.from_run} and up" if a.from_run else "") +
          "; cells: contact episodes, reached, mean steps")
else:  # speed
    names = []
    for d in docs:  # the oracle searches a few times a run and replays: it has no cycle time
        names += [n for n in d["planners"] if n not in names and n != "oracle"]
    def head(d):
        has = any(row["label"] == a.row for p in d["planners"].values() for row in p["rows"])
        return f"{d['suite']}, row {a.row}" if has else d["suite"]
    print("| planner | " + " | ".join(head(d) for d in docs) + " |")
    print("|---" * (len(docs) + 1) + "|")
    for n in names:
        cells = []
        for d in docs:
            if n not in d["planners"]:
                cells.append("-")
                continue
            ms = sorted(x for r in runs_of(d["planners"][n]) for x in r["plan_ms"])
            if not ms:
                cells.append("-")
                continue
            p99 = ms[min(len(ms) - 1, int(0.99 * len(ms)))]
            cells.append(f"{statistics.median(ms):.3f}" + (f" / {p99:.3f}" if a.p99 else ""))
        print(f"| `{n}` | " + " | ".join(cells) + " |")
    print("\n" + "; ".join(f"{d['suite']} seed {d['seed']}" for d in docs) 
          + (f"; runs {a.from_run} and up" if a.from_run else "") + "; cells: median" + (" / p99" if a.p99 else "") + " ms a cycle")
