# SPDX-License-Identifier: GPL-3.0-or-later
"""sqwell: Python bindings of libsqwell (kinetic theory of sheared dilute
cohesive granular gases, Takada & Hayakawa), thin over the C library.

    >>> import sqwell
    >>> m = sqwell.Model()               # the paper's parameters
    >>> m.critical_point().T_c
    >>> m.flow_curve(numpy.geomspace(0.1, 10, 100))["gammadot"]

Every number is the C library's: each method is one C call (flow_curve
too, for the whole array).  The declarations were generated at build
time by the C preprocessor and checked against the compiler's struct
layout (python/gen_decls.py); the library is dlopen'ed (cffi ABI mode, no
header and no compiler at run time); see _lib.py for where both are
looked for (SQWELL_LIBRARY, the build tree, an installed copy).

Module contents: Model; Simulation (the event-driven MD of
sqwell_md.h) and its Clusters; series_stats, series_discard and blocking
(the error analysis of a correlated series); md_run and ensemble (the
library's run driver and seed ensemble) with MdRun and Ensemble; the exceptions SqwellError, InvalidArgument
(a ValueError), NoSolution, ConvergenceError, OutOfMemory (a
MemoryError), RangeError (an OverflowError), FileError (an OSError: a file
could not be written); one IntEnum per C enum
(Status, Branch, Matrix, Method, Nu12Convention, EvolveStop, ...), one
frozen dataclass per C struct (Steady, Rates, Fn3, Integrals, Bagnold,
Critical, Stability, Params, ...) and Evolution; the numeric SQW_*
constants of the header (SQW_T_MIN, SQW_T_MAX, ...); version(); and the
raw binding as `ffi` and `lib` for what the wrappers do not cover.
"""

from . import _api
from ._api import Evolution, constants, decls_path, ffi, functions, lib, library_path, version
from ._errors import (ConvergenceError, FileError, InvalidArgument, NoSolution, OutOfMemory,
                      RangeError, SqwellError)
from ._model import Model
from ._simulation import Clusters, Simulation
from ._stats import blocking, series_discard, series_stats
from ._md import Ensemble, MdRun, ensemble, md_run

__version__ = version()

globals().update(constants)
for _cls in list(_api.types.enums.values()) + list(_api.types.classes.values()):
    globals()[_cls.__name__] = _cls
del _cls

__all__ = (["Model", "Simulation", "Clusters", "Evolution", "series_stats", "series_discard",
            "blocking", "md_run", "MdRun", "ensemble", "Ensemble", "SqwellError", "InvalidArgument", "NoSolution",
            "ConvergenceError", "OutOfMemory", "RangeError", "FileError", "version", "constants",
            "ffi", "lib", "library_path", "decls_path", "functions"]
           + sorted(constants)
           + sorted(c.__name__ for c in _api.types.enums.values())
           + sorted(c.__name__ for c in _api.types.classes.values()))
