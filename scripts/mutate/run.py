#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Mutation testing of lib/ against the test suites (make mutate).

Each mutant of scripts/mutate/mutants.txt is applied, one at a time, to a
scratch copy of the tree (never the real one), built, and run against the
suites it names under a time limit.  It is KILLED only when a suite
reports a failed assertion ("assertion failures: N" with N > 0 from
build/tests/test_sqwell, or a nonzero "M failed" from a script);
a time-out, a crash or a build failure is reported apart and is not a
kill.  A mutant whose original snippet does not occur exactly once in its
file is STALE (the code moved: re-anchor it).

Usage: run.py [--only id,id] [--quick] [--jobs N] [--keep] [--list] [--check]
--check builds and runs nothing: it fails when any mutant is STALE in the
real tree (seconds; make mutate-check, part of make check).
Environment: MUTATE_TIMEOUT (seconds per suite run, default 240).
"""
import argparse
import os
import queue
import re
import shutil
import subprocess
import sys
import tempfile
import threading
import time

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
LIST = os.path.join(os.path.dirname(os.path.abspath(__file__)), "mutants.txt")
SUITE_TIMEOUT = int(os.environ.get("MUTATE_TIMEOUT", "240"))


def parse(path):
    """[id] headers, then key = value lines; orig/repl repeat in pairs.
    In values, \\n is a newline and \\\\ a backslash."""
    muts, cur = [], None
    for ln, line in enumerate(open(path, encoding="utf-8"), 1):
        line = line.rstrip("\n")
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        m = re.match(r"^\[([A-Za-z0-9_.-]+)\]\s*$", line)
        if m:
            cur = {"id": m.group(1), "pairs": [], "suites": [], "why": "", "quick": False,
                   "line": ln}
            muts.append(cur)
            continue
        m = re.match(r"^(\w+)\s*=\s?(.*)$", line)
        if not m or cur is None:
            sys.exit(f"{path}:{ln}: cannot parse: {line!r}")
        k, v = m.group(1), m.group(2)
        v = re.sub(r"\\(.)", lambda x: "\n" if x.group(1) == "n" else x.group(1), v)
        if k == "file":
            cur["file"] = v
        elif k == "orig":
            cur["pairs"].append([v, None])
        elif k == "repl":
            if not cur["pairs"] or cur["pairs"][-1][1] is not None:
                sys.exit(f"{path}:{ln}: repl without orig")
            cur["pairs"][-1][1] = v
        elif k == "suites":
            cur["suites"] = v.split()
        elif k == "why":
            cur["why"] = v
        elif k == "quick":
            cur["quick"] = v.strip() in ("1", "yes", "true")
        else:
            sys.exit(f"{path}:{ln}: unknown key {k}")
    ids = set()
    for m in muts:
        if m["id"] in ids:
            sys.exit(f"{path}: duplicate id {m['id']}")
        ids.add(m["id"])
        if "file" not in m or not m["pairs"] or not m["suites"] or any(
                r is None for _, r in m["pairs"]):
            sys.exit(f"{path}:{m['line']}: mutant {m['id']} needs file, orig/repl, suites")
    return muts


def sh(cmd, cwd, timeout, env=None):
    try:
        p = subprocess.run(cmd, cwd=cwd, shell=True, stdout=subprocess.PIPE,
                           stderr=subprocess.STDOUT, timeout=timeout, env=env)
        return p.returncode, p.stdout.decode("utf-8", "replace"), False
    except subprocess.TimeoutExpired as e:
        out = (e.stdout or b"").decode("utf-8", "replace")
        return -1, out, True


def copy_tree(dst):
    files = subprocess.run(["git", "ls-files", "-co", "--exclude-standard", "-z"], cwd=ROOT,
                           stdout=subprocess.PIPE, check=True).stdout.split(b"\0")
    for f in files:
        if not f:
            continue
        f = f.decode()
        src = os.path.join(ROOT, f)
        if not os.path.isfile(src):
            continue
        d = os.path.join(dst, f)
        os.makedirs(os.path.dirname(d), exist_ok=True)
        shutil.copy2(src, d)


# The baseline: make builds the library and the CLI; the test sources are
# compiled to objects once (as the Makefile compiles them, in one go there),
# so that a mutant costs one library object, the archive and a link.
BUILD_BASE = "make -s -j2 B=build build/libsqwell.a build/sqwell >/dev/null"
TEST_FLAGS = ("-std=c11 -D_XOPEN_SOURCE=700 -O2 -g -Iinclude -Ilib -Itests -Itests/theory "
              "-pthread $(pkg-config --cflags gsl 2>/dev/null)")
LINK = ("cc -pthread -o build/tests/test_sqwell build/mutate_tests/*.o build/libsqwell.a "
        "$(pkg-config --libs gsl 2>/dev/null || echo -lgsl -lgslcblas -lm) -lm")
BUILD = "make -s -j1 B=build build/libsqwell.a >/dev/null && " + LINK


def test_sources(work):
    import glob
    src = sorted(glob.glob(os.path.join(work, "tests", "*", "test_*.c")))
    src += [os.path.join(work, "tests", "theory", "oracle_inner.c"), os.path.join(work, "cli", "fmt.c")]
    return [os.path.relpath(s, work) for s in src]


def build_base(work):
    rc, out, _ = sh(BUILD_BASE, work, 1800)
    if rc != 0:
        return out
    return compile_tests(work)


def compile_tests(work):
    """The test objects (again after a header changed: tests include
    lib/internal.h and lib/md/md_internal.h), and the link."""
    os.makedirs(os.path.join(work, "build", "mutate_tests"), exist_ok=True)
    os.makedirs(os.path.join(work, "build", "tests"), exist_ok=True)
    objs = []
    for s in test_sources(work):
        o = os.path.join("build", "mutate_tests", s.replace("/", "_")[:-2] + ".o")
        objs.append(f"cc {TEST_FLAGS} -c {s} -o {o}")
    # two compilers at a time
    lanes = [" && ".join(objs[0::2]), " && ".join(objs[1::2])]
    rc, out, _ = sh(f"({lanes[0]}) & ({lanes[1]}) ; wait", work, 1800)
    rc, out2, _ = sh(LINK, work, 600)
    return None if rc == 0 else out + out2


def run_suite(work, suite):
    """(assertion failures, note) of one suite: note is '' or what
    happened instead of a clean run (timeout, crash, no summary)."""
    env = dict(os.environ, SQW_TEST_TIMEOUT=str(SUITE_TIMEOUT))
    if suite.startswith("sh:"):
        script = suite[3:]
        rc, out, to = sh(f"sh {script} build/sqwell", work, SUITE_TIMEOUT + 30, env)
        if to:
            return 0, "timeout"
        m = re.findall(r"^(\d+) passed, (\d+) failed$", out, re.M)
        if not m:
            return 0, "no summary"
        return int(m[-1][1]), ""
    rc, out, to = sh(f"build/tests/test_sqwell {suite}", work, SUITE_TIMEOUT + 30, env)
    if to:
        return 0, "timeout"
    m = re.search(r"^assertion failures: (\d+); suites timed out: (\d+); suites crashed: (\d+)$",
                  out, re.M)
    if not m:
        return 0, "crash (no summary)"
    a, t, c = map(int, m.groups())
    note = "timeout" if t else "crash" if c else ""
    return a, note


def mutate_text(root, mu):
    """(original text, mutated text, None), or (None, None, why STALE): each
    orig must occur exactly once, after the pairs before it were applied."""
    path = os.path.join(root, mu["file"])
    if not os.path.isfile(path):
        return None, None, f"{mu['file']} does not exist"
    orig = open(path, encoding="utf-8").read()
    text = orig
    for a, b in mu["pairs"]:
        c = text.count(a)
        if c != 1:
            return None, None, f"snippet occurs {c} times: {a.strip()[:60]!r}"
        text = text.replace(a, b)
    return orig, text, None


def try_mutant(work, mu):
    path = os.path.join(work, mu["file"])
    orig, text, why = mutate_text(work, mu)
    if why:
        return "STALE", why, 0
    t0 = time.time()
    try:
        with open(path, "w", encoding="utf-8") as f:
            f.write(text)
        rc, out, to = sh(BUILD, work, 600)
        if rc == 0 and mu["file"].endswith(".h"):
            out = compile_tests(work)
            rc = 0 if out is None else 1
        if rc != 0:
            return "BUILD-FAIL", out.strip().splitlines()[-1:] and out.strip().splitlines()[-1] or "", time.time() - t0
        notes = []
        for s in mu["suites"]:
            a, note = run_suite(work, s)
            if a > 0:
                return "KILLED", f"{s}: {a} failed" + (f" ({note} too)" if note else ""), time.time() - t0
            if note:
                notes.append(f"{s}: {note}")
        if notes:
            kind = "TIMEOUT" if any("timeout" in n for n in notes) else "CRASH"
            return kind, "; ".join(notes), time.time() - t0
        return "SURVIVED", "", time.time() - t0
    finally:
        with open(path, "w", encoding="utf-8") as f:
            f.write(orig)
        os.utime(path)
        if mu["file"].endswith(".h"):
            sh("make -s -j1 B=build build/libsqwell.a >/dev/null", work, 1800)
            compile_tests(work)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--only", default="")
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--keep", action="store_true")
    ap.add_argument("--list", action="store_true")
    ap.add_argument("--check", action="store_true")
    args = ap.parse_args()
    muts = parse(LIST)
    if args.check:
        stale = [(m, why) for m in muts for _, _, why in [mutate_text(ROOT, m)] if why]
        for m, why in stale:
            print(f"{LIST}:{m['line']}: STALE {m['id']} ({m['file']}): {why}")
        npairs = sum(len(m["pairs"]) for m in muts)
        print(f"mutate-check: {len(muts) - len(stale)} of {len(muts)} mutants anchored "
              f"({npairs} snippets)")
        return 1 if stale else 0
    if args.list:
        for m in muts:
            print(f"{m['id']:28s} {m['file']:32s} {' '.join(m['suites'])}")
        print(f"{len(muts)} mutants")
        return 0
    if args.only:
        want = [x for x in re.split(r"[,\s]+", args.only) if x]
        unknown = [w for w in want if w not in {m["id"] for m in muts}]
        if unknown:
            sys.exit("mutate: unknown ids: " + ", ".join(unknown))
        muts = [m for m in muts if m["id"] in want]
    elif args.quick:
        muts = [m for m in muts if m["quick"]]
    jobs = max(1, min(args.jobs, len(muts)))
    base = tempfile.mkdtemp(prefix="sqwell-mutate-")
    print(f"mutate: {len(muts)} mutants, {jobs} at a time, scratch copies in {base}", flush=True)
    works = []
    t_start = time.time()
    for j in range(jobs):
        w = os.path.join(base, f"w{j}")
        copy_tree(w)
        works.append(w)
    # build the copies (one at a time: -j2 in all), then the baseline: every
    # suite named must pass on the unmutated tree, or its kills mean nothing
    for w in works:
        out = build_base(w)
        if out is not None:
            print(out)
            sys.exit("mutate: the unmutated tree does not build")
    suites = sorted({s for m in muts for s in m["suites"]})
    bad = []
    for s in suites:
        a, note = run_suite(works[0], s)
        if a or note:
            bad.append(f"{s} ({a} failed {note})")
    if bad:
        sys.exit("mutate: suites fail on the unmutated tree: " + ", ".join(bad))
    print(f"mutate: baseline built and clean ({', '.join(suites)}) in {time.time() - t_start:.0f} s",
          flush=True)
    q = queue.Queue()
    for m in muts:
        q.put(m)
    results, lock = {}, threading.Lock()

    def worker(w):
        while True:
            try:
                m = q.get_nowait()
            except queue.Empty:
                return
            kind, detail, dt = try_mutant(w, m)
            with lock:
                results[m["id"]] = (kind, detail)
                print(f"{kind:10s} {m['id']:28s} {dt:6.1f} s  {detail}", flush=True)

    th = [threading.Thread(target=worker, args=(w,)) for w in works]
    for t in th:
        t.start()
    for t in th:
        t.join()
    if not args.keep:
        shutil.rmtree(base, ignore_errors=True)
    by = {}
    for m in muts:
        by.setdefault(results[m["id"]][0], []).append(m)
    applicable = [m for m in muts if results[m["id"]][0] != "STALE"]
    killed = by.get("KILLED", [])
    rate = 100.0 * len(killed) / len(applicable) if applicable else 0.0
    print("")
    for kind in ("SURVIVED", "TIMEOUT", "CRASH", "BUILD-FAIL", "STALE"):
        for m in by.get(kind, []):
            print(f"mutate: {kind.lower()}: {m['id']} ({m['file']}): {m['why']} [{results[m['id']][1]}]")
    print(f"mutate: {len(killed)} of {len(applicable)} mutants killed by assertions ({rate:.1f} %); "
          f"{len(by.get('SURVIVED', []))} survived, {len(by.get('TIMEOUT', []))} timed out, "
          f"{len(by.get('CRASH', []))} crashed, {len(by.get('BUILD-FAIL', []))} did not build, "
          f"{len(by.get('STALE', []))} stale; {time.time() - t_start:.0f} s")
    return 0 if rate >= 90 and not args.only else (0 if args.only else 1)


if __name__ == "__main__":
    sys.exit(main())
