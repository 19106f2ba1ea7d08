# SPDX-License-Identifier: GPL-3.0-or-later
"""The sampling API of sqwell_md.h in Python: the parameters, one sample,
the run driver (sqw_md_run) and the seed ensemble (sqw_md_run per seed on
threads, then sqw_md_ensemble_eval: the numbers of sqw_md_ensemble_run).

Every number is the library's.  A run or an ensemble stops within
SQW_MD_PROGRESS_EVENTS events when Ctrl-C arrives (or, for the ensemble,
in every thread): the simulation's progress hook (or, at a sample, the
sample callback) returns a failing status and KeyboardInterrupt is raised
once the C calls have returned."""

import dataclasses
import threading

from . import _api as a
from . import _args
from ._errors import from_status
from ._types import np

# sqw_md_params fields: the Python names, each converted by name
_REALS = ("e", "lambda_", "phi", "eps", "gammadot", "T0", "cell_width", "collapse_hits",
          "collapse_time")


def md_params(cells=None, boundary=None, wall=None, seed=None, **reals):
    """A filled sqw_md_params: sqw_md_params_default, then each argument
    that is not None (the Simulation keywords)."""
    unknown = set(reals) - set(_REALS)
    if unknown:
        raise TypeError("unexpected keyword %s" % ", ".join(sorted(unknown)))
    p = a.ffi.new("sqw_md_params *")
    a.lib.sqw_md_params_default(p)
    _args.fill(p, "cells", cells, _args.c_int)
    for name in _REALS:
        _args.fill(p, name, reals.get(name), _args.real)
    _args.fill(p, "boundary", boundary, _args.choice, a.types.enums["sqw_md_boundary"])
    _args.fill(p, "wall", wall, _args.choice, a.types.enums["sqw_md_wall"])
    _args.fill(p, "seed", seed, _args.c_size)
    return p


def run_opts(time=None, sample=None, discard=None, clusters=None):
    """A checked sqw_md_run_opts: the library's defaults, then each
    argument that is not None."""
    o = a.ffi.new("sqw_md_run_opts *")
    a.lib.sqw_md_run_opts_default(o)
    _args.fill(o, "time", time, _args.real)
    _args.fill(o, "sample", sample, _args.real)
    _args.fill(o, "discard", discard, _args.real)
    if clusters is not None:
        if not isinstance(clusters, (bool, np.bool_)):
            raise TypeError("clusters must be True or False, not %s" % type(clusters).__name__)
        o.clusters = int(bool(clusters))
    err = a.ffi.new("sqw_error *")
    check(a.lib.sqw_md_run_opts_check(o, err), err)
    return o


def check(st, err):
    if st:
        raise from_status(st, _args.as_user(a.message(st, err), a.ffi.string(err.param)))


def field_names():
    """The names of the sqw_md_field indices, in order."""
    return tuple(a.ffi.string(a.lib.sqw_md_field_name(k)).decode()
                 for k in range(a.lib.SQW_MD_NFIELDS))


def samples_array(cbuf):
    """The public fields of C-layout sqw_md_sample rows (no reserved tail)."""
    out = np.empty(len(cbuf), a.types.result_dtype("sqw_md_sample"))
    for f in out.dtype.names:
        out[f] = cbuf[f]
    return out


def _stats_rows(cstats, shape):
    """SeriesStats fields of a C-layout array of sqw_series_stats, as a
    structured array of that shape (converged a bool)."""
    out = np.empty(shape, a.types.result_dtype("sqw_series_stats"))
    for f in out.dtype.names:
        out[f] = cstats[f].reshape(shape)
    return out


def _field_index(fields, name):
    """The index of field `name`; KeyError naming the fields otherwise (the
    tuple's ValueError "tuple.index(x): x not in tuple" said nothing)."""
    try:
        return fields.index(name)
    except ValueError:
        raise KeyError("no field %r: the fields are %s" % (name, ", ".join(fields))) from None


@dataclasses.dataclass(frozen=True, eq=False)
class MdRun:
    """The result of sqwell.md_run: `samples`, a structured array of every
    sample (the fields of sqw_md_sample); `stats`, a structured array of
    one SeriesStats row per field (`fields` names them, sqw_md_field
    order; a field that does not exist in the run has n = 0 and NaN);
    `discard` (samples left out), `dt` (the mean window, the unit of tau
    and n_needed), `walls` (eta over the bulk rate) and `info` (MdInfo at
    the end)."""
    fields: tuple
    samples: object
    stats: object
    discard: int
    dt: float
    walls: bool
    info: object

    def __getitem__(self, name):
        """The SeriesStats of one field: run["T"].mean (KeyError naming
        the fields for a name that is none of them)."""
        k = _field_index(self.fields, name)
        row = self.stats[k]
        return a.types.classes["sqw_series_stats"](**{f: row[f].item() for f in row.dtype.names})


class Progress:
    """A progress hook (sqw_md_progress_fn, called by the C engine every
    SQW_MD_PROGRESS_EVENTS events of a call) that stops the call once
    should_stop() is true or Python raises in it (Ctrl-C arrives while
    Python code runs, and the hook is Python code): the exception is kept
    and take() raises it once the C call has returned.  One per
    simulation, kept alive as long as the simulation can call it."""

    def __init__(self, should_stop):
        self.should_stop = should_stop
        self.raised = None
        self.stopped = False  # the last call ended by this hook
        self.cb = a.ffi.callback("sqw_md_progress_fn", self._on, error=a.lib.SQW_EINVAL,
                                 onerror=self._on_error)

    def _on_error(self, exc_type, exc, tb):
        """An exception cffi caught outside _on's try (Ctrl-C on its first
        instruction): the call stops (the error value) and it is raised
        afterwards."""
        self.raised = exc
        self.stopped = True

    def _on(self, ctx, md):
        try:
            if self.should_stop():
                self.stopped = True
                return a.lib.SQW_EINVAL
            return 0
        except BaseException as exc:
            self.raised = exc
            self.stopped = True
            return a.lib.SQW_EINVAL

    def arm(self, md):
        """Installs the hook on md (a sqw_md *)."""
        a.lib.sqw_md_progress_set(md, self.cb, a.ffi.NULL, a.ffi.NULL)

    def reset(self):
        self.stopped = False

    def take(self):
        """Raises what the hook caught during the last call, if anything."""
        exc, self.raised = self.raised, None
        if exc is not None:
            raise exc


class _Stop:
    """Sample callbacks that store each sample and stop every run once
    `stop` is set (between samples, and within one by the progress hook);
    one per run, kept alive until the run returns."""

    def __init__(self, nsamp, stop):
        self.buf = np.zeros(nsamp, a.types.dtype("sqw_md_sample"))
        self.ptr = a.ffi.from_buffer("sqw_md_sample[]", self.buf, require_writable=True)
        self.stop = stop
        self.raised = None
        self.stopped = False  # this run ended by the stop, not by the library
        self.cb = a.ffi.callback("sqw_md_sample_fn", self._on_sample, error=a.lib.SQW_EINVAL,
                                 onerror=self._on_error)
        self.progress = Progress(self._should_stop)

    def _should_stop(self):
        return self.stop.is_set()

    def _on_error(self, exc_type, exc, tb):
        """An exception cffi caught outside _on_sample's try (Ctrl-C on its
        first instruction): stop the run and raise it afterwards."""
        self.raised = exc
        self.stopped = True
        self.stop.set()

    def _on_sample(self, ctx, md, s, k):
        try:
            if k < len(self.buf):
                a.ffi.memmove(self.ptr + k, s, a.ffi.sizeof("sqw_md_sample"))
            if self.stop.is_set():
                self.stopped = True
                return a.lib.SQW_EINVAL
            return 0
        except BaseException as exc:  # Ctrl-C in this callback: stop the run
            self.raised = exc
            self.stopped = True
            self.stop.set()
            return a.lib.SQW_EINVAL

    def collect(self):
        """After the run: what the progress hook caught counts as this
        run's (and stops the others)."""
        if self.progress.raised is not None and self.raised is None:
            self.raised = self.progress.raised
            self.progress.raised = None
            self.stop.set()
        if self.progress.stopped:
            self.stopped = True


def _run_one(p, o, stop):
    """sqw_md_run (as sqw_md_run_from on a fresh simulation, the same run
    bitwise) with the stopping callback and progress hook: (status, err,
    result, callback)."""
    cb = _Stop(a.lib.sqw_md_run_samples(o), stop)
    res = a.ffi.new("sqw_md_result *")
    err = a.ffi.new("sqw_error *")
    md = a.ffi.new("sqw_md **")
    st = a.lib.sqw_md_new(p, md, err)
    if st:
        return st, err, res, cb
    try:
        cb.progress.arm(md[0])
        st = a.lib.sqw_md_run_from(md[0], p, o, a.ffi.NULL, 0.0, cb.cb, a.ffi.NULL, res, err)
    finally:
        a.lib.sqw_md_free(md[0])
    cb.collect()
    return st, err, res, cb


def _as_run(res, cb):
    s = res.summary
    fields = field_names()
    cstats = np.frombuffer(a.ffi.buffer(s.f), a.types.dtype("sqw_series_stats"))
    return MdRun(fields=fields, samples=samples_array(cb.buf), discard=int(s.discard),
                 stats=_stats_rows(cstats[:len(fields)], (len(fields),)), dt=s.dt,
                 walls=bool(s.walls), info=a.types.convert(res.info, a.ffi.typeof("sqw_md_info")))


def md_run(time=None, sample=None, discard=None, clusters=None, **params):
    """One simulation run by the library's driver (sqw_md_run): made from
    `params` (the Simulation keywords), sampled every `sample` up to
    `time`, `discard` (a time; None: detected from T) left out of the
    summary, clusters (None: the default, on) at every sample.  None is
    the library's default everywhere.  Returns MdRun.  Ctrl-C stops it
    within SQW_MD_PROGRESS_EVENTS events (KeyboardInterrupt; nothing is
    returned)."""
    p = md_params(**params)
    o = run_opts(time, sample, discard, clusters)
    stop = threading.Event()
    st, err, res, cb = _run_one(p, o, stop)
    if cb.raised is not None:
        raise cb.raised
    check(st, err)
    return _as_run(res, cb)


@dataclasses.dataclass(frozen=True, eq=False)
class Ensemble:
    """The result of sqwell.ensemble: for M seeds and the F fields
    `fields` (sqw_md_field order), numpy arrays:

      seeds (M,) uint64; per_seed (M, F), each seed's SeriesStats of each
      field (mean, err, tau, converged, ...); mean, sd (F,), the mean and
      sample standard deviation of the seeds' means; err (F,), the
      Student-t error t_{M-1}(0.8413) sd / sqrt(M); chi2_dof (F,), the
      seeds' scatter over their own errors (near 1 when these are honest;
      NaN where an error is 0 or NaN) and chi2_dof_99 its 99 % point;
      converged (F,), how many seeds had a converged error.
    A field that exists in no seed's run (M2 without clusters, eta at
    gammadot = 0) is NaN.  `runs` holds each seed's MdRun."""
    fields: tuple
    seeds: object
    per_seed: object
    mean: object
    sd: object
    err: object
    chi2_dof: object
    chi2_dof_99: object
    converged: object
    runs: tuple

    def __getitem__(self, name):
        """(mean, err, chi2_dof) of one field: ens["T"] (KeyError naming
        the fields for a name that is none of them)."""
        k = _field_index(self.fields, name)
        return float(self.mean[k]), float(self.err[k]), float(self.chi2_dof[k])


# The seeds of one ensemble: sqwell md --seeds's cap (each seed is a whole
# run; the library's own bound, 100000, is a size, not a cost).
MAX_SEEDS = 4096


def ensemble(seeds, jobs=1, time=None, sample=None, discard=None, clusters=None, **params):
    """`seeds` = M runs of the same parameters with the seeds S, S+1, ...,
    S+M-1 (S the `seed` keyword, the library's default if None), on
    `jobs` threads; each seed is one sqw_md_run, then sqw_md_ensemble_eval
    over them: the numbers of sqw_md_ensemble_run, bit for bit, whatever
    jobs.  Returns Ensemble.  Ctrl-C stops every thread within
    SQW_MD_PROGRESS_EVENTS events (KeyboardInterrupt)."""
    m = _args.integer("seeds", seeds, 2, MAX_SEEDS, "the ensemble's cap, as sqwell md --seeds")
    jobs = _args.integer("jobs", jobs, 1, 256, "threads")
    p = md_params(**params)
    o = run_opts(time, sample, discard, clusters)
    err0 = a.ffi.new("sqw_error *")
    check(a.lib.sqw_md_params_check(p, err0), err0)
    first = int(p.seed)
    if first + m - 1 >= 2 ** 64:
        raise from_status(a.lib.SQW_EINVAL, "seed = %d is out of range: need seed + seeds - 1 "
                          "< 2^64 (seeds = %d)" % (first, m))
    seed_list = [first + i for i in range(m)]
    stop = threading.Event()
    done = [None] * m
    lock = threading.Lock()
    todo = iter(range(m))

    def worker():
        q = a.ffi.new("sqw_md_params *", p[0])
        while not stop.is_set():
            with lock:
                i = next(todo, None)
            if i is None:
                return
            q.seed = seed_list[i]
            done[i] = _run_one(q, o, stop)
    threads = [threading.Thread(target=worker, daemon=True) for _ in range(min(jobs, m))]
    for t in threads:
        t.start()
    try:
        for t in threads:
            while t.is_alive():
                t.join(0.05)  # Ctrl-C reaches this thread between joins
    except BaseException:
        stop.set()
        for t in threads:
            t.join()
        raise
    for r in done:
        if r is not None and r[3].raised is not None:
            raise r[3].raised
    for r in done:  # the first failing seed in seed order, as the C ensemble
        check(r[0], r[1])
    results = a.ffi.new("sqw_md_result[]", m)
    for i, r in enumerate(done):
        results[i] = r[2][0]
    ens = a.ffi.new("sqw_md_ensemble *")
    err = a.ffi.new("sqw_error *")
    check(a.lib.sqw_md_ensemble_eval(results, m, ens, err), err)
    fields = field_names()
    nf = len(fields)
    cstats = np.stack([np.frombuffer(a.ffi.buffer(results[i].summary.f),
                                     a.types.dtype("sqw_series_stats"))[:nf] for i in range(m)])
    est = np.frombuffer(a.ffi.buffer(ens.f), a.types.dtype("sqw_md_ensemble_stat"))[:nf]
    return Ensemble(fields=fields, seeds=np.array(seed_list, np.uint64),
                    per_seed=_stats_rows(cstats, (m, nf)),
                    mean=est["mean"].copy(), sd=est["sd"].copy(), err=est["err"].copy(),
                    chi2_dof=est["chi2_dof"].copy(), chi2_dof_99=est["chi2_dof_99"].copy(),
                    converged=est["converged"].astype(np.int64),
                    runs=tuple(_as_run(r[2], r[3]) for r in done))

