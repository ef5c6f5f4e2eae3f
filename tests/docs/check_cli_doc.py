"""docs/cli.md against `gaplan --help`: every subcommand has a section "## gaplan NAME"
and a row in the commands table, and every option a subcommand's --help lists is
named in its section (and every option the section names is in --help).
Usage: /usr/bin/python3 check_cli_doc.py GAPLAN docs/cli.md"""
import re
import subprocess
import sys

gaplan, doc_path = sys.argv[1], sys.argv[2]
doc = open(doc_path, encoding="utf-8").read()
fails = []


def help_text(*args):
    return subprocess.run([gaplan, *args, "--help"], check=True, capture_output=True, text=True).stdout


def section(name):
    m = re.search(r"^## gaplan " + re.escape(name) + r"\n(.*?)(?=^## |\Z)", doc, re.S | re.M)
    return m.group(1) if m else None


def options(text):
    return set(re.findall(r"(?<![\w-])(--[a-z][a-z0-9-]*)", text)) - {"--help"}


top = help_text()
subcommands = re.findall(r"^  ([a-z][a-z-]+)\s{2,}\S", top.split("Subcommands:")[1], re.M)
if len(subcommands) < 7:
    fails.append(f"gaplan --help lists only {subcommands}")
helps = {sub: help_text(sub) for sub in subcommands}
for sub in subcommands:
    if not re.search(r"^\| `gaplan " + re.escape(sub) + r"\b", doc, re.M):
        fails.append(f"{sub}: no row in the commands table")
    body = section(sub)
    if body is None:
        fails.append(f"{sub}: no section '## gaplan {sub}'")
        continue
    in_help = options(helps[sub])
    # Only the section's option tables and prose, not its example shell blocks.
    prose = re.sub(r"```.*?```", "", body, flags=re.S)
    in_doc = options(prose)
    for o in sorted(in_help - in_doc):
        fails.append(f"{sub}: {o} is in --help but not in docs/cli.md's section")
    others = set().union(*(options(h) for s, h in helps.items() if s != sub))
    for o in sorted(in_doc - in_help - others):
        # Prose may name another command's option (bench's --shard in merge's section).
        fails.append(f"{sub}: docs/cli.md names {o}, which no --help lists")
    print(f"ok: {sub}: {len(in_help)} options" if not any(f.startswith(sub + ":") for f in fails) else f"FAIL: {sub}")
for f in fails:
    print("FAIL:", f)
sys.exit(1 if fails else 0)
