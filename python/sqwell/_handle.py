# SPDX-License-Identifier: GPL-3.0-or-later
"""The lifetime of one C object held by a Python object (Model, Simulation).

The subclass stores a cffi pointer with its destructor attached
(``ffi.gc``) in ``self._h`` and names itself in ``_what``; closing frees it
at once, the garbage collector otherwise."""

from . import _api as a
from ._errors import InvalidArgument


class CHandle:
    _what = "object"
    _h = None

    def close(self):
        """Frees the C object now (idempotent); later calls raise InvalidArgument."""
        h, self._h = self._h, None
        if h is not None:
            a.ffi.release(h)

    @property
    def closed(self):
        return self._h is None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False

    def _ptr(self):
        if self._h is None:
            raise InvalidArgument("%s is closed" % self._what)
        return self._h
