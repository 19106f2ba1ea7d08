# SPDX-License-Identifier: GPL-3.0-or-later
"""Model: the Pythonic face of sqw_model.  Every number comes from one C call."""


from . import _api as a
from . import _args, _types
from ._errors import InvalidArgument, from_status
from ._handle import CHandle
from ._types import np  # numpy on first use: scalar methods need none

_real = _args.real
_choice = _args.choice


def _scalar(name, x):
    """A real scalar argument of a Model method (only flow_curve takes arrays)."""
    return _args.real(name, x, " (for an array of temperatures use Model.flow_curve)"
                      if _args._is_array(x) else "")


class Model(CHandle):
    """An immutable libsqwell model (sqw_model) for the parameters given.

    Model(e=None, lambda_=None, phi=None, nu12=None, method=None,
    hardcore=None, density=None): e the
    restitution coefficient, lambda_ the well range over the diameter
    (`lambda` is a Python keyword), phi the packing fraction, nu12
    "printed" or "derived", method "fast" or "plain", hardcore
    "first_order" or "exact", density "dilute" or "enskog" (or the enums
    Nu12Convention, Method, Hardcore, Density).  None (each default) is the library's
    default, sqw_params_default: the paper's parameters.

    A context manager (`with Model() as m:` frees it at the end) and freed
    by the garbage collector otherwise.  Like the C model it may be shared
    by any number of threads (cffi releases the GIL during each call);
    close() from one thread while another is in a call frees the model
    when that call returns (later calls raise InvalidArgument).
    copy.copy, copy.deepcopy and pickle make a new, independent Model of
    the same parameters.

    Scalar functions return frozen dataclasses with the C field names;
    failures raise the SqwellError subclass of the C status, with the C
    message.
    """
    _what = "model"

    def __init__(self, e=None, lambda_=None, phi=None, nu12=None, method=None,
                 hardcore=None, density=None):
        self._fresh()
        p = a.ffi.new("sqw_params *")
        a.lib.sqw_params_default(p)
        _args.fill(p, "e", e, _real)
        _args.fill(p, "lambda_", lambda_, _real)
        _args.fill(p, "phi", phi, _real)
        _args.fill(p, "nu12", nu12, _choice, a.types.enums["sqw_nu12_convention"])
        _args.fill(p, "method", method, _choice, a.types.enums["sqw_method"])
        _args.fill(p, "hardcore", hardcore, _choice, a.types.enums["sqw_hardcore"])
        _args.fill(p, "density", density, _choice, a.types.enums["sqw_density"])
        out = a.ffi.new("sqw_model **")
        err = a.ffi.new("sqw_error *")
        st = a.lib.sqw_model_new(p, out, err)
        if st:
            raise from_status(st, _args.as_user(a.message(st, err), a.ffi.string(err.param)))
        self._own(out[0], a.lib.sqw_model_free)

    def _args(self):
        p = self.params
        return (p.e, p.lambda_, p.phi, int(p.nu12), int(p.method), int(p.hardcore),
                int(p.density))

    def __copy__(self):
        return Model(*self._args())

    def __reduce__(self):
        return (Model, self._args())

    def _call(self, fn, args, out_type):
        """fn(model, *args, out, err) -> the converted *out."""
        out = a.ffi.new(out_type + " *")
        err = a.ffi.new("sqw_error *")
        with self._use() as m:
            st = fn(m, *args, out, err)
        if st:
            raise from_status(st, a.message(st, err))
        return a.types.convert(out[0], a.ffi.typeof(out_type))

    def __repr__(self):
        if self.closed:
            return "<sqwell.Model (closed)>"
        p = self.params
        return ("sqwell.Model(e=%r, lambda_=%r, phi=%r, nu12=%r, method=%r, hardcore=%r, "
                "density=%r)" % (p.e, p.lambda_, p.phi, p.nu12.name.lower(),
                                 p.method.name.lower(), p.hardcore.name.lower(),
                                 p.density.name.lower()))

    # ---- the C functions ------------------------------------------------

    @property
    def params(self):
        """The parameters (Params; `lambda_` is the C field `lambda`)."""
        return self._call(a.lib.sqw_model_params_get, (), "sqw_params")

    def integrals(self, T):
        """zeta1, nu0, nu11, nu12 at T, each an Fn3 (value, d1, d2)."""
        return self._call(a.lib.sqw_integrals_eval, (_scalar("T", T),), "sqw_integrals")

    def rates(self, T):
        """nu and zeta (1/t0) at T, each an Fn3 (value, d1, d2)."""
        return self._call(a.lib.sqw_rates_eval, (_scalar("T", T),), "sqw_rates")

    def bagnold(self, gammadot):
        """The hard-sphere (Bagnold) reference at a shear rate: Bagnold."""
        return self._call(a.lib.sqw_bagnold_eval, (_scalar("gammadot", gammadot),),
                          "sqw_bagnold")

    def steady(self, T):
        """The steady state at temperature T (Steady); NoSolution where none."""
        return self._call(a.lib.sqw_steady_eval, (_scalar("T", T),), "sqw_steady")

    def enskog(self, T):
        """The Grad-Enskog steady state at temperature T (Enskog: total and
        kinetic stresses); for a dilute model the state of steady(T)."""
        return self._call(a.lib.sqw_enskog_eval, (_scalar("T", T),), "sqw_enskog")

    def enskog_shear(self, gammadot):
        """The hottest Grad-Enskog steady state at a shear rate (Enskog)."""
        return self._call(a.lib.sqw_enskog_find, (_scalar("gammadot", gammadot),),
                          "sqw_enskog")

    def critical_point(self):
        """The critical point (Critical); fields the header calls NaN-if-none
        (T_lb, T_nu0) are None there."""
        return self._call(a.lib.sqw_critical_find, (), "sqw_critical")

    def stability(self, T, matrix=None):
        """Linear stability at T (Stability: M a 3x3 array, eig a complex
        array by decreasing real part); matrix "fixed-shear" or "paper"."""
        # None: the enum's 0, the header's default (ABI policy: 0 is the present behaviour)
        which = 0 if matrix is None else _choice("matrix", matrix, a.types.enums["sqw_matrix"])
        return self._call(a.lib.sqw_stability_eval, (_scalar("T", T), which), "sqw_stability")

    def _counted(self, fn, args, item):
        """For the C functions (model, *args, out, cap, n, err) that fail
        with SQW_ERANGE, writing nothing, when cap is below the count (and
        count with out NULL, cap 0): a tuple of every item, converted.  One
        C call when there are at most 8, else three."""
        n = a.ffi.new("size_t *")
        err = a.ffi.new("sqw_error *")
        cap = 8
        with self._use() as m:
            for _ in range(3):  # the count of one model never changes: 2 suffice
                out = a.ffi.new(item + "[]", cap)
                st = fn(m, *args, out, cap, n, err)
                if st != a.lib.SQW_ERANGE:
                    break
                st = fn(m, *args, a.ffi.NULL, 0, n, err)  # more than cap: count
                if st:
                    break
                cap = max(n[0], cap + 1)
            else:
                raise from_status(a.lib.SQW_ERANGE,
                                  "more items than the count said, three times")
        if st:
            raise from_status(st, a.message(st, err))
        t = a.ffi.typeof(item)
        return tuple(a.types.convert(out[i], t) for i in range(n[0]))

    def shear_states(self, gammadot):
        """Every steady state at shear rate gammadot, hottest first (at most
        one per monotone piece of gammadot(T)): a tuple of Steady, empty
        below the critical shear rate."""
        return self._counted(a.lib.sqw_steady_find, (_scalar("gammadot", gammadot),),
                             "sqw_steady")

    def folds(self):
        """The folds (extrema) of gammadot(T) on (T_lb, SQW_T_MAX], hottest
        first, kinds alternating from a minimum: a tuple of Fold."""
        return self._counted(a.lib.sqw_folds_find, (), "sqw_fold")

    def flow_curve(self, T):
        """The flow curve at the temperatures T (any shape, any order), in
        one C call.  Returns a numpy structured array of T's shape with the
        fields of Steady (same names; `stable` numpy bool) and `exists`
        (bool): where exists is False there is no steady state at that T,
        and every field but T is 0."""
        T = _args.real_array("T", T)
        flat = np.ascontiguousarray(T, dtype=np.float64).ravel()
        n = flat.size
        # zeroed: C writes out[i] only where a state exists, so the other
        # rows stay 0 without a masked copy (calloc'ed pages cost nothing)
        cbuf = np.zeros(n, a.types.dtype("sqw_steady"))
        status = np.empty(n, np.intc)
        err = a.ffi.new("sqw_error *")
        with self._use() as m:
            st = a.lib.sqw_flow_curve_eval(
                m, a.ffi.from_buffer("double[]", flat), n,
                a.ffi.from_buffer("sqw_steady[]", cbuf, require_writable=True),
                a.ffi.from_buffer("int[]", status, require_writable=True), err)
        if st:
            msg = a.message(st, err)
            k = int(err.index)
            head = "T[%d]" % k
            if a.ffi.string(err.param) == b"T" and 0 <= k < n and msg.startswith(head):
                # the element as the user indexes it (err.index is the flat one)
                idx = np.unravel_index(k, T.shape) if T.shape else None
                name = "T" if idx is None else "T[%s]" % ", ".join(map(str, idx))
                msg = name + msg[len(head):]
            raise from_status(st, msg)
        return _flow_result(cbuf, flat, status).reshape(T.shape)

    def evolve(self, gammadot, T0, tmax, dP0=None, Pxy0=None, steady_tol=None, points=200):
        """Integrates the transient at fixed shear rate from (T0, dP0, Pxy0)
        until a steady state, the cold limit or tmax.  dP0, Pxy0 and
        steady_tol None: the library's defaults (sqw_evolve_opts: an
        isotropic start, its steady tolerance).  Keeps at most `points`
        points (>= 2; a buffer size, not a C default).  Returns Evolution:
        `stop` (EvolveStop) and numpy arrays with the fields of
        EvolvePoint (t, T, dP, Pxy)."""
        points = _args.integer("points", points, 2, 10 ** 7, "the points kept")
        o = a.ffi.new("sqw_evolve_opts *")  # zeroed: 0 is each default
        o.gammadot, o.T0, o.tmax = (_scalar("gammadot", gammadot), _scalar("T0", T0),
                                    _scalar("tmax", tmax))
        _args.fill(o, "dP0", dP0, _real)
        _args.fill(o, "Pxy0", Pxy0, _real)
        _args.fill(o, "steady_tol", steady_tol, _real)
        err = a.ffi.new("sqw_error *")
        st = a.lib.sqw_evolve_opts_check(o, err)
        if st:
            raise from_status(st, a.message(st, err))
        pts = np.empty(points, a.types.dtype("sqw_evolve_point"))
        n = a.ffi.new("size_t *")
        why = a.ffi.new("sqw_evolve_stop *")
        with self._use() as m:
            st = a.lib.sqw_evolve_run(m, o, a.ffi.from_buffer("sqw_evolve_point[]", pts,
                                                          require_writable=True),
                                  points, n, why, err)
        if st:
            raise from_status(st, a.message(st, err))
        pts = pts[:n[0]]
        cols = {_types.pyname(f): np.ascontiguousarray(pts[f])
                for f, _ in _types.data_fields(a.ffi.typeof("sqw_evolve_point"))}
        return a.Evolution(stop=a.types.enums["sqw_evolve_stop"](why[0]), **cols)


def _flow_result(cbuf, flat, status):
    """The flow curve's result array from C's sqw_steady rows: the public
    fields, T, and `exists`.  All the wrapper adds to the C call (a copy);
    the resource test times it to bound the wrapper's cost."""
    res = np.empty(flat.size, a.types.result_dtype("sqw_steady", [("exists", np.bool_)]))
    for f in res.dtype.names[:-1]:
        res[f] = cbuf[f]
    res["T"] = flat
    np.equal(status, a.lib.SQW_OK, out=res["exists"])
    return res
