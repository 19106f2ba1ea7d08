# SPDX-License-Identifier: GPL-3.0-or-later
"""Simulation: the Pythonic face of sqw_md (sqwell_md.h) and sqw_cluster_find.

Every number is the C library's; the one loop in Python is series(), one
sqw_md_sample_next per sample as sqw_md_run and `sqwell md --sample dt`
do.  Every C call that advances the simulation is interruptible: its
progress hook (sqw_md_progress_set) is Python code that runs every
SQW_MD_PROGRESS_EVENTS events, so Ctrl-C and close() stop the call there."""

import contextlib
import dataclasses
import math
import os
import threading
import weakref

from . import _api as a
from . import _args, _md
from ._errors import InvalidArgument, RangeError, from_status
from ._handle import CHandle
from ._types import np

# a run's default budget: none (a runaway is stopped by Ctrl-C)
NO_BUDGET = 2 ** 64 - 1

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


def _path(name, x):
    """A file name (str, bytes or os.PathLike) as the C char * it names."""
    try:
        b = os.fsencode(x)
    except UnicodeError as exc:  # a str no file system encoding holds ('\ud800')
        raise InvalidArgument("%s = %s is not a file name: %s"
                              % (name, _args._short(x), exc)) from None
    except MemoryError:
        raise
    except Exception as exc:  # no path, or an __fspath__ that fails
        raise TypeError("%s must be a file name, not %s%s" % (
            name, type(x).__name__, "" if isinstance(exc, TypeError) else
            ": os.fspath(%s) raised %s: %s" % (name, type(exc).__name__,
                                                _args._text(exc)))) from exc
    if not b or b"\0" in b:
        raise InvalidArgument("%s = %r is not a file name" % (name, x))
    return a.ffi.new("char[]", b)


def _flag(name, x):
    if not isinstance(x, (bool, np.bool_)):
        raise TypeError("%s must be True or False, not %s" % (name, type(x).__name__))
    return int(bool(x))


def sample_count(t0, t_end, dt):
    """The number of samples of series(t_end, dt) from the clock t0 (the
    last at t_end), as sqw_md_run counts them (ceil((t_end - t0) / dt - 1e-9)),
    2**62 at most."""
    ratio = (t_end - t0) / dt
    nsamp = int(math.ceil(ratio - 1e-9)) if ratio < 2 ** 62 else 2 ** 62
    # t_end - t rounds (by up to the spacing of doubles at t): a
    # sample t + k dt that lands on t_end is the last one, not one
    # before it (t = 2, t_end = t + 1e-6, dt = 1e-7: 10 samples, not 11)
    if nsamp > 1 and t0 + (nsamp - 1) * dt >= t_end:
        nsamp -= 1
    return nsamp


def min_dt(t0, t_end, most):
    """A dt near (t_end - t0) / most (the double at or above it) that
    gives at most `most` samples: the bound told to a dt too small."""
    dt = (t_end - t0) / most
    while sample_count(t0, t_end, dt) > most:
        dt = math.nextafter(dt, math.inf)
    return dt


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
    GIL); calls on one simulation are serialised by its lock.  Every
    call that advances it (run, run_until, advance_events, sample,
    series) is stopped within SQW_MD_PROGRESS_EVENTS events (about 0.05 s)
    by Ctrl-C, which raises KeyboardInterrupt and leaves the simulation
    at an event (a consistent state: info.t says where, and run_until
    goes on from there along the trajectory it would have taken), and by
    a close() from another thread, which raises InvalidArgument (close()
    itself never waits).  copy and pickle raise
    TypeError: the engine has no copy of its state.
    """
    _what = "simulation"
    # a half-made object (Simulation.__new__ alone) has no lock of its own
    # and nothing to guard: its calls go on to _use(), which says it is
    # closed (an AttributeError '_lock' escaped before)
    _lock = contextlib.nullcontext()

    def __init__(self, e=None, lambda_=None, phi=None, gammadot=None, cells=None,
                 boundary=None, T0=None, seed=None, eps=None, wall=None,
                 cell_width=None, collapse_hits=None, collapse_time=None):
        self._fresh()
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
            raise from_status(st, _args.as_user(a.message(st, err), a.ffi.string(err.param)))
        self._lock = threading.RLock()
        self._own(out[0], a.lib.sqw_md_free)
        self._p = p  # the parameters md was made from (the sampling calls need them)
        self._arm(out[0])
        self._n = self.info.n

    @classmethod
    def restore(cls, path):
        """A simulation from a checkpoint written by checkpoint() (or by
        `sqwell md --checkpoint`; sqw_md_checkpoint_read): running it
        gives bitwise the events, state and sums the written simulation
        would have given.  Its parameters are the checkpoint's (the T0
        used, resolved).  A foreign, truncated, corrupt, other-version or
        other-layout file raises InvalidArgument naming the file."""
        if "sqw_md_checkpoint_read" not in a.md_functions:
            raise ImportError("sqwell: the declarations %s have no checkpoints" % a.decls_path)
        cpath = _path("path", path)
        out = a.ffi.new("sqw_md **")
        err = a.ffi.new("sqw_error *")
        st = a.lib.sqw_md_checkpoint_read(cpath, out, err)
        if st:
            raise from_status(st, a.message(st, err))
        self = cls.__new__(cls)
        self._lock = threading.RLock()
        self._own(out[0], a.lib.sqw_md_free)
        self._arm(out[0])
        p = a.ffi.new("sqw_md_params *")
        a.lib.sqw_md_params_get(out[0], p, a.ffi.NULL)
        self._p = p
        self._n = self.info.n
        return self

    def checkpoint(self, path):
        """Writes the whole state of the simulation to path
        (sqw_md_checkpoint_write: versioned, checksummed, written under a
        temporary name in path's folder and renamed, so an old file at path
        stays whole if the write fails); Simulation.restore(path) continues
        it bitwise.  The simulation is not changed."""
        cpath = _path("path", path)
        err = a.ffi.new("sqw_error *")
        with self._call() as md:
            self._check(a.lib.sqw_md_checkpoint_write(md, a.ffi.NULL, a.ffi.NULL, 0, cpath, err),
                        err)

    def _arm(self, md):
        """The progress hook: it stops a call once this simulation is
        closed (a weak reference: the hook does not keep it alive)."""
        me = weakref.ref(self)

        def closed():
            s = me()
            return s is None or s._closed
        self._progress = _md.Progress(closed)
        self._progress.arm(md)

    def _check(self, st, err):
        if st:
            raise from_status(st, a.message(st, err))

    def _hooked(self, md, st, err):
        """After a C call that advances md: what its progress hook caught
        (Ctrl-C) is raised, a stop by close() is InvalidArgument, any
        other failure its status."""
        stopped = self._progress.stopped
        self._progress.reset()
        self._progress.take()
        if st and stopped:
            raise InvalidArgument("simulation was closed during the run, at t = %.17g"
                                  % self._clock(md))
        self._check(st, err)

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
        """sqw_md_advance(t_end, max_events), one C call (its progress hook
        sees Ctrl-C and close())."""
        err = a.ffi.new("sqw_error *")
        with self._call() as md:
            st = a.lib.sqw_md_advance(md, t_end, max_events, err)
            if st == a.lib.SQW_ERANGE and not self._progress.stopped:
                self._progress.reset()
                self._progress.take()
                raise RangeError("max_events = %d ran out at t = %.17g before t_end = %.17g"
                                 % (max_events, self._clock(md), t_end), a.lib.SQW_ERANGE)
            self._hooked(md, st, err)

    @staticmethod
    def _clock(md):
        f = a.ffi.new("sqw_md_info *")
        a.lib.sqw_md_info_get(md, f, a.ffi.NULL)
        return f.t

    def _budget(self, max_events):
        return NO_BUDGET if max_events is None else _args.c_size("max_events", max_events,
                                                                  reserved="no budget")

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
            self._check(a.lib.sqw_md_state_get(md, *args, err), err)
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
        return self._get(a.lib.sqw_md_info_get, "sqw_md_info")

    @property
    def energy(self):
        """MdEnergy (sqw_md_energy): K, U, P, dissipated, work, wall_work,
        with K + U - (K0 + U0) = -work - dissipated + wall_work."""
        return self._get(a.lib.sqw_md_energy_get, "sqw_md_energy")

    def window(self):
        """MdWindow (sqw_md_window): time-weighted averages from the last
        reset_window() (or creation) to the clock; InvalidArgument if empty."""
        return self._get(a.lib.sqw_md_window_get, "sqw_md_window")

    def reset_window(self):
        """Starts a new averaging window at the clock."""
        with self._call() as md:
            a.lib.sqw_md_window_reset(md)

    def clusters(self, cutoff=None):
        """Clusters of the state now (sqw_md_cluster_find: the simulation's
        box, shift and boundary; pairs closer than cutoff, None: the
        library's default, lambda, the paper's criterion)."""
        if cutoff is None:
            c = 0.0  # sqw_md_cluster_find: cutoff <= 0 is its default
        else:
            c = _args.real("cutoff", cutoff)
            if not c > 0:
                raise InvalidArgument("cutoff = %r is out of range: need cutoff > 0 "
                                      "(None: lambda)" % c)
        hist = np.zeros(self._n + 1, np.uint64)
        if a.ffi.sizeof("size_t") != 8:
            raise RuntimeError("sqwell: size_t is not 64 bits")
        out = a.ffi.new("sqw_cluster_stats *")
        err = a.ffi.new("sqw_error *")
        with self._call() as md:
            self._check(a.lib.sqw_md_cluster_find(md, self._p, c, a.ffi.from_buffer("size_t[]", hist),
                                              out, err), err)
        return Clusters(out.n, out.n_clusters, out.largest, out.M2, hist)

    def sample(self, t_end, clusters=True):
        """One sample (sqw_md_sample_next): runs to the ABSOLUTE time
        t_end (> the clock), reads the window since the last reset (or
        sample), resets it, and with clusters takes M2 and n_clusters of
        the state at t_end.  Returns MdSample (sqw_md_sample's fields;
        those that do not exist in this run are None)."""
        t_end = _args.real("t_end", t_end)
        clusters = _flag("clusters", clusters)
        out = a.ffi.new("sqw_md_sample *")
        with self._lock:
            t = self.info.t
            if not (t < t_end < math.inf):
                raise InvalidArgument("t_end = %r is out of range: need t < t_end < inf (t = %r)"
                                      % (t_end, t))
            self._sample_into(t_end, clusters, out)
        return a.types.convert(out[0], a.ffi.typeof("sqw_md_sample"))

    def _sample_into(self, t_end, clusters, out):
        """sqw_md_sample_next into out (an sqw_md_sample *): one C call, as
        sqw_md_run's, bitwise."""
        err = a.ffi.new("sqw_error *")
        with self._call() as md:
            st = a.lib.sqw_md_sample_next(md, self._p, t_end, clusters, a.ffi.NULL, out, err)
            self._hooked(md, st, err)

    def series(self, t_end, dt, clusters=True):
        """Samples to the ABSOLUTE time t_end every dt, as `sqwell md
        --time t_end --sample dt` (and sqw_md_run) from a fresh
        simulation: the window is reset now, sample k ends at t + k dt
        (the last at t_end), each one sqw_md_sample_next.  Returns a numpy
        structured array with the fields of sqw_md_sample (NaN where a
        quantity does not exist: the viscosities at gammadot = 0, M2 and
        n_clusters without clusters).  Ctrl-C and close() stop it within
        SQW_MD_PROGRESS_EVENTS events, also within a sample.  A dt too
        small for the clock (far from 0, t + k dt rounds to the sample
        before it) raises InvalidArgument naming dt before anything runs;
        a sample that lands on t_end by rounding is the last one."""
        t_end, dt = _args.real("t_end", t_end), _args.real("dt", dt)
        clusters = _flag("clusters", clusters)
        with self._lock:
            t0 = self.info.t
            if not (math.isfinite(t_end) and t_end > t0):
                raise InvalidArgument("t_end = %r is out of range: need t < t_end < inf (t = %r)"
                                      % (t_end, t0))
            if not (dt > 0 and dt <= t_end - t0):
                raise InvalidArgument("dt = %r is out of range: need 0 < dt <= t_end - t" % dt)
            nsamp = sample_count(t0, t_end, dt)
            most = a.constants["SQW_MD_MAX_SAMPLES"]
            if nsamp > most:
                # the range of dt the user can give, not the C constant
                raise InvalidArgument(
                    "dt = %r is out of range: need dt >= (t_end - t) / %d = %r (at most %d "
                    "samples, sqwell.SQW_MD_MAX_SAMPLES; this dt gives %s)"
                    % (dt, most, min_dt(t0, t_end, most), most,
                       "%d" % nsamp if nsamp < 2 ** 62 else "2**62 or more"))
            # the sample times as the loop below makes them: each must be
            # after the one before (far from 0, t + dt can round to t)
            times = t0 + np.arange(1, nsamp, dtype=np.float64) * dt
            times = np.append(times, t_end)
            steps = np.diff(times, prepend=t0)
            if not np.all(steps > 0):
                k = int(np.argmin(steps > 0))
                raise InvalidArgument(
                    "dt = %r is out of range: at t = %r the sample times t + k dt do not "
                    "advance (sample %d ends at %r, no later than the one before: doubles "
                    "there are %r apart); need dt well above that spacing"
                    % (dt, t0, k + 1, float(times[k]), math.ulp(t_end)))
            cbuf = np.zeros(nsamp, a.types.dtype("sqw_md_sample"))
            rows = a.ffi.from_buffer("sqw_md_sample[]", cbuf, require_writable=True)
            self.reset_window()
            for k in range(nsamp):
                self._sample_into(float(times[k]), clusters, rows + k)
        return _md.samples_array(cbuf)

    def __repr__(self):
        if self.closed:
            return "<sqwell.Simulation (closed)>"
        f = self.info
        return "<sqwell.Simulation n=%d L=%.6g t=%.6g>" % (f.n, f.L, f.t)
