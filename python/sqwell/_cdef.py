# SPDX-License-Identifier: GPL-3.0-or-later
"""Turns include/sqwell.h into a cffi cdef at import time.

The declarations are never copied by hand: a change to the header reaches
Python the next time the package is imported.  The header is plain C with
a few preprocessor lines; cffi's parser accepts it once these are gone:

  - comments (they may contain anything);
  - preprocessor lines (continuations joined first), except that the
    numeric `#define SQW_...` constants are collected for the module;
  - the regions under `#ifdef __cplusplus` (the extern "C" guards);
  - the SQW_API export macro;

and the integer constants are written in where the declarations use them
(array sizes such as SQW_RESERVED: cffi takes only literals there).
"""

import re

_DEFINE = re.compile(r"#\s*define\s+(SQW_\w+)\s+(.+)$")
_NUMBER = re.compile(r"^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$")
_API_FN = re.compile(r"\bSQW_API\b[^;(]*?\b(sqw_\w+)\s*\(")


def _strip_comments(text):
    # /* */ may span lines; keep the newlines so that line structure stays
    text = re.sub(r"/\*.*?\*/", lambda m: "\n" * m.group(0).count("\n"),
                  text, flags=re.S)
    return re.sub(r"//[^\n]*", "", text)


def parse(text):
    """Returns (cdef, constants, functions) for the header text.

    cdef: the source for ffi.cdef; constants: {name: int or float} of the
    numeric #define SQW_* lines; functions: the names declared SQW_API,
    in order, for the check that each is bound."""
    functions = _API_FN.findall(_strip_comments(text))
    text = _strip_comments(text).replace("\\\n", " ")
    out, constants = [], {}
    # one entry per open #if: True where its text is dropped.  Only the
    # __cplusplus conditionals are decided (false); the others hold
    # nothing but #defines, which are read on either branch.
    skipping = []
    for line in text.split("\n"):
        s = line.strip()
        if s.startswith("#"):
            d = s[1:].strip()
            if re.match(r"if(n?def)?\b", d):
                cpp = "__cplusplus" in d
                skipping.append(cpp and not d.startswith("ifndef"))
            elif re.match(r"(else|elif)\b", d) and skipping:
                skipping[-1] = False
            elif d.startswith("endif") and skipping:
                skipping.pop()
            else:
                m = _DEFINE.match(s)
                if m and not any(skipping):
                    value = m.group(2).strip()
                    if _NUMBER.match(value):
                        constants[m.group(1)] = (
                            int(value) if value.lstrip("+-").isdigit()
                            else float(value))
            continue
        if any(skipping):
            continue
        out.append(re.sub(r"\bSQW_API\b", "", line))
    cdef = "\n".join(l for l in out if l.strip())
    return substitute(cdef, constants), constants, functions


def substitute(cdef, constants):
    """cdef with the integer constants written in: cffi takes only
    literals in array sizes (`double reserved[SQW_RESERVED]`)."""
    for name, value in constants.items():
        if isinstance(value, int):
            cdef = re.sub(r"\b%s\b" % name, str(value), cdef)
    return cdef
