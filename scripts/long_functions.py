#!/usr/bin/python3
"""Lists the functions of src/ and apps/ longer than 80 lines (issue 27: split them into
named helpers). Functions: clang-tidy-14's readability-function-size with LineThreshold 80
(lines of the body, blank and comment lines included), from build/release's
compile_commands.json (run `make build` first). Lambdas, which that check counts only as
part of the function around them: a scan of the text for `](...) {` and its matching brace.
(--all, once needed for src/ga/ while it was rewritten, is accepted and changes nothing.)

Usage: scripts/long_functions.py [--lines N] [FILE...]   (default: src/ and apps/)
Prints `file:line: name: N lines`, longest first; exits 1 when any is listed."""
import os
import re
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DB = os.path.join(ROOT, "build", "release")

args = sys.argv[1:]
args = [a for a in args if a != "--all"]
limit = 80
if "--lines" in args:
    i = args.index("--lines")
    limit = int(args[i + 1])
    del args[i : i + 2]
if args:
    files = args
else:
    listed = subprocess.run(["git", "ls-files", "src/*.cpp", "apps/*.cpp"], cwd=ROOT,
                            capture_output=True, text=True, check=True).stdout.split()
    files = listed
if not os.path.exists(os.path.join(DB, "compile_commands.json")):
    sys.exit("long_functions: no build/release/compile_commands.json: run make build")

config = ("{Checks: '-*,readability-function-size', CheckOptions: "
          f"[{{key: readability-function-size.LineThreshold, value: {limit}}}]}}")
WARN = re.compile(r"^(.*?):(\d+):\d+: warning: function '([^']*)' exceeds")
NOTE = re.compile(r"note: (\d+) lines including")


def functions(path):
    out = subprocess.run(["clang-tidy-14", "-p", DB, "--quiet", f"--config={config}", path],
                         cwd=ROOT, capture_output=True, text=True).stdout
    found, current = [], None
    for line in out.splitlines():
        w = WARN.search(line)
        if w:
            current = (os.path.relpath(w.group(1), ROOT), int(w.group(2)), w.group(3))
            continue
        n = NOTE.search(line)
        if n and current:
            found.append((*current, int(n.group(1))))
            current = None
    return found


LAMBDA = re.compile(r"\]\s*(\([^()]*(\([^()]*\)[^()]*)*\))?\s*(mutable\s*)?(->\s*[\w:<>&*, ]+)?\{\s*$")


def lambdas(path):
    """Lambdas whose body spans more than `limit` lines: the text from `{` to its match
    (braces in strings and comments are rare enough here to ignore)."""
    lines = open(os.path.join(ROOT, path)).read().split("\n")
    found = []
    for i, line in enumerate(lines):
        code = line.split("//")[0]
        if not LAMBDA.search(code.rstrip()):
            continue
        depth = 0
        for j in range(i, len(lines)):
            depth += lines[j].split("//")[0].count("{") - lines[j].split("//")[0].count("}")
            if depth <= 0 and j > i:
                if j - i - 1 > limit:
                    found.append((path, i + 1, "lambda", j - i - 1))
                break
    return found


with ThreadPoolExecutor(max_workers=2) as pool:
    results = [r for rs in pool.map(functions, files) for r in rs]
results += [r for f in files for r in lambdas(f)]
results.sort(key=lambda r: -r[3])
for path, line, name, n in results:
    print(f"{path}:{line}: {name}: {n} lines")
sys.exit(1 if results else 0)
