# SPDX-License-Identifier: GPL-3.0-or-later
"""Writes sqwell/_decls.py, the binding's declarations, at BUILD time.

    python3 python/gen_decls.py --cc cc --include include --out build/python/sqwell/_decls.py

The C preprocessor reads the headers, not a regex: `cc -E -P` over one
translation unit that includes the public headers gives plain declarations
(macros expanded, conditionals decided, comments gone).  Only the text that
the line markers place in the headers' own directory is kept: whatever the
system headers declare (size_t, uint64_t, bool, ...) cffi knows itself.
A small filter then drops what is not a declaration cffi takes:
attributes (`__attribute__((deprecated))`), function definitions (`static
inline`), static data, _Static_assert.

The compiler then checks the result: a generated C program, compiled
against the same headers, prints sizeof and offsetof of every struct and
field of the cdef and the value of every numeric SQW_* macro (the
compiler's value, `(2*128)` or `((size_t)-1)` included).  cffi's own
layout of the cdef must equal the compiler's, or this script fails; the
module stores the compiler's layout, and sqwell checks cffi's against it
again at import (tests/test_binding.py checks it against the headers).

Run at build time only: the installed package needs no header, no
compiler and no cffi parser of C text beyond ffi.cdef(CDEF)."""

import argparse
import importlib.util
import os
import re
import shlex
import subprocess
import sys
import tempfile

import cffi

# the public headers, each after those it includes
HEADERS = ("sqwell.h", "sqwell_md.h", "sqwell_cluster.h")
def run(cmd, **kw):
    r = subprocess.run(cmd, capture_output=True, text=True, **kw)
    if r.returncode:
        sys.exit("gen_decls: %s failed:\n%s" % (" ".join(map(shlex.quote, cmd)), r.stderr))
    return r.stdout


def preprocess(cc, include, headers, macros=False):
    """The preprocessed text of the headers (their own lines only), or
    with macros the -dM list of every macro defined."""
    src = "".join('#include "%s"\n' % h for h in headers)
    cmd = shlex.split(cc) + ["-std=c11", "-E", "-I", include]
    if macros:
        return run(cmd + ["-dM", "-x", "c", "-"], input=src)
    text = run(cmd + ["-x", "c", "-"], input=src)
    inc = os.path.realpath(include)
    keep, mine = [], False
    for line in text.split("\n"):
        m = re.match(r'#\s*(?:line\s+)?\d+\s+"([^"]*)"', line)
        if m:  # a line marker: which file the next lines come from
            mine = os.path.dirname(os.path.realpath(m.group(1))) == inc
        elif mine:
            keep.append(line)
    return "\n".join(keep)


def _strip_parens_after(text, word):
    """text without `word(...)` (balanced parentheses): __attribute__."""
    out, i = [], 0
    pat = re.compile(r"\b%s\b\s*\(" % word)
    while True:
        m = pat.search(text, i)
        if not m:
            out.append(text[i:])
            return "".join(out)
        out.append(text[i:m.start()])
        depth, j = 1, m.end()
        while depth:
            depth += {"(": 1, ")": -1}.get(text[j], 0)
            j += 1
        i = j


def top_level_items(text):
    """The top-level declarations and definitions of preprocessed C."""
    items, depth, start, i = [], 0, 0, 0
    while i < len(text):
        c = text[i]
        if c in "{(":
            depth += 1
        elif c in "})":
            depth -= 1
            if depth == 0 and c == "}":
                head = text[start:i]
                # a function body ends its item: no ';' follows it
                if re.search(r"\)\s*\{", head) and not re.match(
                        r"\s*(typedef|struct|union|enum)\b", head):
                    items.append(text[start:i + 1])
                    start = i + 1
        elif c == ";" and depth == 0:
            items.append(text[start:i + 1])
            start = i + 1
        i += 1
    if text[start:].strip():
        sys.exit("gen_decls: trailing text after the last declaration: %r" % text[start:][:200])
    return [s.strip() for s in items if s.strip()]


def filter_decls(text):
    """The declarations cffi's cdef takes, one per line."""
    for word in ("__attribute__", "__declspec", "_Alignas", "__asm__", "__asm"):
        text = _strip_parens_after(text, word)
    text = re.sub(r"\b(__extension__|__inline__|__restrict__|restrict|_Noreturn)\b", "", text)
    keep = []
    for item in top_level_items(text):
        flat = " ".join(item.split())
        if flat.endswith("}"):                       # a function definition
            continue
        if re.match(r"(static|_Static_assert)\b", flat):  # no symbol to bind
            continue
        if flat.startswith('extern "C"'):
            sys.exit("gen_decls: C++ guard left by the preprocessor: %r" % flat[:80])
        keep.append(flat)
    return "\n".join(keep) + "\n"


def functions_of(ffi_decls):
    """Names of the functions declared (not typedefs, not structs)."""
    names = []
    for d in ffi_decls.split("\n"):
        if re.match(r"(typedef|struct|union|enum)\b", d) or "(" not in d:
            continue
        m = re.search(r"\b(sqw_\w+)\s*\(", d)
        if m:
            names.append(m.group(1))
    return names


_NUMERIC = re.compile(r"^[\w\s().+\-*/<>|&~^]+$")


def macro_candidates(defines):
    """SQW_* object-like macros that may be numbers or strings."""
    out = []
    for line in defines.split("\n"):
        m = re.match(r"#define (SQW_\w+) (.+)$", line.strip())
        if not m or m.group(1) == "SQW_API":
            continue
        value = m.group(2).strip()
        if value.startswith('"') or _NUMERIC.match(value):
            out.append((m.group(1), value.startswith('"')))
    return out


def probe_program(ffi, headers, macros):
    """C source printing the compiler's layout of every struct of the
    cdef and the value of each macro, one `kind name ... value` a line."""
    lines = ['#include <stdio.h>', '#include <stddef.h>', '#include <stdint.h>']
    lines += ['#include "%s"' % h for h in headers]
    lines += ['#define PRI(x) _Generic((x), float: 1, double: 1, long double: 1, '
              'unsigned char: 2, unsigned short: 2, unsigned: 2, unsigned long: 2, '
              'unsigned long long: 2, default: 3)',
              'int main(void) {']
    for name in sorted(ffi.list_types()[0]):
        t = ffi.typeof(name)
        if t.kind != "struct" or t.fields is None:
            continue
        lines.append('  printf("size %s %%zu\\n", sizeof(%s));' % (name, name))
        for f, cf in t.fields:
            lines.append('  printf("offset %s %s %%zu\\n", offsetof(%s, %s));' % (name, f, name, f))
    for name, is_str in macros:
        if is_str:
            lines.append('  printf("string %s %%s\\n", %s);' % (name, name))
        else:
            lines.append('  switch (PRI(%s)) {'
                         ' case 1: printf("double %s %%.17g\\n", (double)(%s)); break;'
                         ' case 2: printf("unsigned %s %%llu\\n", (unsigned long long)(%s)); break;'
                         ' default: printf("int %s %%lld\\n", (long long)(%s)); }'
                         % ((name,) * 7))
    lines += ['  return 0;', '}']
    return "\n".join(lines) + "\n"


def compile_and_run(cc, include, source, workdir):
    src = os.path.join(workdir, "probe.c")
    exe = os.path.join(workdir, "probe")
    with open(src, "w") as f:
        f.write(source)
    run(shlex.split(cc) + ["-std=c11", "-I", include, "-o", exe, src])
    return run([exe])


def parse_probe(out):
    layout, constants = {}, {}
    for line in out.splitlines():
        kind, rest = line.split(" ", 1)
        if kind == "size":
            name, v = rest.rsplit(" ", 1)
            layout.setdefault(name, {"size": None, "offsets": {}})["size"] = int(v)
        elif kind == "offset":
            name, field, v = rest.split(" ")
            layout[name]["offsets"][field] = int(v)
        elif kind == "string":
            name, v = rest.split(" ", 1)
            constants[name] = v
        else:
            name, v = rest.split(" ", 1)
            constants[name] = float(v) if kind == "double" else int(v)
    return layout, constants


def layout_of(ffi):
    """cffi's layout of every struct of ffi, as parse_probe gives the
    compiler's: the package's own layout_of (python/sqwell/_lib.py, loaded
    by its path: the package cannot be imported before this script wrote its
    declarations), so that the check here and the one at import are one."""
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "sqwell", "_lib.py")
    spec = importlib.util.spec_from_file_location("_sqwell_lib_for_gen_decls", path)
    lib = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(lib)
    return lib.layout_of(ffi)


_BOOL_DOC = re.compile(r"\b(?:int|_Bool|bool)\s+(\w+)\s*;\s*/\*\s*(?:1 if\b|1:|nonzero\b|true\b)")
_STRUCT = re.compile(r"\bstruct\s+(\w+)\s*\{(.*?)\n\}", re.S)


def truth_fields(include):
    """The "struct.field" names the header types as int but documents as
    truth values ("int stable; /* 1 if ..."): read from the header text, at
    build time, by the documentation's convention.  Per struct: a field of
    the same name elsewhere may be a count."""
    names = set()
    for h in HEADERS:
        with open(os.path.join(include, h), encoding="utf-8") as f:
            text = f.read()
        for struct, body in _STRUCT.findall(text):
            names.update("%s.%s" % (struct, fld) for fld in _BOOL_DOC.findall(body))
    return sorted(names)


def generate(cc, include):
    with tempfile.TemporaryDirectory() as tmp:
        cdef = filter_decls(preprocess(cc, include, HEADERS))
        per_header, seen = {}, set()
        for k in range(len(HEADERS)):
            fns = functions_of(filter_decls(preprocess(cc, include, HEADERS[:k + 1])))
            per_header[HEADERS[k]] = [f for f in fns if f not in seen]
            seen.update(fns)
        ffi = cffi.FFI()
        ffi.cdef(cdef)
        macros = macro_candidates(preprocess(cc, include, HEADERS, macros=True))
        layout, constants = parse_probe(
            compile_and_run(cc, include, probe_program(ffi, HEADERS, macros), tmp))
    mine = layout_of(ffi)
    if mine != layout:
        bad = sorted(k for k in set(mine) | set(layout) if mine.get(k) != layout.get(k))
        sys.exit("gen_decls: cffi's layout differs from the compiler's for %s" % ", ".join(bad))
    return cdef, per_header, constants, layout, truth_fields(include)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--cc", default=os.environ.get("CC", "cc"))
    ap.add_argument("--include", required=True)
    ap.add_argument("--out", required=True)
    args = ap.parse_args()
    cdef, per_header, constants, layout, truth = generate(args.cc, args.include)
    text = ('# Generated by python/gen_decls.py from the libsqwell headers: do not edit.\n'
            '"""The binding\'s declarations (see gen_decls.py)."""\n\n'
            "CDEF = %r\n\nFUNCTIONS = %r\n\nCONSTANTS = %r\n\nLAYOUT = %r\n\nTRUTH_FIELDS = %r\n"
            % (cdef, per_header, dict(sorted(constants.items())),
               dict(sorted(layout.items())), truth))
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    tmp = args.out + ".tmp"
    with open(tmp, "w", encoding="utf-8") as f:
        f.write(text)
    os.replace(tmp, args.out)  # never a half-written module


if __name__ == "__main__":
    main()
