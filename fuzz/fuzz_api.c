/* fuzz_api.c - libFuzzer harness of the API entry points with arbitrary
 * doubles (raw bit patterns: NaN, Inf, denormals, huge values included).
 *
 * The oracle: no crash, no sanitizer report, and a success status only
 * with finite results.  The first byte picks the entry point. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "sqwell.h"

static sqw_model *shared; /* the paper's parameters, fast path */

int LLVMFuzzerInitialize(int *argc, char ***argv) {
  (void)argc;
  (void)argv;
  sqw_params p;
  sqw_params_default(&p);
  if (sqw_model_new(&p, &shared, NULL)) abort();
  return 0;
}

static void finite_or_die(const double *v, size_t n) {
  for (size_t i = 0; i < n; i++)
    if (!isfinite(v[i])) abort();
}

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
  case 0: { /* any parameters, straight into the checks */
    sqw_params p = {d[0], d[1], d[2], (sqw_nu12_convention)(data[0] / 10 % 3),
                    (sqw_method)(data[0] / 30 % 3)};
    sqw_model *m = NULL;
    st = sqw_model_new(&p, &m, &err);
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
    if (sqw_steady_at_T(shared, d[0], &s, &err) == SQW_OK) finite_or_die(&s.T, 7);
    break;
  }
  case 3: {
    sqw_stability s;
    if (sqw_stability_at_T(shared, d[0], (sqw_matrix)(data[0] / 10 % 3), &s, &err) == SQW_OK)
      finite_or_die(&s.eig[0].re, 6);
    break;
  }
  case 4: {
    sqw_steady s[16];
    size_t n;
    if (sqw_shear_states(shared, d[0], s, 16, &n, &err) == SQW_OK)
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
    if (sqw_flow_curve(shared, d, nd < 5 ? nd : 5, s, ps, &err) == SQW_OK)
      for (size_t i = 0; i < (nd < 5 ? nd : 5); i++)
        if (ps[i] == SQW_OK) finite_or_die(&s[i].T, 7);
    break;
  }
  case 7: { /* transients, with a bounded time */
    sqw_evolve_opts o = {d[0], d[1], d[2], d[3], fmin(fabs(d[4]), 1e3), 0};
    if (isnan(d[4])) o.tmax = d[4];
    sqw_evolve_point pts[16];
    size_t n;
    sqw_evolve_stop why;
    if (sqw_evolve(shared, &o, pts, 16, &n, &why, &err) == SQW_OK)
      for (size_t i = 0; i < n; i++) finite_or_die(&pts[i].t, 4);
    break;
  }
  case 8: { /* valid but extreme parameters, fast path: critical point */
    sqw_params p = {squash(d[0], 0.01, 1), squash(d[1], 1.001, 10), squash(d[2], 1e-8, 0.4999),
                    SQW_NU12_PRINTED, SQW_METHOD_FAST};
    sqw_model *m = NULL;
    if (sqw_model_new(&p, &m, &err) == SQW_OK) {
      sqw_critical c;
      if (sqw_critical_point(m, &c, &err) == SQW_OK) finite_or_die(&c.T_c, 8);
      sqw_rates r;
      if (sqw_rates_eval(m, squash(d[3], 1e-4, 1e6), &r, &err) == SQW_OK) finite_or_die(&r.nu.value, 6);
    }
    sqw_model_free(m);
    break;
  }
  default: {
    sqw_fn3 f;
    if (sqw_zeta1_quadrature(shared, d[0], &f, &err) == SQW_OK) finite_or_die(&f.value, 3);
    (void)sqw_strerror((int)data[0] - 128);
  }
  }
  return 0;
}
