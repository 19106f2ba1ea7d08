# SPDX-License-Identifier: GPL-3.0-or-later
"""Finds libsqwell.so and its header and binds them with cffi (ABI mode).

No compiler is needed: the library is dlopen'ed and the declarations come
from sqwell.h, parsed at import time (_cdef.py).  Where the two are looked
for, first match wins:

  1. SQWELL_LIBRARY, the path of the shared library (an error if it does
     not load: a set variable is never silently ignored);
  2. the build tree this package sits in: ../../build/libsqwell.so;
  3. an installed copy (`make install`): PREFIX/lib/libsqwell.so.0.MINOR for
     PREFIX in sys.prefix, /usr/local, /usr, then whatever
     ctypes.util.find_library("sqwell") names (the dynamic loader's path).

The header is SQWELL_HEADER if set, else include/sqwell.h beside the
library's directory (build/../include in the tree, PREFIX/include when
installed), else the tree's include/, /usr/local/include, /usr/include.  The header and the
library must carry the same version.

The headers of the simulation engine (sqwell_md.h) and of the cluster
analysis (sqwell_cluster.h) are read from the directory of sqwell.h when
they are there; without them the package still imports, and only
sqwell.Simulation is unavailable.
"""

import ctypes.util
import glob
import os
import sys

import cffi

from . import _cdef

_PKG = os.path.dirname(os.path.abspath(__file__))
_TREE = os.path.normpath(os.path.join(_PKG, "..", ".."))
_PREFIXES = (sys.prefix, "/usr/local", "/usr")
_LIBDIRS = ("lib", "lib64", "lib/x86_64-linux-gnu")
# the soname (libsqwell.so.0.MINOR before 1.0) is matched by pattern, so that
# no version is typed here; the header check below refuses a mismatch
_NAMES = ("libsqwell.so.[0-9]*", "libsqwell.so")
# beside sqwell.h, in this order (each includes sqwell.h, whose #include is dropped)
EXTRA_HEADERS = ("sqwell_md.h", "sqwell_cluster.h")


def _parse_all(header):
    """(cdef, constants, functions of sqwell.h, functions of the extra
    headers) for sqwell.h and the EXTRA_HEADERS found beside it."""
    with open(header, encoding="utf-8") as f:
        cdef, constants, functions = _cdef.parse(f.read())
    parts, extra = [cdef], []
    for name in EXTRA_HEADERS:
        path = os.path.join(os.path.dirname(header), name)
        if not os.path.exists(path):
            continue
        with open(path, encoding="utf-8") as f:
            c, k, fns = _cdef.parse(f.read())
        constants.update(k)
        # sizes that these headers take from sqwell.h (SQW_RESERVED)
        parts.append(_cdef.substitute(c, constants))
        extra += fns
    return "\n".join(parts), constants, functions, extra


def _candidates():
    """(library, directory to look for ../include in or None), in order."""
    env = os.environ.get("SQWELL_LIBRARY")
    if env:
        if not os.path.exists(env):
            raise ImportError("sqwell: SQWELL_LIBRARY=%s: no such file" % env)
        return [(env, os.path.dirname(os.path.abspath(env)))], True
    found = []
    tree_lib = os.path.join(_TREE, "build", "libsqwell.so")
    if os.path.exists(tree_lib):
        found.append((tree_lib, os.path.dirname(tree_lib)))
    for prefix in _PREFIXES:
        for libdir in _LIBDIRS:
            for name in _NAMES:
                for path in sorted(glob.glob(os.path.join(prefix, libdir, name)), reverse=True):
                    found.append((path, os.path.join(prefix, "lib")))
    name = ctypes.util.find_library("sqwell")
    if name:
        found.append((name, None))
    return found, False


def _header(libdir):
    env = os.environ.get("SQWELL_HEADER")
    if env:
        return env
    dirs = [os.path.join(libdir, "..", "include")] if libdir else []
    dirs += [os.path.join(_TREE, "include"), "/usr/local/include", "/usr/include"]
    for d in dirs:
        path = os.path.normpath(os.path.join(d, "sqwell.h"))
        if os.path.exists(path):
            return path
    raise ImportError("sqwell: sqwell.h not found (looked in %s); set SQWELL_HEADER"
                      % ", ".join(dirs))


def load():
    """Returns (ffi, lib, constants, functions of sqwell.h, functions of
    the extra headers, library path, header path)."""
    candidates, from_env = _candidates()
    if not candidates:
        raise ImportError("sqwell: libsqwell.so not found: build it (make) or set "
                          "SQWELL_LIBRARY to its path")
    errors = []
    for path, libdir in candidates:
        header = _header(libdir)
        cdef, constants, functions, extra = _parse_all(header)
        ffi = cffi.FFI()
        ffi.cdef(cdef)
        try:
            lib = ffi.dlopen(path)
        except OSError as exc:
            if from_env:
                raise ImportError("sqwell: SQWELL_LIBRARY=%s: %s" % (path, exc)) from exc
            errors.append("%s: %s" % (path, exc))
            continue
        want = (constants["SQW_VERSION_MAJOR"] * 10000 + constants["SQW_VERSION_MINOR"] * 100
                + constants["SQW_VERSION_PATCH"])
        have = lib.sqw_version_number()
        if have != want:
            raise ImportError("sqwell: %s is version %d but %s declares %d"
                              % (path, have, header, want))
        return ffi, lib, constants, functions, extra, path, header
    raise ImportError("sqwell: no libsqwell.so could be loaded: " + "; ".join(errors))
