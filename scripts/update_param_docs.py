#!/usr/bin/env python3
"""Rewrites docs/api.md's parameter tables from `gaplan planners --markdown`.

Usage: scripts/update_param_docs.py BUILD/apps/gaplan   (the test Registry.DocTablesEqualTheDeclarations
checks that the two agree)."""
import pathlib
import subprocess
import sys

doc = pathlib.Path(__file__).resolve().parent.parent / "docs" / "api.md"
text = doc.read_text()
start, end = "<!-- param tables: gaplan planners --markdown -->", "<!-- end of param tables -->"
i, j = text.index(start) + len(start), text.index(end)
tables = subprocess.run([sys.argv[1], "planners", "--markdown"], capture_output=True, text=True, check=True).stdout
doc.write_text(text[:i] + "\n" + tables + text[j:])
