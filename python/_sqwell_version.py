# SPDX-License-Identifier: GPL-3.0-or-later
"""The version for pyproject.toml, read when the wheel is built from the
staged package build/python/ (`make python`), from the declarations that
gen_decls.py took from include/sqwell.h, the one place it is typed.  Not
installed: at run time sqwell.__version__ is the version of the library
actually loaded."""

import os
import re

_DECLS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "sqwell", "_decls.py")

with open(_DECLS, encoding="utf-8") as _f:
    VERSION = re.search(r"'SQW_VERSION_STRING': '([^']+)'", _f.read()).group(1)
