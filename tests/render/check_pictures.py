"""Pictures and the replay page from the command line: valid SVG, the parts
drawn, nothing external, nothing written on error.
Usage: /usr/bin/python3 check_pictures.py GAPLAN"""
import os
import re
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

g = sys.argv[1]
NS = "{http://www.w3.org/2000/svg}"
fails = 0


def check(name, ok):
    global fails
    print(("ok: " if ok else "FAIL: ") + name)
    fails += 0 if ok else 1


def svg(path):
    root = ET.parse(path).getroot()  # raises on malformed XML
    text = open(path, encoding="utf-8").read()
    external = [u for u in re.findall(r'(?:href|src)="([^"]*)"', text) if not u.startswith("#")]
    external += [u for u in re.findall(r"url\(([^)]*)\)", text) if not u.startswith("#")]
    check(f"{os.path.basename(path)}: no external resources", not external)
    check(f"{os.path.basename(path)}: is an <svg> with a title", root.tag == NS + "svg" and root.find(NS + "title") is not None)
    return root


def groups(root):
    return {e.get("class") for e in root.iter() if e.get("class")}


with tempfile.TemporaryDirectory() as tmp:
    s = os.path.join(tmp, "s.json")
    with open(s, "w") as f:
        subprocess.run([g, "gen", "--obstacles", "80", "--seed", "3"], stdout=f, check=True)
    out = {k: os.path.join(tmp, k) for k in ["run.svg", "conv.svg", "replay.html"]}
    r = subprocess.run([g, "run", s, "--svg", out["run.svg"], "--map-step", "10", "--convergence-svg", out["conv.svg"],
                        "--html", out["replay.html"], "--quiet"], capture_output=True, text=True)
    check("run with every picture exits 0", r.returncode == 0 and r.stderr == "")
    root = svg(out["run.svg"])
    check("run.svg has the cost map, trails, closest approaches, velocities, path, map step, scale bar",
          {"costmap", "trails", "obstacles-closest", "obstacles-at-end", "velocity", "robot-path", "contacts",
           "map-step", "goal", "scale-bar"} <= groups(root))
    text = open(out["run.svg"]).read()
    check("run.svg has a legend and axes in metres", all(w in text for w in ["robot path, time (s)", ">x (m)<", ">y (m)<", "contact: "]))
    root = svg(out["conv.svg"])
    check("conv.svg has min and mean lines", {"min", "mean"} <= groups(root))
    html = open(out["replay.html"], encoding="utf-8").read()
    check("replay.html is one file, nothing fetched", not re.search(r'(src|href)="(https?:)?//', html) and "fetch(" not in html)
    check("replay.html has the controls", all(f'id="{i}"' in html for i in ["play", "pause", "step", "time", "show-plan", "show-sensor", "show-map"]))

    # A run without a cost map: the straight-line planner.
    r = subprocess.run([g, "run", s, "--planner", "straight", "--svg", out["run.svg"] + ".2", "--quiet"], capture_output=True)
    check("straight planner picture exits 0", r.returncode == 0)
    svg(out["run.svg"] + ".2")

    # Errors: exit 2, one message, no file at all (nor a temporary one).
    import json
    steps = json.loads(subprocess.run([g, "run", s, "--json", "--quiet"], capture_output=True, text=True, check=True).stdout)["steps"]
    max_steps = json.load(open(s))["max_steps"]
    before = set(os.listdir(tmp))
    for args, want in [(["--planner", "straight", "--svg", "x.svg", "--map-step", "3"], "builds no cost map"),
                       (["--svg", "x.svg", "--map-step", str(max_steps)], f"--map-step {max_steps}"),
                       (["--svg", "x.svg", "--html", "y.html", "--map-step", str(steps)], "the run ended after"),
                       (["--html", os.path.join(tmp, "no", "such", "dir.html")], "cannot write")]:
        args = [a if not a.endswith((".svg", ".html")) or os.path.isabs(a) else os.path.join(tmp, a) for a in args]
        r = subprocess.run([g, "run", s, *args, "--trace", os.path.join(tmp, "t.jsonl")], capture_output=True, text=True)
        check(f"error {want!r}: exit 2 and the message", r.returncode == 2 and want in r.stderr and r.stderr.count("\n") == 1)
        check(f"error {want!r}: nothing written", set(os.listdir(tmp)) == before)
    r = subprocess.run([g, "run", s, "--map-step", "3"], capture_output=True, text=True)
    check("--map-step needs --svg", r.returncode == 2)

    # The bench pictures.
    d = os.path.join(tmp, "bench")
    r = subprocess.run([g, "bench", "--runs", "2", "--rows", "20", "--planner", "ga,straight", "--svg", d, "--quiet"],
                       capture_output=True, text=True)
    check("bench --svg exits 0", r.returncode == 0)
    names = sorted(os.listdir(d)) if os.path.isdir(d) else []
    check("bench --svg writes the suite chart and the GA's convergence", names == ["table1-convergence-ga-20.svg", "table1.svg"])
    for n in names:
        svg(os.path.join(d, n))
    if "table1.svg" in names:
        text = open(os.path.join(d, "table1.svg")).read()
        check("table1.svg names both planners and the three panels",
              all(w in text for w in [">ga<", ">straight<", "average steps", "average contact episodes", "planning time"]))

sys.exit(1 if fails else 0)
