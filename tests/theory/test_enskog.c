/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test_enskog.c - the Grad-Enskog steady state (docs/physics.md section
 * 12) against the published Enskog coefficients of inelastic hard spheres
 * (Garzo and Dufty, PRE 59, 5895 (1999), first Sonine approximation with
 * the fourth cumulant c = 0: the pressure, the collisional shear stress,
 * the bulk-viscosity-like transfer kappa and the shifted-partner term of
 * the kinetic stress), the elastic Enskog viscosity (Chapman-Cowling),
 * the balance equations, phi -> 0 and e -> 1 continuity, and refusals. */
#include <math.h>
#include <string.h>

#include "harness.h"

static sqw_model *model_en(double e, double lambda, double phi, sqw_hardcore hc,
                           sqw_density dens) {
  sqw_params p = test_params(e, lambda, phi, SQW_NU12_PRINTED);
  p.hardcore = hc;
  p.density = dens;
  return test_model_of(&p);
}

static double chi_cs(double phi) { return (1 - phi / 2) / pow(1 - phi, 3); }

/* Hard spheres (T >> eps, hard core exact in e): the state against the
 * published coefficients.  Per particle, m = d = 1: eta0 = (5/16)
 * sqrt(T/pi) (Boltzmann's elastic viscosity), omega = (16/5) n* sqrt(pi T). */
static void hard_spheres_published(void) {
  const double es[] = {0.9, 0.7, 0.5};
  const double phis[] = {0.01, 0.05, 0.2};
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      double e = es[i], phi = phis[j], chi = chi_cs(phi), T = 1e9, nstar = 6 * phi / M_PI;
      sqw_model *m = model_en(e, 1.5, phi, SQW_HARDCORE_EXACT, SQW_DENSITY_ENSKOG);
      sqw_enskog s;
      CHECK_OK(sqw_enskog_eval(m, T, &s, NULL));
      CHECK_REL(s.chi, chi, 1e-15, "chi phi=%g", phi);
      /* equation of state p = n T [1 + 2 (1 + e) phi chi] */
      CHECK_REL(s.p, T * (1 + 2 * (1 + e) * phi * chi), 1e-14, "p e=%g phi=%g", e, phi);
      CHECK_REL(s.p_k, T, 1e-15, "p_k");
      /* eta = eta_k [1 + (4/5) phi chi (1 + e)] + (3/5) kappa,
       * kappa = (128/(5 pi)) phi^2 chi (1 + e) eta0 */
      double eta0 = 5.0 / 16 * sqrt(T / M_PI);
      double kappa = 128 / (5 * M_PI) * phi * phi * chi * (1 + e) * eta0;
      CHECK_REL(s.eta, s.eta_k * (1 + 0.8 * phi * chi * (1 + e)) + 0.6 * kappa, 1e-13,
                "eta e=%g phi=%g", e, phi);
      /* the kinetic xy balance: gammadot P^k_yy = -nu Pxy_k + c_a gammadot T with
       * nu = chi (1+e)(3-e)/4 omega and c_a = (2/5)(1+e)(1-3e) phi chi (the
       * factor [1 - c_a] of Garzo-Dufty's kinetic viscosity) */
      double omega = 16.0 / 5 * nstar * sqrt(M_PI * T);
      double nu = chi * (1 + e) * (3 - e) / 4 * omega, ca = 0.4 * (1 + e) * (1 - 3 * e) * phi * chi;
      double Pyy_k = T - s.dP_k / 3;
      CHECK_REL(s.gammadot * Pyy_k, -nu * s.Pxy_k + ca * s.gammadot * T, 1e-7,
                "xy balance e=%g phi=%g", e, phi);
      /* the normal stress difference: 2 gammadot Pxy_k = -nu dP_k */
      CHECK_REL(2 * s.gammadot * s.Pxy_k, -nu * s.dP_k, 1e-7, "xx-yy balance");
      /* the energy balance with the total stress: -(2/3) gammadot Pxy = zeta T,
       * zeta = (5/12) chi (1 - e^2) omega */
      double zeta = 5.0 / 12 * chi * (1 - e * e) * omega;
      CHECK_REL(-2.0 / 3 * s.gammadot * s.Pxy, zeta * T, 1e-7, "energy balance");
      /* inherent rheology: gammadot / omega depends on e and phi alone */
      sqw_enskog s2;
      CHECK_OK(sqw_enskog_eval(m, 100 * T, &s2, NULL));
      CHECK_REL(s2.gammadot / (10 * s.gammadot), 1, 1e-7, "a* independent of T");
      sqw_model_free(m);
    }
}

/* e -> 1: gammadot -> 0 and the viscosity is the elastic Enskog one,
 * eta/eta0 = (1/chi)(1 + (8/5) phi chi)^2 + (768/(25 pi)) phi^2 chi. */
static void elastic_limit(void) {
  const double phis[] = {0.01, 0.1, 0.3};
  for (int j = 0; j < 3; j++) {
    double phi = phis[j], chi = chi_cs(phi), T = 1e9, d = 1e-7;
    sqw_model *m = model_en(1 - d, 1.5, phi, SQW_HARDCORE_EXACT, SQW_DENSITY_ENSKOG);
    sqw_enskog s;
    CHECK_OK(sqw_enskog_eval(m, T, &s, NULL));
    double eta0 = 5.0 / 16 * sqrt(T / M_PI);
    double want = eta0 * (pow(1 + 1.6 * phi * chi, 2) / chi + 768 / (25 * M_PI) * phi * phi * chi);
    CHECK_REL(s.eta, want, 1e-5, "elastic Enskog eta phi=%g", phi);
    sqw_model_free(m);
  }
}

/* The dilute model in this struct is sqw_steady_eval's state; an Enskog
 * model tends to it linearly in phi. */
static void phi_to_zero(void) {
  const double Ts[] = {0.5, 0.91, 40};
  for (int i = 0; i < 3; i++) {
    double T = Ts[i];
    sqw_model *dm = model_en(0.99, 1.5, 0.01, SQW_HARDCORE_FIRST_ORDER, SQW_DENSITY_DILUTE);
    sqw_enskog s;
    sqw_steady st;
    CHECK_OK(sqw_enskog_eval(dm, T, &s, NULL));
    CHECK_OK(sqw_steady_eval(dm, T, &st, NULL));
    CHECK_REL(s.gammadot, st.gammadot, 1e-12, "gammadot T=%g", T);
    CHECK_REL(s.eta, st.eta, 1e-12, "eta T=%g", T);
    CHECK_REL(s.Pxy, st.Pxy, 1e-12, "Pxy T=%g", T);
    CHECK_REL(s.dP, st.dP, 1e-12, "dP T=%g", T);
    CHECK(s.eta == s.eta_k && s.p == T && s.chi == 1, "dilute: no transfer");
    sqw_model_free(dm);
    double prev = 0;
    for (double phi = 1e-4; phi >= 1e-12; phi *= 1e-4) {
      sqw_model *en = model_en(0.99, 1.5, phi, SQW_HARDCORE_FIRST_ORDER, SQW_DENSITY_ENSKOG);
      sqw_model *di = model_en(0.99, 1.5, phi, SQW_HARDCORE_FIRST_ORDER, SQW_DENSITY_DILUTE);
      sqw_enskog a, b;
      CHECK_OK(sqw_enskog_eval(en, T, &a, NULL));
      CHECK_OK(sqw_enskog_eval(di, T, &b, NULL));
      double dev = fabs(a.eta / b.eta - 1) + fabs(a.gammadot / b.gammadot - 1);
      CHECK(dev < 20 * phi, "phi=%g T=%g: deviation %g", phi, T, dev);
      if (prev > 0 && phi >= 1e-8) CHECK(fabs(prev / dev / 1e4 - 1) < 0.01, "linear in phi: %g", prev / dev);
      prev = dev;
      sqw_model_free(en);
      sqw_model_free(di);
    }
  }
}

/* sqw_enskog_find inverts sqw_enskog_eval on the hot side; the square
 * well's Enskog state at high shear tends to the hard-sphere one. */
static void shear_inverse(void) {
  sqw_model *m = model_en(0.7, 1.5, 0.05, SQW_HARDCORE_EXACT, SQW_DENSITY_ENSKOG);
  const double Ts[] = {3, 200, 1e6};
  for (int i = 0; i < 3; i++) {
    sqw_enskog a, b;
    CHECK_OK(sqw_enskog_eval(m, Ts[i], &a, NULL));
    CHECK_OK(sqw_enskog_find(m, a.gammadot, &b, NULL));
    CHECK_REL_SELF(b.T, Ts[i], 1e-12, "round trip T=%g", Ts[i]);
  }
  sqw_model_free(m);
}

static void refusals(void) {
  sqw_model *m = model_en(0.9, 1.5, 0.05, SQW_HARDCORE_EXACT, SQW_DENSITY_ENSKOG);
  sqw_error err = {0};
  sqw_steady s;
  sqw_critical c;
  size_t n;
  CHECK(sqw_steady_eval(m, 1, &s, &err) == SQW_EINVAL && strcmp(err.param, "density") == 0,
        "steady on Enskog: %s", err.message);
  CHECK(sqw_critical_find(m, &c, &err) == SQW_EINVAL && strcmp(err.param, "density") == 0,
        "critical on Enskog: %s", err.message);
  CHECK(sqw_steady_find(m, 1, NULL, 0, &n, &err) == SQW_EINVAL &&
            strcmp(err.param, "density") == 0,
        "shear states on Enskog: %s", err.message);
  sqw_enskog x;
  CHECK(sqw_enskog_eval(m, -1, &x, &err) == SQW_EINVAL && strcmp(err.param, "T") == 0,
        "T = -1: %s", err.message);
  CHECK(sqw_enskog_eval(m, 1, NULL, &err) == SQW_EINVAL, "out NULL");
  CHECK(sqw_enskog_find(m, -1, &x, &err) == SQW_EINVAL && strcmp(err.param, "gammadot") == 0,
        "gammadot = -1: %s", err.message);
  sqw_model_free(m);
  /* e = 1: nothing balances the heating */
  m = model_en(1, 1.5, 0.05, SQW_HARDCORE_EXACT, SQW_DENSITY_ENSKOG);
  CHECK(sqw_enskog_eval(m, 10, &x, &err) == SQW_ENOSOL, "e = 1: %s", err.message);
  CHECK(sqw_enskog_find(m, 1, &x, &err) == SQW_ENOSOL && strcmp(err.param, "e") == 0,
        "e = 1, shear: %s", err.message);
  sqw_model_free(m);
  /* nearly sticky and dense: 1 - c_a <= 0, the kinetic shear stress
   * would change sign */
  m = model_en(0.01, 1.5, 0.49, SQW_HARDCORE_EXACT, SQW_DENSITY_ENSKOG);
  CHECK(sqw_enskog_eval(m, 10, &x, &err) == SQW_ENOSOL && strcmp(err.param, "phi") == 0,
        "1 - c_a <= 0: %s", err.message);
  sqw_model_free(m);
}

void suite_enskog(void) {
  hard_spheres_published();
  elastic_limit();
  phi_to_zero();
  shear_inverse();
  refusals();
}
