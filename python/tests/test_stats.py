# SPDX-License-Identifier: GPL-3.0-or-later
"""sqwell.series_stats, series_discard, blocking: the C results bit for
bit (a C program on the same doubles), and known truths of synthetic
series (iid: tau = 1/2; AR(1): tau = (1 + a) / (2 (1 - a)))."""

import subprocess

import numpy as np
import pytest

import sqwell
from conftest import c_program

C_STATS = r'''
#include <stdio.h>
#include <stdlib.h>
#include "sqwell.h"
/* argv: file of doubles, n, discard (-1: detect) */
int main(int argc, char **argv) {
  size_t n = strtoull(argv[2], 0, 10);
  double *x = malloc(n * sizeof *x);
  FILE *f = fopen(argv[1], "rb");
  if (!f || fread(x, sizeof *x, n, f) != n) return 9;
  long d = atol(argv[3]);
  sqw_series_stats s;
  sqw_error e;
  int st = sqw_series_stats_eval(x, n, d < 0 ? SQW_SERIES_DETECT : (size_t)d, &s, &e);
  if (st) { printf("status %d %s\n", st, e.message); return 0; }
  printf("%zu %zu %.17g %.17g %.17g %.17g %.17g %.17g %.17g %d %d %.17g %.17g %.17g\n", s.n,
         s.discard, s.mean, s.err, s.err_err, s.err_naive, s.tau, s.tau_err, s.n_eff,
         s.converged, s.level, s.n_needed, s.err_estimate, s.n_eff_model);
  size_t dd;
  st = sqw_series_discard_find(x, n, &dd, &e);
  printf("discard %d %zu\n", st, st ? 0 : dd);
  double lev[64], lerr[64];
  size_t nl;
  st = sqw_series_blocking_eval(x, n, lev, lerr, 64, &nl, &e);
  printf("levels %d %zu\n", st, st ? 0 : nl);
  for (size_t j = 0; !st && j < nl; j++) printf("%.17g %.17g\n", lev[j], lerr[j]);
  return 0;
}
'''

FIELDS = ("n", "discard", "mean", "err", "err_err", "err_naive", "tau", "tau_err", "n_eff",
          "converged", "level", "n_needed", "err_estimate", "n_eff_model")


def ar1(n, a, seed, start=0.0):
    rng = np.random.default_rng(seed)
    z = rng.standard_normal(n)
    x = np.empty(n)
    prev = start
    for i in range(n):  # the recursion, exactly: no filter shortcut
        prev = a * prev + z[i]
        x[i] = prev
    return x


@pytest.fixture(scope="module")
def cprog(tmp_path_factory):
    return c_program(C_STATS, tmp_path_factory.mktemp("stats"), "stats")


def _c_results(cprog, x, discard, tmp_path):
    path = tmp_path / "x.bin"
    x.astype(np.float64).tofile(path)
    out = subprocess.run([cprog, str(path), str(x.size), str(-1 if discard is None else discard)],
                         capture_output=True, text=True, check=True).stdout.splitlines()
    return out


@pytest.mark.parametrize("a,n,discard,seed", [
    (0.0, 4096, 0, 1), (0.9, 20000, None, 2), (0.5, 1000, 100, 3), (0.99, 3000, None, 4),
])
def test_equal_to_the_c_calls_bitwise(cprog, tmp_path, a, n, discard, seed):
    x = ar1(n, a, seed, start=30.0)  # a transient for the detection to find
    c = _c_results(cprog, x, discard, tmp_path)
    s = sqwell.series_stats(x, discard=discard)
    assert isinstance(s, sqwell.SeriesStats) and isinstance(s.converged, bool)
    vals = c[0].split()
    for f, v in zip(FIELDS, vals):
        got = getattr(s, f)
        want = float(v) if "." in v or "e" in v or "n" in v.lower() else int(v)
        assert (got if f != "converged" else int(got)) == want, f
    st, d = map(int, c[1].split()[1:])
    assert st == 0 and sqwell.series_discard(x) == d
    st, nl = map(int, c[2].split()[1:])
    lev, lerr = sqwell.blocking(x)
    want = np.array([[float(u) for u in line.split()] for line in c[3:3 + nl]])
    assert st == 0 and lev.shape == (nl,) and np.array_equal(lev, want[:, 0])
    assert np.array_equal(lerr, want[:, 1])
    if discard is None:
        assert s.discard == d


def test_known_truths_iid_and_ar1():
    # iid: mean and naive error are numpy's; tau = 1/2; blocking agrees
    x = np.random.default_rng(7).standard_normal(1 << 16)
    s = sqwell.series_stats(x, discard=0)
    assert s.n == x.size and s.mean == pytest.approx(np.mean(x), rel=1e-12, abs=1e-15)
    assert s.err_naive == pytest.approx(np.std(x, ddof=1) / np.sqrt(x.size), rel=1e-3)
    assert abs(s.tau - 0.5) < 4 * s.tau_err
    assert abs(s.err - s.err_naive) < 4 * s.err_err
    # AR(1), a = 0.8: tau_int = (1 + a) / (2 (1 - a)) = 4.5
    y = ar1(1 << 16, 0.8, 11)
    t = sqwell.series_stats(y, discard=0)
    assert abs(t.tau - 4.5) < 4 * t.tau_err, (t.tau, t.tau_err)
    true_err = np.sqrt(2 * 4.5 / y.size) / np.sqrt(1 - 0.8 ** 2)
    assert t.converged and abs(t.err - true_err) < 4 * t.err_err


def test_bad_series_are_named():
    with pytest.raises(sqwell.InvalidArgument, match=r"^x\[2\]"):
        sqwell.series_stats([1.0, 2.0, np.nan, 4.0])
    for bad in (["a"], np.ones((2, 2)), 3.0, [1 + 1j]):
        with pytest.raises(TypeError, match="^x must be"):
            sqwell.series_stats(bad)
    for f in (sqwell.series_stats, sqwell.series_discard):
        with pytest.raises(sqwell.InvalidArgument,
                           match=r"^len\(x\) = 3 is out of range: need len\(x\) >= 4"):
            f([1.0, 2.0, 3.0])
    with pytest.raises(sqwell.InvalidArgument, match="^discard"):
        sqwell.series_stats(np.ones(10), discard=-1)
    with pytest.raises(TypeError, match="^discard"):
        sqwell.series_stats(np.ones(10), discard=2.5)
