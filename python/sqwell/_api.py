# SPDX-License-Identifier: GPL-3.0-or-later
"""The one binding of the process: ffi, lib and the types made from them."""

import dataclasses

from . import _lib, _types

ffi, lib, decls, library_path, decls_path = _lib.load()
constants = dict(decls.CONSTANTS)
# functions: those of sqwell.h; md_functions: sqwell_md.h and sqwell_cluster.h
functions = list(decls.FUNCTIONS["sqwell.h"])
md_functions = [f for h, fns in decls.FUNCTIONS.items() if h != "sqwell.h" for f in fns]
types = _types.Types(ffi, decls.TRUTH_FIELDS)


def message(status, err):
    """The C message of a failed call (sqw_strerror when it left none)."""
    msg = ffi.string(err.message).decode("utf-8", "replace")
    return msg or ffi.string(lib.sqw_strerror(status)).decode()


def version():
    """The version string of the library actually loaded, e.g. "0.1.0"."""
    return ffi.string(lib.sqw_version()).decode()


def _evolution_class():
    fields = [("stop", object)] + [(_types.pyname(f), object)
                                   for f, _ in _types.data_fields(ffi.typeof("sqw_evolve_point"))]
    cls = dataclasses.make_dataclass("Evolution", fields, frozen=True, eq=False)
    cls.__doc__ = ("The result of Model.evolve: `stop` (EvolveStop, why it stopped), then "
                   "one numpy float64 array per field of sqw_evolve_point: %s."
                   % ", ".join(f for f, _ in fields[1:]))
    cls.__module__ = "sqwell"
    return cls


Evolution = _evolution_class()
