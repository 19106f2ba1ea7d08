# SPDX-License-Identifier: GPL-3.0-or-later
"""Arrays in and out: shapes, dtypes, and the numbers against second routes."""

import numpy as np
import pytest

import sqwell
from conftest import run_cli


def test_flow_curve_shape_dtype_and_pointwise_equality(paper):
    T = np.geomspace(1e-3, 1e3, 60).reshape(3, 4, 5)[:, ::-1, :]  # any order, not contiguous
    fc = paper.flow_curve(T)
    assert fc.shape == T.shape
    assert fc.dtype.names == tuple(sqwell.Steady.__dataclass_fields__) + ("exists",)
    assert fc["T"].dtype == np.float64 and fc["exists"].dtype == np.bool_
    assert fc["stable"].dtype == np.bool_ and fc["branch"].dtype.kind == "i"
    assert (fc["T"] == T).all()
    for idx in np.ndindex(T.shape):  # the same numbers as one sqw_steady_eval each
        p = fc[idx]
        if p["exists"]:
            s = paper.steady(T[idx])
            assert tuple(p)[:-1] == tuple(getattr(s, f) for f in s.__dataclass_fields__)
        else:
            with pytest.raises(sqwell.NoSolution):
                paper.steady(T[idx])
            assert all(p[f] == 0 for f in fc.dtype.names if f not in ("T", "exists"))
    assert fc["exists"].any() and not fc["exists"].all()


def test_flow_curve_inputs(paper):
    assert paper.flow_curve([]).shape == (0,)
    one = paper.flow_curve(2.0)
    assert one.shape == () and one["gammadot"] == paper.steady(2.0).gammadot
    ints = paper.flow_curve([1, 2, 3])
    assert (ints["T"] == [1.0, 2.0, 3.0]).all()
    assert (paper.flow_curve(np.float32([2.0]))["gammadot"] ==
            paper.flow_curve([2.0])["gammadot"]).all()


def test_flow_curve_has_its_minimum_at_the_critical_point(paper):
    # an independent look at T_c: the sampled minimum of gammadot(T) on the
    # upper region sits within one grid step of T_c and is >= gammadot_c
    c = paper.critical_point()
    T = np.linspace(0.5, 1.5, 2001)
    g = paper.flow_curve(T)["gammadot"]
    i = int(np.argmin(g))
    assert abs(T[i] - c.T_c) <= T[1] - T[0]
    assert g.min() >= c.gammadot_c * (1 - 1e-15)
    # and C1: gammadot/gammadot_c - 1 = C1 (T - T_c)^2 near T_c, to O(dT)
    dT = 1e-3
    ratio = paper.flow_curve([c.T_c + dT])["gammadot"][0] / c.gammadot_c - 1
    assert ratio / dT**2 == pytest.approx(c.C1, rel=1e-2)


def test_stability_arrays_and_eigenvalues_by_numpy(paper):
    for matrix in ("fixed-shear", "paper"):
        s = paper.stability(0.7, matrix=matrix)
        assert s.M.shape == (3, 3) and s.M.dtype == np.float64
        assert s.eig.shape == (3,) and s.eig.dtype == np.complex128
        # LAPACK's eigenvalues of the same matrix (GSL found these)
        ref = np.linalg.eigvals(s.M)
        ref = ref[np.lexsort((ref.imag, -ref.real))]
        got = s.eig[np.lexsort((s.eig.imag, -s.eig.real))]
        assert np.abs(got - ref).max() <= 1e-12 * np.abs(ref).max()
        # and det(s - M) = s^3 + A1 s^2 + A2 s + A3
        assert np.poly(s.M)[1:] == pytest.approx([s.A1, s.A2, s.A3], rel=1e-12, abs=1e-15)


def test_evolve_arrays_and_energy_balance(paper):
    g = 1.5 * paper.critical_point().gammadot_c
    ev = paper.evolve(g, T0=2.0, tmax=1e5, points=300)
    assert ev.stop == sqwell.EvolveStop.STEADY
    for a in (ev.t, ev.T, ev.dP, ev.Pxy):
        assert a.dtype == np.float64 and a.shape == ev.t.shape and a.flags.c_contiguous
    assert 2 <= ev.t.size <= 300 and ev.t[0] == 0.0 and ev.T[0] == 2.0
    assert (np.diff(ev.t) > 0).all()
    # it ends on the upper-branch state at this shear rate
    upper = paper.shear_states(g)[0]
    assert ev.T[-1] == pytest.approx(upper.T, rel=1e-7)
    assert ev.Pxy[-1] == pytest.approx(upper.Pxy, rel=1e-7)


def test_shear_states_are_states_at_that_rate(paper):
    c = paper.critical_point()
    g = 2 * c.gammadot_c
    states = paper.shear_states(g)
    assert len(states) == 2 and states[0].T > c.T_c > states[1].T
    assert [s.branch for s in states] == [sqwell.Branch.UPPER, sqwell.Branch.LOWER]
    for s in states:
        assert s.gammadot == pytest.approx(g, rel=1e-12)
        assert paper.steady(s.T) == s
    assert paper.shear_states(0.5 * c.gammadot_c) == ()


def test_params_and_integrals_types(paper):
    p = paper.params
    assert (p.e, p.lambda_, p.phi) == (0.99, 1.5, 0.01)
    assert p.nu12 is sqwell.Nu12Convention.PRINTED and p.method is sqwell.Method.FAST
    i = paper.integrals(1.0)
    assert isinstance(i.nu0, sqwell.Fn3) and isinstance(i.nu0.d2, float)


def test_critical_none_where_the_header_says_nan():
    # T_lb, T_nu0 are NaN in C where there is none: None here, null in the
    # CLI's JSON, never a NaN (e -> 1 has neither above SQW_T_MIN)
    nones = 0
    for kw in (dict(), dict(e=1 - 1e-9), dict(e=1 - 1e-9, lambda_=100.0)):
        c = sqwell.Model(**kw).critical_point()
        j = run_cli(kw, "critical")
        for f in c.__dataclass_fields__:
            v = getattr(c, f)
            assert v is None or np.isfinite(v), f
            if f in j:
                assert v == j[f], f
            nones += v is None
    assert nones > 0


def test_folds_and_every_state_of_a_folded_flow_curve():
    # e -> 1: the flow curve folds three times (min, max, min, hottest first)
    m = sqwell.Model(e=1 - 1e-9)
    folds = m.folds()
    c = m.critical_point()
    assert [f.kind for f in folds] == [sqwell.FoldKind.MIN, sqwell.FoldKind.MAX, sqwell.FoldKind.MIN]
    assert c.n_folds == 3 and all(np.diff([f.T for f in folds]) < 0)
    # T_c is the lowest minimum; every fold is a state with a flat flow curve
    lowest = min((f for f in folds if f.kind == sqwell.FoldKind.MIN), key=lambda f: f.gammadot)
    assert (c.T_c, c.gammadot_c) == (lowest.T, lowest.gammadot)
    for k, f in enumerate(folds):
        s = m.steady(f.T)
        assert s.gammadot == pytest.approx(f.gammadot, rel=1e-13) and s.eta == pytest.approx(f.eta, rel=1e-13)
        T = f.T * np.array([1 - 1e-3, 1 + 1e-3])
        g = m.flow_curve(T)["gammadot"]
        assert ((g > f.gammadot) if f.kind == sqwell.FoldKind.MIN else (g < f.gammadot)).all()
    # between the two upper fold rates a state on each of the three pieces
    # above T = 1.1e-8 (the coldest piece stays below this rate down to
    # SQW_T_MIN: its rate there is checked to be lower)
    g_hi = sorted(f.gammadot for f in folds)
    target = 0.5 * (g_hi[1] + g_hi[2])
    states = m.shear_states(target)
    assert [s.piece for s in states] == [0, 1, 2]
    assert [s.branch for s in states] == [sqwell.Branch.UPPER, sqwell.Branch.LOWER,
                                          sqwell.Branch.UPPER]
    assert m.flow_curve(sqwell.SQW_T_MIN)["gammadot"] < target
    for s in states:
        assert s.gammadot == pytest.approx(target, rel=1e-12)
    assert all(np.diff([s.T for s in states]) < 0)
