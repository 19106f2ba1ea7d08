# SPDX-License-Identifier: GPL-3.0-or-later
"""Argument conversion against odd numbers (issue 20, red team 5): a number
whose own __int__ or __float__ fails, numpy durations and dates (np.timedelta64
subclasses np.signedinteger, so it passes for numbers.Integral), members of
another enum, paths whose __fspath__ fails; each on every path, scalars and
arrays.  The promise (docs/python.md, "Arguments and defaults"): a wrong
type, any non-number, is TypeError naming the parameter, a value the C type
cannot hold InvalidArgument with the range, and a message about a C
spelling is told in Python's."""

import enum
import numbers
import re

import numpy as np
import pytest

import sqwell
from conftest import odd_number
from sqwell import _md, _simulation

MOST = sqwell.SQW_MD_MAX_SAMPLES


class _NotAFloat(numbers.Real):
    """A Real whose __float__ returns a str (Python then raises TypeError
    "__float__ returned non-float")."""
    locals().update({m: (lambda self, *args: NotImplemented)
                     for m in numbers.Real.__abstractmethods__})
    __hash__ = object.__hash__

    def __float__(self):
        return "0.5"


_EXCS = [ValueError("v"), ZeroDivisionError("z"), RuntimeError("r"), OverflowError("o"),
         ArithmeticError("a"), LookupError("l")]

_M = sqwell.Model()
_S = sqwell.Simulation(cells=2, T0=1.0)

# (the parameter's name as the message shows it, the call with v there)
_INTS = [
    ("cells", lambda v: sqwell.Simulation(cells=v)),
    ("seed", lambda v: sqwell.Simulation(cells=2, T0=1.0, seed=v)),
    ("points", lambda v: _M.evolve(0.03, 1.0, 1.0, points=v)),
    ("discard", lambda v: sqwell.series_stats(np.arange(10.0), discard=v)),
    ("seeds", lambda v: sqwell.ensemble(seeds=v, time=0.05, sample=0.01, cells=2, T0=1.0)),
    ("jobs", lambda v: sqwell.ensemble(seeds=2, jobs=v, time=0.05, sample=0.01, cells=2,
                                       T0=1.0)),
    ("max_events", lambda v: _S.run(0.01, max_events=v)),
    ("n", lambda v: _S.advance_events(v)),
    # the enum parameters take an int value too
    ("boundary", lambda v: sqwell.Simulation(cells=2, T0=1.0, gammadot=0, boundary=v)),
    ("wall", lambda v: sqwell.Simulation(cells=2, T0=1.0, boundary="walls", wall=v)),
    ("nu12", lambda v: sqwell.Model(nu12=v)),
    ("method", lambda v: sqwell.Model(method=v)),
    ("matrix", lambda v: _M.stability(1.0, matrix=v)),
]
_REALS = [
    ("e", lambda v: sqwell.Model(e=v)),
    ("lambda_", lambda v: sqwell.Simulation(cells=2, T0=1.0, lambda_=v)),
    ("T0", lambda v: sqwell.Simulation(cells=2, T0=v)),
    ("T", lambda v: _M.steady(v)),
    ("gammadot", lambda v: _M.bagnold(v)),
    ("tmax", lambda v: _M.evolve(0.03, 1.0, v, points=8)),
    ("steady_tol", lambda v: _M.evolve(0.03, 1.0, 1.0, steady_tol=v, points=8)),
    ("time", lambda v: _S.run(v, max_events=10)),
    ("t_end", lambda v: _S.sample(v)),
    ("dt", lambda v: _S.series(_S.info.t + 0.05, v)),
    ("cutoff", lambda v: _S.clusters(cutoff=v)),
    ("sample", lambda v: sqwell.md_run(time=0.1, sample=v, cells=2, T0=1.0)),
    # array paths: an element of an object array, named as indexed
    ("T[1]", lambda v: _M.flow_curve(np.array([1.0, v], dtype=object))),
    ("T[0, 1]", lambda v: _M.flow_curve([[1.0, v]])),
    ("x[4]", lambda v: sqwell.series_stats([1.0, 2.0, 3.0, 4.0, v, 6.0], discard=0)),
    ("x[2]", lambda v: sqwell.blocking(np.array([1.0, 2.0, v, 4.0], dtype=object))),
]
_ALL = _INTS + _REALS


def _type_error(name, call, v, must=None):
    """call(v) raises TypeError (no SqwellError) whose message starts with
    the parameter's name; returns it."""
    with pytest.raises(TypeError) as ei:
        call(v)
    assert not isinstance(ei.value, sqwell.SqwellError)
    msg = str(ei.value)
    assert msg.startswith(name + " must be "), msg
    if must:
        assert re.search(must, msg), msg
    return ei.value


@pytest.mark.parametrize("exc", _EXCS, ids=lambda e: type(e).__name__)
@pytest.mark.parametrize("name,call", _INTS, ids=[n for n, _ in _INTS])
def test_an_integral_whose_int_fails_is_a_type_error_naming_it(name, call, exc):
    # red team 5, D1: ValueError, OverflowError, RuntimeError and
    # ZeroDivisionError of __int__ escaped bare, naming no parameter
    err = _type_error(name, call, odd_number(numbers.Integral, exc),
                      r"not OddIntegral: int\(%s\) raised %s: %s"
                      % (re.escape(name), type(exc).__name__, exc))
    assert err.__cause__ is exc  # the number's own error is kept, chained


@pytest.mark.parametrize("exc", [e for e in _EXCS if not isinstance(e, OverflowError)],
                         ids=lambda e: type(e).__name__)
@pytest.mark.parametrize("name,call", _REALS, ids=[n for n, _ in _REALS])
def test_a_real_whose_float_fails_is_a_type_error_naming_it(name, call, exc):
    for abc in (numbers.Real, numbers.Integral):  # Integral's __float__ is float(int(x))
        err = _type_error(name, call, odd_number(abc, exc), r"float\(%s\) raised %s: %s"
                          % (re.escape(name), type(exc).__name__, exc))
        assert err.__cause__ is exc
    _type_error(name, call, _NotAFloat(), r"not _NotAFloat: float\(%s\) raised TypeError"
                % re.escape(name))


@pytest.mark.parametrize("name,call", _REALS, ids=[n for n, _ in _REALS])
def test_a_real_whose_float_overflows_is_out_of_range_without_an_address(name, call):
    # red team 5: "e = <__main__.R object at 0x...> is out of range"
    with pytest.raises(sqwell.InvalidArgument) as ei:
        call(odd_number(numbers.Real, OverflowError("too big")))
    msg = str(ei.value)
    assert msg == ("%s is out of range (float(%s) raised OverflowError: too big): need |%s| "
                   "<= 1.7976931348623157e+308 (a C double)" % (name, name, name)), msg
    assert "0x" not in msg
    # a value with a repr is shown as typed, as before
    with pytest.raises(sqwell.InvalidArgument, match=r"^%s = 1000.*000 is out of range: need"
                       % re.escape(name)):
        call(10 ** 400)


_DURATIONS = [np.timedelta64(3, "ns"), np.timedelta64(3), np.timedelta64(1, "s"),
              np.timedelta64(2, "D"), np.datetime64("2020-01-02"), np.datetime64(5, "s")]


@pytest.mark.parametrize("v", _DURATIONS, ids=repr)
@pytest.mark.parametrize("name,call", _ALL, ids=[n for n, _ in _ALL])
def test_a_numpy_duration_or_date_is_no_number(name, call, v):
    # red team 5, D1: cells=np.timedelta64(3, 'ns') gave N = 108, steady(
    # np.timedelta64(1)) T = 1.0; np.timedelta64(1, 's') a bare TypeError
    # about datetime.timedelta naming no parameter
    _type_error(name, call, v, r"not (timedelta64|datetime64) \(a duration or a date is no "
                r"number here\)$")


@pytest.mark.parametrize("dtype", ["m8[ns]", "m8[s]", "m8", "M8[D]", "M8[s]"])
def test_an_array_of_durations_or_dates_is_no_array_of_numbers(dtype):
    t = np.array([1, 2, 3, 4, 5, 6], dtype="i8").astype(dtype)
    for name, call in (("T", _M.flow_curve), ("T", lambda v: _M.flow_curve(v.reshape(2, 3))),
                       ("T", lambda v: _M.flow_curve(v[0])), ("x", sqwell.series_stats),
                       ("x", sqwell.series_discard), ("x", sqwell.blocking)):
        _type_error(name, call, t, r"not %s.* \(a duration or a date is no number here\)$"
                    % ("timedelta64" if dtype[0] == "m" else "datetime64"))


class _Broken:
    """What np.asarray cannot make an array of: its __array__ fails."""

    def __array__(self, dtype=None):
        raise RuntimeError("no array")

    def __len__(self):
        raise ZeroDivisionError("no length")


@pytest.mark.parametrize("name,call", [("T", _M.flow_curve), ("x", sqwell.series_stats),
                                       ("x", sqwell.blocking)])
def test_an_array_like_that_fails_is_a_type_error_naming_it(name, call):
    err = _type_error(name, call, _Broken(), r"np\.asarray\(%s\) raised" % name)
    assert isinstance(err.__cause__, (RuntimeError, ZeroDivisionError))


def test_the_array_paths_convert_object_elements_alike():
    # one conversion serves flow_curve's T and the series' x: an object
    # array of Python numbers is its values as doubles
    import fractions
    xs = [1.0, 2, fractions.Fraction(7, 2), 4.5, np.float32(0.25), 6, 7.5, 2 ** 70]
    want = np.array([float(v) for v in xs])
    got = sqwell.series_stats(np.array(xs, dtype=object), discard=0)
    assert got == sqwell.series_stats(want, discard=0)
    assert got.mean == np.mean(want)  # 8 values: one pass of a float sum either way
    fc = _M.flow_curve(np.array(xs[:4], dtype=object))
    assert np.array_equal(fc["T"], want[:4])
    assert fc[2] == _M.flow_curve([3.5])[0]


# ---- enums --------------------------------------------------------------


class _Text(str, enum.Enum):
    WALLS = "walls"
    PAPER = "paper"


@pytest.mark.parametrize("name,call,own", [
    ("boundary", lambda v: sqwell.Simulation(cells=2, T0=1.0, gammadot=0, boundary=v),
     "MdBoundary"),
    ("wall", lambda v: sqwell.Simulation(cells=2, T0=1.0, boundary="walls", wall=v), "MdWall"),
    ("nu12", lambda v: sqwell.Model(nu12=v), "Nu12Convention"),
    ("method", lambda v: sqwell.Model(method=v), "Method"),
    ("matrix", lambda v: _M.stability(1.0, matrix=v), "Matrix"),
])
def test_a_member_of_another_enum_is_a_type_error(name, call, own):
    # red team 5, D2: boundary=Branch.UPPER ran periodic, wall=Method.PLAIN
    # the printed rule: accepted by their values
    others = [m for cls in (sqwell.Branch, sqwell.Method, sqwell.MdBoundary, sqwell.Matrix,
                            sqwell.EvolveStop, sqwell.FoldKind)
              if cls.__name__ != own for m in cls]
    for v in others + [_Text.WALLS, _Text.PAPER]:
        _type_error(name, call, v, r"\(or the enum %s\), not %s\.%s \(another enum\)$"
                    % (own, type(v).__name__, v.name))
    for v in (True, False, np.bool_(True)):
        _type_error(name, call, v, r"not bool_?$")


def test_an_enums_own_members_values_and_names_stay_accepted():
    # docs/python.md: "names in any case, the IntEnums, or their values"
    def walls(v, wall="printed"):
        return sqwell.Simulation(cells=2, T0=1.0, boundary=v, wall=wall)
    # the C parameters the simulation was made from (sqw_md_params)
    assert sqwell.lib.SQW_MD_WALLS == 2 and sqwell.lib.SQW_MD_WALL_PRINTED == 1
    for v in (sqwell.MdBoundary.WALLS, 2, np.int8(2), "WALLS", "walls"):
        for w in (sqwell.MdWall.PRINTED, 1, np.uint64(1), "Printed"):
            p = walls(v, w)._p
            assert (p.boundary, p.wall) == (2, 1)
    assert walls("lees-edwards", 0)._p.boundary == 0
    paper = _M.stability(1.0, matrix="paper")
    for v in (sqwell.Matrix.PAPER, 1, np.uint8(1)):
        assert np.array_equal(_M.stability(1.0, matrix=v).M, paper.M)
    assert not np.array_equal(_M.stability(1.0, matrix=0).M, paper.M)
    with pytest.raises(sqwell.InvalidArgument,
                       match=r"^boundary = 7 is not one of lees-edwards, periodic, walls$"):
        walls(7)


# ---- C spellings told in Python's ------------------------------------------


@pytest.mark.parametrize("discard", [-1, -2 ** 70, 99, 2 ** 64 - 1, 2 ** 64, 10 ** 30])
def test_a_discard_out_of_range_is_told_with_the_range_len_x_allows(discard):
    # red team 5, D2: discard=-1 on 100 values said "need 0 <= discard <=
    # 18446744073709551614"; the range the user can give is len(x) - 2 = 98
    x = np.sin(np.arange(100.0))
    with pytest.raises(sqwell.InvalidArgument) as ei:
        sqwell.series_stats(x, discard=discard)
    assert str(ei.value) == ("discard = %d is out of range: need 0 <= discard <= len(x) - 2 "
                             "= 98 (or None: detected)" % discard), str(ei.value)
    # both ends are the ones the call takes
    assert sqwell.series_stats(x, discard=98).n == 2
    assert sqwell.series_stats(x, discard=0).n == 100


def test_a_discard_no_size_t_holds_meets_the_checks_of_x_first():
    # as any discard does: a series too short is told by its length
    for d in (0, 5, -1, 2 ** 64):
        with pytest.raises(sqwell.InvalidArgument, match=r"^len\(x\) = 1 is out of range"):
            sqwell.series_stats([1.0], discard=d)


@pytest.mark.parametrize("t0,span", [(0.0, 10.0), (0.0, 1.0), (1234.5678, 0.1), (3e5, 77.0)])
def test_the_least_dt_of_a_series_is_the_one_told(t0, span):
    # the bound the message gives is one the C library takes (its own count,
    # sqw_md_run_opts_check at t = 0) and tight to 1e-6
    t_end = t0 + span
    dt = _simulation.min_dt(t0, t_end, MOST)
    assert _simulation.sample_count(t0, t_end, dt) <= MOST
    assert _simulation.sample_count(t0, t_end, dt * (1 - 1e-6)) > MOST
    if t0 == 0:
        _md.run_opts(time=span, sample=dt)  # C: at most SQW_MD_MAX_SAMPLES samples
        with pytest.raises(sqwell.InvalidArgument, match="at most %d" % MOST):
            _md.run_opts(time=span, sample=dt * (1 - 1e-6))


def test_a_dt_too_small_for_a_series_names_the_dt_it_can_take():
    # red team 5, D2: "need at most SQW_MD_MAX_SAMPLES = 1048576"
    with sqwell.Simulation(cells=2, T0=1.0) as s:
        s.run(0.5)
        t = s.info.t
        for dt, n in ((1e-9, "10000000000"), (1e-300, "2\\*\\*62")):
            with pytest.raises(sqwell.InvalidArgument) as ei:
                s.series(t + 10, dt)
            msg = str(ei.value)
            m = re.match(r"^dt = %r is out of range: need dt >= \(t_end - t\) / %d = (\S+) "
                         r"\(at most %d samples, sqwell\.SQW_MD_MAX_SAMPLES; this dt gives %s"
                         % (dt, MOST, MOST, n), msg)
            assert m, msg
            least = float(m.group(1))
            assert least == _simulation.min_dt(t, t + 10, MOST)
            assert "SQW_MD_MAX_SAMPLES =" not in msg
        assert s.info.t == t  # refused before anything ran


# ---- file names ----------------------------------------------------------


class _BadPath:
    def __fspath__(self):
        raise RuntimeError("no path")


def test_a_path_that_fails_is_named():
    with sqwell.Simulation(cells=2, T0=1.0) as s:
        for call in (s.checkpoint, sqwell.Simulation.restore):
            err = _type_error("path", call, _BadPath(),
                              r"not _BadPath: os\.fspath\(path\) raised RuntimeError: no path$")
            assert isinstance(err.__cause__, RuntimeError)
            _type_error("path", call, 3, r"not int$")
            with pytest.raises(sqwell.InvalidArgument, match=r"^path = '\\ud800' is not a "
                               r"file name: 'utf-8' codec can't encode"):
                call("\ud800")


class _LoudStr(str):
    def upper(self):
        raise RuntimeError("upper")


def test_a_name_is_read_as_its_characters():
    # a str subclass is its characters: its own upper() is not asked
    assert sqwell.Simulation(cells=2, T0=1.0, boundary=_LoudStr("Walls"))._p.boundary == 2
    with pytest.raises(sqwell.InvalidArgument, match=r"^boundary = 'wall' is not one of"):
        sqwell.Simulation(cells=2, T0=1.0, boundary=_LoudStr("wall"))
