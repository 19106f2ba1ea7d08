/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test_integrals.c - reduced integrals (docs/physics.md section 3) against an
 * independent reference, the closed form, finite differences and the
 * exact hard-sphere limits. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "harness.h"
#include "internal.h"

static sqw_model *model_m(double lambda, sqw_nu12_convention conv,
                          sqw_method method) {
  return test_model(0.99, lambda, 0.01, conv, method);
}

static sqw_model *model(double lambda, sqw_nu12_convention conv) {
  return model_m(lambda, conv, SQW_METHOD_FAST);
}

static const sqw_fn3 *pick(const sqw_integrals *I, const char *name) {
  if (!strcmp(name, "zeta1")) return &I->zeta1;
  if (!strcmp(name, "nu0")) return &I->nu0;
  if (!strcmp(name, "nu11")) return &I->nu11;
  return &I->nu12;
}

/* tests/reference_integrals.txt: long double Gauss-Legendre of the spec
 * formulas (tests/refgen/refgen.c).  Tolerances at a few times the
 * measured accuracy (SQW_TEST_VERBOSE=1 prints it): plain path 4.9e-14
 * measured, 1e-13 allowed; fast path (tables) 4.7e-13 measured, 1.5e-12
 * allowed. */
#define EDGE_TOL_PLAIN 1e-11
#define EDGE_TOL_FAST 1e-11
static void against_file(const char *path, sqw_method method, double tol_plain,
                         double tol_fast, int min_rows) {
  FILE *fp = fopen(path, "r");
  CHECK(fp != NULL, "cannot open %s", path);
  if (!fp) return;
  char line[512], name[32];
  double lambda, T, v, d1, d2, self, cur_l = 0, cur_T = 0, worst = 0;
  int rows = 0;
  sqw_model *m = NULL;
  sqw_integrals I;
  int st = SQW_OK;
  while (fgets(line, sizeof line, fp)) {
    if (line[0] == '#') continue;
    if (sscanf(line, "%lf %lf %31s %lf %lf %lf %lf", &lambda, &T, name, &v,
               &d1, &d2, &self) != 7)
      continue;
    if (lambda != cur_l) {
      sqw_model_free(m);
      /* reference nu12 has no prefactor: take the derived K12 = 1/5 */
      m = model_m(lambda, SQW_NU12_DERIVED, method);
      cur_l = lambda;
      cur_T = 0;
    }
    if (T != cur_T) {
      st = sqw_integrals_eval(m, T, &I, NULL);
      cur_T = T;
      CHECK(st == SQW_OK, "integrals status lambda=%g T=%g", lambda, T);
    }
    if (st) continue;
    double K = strcmp(name, "nu12_noK") == 0 ? 0.2 : 1;
    const sqw_fn3 *f = pick(&I, name);
    /* never below a few times the reference's own spread (its selfcheck) */
    double tol = fmax(method == SQW_METHOD_PLAIN ? tol_plain : tol_fast, 4 * self);
    CHECK_REL(f->value, K * v, tol, "%s lambda=%g T=%g", name, lambda, T);
    CHECK_REL(f->d1, K * d1, tol, "d%s/dT lambda=%g T=%g", name, lambda, T);
    CHECK_REL(f->d2, K * d2, tol, "d2%s/dT2 lambda=%g T=%g", name, lambda, T);
    worst = fmax(worst, fmax(rel_diff(f->value, K * v), fmax(rel_diff(f->d1, K * d1), rel_diff(f->d2, K * d2))));
    rows++;
  }
  fclose(fp);
  sqw_model_free(m);
  CHECK(rows >= min_rows, "%s has %d rows", path, rows);
  if (getenv("SQW_TEST_VERBOSE"))
    fprintf(stderr, "integrals: %s path against %s: worst %.3g relative\n",
            method == SQW_METHOD_PLAIN ? "plain" : "fast", path, worst);
}

static void against_reference(sqw_method method) {
  const char *path = getenv("SQW_REFERENCE");
  against_file(path ? path : "tests/reference_integrals.txt", method, 1e-13, 1.5e-12, 200);
}

/* Outside that box: lambda 1.01, 1.02, 8, 20 and T 1e-5, 1e-4, 0.3, 1e5,
 * 1e6 (tests/reference_edges.txt, `build/tests/refgen edges`, the same
 * independent generator).  Measured: 3.0e-12 (nu0 at lambda = 20, T = 1e6;
 * 1e-13 or better below T = 1e5), allowed 1e-11 or 4x the reference's own
 * spread. */
static void against_edges(sqw_method method) {
  against_file("tests/reference_edges.txt", method, EDGE_TOL_PLAIN, EDGE_TOL_FAST, 80);
}

/* zeta1: closed form against 2D quadrature of its definition. */
static void zeta1_closed_vs_quadrature(void) {
  const double lambdas[] = {1.05, 1.5, 2.5, 5.0};
  const double Ts[] = {1e-3, 0.03, 0.5, 1.0, 7.0, 300.0, 1e4};
  for (int i = 0; i < 4; i++) {
    sqw_model *m = model(lambdas[i], SQW_NU12_PRINTED);
    for (int j = 0; j < 7; j++) {
      sqw_fn3 q, c;
      sqwi_zeta1_closed(m, Ts[j], &c);
      int st = sqwi_zeta1_quadrature(m, Ts[j], &q, NULL);
      CHECK(st == SQW_OK, "zeta1 quadrature status");
      CHECK_REL(c.value, q.value, 1e-12, "zeta1 lambda=%g T=%g", lambdas[i], Ts[j]);
      CHECK_REL(c.d1, q.d1, 1e-12, "zeta1' lambda=%g T=%g", lambdas[i], Ts[j]);
      CHECK_REL(c.d2, q.d2, 1e-11, "zeta1'' lambda=%g T=%g", lambdas[i], Ts[j]);
    }
    sqw_model_free(m);
  }
}

/* Moment derivatives against Richardson-extrapolated central differences. */
static void derivatives_vs_finite_differences(void) {
  sqw_model *m = model(1.5, SQW_NU12_PRINTED);
  const double Ts[] = {0.02, 0.3, 0.91, 5.0, 200.0};
  for (int j = 0; j < 5; j++) {
    double T = Ts[j], h = 1e-3 * T;
    sqw_integrals I, s[4]; /* T-h, T+h, T-h/2, T+h/2 */
    const double off[4] = {-h, h, -h / 2, h / 2};
    CHECK_OK(sqw_integrals_eval(m, T, &I, NULL));
    for (int q = 0; q < 4; q++) sqw_integrals_eval(m, T + off[q], &s[q], NULL);
#define FD(field, part) \
  fd_richardson(s[0].field.part, s[1].field.part, s[2].field.part, s[3].field.part, h)
    CHECK_REL(I.zeta1.d1, FD(zeta1, value), 1e-9, "zeta1' T=%g", T);
    CHECK_REL(I.zeta1.d2, FD(zeta1, d1), 1e-9, "zeta1'' T=%g", T);
    CHECK_REL(I.nu0.d1, FD(nu0, value), 1e-9, "nu0' T=%g", T);
    CHECK_REL(I.nu0.d2, FD(nu0, d1), 1e-9, "nu0'' T=%g", T);
    CHECK_REL(I.nu11.d1, FD(nu11, value), 1e-9, "nu11' T=%g", T);
    CHECK_REL(I.nu11.d2, FD(nu11, d1), 1e-9, "nu11'' T=%g", T);
    CHECK_REL(I.nu12.d1, FD(nu12, value), 1e-9, "nu12' T=%g", T);
    CHECK_REL(I.nu12.d2, FD(nu12, d1), 1e-9, "nu12'' T=%g", T);
#undef FD
  }
  sqw_model_free(m);
}

/* High T: zeta1/T^3 -> 8/3, nu0/T^4 -> 16/5, nu11/T^4, nu12/T^4 -> 0,
 * each approach like 1/T: T (ratio - limit) tends to a constant. */
static void hard_sphere_limits(void) {
  sqw_model *m = model(1.5, SQW_NU12_PRINTED);
  double T1 = 1e3, T2 = 1e4, lim[4] = {8.0 / 3, 16.0 / 5, 0, 0};
  int pw[4] = {3, 4, 4, 4};
  sqw_integrals a, b;
  CHECK_OK(sqw_integrals_eval(m, T1, &a, NULL));
  CHECK_OK(sqw_integrals_eval(m, T2, &b, NULL));
  const sqw_fn3 *fa[4] = {&a.zeta1, &a.nu0, &a.nu11, &a.nu12};
  const sqw_fn3 *fb[4] = {&b.zeta1, &b.nu0, &b.nu11, &b.nu12};
  for (int k = 0; k < 4; k++) {
    double ra = fa[k]->value / pow(T1, pw[k]), rb = fb[k]->value / pow(T2, pw[k]);
    CHECK(fabs(rb - lim[k]) < 1e-3 * (lim[k] ? lim[k] : 1), "limit of integral %d: %g", k, rb);
    CHECK_REL(T2 * (rb - lim[k]), T1 * (ra - lim[k]), 2e-2, "1/T approach of integral %d", k);
  }
  sqw_model_free(m);
}

/* K12: printed nu12 is exactly twice the derived one. */
static void nu12_conventions(void) {
  sqw_model *p = model(1.5, SQW_NU12_PRINTED), *d = model(1.5, SQW_NU12_DERIVED);
  sqw_integrals a, b;
  CHECK_OK(sqw_integrals_eval(p, 0.91, &a, NULL));
  CHECK_OK(sqw_integrals_eval(d, 0.91, &b, NULL));
  CHECK_REL_SELF(a.nu12.value, 2 * b.nu12.value, 1e-15, "K12 printed = 2 derived");
  sqw_model_free(p);
  sqw_model_free(d);
}

void suite_integrals(void) {
  against_reference(SQW_METHOD_PLAIN);
  against_reference(SQW_METHOD_FAST);
  against_edges(SQW_METHOD_PLAIN);
  against_edges(SQW_METHOD_FAST);
  zeta1_closed_vs_quadrature();
  derivatives_vs_finite_differences();
  hard_sphere_limits();
  nu12_conventions();
}
