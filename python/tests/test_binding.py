# SPDX-License-Identifier: GPL-3.0-or-later
"""The binding itself: the declarations generated at build time, checked
against the compiler, the lookup, the types."""

import os
import re
import subprocess
import sys

import cffi
import numpy as np
import pytest

import sqwell
from sqwell import _lib
from conftest import TREE

INCLUDE = os.path.join(TREE, "include")
sys.path.insert(0, os.path.join(TREE, "python"))
import gen_decls  # noqa: E402


def test_loaded_from_this_tree():
    assert os.path.samefile(sqwell.decls_path, _lib.TREE_DECLS)
    assert os.path.samefile(os.path.dirname(sqwell.library_path), os.path.join(TREE, "build"))


def test_every_api_function_is_bound():
    # the names the preprocessor saw declared, each present in the library
    for header in gen_decls.HEADERS:
        text = open(os.path.join(INCLUDE, header)).read()
        declared = re.findall(r"^SQW_API\b[^(]*?\b(sqw_\w+)\s*\(", text, flags=re.M)
        assert declared and declared == sqwell._api.decls.FUNCTIONS[header], header
    for name in sqwell.functions + sqwell._api.md_functions:
        assert callable(getattr(sqwell.lib, name)), name


def _probe(ffi, include, tmp_path):
    """The compiler's layout and constants for ffi's structs under include."""
    macros = gen_decls.macro_candidates(
        gen_decls.preprocess("cc", include, gen_decls.HEADERS, macros=True))
    src = gen_decls.probe_program(ffi, gen_decls.HEADERS, macros)
    return gen_decls.parse_probe(gen_decls.compile_and_run("cc", include, src, str(tmp_path)))


def test_binding_layout_is_the_compilers(tmp_path):
    # the drift check: the loaded binding's struct sizes and offsets (as
    # cffi lays them out) and constants against what cc reports for the
    # headers of this tree now; a header changed without a rebuild fails
    layout, constants = _probe(sqwell.ffi, INCLUDE, tmp_path)
    assert _lib.layout_of(sqwell.ffi) == layout
    assert len(layout) >= 20 and "sqw_md_params" in layout
    assert sqwell.constants == constants
    assert sqwell.SQW_T_MIN == 1e-8 and isinstance(sqwell.SQW_VERSION_MAJOR, int)
    assert sqwell.SQW_SERIES_DETECT == 2 ** 64 - 1  # ((size_t)-1), the compiler's value


def _copy_headers(tmp_path, edit=None):
    inc = tmp_path / "include"
    inc.mkdir()
    for h in gen_decls.HEADERS:
        text = open(os.path.join(INCLUDE, h)).read()
        if edit and h in edit:
            text = edit[h](text)
        (inc / h).write_text(text)
    return str(inc)


def test_drift_is_seen(tmp_path):
    # a field inserted in the header: the compiler's offsets then differ
    # from the binding's, which is what the test above would report
    inc = _copy_headers(tmp_path, {"sqwell.h": lambda t: t.replace(
        "typedef struct sqw_steady {\n", "typedef struct sqw_steady {\n  double added;\n", 1)})
    layout, _ = _probe(sqwell.ffi, inc, tmp_path)
    assert layout["sqw_steady"] != _lib.layout_of(sqwell.ffi)["sqw_steady"]


HOSTILE = r'''
#include <math.h>       /* system headers: their text stays out of the cdef */
#include <stdbool.h>
#include <stdint.h>
#define SQW_HOSTILE_N (2*128)
#if defined(__GNUC__)
#define SQW_DEPRECATED(msg) __attribute__((deprecated(msg)))
#else
#define SQW_DEPRECATED(msg)
#endif
typedef struct sqw_hostile {
  double a[(2*128)];     /* an expression as array size */
  double b[SQW_HOSTILE_N];
  bool flag;
  uint32_t count;        /* a system typedef: cffi's own */
} sqw_hostile;
SQW_API SQW_DEPRECATED("use sqw_version") int sqw_old_version(void);
static inline double sqw_sq(double x) { if (x) { return x * x; } return 0; }
_Static_assert(sizeof(double) == 8, "doubles");
SQW_API int sqw_hostile_fill(sqw_hostile *h,
                             unsigned long n) __attribute__((nonnull));
'''


def test_generator_takes_what_broke_the_regex_parser(tmp_path):
    # a deprecation attribute, a static inline helper, an array size (2*128),
    # a _Static_assert, system headers: each made the import-time regex
    # parser fail
    inc = _copy_headers(tmp_path, {"sqwell.h": lambda t: t.replace(
        "#ifdef __cplusplus\n}\n#endif", HOSTILE + "#ifdef __cplusplus\n}\n#endif")})
    cdef, per_header, constants, layout, truth = gen_decls.generate("cc", inc)
    ffi = cffi.FFI()
    ffi.cdef(cdef)
    assert ffi.typeof("sqw_hostile").fields[0][1].type.length == 256
    assert layout["sqw_hostile"]["size"] == ffi.sizeof("sqw_hostile") == 2 * 256 * 8 + 8
    assert ffi.typeof("sqw_hostile").fields[2][1].type.cname == "_Bool"
    assert not re.search(r"\bsqrt\s*\(|\bsize_t;|\bint32_t;", cdef)  # nothing of the system headers
    assert "sqw_sq" not in cdef and "deprecated" not in cdef and "static" not in cdef
    assert per_header["sqwell.h"][-2:] == ["sqw_old_version", "sqw_hostile_fill"]
    assert constants["SQW_HOSTILE_N"] == 256
    assert "sqw_steady.stable" in truth and "sqw_series_stats.converged" in truth
    # a count of the same name is not a truth value
    assert "sqw_md_ensemble_stat.converged" not in truth


def _import_in(env_extra, code="import sqwell; print(sqwell.library_path)", path=None):
    env = {k: v for k, v in os.environ.items() if not k.startswith("SQWELL_")}
    env.update(PYTHONPATH=path or os.path.join(TREE, "python"), PYTHONDONTWRITEBYTECODE="1",
               **env_extra)
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          env=env, cwd="/", check=False)


def test_sqwell_library_wins_and_a_bad_one_is_an_error(tmp_path):
    lib = os.path.realpath(os.path.join(TREE, "build", "libsqwell.so"))
    r = _import_in({"SQWELL_LIBRARY": lib})
    assert r.returncode == 0 and r.stdout.strip() == lib, r.stderr
    r = _import_in({"SQWELL_LIBRARY": str(tmp_path / "nothing.so")})
    assert r.returncode != 0 and "SQWELL_LIBRARY" in r.stderr


def _decls_with(tmp_path, old, new):
    text = open(_lib.TREE_DECLS).read()
    assert old in text
    path = tmp_path / "_decls.py"
    path.write_text(text.replace(old, new, 1))
    return str(path)


def test_declarations_version_must_match_the_library(tmp_path):
    n = sqwell.constants["SQW_VERSION_NUMBER"]
    path = _decls_with(tmp_path, "'SQW_VERSION_NUMBER': %d" % n, "'SQW_VERSION_NUMBER': 990000")
    r = _import_in({"SQWELL_DECLS": path})
    assert r.returncode != 0 and "ImportError" in r.stderr and "version" in r.stderr


def test_a_layout_unlike_the_compilers_is_refused(tmp_path):
    size = sqwell.ffi.sizeof("sqw_steady")
    path = _decls_with(tmp_path, "'sqw_steady': {'size': %d" % size,
                       "'sqw_steady': {'size': %d" % (size + 8))
    r = _import_in({"SQWELL_DECLS": path})
    assert r.returncode != 0 and "lays out" in r.stderr


def test_issue_command_prints_the_cli_critical_temperature():
    r = _import_in({}, "import sqwell; print(sqwell.Model().critical_point())")
    assert r.returncode == 0, r.stderr
    T_c = float(re.search(r"T_c=([^,]+),", r.stdout).group(1))
    cli = subprocess.run([os.path.join(TREE, "build", "sqwell"), "--format", "json", "critical"],
                         capture_output=True, text=True, check=True)
    assert T_c == float(re.search(r'"T_c": ([^,]+),', cli.stdout).group(1))


def test_make_install_installs_a_package_that_needs_no_header(tmp_path):
    # `make install` into a scratch prefix; then its headers are removed:
    # the installed package still imports, finds the installed library
    # (recorded at install time) and gives the tree's numbers
    import shutil
    prefix = tmp_path / "prefix"
    r = subprocess.run(["make", "-s", "--no-print-directory", "install", "PREFIX=%s" % prefix],
                       cwd=TREE, capture_output=True, text=True, check=False)
    assert r.returncode == 0, r.stdout + r.stderr
    site = [os.path.dirname(p) for p in
            subprocess.run(["find", str(prefix), "-name", "_decls.py", "-path", "*/sqwell/*"],
                           capture_output=True, text=True, check=True).stdout.split()]
    assert len(site) == 1, r.stdout
    shutil.rmtree(prefix / "include")
    code = ("import sqwell; print(sqwell.library_path); print(sqwell.decls_path); "
            "print(repr(sqwell.Model().critical_point().T_c))")
    r = _import_in({}, code, path=os.path.dirname(site[0]))
    assert r.returncode == 0, r.stderr
    got_lib, got_decls, T_c = r.stdout.split()
    assert os.path.samefile(got_lib, prefix / "lib" / os.path.basename(got_lib))
    assert got_decls.startswith(str(prefix))
    assert float(T_c) == sqwell.Model().critical_point().T_c


def test_types_follow_the_header():
    ffi = sqwell.ffi
    for cname, cls in [("sqw_steady", sqwell.Steady), ("sqw_critical", sqwell.Critical),
                       ("sqw_stability", sqwell.Stability), ("sqw_params", sqwell.Params)]:
        names = [f if f != "lambda" else "lambda_" for f, _ in ffi.typeof(cname).fields]
        assert list(cls.__dataclass_fields__) + ["reserved"] == names  # the ABI tail is layout
        assert sqwell._api.types.dtype(cname).itemsize == ffi.sizeof(cname)
        dt = sqwell._api.types.dtype(cname)
        for f, cf in ffi.typeof(cname).fields:
            assert dt.fields[f][1] == cf.offset, (cname, f)
    assert sqwell.Branch.UPPER == sqwell.lib.SQW_BRANCH_UPPER
    assert sqwell.Status.ENOSOL == sqwell.lib.SQW_ENOSOL
    assert sqwell.Matrix.FIXED_SHEAR == sqwell.lib.SQW_MATRIX_FIXED_SHEAR
    assert [int(s) for s in sqwell.EvolveStop] == sorted(ffi.typeof("sqw_evolve_stop").elements)


def test_truth_values_are_per_struct():
    # converged is a bool in SeriesStats and a count of seeds in MdEnsembleStat
    t = sqwell._api.types
    e = sqwell.ffi.new("sqw_md_ensemble_stat *", {"converged": 3})
    assert t.convert(e[0], sqwell.ffi.typeof("sqw_md_ensemble_stat")).converged == 3
    s = sqwell.ffi.new("sqw_series_stats *", {"converged": 1})
    assert t.convert(s[0], sqwell.ffi.typeof("sqw_series_stats")).converged is True
    assert t.result_dtype("sqw_series_stats")["converged"] == np.bool_
    assert t.result_dtype("sqw_md_ensemble_stat")["converged"].kind == "i"


def test_dataclasses_are_frozen(paper):
    s = paper.steady(1.0)
    with pytest.raises(Exception):
        s.T = 2.0
    assert isinstance(s.branch, sqwell.Branch) and isinstance(s.stable, bool)


def test_scalar_functions_need_no_numpy():
    # numpy is imported at first use: an interpreter without it still runs
    # the scalar functions; the array functions then raise an ImportError
    # that names this interpreter and Debian's, with its package
    code = ("import sys; sys.modules['numpy'] = None; import sqwell; m = sqwell.Model(); "
            "print(repr(m.critical_point().T_c)); print(m.steady(1.0).branch.name)\n"
            "try:\n    m.flow_curve([1.0])\nexcept ImportError as e:\n    print(repr(str(e)))")
    r = _import_in({}, code)
    assert r.returncode == 0, r.stderr
    T_c, branch, msg = r.stdout.split("\n")[:3]
    assert float(T_c) == sqwell.Model().critical_point().T_c and branch == "UPPER"
    assert sys.executable in msg and "/usr/bin/python3" in msg and "python3-numpy" in msg


def test_without_cffi_the_import_error_says_where_it_is():
    r = _import_in({}, "import sys; sys.modules['cffi'] = None; import sqwell")
    assert r.returncode != 0
    last = r.stderr.strip().splitlines()[-1]
    assert last.startswith("ImportError") and sys.executable in last
    assert "/usr/bin/python3" in last and "python3-cffi" in last


def test_boundary_words_are_the_library_table():
    # Python's words come from the enum's member names; they must be the
    # library's one name table (sqw_md_boundary_name), value by value
    a = sqwell._api
    cls = a.types.enums["sqw_md_boundary"]
    for m in cls:
        word = m.name.lower().replace("_", "-")
        name = a.ffi.string(sqwell.lib.sqw_md_boundary_name(int(m))).decode()
        assert word == name, (m, name)
    assert sqwell.lib.sqw_md_boundary_name(len(cls)) == a.ffi.NULL
