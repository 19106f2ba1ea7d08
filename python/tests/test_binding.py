# SPDX-License-Identifier: GPL-3.0-or-later
"""The binding itself: the cdef made from the header, the lookup, the types."""

import os
import re
import subprocess
import sys

import cffi
import pytest

import sqwell
from sqwell import _cdef
from conftest import TREE

HEADER = os.path.join(TREE, "include", "sqwell.h")


def test_loaded_from_this_tree():
    assert os.path.samefile(sqwell.header_path, HEADER)
    assert os.path.samefile(os.path.dirname(sqwell.library_path), os.path.join(TREE, "build"))


def test_every_api_function_is_bound():
    text = open(HEADER).read()
    declared = re.findall(r"^SQW_API\b[^(]*?\b(sqw_\w+)\s*\(", text, flags=re.M)
    assert declared and declared == sqwell.functions
    for name in declared:
        assert callable(getattr(sqwell.lib, name)), name


def test_cdef_parses_alone():
    cdef, constants, functions = _cdef.parse(open(HEADER).read())
    ffi = cffi.FFI()
    ffi.cdef(cdef)  # raises on anything the stripping left behind
    assert "SQW_API" not in cdef and "extern" not in cdef and "#" not in cdef
    assert constants["SQW_T_MIN"] == 1e-8 and constants["SQW_T_MAX"] == 1e12
    assert sqwell.SQW_T_MIN == 1e-8 and isinstance(sqwell.SQW_VERSION_MAJOR, int)


def test_parser_on_a_header_of_every_shape():
    text = r'''
/* a comment with a ; and SQW_API f( in it */
#ifndef X_H
#define X_H
#include <stddef.h>
#define SQW_A 3            /* int */
#define SQW_B -2.5e-3      // float
#define SQW_C \
  (SQW_A * 2)
#define SQW_S "text"
#ifdef __cplusplus
extern "C" {
#endif
#if defined(SQW_BUILDING_LIBRARY) && defined(__GNUC__)
#define SQW_API __attribute__((visibility("default")))
#else
#define SQW_API
#endif
typedef enum sqw_k { SQW_K_A = 0, SQW_K_B = 1 } sqw_k;
typedef struct sqw_p { double x; int y[2]; double reserved[SQW_A]; } sqw_p;
SQW_API int sqw_f(const sqw_p *p,
                  size_t n);   /* spans lines */
SQW_API double sqw_g(void);
#ifdef __cplusplus
}
#endif
#endif
'''
    cdef, constants, functions = _cdef.parse(text)
    assert constants == {"SQW_A": 3, "SQW_B": -2.5e-3}
    assert functions == ["sqw_f", "sqw_g"]
    ffi = cffi.FFI()
    ffi.cdef(cdef)
    assert ffi.typeof("sqw_k").elements == {0: "SQW_K_A", 1: "SQW_K_B"}
    assert [f for f, _ in ffi.typeof("sqw_p").fields] == ["x", "y", "reserved"]
    assert ffi.typeof("sqw_p").fields[2][1].type.length == 3  # SQW_A written in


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


def test_dataclasses_are_frozen(paper):
    s = paper.steady(1.0)
    with pytest.raises(Exception):
        s.T = 2.0
    assert isinstance(s.branch, sqwell.Branch) and isinstance(s.stable, bool)


def _import_in(env_extra, code="import sqwell; print(sqwell.library_path)"):
    env = dict(os.environ, PYTHONPATH=os.path.join(TREE, "python"), **env_extra)
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          env=env, cwd="/", check=False)


def test_sqwell_library_wins_and_a_bad_one_is_an_error(tmp_path):
    lib = os.path.realpath(os.path.join(TREE, "build", "libsqwell.so"))
    r = _import_in({"SQWELL_LIBRARY": lib})
    assert r.returncode == 0 and r.stdout.strip() == lib, r.stderr
    r = _import_in({"SQWELL_LIBRARY": str(tmp_path / "nothing.so")})
    assert r.returncode != 0 and "SQWELL_LIBRARY" in r.stderr


def test_header_version_must_match_the_library(tmp_path):
    text = open(HEADER).read()
    bumped = re.sub(r"#define SQW_VERSION_MAJOR \d+", "#define SQW_VERSION_MAJOR 99", text)
    (tmp_path / "sqwell.h").write_text(bumped)
    r = _import_in({"SQWELL_HEADER": str(tmp_path / "sqwell.h")})
    assert r.returncode != 0 and "ImportError" in r.stderr and "version" in r.stderr


def test_issue_command_prints_the_cli_critical_temperature():
    # the "Done when" line of issue 13, run as a user would
    r = _import_in({}, "import sqwell; print(sqwell.Model().critical_point())")
    assert r.returncode == 0, r.stderr
    T_c = float(re.search(r"T_c=([^,]+),", r.stdout).group(1))
    cli = subprocess.run([os.path.join(TREE, "build", "sqwell"), "--format", "json", "critical"],
                         capture_output=True, text=True, check=True)
    assert T_c == float(re.search(r'"T_c": ([^,]+),', cli.stdout).group(1))


def test_an_installed_copy_outside_the_tree(tmp_path):
    # `make install` into a scratch prefix, the package copied as pip would
    # put it: SQWELL_LIBRARY finds the library and the header beside it
    import shutil
    prefix = tmp_path / "prefix"
    subprocess.run(["make", "-s", "--no-print-directory", "install", "PREFIX=%s" % prefix],
                   cwd=TREE, check=True, capture_output=True)
    site = tmp_path / "site"
    shutil.copytree(os.path.join(TREE, "python", "sqwell"), site / "sqwell",
                    ignore=shutil.ignore_patterns("__pycache__"))
    lib = str((prefix / "lib" / "libsqwell.so").resolve())
    env = {k: v for k, v in os.environ.items() if not k.startswith("SQWELL_")}
    env.update(PYTHONPATH=str(site), SQWELL_LIBRARY=lib, PYTHONDONTWRITEBYTECODE="1")
    code = ("import sqwell; print(sqwell.library_path); print(sqwell.header_path); "
            "print(repr(sqwell.Model().critical_point().T_c))")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env,
                       cwd=str(tmp_path), check=False)
    assert r.returncode == 0, r.stderr
    got_lib, got_header, T_c = r.stdout.split()
    assert got_lib == lib and os.path.samefile(got_header, prefix / "include" / "sqwell.h")
    assert float(T_c) == sqwell.Model().critical_point().T_c


def test_scalar_functions_need_no_numpy():
    # numpy is imported at first use: an interpreter without it (this
    # machine's pyenv python3 comes first on PATH and has only cffi) still
    # runs the issue's one-liner; the array functions then raise ImportError
    code = ("import sys; sys.modules['numpy'] = None; import sqwell; m = sqwell.Model(); "
            "print(repr(m.critical_point().T_c)); print(m.steady(1.0).branch.name)\n"
            "try:\n    m.flow_curve([1.0])\nexcept ImportError:\n    print('without-numpy')")
    r = _import_in({}, code)
    assert r.returncode == 0, r.stderr
    T_c, branch, last = r.stdout.split()
    assert float(T_c) == sqwell.Model().critical_point().T_c
    assert (branch, last) == ("UPPER", "without-numpy")
