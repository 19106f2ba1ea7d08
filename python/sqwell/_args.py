# SPDX-License-Identifier: GPL-3.0-or-later
"""Conversion of Python arguments to C values, each error naming the
parameter as the user typed it (lambda_, not lambda) with what it accepts.

  - a wrong type (str, bool, complex, an array where a scalar goes, ...)
    is TypeError;
  - a value the C type cannot hold (an int beyond the C int, a float
    beyond a double) is InvalidArgument with the accepted range;
  - the physical range is checked by the library itself, whose message
    names the field (as_user() renames the C names that are Python
    keywords);
  - None, where a parameter accepts it, means the library's default: the
    field keeps what the C *_default() function wrote.
"""

import math
import numbers
import re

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
    return isinstance(x, (list, tuple, set, dict)) or getattr(x, "shape", ()) != ()


def _type_name(x):
    return type(x).__name__


def real(name, x, hint=""):
    """A Python float for a real scalar.  NaN and inf pass through (the
    library refuses them by name); bool, str, complex and arrays are TypeError."""
    if (isinstance(x, (bool, str, bytes, complex)) or _is_array(x)
            or type(x).__name__ == "bool_" or not isinstance(x, numbers.Real)):
        raise TypeError("%s must be a real number, not %s%s" % (name, _type_name(x), hint))
    try:
        return float(x)
    except OverflowError:
        raise InvalidArgument("%s = %s is out of range: need |%s| <= %.17g (a C double)"
                              % (name, _short(x), name, 1.7976931348623157e308)) from None
    except (TypeError, ValueError):
        raise TypeError("%s must be a real number, not %s" % (name, _type_name(x))) from None


def integer(name, x, lo, hi, what):
    """A Python int in [lo, hi] for an integer scalar (numpy integers
    included); `what` says where the bounds come from ("a C int")."""
    if (isinstance(x, bool) or type(x).__name__ == "bool_" or _is_array(x)
            or not isinstance(x, numbers.Integral)):
        raise TypeError("%s must be an integer, not %s" % (name, _type_name(x)))
    v = int(x)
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
    API means by 2**64 - 1 (SQW_SERIES_DETECT, no budget), which the
    caller spells None; the int itself is then refused, never silently
    read as that."""
    if reserved is None:
        return integer(name, x, lo, 2 ** 64 - 1, "a 64-bit unsigned integer")
    return integer(name, x, lo, 2 ** 64 - 2,
                   "2**64 - 1 is the C API's %s: pass None for it" % reserved)


def plain_array(name, x):
    """np.asarray(x), refusing a numpy masked array with masked entries
    (asarray would drop the mask and use the values under it)."""
    from ._types import np
    if isinstance(x, np.ma.MaskedArray):
        nmask = int(np.ma.getmaskarray(x).sum())
        if nmask:
            raise InvalidArgument("%s has %d masked entries: a masked value is no number; pass "
                                  "%s.compressed() to drop them or %s.filled(v) to fill them"
                                  % (name, nmask, name, name))
        x = np.ma.getdata(x)
    return np.asarray(x)


def choice(name, value, cls):
    """The value of IntEnum cls given as a member, its int value or its
    name in any case with '-' for '_' ('fixed-shear')."""
    if isinstance(value, numbers.Integral) and not isinstance(value, bool):
        if int(value) in cls._value2member_map_:
            return int(value)
    elif isinstance(value, str):
        key = value.upper().replace("-", "_")
        if key in cls.__members__:
            return int(cls[key])
    elif not (isinstance(value, bool) or isinstance(value, cls)):
        raise TypeError("%s must be one of %s, not %s" % (
            name, _words(cls), _type_name(value)))
    raise InvalidArgument("%s = %s is not one of %s" % (name, _short(value), _words(cls)))


def _words(cls):
    return ", ".join(m.lower().replace("_", "-") for m in cls.__members__)


def _short(x):
    """repr(x), shortened for a huge int or a long string."""
    r = repr(x)
    return r if len(r) <= 40 else r[:18] + "..." + r[-18:]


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
