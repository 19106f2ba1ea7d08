# SPDX-License-Identifier: GPL-3.0-or-later
"""Simulation: the Pythonic face of sqw_md (sqwell_md.h) and sqw_clusters.

Every number is the C library's; the only loop in Python is series(), one
C advance per sample, as `sqwell md --sample dt` does (cli/md.c)."""

import dataclasses
import math
import re
import threading

from . import _api as a
from ._errors import InvalidArgument, from_status
from ._handle import CHandle
from ._model import _choice, _real
from ._types import np

# events allowed per C advance: far above any physical run (the CLI's
# MD_EVENTS_PER_SAMPLE), so only a runaway stops there
EVENTS_PER_RUN = 4000000000

# the columns of series(), those of `sqwell md` "series" rows
SERIES_FIELDS = ("t", "T", "Pxy", "dP", "eta", "Pk_ratio", "M2", "clusters", "inside",
                 "events")


@dataclasses.dataclass(frozen=True, eq=False)
class Clusters:
    """The result of Simulation.clusters(): the C sqw_cluster_stats fields
    (n, n_clusters, largest, M2) and size_hist, a numpy uint64 array of
    n + 1 entries, size_hist[k] = the number of clusters of size k."""
    n: int
    n_clusters: int
    largest: int
    M2: float
    size_hist: object


def _nan(x):
    """The dataclasses hold None for a C NaN; numpy columns hold NaN."""
    return math.nan if x is None else x


def _int(name, x):
    if isinstance(x, bool) or not isinstance(x, (int, np.integer)):
        raise TypeError("%s must be an integer, not %s" % (name, type(x).__name__))
    return int(x)


class Simulation(CHandle):
    """An event-driven MD simulation (sqw_md) at t = 0.

    Simulation(e=0.99, lambda_=1.5, phi=0.01, gammadot=0.1, cells=7,
    boundary="lees-edwards", T0=None, seed=1, eps=1, wall="bounce-back",
    cell_width=1, collapse_hits=1e4, collapse_time=1): the fields of
    sqw_md_params (sqwell_md.h documents each; `lambda_` is `lambda`),
    N = 4 cells^3 particles; boundary "lees-edwards", "walls" or
    "periodic"; T0=None is the Bagnold temperature of gammadot.

    A context manager and freed by the garbage collector.  Distinct
    simulations may run in distinct threads at once (cffi releases the
    GIL); calls on one simulation are serialised by a lock.
    """
    _what = "simulation"

    def __init__(self, e=0.99, lambda_=1.5, phi=0.01, gammadot=0.1, cells=7,
                 boundary="lees-edwards", T0=None, seed=1, eps=1, wall="bounce-back",
                 cell_width=1, collapse_hits=1e4, collapse_time=1):
        if "sqw_md_new" not in a.md_functions:
            raise ImportError("sqwell: the declarations %s have no sqwell_md.h" % a.decls_path)
        p = a.ffi.new("sqw_md_params *")
        a.lib.sqw_md_params_default(p)
        p.cells = _int("cells", cells)
        p.e, p.phi, p.eps = _real("e", e), _real("phi", phi), _real("eps", eps)
        setattr(p, "lambda", _real("lambda_", lambda_))
        p.gammadot = _real("gammadot", gammadot)
        p.T0 = math.nan if T0 is None else _real("T0", T0)
        p.boundary = _choice("boundary", boundary, a.types.enums["sqw_md_boundary"])
        p.wall = _choice("wall", wall, a.types.enums["sqw_md_wall"])
        seed = _int("seed", seed)
        if not 0 <= seed < 2 ** 64:
            raise InvalidArgument("seed = %d is out of range: need 0 <= seed < 2^64" % seed)
        p.seed = seed
        p.cell_width = _real("cell_width", cell_width)
        p.collapse_hits = _real("collapse_hits", collapse_hits)
        p.collapse_time = _real("collapse_time", collapse_time)
        out = a.ffi.new("sqw_md **")
        err = a.ffi.new("sqw_error *")
        st = a.lib.sqw_md_new(p, out, err)
        if st:
            raise from_status(st, re.sub(r"\blambda\b", "lambda_", a.message(st, err)))
        self._h = a.ffi.gc(out[0], a.lib.sqw_md_free)
        self._lambda = getattr(p, "lambda")
        self._walls = p.boundary == a.lib.SQW_MD_WALLS
        self._lock = threading.Lock()
        self._n = self.info.n


    def _check(self, st, err):
        if st:
            raise from_status(st, a.message(st, err))

    def _get(self, fn, ctype):
        """fn(md, out, err) -> the dataclass of *out."""
        out = a.ffi.new(ctype + " *")
        err = a.ffi.new("sqw_error *")
        with self._lock:
            self._check(fn(self._ptr(), out, err), err)
        return a.types.convert(out[0], a.ffi.typeof(ctype))

    # ---- running --------------------------------------------------------

    def _advance(self, t_end, max_events):
        err = a.ffi.new("sqw_error *")
        with self._lock:
            self._check(a.lib.sqw_md_advance(self._ptr(), t_end, max_events, err), err)

    def run(self, time, max_events=EVENTS_PER_RUN):
        """Runs for `time` (RELATIVE: from the clock t to t + time exactly)
        and returns the new clock.  RangeError if max_events ran out first;
        ConvergenceError on inelastic collapse (the state is then unusable)."""
        time = _real("time", time)
        if not (time >= 0 and math.isfinite(time)):
            raise InvalidArgument("time = %r is out of range: need 0 <= time < inf" % time)
        return self.run_until(self.info.t + time, max_events)

    def run_until(self, t_end, max_events=EVENTS_PER_RUN):
        """Runs to the ABSOLUTE time t_end (>= the clock); returns the clock."""
        self._advance(_real("t_end", t_end), _int("max_events", max_events))
        return self.info.t

    def advance_events(self, n):
        """Executes n calendar events (the C engine counts invalidated
        predictions, info.events[MdEventKind.STALE], among them); returns
        the clock, the time of the last one."""
        n = _int("n", n)
        if n < 0:
            raise InvalidArgument("n = %d is out of range: need n >= 0" % n)
        self._advance(math.inf, n)
        return self.info.t

    # ---- state ----------------------------------------------------------

    def _state(self, which):
        buf = np.empty((self._n, 3), np.float64)
        ptr = a.ffi.from_buffer("double[]", buf)
        err = a.ffi.new("sqw_error *")
        args = (ptr, a.ffi.NULL) if which == "pos" else (a.ffi.NULL, ptr)
        with self._lock:
            self._check(a.lib.sqw_md_get_state(self._ptr(), *args, err), err)
        return buf

    @property
    def positions(self):
        """A copy (N x 3 float64) of the positions: x, z in [0, L), y in [-L/2, L/2)."""
        return self._state("pos")

    @property
    def velocities(self):
        """A copy (N x 3 float64) of the lab velocities (peculiar V = v - gammadot y e_x)."""
        return self._state("vel")

    @property
    def info(self):
        """MdInfo (sqw_md_info): n, L, t, shift, gammadot, T0, ..., events."""
        return self._get(a.lib.sqw_md_get_info, "sqw_md_info")

    @property
    def energy(self):
        """MdEnergy (sqw_md_energy): K, U, P, dissipated, work, wall_work,
        with K + U - (K0 + U0) = -work - dissipated + wall_work."""
        return self._get(a.lib.sqw_md_get_energy, "sqw_md_energy")

    def window(self):
        """MdWindow (sqw_md_window): time-weighted averages from the last
        reset_window() (or creation) to the clock; InvalidArgument if empty."""
        return self._get(a.lib.sqw_md_get_window, "sqw_md_window")

    def reset_window(self):
        """Starts a new averaging window at the clock."""
        with self._lock:
            a.lib.sqw_md_window_reset(self._ptr())

    def clusters(self, cutoff=None):
        """Clusters of the current positions (sqw_clusters, pairs closer
        than cutoff, default lambda as `sqwell md`), the box from info."""
        cutoff = self._lambda if cutoff is None else _real("cutoff", cutoff)
        f = self.info
        pos = self.positions
        box = a.ffi.new("sqw_cluster_box *", {"L": [f.L] * 3, "shift": f.shift,
                                              "periodic_y": 0 if self._walls else 1})
        hist = np.zeros(self._n + 1, np.uint64)
        if a.ffi.sizeof("size_t") != 8:
            raise RuntimeError("sqwell: size_t is not 64 bits")
        out = a.ffi.new("sqw_cluster_stats *")
        err = a.ffi.new("sqw_error *")
        self._check(a.lib.sqw_clusters(a.ffi.from_buffer("double[]", pos), self._n, box,
                                       cutoff, a.ffi.NULL,
                                       a.ffi.from_buffer("size_t[]", hist), out, err), err)
        return Clusters(out.n, out.n_clusters, out.largest, out.M2, hist)

    def series(self, t_end, dt):
        """Samples to the ABSOLUTE time t_end every dt, as `sqwell md
        --time t_end --sample dt` from a fresh simulation: the window is
        reset now, each sample ends at t + k dt (the last at t_end), and
        holds that window's averages and the clusters at its end.  Returns
        a numpy structured array with the fields SERIES_FIELDS (Pxy per
        particle density, as the CLI prints it; eta NaN at gammadot = 0)."""
        t_end, dt = _real("t_end", t_end), _real("dt", dt)
        t0 = self.info.t
        if not (math.isfinite(t_end) and t_end > t0):
            raise InvalidArgument("t_end = %r is out of range: need t < t_end < inf (t = %r)"
                                  % (t_end, t0))
        if not (dt > 0 and dt <= t_end - t0):
            raise InvalidArgument("dt = %r is out of range: need 0 < dt <= t_end - t" % dt)
        nsamp = int(math.ceil((t_end - t0) / dt - 1e-9))
        out = np.zeros(nsamp, [(f, np.float64) for f in SERIES_FIELDS])
        self.reset_window()
        for k in range(1, nsamp + 1):
            t = t_end if k == nsamp else t0 + k * dt
            self._advance(t, EVENTS_PER_RUN)
            w = self.window()
            self.reset_window()
            c = self.clusters()
            f = self.info
            nd = f.n / (f.L * f.L * f.L)
            row = out[k - 1]
            row["t"], row["T"], row["Pxy"], row["dP"] = t, _nan(w.T), w.P[3] / nd, _nan(w.dT)
            row["eta"], row["Pk_ratio"] = _nan(w.eta), _nan(w.Pk_ratio)
            row["M2"], row["clusters"], row["inside"] = _nan(c.M2), c.n_clusters, _nan(w.inside)
            row["events"] = int(w.events[:a.lib.SQW_MD_EV_STALE].sum())
        return out

    def __repr__(self):
        if self._h is None:
            return "<sqwell.Simulation (closed)>"
        f = self.info
        return "<sqwell.Simulation n=%d L=%.6g t=%.6g>" % (f.n, f.L, f.t)
