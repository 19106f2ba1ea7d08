/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test_rates.c - nu*(T), zeta*(T) (docs/physics.md section 4) and the Bagnold
 * reference (section 8). */
#include <math.h>

#include "harness.h"
#include "internal.h"

static sqw_model *model_e(double e, double lambda, double phi) {
  return test_model(e, lambda, phi, SQW_NU12_PRINTED, SQW_METHOD_FAST);
}

/* The rates are the reduced integrals times Pn T^-a: recompute them. */
static void rates_from_integrals(void) {
  sqw_model *m = model_e(0.99, 1.5, 0.01);
  double T = 0.91, d = 0.01, Pn = 6 * 0.01 / M_PI * sqrt(M_PI);
  sqw_integrals I;
  sqw_rates r;
  CHECK_OK(sqw_integrals_eval(m, T, &I, NULL));
  CHECK_OK(sqw_rates_eval(m, T, &r, NULL));
  CHECK_REL(r.zeta.value, d * Pn * pow(T, -2.5) * I.zeta1.value, 1e-15, "zeta*");
  CHECK_REL(r.nu.value,
            Pn * pow(T, -3.5) * (I.nu0.value + d * (I.nu11.value + I.nu12.value)),
            1e-15, "nu*");
  sqw_model_free(m);
}

static void rate_derivatives_vs_finite_differences(void) {
  sqw_model *m = model_e(0.9, 2.0, 0.05);
  const double Ts[] = {0.05, 0.91, 30.0};
  for (int j = 0; j < 3; j++) {
    double T = Ts[j], h = 1e-3 * T;
    sqw_rates r, s[4];
    const double off[4] = {-h, h, -h / 2, h / 2};
    CHECK_OK(sqw_rates_eval(m, T, &r, NULL));
    for (int q = 0; q < 4; q++) sqw_rates_eval(m, T + off[q], &s[q], NULL);
#define FD(field, part) \
  fd_richardson(s[0].field.part, s[1].field.part, s[2].field.part, s[3].field.part, h)
    CHECK_REL(r.nu.d1, FD(nu, value), 1e-9, "nu' T=%g", T);
    CHECK_REL(r.nu.d2, FD(nu, d1), 1e-9, "nu'' T=%g", T);
    CHECK_REL(r.zeta.d1, FD(zeta, value), 1e-9, "zeta' T=%g", T);
    CHECK_REL(r.zeta.d2, FD(zeta, d1), 1e-9, "zeta'' T=%g", T);
#undef FD
  }
  sqw_model_free(m);
}

/* High T: nu -> omega_HC = (16/5) n* sqrt(pi T), zeta/omega_HC -> 5 delta/6. */
static void hard_sphere_rates(void) {
  double phi = 0.01, e = 0.99, d = 1 - e, nstar = 6 * phi / M_PI;
  sqw_model *m = model_e(e, 1.5, phi);
  double prev_nu = 0, prev_z = 0;
  for (double T = 1e3; T <= 1e4; T *= 10) {
    sqw_rates r;
    CHECK_OK(sqw_rates_eval(m, T, &r, NULL));
    double omega = 16.0 / 5 * nstar * sqrt(M_PI * T);
    double dev_nu = r.nu.value / omega - 1, dev_z = r.zeta.value / (omega * 5 * d / 6) - 1;
    CHECK(fabs(dev_nu) < 2.0 / T && fabs(dev_z) < 2.0 / T,
          "T=%g nu/omega-1=%g zeta dev=%g", T, dev_nu, dev_z);
    if (prev_nu != 0) { /* 1/T approach: the deviation falls 10x per decade */
      CHECK(fabs(prev_nu / dev_nu - 10) < 0.5, "nu 1/T approach %g", prev_nu / dev_nu);
      CHECK(fabs(prev_z / dev_z - 10) < 0.5, "zeta 1/T approach %g", prev_z / dev_z);
    }
    prev_nu = dev_nu;
    prev_z = dev_z;
  }
  sqw_model_free(m);
}

/* Steady state of docs/physics.md section 5 from given nu, zeta at T. */
static void steady(double nu, double zeta, double T, double nstar, double *g,
                   double *eta, double *dT) {
  *g = sqrt(1.5 * nu * nu * zeta / (nu - zeta));
  *eta = nstar * T * (nu - zeta) / (nu * nu);
  *dT = 3 * zeta * T / nu;
}

/* Bagnold is the exact Grad steady state of hard spheres with
 * zeta = (5/12)(1-e^2) omega, nu = omega (1+e)(3-e)/4: an identity. */
static void bagnold_is_hard_sphere_grad(void) {
  const double es[] = {0.5, 0.9, 0.99};
  for (int i = 0; i < 3; i++) {
    double e = es[i], phi = 0.02, nstar = 6 * phi / M_PI, T = 3.7;
    sqw_model *m = model_e(e, 1.5, phi);
    double omega = 16.0 / 5 * nstar * sqrt(M_PI * T);
    double g, eta, dT;
    steady(omega * (1 + e) * (3 - e) / 4, 5.0 / 12 * (1 - e * e) * omega, T,
           nstar, &g, &eta, &dT);
    sqw_bagnold b;
    CHECK(sqw_bagnold_eval(m, g, &b, NULL) == SQW_OK, "bagnold status");
    CHECK_REL(b.T, T, 1e-13, "T_B e=%g", e);
    CHECK_REL(b.eta, eta, 1e-13, "eta_B e=%g", e);
    CHECK_REL(b.dT, dT, 1e-13, "dT_B e=%g", e);
    CHECK_REL(b.dT / b.T, 5 * (1 - e) / (3 - e), 1e-13, "dT_B/T_B e=%g", e);
    sqw_model_free(m);
  }
}

/* The square-well steady state at high T approaches Bagnold: the
 * first-order rates differ from the hard-sphere ones by O(delta) and from
 * their own high-T limit by O(1/T). */
static void square_well_tends_to_bagnold(void) {
  const double es[] = {0.99, 0.9999};
  for (int i = 0; i < 2; i++) {
    double e = es[i], d = 1 - e, phi = 0.01, nstar = 6 * phi / M_PI, T = 1e4;
    sqw_model *m = model_e(e, 1.5, phi);
    sqw_rates r;
    CHECK_OK(sqw_rates_eval(m, T, &r, NULL));
    double g, eta, dT;
    steady(r.nu.value, r.zeta.value, T, nstar, &g, &eta, &dT);
    sqw_bagnold b;
    CHECK_OK(sqw_bagnold_eval(m, g, &b, NULL));
    /* O(delta) from the first-order theory plus O(1/T) from the well */
    CHECK(fabs(b.T / T - 1) < 1.5 * d + 5 / T, "T_B/T - 1 = %g at e=%g", b.T / T - 1, e);
    CHECK(fabs(b.eta / eta - 1) < 1.5 * d + 5 / T, "eta_B/eta - 1 = %g", b.eta / eta - 1);
    sqw_model_free(m);
  }
}

void suite_rates(void) {
  rates_from_integrals();
  rate_derivatives_vs_finite_differences();
  hard_sphere_rates();
  bagnold_is_hard_sphere_grad();
  square_well_tends_to_bagnold();
}
