# SPDX-License-Identifier: GPL-3.0-or-later
"""Finds libsqwell.so and the declarations built for it, binds them (cffi).

The declarations are the module _decls.py that python/gen_decls.py writes
at build time from the C preprocessor's reading of the headers, checked
against the compiler's struct layout (`make` writes
build/python/sqwell/_decls.py; `make install` installs it inside the
package).  No header, no compiler is read or run here.  First match wins:

  1. SQWELL_DECLS, the path of a _decls.py;
  2. the package's own sqwell/_decls.py (an installed or staged copy);
  3. the build tree this package sits in: ../../build/python/sqwell/_decls.py.

The library, first match wins:

  1. SQWELL_LIBRARY, the path of the shared library (an error if it does
     not load: a set variable is never silently ignored);
  2. the library `make install` recorded in the installed _decls.py;
  3. a libsqwell.so next to the package (sqwell/libsqwell.so*), then the
     build tree this package sits in: ../../build/libsqwell.so* for
     python/sqwell, ../../libsqwell.so* for the staged build/python/sqwell
     (PYTHONPATH=build/python);
  4. an installed copy: PREFIX/lib/libsqwell.so.0.MINOR for PREFIX in
     sys.prefix, /usr/local, /usr, then ctypes.util.find_library("sqwell").

The library's sqw_version_number() must equal the declarations' version,
and cffi's layout of every struct must equal the compiler's (LAYOUT).
"""

import ctypes.util
import glob
import importlib.util
import os
import sys

_PKG = os.path.dirname(os.path.abspath(__file__))
_TREE = os.path.normpath(os.path.join(_PKG, "..", ".."))
_PREFIXES = (sys.prefix, "/usr/local", "/usr")
_LIBDIRS = ("lib", "lib64", "lib/x86_64-linux-gnu")
# the soname (libsqwell.so.0.MINOR before 1.0) is matched by pattern, so that
# no version is typed here; the version check below refuses a mismatch
_NAMES = ("libsqwell.so.[0-9]*", "libsqwell.so")
TREE_DECLS = os.path.join(_TREE, "build", "python", "sqwell", "_decls.py")


def missing(module, package):
    """The ImportError for a missing dependency, naming this interpreter
    and one that has it (Debian's, with its package)."""
    return ImportError(
        "sqwell needs %s, which this interpreter (%s) cannot import. Debian's "
        "/usr/bin/python3 has it once the package %s is installed (apt-get install %s; "
        "make deps EXTRA_DEPS=python does it): run sqwell with /usr/bin/python3, or "
        "install %s for %s" % (module, sys.executable, package, package, module, sys.executable))


try:
    import cffi
except ImportError as exc:
    raise missing("cffi", "python3-cffi") from exc


def _load_decls():
    """(the _decls module, its path)."""
    env = os.environ.get("SQWELL_DECLS")
    if env:
        if not os.path.exists(env):
            raise ImportError("sqwell: SQWELL_DECLS=%s: no such file" % env)
        path = env
    elif os.path.exists(os.path.join(_PKG, "_decls.py")):
        path = os.path.join(_PKG, "_decls.py")
    elif os.path.exists(TREE_DECLS):
        path = TREE_DECLS
    else:
        raise ImportError("sqwell: the declarations _decls.py are not built: run make "
                          "(it writes %s) or make install" % TREE_DECLS)
    spec = importlib.util.spec_from_file_location("sqwell._decls", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod, path


def layout_of(ffi):
    """cffi's layout of every struct: {name: {"size", "offsets"}}, as
    gen_decls.py records the compiler's."""
    out = {}
    for name in ffi.list_types()[0]:
        t = ffi.typeof(name)
        if t.kind == "struct" and t.fields is not None:
            out[name] = {"size": ffi.sizeof(t),
                         "offsets": {f: cf.offset for f, cf in t.fields}}
    return out


def _candidates(decls):
    """The library paths to try, in order, and whether SQWELL_LIBRARY set them."""
    env = os.environ.get("SQWELL_LIBRARY")
    if env:
        if not os.path.exists(env):
            raise ImportError("sqwell: SQWELL_LIBRARY=%s: no such file" % env)
        return [env], True
    found = []
    recorded = getattr(decls, "LIBRARY", None)
    if recorded and os.path.exists(recorded):
        found.append(recorded)
    # next to the package itself, then the build tree: the package in
    # python/ (python/../build/), or the copy make stages in
    # build/python/sqwell/ (build/python/sqwell/../../, PYTHONPATH=build/python)
    for d in (_PKG, os.path.join(_TREE, "build"), _TREE):
        for name in _NAMES:
            found += [p for p in sorted(glob.glob(os.path.join(d, name)), reverse=True)
                      if p not in found]
    for prefix in _PREFIXES:
        for libdir in _LIBDIRS:
            for name in _NAMES:
                found += sorted(glob.glob(os.path.join(prefix, libdir, name)), reverse=True)
    name = ctypes.util.find_library("sqwell")
    if name:
        found.append(name)
    return found, False


def load():
    """Returns (ffi, lib, decls module, library path, declarations path)."""
    decls, decls_path = _load_decls()
    ffi = cffi.FFI()
    ffi.cdef(decls.CDEF)
    if layout_of(ffi) != decls.LAYOUT:
        raise ImportError("sqwell: cffi lays out the structs of %s unlike the compiler "
                          "did when it was built: rebuild it (make)" % decls_path)
    candidates, from_env = _candidates(decls)
    if not candidates:
        raise ImportError("sqwell: libsqwell.so not found: build it (make) or set "
                          "SQWELL_LIBRARY to its path")
    errors = []
    for path in candidates:
        try:
            lib = ffi.dlopen(path)
        except OSError as exc:
            if from_env:
                raise ImportError("sqwell: SQWELL_LIBRARY=%s: %s" % (path, exc)) from exc
            errors.append("%s: %s" % (path, exc))
            continue
        want = decls.CONSTANTS["SQW_VERSION_NUMBER"]
        have = lib.sqw_version_number()
        if have != want:
            raise ImportError("sqwell: %s is version %d but the declarations %s are for %d"
                              % (path, have, decls_path, want))
        return ffi, lib, decls, path, decls_path
    raise ImportError("sqwell: no libsqwell.so could be loaded: " + "; ".join(errors))
