# SPDX-License-Identifier: GPL-3.0-or-later
"""Every wrapped function against the CLI's JSON for the same input, bitwise."""

import math
import os
import subprocess

import numpy as np
import pytest

import sqwell
from conftest import CLI, PARAMS, param_id, run_cli

FAST = [kw for kw in PARAMS if kw.get("method") != "plain"]
PLAIN = [kw for kw in PARAMS if kw.get("method") == "plain"]
# On the plain path the first steady state of a model (and of each CLI
# process) finds the folds by 2D quadrature, ~1 s: there each function
# that needs them is checked at one input only.


def same_steady(row, s):
    for k in ("T", "gammadot", "eta", "Pxy", "dP", "dT"):
        assert getattr(s, k) == row[k], k
    assert s.stable is row["stable"]
    assert s.piece == row["piece"]
    if "branch" in row:
        assert s.branch == sqwell.Branch[row["branch"].upper()]


@pytest.mark.parametrize("T", [0.05, 0.5, 3.0, 250.0])
def test_integrals(kw, models, T):
    j = run_cli(kw, "integrals", "--T", repr(T))
    i = models(kw).integrals(T)
    for name in ("zeta1", "nu0", "nu11", "nu12"):
        f = getattr(i, name)
        assert f.value == j[name] and f.d1 == j["d%s_dT" % name], name


@pytest.mark.parametrize("T", [0.05, 0.5, 3.0, 250.0])
def test_rates(kw, models, T):
    j = run_cli(kw, "rates", "--T", repr(T))
    r = models(kw).rates(T)
    assert (r.nu.value, r.zeta.value, r.nu.d1, r.zeta.d1) == (
        j["nu"], j["zeta"], j["dnu_dT"], j["dzeta_dT"])


@pytest.mark.parametrize("g", [1e-4, 0.01, 2.0])
def test_bagnold(kw, models, g):
    j = run_cli(kw, "bagnold", "--gammadot", repr(g))
    b = models(kw).bagnold(g)
    assert (b.gammadot, b.T, b.eta, b.dT) == (j["gammadot"], j["T"], j["eta"], j["dT"])


@pytest.mark.parametrize("kw,T", [(kw, T) for kw in FAST for T in (0.3, 0.95, 7.0)]
                         + [(kw, 0.95) for kw in PLAIN], ids=param_id)
def test_steady(kw, models, T):
    same_steady(run_cli(kw, "steady", "--T", repr(T)), models(kw).steady(T))


def test_critical(kw, models):
    j = run_cli(kw, "critical")
    c = models(kw).critical_point()
    for k in ("T_c", "gammadot_c", "eta_c", "C1", "C2", "T_lb", "T_nu0", "n_folds"):
        assert getattr(c, k) == j[k], k  # None where the CLI prints null
    folds = models(kw).folds()
    assert len(folds) == c.n_folds == len(j["folds"])
    for f, row in zip(folds, j["folds"]):
        assert (f.T, f.gammadot, f.eta) == (row["T"], row["gammadot"], row["eta"])
        assert f.kind == sqwell.FoldKind[row["kind"][:3].upper()]


# the plain path (~0.8 s a call) at one shear rate only
@pytest.mark.parametrize("kw,factor", [(kw, f) for kw in FAST for f in (0.5, 1.3, 4.0)]
                         + [(kw, 1.3) for kw in PLAIN], ids=param_id)
def test_shear_states(kw, models, factor):
    m = models(kw)
    g = factor * m.critical_point().gammadot_c
    j = run_cli(kw, "shear", "--gammadot", repr(g))
    states = m.shear_states(g)
    assert len(states) == len(j["states"]) and (len(states) > 0) == (factor > 1)
    for row, s in zip(j["states"], states):
        same_steady(row, s)


def test_flow_curve(kw, models):
    # the CLI's temperatures, made the way cli/commands.c makes them
    Tmin, Tmax, n = 0.01, 50.0, 41
    j = run_cli(kw, "flow", "--Tmin", Tmin, "--Tmax", Tmax, "--points", n)["points"]
    T = np.array([row["T"] for row in j])
    fc = models(kw).flow_curve(T)
    assert fc.shape == (n,)
    for row, p in zip(j, fc):
        assert bool(p["exists"]) is row["exists"]
        if row["exists"]:
            same_steady(row, sqwell.Steady(**{f: p[f].item() for f in sqwell.Steady.__dataclass_fields__}))
        else:
            assert p["T"] == row["T"] and row["gammadot"] is None
    if not kw:  # Tmin is below the paper's T_lb: points without a state are covered
        assert not fc["exists"].all() and fc["exists"].any()


@pytest.mark.parametrize("kw,matrix", [(kw, m) for kw in FAST for m in ("fixed-shear", "paper")]
                         + [(kw, "paper") for kw in PLAIN], ids=param_id)
def test_stability(kw, models, matrix):
    j = run_cli(kw, "stability", "--T", "0.6", "--matrix", matrix, "--s-linear", "yes")
    s = models(kw).stability(0.6, matrix=matrix)
    assert s.matrix.name.lower().replace("_", "-") == j["matrix"]
    assert s.s_linear == j["s_linear"]
    assert [(z.real, z.imag) for z in s.eig] == [(e["re"], e["im"]) for e in j["eigenvalues"]]


# the plain path costs ~40 ms per right-hand side: one short run there
# factor: gammadot / gammadot_c; every stop reason comes up (time, steady, cold)
@pytest.mark.parametrize("kw,start,factor,tmax", [
    (kw, st, 1.5, 3000.0) for kw in FAST for st in (dict(T0=1.0), dict(T0=3.0, dP0=0.5, Pxy0=-0.2))]
    + [(kw, dict(T0=1.0), 0.5, 1e6) for kw in FAST]
    + [(kw, dict(T0=3.0, dP0=0.5, Pxy0=-0.2), 1.5, 1.0) for kw in PLAIN], ids=param_id)
def test_evolve(kw, models, start, factor, tmax):
    m = models(kw)
    g = factor * m.critical_point().gammadot_c
    args = ["--gammadot", repr(g), "--time", repr(tmax), "--points", "50"]
    for k, v in start.items():
        args += ["--" + k, repr(v)]
    j = run_cli(kw, "evolve", *args)
    ev = m.evolve(g, tmax=tmax, points=50, **start)
    assert ev.stop.name.lower() == j["reason"]
    for k in ("t", "T", "dP", "Pxy"):
        assert getattr(ev, k).tolist() == [row[k] for row in j["series"]], k
    assert not any(math.isnan(x) for x in ev.T)


def test_version():
    j = run_cli({}, "version")
    assert sqwell.version() == sqwell.__version__ == j["version"]
    assert sqwell.lib.sqw_version_number() == j["version_number"]


ENSKOG = [dict(e=0.7, phi=0.05, hardcore="exact", density="enskog"),
          dict(e=0.9, hardcore="exact"),
          dict(e=0.9, lambda_=2.0, phi=0.05, density="enskog")]
ENSKOG_FIELDS = ("chi", "T", "gammadot", "eta", "eta_k", "Pxy", "Pxy_k", "p", "p_k", "dP",
                 "dP_k", "dT", "Pxx", "Pyy", "Pzz")


@pytest.mark.parametrize("kw", ENSKOG, ids=param_id)
@pytest.mark.parametrize("how,x", [("T", 3.0), ("T", 250.0), ("gammadot", 5.0)])
def test_enskog(kw, models, how, x):
    """The Grad-Enskog state and the hard-core option: Python and the CLI agree."""
    j = run_cli(kw, "enskog", "--" + how, repr(x))
    m = models(kw)
    s = m.enskog(x) if how == "T" else m.enskog_shear(x)
    for k in ENSKOG_FIELDS:
        assert getattr(s, k) == j[k], k
    assert j["density"] == kw.get("density", "dilute")
    assert j["hardcore"] == {"exact": "exact"}.get(kw.get("hardcore"), "first-order")
    p = m.params
    assert p.hardcore == sqwell.Hardcore[kw.get("hardcore", "first_order").upper()]
    assert p.density == sqwell.Density[kw.get("density", "dilute").upper()]


def test_enskog_model_refuses_the_dilute_flow_curve(models):
    m = models(ENSKOG[0])
    with pytest.raises(sqwell.InvalidArgument, match="density"):
        m.steady(3.0)
    with pytest.raises(sqwell.InvalidArgument, match="hardcore"):
        sqwell.Model(hardcore="second-order")


def test_cli_restart_of_an_api_checkpoint_without_a_run(tmp_path):
    # a checkpoint written through the API after a plain run carries no md
    # run: the CLI names --restart and the file (it gave the library's words,
    # "continue it with sqw_md_sample_next", a C call a CLI user cannot make)
    s = sqwell.Simulation(cells=2, seed=4)
    s.run(10)
    path = tmp_path / "api.ck"
    s.checkpoint(path)
    r = subprocess.run([os.path.abspath(CLI), "md", "--cells", "2", "--seed", "4", "--time",
                        "100", "--restart", "api.ck"], capture_output=True, text=True,
                       check=False, cwd=tmp_path)
    assert r.returncode == 2 and r.stdout == ""
    assert r.stderr.startswith("sqwell: --restart 'api.ck': the checkpoint holds a simulation "
                               "at t = 10 without an md run"), r.stderr
    assert "sqw_" not in r.stderr
