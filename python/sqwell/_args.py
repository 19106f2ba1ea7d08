# SPDX-License-Identifier: GPL-3.0-or-later
"""Conversion of Python arguments to C values, each error naming the
parameter as the user typed it (lambda_, not lambda) with what it accepts.

  - a wrong type (str, bool, complex, an array where a scalar goes, a
    numpy timedelta64 or datetime64, a member of another enum, ...) is
    TypeError, and so is a number whose own __int__ or __float__ fails
    (that error chained): what escapes is never a bare ValueError,
    ZeroDivisionError, ... naming no parameter;
  - a value the C type cannot hold (an int beyond the C int, a float
    beyond a double) is InvalidArgument with the accepted range;
  - the physical range is checked by the library itself, whose message
    names the field (as_user() renames the C names that are Python
    keywords);
  - None, where a parameter accepts it, means the library's default: the
    field keeps what the C *_default() function wrote.
"""

import enum
import math
import numbers
import re
import sys

from ._errors import InvalidArgument

# C names that are Python keywords, and the names the user types
_RENAMED = {"lambda": "lambda_"}


def as_user(message, param):
    """A C message about the parameter `param` (sqw_error.param, bytes or
    str) with that parameter's C name as the user types it (lambda ->
    lambda_).  Decided by the error's field, never by the text: a message
    about another parameter is returned as it is."""
    if isinstance(param, bytes):
        param = param.decode("utf-8", "replace")
    py = _RENAMED.get(param)
    return re.sub(r"\b%s\b" % re.escape(param), py, message) if py else message


def _is_array(x):
    if isinstance(x, (list, tuple, set, dict)):
        return True
    try:
        return bool(getattr(x, "shape", ()) != ())
    except Exception:  # a shape that cannot be read is no scalar's
        return True


def _type_name(x):
    return type(x).__name__


def _scalar(name, x, abc, must, hint=""):
    """Refuses (TypeError naming the parameter) an x that is no scalar of
    the numbers ABC abc: an array, a bool (numpy's too), a numpy duration
    or date.  numpy's timedelta64 subclasses np.signedinteger, hence
    numbers.Integral: it would pass for its count of units
    (np.timedelta64(3, 'ns') for 3; int() of np.timedelta64(1, 's') is a
    datetime.timedelta); a duration is no number of this API.  hint: what
    the message ends with (" (for an array ... use Model.flow_curve)")."""
    np = sys.modules.get("numpy")  # not imported: x is no numpy scalar
    if np is not None and isinstance(x, (np.timedelta64, np.datetime64)):
        hint = " (a duration or a date is no number here)"
    elif not (_is_array(x) or not isinstance(x, abc) or isinstance(x, bool)
              or np is not None and isinstance(x, np.bool_)):
        return
    raise TypeError("%s must be %s, not %s%s" % (name, must, _type_name(x), hint))


def _convert(name, x, conv, must):
    """conv(x), conv int or float, for a number x.  What the number's own
    method raises (a __int__ or __float__ that fails, or returns no
    number) is TypeError naming the parameter, that error chained, never
    the bare error; OverflowError of float() is the caller's (a value
    out of range); MemoryError and KeyboardInterrupt pass."""
    passes = (MemoryError, OverflowError) if conv is float else MemoryError
    try:
        return conv(x)
    except passes:
        raise
    except Exception as exc:
        raise TypeError("%s must be %s, not %s: %s(%s) raised %s: %s"
                        % (name, must, _type_name(x), conv.__name__, name,
                           type(exc).__name__, _text(exc))) from exc


def _text(exc):
    """str(exc), shortened; a str() that fails is no reason to lose the error."""
    try:
        return _clip(str(exc), 200)
    except Exception:
        return "(its message cannot be shown)"


def whole(name, x, must="an integer"):
    """A Python int for an integer scalar (numpy integers included), of
    any size; anything else is TypeError naming the parameter (`must`
    says what it takes)."""
    _scalar(name, x, numbers.Integral, must)
    return _convert(name, x, int, must)


_DBL_MAX = 1.7976931348623157e308


def real(name, x, hint=""):
    """A Python float for a real scalar.  NaN and inf pass through (the
    library refuses them by name); bool, str, complex, arrays, numpy
    durations and dates are TypeError; a value beyond a double is
    InvalidArgument with the range."""
    _scalar(name, x, numbers.Real, "a real number", hint)
    try:
        return _convert(name, x, float, "a real number")
    except OverflowError as exc:
        # an int or Fraction beyond a double: shown as typed; a value
        # whose repr says nothing (an address) is told by its error
        shown = _shown(x)
        head = ("%s = %s is out of range" % (name, shown) if shown is not None else
                "%s is out of range (float(%s) raised OverflowError: %s)"
                % (name, name, _text(exc)))
        raise InvalidArgument("%s: need |%s| <= %.17g (a C double)"
                              % (head, name, _DBL_MAX)) from None


def integer(name, x, lo, hi, what):
    """A Python int in [lo, hi] for an integer scalar (numpy integers
    included); `what` says where the bounds come from ("a C int")."""
    v = whole(name, x)
    if not lo <= v <= hi:
        raise InvalidArgument("%s = %s is out of range: need %d <= %s <= %d (%s)"
                              % (name, _short(v), lo, name, hi, what))
    return v


def c_int(name, x, lo=None):
    """An int for a C `int` (lo: a tighter lower bound of the API)."""
    return integer(name, x, -2 ** 31 if lo is None else lo, 2 ** 31 - 1,
                   "a C int" if lo is None else "%d or more, a C int" % lo)


def c_size(name, x, lo=0, reserved=None):
    """An int for a C size_t / uint64_t (64 bits).  reserved: what the C
    API means by 2**64 - 1 (no budget), which the caller spells None; the
    int itself is then refused, never silently read as that."""
    if reserved is None:
        return integer(name, x, lo, 2 ** 64 - 1, "a 64-bit unsigned integer")
    return integer(name, x, lo, 2 ** 64 - 2,
                   "2**64 - 1 is the C API's %s: pass None for it" % reserved)


def real_array(name, x, must="real numbers (an array of any shape)"):
    """x as a numpy array of ints or floats (its shape kept, not yet
    float64), every array path's one conversion (Model.flow_curve's T,
    the series x):

      - a numpy masked array with masked entries is InvalidArgument
        (asarray would drop the mask and use the values under it);
        without masked entries it is its data;
      - an object array (Python ints beyond int64, Fractions, ...) is
        converted element by element as real() converts a scalar, each
        element named as the user indexes it (T[1, 2]);
      - any other dtype but int, uint, float (bool, complex, str,
        timedelta64, datetime64, ...) is TypeError naming the parameter,
        as is what np.asarray cannot make an array of (its error chained;
        MemoryError passes)."""
    from ._types import np
    if isinstance(x, np.ma.MaskedArray):
        nmask = int(np.ma.getmaskarray(x).sum())
        if nmask:
            raise InvalidArgument("%s has %d masked entries: a masked value is no number; pass "
                                  "%s.compressed() to drop them or %s.filled(v) to fill them"
                                  % (name, nmask, name, name))
        x = np.ma.getdata(x)
    try:
        arr = np.asarray(x)
    except MemoryError:
        raise
    except Exception as exc:
        raise TypeError("%s must be %s: np.asarray(%s) raised %s: %s"
                        % (name, must, name, type(exc).__name__, _text(exc))) from exc
    if arr.dtype.kind == "O":
        def at(k):
            idx = np.unravel_index(k, arr.shape) if arr.ndim else ()
            return "%s[%s]" % (name, ", ".join(map(str, idx))) if idx else name
        arr = np.array([real(at(k), v) for k, v in enumerate(arr.flat)],
                       np.float64).reshape(arr.shape)
    if arr.dtype.kind not in "iuf":
        raise TypeError("%s must be %s, not %s%s"
                        % (name, must, arr.dtype, " (a duration or a date is no number here)"
                           if arr.dtype.kind in "mM" else ""))
    return arr


def choice(name, value, cls):
    """The value of IntEnum cls given as a member, its int value or its
    name in any case with '-' for '_' ('fixed-shear').  A member of
    another enum is TypeError (Branch.UPPER is no boundary, whatever its
    value), as is anything whole() refuses."""
    must = "one of %s (or the enum %s)" % (_words(cls), cls.__name__)
    if isinstance(value, enum.Enum) and not isinstance(value, cls):
        raise TypeError("%s must be %s, not %s.%s (another enum)"
                        % (name, must, _type_name(value), value.name))
    if isinstance(value, str):
        key = str.upper(value).replace("-", "_")  # a str subclass's own upper() is not asked
        if key in cls.__members__:
            return int(cls[key])
        shown = _short(value)
    else:
        v = whole(name, value, must)
        if v in cls._value2member_map_:
            return v
        shown = _shown(value) or repr(v)
    raise InvalidArgument("%s = %s is not one of %s" % (name, shown, _words(cls)))


def _words(cls):
    return ", ".join(m.lower().replace("_", "-") for m in cls.__members__)


def _clip(r, n=40):
    """r, its middle cut out where it is longer than n."""
    k = (n - 4) // 2
    return r if len(r) <= n else r[:k] + "..." + r[-k:]


def _short(x):
    """repr(x), shortened for a huge int or a long string."""
    return _clip(repr(x))


def _shown(x):
    """_short(x), or None where repr(x) tells nothing of the value (the
    default <... object at 0x...>) or fails."""
    if type(x).__repr__ is object.__repr__:
        return None
    try:
        return _short(x)
    except Exception:
        return None


def fill(struct, name, value, conv, *args):
    """struct.<C field> = conv(name, value) unless value is None (the
    library's default stays).  name is the Python name (lambda_)."""
    if value is None:
        return
    field = {v: k for k, v in _RENAMED.items()}.get(name, name)
    v = conv(name, value, *args)
    # a field whose C default is NaN reads NaN as "the default": a NaN
    # given is refused, never silently that default (None is)
    d = getattr(struct, field)
    if isinstance(v, float) and math.isnan(v) and isinstance(d, float) and math.isnan(d):
        raise InvalidArgument("%s = nan is not a number: pass None for its default" % name)
    setattr(struct, field, v)


def is_nan(x):
    return isinstance(x, float) and math.isnan(x)
