/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test_hardcore.c - the hard core exact in e (docs/physics.md section 11):
 * the T >> eps limit is the Bagnold closed form of section 8 exactly, the
 * eps -> 0 limit in physical units likewise, e -> 1 joins the paper's
 * first-order model continuously, and the parameter is checked. */
#include <math.h>
#include <string.h>

#include "harness.h"

static sqw_model *model_hc(double e, double lambda, double phi, sqw_hardcore hc,
                           sqw_method method) {
  sqw_params p = test_params(e, lambda, phi, SQW_NU12_PRINTED);
  p.method = method;
  p.hardcore = hc;
  return test_model_of(&p);
}

/* Santos et al. (2004), written out here (not the library's bagnold.c):
 * T_B = cT gammadot^2, eta_B = ceta gammadot. */
static void bagnold_closed(double e, double phi, double *cT, double *ceta) {
  *cT = 5 * M_PI * (2 + e) / (432 * (1 - e) * (1 + e) * (1 + e) * (3 - e) * (3 - e)) /
        (phi * phi);
  *ceta = 5 * (2 + e) / (72 * (1 + e) * (1 + e) * pow(3 - e, 3)) *
          sqrt(5 * (2 + e) / (3 * (1 - e))) / phi;
}

/* The rates at high T: nu -> omega (1+e)(3-e)/4 and zeta -> (5/12)(1-e^2)
 * omega, omega = (16/5) n* sqrt(pi T), approached like 1/T. */
static void rates_tend_to_hard_spheres(void) {
  const double es[] = {0.7, 0.9, 0.3};
  for (int i = 0; i < 3; i++) {
    double e = es[i], phi = 0.02, nstar = 6 * phi / M_PI;
    sqw_model *m = model_hc(e, 1.5, phi, SQW_HARDCORE_EXACT, SQW_METHOD_FAST);
    double prev_nu = 0, prev_z = 0;
    for (double T = 1e4; T <= 1e7; T *= 10) {
      sqw_rates r;
      CHECK_OK(sqw_rates_eval(m, T, &r, NULL));
      double omega = 16.0 / 5 * nstar * sqrt(M_PI * T);
      double dn = r.nu.value / (omega * (1 + e) * (3 - e) / 4) - 1;
      double dz = r.zeta.value / (omega * 5.0 / 12 * (1 - e * e)) - 1;
      CHECK(fabs(dn) < 3 / T && fabs(dz) < 3 / T, "e=%g T=%g: nu dev %g, zeta dev %g", e, T,
            dn, dz);
      if (prev_nu != 0) {
        CHECK(fabs(prev_nu / dn - 10) < 0.5, "e=%g nu 1/T approach %g", e, prev_nu / dn);
        CHECK(fabs(prev_z / dz - 10) < 0.5, "e=%g zeta 1/T approach %g", e, prev_z / dz);
      }
      prev_nu = dn;
      prev_z = dz;
    }
    sqw_model_free(m);
  }
}

/* The hottest steady state at gammadot, which must exist. */
static sqw_steady hottest(const sqw_model *m, double g) {
  sqw_steady s[8];
  size_t n = 0;
  memset(s, 0, sizeof s);
  CHECK_OK(sqw_steady_find(m, g, s, 8, &n, NULL));
  CHECK(n >= 1, "no state at gammadot = %g", g);
  return s[0];
}

/* T >> eps: the flow curve of the exact model is Bagnold's, the deviation
 * falling like 1/T; the first-order model stays O(delta) away from it. */
static void flow_curve_tends_to_bagnold(void) {
  const double es[] = {0.7, 0.9};
  for (int i = 0; i < 2; i++) {
    double e = es[i], phi = 0.01, cT, ceta;
    bagnold_closed(e, phi, &cT, &ceta);
    sqw_model *x = model_hc(e, 1.5, phi, SQW_HARDCORE_EXACT, SQW_METHOD_FAST);
    sqw_model *f = model_hc(e, 1.5, phi, SQW_HARDCORE_FIRST_ORDER, SQW_METHOD_FAST);
    double prev = 0;
    for (double TB = 1e4; TB <= 1e10; TB *= 100) {
      double g = sqrt(TB / cT);
      sqw_steady s = hottest(x, g);
      double dT = s.T / TB - 1, deta = s.eta / (ceta * g) - 1;
      CHECK(fabs(dT) < 2 / TB && fabs(deta) < 2 / TB, "e=%g T_B=%g: T dev %g eta dev %g", e,
            TB, dT, deta);
      CHECK_REL(s.dT / s.T, 5 * (1 - e) / (3 - e), 2 / TB, "dT/T e=%g T_B=%g", e, TB);
      if (prev != 0) CHECK(fabs(prev / dT - 100) < 5, "1/T approach %g", prev / dT);
      prev = dT;
      if (TB == 1e10) { /* the paper's model misses the limit by O(delta) */
        sqw_steady sf = hottest(f, g);
        CHECK(fabs(sf.T / TB - 1) > 0.05 * (1 - e), "first order at e=%g: T dev %g", e,
              sf.T / TB - 1);
      }
    }
    sqw_model_free(x);
    sqw_model_free(f);
  }
}

/* eps -> 0 at fixed physical shear rate gammadot = 1 (units m = d = 1):
 * gammadot* = eps^(-1/2), and T/eps = T*, eta = eta* sqrt(eps).  The
 * physical T and eta must tend to the Bagnold coefficients, the
 * deviation falling like eps. */
static void eps_to_zero(void) {
  double e = 0.8, phi = 0.03, cT, ceta;
  bagnold_closed(e, phi, &cT, &ceta);
  sqw_model *x = model_hc(e, 2.0, phi, SQW_HARDCORE_EXACT, SQW_METHOD_FAST);
  double prev = 0;
  for (double eps = 1e-2; eps >= 1e-8; eps /= 100) {
    double gstar = 1 / sqrt(eps);
    sqw_steady s = hottest(x, gstar);
    double T = s.T * eps, eta = s.eta * sqrt(eps);
    double dT = T / cT - 1, deta = eta / ceta - 1;
    CHECK(fabs(dT) < 5 * eps / cT && fabs(deta) < 5 * eps / cT,
          "eps=%g: T/T_B-1 = %g, eta/eta_B-1 = %g", eps, dT, deta);
    if (prev != 0) CHECK(fabs(prev / dT - 100) < 5, "eps approach %g", prev / dT);
    prev = dT;
  }
  sqw_model_free(x);
}

/* e -> 1: the exact model joins the first-order one.  At fixed T its
 * gammadot follows from the first-order rates with zeta (1+e)/2 and
 * nu - (delta^2/4) omega (section 11) and differs from the first-order
 * gammadot by -delta/4 (1 + O(delta)) relative. */
static void e_to_one(void) {
  double prev_dTc = 0;
  for (double d = 1e-2; d >= 1e-4; d /= 10) {
    double e = 1 - d, phi = 0.01, T = 0.91, nstar = 6 * phi / M_PI;
    sqw_model *x = model_hc(e, 1.5, phi, SQW_HARDCORE_EXACT, SQW_METHOD_FAST);
    sqw_model *f = model_hc(e, 1.5, phi, SQW_HARDCORE_FIRST_ORDER, SQW_METHOD_FAST);
    sqw_rates rf;
    sqw_steady sx, sf;
    CHECK_OK(sqw_rates_eval(f, T, &rf, NULL));
    CHECK_OK(sqw_steady_eval(x, T, &sx, NULL));
    CHECK_OK(sqw_steady_eval(f, T, &sf, NULL));
    double omega = 16.0 / 5 * nstar * sqrt(M_PI * T);
    double z = rf.zeta.value * (1 + e) / 2, nu = rf.nu.value - d * d / 4 * omega;
    CHECK_REL(sx.gammadot, sqrt(1.5 * nu * nu * z / (nu - z)), 1e-12, "gammadot d=%g", d);
    CHECK_REL(sx.eta, nstar * T * (nu - z) / (nu * nu), 1e-12, "eta d=%g", d);
    double r = (sx.gammadot / sf.gammadot - 1) / d;
    CHECK(fabs(r + 0.25) < 3 * d + 1e-3, "(gx/gf - 1)/delta = %g at delta %g", r, d);
    sqw_critical cx, cf;
    CHECK_OK(sqw_critical_find(x, &cx, NULL));
    CHECK_OK(sqw_critical_find(f, &cf, NULL));
    /* the factor -delta/4 nu/(nu - zeta) varies with T only at O(delta^2):
     * T_c moves by O(delta^2), gammadot_c by -delta/4 */
    double dTc = cx.T_c / cf.T_c - 1, rg = (cx.gammadot_c / cf.gammadot_c - 1) / d;
    CHECK(fabs(dTc) < 2 * d * d, "T_c moves %g at delta %g", dTc, d);
    CHECK(fabs(rg + 0.25) < 3 * d + 1e-3, "(gcx/gcf - 1)/delta = %g at delta %g", rg, d);
    if (prev_dTc != 0)
      CHECK(fabs(prev_dTc / dTc - 100) < 15, "T_c quadratic in delta: %g", prev_dTc / dTc);
    prev_dTc = dTc;
    sqw_model_free(x);
    sqw_model_free(f);
  }
  /* e = 1: the two models are the same model */
  sqw_model *x = model_hc(1, 1.5, 0.01, SQW_HARDCORE_EXACT, SQW_METHOD_FAST);
  sqw_model *f = model_hc(1, 1.5, 0.01, SQW_HARDCORE_FIRST_ORDER, SQW_METHOD_FAST);
  sqw_rates rx, rf;
  CHECK_OK(sqw_rates_eval(x, 0.5, &rx, NULL));
  CHECK_OK(sqw_rates_eval(f, 0.5, &rf, NULL));
  CHECK(memcmp(&rx, &rf, sizeof rx) == 0, "e = 1: rates differ");
  sqw_model_free(x);
  sqw_model_free(f);
}

/* The plain path agrees with the fast one for the exact model too. */
static void plain_path(void) {
  sqw_model *x = model_hc(0.8, 1.5, 0.01, SQW_HARDCORE_EXACT, SQW_METHOD_FAST);
  sqw_model *p = model_hc(0.8, 1.5, 0.01, SQW_HARDCORE_EXACT, SQW_METHOD_PLAIN);
  for (double T = 0.3; T < 100; T *= 7) {
    sqw_rates a, b;
    CHECK_OK(sqw_rates_eval(x, T, &a, NULL));
    CHECK_OK(sqw_rates_eval(p, T, &b, NULL));
    CHECK_REL_SELF(a.nu.value, b.nu.value, 1e-10, "nu T=%g", T);
    CHECK_REL_SELF(a.zeta.value, b.zeta.value, 1e-10, "zeta T=%g", T);
    CHECK_REL_SELF(a.nu.d1, b.nu.d1, 1e-9, "nu' T=%g", T);
  }
  sqw_model_free(x);
  sqw_model_free(p);
}

static void parameter_checked(void) {
  sqw_params p;
  sqw_params_default(&p);
  sqw_error err = {0};
  p.hardcore = (sqw_hardcore)2;
  CHECK(sqw_params_check(&p, &err) == SQW_EINVAL && strcmp(err.param, "hardcore") == 0,
        "hardcore = 2: %s", err.message);
  p.hardcore = SQW_HARDCORE_EXACT;
  p.density = (sqw_density)-1;
  CHECK(sqw_params_check(&p, &err) == SQW_EINVAL && strcmp(err.param, "density") == 0,
        "density = -1: %s", err.message);
  p.density = SQW_DENSITY_DILUTE;
  CHECK(sqw_params_check(&p, &err) == SQW_OK, "exact, dilute accepted");
}

/* The derivatives the folds and stability read, against central
 * differences of the values (an independent check of every hand-written
 * d1 and d2, the exact core's term included): h = 1e-4 T, so the
 * truncation error is ~1e-8 relative and the round-off ~1e-12 / 1e-4. */
static void derivatives_against_differences(void) {
  const double es[] = {0.7, 0.9, 0.99};
  for (int i = 0; i < 3; i++) {
    sqw_model *m = model_hc(es[i], 1.5, 0.01, SQW_HARDCORE_EXACT, SQW_METHOD_FAST);
    for (double T = 0.5; T < 1e4; T *= 7) {
      double h = 1e-4 * T;
      sqw_rates lo, mid, hi;
      if (sqw_rates_eval(m, T - h, &lo, NULL) || sqw_rates_eval(m, T, &mid, NULL) ||
          sqw_rates_eval(m, T + h, &hi, NULL)) {
        CHECK(0, "rates at T = %g", T);
        continue;
      }
      double dnu = (hi.nu.value - lo.nu.value) / (2 * h);
      double dz = (hi.zeta.value - lo.zeta.value) / (2 * h);
      double d2nu = (hi.nu.d1 - lo.nu.d1) / (2 * h);
      CHECK(fabs(dnu - mid.nu.d1) <= 1e-6 * fabs(mid.nu.d1) + 1e-12 * fabs(mid.nu.value) / T,
            "e %g T %g: nu' %.12g, differences %.12g", es[i], T, mid.nu.d1, dnu);
      CHECK(fabs(dz - mid.zeta.d1) <= 1e-6 * fabs(mid.zeta.d1) + 1e-12 * fabs(mid.zeta.value) / T,
            "e %g T %g: zeta' %.12g, differences %.12g", es[i], T, mid.zeta.d1, dz);
      CHECK(fabs(d2nu - mid.nu.d2) <= 1e-5 * fabs(mid.nu.d2) + 1e-10 * fabs(mid.nu.d1) / T,
            "e %g T %g: nu'' %.12g, differences %.12g", es[i], T, mid.nu.d2, d2nu);
    }
    sqw_model_free(m);
  }
}

void suite_hardcore(void) {
  derivatives_against_differences();
  rates_tend_to_hard_spheres();
  flow_curve_tends_to_bagnold();
  eps_to_zero();
  e_to_one();
  plain_path();
  parameter_checked();
}
