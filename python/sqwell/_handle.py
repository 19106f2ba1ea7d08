# SPDX-License-Identifier: GPL-3.0-or-later
"""The lifetime of one C object held by a Python object (Model, Simulation).

The C pointer is reached only through `with self._use() as ptr:`, which
counts the calls running on it.  close() refuses new calls at once
(InvalidArgument) and frees the C object when no call is running, else
when the last running call returns: no path reaches a freed pointer, and
close() never waits for a call.  The garbage collector frees it otherwise
(a running call holds a reference, so it never runs during one).

A handle is not copied by sharing its pointer: copy.copy, copy.deepcopy
and pickle either make a new, independent C object (Model: from its
parameters) or raise TypeError (Simulation: the C engine has no copy).
"""

import contextlib
import threading

from . import _api as a
from ._errors import InvalidArgument


class CHandle:
    _what = "object"
    _h = None
    _closed = True     # until _own(): a half-made object is closed
    _users = 0
    _mu = None

    def _fresh(self):
        """InvalidArgument when this object already holds a C object: a
        second __init__ must not touch anything (a lock, a hook) that a
        running call on it relies on, so it is refused before it starts."""
        if self._mu is not None:
            raise InvalidArgument("this %s is already initialised: make a new one" % self._what)

    def _own(self, ptr, free):
        """Takes ownership of a new C pointer freed by free(ptr), once: a
        second __init__ on a live object would reset the count of running
        calls (and could free the object under one)."""
        if self._mu is not None:
            free(ptr)
            raise InvalidArgument("this %s is already initialised: make a new one" % self._what)
        self._mu = threading.Lock()
        self._users = 0
        self._h = a.ffi.gc(ptr, free)
        self._closed = False

    def close(self):
        """Frees the C object (idempotent), at once or, if a call is
        running on it in another thread, when that call returns; every
        later call raises InvalidArgument.  Never waits."""
        if self._mu is None:
            return
        with self._mu:
            self._closed = True
            if self._users or self._h is None:
                return
            h, self._h = self._h, None
        a.ffi.release(h)

    @property
    def closed(self):
        return self._closed

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False

    @contextlib.contextmanager
    def _use(self):
        """The pointer, held alive for the duration of the block."""
        mu = self._mu
        if mu is None:
            raise InvalidArgument("%s is closed" % self._what)
        with mu:
            if self._closed:
                raise InvalidArgument("%s is closed" % self._what)
            self._users += 1
            h = self._h
        try:
            yield h
        finally:
            with mu:
                self._users -= 1
                last = self._closed and self._users == 0 and self._h is not None
                if last:
                    h, self._h = self._h, None
            if last:
                a.ffi.release(h)

    def _check_open(self):
        """InvalidArgument if closed (for a call between C calls)."""
        if self._closed:
            raise InvalidArgument("%s is closed" % self._what)

    # copying a handle would share its pointer: each class says what it does
    def __copy__(self):
        raise TypeError("a sqwell.%s cannot be copied" % type(self).__name__)

    def __deepcopy__(self, memo):
        return self.__copy__()

    def __reduce__(self):
        raise TypeError("a sqwell.%s cannot be pickled" % type(self).__name__)
