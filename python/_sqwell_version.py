# SPDX-License-Identifier: GPL-3.0-or-later
"""The version for pyproject.toml, read at build time from include/sqwell.h,
the one place it is typed (tests/version.sh).  Not installed: at run time
sqwell.__version__ is the version of the library actually loaded."""

import os
import re

_HEADER = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "include", "sqwell.h")

with open(_HEADER, encoding="utf-8") as _f:
    VERSION = re.search(r'#define\s+SQW_VERSION_STRING\s+"([^"]+)"', _f.read()).group(1)
