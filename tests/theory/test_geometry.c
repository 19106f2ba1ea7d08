/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test_geometry.c - deflection angles (docs/physics.md section 2) and the
 * well-conditioned inner integrals against the spec's plain formulas. */
#include <math.h>

#include "harness.h"
#include "oracle.h"
#include "internal.h"

static sqw_model *model(double lambda) {
  return test_model(0.99, lambda, 0.01, SQW_NU12_PRINTED, SQW_METHOD_FAST);
}

/* chi1 is d chi/d delta at delta = 0 of the exact inelastic trajectory:
 * a central difference in delta (error O(h^2) ~ 1e-10) must agree. */
static void chi1_is_derivative_of_exact_geometry(void) {
  const double lambdas[] = {1.05, 1.5, 3.0};
  const double cs[] = {0.8, 1.3, 2.0, 5.0, 30.0};
  const double fracs[] = {0.05, 0.3, 0.6, 0.9, 0.99};
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 5; j++)
      for (int k = 0; k < 5; k++) {
        double l = lambdas[i], c = cs[j], cl2 = 2 / (l * l - 1);
        sqwi_speed s;
        sqwi_speed_init(&s, c, cl2 - c * c, l, cl2);
        double bmax = s.grazing ? s.N : l, b = fracs[k] * bmax, h = 1e-4;
        /* Richardson-extrapolated central differences: error O(h^4) */
        double d_h = (sqwi_chi_exact(&s, b, 1 - h) - sqwi_chi_exact(&s, b, 1 + h)) / (2 * h);
        double d_h2 = (sqwi_chi_exact(&s, b, 1 - h / 2) - sqwi_chi_exact(&s, b, 1 + h / 2)) / h;
        if (!isfinite(d_h) || !isfinite(d_h2)) continue; /* captured */
        double fd = (4 * d_h2 - d_h) / 3;
        CHECK_REL(sqwi_chi1(&s, b), fd, 1e-7, "chi1 lambda=%g c=%g b=%g", l, c, b);
        /* asin near 1 amplifies roundoff: agreement to ~1e-13 */
        CHECK_REL(sqwi_chi_exact(&s, b, 1), sqwi_chi0_core(&s, b), 1e-13,
                  "chi0 = exact elastic, lambda=%g c=%g b=%g", l, c, b);
      }
}

/* Grazing deflection is continuous with the core one at b = N. */
static void grazing_meets_core_at_N(void) {
  double l = 1.5, cl2 = 2 / (l * l - 1), c = 3;
  sqwi_speed s;
  sqwi_speed_init(&s, c, cl2 - c * c, l, cl2);
  CHECK_REL(sqwi_chi0_grazing(&s, s.N), sqwi_chi0_core(&s, s.N), 1e-14,
            "chi0 continuous at b = N");
}

/* The rewritten kernels (hard-sphere parts subtracted for c > c_lambda)
 * against the plain spec formulas where the latter are still accurate. */
static void inner_rewritten_matches_direct(void) {
  const double lambdas[] = {1.05, 1.5, 5.0};
  for (int i = 0; i < 3; i++) {
    sqw_model *m = model(lambdas[i]);
    double cl = m->cl;
    double cs[] = {0.05, 0.5 * cl, 0.99 * cl, 0.9999 * cl, 1.0001 * cl,
                   1.01 * cl, 2 * cl, 10 * cl, 3.0};
    for (int j = 0; j < 9; j++)
      for (int k = 0; k < SQWI_K_COUNT; k++) {
        double a, b;
        int s1 = sqwi_inner(m, (sqwi_kernel)k, cs[j], &a, NULL);
        int s2 = sqw_inner_direct(m, (sqwi_kernel)k, cs[j], &b);
        CHECK(s1 == SQW_OK, "inner status k=%d c=%g", k, cs[j]);
        if (s2 != SQW_OK) continue; /* the plain formula is the weak one */
        CHECK_REL(a, b, 1e-10, "inner k=%d lambda=%g c=%g", k, lambdas[i], cs[j]);
      }
    sqw_model_free(m);
  }
}

/* The zeta1 b-integral is elementary: quadrature against closed form. */
static void inner_zeta1_closed_form(void) {
  sqw_model *m = model(1.5);
  for (double c = 0.01; c < 100; c *= 1.7) {
    sqwi_speed s;
    sqwi_speed_init(&s, c, m->cl2 - c * c, m->p.lambda, m->cl2);
    double q;
    CHECK_OK(sqwi_inner(m, SQWI_K_ZETA1, c, &q, NULL));
    CHECK_REL(q, sqwi_inner_zeta1_exact(&s), 1e-13, "zeta1 inner c=%g", c);
  }
  sqw_model_free(m);
}

/* Hard-sphere limit of the inner integrals: B0 -> 1/3, B11, B12 -> 0
 * like 1/c^2 (so c^2 B tends to a constant). */
static void inner_hard_sphere_limit(void) {
  sqw_model *m = model(1.5);
  double b0, b11a, b11b, b12a, b12b;
  CHECK_OK(sqwi_inner(m, SQWI_K_NU0, 1e4, &b0, NULL));
  CHECK_REL(b0, 1.0 / 3.0, 1e-7, "B0(c->inf) = 1/3");
  CHECK(sqwi_inner(m, SQWI_K_NU11, 1e3, &b11a, NULL) == SQW_OK &&
            sqwi_inner(m, SQWI_K_NU11, 1e4, &b11b, NULL) == SQW_OK, "B11 status");
  /* measured drift between c = 1e3 and 1e4: 3.6e-6 (B11), 2.6e-6 (B12) */
  CHECK_REL(1e8 * b11b, 1e6 * b11a, 1e-5, "c^2 B11 -> const");
  CHECK(sqwi_inner(m, SQWI_K_NU12, 1e3, &b12a, NULL) == SQW_OK &&
            sqwi_inner(m, SQWI_K_NU12, 1e4, &b12b, NULL) == SQW_OK, "B12 status");
  CHECK_REL(1e8 * b12b, 1e6 * b12a, 1e-5, "c^2 B12 -> const");
  /* and the approach goes like 1/c^2: successive differences of c^2 B at
   * c, 2c, 4c shrink by 4 */
  for (int k = SQWI_K_NU11; k <= SQWI_K_NU12; k++) {
    double x[3];
    for (int i = 0; i < 3; i++) {
      double c = 100.0 * (1 << i);
      CHECK(sqwi_inner(m, (sqwi_kernel)k, c, &x[i], NULL) == SQW_OK, "inner %d at %g", k, c);
      x[i] *= c * c;
    }
    CHECK(fabs((x[1] - x[0]) / (x[2] - x[1]) - 4) < 0.05, "kernel %d: c^2 B - L ~ 1/c^2: ratio %g", k,
          (x[1] - x[0]) / (x[2] - x[1]));
  }
  sqw_model_free(m);
}

void suite_geometry(void) {
  chi1_is_derivative_of_exact_geometry();
  grazing_meets_core_at_N();
  inner_rewritten_matches_direct();
  inner_zeta1_closed_form();
  inner_hard_sphere_limit();
}
