"""Runs every code example in docs/*.md that is tagged for testing: a fenced
block whose info string is "sh test", "python test" or "cpp test". The blocks of
one file run in order in one temporary folder, so later ones may use the files
earlier ones wrote. sh: bash -euo pipefail with `gaplan` first on PATH; python:
/usr/bin/python3 with the module on PYTHONPATH; cpp: compiled against the build
tree's libraries and run. Any non-zero exit fails the test."""
import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile

p = argparse.ArgumentParser()
p.add_argument("--gaplan", required=True)
p.add_argument("--python-path", required=True)
p.add_argument("--include", required=True)
p.add_argument("--libs", required=True, help="module archives, ';'-separated, in link order")
p.add_argument("docs")
a = p.parse_args()

FENCE = re.compile(r"^```([a-z+]+) test\s*\n(.*?)^```\s*$", re.M | re.S)
bindir = tempfile.mkdtemp()
os.symlink(os.path.abspath(a.gaplan), os.path.join(bindir, "gaplan"))
env = dict(os.environ, PATH=bindir + os.pathsep + os.environ["PATH"], PYTHONPATH=a.python_path)
fails = count = 0
for name in sorted(os.listdir(a.docs)):
    if not name.endswith(".md"):
        continue
    text = open(os.path.join(a.docs, name), encoding="utf-8").read()
    with tempfile.TemporaryDirectory() as work:
        for m in FENCE.finditer(text):
            lang, code = m.group(1), m.group(2)
            line = text.count("\n", 0, m.start()) + 1
            count += 1
            if lang in ("sh", "bash"):
                cmd = ["bash", "-euo", "pipefail", "-c", code]
            elif lang == "python":
                cmd = ["/usr/bin/python3", "-c", code]
            elif lang == "cpp":
                src, exe = os.path.join(work, f"example{line}.cpp"), os.path.join(work, f"example{line}")
                open(src, "w").write(code)
                libs = [l for l in re.split(r"[;\s]+", a.libs) if l]
                build = subprocess.run(["c++", "-std=c++20", "-O1", "-I", a.include, src, *libs, "-lfmt", "-lyaml-cpp", "-lstb", "-o", exe],
                                       capture_output=True, text=True)
                if build.returncode != 0:
                    print(f"FAIL: {name}:{line}: cpp example does not build\n{build.stderr}")
                    fails += 1
                    continue
                cmd = [exe]
            else:
                print(f"FAIL: {name}:{line}: unknown example language {lang}")
                fails += 1
                continue
            r = subprocess.run(cmd, cwd=work, env=env, capture_output=True, text=True, timeout=240)
            if r.returncode != 0:
                print(f"FAIL: {name}:{line}: {lang} example exits {r.returncode}\n{r.stdout[-2000:]}{r.stderr[-2000:]}")
                fails += 1
            else:
                print(f"ok: {name}:{line}: {lang}")
shutil.rmtree(bindir)
print(f"{count} examples, {fails} failed")
sys.exit(1 if fails or count == 0 else 0)
