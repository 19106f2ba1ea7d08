/* test_fastpath.c - the fast path (tables) against the plain adaptive 2D
 * path, its oracle: maximum relative deviation 1e-10 over lambda in
 * [1.05, 5], T in [1e-3, 1e4]. */
#include <math.h>

#include "harness.h"
#include "internal.h"

static sqw_model *model(double lambda, sqw_method method) {
  return test_model(0.99, lambda, 0.01, SQW_NU12_PRINTED, method);
}

/* Deviation relative to the value, or to the size of the value's family
 * (value, d1, d2 of one integral scaled by T^j) where it crosses zero. */
static double deviation(const sqw_fn3 *f, const sqw_fn3 *g, double T, int j) {
  double v[3] = {f->value, f->d1, f->d2}, w[3] = {g->value, g->d1, g->d2};
  double size = fmax(fabs(w[0]), fmax(fabs(w[1] * T), fabs(w[2] * T * T)));
  double scale = j == 0 ? 1 : (j == 1 ? T : T * T);
  return fabs(v[j] - w[j]) / fmax(fabs(w[j]), 1e-6 * size / scale);
}

static void fast_vs_plain(void) {
  const double lambdas[] = {1.05, 1.2, 1.5, 2.0, 3.0, 5.0};
  double worst = 0;
  for (int i = 0; i < 6; i++) {
    sqw_model *f = model(lambdas[i], SQW_METHOD_FAST);
    sqw_model *p = model(lambdas[i], SQW_METHOD_PLAIN);
    CHECK(f->fast != NULL, "fast tables built for lambda=%g", lambdas[i]);
    /* 37 temperatures, deliberately off the tables' nodes */
    for (int t = 0; t <= 36; t++) {
      double T = 1e-3 * pow(1e7, (t + 0.37) / 37.37);
      sqw_integrals a, b;
      CHECK(sqw_integrals_eval(f, T, &a, NULL) == SQW_OK, "fast status");
      CHECK(sqw_integrals_eval(p, T, &b, NULL) == SQW_OK, "plain status");
      const sqw_fn3 *fa[4] = {&a.zeta1, &a.nu0, &a.nu11, &a.nu12};
      const sqw_fn3 *fb[4] = {&b.zeta1, &b.nu0, &b.nu11, &b.nu12};
      for (int k = 0; k < 4; k++)
        for (int j = 0; j < 3; j++) {
          double d = deviation(fa[k], fb[k], T, j);
          if (d > worst) worst = d;
          CHECK(d <= 1e-10, "fast vs plain: integral %d d^%d lambda=%g T=%g dev %.2e", k, j,
                lambdas[i], T, d);
        }
    }
    sqw_model_free(f);
    sqw_model_free(p);
  }
  fprintf(stderr, "  fast vs plain: max deviation %.2e\n", worst);
}

/* Outside the level-2 table the level-1 integral serves, as accurately. */
static void outside_the_table(void) {
  sqw_model *f = model(1.5, SQW_METHOD_FAST), *p = model(1.5, SQW_METHOD_PLAIN);
  const double Ts[] = {2e-4, 6e-4, 2e4, 3e5};
  for (int i = 0; i < 4; i++) {
    sqw_rates a, b;
    CHECK(sqw_rates_eval(f, Ts[i], &a, NULL) == SQW_OK && sqw_rates_eval(p, Ts[i], &b, NULL) == SQW_OK,
          "status T=%g", Ts[i]);
    CHECK_REL(a.nu.value, b.nu.value, 1e-10, "nu T=%g", Ts[i]);
    CHECK_REL(a.nu.d1, b.nu.d1, 1e-10, "nu' T=%g", Ts[i]);
    CHECK_REL(a.nu.d2, b.nu.d2, 1e-9, "nu'' T=%g", Ts[i]);
    CHECK_REL(a.zeta.value, b.zeta.value, 1e-14, "zeta T=%g", Ts[i]);
  }
  /* level 1 against level 2 inside the table */
  for (double T = 0.0013; T < 1e4; T *= 7.3) {
    sqw_fn3 d[3], t[3];
    sqw_outer_fast_direct(f, T, 2, d, NULL);
    sqw_outer_fast(f, T, 2, t, NULL);
    for (int k = 0; k < 3; k++) CHECK_REL(t[k].value, d[k].value, 1e-11, "level 2 vs 1, k=%d T=%g", k, T);
  }
  sqw_model_free(f);
  sqw_model_free(p);
}

static void critical_point_fast_vs_plain(void) {
  sqw_model *f = model(1.5, SQW_METHOD_FAST), *p = model(1.5, SQW_METHOD_PLAIN);
  sqw_critical a, b;
  CHECK(sqw_critical_point(f, &a, NULL) == SQW_OK && sqw_critical_point(p, &b, NULL) == SQW_OK, "status");
  CHECK_REL(a.T_c, b.T_c, 1e-10, "T_c");
  CHECK_REL(a.gammadot_c, b.gammadot_c, 1e-12, "gammadot_c");
  CHECK_REL(a.C1, b.C1, 1e-8, "C1");
  CHECK_REL(a.T_lb, b.T_lb, 1e-10, "T_lb");
  CHECK_REL(a.T_nu0, b.T_nu0, 1e-10, "T_nu0");
  sqw_model_free(f);
  sqw_model_free(p);
}

void suite_fastpath(void) {
  fast_vs_plain();
  outside_the_table();
  critical_point_fast_vs_plain();
}
