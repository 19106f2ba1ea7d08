/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test_extremes.c - valid but extreme inputs, and GSL's error handler.
 *
 * Every result is within the stated accuracy (sampled against the plain
 * path) or a clear status: never NaN or Inf with a success code. */
#include <float.h>
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "harness.h"
#include "internal.h"

static sqw_model *model(double e, double lambda, double phi, sqw_method method) {
  return test_model(e, lambda, phi, SQW_NU12_PRINTED, method);
}

static int all_finite(const double *v, size_t n) {
  for (size_t i = 0; i < n; i++)
    if (!isfinite(v[i])) return 0;
  return 1;
}

/* T from 1e-4 to 1e6 and lambda from 1.001 to 10: fast against plain. */
static void extreme_T_and_lambda(void) {
  const double lambdas[] = {1.001, 1.01, 1.05, 5.0, 10.0};
  const double Ts[] = {1e-4, 3e-4, 1e-3, 1.0, 1e4, 1e5, 1e6};
  for (int i = 0; i < 5; i++) {
    sqw_model *f = model(0.99, lambdas[i], 0.01, SQW_METHOD_FAST);
    sqw_model *p = model(0.99, lambdas[i], 0.01, SQW_METHOD_PLAIN);
    for (int j = 0; j < 7; j++) {
      sqw_rates a, b;
      int sa = sqw_rates_eval(f, Ts[j], &a, NULL), sb = sqw_rates_eval(p, Ts[j], &b, NULL);
      CHECK(sa == SQW_OK && sb == SQW_OK, "rates lambda=%g T=%g: %d %d", lambdas[i], Ts[j], sa, sb);
      if (sa || sb) continue;
      CHECK(all_finite(&a.nu.value, 6), "finite");
      /* 1e-10 where the spec promises it, 1e-9 outside (README) */
      double tol = lambdas[i] >= 1.05 && lambdas[i] <= 5 && Ts[j] >= 1e-3 && Ts[j] <= 1e4 ? 1e-10 : 1e-9;
      CHECK_REL(a.nu.value, b.nu.value, tol, "nu lambda=%g T=%g", lambdas[i], Ts[j]);
      CHECK_REL(a.nu.d1, b.nu.d1, tol, "nu' lambda=%g T=%g", lambdas[i], Ts[j]);
      CHECK_REL(a.zeta.value, b.zeta.value, 1e-13, "zeta lambda=%g T=%g", lambdas[i], Ts[j]);
    }
    sqw_model_free(f);
    sqw_model_free(p);
  }
}

/* e from 0.01 to 1, phi from 1e-8 to just under 0.5: statuses, finiteness,
 * and the phi scaling at its ends. */
static void extreme_e_and_phi(void) {
  const double es[] = {0.01, 0.3, 0.7, 0.9, 0.999999, 1.0};
  for (int i = 0; i < 6; i++) {
    sqw_model *m = model(es[i], 1.5, 0.01, SQW_METHOD_FAST);
    sqw_critical c;
    sqw_error err;
    int st = sqw_critical_find(m, &c, &err);
    if (es[i] == 1.0)
      CHECK(st == SQW_ENOSOL && strstr(err.message, "e = 1"), "e = 1: no critical point");
    else
      CHECK(st == SQW_OK && all_finite(&c.T_c, 8), "critical at e=%g: status %d", es[i], st);
    for (double T = 1e-4; T <= 1e6; T *= 10) {
      sqw_steady s;
      sqw_stability stab;
      st = sqw_steady_eval(m, T, &s, NULL);
      CHECK(st == SQW_OK ? all_finite(&s.T, 7) : st == SQW_ENOSOL, "steady e=%g T=%g: %d", es[i], T, st);
      st = sqw_stability_eval(m, T, SQW_MATRIX_PAPER, &stab, NULL);
      CHECK(st == SQW_OK ? all_finite(&stab.eig[0].re, 6) : st == SQW_ENOSOL, "stability e=%g T=%g", es[i], T);
    }
    sqw_model_free(m);
  }
  sqw_model *a = model(0.95, 1.5, 1e-8, SQW_METHOD_FAST), *b = model(0.95, 1.5, 0.4999, SQW_METHOD_FAST);
  sqw_critical ca, cb;
  CHECK(sqw_critical_find(a, &ca, NULL) == SQW_OK && sqw_critical_find(b, &cb, NULL) == SQW_OK, "phi ends");
  CHECK_REL(ca.T_c, cb.T_c, 1e-10, "T_c independent of phi from 1e-8 to 0.4999");
  CHECK_REL(ca.gammadot_c / 1e-8, cb.gammadot_c / 0.4999, 1e-10, "gammadot_c ~ phi");
  sqw_model_free(a);
  sqw_model_free(b);
}

/* The ends of the accepted ranges work (fast against plain); beyond them
 * an input is SQW_EINVAL naming the parameter and the range. */
static void range_edges(void) {
  sqw_model *m = model(0.99, 1.5, 0.01, SQW_METHOD_FAST);
  sqw_model *p = model(0.99, 1.5, 0.01, SQW_METHOD_PLAIN);
  const double edges[] = {SQW_T_MIN, SQW_T_MAX};
  for (int i = 0; i < 2; i++) {
    sqw_rates a, b;
    CHECK(sqw_rates_eval(m, edges[i], &a, NULL) == SQW_OK && all_finite(&a.nu.value, 6), "rates at %g", edges[i]);
    CHECK(sqw_rates_eval(p, edges[i], &b, NULL) == SQW_OK, "plain rates at %g", edges[i]);
    CHECK_REL(a.nu.value, b.nu.value, 1e-9, "nu at T=%g", edges[i]);
    CHECK_REL(a.nu.d1, b.nu.d1, 1e-9, "nu' at T=%g", edges[i]);
  }
  const double beyond[] = {1e-300, 0.5 * SQW_T_MIN, 2 * SQW_T_MAX, 1e300, DBL_MAX};
  sqw_error err;
  for (int i = 0; i < 5; i++) {
    sqw_rates r;
    sqw_integrals I;
    sqw_steady s;
    CHECK(sqw_rates_eval(m, beyond[i], &r, &err) == SQW_EINVAL && strstr(err.message, "T = ") &&
              strstr(err.message, "need 1e-08 <= T <= 1000000000000"),
          "rates at T=%g: %s", beyond[i], err.message);
    CHECK(sqw_integrals_eval(m, beyond[i], &I, &err) == SQW_EINVAL, "integrals at T=%g", beyond[i]);
    CHECK(sqw_steady_eval(m, beyond[i], &s, &err) == SQW_EINVAL, "steady at T=%g", beyond[i]);
  }
  double gmax = sqwi_gammadot_max(m);
  sqw_bagnold b;
  CHECK(sqw_bagnold_eval(m, gmax, &b, NULL) == SQW_OK && all_finite(&b.T, 3), "Bagnold at gammadot_max");
  CHECK_REL(b.T, SQW_T_MAX, 1e-12, "gammadot_max has T_B = T_MAX");
  CHECK(sqw_bagnold_eval(m, 1.01 * gmax, &b, &err) == SQW_EINVAL && strstr(err.message, "gammadot"),
        "Bagnold beyond gammadot_max: %s", err.message);
  CHECK(sqw_bagnold_eval(m, DBL_MAX, &b, &err) == SQW_EINVAL, "Bagnold at DBL_MAX");
  /* small shear rates: T_B and dT_B scale as gammadot^2, eta_B as gammadot,
   * to the last digit while they are normal numbers; below, SQW_ERANGE
   * (never a subnormal with fewer digits, or a 0) */
  sqw_bagnold b1;
  CHECK(sqw_bagnold_eval(m, 1, &b1, NULL) == SQW_OK, "Bagnold at 1");
  double gmin = 1.1 * sqrt(DBL_MIN / fmin(b1.T, b1.dT));
  CHECK(sqw_bagnold_eval(m, gmin, &b, &err) == SQW_OK, "Bagnold at %g: %s", gmin, err.message);
  CHECK_REL(b.T, b1.T * gmin * gmin, 4e-16, "T_B at %g", gmin);
  CHECK_REL(b.dT, b1.dT * gmin * gmin, 4e-16, "dT_B at %g", gmin);
  CHECK_REL(b.eta, b1.eta * gmin, 4e-16, "eta_B at %g", gmin);
  const double tiny[] = {gmin / 1.2, 1e-160, 1e-300, 4.9e-324};
  for (int i = 0; i < 4; i++)
    CHECK(sqw_bagnold_eval(m, tiny[i], &b, &err) == SQW_ERANGE && strstr(err.message, "not representable"),
          "Bagnold at %g: %d %s", tiny[i], err.status, err.message);
  sqw_steady s[2];
  size_t n;
  CHECK(sqw_steady_find(m, 1e200, s, 2, &n, &err) == SQW_EINVAL && strstr(err.message, "gammadot"), "shear 1e200");
  CHECK(sqw_steady_find(m, 0.1 * gmax, s, 2, &n, &err) == SQW_OK && n == 2 && all_finite(&s[0].T, 7),
        "shear at 0.1 gammadot_max: %s", err.message);
  sqw_evolve_point pts[4];
  size_t np;
  sqw_evolve_stop why;
  sqw_evolve_opts o = {.gammadot = 0.03, .T0 = 1, .dP0 = 3.5, .Pxy0 = 0, .tmax = 10, .steady_tol = 0}; /* dP0 > 3 T0: Pyy < 0 */
  CHECK(sqw_evolve_run(m, &o, pts, 4, &np, &why, &err) == SQW_EINVAL && strstr(err.message, "dP0"), "dP0 unrealizable");
  o.dP0 = 0;
  o.Pxy0 = 1.01; /* |Pxy| > sqrt(Pxx Pyy) = T */
  CHECK(sqw_evolve_run(m, &o, pts, 4, &np, &why, &err) == SQW_EINVAL && strstr(err.message, "Pxy0"), "Pxy0 unrealizable");
  o.Pxy0 = 0;
  o.tmax = 1e300;
  CHECK(sqw_evolve_run(m, &o, pts, 4, &np, &why, &err) == SQW_EINVAL && strstr(err.message, "tmax"), "tmax absurd");
  sqw_model_free(m);
  sqw_model_free(p);
  sqw_params q;
  sqw_params_default(&q);
  sqw_model *x;
  q.lambda = 1.01 * SQW_LAMBDA_MAX;
  CHECK(sqw_model_new(&q, &x, &err) == SQW_EINVAL && strstr(err.message, "lambda"), "lambda absurd");
  sqw_params_default(&q);
  q.phi = 0.5 * SQW_PHI_MIN;
  CHECK(sqw_model_new(&q, &x, &err) == SQW_EINVAL && strstr(err.message, "phi"), "phi absurdly small");
}

/* The library never lets GSL's handler fire and never replaces it: with
 * a counting handler installed, every failure path leaves the count at 0
 * and the handler in place. */
static int gsl_calls;
static void counting_handler(const char *reason, const char *file, int line, int err) {
  (void)reason;
  (void)file;
  (void)line;
  (void)err;
  gsl_calls++;
}

static void gsl_handler_untouched(void) {
  gsl_error_handler_t *old = gsl_set_error_handler(counting_handler);
  sqw_model *m = model(0.99, 1.5, 0.01, SQW_METHOD_FAST);
  sqw_model *p = model(0.99, 1.5, 0.01, SQW_METHOD_PLAIN);
  const double bad[] = {0, -1, NAN, INFINITY, -INFINITY, 1e-300, 1e300};
  sqw_error err;
  for (int i = 0; i < 7; i++) {
    sqw_rates r;
    sqw_steady s[2];
    sqw_stability stab;
    sqw_bagnold b;
    size_t n;
    int ps[1];
    sqw_rates_eval(m, bad[i], &r, &err);
    sqw_rates_eval(p, bad[i], &r, &err);
    sqw_steady_eval(m, bad[i], s, &err);
    sqw_stability_eval(m, bad[i], SQW_MATRIX_PAPER, &stab, &err);
    sqw_steady_find(m, bad[i], s, 2, &n, &err);
    sqw_bagnold_eval(m, bad[i], &b, &err);
    sqw_flow_curve_eval(m, &bad[i], 1, s, ps, &err);
    sqw_evolve_opts o = {.gammadot = bad[i], .T0 = 1, .dP0 = 0, .Pxy0 = 0, .tmax = 10, .steady_tol = 0};
    sqw_evolve_point pts[4];
    size_t np;
    sqw_evolve_stop why;
    sqw_evolve_run(m, &o, pts, 4, &np, &why, &err);
    o.gammadot = 0.01; /* below gammadot_c: runs cold */
    o.T0 = 1;
    o.tmax = 1e7;
    sqw_evolve_run(m, &o, pts, 4, &np, &why, &err);
    sqw_params q = {.e = bad[i], .lambda = bad[i], .phi = bad[i], .nu12 = SQW_NU12_PRINTED, .method = SQW_METHOD_FAST};
    sqw_model *x = NULL;
    sqw_model_new(&q, &x, &err);
    sqw_model_free(x);
  }
  sqw_model *el = model(1.0, 1.5, 0.01, SQW_METHOD_FAST);
  sqw_critical c;
  sqw_critical_find(el, &c, &err);
  sqw_model_free(el);
  CHECK(gsl_calls == 0, "GSL's handler was called %d times", gsl_calls);
  CHECK(gsl_set_error_handler(old) == counting_handler, "the caller's handler is still installed");
  sqw_model_free(m);
  sqw_model_free(p);
}

/* The plain path's evolve: a step costs 7 rates evaluations (6 stages of
 * the Runge-Kutta-Fehlberg step and the steady-state residual; a residual
 * that evaluated the rates a second time made it 8), read from the
 * budget's message against the measured cost of one rates evaluation. */
static void plain_evolve_cost(void) {
  sqw_model *p = model(0.99, 1.5, 0.01, SQW_METHOD_PLAIN);
  sqw_rates r;
  long per_rates = 0;
  CHECK(sqwi_rates_n(p, 1, 0, &r, &per_rates) == SQW_OK && per_rates > 1000, "plain rates: %ld", per_rates);
  sqw_evolve_opts o = {.gammadot = 0.03, .T0 = 1, .tmax = 10};
  sqw_evolve_point pts[16];
  size_t n = 0;
  sqw_evolve_stop why;
  sqw_error err = {0};
  int st = sqw_evolve_run(p, &o, pts, 16, &n, &why, &err);
  long steps = 0, evals = 0;
  CHECK(st == SQW_ENOCONV && sscanf(err.message, "evolve: %ld steps, %ld evaluations", &steps, &evals) == 2 &&
            steps > 0,
        "plain evolve: %d %s", st, err.message);
  double per_step = (double)evals / (double)(steps > 0 ? steps : 1) / (double)per_rates;
  CHECK(per_step > 6.5 && per_step < 7.5, "plain evolve: %.2f rates evaluations a step", per_step);
  sqw_model_free(p);
}

void suite_extremes(void) {
  plain_evolve_cost();
  extreme_T_and_lambda();
  extreme_e_and_phi();
  range_edges();
  gsl_handler_untouched();
}
