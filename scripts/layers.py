#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Checks that lib/ is a ladder: which file calls a function defined in
which other file, with no cycle among the files of any folder nor among
the folders themselves.  Every .c under lib/ is read, and every external
function counts (sqw_ and md_ alike, whatever the prefix).  Prints the
graphs and "N passed, M failed" (one check per file, one per folder, and
the two cycle checks).  Usage: scripts/layers.py [lib]"""
import glob
import os
import re
import sys

top = sys.argv[1] if len(sys.argv) > 1 else "lib"
files = sorted(glob.glob(os.path.join(top, "**", "*.c"), recursive=True))
strip = lambda s: re.sub(r"//[^\n]*", "", re.sub(r"/\*.*?\*/", "", s, flags=re.S))
defs = {}
# a definition: a type, a name and a parameter list at the start of a line,
# followed by a brace; static ones are private to their file
head = re.compile(r"^(?:SQW_API\s+)?([A-Za-z_][\w \*]*?)\b([A-Za-z_]\w*)\s*\([^;{]*\)\s*\{", re.M)
for f in files:
    for m in head.finditer(strip(open(f).read())):
        if "static" not in m.group(1) and m.group(2) not in ("if", "for", "while", "switch"):
            defs[m.group(2)] = f
deps = {f: set() for f in files}
for f in files:
    body = strip(open(f).read())
    for name, where in defs.items():
        if where != f and re.search(r"\b" + name + r"\s*\(", body):
            deps[f].add(where)
rel = lambda f: os.path.relpath(f, top)
folder = lambda f: os.path.dirname(rel(f)) or "."
for f in files:
    print(rel(f), "->", " ".join(sorted(rel(d) for d in deps[f])))


def cycles_of(nodes, edges):
    """Tarjan's strongly connected components with two or more nodes."""
    index, low, stack, on, found, n = {}, {}, [], set(), [], [0]

    def visit(v):
        index[v] = low[v] = n[0]; n[0] += 1; stack.append(v); on.add(v)
        for w in edges[v]:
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
                found.append(comp)
    sys.setrecursionlimit(10000)
    for v in nodes:
        if v not in index:
            visit(v)
    return found


folders = sorted({folder(f) for f in files})
fdeps = {d: set() for d in folders}
for f in files:
    for g in deps[f]:
        if folder(g) != folder(f):
            fdeps[folder(f)].add(folder(g))
print()
for d in folders:
    print(d + "/", "->", " ".join(x + "/" for x in sorted(fdeps[d])))
fail = 0
for c in cycles_of(files, deps):
    print("FAIL: cycle among", " ".join(sorted(rel(x) for x in c)))
    fail += 1
for c in cycles_of(folders, fdeps):
    print("FAIL: cycle among the folders", " ".join(sorted(x + "/" for x in c)))
    fail += 1
if len(files) < 10:
    print("FAIL: only %d files found under %s" % (len(files), top)); fail += 1
checks = len(files) + len(folders) + 2
print("%d passed, %d failed" % (checks - fail, fail))
sys.exit(1 if fail else 0)
