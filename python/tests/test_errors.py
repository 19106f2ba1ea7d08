# SPDX-License-Identifier: GPL-3.0-or-later
"""Every class of bad input raises, with the C status and a message that
names the parameter as the Python caller spelled it; never a NaN."""

import fractions
import math

import numpy as np
import pytest

import sqwell
from sqwell import _errors

nan, inf = math.nan, math.inf


@pytest.mark.parametrize("kw,name", [
    (dict(e=0.0), "e"), (dict(e=1.5), "e"), (dict(e=nan), "e"), (dict(e=-inf), "e"),
    (dict(lambda_=1.0), "lambda_"), (dict(lambda_=101.0), "lambda_"), (dict(lambda_=nan), "lambda_"),
    (dict(phi=0.0), "phi"), (dict(phi=0.5), "phi"), (dict(phi=inf), "phi"),
    (dict(nu12="typed"), "nu12"), (dict(nu12=7), "nu12"),
    (dict(method="quick"), "method"), (dict(method=-1), "method"),
])
def test_bad_parameters(kw, name):
    with pytest.raises(sqwell.InvalidArgument) as ei:
        sqwell.Model(**kw)
    assert isinstance(ei.value, ValueError)
    assert ei.value.status == sqwell.Status.EINVAL == sqwell.lib.SQW_EINVAL
    assert ei.value.message.startswith(name + " = "), ei.value.message
    if name == "lambda_":  # the range, too, in the caller's spelling
        assert "lambda_ <= 100" in ei.value.message and " lambda " not in ei.value.message


@pytest.mark.parametrize("kw", [dict(e="0.9"), dict(phi=[0.01]), dict(lambda_=1 + 2j),
                                dict(e=True), dict(nu12=1.0), dict(method=1.0)])
def test_wrong_types(kw):
    with pytest.raises(TypeError) as ei:
        sqwell.Model(**kw)
    assert str(ei.value).startswith(next(iter(kw)) + " must be"), ei.value


def test_none_is_the_librarys_default():
    # the defaults live in C (sqw_params_default): None keeps them
    p = sqwell.ffi.new("sqw_params *")
    sqwell.lib.sqw_params_default(p)
    got = sqwell.Model(e=None, lambda_=None, phi=None, nu12=None, method=None).params
    assert (got.e, got.lambda_, got.phi, int(got.nu12), int(got.method)) == (
        p.e, getattr(p, "lambda"), p.phi, p.nu12, p.method)
    assert sqwell.Model(e=None, phi=0.02).params.phi == 0.02


@pytest.mark.parametrize("kw,name,words", [
    (dict(lambda_=10 ** 400), "lambda_", "C double"),
    (dict(e=-10 ** 309), "e", "C double"),
])
def test_a_value_no_c_double_holds(kw, name, words):
    with pytest.raises(sqwell.InvalidArgument) as ei:
        sqwell.Model(**kw)
    assert ei.value.message.startswith(name + " = ") and words in ei.value.message


def test_enum_spellings():
    assert sqwell.Model(nu12=sqwell.Nu12Convention.DERIVED).params.nu12 == 1
    assert sqwell.Model(nu12="DERIVED", method="plain").params.method == sqwell.Method.PLAIN


@pytest.mark.parametrize("T", [0.0, -1.0, nan, inf, 1e-9, 2e12])
@pytest.mark.parametrize("fn", ["rates", "integrals", "steady", "stability"])
def test_bad_temperature(paper, fn, T):
    with pytest.raises(sqwell.InvalidArgument) as ei:
        getattr(paper, fn)(T)
    assert ei.value.message.startswith("T = "), ei.value.message


@pytest.mark.parametrize("fn", ["rates", "steady", "stability", "bagnold", "shear_states"])
def test_arrays_are_not_scalars(paper, fn):
    with pytest.raises(TypeError, match="flow_curve"):
        getattr(paper, fn)(np.array([1.0, 2.0]))
    with pytest.raises(TypeError):
        getattr(paper, fn)("1.0")


@pytest.mark.parametrize("g", [0.0, -1e-3, nan, inf, 1e30])
@pytest.mark.parametrize("fn", ["bagnold", "shear_states"])
def test_bad_shear_rate(paper, fn, g):
    with pytest.raises(sqwell.InvalidArgument, match="^gammadot = "):
        getattr(paper, fn)(g)


def test_no_solution(paper):
    for call in (lambda: paper.steady(1e-5), lambda: paper.stability(1e-5)):
        with pytest.raises(sqwell.NoSolution) as ei:
            call()
        assert ei.value.status == sqwell.lib.SQW_ENOSOL and "T = 1.0000000000000001e-05" in str(ei.value)
    elastic = sqwell.Model(e=1.0)
    for call in (elastic.critical_point, lambda: elastic.bagnold(0.1),
                 lambda: elastic.steady(1.0)):
        with pytest.raises(sqwell.NoSolution):
            call()


def test_stability_matrix_name(paper):
    with pytest.raises(sqwell.InvalidArgument, match="^matrix = 'fixed' is not one of fixed-shear, paper"):
        paper.stability(1.0, matrix="fixed")
    assert paper.stability(1.0, matrix=sqwell.Matrix.PAPER).matrix is sqwell.Matrix.PAPER


def test_flow_curve_bad_element_is_named(paper):
    T = np.ones((3, 4))
    T[1, 2] = -2.0
    with pytest.raises(sqwell.InvalidArgument, match=r"^T\[1, 2\] = -2 is out of range"):
        paper.flow_curve(T)
    with pytest.raises(sqwell.InvalidArgument, match=r"^T\[0\] = nan"):
        paper.flow_curve([nan, 1.0])
    with pytest.raises(sqwell.InvalidArgument, match=r"^T = nan is out of range"):
        paper.flow_curve(nan)  # a scalar has no index
    for bad in (["a", "b"], np.array([1 + 1j]), [None]):
        with pytest.raises(TypeError):
            paper.flow_curve(bad)
    # Python ints beyond int64 are numbers too: as doubles, or named
    with pytest.raises(sqwell.InvalidArgument, match=r"^T\[1\] = 1.1805916207174113e\+21 is out of range"):
        paper.flow_curve([1.0, 2 ** 70])
    assert paper.flow_curve([fractions.Fraction(3, 2), 2])["T"][0] == 1.5  # an object array of reals
    with pytest.raises(sqwell.InvalidArgument, match=r"^T\[0, 1\] = 10000.*0000 is out of range: need \|T\[0, 1\]\| <= 1.79"):
        paper.flow_curve([[1.0, 10 ** 400]])
    # every element as a scalar T is converted: a huge Fraction is no
    # "integer", a Real whose __float__ fails and a bool are named TypeErrors
    with pytest.raises(sqwell.InvalidArgument, match=r"^T\[1\] = Fraction\(.* is out of range"):
        paper.flow_curve(np.array([1.0, fractions.Fraction(10 ** 400, 3)], dtype=object))

    class Broken(float):
        def __float__(self):
            raise ValueError("no value")
    for bad, what in ((Broken(2.0), "Broken"), (True, "bool"), ("3", "str")):
        with pytest.raises(TypeError, match=r"^T\[0, 1\] must be a real number, not %s" % what):
            paper.flow_curve(np.array([[1.0, bad]], dtype=object))
    # an empty object array is an empty T, as an empty list is
    assert paper.flow_curve(np.array([], dtype=object)).shape == (0,)
    assert paper.flow_curve(np.empty((2, 0), dtype=object)).shape == (2, 0)


@pytest.mark.parametrize("kw,match", [
    (dict(gammadot=0.0), "^gammadot = "), (dict(T0=nan), "^T0 = "), (dict(tmax=-1.0), "^tmax = "),
    (dict(T0=1.0, dP0=5.0), "^dP0 = "), (dict(Pxy0=inf), "^Pxy0 = "),
    (dict(steady_tol=2.0), "^steady_tol = "), (dict(points=1), "^points = 1 "),
])
def test_evolve_bad_input(paper, kw, match):
    args = dict(gammadot=0.03, T0=1.0, tmax=10.0)
    args.update(kw)
    with pytest.raises(sqwell.InvalidArgument, match=match):
        paper.evolve(**args)


def test_evolve_points_type(paper):
    for p in (2.5, "10", True):
        with pytest.raises(TypeError):
            paper.evolve(0.03, 1.0, 10.0, points=p)


def test_closed_model():
    m = sqwell.Model(method="plain")
    with m as same:
        assert same is m and not m.closed
    assert m.closed and "closed" in repr(m)
    with pytest.raises(sqwell.InvalidArgument, match="closed"):
        m.rates(1.0)
    m.close()  # idempotent


def test_status_classes():
    want = {1: (sqwell.InvalidArgument, ValueError), 2: (sqwell.NoSolution, sqwell.SqwellError),
            3: (sqwell.ConvergenceError, ArithmeticError), 4: (sqwell.OutOfMemory, MemoryError),
            5: (sqwell.RangeError, OverflowError), 6: (sqwell.FileError, OSError)}
    assert sorted(want) == sorted(int(s) for s in sqwell.Status if s != sqwell.Status.OK)
    for status, (cls, base) in want.items():
        e = _errors.from_status(status, "m")
        assert type(e) is cls and isinstance(e, base) and isinstance(e, sqwell.SqwellError)
        assert e.status == status and e.message == "m"
    assert type(_errors.from_status(42, "")) is sqwell.SqwellError


def test_counted_refetches_when_the_buffer_is_too_small(paper):
    # the cap rule of sqw_steady_find / sqw_folds_find (0.2.0): SQW_ERANGE and
    # nothing written when cap < count; out NULL with cap 0 counts
    total = 11
    calls = []

    def fake(m, out, cap, n, err):
        calls.append(cap)
        if cap < total:
            if out != sqwell.ffi.NULL:
                return sqwell.lib.SQW_ERANGE
            n[0] = total
            return sqwell.lib.SQW_OK
        for i in range(total):
            out[i].value = float(i)
        n[0] = total
        return sqwell.lib.SQW_OK

    got = paper._counted(fake, (), "sqw_fn3")
    assert [f.value for f in got] == [float(i) for i in range(total)] and calls == [8, 0, 11]

    def liar(m, out, cap, n, err):  # counts fewer than it then says: never garbage
        n[0] = 1
        return sqwell.lib.SQW_OK if out == sqwell.ffi.NULL else sqwell.lib.SQW_ERANGE

    with pytest.raises(sqwell.RangeError):
        paper._counted(liar, (), "sqw_fn3")
