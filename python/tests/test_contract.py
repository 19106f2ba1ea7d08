# SPDX-License-Identifier: GPL-3.0-or-later
"""The promises a hostile user tests: no path to a freed pointer (copies,
pickles, close() from another thread), a run that Ctrl-C stops within
SQW_MD_PROGRESS_EVENTS events, every argument named with its range, and a fuzz of the argument
conversion that sees only InvalidArgument or TypeError."""

import copy
import dataclasses
import decimal
import fractions
import math
import numbers
import pickle
import random
import re
import signal
import threading
import time
import _thread

import numpy as np
import pytest

import sqwell
from conftest import odd_number
from sqwell import _api

PROGRESS = _api.constants["SQW_MD_PROGRESS_EVENTS"]  # the hook's interval (65536 events)

# ---- copies, pickles ------------------------------------------------------


def test_a_copied_model_is_independent():
    m = sqwell.Model(e=0.95, lambda_=1.7, nu12="derived")
    want = m.critical_point()
    for c in (copy.copy(m), copy.deepcopy(m), pickle.loads(pickle.dumps(m))):
        assert c is not m and c._h != m._h
        assert c.params == m.params
        assert c.critical_point() == want
    c = copy.copy(m)
    m.close()
    assert c.critical_point() == want  # the old code: signal 11 here
    with pytest.raises(sqwell.InvalidArgument, match="model is closed"):
        m.critical_point()
    with pytest.raises(sqwell.InvalidArgument):
        copy.copy(m)  # a closed model has no parameters to copy


def test_a_simulation_is_not_copied():
    s = sqwell.Simulation(cells=2, T0=1.0)
    for f in (copy.copy, copy.deepcopy, pickle.dumps):
        with pytest.raises(TypeError, match="Simulation cannot be"):
            f(s)
    s.close()
    assert s.closed


# ---- close() from another thread -----------------------------------------


def test_close_during_a_run_is_seen_by_the_progress_hook():
    s = sqwell.Simulation()  # N = 1372: run(200) takes seconds
    got = {}

    def runner():
        try:
            s.run(200)
            got["result"] = "finished"
        except sqwell.InvalidArgument as exc:
            got["result"] = str(exc)
        got["end"] = time.monotonic()
    t = threading.Thread(target=runner)
    t.start()
    time.sleep(0.3)
    t0 = time.monotonic()
    s.close()
    close_took = time.monotonic() - t0
    t.join(10)
    assert not t.is_alive()
    assert close_took < 0.05  # close() never waits
    assert got["result"].startswith("simulation was closed during the run, at t = ")
    assert got["end"] - t0 < 1.0, got["end"] - t0  # 65536 events, about 0.05 s
    assert s._h is None  # freed by the run when it let go of it
    with pytest.raises(sqwell.InvalidArgument, match="simulation is closed"):
        s.info


def test_close_while_threads_use_a_model():
    m = sqwell.Model()
    T = np.geomspace(0.05, 20, 20000)
    outcome, stop = [], threading.Event()

    def worker():
        while not stop.is_set():
            try:
                fc = m.flow_curve(T)
                assert fc["exists"].any()
            except sqwell.InvalidArgument as exc:
                outcome.append(str(exc))
                return
    threads = [threading.Thread(target=worker) for _ in range(3)]
    for t in threads:
        t.start()
    time.sleep(0.2)
    m.close()
    stop.set()
    for t in threads:
        t.join(10)
    assert all(o == "model is closed" for o in outcome)
    assert m._h is None and m._users == 0


def test_calls_on_one_simulation_are_serialised():
    # two threads on one simulation: each call whole, none interleaved
    s = sqwell.Simulation(cells=3, seed=4)
    ref = sqwell.Simulation(cells=3, seed=4)
    errors = []

    def reader():
        for _ in range(200):
            f = s.info
            if not (f.t >= 0 and f.n == 108):
                errors.append(f)
    t = threading.Thread(target=reader)
    t.start()
    s.run(20)
    t.join()
    ref.run(20)
    assert not errors
    assert np.array_equal(s.positions, ref.positions)


# ---- Ctrl-C ---------------------------------------------------------------


def _interrupted_run(send):
    s = sqwell.Simulation()
    events0 = sum(s.info.events)
    sent = {}

    def killer():
        time.sleep(0.4)
        sent["t"] = time.monotonic()
        send()
    k = threading.Thread(target=killer)
    k.start()
    try:
        # a budget far above 0.4 s of events: the test ends even if Ctrl-C
        # were ignored (RangeError then)
        s.run(8000, max_events=40 * PROGRESS)
        caught = None
    except KeyboardInterrupt:
        caught = time.monotonic()
    k.join()
    return s, events0, sent["t"], caught


@pytest.mark.parametrize("how", ["pthread_kill", "interrupt_main"])
def test_ctrl_c_stops_a_run_at_the_progress_hook(how):
    main = threading.main_thread().ident
    send = {"pthread_kill": lambda: signal.pthread_kill(main, signal.SIGINT),
            "interrupt_main": _thread.interrupt_main}[how]
    s, events0, sent, caught = _interrupted_run(send)
    assert caught is not None, "no KeyboardInterrupt"
    latency = caught - sent
    assert latency < 0.6, latency  # 65536 events are about 0.05 s
    # the state is that of a hook call: a whole number of its intervals ran
    f = s.info
    assert 0 < f.t < 8000
    assert (sum(f.events) - events0) % PROGRESS == 0
    # and consistent: the run goes on, and energy still balances
    e0 = sqwell.Simulation().energy
    t = s.run(1.0)
    assert t == f.t + 1.0
    e = s.energy
    lhs = e.K + e.U - (e0.K + e0.U)
    rhs = -e.work - e.dissipated + e.wall_work
    assert abs(lhs - rhs) < 1e-9 * (abs(e.work) + abs(e.dissipated) + e.K)


def test_a_run_is_the_c_call_bitwise():
    # run() is one sqw_md_advance: trajectory, counters and window bitwise
    a = sqwell.Simulation(cells=3, seed=8)
    b = sqwell.Simulation(cells=3, seed=8)
    a.run(150)
    err = sqwell.ffi.new("sqw_error *")
    assert sqwell.lib.sqw_md_advance(b._h, 150.0, 2 ** 64 - 1, err) == 0
    assert sum(a.info.events) > 3 * PROGRESS  # the hook ran in it
    assert np.array_equal(a.positions, b.positions)
    assert np.array_equal(a.velocities, b.velocities)
    assert list(a.info.events) == list(b.info.events)
    wa, wb = a.window(), b.window()
    for f in dataclasses.fields(wa):
        assert np.array_equal(getattr(wa, f.name), getattr(wb, f.name)), f.name


def test_the_budget_counts_events():
    s = sqwell.Simulation(cells=3, seed=2)
    n0 = sum(s.info.events)
    s.advance_events(2500)
    assert sum(s.info.events) - n0 == 2500
    with pytest.raises(sqwell.RangeError, match=r"^max_events = 3500 ran out at t = "):
        s.run(1e6, max_events=3500)
    assert sum(s.info.events) - n0 == 6000
    # a budget beyond the hook's interval: the hook does not stop it
    with pytest.raises(sqwell.RangeError, match=r"^max_events = %d ran out" % (3 * PROGRESS + 7)):
        s.run(1e6, max_events=3 * PROGRESS + 7)
    assert sum(s.info.events) - n0 == 6000 + 3 * PROGRESS + 7


# ---- argument conversion ---------------------------------------------------


@pytest.mark.parametrize("kw,msg", [
    (dict(cells=2 ** 31 + 3), "cells = 2147483651 is out of range: need -2147483648 <= cells"),
    (dict(seed=2 ** 64), "seed = 18446744073709551616 is out of range: need 0 <= seed <= "),
    (dict(lambda_=10 ** 400), "lambda_ = 1000"),
    (dict(lambda_=2.5), "lambda_ = 2.5"),
])
def test_simulation_arguments_are_named_with_their_range(kw, msg):
    with pytest.raises(sqwell.InvalidArgument) as ei:
        sqwell.Simulation(**kw)
    assert ei.value.message.startswith(msg), ei.value.message
    assert "lambda " not in ei.value.message


def test_simulation_defaults_are_the_librarys():
    p = sqwell.ffi.new("sqw_md_params *")
    sqwell.lib.sqw_md_params_default(p)
    f = sqwell.Simulation(cells=2).info
    assert f.n == 4 * 2 ** 3 and f.gammadot == p.gammadot
    a, b = sqwell.Simulation(cells=2, seed=None), sqwell.Simulation(cells=2, seed=p.seed)
    assert np.array_equal(a.velocities, b.velocities)


# the fuzz: each parameter in turn gets a value of a random type; the call
# may succeed or raise the exceptions listed for it (valid input of a call
# that can legitimately fail), else InvalidArgument or TypeError naming it
_VALUES = [0, 1, -1, 2, 3, 7, 2 ** 31 + 3, -2 ** 31 - 1, 2 ** 63, 2 ** 64, -2 ** 64, 10 ** 400,
           0.5, 0.99, 1.5, -0.0, math.nan, math.inf, -math.inf, 1e308, 5e-324, 1e-300,
           True, False, np.float64(0.9), np.float32(1.2), np.int64(3), np.int8(-1),
           np.uint64(2 ** 64 - 1), np.bool_(True), np.float64("nan"), np.array(2.0),
           "0.9", "", b"1", "fast", "walls", 1 + 2j, [1.0], (1, 2), np.array([1.0, 2.0]),
           object(), fractions.Fraction(1, 3), decimal.Decimal("0.95"), {"e": 1},
           # issue 20, red team 5: numbers whose own conversion fails, numpy
           # durations and dates (timedelta64 is a numbers.Integral), arrays
           # of them, members of another enum
           odd_number(numbers.Integral, ValueError("v")),
           odd_number(numbers.Integral, OverflowError("o")),
           odd_number(numbers.Real, ZeroDivisionError("z")),
           odd_number(numbers.Real, OverflowError("o")),
           odd_number(numbers.Real, RuntimeError("r")),
           np.timedelta64(3), np.timedelta64(3, "ns"), np.timedelta64(1, "s"),
           np.datetime64("2020-01-02"), np.arange(6).astype("m8[s]"),
           np.array([1.0, np.timedelta64(2)], dtype=object), sqwell.Branch.UPPER,
           sqwell.Method.PLAIN, sqwell.MdBoundary.WALLS, sqwell.Matrix.PAPER]


def _model_targets(m):
    return [
        ("e", lambda v: sqwell.Model(e=v), ()),
        ("lambda_", lambda v: sqwell.Model(lambda_=v), ()),
        ("phi", lambda v: sqwell.Model(phi=v), ()),
        ("nu12", lambda v: sqwell.Model(nu12=v), ()),
        ("method", lambda v: sqwell.Model(method=v), ()),
        ("T", lambda v: m.steady(v), (sqwell.NoSolution,)),
        # a tiny T or shear rate is accepted and its results underflow:
        # SQW_ERANGE, a status of the library, not of the conversion
        ("T", lambda v: m.rates(v), (sqwell.RangeError,)),
        ("gammadot", lambda v: m.bagnold(v), (sqwell.RangeError,)),
        ("gammadot", lambda v: m.shear_states(v), (sqwell.RangeError,)),
        ("matrix", lambda v: m.stability(1.0, matrix=v), ()),
        ("tmax", lambda v: m.evolve(0.03, 1.0, v, points=8), (sqwell.ConvergenceError,)),
        ("points", lambda v: m.evolve(0.03, 1.0, 1.0, points=v), ()),
        ("steady_tol", lambda v: m.evolve(0.03, 1.0, 1.0, steady_tol=v, points=8), ()),
        # the series functions: x a scalar, a list with v in it, numpy arrays
        ("x", lambda v: sqwell.series_stats(v), ()),
        ("x", lambda v: sqwell.series_stats([1.0, 2.0, v, 4.0, 5.0], discard=0), ()),
        ("x", lambda v: sqwell.blocking(np.full(8, v) if np.ndim(v) == 0 else v), ()),
        ("x", lambda v: sqwell.series_discard(np.array([v] * 6, dtype=object)), ()),
        ("discard", lambda v: sqwell.series_stats(np.arange(10.0), discard=v), ()),
    ]


def _sim_targets(s):
    kw = dict(cells=2, T0=1.0, gammadot=0.1)

    def make(name):
        # periodic boundaries need gammadot = 0: the boundary's fuzz has it
        base = dict(kw, gammadot=0.0) if name == "boundary" else kw
        return lambda v: sqwell.Simulation(**dict(base, **{name: v}))
    names = ["e", "lambda_", "phi", "gammadot", "cells", "boundary", "T0", "seed", "eps",
             "wall", "cell_width", "collapse_hits", "collapse_time"]
    out = [(n, make(n), ()) for n in names]
    out += [("time", lambda v: s.run(v, max_events=500), (sqwell.RangeError,)),
            ("max_events", lambda v: s.run(0.01, max_events=v), (sqwell.RangeError,)),
            ("t_end", lambda v: s.run_until(v, max_events=500), (sqwell.RangeError,)),
            ("cutoff", lambda v: s.clusters(cutoff=v), ()),
            ("t_end", lambda v: s.sample(v), (sqwell.RangeError,)),
            ("clusters", lambda v: s.sample(s.info.t + 0.01, clusters=v), ()),
            ("dt", lambda v: s.series(s.info.t + 0.05, v), ()),
            ("time", lambda v: sqwell.md_run(time=v, sample=v, cells=2, T0=1.0), ()),
            ("sample", lambda v: sqwell.md_run(time=0.1, sample=v, cells=2, T0=1.0), ()),
            ("discard", lambda v: sqwell.md_run(time=0.1, sample=0.01, discard=v, cells=2,
                                                T0=1.0), ()),
            ("seeds", lambda v: sqwell.ensemble(seeds=v, time=0.05, sample=0.01, cells=2,
                                                T0=1.0), ()),
            ("jobs", lambda v: sqwell.ensemble(seeds=2, jobs=v, time=0.05, sample=0.01, cells=2,
                                               T0=1.0), ())]
    return out


# parameters whose valid large values mean a long run (a time, a count)
_LONG = {"t_end", "time", "sample", "dt"}


def _long(v):
    try:
        return (not isinstance(v, (str, bytes, bool, complex, np.bool_))
                and np.ndim(v) == 0 and 1 < float(v) < math.inf)
    except Exception:  # an int beyond a double, or a number no float() reads
        return isinstance(v, int) and v > 0


def _named(name, exc):
    """The message names the parameter: first, or among the parameters of
    a constraint between several ("cells = 2: ... (cell_width x ...)")."""
    msg = str(exc)
    if name == "x" and re.match(r"len\(x\)", msg):
        return True
    return re.search(r"(^|\W)%s(\W|$)" % re.escape(name), msg) is not None


def test_fuzz_argument_conversion():
    rng = random.Random(20261218)
    m = sqwell.Model()
    s = sqwell.Simulation(cells=2, T0=1.0)
    targets = _model_targets(m) + _sim_targets(s)
    start, calls, seen = time.monotonic(), 0, set()
    for _ in range(10000):
        name, call, allowed = rng.choice(targets)
        v = rng.choice(_VALUES)
        if name in _LONG and _long(v):
            continue  # valid, and as long as asked: the fuzz is about conversion
        calls += 1
        try:
            call(v)
            seen.add("ok")
        except allowed:
            seen.add("allowed")
        except sqwell.InvalidArgument as exc:
            assert _named(name, exc), (name, v, str(exc))
            seen.add("InvalidArgument")
        except TypeError as exc:
            assert not isinstance(exc, sqwell.SqwellError)
            assert _named(name, exc), (name, v, str(exc))
            seen.add("TypeError")
        # anything else (OverflowError, ValueError, a crash) fails the test
        if time.monotonic() - start > 60:
            pytest.fail("the fuzz is too slow: %d calls in 60 s" % calls)
    assert {"ok", "InvalidArgument", "TypeError"} <= seen


@pytest.mark.parametrize("phi", [1e-300, 5e-324])
def test_a_tiny_phi_is_refused_by_name(phi):
    with pytest.raises(sqwell.InvalidArgument, match=r"^(phi|cells)\b"):
        sqwell.Simulation(cells=2, T0=1.0, phi=phi)


# ---- defaults spelled None, never NaN or a C sentinel ----------------------


@pytest.mark.parametrize("kw", [{"T0": float("nan")}, {"T0": np.float64("nan")}])
def test_a_nan_T0_is_refused_not_read_as_the_default(kw):
    # the C default of T0 is NaN (the Bagnold temperature): a NaN given
    # was that default, silently; None is the default
    with pytest.raises(sqwell.InvalidArgument, match=r"^T0 = nan .*None"):
        sqwell.Simulation(cells=1, boundary="periodic", gammadot=0, **kw)


def test_a_nan_discard_is_refused_not_read_as_detect():
    with pytest.raises(sqwell.InvalidArgument, match=r"^discard = nan .*None"):
        sqwell.md_run(time=50, sample=1, discard=float("nan"), cells=1)


@pytest.mark.parametrize("discard", [4, np.uint8(4), 7])
def test_a_discard_too_large_is_told_in_python_spelling(discard):
    # issue 20 (H5): the C message offers "(or SQW_SERIES_DETECT)" and
    # names C's n; Python spells them None and len(x)
    with pytest.raises(sqwell.InvalidArgument) as ex:
        sqwell.series_stats([1.0, 2.0, 3.0, 4.0, 5.0], discard=discard)
    msg = str(ex.value)
    assert msg == ("discard = %d is out of range: need 0 <= discard <= len(x) - 2 = 3 "
                   "(or None: detected)" % int(discard)), msg
    assert "SQW_" not in msg
    # the bound is the one the call takes: len(x) - 2 = 3 works
    assert sqwell.series_stats([1.0, 2.0, 3.0, 4.0, 5.0], discard=3).mean == 4.5


@pytest.mark.parametrize("kw", [dict(cell_width=1e300, cells=2), dict(cell_width=2.0, cells=2)])
def test_a_box_too_narrow_for_its_cell_width_names_cell_width(kw):
    # issue 20 (H4): cells = 2 holds 4 cells of width 1.5 (L = 11.88 at
    # phi = 0.01), so cell_width is what is wrong, not cells
    with pytest.raises(sqwell.InvalidArgument, match=r"^cell_width = .* 1 <= cell_width <= 1\.979"):
        sqwell.Simulation(T0=1.0, **kw)
    sqwell.Simulation(T0=1.0, cells=2, cell_width=1.97).close()
    with pytest.raises(sqwell.InvalidArgument, match=r"^cells = 1: .*use more cells"):
        sqwell.Simulation(T0=1.0, cells=1)


def test_discard_2_64_minus_1_is_not_detect():
    x = np.sin(np.arange(400.0))
    with pytest.raises(sqwell.InvalidArgument, match="discard = 18446744073709551615.*None"):
        sqwell.series_stats(x, discard=2 ** 64 - 1)
    # the largest int that is a count is still one (and too many samples)
    with pytest.raises(sqwell.InvalidArgument):
        sqwell.series_stats(x, discard=2 ** 64 - 2)


def test_max_events_2_64_minus_1_is_not_no_budget():
    with sqwell.Simulation(cells=3, boundary="periodic", gammadot=0, T0=1) as s:
        with pytest.raises(sqwell.InvalidArgument, match="max_events.*None"):
            s.run(1, max_events=2 ** 64 - 1)


def test_a_masked_array_is_refused_not_read_unmasked():
    x = np.ma.masked_array(np.arange(64.0), mask=np.arange(64) % 2 == 0)
    with pytest.raises(sqwell.InvalidArgument, match="x has 32 masked entries"):
        sqwell.series_stats(x)
    with pytest.raises(sqwell.InvalidArgument, match="T has 1 masked entries"):
        sqwell.Model().flow_curve(np.ma.masked_array([1.0, 2.0], mask=[True, False]))
    # without masked entries it is its data: the same numbers as a plain array
    y = np.sin(np.arange(300.0))
    assert sqwell.series_stats(np.ma.masked_array(y)) == sqwell.series_stats(y)


def test_the_staged_package_finds_the_build_trees_library(tmp_path):
    # PYTHONPATH=build/python (the copy make stages): the library is found
    # in the build tree it sits in, without SQWELL_LIBRARY
    import os
    import subprocess
    import sys
    tree = os.path.normpath(os.path.join(os.path.dirname(__file__), "..", ".."))
    staged = os.path.join(tree, "build", "python")
    if not os.path.exists(os.path.join(staged, "sqwell", "__init__.py")):
        pytest.fail("build/python/sqwell is not staged: run make python")
    env = {k: v for k, v in os.environ.items() if not k.startswith("SQWELL_")}
    env["PYTHONPATH"] = staged
    r = subprocess.run([sys.executable, "-c", "import sqwell; print(sqwell.library_path)"],
                       cwd=str(tmp_path), env=env, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert os.path.realpath(r.stdout.strip()).startswith(os.path.join(os.path.realpath(tree), "build"))


def test_second_init_is_refused_and_leaves_the_object_alive():
    # __init__ again on a live object reset its count of running calls
    # (red team: the count went to -1, so close() could free it under a call)
    s = sqwell.Simulation(cells=2, T0=1, gammadot=0.1)
    with pytest.raises(sqwell.InvalidArgument, match="already initialised"):
        s.__init__(cells=2, T0=1, gammadot=0.1)
    s.run_until(0.5)
    assert s.info.t == 0.5
    s.close()
    m = sqwell.Model()
    with pytest.raises(sqwell.InvalidArgument, match="already initialised"):
        m.__init__()
    assert m.rates(1.0) is not None
    m.close()


def test_second_init_during_a_run_leaves_the_lock_and_hook_alone():
    # red team: a second __init__ replaced the lock before it was refused,
    # so a third thread entered the C engine beside the running call (hang)
    s = sqwell.Simulation()
    ref = sqwell.Simulation()
    lock, hook = s._lock, s._progress
    done = {}

    def runner():
        done["t"] = s.run(20)
    t = threading.Thread(target=runner)
    t.start()
    time.sleep(0.1)
    with pytest.raises(sqwell.InvalidArgument, match="already initialised"):
        s.__init__(cells=3)
    assert s._lock is lock and s._progress is hook
    other = threading.Thread(target=lambda: done.setdefault("u", s.run(1)))
    other.start()
    t.join(60)
    other.join(60)
    assert not t.is_alive() and not other.is_alive()
    assert done["t"] == 20 and done["u"] == 21  # one after the other
    ref.run(21)
    assert np.array_equal(s.positions, ref.positions)


def test_half_made_objects_are_closed():
    # Cls.__new__ without __init__: every call says the object is closed
    # (Simulation.run gave AttributeError '_lock')
    sim = sqwell.Simulation.__new__(sqwell.Simulation)
    calls = [lambda: sim.run(1), lambda: sim.run_until(1), lambda: sim.advance_events(10),
             lambda: sim.info, lambda: sim.sample(1), lambda: sim.series(2, 1)]
    model = sqwell.Model.__new__(sqwell.Model)
    calls += [lambda: model.critical_point(), lambda: model.flow_curve([1.0])]
    for call in calls:
        with pytest.raises(sqwell.InvalidArgument, match="is closed"):
            call()
    sim.close()
    model.close()


def test_result_fields_by_name():
    # a name that is no field is a KeyError naming the fields (it was the
    # tuple's "ValueError: tuple.index(x): x not in tuple")
    r = sqwell.md_run(time=20, cells=2, phi=0.001)
    assert r["T"].mean > 0
    with pytest.raises(KeyError, match="no field 'nope': the fields are T, eta"):
        r["nope"]
