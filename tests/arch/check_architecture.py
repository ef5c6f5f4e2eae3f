#!/usr/bin/env python3
"""The tree's shape, checked: every module includes only modules before it
(STYLE.md: geometry -> world -> costmap -> planning -> ga, baselines -> registry
-> sim -> suite -> io -> render -> apps; ga and baselines are peers that never
include each other), only io includes nlohmann, only apps includes CLI11, and the
umbrella header includes every public header; only io includes yaml-cpp and stb. Usage: check_architecture.py SOURCE_DIR"""
import os
import re
import sys

ORDER = ["geometry", "world", "costmap", "planning", ("ga", "baselines"), "registry", "sim", "suite", "io",
         "render"]
RANK = {}
for i, m in enumerate(ORDER):
    for name in (m if isinstance(m, tuple) else (m,)):
        RANK[name] = i
INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]([^>"]+)[>"]', re.M)


def files_of(root, module):
    for base in (os.path.join(root, "include", "gaplan", module), os.path.join(root, "src", module)):
        if os.path.isdir(base):
            for f in sorted(os.listdir(base)):
                if f.endswith((".hpp", ".cpp")):
                    yield os.path.join(base, f)


def main():
    root = sys.argv[1]
    errors = []
    for module in RANK:
        for path in files_of(root, module):
            text = open(path, encoding="utf-8").read()
            for inc in INCLUDE.findall(text):
                rel = os.path.relpath(path, root)
                if inc.startswith("gaplan/") and inc.count("/") == 2:
                    dep = inc.split("/")[1]
                    if dep not in RANK:
                        errors.append(f"{rel}: includes {inc}: not a module")
                    elif dep != module and RANK[dep] >= RANK[module]:
                        errors.append(f"{rel}: includes {inc}: module {module} may use only modules before it")
                if inc.startswith("nlohmann/") and module != "io":
                    errors.append(f"{rel}: includes {inc}: only io knows JSON")
                if (inc.startswith("yaml-cpp/") or inc.startswith("stb")) and module != "io":
                    errors.append(f"{rel}: includes {inc}: only io reads YAML and images")
                if inc.startswith("CLI/"):
                    errors.append(f"{rel}: includes {inc}: only apps parse command lines")
    umbrella = open(os.path.join(root, "include", "gaplan", "gaplan.hpp"), encoding="utf-8").read()
    have = set(INCLUDE.findall(umbrella))
    for dirpath, _, names in os.walk(os.path.join(root, "include", "gaplan")):
        for n in names:
            rel = os.path.relpath(os.path.join(dirpath, n), os.path.join(root, "include"))
            if n.endswith(".hpp") and rel != "gaplan/gaplan.hpp" and rel not in have:
                errors.append(f"include/gaplan/gaplan.hpp: misses {rel}")
    for e in errors:
        print("FAIL:", e)
    print(f"{len(errors)} problems")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
