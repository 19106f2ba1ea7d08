# SPDX-License-Identifier: GPL-3.0-or-later
"""The sampling API from Python: Simulation.sample/series, sqwell.md_run
(sqw_md_run) and sqwell.ensemble (sqw_md_run per seed on threads, then
sqw_md_ensemble_eval), each against the C results for the same seeds,
bit for bit; the ensemble statistics recomputed with numpy; Ctrl-C."""

import math
import signal
import threading
import time

import numpy as np
import pytest

import sqwell
from conftest import run_cli

RUN = dict(cells=3, time=40, sample=1)


def _c_ensemble(m, jobs, **kw):
    """sqw_md_ensemble_run itself: seeds 1..m."""
    from sqwell import _md
    run = {k: kw.pop(k) for k in ("time", "sample", "discard", "clusters") if k in kw}
    p, o = _md.md_params(**kw), _md.run_opts(**run)
    ffi, lib = sqwell.ffi, sqwell.lib
    seeds = ffi.new("uint64_t[]", [p.seed + i for i in range(m)])
    res = ffi.new("sqw_md_result[]", m)
    ens = ffi.new("sqw_md_ensemble *")
    err = ffi.new("sqw_error *")
    assert lib.sqw_md_ensemble_run(p, o, seeds, m, jobs, res, ens, err) == 0, ffi.string(err.message)
    nf = lib.SQW_MD_NFIELDS
    est = np.frombuffer(ffi.buffer(ens.f), sqwell._api.types.dtype("sqw_md_ensemble_stat"))[:nf]
    means = np.array([[res[i].summary.f[k].mean for k in range(nf)] for i in range(m)])
    return est, means


def test_md_run_is_the_series_of_a_fresh_simulation_and_its_stats():
    r = sqwell.md_run(seed=3, **RUN)
    with sqwell.Simulation(cells=3, seed=3) as s:
        ser = s.series(40, 1)
    assert r.samples.dtype == ser.dtype and len(r.samples) == 40
    for f in ser.dtype.names:
        assert np.array_equal(r.samples[f], ser[f], equal_nan=True), f
    # the summary is sqw_series_stats_eval of each field with one discard
    T = sqwell.series_stats(r.samples["T"], discard=r.discard)
    assert r["T"] == T and r["T"].n == 40 - r.discard
    assert r.info.t == 40 and r.info.n == 108 and r.dt == 1


def test_md_run_equals_the_cli_summary():
    r = sqwell.md_run(seed=5, cells=3, time=20, sample=1)
    d = run_cli({}, "md", "--cells", 3, "--time", 20, "--sample", 1, "--seed", 5)
    assert d["discard_used"] == r.discard
    for row in d["summary"]:
        s = r[row["field"]]
        assert row["value"] == s.mean and row["tau"] == s.tau, row["field"]
        assert row["converged"] == s.converged
    assert [x["T"] for x in d["series"]] == list(r.samples["T"])


def test_sample_is_one_step_of_the_series():
    a, b = sqwell.Simulation(cells=3, seed=4), sqwell.Simulation(cells=3, seed=4)
    one = [a.sample(t) for t in (1.0, 2.0, 3.0)]
    ser = b.series(3, 1)
    for k, s in enumerate(one):
        assert s.t == ser["t"][k] and s.T == ser["T"][k] and s.Pxy == ser["Pxy"][k]
    assert isinstance(one[0], sqwell.MdSample)
    with pytest.raises(sqwell.InvalidArgument, match="^t_end"):
        a.sample(3.0)  # not after the clock
    c = sqwell.Simulation(cells=3, seed=4, gammadot=0.0, boundary="periodic", T0=1.0)
    s = c.sample(1.0, clusters=False)
    assert s.eta is None and s.M2 is None and s.T > 0  # no shear, no clusters asked


@pytest.mark.parametrize("jobs", [1, 3])
def test_ensemble_equals_the_c_ensemble_bitwise(jobs):
    e = sqwell.ensemble(seeds=4, jobs=jobs, **RUN)
    est, means = _c_ensemble(4, 2, **RUN)
    assert e.seeds.tolist() == [1, 2, 3, 4] and e.per_seed.shape == (4, len(e.fields))
    for name in ("mean", "sd", "err", "chi2_dof", "chi2_dof_99"):
        assert np.array_equal(getattr(e, name), est[name], equal_nan=True), name
    assert np.array_equal(e.per_seed["mean"], means, equal_nan=True)
    # each seed's row is md_run of that seed
    r3 = sqwell.md_run(seed=3, **RUN)
    assert np.array_equal(e.per_seed[2]["err"], r3.stats["err"], equal_nan=True)


def test_ensemble_statistics_recomputed():
    e = sqwell.ensemble(seeds=5, jobs=2, **RUN)
    k = e.fields.index("T")
    x, s = e.per_seed["mean"][:, k], e.per_seed["err"][:, k]
    assert e.mean[k] == pytest.approx(np.mean(x), rel=1e-14)
    assert e.sd[k] == pytest.approx(np.std(x, ddof=1), rel=1e-12)
    # Student-t, 4 dof, the 84.13 % point: 1.1417 (tables; the normal's would be 1)
    assert e.err[k] / (e.sd[k] / math.sqrt(5)) == pytest.approx(1.1417, abs=2e-4)
    # against each seed's reported error: its plateau's, else the model's
    conv = e.per_seed["converged"][:, k].astype(bool)
    s = np.where(conv, s, e.per_seed["err_estimate"][:, k])
    chi2 = np.sum((x - np.mean(x)) ** 2 / s ** 2) / 4
    assert e.chi2_dof[k] == pytest.approx(chi2, rel=1e-12)
    assert e.converged[k] == int(np.sum(e.per_seed["converged"][:, k]))
    m, err, c2 = e["T"]
    assert (m, err, c2) == (e.mean[k], e.err[k], e.chi2_dof[k])


def _ctrl_c_latency(run):
    """Seconds from a SIGINT sent 0.4 s into run() to its KeyboardInterrupt
    (None: none came)."""
    main = threading.main_thread().ident
    sent = {}

    def killer():
        time.sleep(0.4)
        sent["t"] = time.monotonic()
        signal.pthread_kill(main, signal.SIGINT)
    k = threading.Thread(target=killer)
    k.start()
    caught = None
    try:
        run()
    except KeyboardInterrupt:
        caught = time.monotonic()
    k.join()
    return None if caught is None else caught - sent["t"]


@pytest.mark.parametrize("call", ["md_run", "ensemble"])
def test_ctrl_c_stops_the_run_driver_at_a_sample(call):
    runs = {"md_run": lambda: sqwell.md_run(time=2000, sample=1),  # N = 1372: about 30 s
            "ensemble": lambda: sqwell.ensemble(seeds=4, jobs=2, time=2000, sample=1)}
    latency = _ctrl_c_latency(runs[call])
    assert latency is not None and latency < 0.6, latency


@pytest.mark.parametrize("call,name", [
    (lambda: sqwell.md_run(time=-1, cells=3), "time"),
    (lambda: sqwell.md_run(sample=0, cells=3), "sample"),
    (lambda: sqwell.md_run(cells=2 ** 40), "cells"),
    (lambda: sqwell.md_run(clusters=1, cells=3), "clusters"),
    (lambda: sqwell.ensemble(seeds=1, cells=3), "seeds"),
    (lambda: sqwell.ensemble(seeds=2, jobs=0, cells=3), "jobs"),
    (lambda: sqwell.ensemble(seeds=2.5, cells=3), "seeds"),
    # the cap of sqwell md --seeds (100000 seeds, each a whole run, were accepted)
    (lambda: sqwell.ensemble(seeds=4097, cells=3), "seeds = 4097 is out of range: need 2 <= seeds <= 4096"),
    (lambda: sqwell.ensemble(seeds=100000, cells=3), "seeds = 100000 is out of range: need 2 <= seeds <= 4096"),
    (lambda: sqwell.ensemble(seeds=3, seed=2 ** 64 - 2, cells=3, time=4), "seed"),
])
def test_bad_arguments_are_named(call, name):
    with pytest.raises((sqwell.InvalidArgument, TypeError)) as ei:
        call()
    assert str(ei.value).startswith(name + " "), str(ei.value)


def test_a_long_sample_is_the_c_call_bitwise():
    # a sample of many hook intervals is one sqw_md_sample_next: bitwise
    a, b = sqwell.Simulation(cells=3, seed=6), sqwell.Simulation(cells=3, seed=6)
    a.run(1)
    b.run(1)
    x = a.sample(201.0)
    out, err = sqwell.ffi.new("sqw_md_sample *"), sqwell.ffi.new("sqw_error *")
    assert sqwell.lib.sqw_md_sample_next(b._h, b._p, 201.0, 1, sqwell.ffi.NULL, out, err) == 0
    assert x.events > 3 * sqwell._api.constants["SQW_MD_PROGRESS_EVENTS"]
    assert np.array_equal(a.positions, b.positions)
    y = sqwell._api.types.convert(out[0], sqwell.ffi.typeof("sqw_md_sample"))
    assert x == y


@pytest.mark.parametrize("call", ["series", "sample", "md_run", "ensemble"])
def test_ctrl_c_stops_one_endless_sample(call):
    # one sample of 1e299 t0 (the library's budget, 4e9 events, would take
    # half an hour): Ctrl-C is seen by the progress hook within it, also in
    # the first sample of a fresh simulation (no event rate known yet)
    s = sqwell.Simulation(cells=4) if call in ("series", "sample") else None
    runs = {"series": lambda: s.series(1e300, 1e299), "sample": lambda: s.sample(1e299),
            "md_run": lambda: sqwell.md_run(time=1e300, sample=1e299, cells=4),
            "ensemble": lambda: sqwell.ensemble(seeds=2, jobs=2, time=1e300, sample=1e299, cells=4)}
    latency = _ctrl_c_latency(runs[call])
    assert latency is not None and latency < 0.6, latency
    if s is not None:  # stopped at an event, and usable
        f = s.info
        assert 0 < f.t < 1e299 and s.run(1.0) == f.t + 1.0
