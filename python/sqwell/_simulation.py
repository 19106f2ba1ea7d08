# SPDX-License-Identifier: GPL-3.0-or-later
"""Simulation: the Pythonic face of sqw_md (sqwell_md.h) and sqw_clusters.

Every number is the C library's; the only loop in Python is series(), one
C advance per sample, as `sqwell md --sample dt` does (cli/md.c)."""

import contextlib
import dataclasses
import math
import threading

from . import _api as a
from . import _args, _md
from ._errors import InvalidArgument, RangeError, from_status
from ._handle import CHandle
from ._types import np

# events per C call of a run: about 0.1 s at the engine's 1 to 1.5 million
# events a second (docs/md.md), so that Ctrl-C and close() are seen within
# that (docs/python.md, "Interrupting a run")
CHUNK_EVENTS = 100000
# a run's default budget: none (a runaway is stopped by Ctrl-C)
NO_BUDGET = 2 ** 64 - 1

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


class Simulation(CHandle):
    """An event-driven MD simulation (sqw_md) at t = 0.

    Simulation(e=None, lambda_=None, phi=None, gammadot=None, cells=None,
    boundary=None, T0=None, seed=None, eps=None, wall=None,
    cell_width=None, collapse_hits=None, collapse_time=None): the fields
    of sqw_md_params (sqwell_md.h documents each, with its default;
    `lambda_` is `lambda`), N = 4 cells^3 particles; boundary
    "lees-edwards", "walls" or "periodic"; None (each default) is the
    library's default (sqw_md_params_default; T0: the Bagnold temperature
    of gammadot).

    A context manager and freed by the garbage collector.  Distinct
    simulations may run in distinct threads at once (cffi releases the
    GIL); calls on one simulation are serialised by its lock.  A run goes
    in chunks of at most CHUNK_EVENTS events: between two, Ctrl-C raises
    KeyboardInterrupt and leaves the simulation at that chunk's end (a
    consistent state: info.t says where, and run_until goes on from
    there), and a close() from another thread stops the run with
    InvalidArgument (close() itself never waits).  copy and pickle raise
    TypeError: the engine has no copy of its state.
    """
    _what = "simulation"

    def __init__(self, e=None, lambda_=None, phi=None, gammadot=None, cells=None,
                 boundary=None, T0=None, seed=None, eps=None, wall=None,
                 cell_width=None, collapse_hits=None, collapse_time=None):
        if "sqw_md_new" not in a.md_functions:
            raise ImportError("sqwell: the declarations %s have no sqwell_md.h" % a.decls_path)
        p = _md.md_params(e=e, lambda_=lambda_, phi=phi, gammadot=gammadot, cells=cells,
                          boundary=boundary, T0=T0, seed=seed, eps=eps, wall=wall,
                          cell_width=cell_width, collapse_hits=collapse_hits,
                          collapse_time=collapse_time)
        out = a.ffi.new("sqw_md **")
        err = a.ffi.new("sqw_error *")
        st = a.lib.sqw_md_new(p, out, err)
        if st:
            raise from_status(st, _args.as_user(a.message(st, err)))
        self._lock = threading.RLock()
        self._own(out[0], a.lib.sqw_md_free)
        self._p = p  # the parameters md was made from (the sampling calls need them)
        self._lambda = getattr(p, "lambda")
        self._walls = p.boundary == a.lib.SQW_MD_WALLS
        self._n = self.info.n

    def _check(self, st, err):
        if st:
            raise from_status(st, a.message(st, err))

    @contextlib.contextmanager
    def _call(self):
        """The pointer, this simulation's lock held: one call at a time."""
        self._check_open()
        with self._lock, self._use() as md:
            yield md

    def _get(self, fn, ctype):
        """fn(md, out, err) -> the dataclass of *out."""
        out = a.ffi.new(ctype + " *")
        err = a.ffi.new("sqw_error *")
        with self._call() as md:
            self._check(fn(md, out, err), err)
        return a.types.convert(out[0], a.ffi.typeof(ctype))

    # ---- running --------------------------------------------------------

    def _advance(self, t_end, max_events):
        """sqw_md_advance(t_end, max_events) in chunks of CHUNK_EVENTS
        (signals and close() are seen between two).  The dynamics is that
        of one call, bit for bit; the running sums are recomputed after
        each chunk (sqw_md_advance does), so window averages may differ
        from one call's in the last digits."""
        err = a.ffi.new("sqw_error *")
        left = max_events
        with self._call() as md:
            while True:
                budget = min(CHUNK_EVENTS, left)
                st = a.lib.sqw_md_advance(md, t_end, budget, err)
                if st == a.lib.SQW_OK and (not math.isinf(t_end) or budget == left):
                    return
                if st not in (a.lib.SQW_OK, a.lib.SQW_ERANGE):
                    self._check(st, err)
                left -= budget  # the chunk ran its whole budget
                if left == 0:
                    t = self._clock(md)
                    raise RangeError("max_events = %d ran out at t = %.17g before t_end = %.17g"
                                     % (max_events, t, t_end), a.lib.SQW_ERANGE)
                if self._closed:
                    raise InvalidArgument("simulation was closed during the run, at t = %.17g"
                                          % self._clock(md))

    @staticmethod
    def _clock(md):
        f = a.ffi.new("sqw_md_info *")
        a.lib.sqw_md_get_info(md, f, a.ffi.NULL)
        return f.t

    def _budget(self, max_events):
        return NO_BUDGET if max_events is None else _args.c_size("max_events", max_events)

    def run(self, time, max_events=None):
        """Runs for `time` (RELATIVE: from the clock t to t + time exactly)
        and returns the new clock.  max_events: a budget of events (None:
        none), RangeError where it runs out first; ConvergenceError on
        inelastic collapse (the state is then unusable)."""
        time = _args.real("time", time)
        if not (time >= 0 and math.isfinite(time)):
            raise InvalidArgument("time = %r is out of range: need 0 <= time < inf" % time)
        max_events = self._budget(max_events)
        with self._lock:
            return self._run_until(self.info.t + time, max_events)

    def run_until(self, t_end, max_events=None):
        """Runs to the ABSOLUTE time t_end (>= the clock); returns the clock."""
        t_end = _args.real("t_end", t_end)
        if not (t_end < math.inf):
            raise InvalidArgument("t_end = %r is out of range: need the clock <= t_end < inf"
                                  % t_end)
        return self._run_until(t_end, self._budget(max_events))

    def _run_until(self, t_end, max_events):
        with self._lock:
            self._advance(t_end, max_events)
            return self.info.t

    def advance_events(self, n):
        """Executes n calendar events (the C engine counts invalidated
        predictions, info.events[MdEventKind.STALE], among them); returns
        the clock, the time of the last one."""
        n = _args.c_size("n", n)
        with self._lock:
            if n:
                self._advance(math.inf, n)
            return self.info.t

    # ---- state ----------------------------------------------------------

    def _state(self, which):
        buf = np.empty((self._n, 3), np.float64)
        ptr = a.ffi.from_buffer("double[]", buf)
        err = a.ffi.new("sqw_error *")
        args = (ptr, a.ffi.NULL) if which == "pos" else (a.ffi.NULL, ptr)
        with self._call() as md:
            self._check(a.lib.sqw_md_get_state(md, *args, err), err)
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
        with self._call() as md:
            a.lib.sqw_md_window_reset(md)

    def clusters(self, cutoff=None):
        """Clusters of the current positions (sqw_clusters, pairs closer
        than cutoff, default lambda as `sqwell md`), the box from info."""
        cutoff = self._lambda if cutoff is None else _args.real("cutoff", cutoff)
        with self._lock:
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
        t_end, dt = _args.real("t_end", t_end), _args.real("dt", dt)
        with self._lock:
            return self._series(t_end, dt)

    def _series(self, t_end, dt):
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
            self._advance(t, NO_BUDGET)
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
        if self.closed:
            return "<sqwell.Simulation (closed)>"
        f = self.info
        return "<sqwell.Simulation n=%d L=%.6g t=%.6g>" % (f.n, f.L, f.t)
