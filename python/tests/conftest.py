# SPDX-License-Identifier: GPL-3.0-or-later
"""Shared fixtures: the package from this tree and the CLI beside it.

The CLI (build/sqwell, or SQWELL_CLI) is the independent route to the same
C library: its --format json prints every double with 17 significant
digits, which round-trips, so agreement is tested bitwise (==)."""

import json
import os
import subprocess
import sys

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))  # python/, ahead of any installed copy

import sqwell  # noqa: E402

TREE = os.path.normpath(os.path.join(HERE, "..", ".."))
CLI = os.environ.get("SQWELL_CLI", os.path.join(TREE, "build", "sqwell"))

# parameter sets: the paper's, one far from it (derived K12), the oracle path
PARAMS = [
    dict(),
    dict(e=0.9, lambda_=2.0, phi=0.05, nu12="derived"),
    dict(e=0.95, lambda_=1.2, phi=0.002, method="plain"),
]


def cli_flags(kw):
    flags = []
    for k, v in kw.items():
        flags += ["--" + k.rstrip("_"), repr(v) if isinstance(v, float) else str(v)]
    return flags


def run_cli(kw, *args):
    """The CLI's JSON for the Model parameters kw and the command args."""
    if not os.access(CLI, os.X_OK):
        pytest.fail("the CLI %s is missing: run make first" % CLI)
    r = subprocess.run([CLI, *cli_flags(kw), "--format", "json", *map(str, args)],
                       capture_output=True, text=True, check=False)
    assert r.returncode == 0, r.stderr
    return json.loads(r.stdout)


def param_id(v):
    if isinstance(v, dict):
        return ",".join("%s=%s" % i for i in v.items()) or "paper"
    return None


@pytest.fixture(params=PARAMS, ids=param_id)
def kw(request):
    return request.param


@pytest.fixture(scope="session")
def models():
    cache = {}

    def get(kw):
        key = tuple(sorted(kw.items()))
        if key not in cache:
            cache[key] = sqwell.Model(**kw)
        return cache[key]
    return get


@pytest.fixture(scope="session")
def paper():
    return sqwell.Model()


def c_program(source, tmp_path, name="prog"):
    """An executable compiled from C source against this tree's headers and
    build/libsqwell.so: the C side of a bitwise comparison."""
    src = tmp_path / (name + ".c")
    src.write_text(source)
    exe = tmp_path / name
    build = os.path.join(TREE, "build")
    r = subprocess.run(["cc", "-std=c11", "-D_XOPEN_SOURCE=700", "-I", os.path.join(TREE, "include"),
                        "-o", str(exe), str(src), "-L", build, "-lsqwell",
                        "-Wl,-rpath," + build, "-lm", "-pthread"],
                       capture_output=True, text=True, check=False)
    assert r.returncode == 0, r.stderr
    return str(exe)


def odd_number(abc, exc):
    """An instance of a registered subclass of abc (numbers.Integral or
    numbers.Real) whose __int__, __index__ and __float__ raise exc, with
    the default repr (an address, which tells nothing of a value): a
    number of the numbers tower that no conversion can read."""
    def fail(self, *args):
        raise exc

    ns = {m: (lambda self, *args: NotImplemented) for m in abc.__abstractmethods__}
    ns.update(__int__=fail, __index__=fail, __float__=fail, __hash__=object.__hash__)
    return type("Odd" + abc.__name__, (abc,), ns)()
