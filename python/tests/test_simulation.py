# SPDX-License-Identifier: GPL-3.0-or-later
"""sqwell.Simulation over sqw_md: the CLI's series bitwise, determinism,
the exact energy balance, bad input, threads.  Small systems (N = 108):
the whole file runs in a few seconds."""

import ctypes
import math
import threading

import numpy as np
import pytest

import sqwell
# the CLI's series columns and the sample fields they print (dP: the 0.3 name of dT)
CLI_COLUMNS = {"t": "t", "T": "T", "Pxy": "Pxy", "dP": "dT", "eta": "eta", "eta_k": "eta_k",
               "p": "p", "Pk_ratio": "Pk_ratio", "M2": "M2", "clusters": "n_clusters",
               "inside": "inside", "events": "events"}
from conftest import run_cli


def test_every_md_function_is_bound():
    assert "sqw_md_new" in sqwell._api.md_functions and "sqw_cluster_find" in sqwell._api.md_functions
    for name in sqwell._api.md_functions:
        assert callable(getattr(sqwell.lib, name)), name


def _cli_series(glob, md):
    d = run_cli(glob, "md", "--cells", 3, "--time", 10, "--sample", 1, *md)
    assert set(CLI_COLUMNS) <= set(d["series"][0])
    return {f: np.array([np.nan if r[f] is None else r[f] for r in d["series"]])
            for f in d["series"][0]}


@pytest.mark.parametrize("glob,kw,md", [
    ({}, dict(seed=5), ["--seed", 5]),
    (dict(e=0.9, lambda_=1.7, phi=0.02), dict(gammadot=0.2, boundary="walls", seed=7),
     ["--gammadot", 0.2, "--boundary", "walls", "--seed", 7]),
])
def test_series_equals_the_cli_bitwise(glob, kw, md):
    # the same C calls in the same order on the same doubles, and the
    # CLI's JSON prints 17 digits (round-trips): equal, not close
    with sqwell.Simulation(cells=3, **glob, **kw) as s:
        r = s.series(10, 1)
    c = _cli_series(glob, md)
    assert len(r) == len(c["t"]) == 10
    for f in c:  # every column the CLI prints (walls: gammadot_bulk too)
        assert np.array_equal(r[CLI_COLUMNS.get(f, f)], c[f], equal_nan=True), f
    assert np.all(r["M2"] >= 1) and np.all(r["events"] > 0)
    assert r.dtype.names == tuple(sqwell.MdSample.__dataclass_fields__)


def test_same_seed_same_bits_other_seed_differs():
    def run(seed):
        with sqwell.Simulation(cells=3, seed=seed) as s:
            s.run(3)
            return s.positions, s.velocities, s.info.events
    a, b, c = run(11), run(11), run(12)
    for x, y in zip(a, b):
        assert np.array_equal(x, y)
    assert not np.array_equal(a[0], c[0])


def test_state_shapes_and_copies():
    s = sqwell.Simulation(cells=3, seed=2)
    pos, vel = s.positions, s.velocities
    assert pos.shape == vel.shape == (108, 3) and pos.dtype == np.float64
    L = s.info.L
    assert np.all((pos[:, 0] >= 0) & (pos[:, 0] < L) & (pos[:, 1] >= -L / 2) & (pos[:, 1] < L / 2))
    pos[:] = 0  # a copy: the simulation is untouched
    assert not np.array_equal(s.positions, pos)
    # T0 = Bagnold by default: exactly T0 at t = 0 (peculiar velocities)
    V = vel.copy()
    V[:, 0] -= s.info.gammadot * s.positions[:, 1]
    assert math.isclose(np.sum(V * V) / (3 * 108), s.info.T0, rel_tol=1e-13)


def test_energy_conserved_elastic_unsheared():
    # e = 1, gammadot = 0, periodic: no dissipation, no work; K + U is
    # conserved exactly up to round-off (measured ~1e-15 relative)
    with sqwell.Simulation(cells=3, e=1.0, gammadot=0.0, boundary="periodic", T0=1.0,
                           seed=3) as s:
        e0 = s.energy
        s.advance_events(20000)
        e1 = s.energy
        assert s.info.events[sqwell.MdEventKind.ENTRY] > 100  # wells were crossed
        assert int(s.info.events.sum()) == 20000  # stale predictions count
    E0, E1 = e0.K + e0.U, e1.K + e1.U
    assert e1.dissipated == 0 and e1.work == 0
    assert abs(E1 - E0) <= 1e-12 * e0.K
    assert np.all(np.abs(e1.P) < 1e-10)


def test_energy_balance_sheared():
    # dissipative and sheared: K + U - (K0 + U0) = -work - dissipated
    with sqwell.Simulation(cells=3, seed=4) as s:
        e0 = s.energy
        s.run(5)
        e1 = s.energy
    lhs = (e1.K + e1.U) - (e0.K + e0.U)
    rhs = -e1.work - e1.dissipated + e1.wall_work
    assert e1.dissipated > 0 and abs(lhs - rhs) <= 1e-10 * e0.K


def test_run_is_relative_and_run_until_absolute():
    s = sqwell.Simulation(cells=3)
    assert s.run(1.5) == 1.5 and s.run(1.0) == 2.5
    assert s.run_until(3.0) == 3.0
    with pytest.raises(sqwell.InvalidArgument):
        s.run_until(1.0)  # before the clock
    t = s.advance_events(10)
    assert 3.0 < t and s.info.t == t
    with pytest.raises(sqwell.RangeError):
        s.run(1.0, max_events=5)  # the budget runs out before the time
    assert s.info.t < t + 1.0


def test_window_and_reset():
    s = sqwell.Simulation(cells=3)
    with pytest.raises(sqwell.InvalidArgument):
        s.window()  # empty at t = 0
    s.run(2)
    w = s.window()
    assert (w.t0, w.t1) == (0.0, 2.0) and w.T > 0
    s.reset_window()
    s.run(1)
    assert (s.window().t0, s.window().t1) == (2.0, 3.0)


def test_clusters_against_a_direct_count():
    s = sqwell.Simulation(cells=3, seed=9)
    s.run(2)
    c = s.clusters()
    assert c.n == 108 and int(np.sum(c.size_hist * np.arange(109))) == 108
    assert c.n_clusters == int(np.sum(c.size_hist))
    assert c.M2 == np.sum(c.size_hist * np.arange(109) ** 2) / 108
    # the C's count of pairs inside the well: each pair closer than lambda
    # joins, so at most that many merges
    assert 108 - c.n_clusters <= s.info.inside


@pytest.mark.parametrize("kw,name", [
    (dict(e=1.5), "e"), (dict(phi=-1), "phi"), (dict(lambda_=3.0), "lambda_"),
    (dict(gammadot=-1), "gammadot"), (dict(cells=0), "cells"),
    (dict(boundary="sideways"), "boundary"), (dict(wall="soft"), "wall"),
    (dict(T0=-1.0), "T0"), (dict(gammadot=0.1, boundary="periodic"), "gammadot"),
    (dict(seed=-1), "seed"), (dict(eps=0.5), "eps"),
])
def test_invalid_arguments_name_the_parameter(kw, name):
    with pytest.raises(sqwell.InvalidArgument) as ex:
        sqwell.Simulation(**dict(dict(cells=3), **kw))
    assert name in str(ex.value) and ex.value.status == 1


def test_bad_calls_raise():
    s = sqwell.Simulation(cells=3)
    with pytest.raises(TypeError):
        sqwell.Simulation(cells=3.5)
    for bad in [lambda: s.run(-1), lambda: s.run(math.nan), lambda: s.series(0.0, 1),
                lambda: s.series(5, 0), lambda: s.advance_events(-1),
                lambda: s.clusters(cutoff=1e9)]:
        with pytest.raises(sqwell.InvalidArgument):
            bad()
    s.close()
    s.close()
    with pytest.raises(sqwell.InvalidArgument):
        s.info


def test_series_refuses_sample_times_that_do_not_advance():
    # issue 20 (G1): at t = 1e7, t + 1e-12 == t; the C layer then refused
    # a t_end the user never typed.  The same at t = 2 with dt below the
    # spacing of doubles there (4.4e-16): refused up front, naming dt
    with sqwell.Simulation(cells=3) as s:
        s.run(2)
        t = s.info.t
        assert t == 2.0 and math.ulp(t) > 1e-17
        with pytest.raises(sqwell.InvalidArgument, match=r"^dt = 1e-17 is out of range: at t = 2\.0 "
                           r"the sample times t \+ k dt do not advance"):
            s.series(t + 1e-13, 1e-17)
        assert s.info.t == t  # nothing ran
        # (t + 1e-6 - t) / 1e-7 = 10.0000000014: t + 10 dt is t_end itself,
        # the 10th and last sample, not an 11th after it
        r = s.series(t + 1e-6, 1e-7)
        assert list(r["t"]) == [t + k * 1e-7 for k in range(1, 10)] + [t + 1e-6]
        assert s.info.t == t + 1e-6


def test_two_threads_do_not_interfere():
    def run(seed):
        with sqwell.Simulation(cells=3, seed=seed) as s:
            s.run(4)
            return s.positions
    want = {seed: run(seed) for seed in (21, 22)}
    got = {}
    threads = [threading.Thread(target=lambda k=k: got.__setitem__(k, run(k))) for k in want]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for k in want:
        assert np.array_equal(got[k], want[k])


def _rss():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * 4096


class _Mallinfo2(ctypes.Structure):
    _fields_ = [(n, ctypes.c_size_t) for n in ("arena", "ordblks", "smblks", "hblks", "hblkhd",
                                               "usmblks", "fsmblks", "uordblks", "fordblks",
                                               "keepcost")]


def _heap_in_use():
    """Bytes malloc has handed out and not had back (glibc's mallinfo2),
    else the resident set size.  RSS alone misleads once earlier tests have
    left free heap behind: kept objects then fill it and the RSS does not
    grow."""
    try:
        f = ctypes.CDLL(None).mallinfo2
    except (AttributeError, OSError):
        return _rss()
    f.restype = _Mallinfo2
    m = f()
    return m.uordblks + m.hblkhd


def test_garbage_collector_frees_the_c_simulation():
    kw = dict(cells=2, T0=1.0)
    per = sqwell.Simulation(**kw).info.bytes  # heap held by one simulation
    for _ in range(200):
        sqwell.Simulation(**kw)
    r0 = _heap_in_use()
    for _ in range(5000):
        sqwell.Simulation(**kw)
    freed = _heap_in_use() - r0
    kept = [sqwell.Simulation(**kw) for _ in range(5000)]  # the control: a leak's size
    held = _heap_in_use() - r0 - freed
    assert held > 0.5 * 5000 * per and freed < 0.1 * held, (freed, held)
    del kept


def _components(pos, L, shift, cutoff):
    """Cluster sizes by brute force: all pairs under the Lees-Edwards
    minimum image (docs/simulation.md s.3), then union-find."""
    n = len(pos)
    d = pos[None, :, :] - pos[:, None, :]
    up, down = d[..., 1] > L / 2, d[..., 1] < -L / 2
    d[..., 1] -= L * up - L * down
    d[..., 0] -= shift * up - shift * down
    d[..., 0] -= L * np.round(d[..., 0] / L)
    d[..., 2] -= L * np.round(d[..., 2] / L)
    near = np.sum(d * d, axis=-1) < cutoff * cutoff
    parent = list(range(n))

    def root(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i
    for i, j in zip(*np.nonzero(np.triu(near, 1))):
        parent[root(i)] = root(j)
    return np.bincount(np.bincount([root(i) for i in range(n)]), minlength=n + 1)


@pytest.mark.parametrize("seed", [9, 11])  # 11: a pair joined only across the sheared images
def test_clusters_equal_a_brute_force_count(seed):
    s = sqwell.Simulation(cells=3, seed=seed, e=0.9)
    s.run(17)  # D = gammadot L t mod L = 0.7 L (t = 20 would give 0)
    f, c = s.info, s.clusters()
    hist = _components(s.positions, f.L, f.shift, 1.5)
    hist[0] = 0
    assert f.shift != 0 and c.n_clusters < 108  # the images and some clusters are exercised
    assert np.array_equal(c.size_hist, hist)


def _everything(s):
    return (s.positions, s.velocities, s.info, s.energy, s.window())


def _bits(x):
    """x's value as bytes: arrays and every field of a result (NaN == NaN)."""
    import dataclasses
    if dataclasses.is_dataclass(x):
        return b"".join(_bits(getattr(x, f.name)) for f in dataclasses.fields(x))
    return np.asarray(x).tobytes()


@pytest.mark.parametrize("kw", [dict(), dict(eps=0, boundary="walls"),
                                dict(boundary="periodic", gammadot=0, e=1, T0=1)])
def test_checkpoint_restore_continues_bitwise(tmp_path, kw):
    # 0-2, checkpoint, 2-5 against a restore continued 2-5: every bit of
    # the state, counters, energy sums and window; the parameters kept
    args = dict(cells=3, phi=0.05, seed=7, **kw)
    a = sqwell.Simulation(**args)
    a.run(2)
    a.reset_window()
    a.run(0.5)
    path = tmp_path / "sim.ck"
    a.checkpoint(path)
    b = sqwell.Simulation.restore(str(path))
    for x, y in zip(_everything(a), _everything(b)):
        assert _bits(x) == _bits(y)
    a.run(2.5)
    b.run(2.5)
    pa, va, ia, ea, wa = _everything(a)
    pb, vb, ib, eb, wb = _everything(b)
    assert ia.t == 5 and sum(int(k) for k in ib.events) > 1000
    assert pa.tobytes() == pb.tobytes() and va.tobytes() == vb.tobytes()
    assert _bits(ia) == _bits(ib) and _bits(ea) == _bits(eb) and _bits(wa) == _bits(wb)
    # a restored simulation samples with the checkpoint's parameters
    assert a.sample(6).T == b.sample(6).T
    # and a third simulation that never checkpointed agrees: writing does not perturb
    c = sqwell.Simulation(**args)
    c.run(2)
    c.reset_window()
    c.run(0.5)
    c.run(2.5)
    assert c.positions.tobytes() == pa.tobytes()


def test_checkpoint_bad_files_refused(tmp_path):
    bad = tmp_path / "bad.ck"
    bad.write_bytes(b"not a checkpoint at all")
    with pytest.raises(sqwell.InvalidArgument, match="bad.ck' is refused: not a checkpoint"):
        sqwell.Simulation.restore(bad)
    s = sqwell.Simulation(cells=3, phi=0.05)
    good = tmp_path / "good.ck"
    s.checkpoint(good)
    data = bytearray(good.read_bytes())
    bad.write_bytes(data[: len(data) - 10])
    with pytest.raises(sqwell.InvalidArgument, match="truncated"):
        sqwell.Simulation.restore(bad)
    data[len(data) // 2] ^= 4
    bad.write_bytes(data)
    with pytest.raises(sqwell.InvalidArgument, match="bad.ck' is refused"):
        sqwell.Simulation.restore(bad)
    with pytest.raises(sqwell.InvalidArgument, match="cannot open"):
        sqwell.Simulation.restore(tmp_path / "none.ck")
    # a failed write names the file and leaves the old one whole
    old = good.read_bytes()
    with pytest.raises(sqwell.InvalidArgument, match="no/such.ck"):
        s.checkpoint(tmp_path / "no" / "such.ck")
    assert good.read_bytes() == old
    with pytest.raises(TypeError):
        s.checkpoint(3.5)
    with pytest.raises(sqwell.InvalidArgument):
        s.checkpoint("")
