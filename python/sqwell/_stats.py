# SPDX-License-Identifier: GPL-3.0-or-later
"""Statistics of a correlated time series (sqwell.h, docs/statistics.md):
each function is one C call on a float64 copy of the series."""

import math
import re

from . import _api as a
from . import _args
from ._errors import from_status
from ._types import np

# blocking levels asked for: 2^64 samples would need 64
_MAX_LEVELS = 64


def _series(x, min_n=0):
    """x as a contiguous 1-D float64 array (a copy only if needed)."""
    arr = _args.real_array("x", x, "a 1-D array of real numbers")
    if arr.ndim != 1:
        raise TypeError("x must be a 1-D array of real numbers, not of shape %s" % (arr.shape,))
    return np.ascontiguousarray(arr, dtype=np.float64)


def _ptr(arr):
    return a.ffi.from_buffer("double[]", arr)


def _raise(st, err, discard=None):
    """Raises the failure of a C call; discard: the user's discard (an
    int), whose C message is rebuilt from err's fields (param, lo, hi),
    since it names C's n and SQW_SERIES_DETECT, which Python spells
    len(x) and None."""
    if not st:
        return
    msg = a.message(st, err)
    param = a.ffi.string(err.param).decode("utf-8", "replace")
    if (param == "discard" and discard is not None and math.isfinite(err.lo)
            and math.isfinite(err.hi)):
        msg = ("discard = %d is out of range: need %d <= discard <= len(x) - 2 = %d "
               "(or None: detected)" % (discard, err.lo, err.hi))
    elif param == "n":  # C's n is the length of the x the user gave
        msg = re.sub(r"\bn\b", "len(x)", msg)
    raise from_status(st, msg)


def series_stats(x, discard=None):
    """Mean, standard error (blocking, with its own uncertainty), tau_int
    and the plateau verdict of the series x[discard:] (sqw_series_stats_eval).
    discard None: detected (SQW_SERIES_DETECT, sqw_series_discard_find).
    Returns SeriesStats (sqw_series_stats's fields; `converged` a bool:
    False means `err` is a lower bound, and `n_needed` says how many
    samples would do)."""
    arr = _series(x)
    detect = a.constants["SQW_SERIES_DETECT"]  # 2**64 - 1, spelled None
    if discard is None:
        d = given = detect
    else:
        # any int: one the C size_t cannot hold (-1), or the C marker, is
        # handed over as 2**64 - 2, which C refuses as it refuses every
        # discard > len(x) - 2, after its own checks of x; its message
        # then shows the user's value and the range len(x) allows
        given = _args.whole("discard", discard)
        d = given if 0 <= given < detect else detect - 1
    out = a.ffi.new("sqw_series_stats *")
    err = a.ffi.new("sqw_error *")
    _raise(a.lib.sqw_series_stats_eval(_ptr(arr), arr.size, d, out, err), err,
           None if discard is None else given)
    return a.types.convert(out[0], a.ffi.typeof("sqw_series_stats"))


def series_discard(x):
    """The number of samples to leave out at the start of x before it is
    stationary (sqw_series_discard_find): an int."""
    arr = _series(x)
    out = a.ffi.new("size_t *")
    err = a.ffi.new("sqw_error *")
    _raise(a.lib.sqw_series_discard_find(_ptr(arr), arr.size, out, err), err)
    return int(out[0])


def blocking(x):
    """The blocking curve of x (sqw_series_blocking_eval): two float64 arrays,
    err[j] the naive error of the means of blocks of 2^j samples and
    err_err[j] its uncertainty, one entry per level with at least 2 blocks."""
    arr = _series(x)
    lev = np.zeros(_MAX_LEVELS)
    lev_err = np.zeros(_MAX_LEVELS)
    n = a.ffi.new("size_t *")
    err = a.ffi.new("sqw_error *")
    _raise(a.lib.sqw_series_blocking_eval(_ptr(arr), arr.size,
                                     a.ffi.from_buffer("double[]", lev, require_writable=True),
                                     a.ffi.from_buffer("double[]", lev_err, require_writable=True),
                                     _MAX_LEVELS, n, err), err)
    return lev[:n[0]].copy(), lev_err[:n[0]].copy()
