# SPDX-License-Identifier: GPL-3.0-or-later
"""Threads sharing one Model, no leak over 1e5 models, and the cost of the
wrapper over one C call."""

import gc
import os
import sys
import threading
import time

import numpy as np

import sqwell
from sqwell import _model

PAGE = os.sysconf("SC_PAGE_SIZE")


def rss():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * PAGE


def test_threads_share_one_model(paper):
    T = np.geomspace(0.01, 100, 4000)
    g = 1.7 * paper.critical_point().gammadot_c
    want_fc = paper.flow_curve(T)
    want = (paper.critical_point(), paper.shear_states(g), paper.stability(0.8),
            paper.evolve(g, 1.0, 50.0).T.tolist())
    got, errors = [None] * 4, []

    def work(k):
        try:
            for _ in range(3):
                fc = paper.flow_curve(T[k::4])
                res = (paper.critical_point(), paper.shear_states(g), paper.stability(0.8),
                       paper.evolve(g, 1.0, 50.0).T.tolist())
                assert fc.tobytes() == want_fc[k::4].tobytes()
                assert res[:2] == want[:2] and res[3] == want[3]
                assert (res[2].eig == want[2].eig).all() and (res[2].M == want[2].M).all()
            got[k] = True
        except Exception as exc:  # reported in the main thread
            errors.append(exc)

    threads = [threading.Thread(target=work, args=(k,)) for k in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors, errors
    assert got == [True] * 4


def test_c_calls_release_the_gil(paper):
    # a Python thread keeps counting while one C call runs: it could not if
    # the call held the GIL (nothing in C code gives it up).  The switch
    # interval is long so that no forced switch lands between the reads
    # (measured: 0 counts across a GIL-holding sum(range(3e7)), ~2.5e6 here).
    T = np.geomspace(0.01, 100, 50_000)
    out = np.empty(T.size, sqwell._api.types.dtype("sqw_steady"))
    status = np.empty(T.size, np.intc)
    args = (paper._h, sqwell.ffi.from_buffer("double[]", T), T.size,
            sqwell.ffi.from_buffer("sqw_steady[]", out), sqwell.ffi.from_buffer("int[]", status),
            sqwell.ffi.NULL)
    count, stop = [0], threading.Event()

    def spin():
        while not stop.is_set():
            count[0] += 1
    old = sys.getswitchinterval()
    sys.setswitchinterval(0.5)
    try:
        t = threading.Thread(target=spin)
        t.start()
        while count[0] == 0:
            time.sleep(0.001)
        before = count[0]
        assert sqwell.lib.sqw_flow_curve_eval(*args) == 0  # ~0.07 s of C
        during = count[0] - before
        stop.set()
        t.join()
    finally:
        sys.setswitchinterval(old)
    assert during > 1000, during


def test_no_leak_over_1e5_models():
    # method="plain" makes creation cheap (~7 us): 1e5 models in ~1 s, half
    # closed by `with`, half left to the garbage collector
    n = 100_000
    for _ in range(5_000):  # warm the allocator and the caches
        sqwell.Model(method="plain")
    gc.collect()
    before = rss()
    for _ in range(n // 2):
        with sqwell.Model(method="plain"):
            pass
    for _ in range(n // 2):
        sqwell.Model(method="plain")
    gc.collect()
    grown = rss() - before
    # the control: the same models made and kept through the raw C API show
    # what a leak of them would cost, so the bound above is known to bite
    ffi, lib = sqwell.ffi, sqwell.lib
    p = ffi.new("sqw_params *")
    lib.sqw_params_default(p)
    p.method = lib.SQW_METHOD_PLAIN
    kept = ffi.new("sqw_model *[]", n)
    base = rss()
    for i in range(n):
        assert lib.sqw_model_new(p, kept + i, ffi.NULL) == 0
    leak = rss() - base
    for i in range(n):
        lib.sqw_model_free(kept[i])
    assert leak > 4_000_000  # 1e5 kept models: several MB
    assert grown < leak / 20, (grown, leak)


def test_flow_curve_costs_one_c_call(paper):
    # 1e5 points through Model.flow_curve against sqw_flow_curve_eval itself,
    # called as a C program would for a new curve (fresh output buffers);
    # CPU time, best of 5 runs interleaved (the machine is shared: one C
    # call varies by +-10% from run to run, min filters that).  The
    # wrapper adds one copy into the result array (~10 ms here).
    ffi, lib = sqwell.ffi, sqwell.lib
    T = np.geomspace(0.01, 100, 100_000)
    dt = sqwell._api.types.dtype("sqw_steady")
    kept = {}

    def c_call():
        out, status = np.empty(T.size, dt), np.empty(T.size, np.intc)
        assert lib.sqw_flow_curve_eval(paper._h, ffi.from_buffer("double[]", T), T.size,
                                  ffi.from_buffer("sqw_steady[]", out),
                                  ffi.from_buffer("int[]", status), ffi.NULL) == 0
        kept.update(out=out, status=status)

    def py_call():
        kept["fc"] = paper.flow_curve(T)

    def copy_only():  # the wrapper's own work: the result array from C's rows
        _model._flow_result(kept["out"], T, kept["status"])

    t_c, t_py, t_copy = [], [], []
    for _ in range(5):
        for fn, times in ((c_call, t_c), (py_call, t_py), (copy_only, t_copy)):
            t0 = time.process_time()
            fn()
            times.append(time.process_time() - t0)
    t_c, t_py, t_copy = min(t_c), min(t_py), min(t_copy)
    ok = kept["status"] == 0
    assert (kept["fc"]["gammadot"][ok] == kept["out"]["gammadot"][ok]).all()
    assert (kept["fc"]["exists"] == ok).all()
    print("\nflow curve, 1e5 points, CPU s: C %.3f, Python %.3f, its copy %.3f"
          % (t_c, t_py, t_copy))
    # One C call plus the copy, both timed in the same run (the C call got
    # twice as fast in 0.2, and a bound relative to it alone then measured
    # the copy).  What is left must be below 0.1 us a point: any Python step
    # per point (one cffi field read or numpy setitem costs ~0.2 us here)
    # would add 20 ms at 1e5 points.
    assert t_py - t_c - t_copy <= 1e-7 * T.size + 0.005
