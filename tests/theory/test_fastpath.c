/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test_fastpath.c - the fast path (tables) against the plain adaptive 2D
 * path, its oracle: maximum relative deviation 1e-10 over lambda in
 * [1.05, 5], T in [1e-3, 1e4] (measured: 3.3e-12); level 2 (the moments
 * tabulated in T, sampled by the trapezoidal rule on a fixed grid)
 * against level 1 (adaptive quadrature of the same inner-integral series)
 * over the whole accepted range of T. */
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

/* Fast against plain for each lambda at nT temperatures spread
 * log-uniformly over [Tlo, Tlo * span], off the tables' nodes; every
 * integral and the derivative orders below nj, to 1e-10.  Returns the
 * worst deviation. */
static double fast_vs_plain_over(const char *what, const double *lambdas, int nl, double Tlo,
                                 double span, int nT, int nj) {
  double worst = 0;
  for (int i = 0; i < nl; i++) {
    sqw_model *f = model(lambdas[i], SQW_METHOD_FAST);
    sqw_model *p = model(lambdas[i], SQW_METHOD_PLAIN);
    CHECK(f && p && f->fast != NULL, "%s: fast tables built for lambda=%.17g", what, lambdas[i]);
    int step = (int)(nT / test_scaled(nT, 4)); /* every step-th T (valgrind: thinned) */
    for (int t = 0; t < nT && f && p; t += step) {
      double T = Tlo * pow(span, (t + 0.37) / (nT + 0.37));
      sqw_integrals a, b;
      CHECK(sqw_integrals_eval(f, T, &a, NULL) == SQW_OK, "%s: fast status T=%g", what, T);
      CHECK(sqw_integrals_eval(p, T, &b, NULL) == SQW_OK, "%s: plain status T=%g", what, T);
      const sqw_fn3 *fa[4] = {&a.zeta1, &a.nu0, &a.nu11, &a.nu12};
      const sqw_fn3 *fb[4] = {&b.zeta1, &b.nu0, &b.nu11, &b.nu12};
      for (int k = 0; k < 4; k++)
        for (int j = 0; j < nj; j++) {
          double d = deviation(fa[k], fb[k], T, j);
          if (d > worst) worst = d;
          CHECK(d <= 1e-10, "%s: integral %d d^%d lambda=%.17g T=%g dev %.2e", what, k, j,
                lambdas[i], T, d);
        }
    }
    sqw_model_free(f);
    sqw_model_free(p);
  }
  fprintf(stderr, "  %s: max deviation %.2e\n", what, worst);
  return worst;
}

static void fast_vs_plain(void) {
  const double lambdas[] = {1.05, 1.2, 1.5, 2.0, 3.0, 5.0};
  fast_vs_plain_over("fast vs plain", lambdas, 6, 1e-3, 1e7, 37, 3);
}

/* The thinnest and the widest accepted wells, over most of the T range,
 * values and first derivatives (measured: 4.0e-13 at SQW_LAMBDA_MIN,
 * 3.6e-12 at SQW_LAMBDA_MAX; before the inner integrals took out their
 * hard-sphere parts below c_lambda, 5.7e-10 at SQW_LAMBDA_MIN). */
static void extreme_wells(void) {
  const double lambdas[] = {SQW_LAMBDA_MIN, SQW_LAMBDA_MAX};
  fast_vs_plain_over("extreme wells, fast vs plain", lambdas, 2, 1e-6, 1e16, 17, 2);
}

/* Far outside [1e-3, 1e4] the tables agree with the plain path as well. */
static void outside_the_core_range(void) {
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
  sqw_model_free(f);
  sqw_model_free(p);
}

/* The deviation of f^(j) relative to the size of its family, max(|g|,
 * T |g'|, T^2 |g''|): the scale on which g varies over a neighbourhood of
 * width ~T.  This is the meaningful relative error of an integral whose
 * integrand changes sign: next to nu12's zero crossing (lambda = 5, T ~
 * 0.0236) the adaptive level-1 quadrature, whose error is set by
 * epsfloor Int|integrand|, is 2.8e-13 of this size away from the plain
 * path and level 2 1e-15, while |nu12| itself goes through 0. */
static double family_deviation(const sqw_fn3 *f, const sqw_fn3 *g, double T, int j) {
  double v[3] = {f->value, f->d1, f->d2}, w[3] = {g->value, g->d1, g->d2};
  double size = fmax(fabs(w[0]), fmax(fabs(w[1] * T), fabs(w[2] * T * T)));
  return fabs(v[j] - w[j]) / (size / pow(T, j));
}

/* Level 2 against level 1 from T_MIN to T_MAX, every moment and
 * derivative order, to 1e-11 of the family's size. */
static void level2_vs_level1(void) {
  const double lambdas[] = {1.05, 1.5, 5.0};
  double worst = 0;
  for (int l = 0; l < 3; l++) {
    sqw_model *f = model(lambdas[l], SQW_METHOD_FAST);
    for (int i = 0; i <= 60; i++) {
      double T = SQW_T_MIN * pow(SQW_T_MAX / SQW_T_MIN, (i + 0.43) / 61.0);
      sqw_fn3 d[3], t[3];
      CHECK(sqwi_outer_fast_direct(f, T, 2, d, NULL) == SQW_OK, "level 1 status T=%g", T);
      CHECK(sqwi_outer_fast(f, T, 2, t, NULL) == SQW_OK, "level 2 status T=%g", T);
      for (int k = 0; k < 3; k++)
        for (int j = 0; j < 3; j++) {
          double dev = family_deviation(&t[k], &d[k], T, j);
          if (dev > worst) worst = dev;
          CHECK(dev <= 1e-11, "level 2 vs 1: lambda=%g k=%d d^%d T=%g dev %.2e", lambdas[l], k, j, T, dev);
        }
    }
    sqw_model_free(f);
  }
  fprintf(stderr, "  level 2 vs level 1: max deviation %.2e\n", worst);
}

/* A model's own nu* series (its kernels' series added, first derivatives:
 * the hot path) against the kernels summed one by one (nderiv = 2), over
 * the whole range, and against the plain path. */
static void model_series(void) {
  const double lambdas[] = {1.05, 1.5, 5.0}, es[] = {0.99, 0.5};
  double worst = 0, worst_plain = 0;
  for (int l = 0; l < 3; l++)
    for (int ie = 0; ie < 2; ie++) {
      sqw_model *f = test_model(es[ie], lambdas[l], 0.01, SQW_NU12_DERIVED, SQW_METHOD_FAST);
      sqw_model *p = test_model(es[ie], lambdas[l], 0.01, SQW_NU12_DERIVED, SQW_METHOD_PLAIN);
      for (int i = 0; i <= 50; i++) {
        double T = SQW_T_MIN * pow(SQW_T_MAX / SQW_T_MIN, (i + 0.29) / 51.0);
        sqw_rates a, b, c;
        CHECK(sqwi_rates_n(f, T, 1, &a, NULL) == SQW_OK && sqwi_rates_n(f, T, 2, &b, NULL) == SQW_OK,
              "status T=%g", T);
        /* nu crosses zero at low T: relative to the family's size */
        double size = fmax(fabs(b.nu.value), fabs(b.nu.d1 * T));
        double d[3] = {fabs(a.nu.value - b.nu.value) / size, fabs(a.nu.d1 - b.nu.d1) * T / size,
                       rel_diff(a.zeta.value, b.zeta.value)};
        for (int k = 0; k < 3; k++) {
          if (d[k] > worst) worst = d[k];
          CHECK(d[k] <= 1e-14, "own series vs kernels lambda=%g e=%g T=%g k=%d: %.2e", lambdas[l], es[ie], T,
                k, d[k]);
        }
        if (i % 5 == 0 && T >= 1e-3 && T <= 1e4) {
          CHECK(sqwi_rates_n(p, T, 1, &c, NULL) == SQW_OK, "plain status");
          double dp = fmax(fabs(a.nu.value - c.nu.value), fabs(a.nu.d1 - c.nu.d1) * T) /
                      fmax(fabs(c.nu.value), fabs(c.nu.d1 * T));
          if (dp > worst_plain) worst_plain = dp;
          CHECK(dp <= 1e-10, "own series vs plain lambda=%g T=%g: %.2e", lambdas[l], T, dp);
        }
      }
      sqw_model_free(f);
      sqw_model_free(p);
    }
  fprintf(stderr, "  model's nu* series: vs kernels %.2e, vs plain %.2e\n", worst, worst_plain);
}

static void critical_point_fast_vs_plain(void) {
  sqw_model *f = model(1.5, SQW_METHOD_FAST), *p = model(1.5, SQW_METHOD_PLAIN);
  sqw_critical a, b;
  CHECK(sqw_critical_find(f, &a, NULL) == SQW_OK && sqw_critical_find(p, &b, NULL) == SQW_OK, "status");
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
  extreme_wells();
  outside_the_core_range();
  level2_vs_level1();
  model_series();
  critical_point_fast_vs_plain();
}
