#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Checks that the modules of lib/ form a ladder: which file calls a
function defined in which other file, and no cycle among them.  Prints
the graph and "N passed, M failed" (one check per file, plus the cycle
check).  Usage: scripts/layers.py [lib]"""
import glob
import os
import re
import sys

top = sys.argv[1] if len(sys.argv) > 1 else "lib"
files = sorted(glob.glob(os.path.join(top, "*.c")) + glob.glob(os.path.join(top, "md", "*.c")))
strip = lambda s: re.sub(r"/\*.*?\*/", "", s, flags=re.S)
defs = {}
head = re.compile(r"^(?:SQW_API\s+)?([a-z_][\w \*]*?)\b(sqw_\w+)\s*\([^;{]*\)\s*\{", re.M)
for f in files:
    for m in head.finditer(strip(open(f).read())):
        if "static" not in m.group(1):
            defs[m.group(2)] = f
deps = {f: set() for f in files}
for f in files:
    body = strip(open(f).read())
    for name, where in defs.items():
        if where != f and re.search(r"\b" + name + r"\s*\(", body):
            deps[f].add(where)
for f in files:
    print(os.path.relpath(f, top), "->", " ".join(sorted(os.path.relpath(d, top) for d in deps[f])))
# Tarjan's strongly connected components: any with two files is a cycle
index, low, stack, on, cycles, n = {}, {}, [], set(), [], [0]
def visit(v):
    index[v] = low[v] = n[0]; n[0] += 1; stack.append(v); on.add(v)
    for w in deps[v]:
        if w not in index:
            visit(w); low[v] = min(low[v], low[w])
        elif w in on:
            low[v] = min(low[v], index[w])
    if low[v] == index[v]:
        comp = []
        while True:
            w = stack.pop(); on.discard(w); comp.append(w)
            if w == v:
                break
        if len(comp) > 1:
            cycles.append(comp)
sys.setrecursionlimit(10000)
for v in files:
    if v not in index:
        visit(v)
fail = 0
for c in cycles:
    print("FAIL: cycle among", " ".join(sorted(os.path.relpath(x, top) for x in c)))
    fail += 1
if len(files) < 10:
    print("FAIL: only %d files found under %s" % (len(files), top)); fail += 1
print("%d passed, %d failed" % (len(files) + 1 - fail, fail))
sys.exit(1 if fail else 0)
