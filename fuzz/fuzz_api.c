/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fuzz_api.c - libFuzzer harness of the API entry points with arbitrary
 * doubles (raw bit patterns: NaN, Inf, denormals, huge values included).
 *
 * The oracle: no crash, no sanitizer report, and a success status only
 * with finite results.  The first byte picks the entry point.
 *
 * Building a fast-path model (its tables) costs some 300 ms under the
 * sanitizers, so arbitrary parameters only go through the checks and a
 * plain-path model (no tables); the computations at extreme parameters use
 * a fixed pool of models at the edges of the accepted ranges, built once. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h" /* sqwi_zeta1_quadrature, the oracle of the closed form */

static sqw_model *shared; /* the paper's parameters, fast path */
/* e, lambda, phi at the edges: elastic, strongly inelastic, narrow and
 * wide wells, the densest and the most dilute gas */
static const double pool_params[][3] = {
    {1, 1.5, 0.01}, {0.01, 1.5, 0.01}, {0.99, 1.001, 0.01}, {0.99, 10, 0.01},
    {0.99, 1.5, 0.4999}, {0.99, 1.5, 1e-8}, {0.5, 1.05, 0.3}};
#define NPOOL (sizeof pool_params / sizeof pool_params[0])
static sqw_model *pool[NPOOL];

int LLVMFuzzerInitialize(int *argc, char ***argv) {
  (void)argc;
  (void)argv;
  sqw_params p;
  sqw_params_default(&p);
  if (sqw_model_new(&p, &shared, NULL)) abort();
  for (size_t i = 0; i < NPOOL; i++) {
    p.e = pool_params[i][0];
    p.lambda = pool_params[i][1];
    p.phi = pool_params[i][2];
    if (sqw_model_new(&p, &pool[i], NULL)) abort();
  }
  return 0;
}

static void finite_or_die(const double *v, size_t n) {
  for (size_t i = 0; i < n; i++)
    if (!isfinite(v[i])) abort();
}

/* One first byte in 25 (150..159): the costly region of cases 4 and 7, where T > 1e4 is
 * outside the fast path's tables and each T costs ~300 integrand
 * evaluations instead of one.  The other inputs are mapped below it. */
static int rare(const uint8_t *data) { return data[0] / 10 == 15; }

/* Maps an arbitrary double into [lo, hi] when it is finite (to reach
 * valid-but-extreme inputs), keeps it as it is otherwise. */
static double squash(double x, double lo, double hi) {
  if (!isfinite(x)) return x;
  double f = fabs(fmod(x, 1.0));
  return lo + (hi - lo) * f;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  if (size < 1 + 8) return 0;
  double d[6] = {0};
  size_t nd = (size - 1) / 8;
  if (nd > 6) nd = 6;
  memcpy(d, data + 1, nd * 8);
  sqw_error err;
  int st;
  switch (data[0] % 10) {
  case 0: { /* any parameters, straight into the checks; a model only on
               the plain path (the method byte still reaches the check) */
    sqw_params p = {d[0], d[1], d[2], (sqw_nu12_convention)(data[0] / 10 % 3),
                    (sqw_method)(data[0] / 30 % 3)};
    sqw_model *m = NULL;
    st = sqw_params_check(&p, &err);
    if (p.method == SQW_METHOD_FAST) p.method = SQW_METHOD_PLAIN;
    if (st == SQW_OK) st = sqw_model_new(&p, &m, &err);
    if (st == SQW_OK) {
      sqw_bagnold b;
      if (sqw_bagnold_eval(m, d[3], &b, &err) == SQW_OK) finite_or_die(&b.T, 3);
    }
    sqw_model_free(m);
    break;
  }
  case 1: {
    sqw_rates r;
    if (sqw_rates_eval(shared, d[0], &r, &err) == SQW_OK) finite_or_die(&r.nu.value, 6);
    sqw_integrals I;
    if (sqw_integrals_eval(shared, d[0], &I, &err) == SQW_OK) finite_or_die(&I.zeta1.value, 12);
    break;
  }
  case 2: {
    sqw_steady s;
    if (sqw_steady_eval(shared, d[0], &s, &err) == SQW_OK) finite_or_die(&s.T, 7);
    break;
  }
  case 3: {
    sqw_stability s;
    if (sqw_stability_eval(shared, d[0], (sqw_matrix)(data[0] / 10 % 3), &s, &err) == SQW_OK)
      finite_or_die(&s.eig[0].re, 6);
    break;
  }
  case 4: {
    sqw_steady s[16];
    size_t n;
    if (!rare(data) && d[0] > 1) d[0] = squash(d[0], 0, 1); /* a cold upper state */
    if (sqw_steady_find(shared, d[0], s, 16, &n, &err) == SQW_OK)
      for (size_t i = 0; i < n; i++) finite_or_die(&s[i].T, 7);
    break;
  }
  case 5: {
    sqw_bagnold b;
    if (sqw_bagnold_eval(shared, d[0], &b, &err) == SQW_OK) finite_or_die(&b.T, 3);
    break;
  }
  case 6: {
    sqw_steady s[5];
    int ps[5];
    if (sqw_flow_curve_eval(shared, d, nd < 5 ? nd : 5, s, ps, &err) == SQW_OK)
      for (size_t i = 0; i < (nd < 5 ? nd : 5); i++)
        if (ps[i] == SQW_OK) finite_or_die(&s[i].T, 7);
    break;
  }
  case 7: { /* transients, with a bounded time, also at e = 1 (runs hot) */
    sqw_evolve_opts o = {d[0], d[1], d[2], d[3], fmin(fabs(d[4]), 10), 0};
    if (isnan(d[4])) o.tmax = d[4];
    if (!rare(data) && o.T0 > 1e4) o.T0 = squash(o.T0, 0.02, 1e4);
    if (!rare(data) && o.gammadot > 0.3) o.gammadot = squash(o.gammadot, 0, 0.3);
    sqw_evolve_point pts[16];
    size_t n;
    sqw_evolve_stop why;
    if (sqw_evolve_run(data[0] / 10 % 2 ? pool[0] : shared, &o, pts, 16, &n, &why, &err) == SQW_OK) {
      if (n < 2 || n > 16 || why > SQW_STOP_HOT) abort();
      for (size_t i = 0; i < n; i++) finite_or_die(&pts[i].t, 4);
      if (!(pts[n - 1].T >= SQW_T_MIN && pts[n - 1].T <= SQW_T_MAX)) abort();
    }
    break;
  }
  case 8: { /* extreme parameters (the pool): critical point, rates, shear */
    sqw_model *m = pool[data[0] / 10 % NPOOL];
    sqw_critical c;
    if (sqw_critical_find(m, &c, &err) == SQW_OK) finite_or_die(&c.T_c, 8);
    sqw_rates r;
    if (sqw_rates_eval(m, d[3], &r, &err) == SQW_OK) finite_or_die(&r.nu.value, 6);
    if (sqw_rates_eval(m, squash(d[4], 1e-8, 1e12), &r, &err) == SQW_OK) finite_or_die(&r.nu.value, 6);
    sqw_steady s[16];
    size_t n;
    if (!rare(data) && d[5] > 1) d[5] = squash(d[5], 0, 1);
    if (sqw_steady_find(m, d[5], s, 16, &n, &err) == SQW_OK)
      for (size_t i = 0; i < n; i++) finite_or_die(&s[i].T, 7);
    break;
  }
  default: {
    sqw_fn3 f;
    if (sqwi_zeta1_quadrature(shared, d[0], &f, &err) == SQW_OK) finite_or_die(&f.value, 3);
    (void)sqw_strerror((int)data[0] - 128);
  }
  }
  return 0;
}
