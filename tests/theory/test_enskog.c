/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test_enskog.c - the Grad-Enskog steady state (docs/physics.md section
 * 12) against the published Enskog coefficients of inelastic hard spheres
 * (Garzo and Dufty, PRE 59, 5895 (1999), first Sonine approximation with
 * the fourth cumulant c = 0: the pressure, the collisional shear stress,
 * the bulk-viscosity-like transfer kappa and the shifted-partner term of
 * the kinetic stress), the elastic Enskog viscosity (Chapman-Cowling),
 * the balance equations, phi -> 0 and e -> 1 continuity, and refusals;
 * the square well's transfer (section 12.4) against the second virial
 * coefficient, the hard-sphere limit eps/T -> 0 and a direct quadrature
 * of the edge's impulses. */
#include <math.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>

#include "harness.h"
#include "internal.h"

static sqw_model *model_en(double e, double lambda, double phi, sqw_hardcore hc,
                           sqw_density dens) {
  sqw_params p = test_params(e, lambda, phi, SQW_NU12_PRINTED);
  p.hardcore = hc;
  p.density = dens;
  return test_model_of(&p);
}

static double chi_cs(double phi) { return (1 - phi / 2) / pow(1 - phi, 3); }

/* Hard spheres (T >> eps, hard core exact in e, and the transfer of
 * eps/T = 0: no well, sqwi_enskog_state at beta 0): the state against
 * the published coefficients.  Per particle, m = d = 1: eta0 = (5/16)
 * sqrt(T/pi) (Boltzmann's elastic viscosity), omega = (16/5) n* sqrt(pi T). */
static void hard_spheres_published(void) {
  const double es[] = {0.9, 0.7, 0.5};
  const double phis[] = {0.01, 0.05, 0.2};
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      double e = es[i], phi = phis[j], chi = chi_cs(phi), T = 1e9, nstar = 6 * phi / M_PI;
      sqw_model *m = model_en(e, 1.5, phi, SQW_HARDCORE_EXACT, SQW_DENSITY_ENSKOG);
      sqw_enskog s;
      CHECK_OK(sqwi_enskog_state(m, T, 0, &s));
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
      CHECK_OK(sqwi_enskog_state(m, 100 * T, 0, &s2));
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
    CHECK_OK(sqwi_enskog_state(m, T, 0, &s));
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
      /* the O(phi) coefficients carry the well's weight exp(eps/T) */
      CHECK(dev < 20 * phi * exp(1 / T), "phi=%g T=%g: deviation %g", phi, T, dev);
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

/* ---- the square well's transfer (docs/physics.md section 12.4) ---- */

/* The pressure at e -> 1 and gammadot -> 0 is the exact virial one,
 * p/(n T) = 1 + n chi B2(T), B2 = (2 pi d^3/3) [1 - (lambda^3 - 1)
 * (exp(eps/T) - 1)]; lambda -> 1 is hard spheres, 1 + 4 phi chi. */
static void second_virial(void) {
  const double lambdas[] = {1.001, 1.2, 1.5, 2};
  const double Ts[] = {1, 2, 13.15, 100, 1e4};
  for (int i = 0; i < 4; i++)
    for (int j = 0; j < 5; j++) {
      double l = lambdas[i], T = Ts[j], phi = 0.05, d = 1e-9, chi = chi_cs(phi);
      sqw_model *m = model_en(1 - d, l, phi, SQW_HARDCORE_EXACT, SQW_DENSITY_ENSKOG);
      sqw_enskog s;
      CHECK_OK(sqw_enskog_eval(m, T, &s, NULL));
      double B2 = 2 * M_PI / 3 * (1 - (l * l * l - 1) * (exp(1 / T) - 1));
      /* e = 1 - 1e-9: the core's term is short by 2 phi chi exp(eps/T) d
       * (its (1 + e)/2, pressure_inelastic) */
      double want = 1 + 6 * phi / M_PI * chi * B2 - 2 * phi * chi * exp(1 / T) * d;
      CHECK_REL(s.p / T, want, 1e-13, "p/(nT) lambda=%g T=%g", l, T);
      if (l == 1.001)
        CHECK(fabs(s.p / T - (1 + 4 * phi * chi)) < 4 * phi * chi * (0.0031 * expm1(1 / T) + d),
              "lambda -> 1: hard spheres, T=%g: %.17g", T, s.p / T);
      /* gammadot -> 0 with e -> 1 */
      CHECK(s.gammadot < 1e-3 * sqrt(T), "near equilibrium: gammadot %g", s.gammadot);
      sqw_model_free(m);
    }
}

/* For e < 1 only the core's impulses change (the edge's are elastic):
 * p/T is linear in e with slope 2 phi chi g(d+)/chi = 2 phi chi exp(eps/T),
 * the core's weight, and the e-independent rest is the elastic virial. */
static void pressure_inelastic(void) {
  const double Ts[] = {0.5, 13.15, 300};
  for (int j = 0; j < 3; j++) {
    double T = Ts[j], phi = 0.01, chi = chi_cs(phi), p[2];
    const double es[] = {0.7, 0.9};
    for (int i = 0; i < 2; i++) {
      sqw_model *m = model_en(es[i], 1.5, phi, SQW_HARDCORE_EXACT, SQW_DENSITY_ENSKOG);
      sqw_enskog s;
      CHECK_OK(sqw_enskog_eval(m, T, &s, NULL));
      p[i] = s.p / T;
      CHECK_REL(s.p_k, T, 1e-15, "p_k = T");
      sqw_model_free(m);
    }
    double slope = (p[1] - p[0]) / 0.2;
    CHECK_REL(slope, 2 * phi * chi * exp(1 / T), 1e-10, "core's share T=%g", T);
    double B2 = 2 * M_PI / 3 * (1 - (1.5 * 1.5 * 1.5 - 1) * (exp(1 / T) - 1));
    CHECK_REL(p[1] + slope * 0.1, 1 + 6 * phi / M_PI * chi * B2, 1e-12, "e = 1 extrapolated T=%g", T);
  }
}

/* eps/T -> 0: the square well's Enskog state is the hard spheres' (the
 * transfer at beta = 0) to 1e-12 at T = 1e12, and it leaves it like
 * eps/T: the pressure exactly as 2 phi chi expm1(1/T) (1 + e - 2 lambda^3)
 * (the core's weight and the edge's virial), the other terms faster. */
static void hard_sphere_limit(void) {
  const double es[] = {0.9, 0.7};
  const double phis[] = {0.01, 0.05};
  for (int i = 0; i < 2; i++)
    for (int j = 0; j < 2; j++) {
      double e = es[i], phi = phis[j], chi = chi_cs(phi);
      sqw_model *m = model_en(e, 1.5, phi, SQW_HARDCORE_EXACT, SQW_DENSITY_ENSKOG);
      sqw_enskog a, b;
      CHECK_OK(sqw_enskog_eval(m, SQW_T_MAX, &a, NULL));
      CHECK_OK(sqwi_enskog_state(m, SQW_T_MAX, 0, &b));
      const double *x = &a.T, *y = &b.T;
      for (int k = 0; k < 15; k++)
        CHECK_REL(x[k], y[k], 1e-12, "field %d e=%g phi=%g", k, e, phi);
      const double Ts[] = {30, 1e3, 1e4};
      double r[3];
      for (int k = 0; k < 3; k++) {
        double T = Ts[k];
        CHECK_OK(sqw_enskog_eval(m, T, &a, NULL));
        CHECK_OK(sqwi_enskog_state(m, T, 0, &b));
        double pc0 = 2 * (1 + e) * phi * chi;
        CHECK_REL(a.p - b.p, T * 2 * phi * chi * expm1(1 / T) * (1 + e - 2 * 3.375), 1e-9,
                  "p - p_HS T=%g", T);
        CHECK_REL(b.p, T * (1 + pc0), 1e-14, "p_HS");
        r[k] = (a.eta / b.eta - 1) * T; /* -> a constant: O(eps/T) */
      }
      /* the next order is eps/T relative to this one: 1e-3 at T = 1e3 */
      CHECK(fabs(r[1] / r[2] - 1) < 5e-3 && fabs(r[0] / r[2] - 1) < 0.1,
            "eta leaves the hard spheres' like eps/T: %g %g %g", r[0], r[1], r[2]);
      sqw_model_free(m);
    }
}

/* A second method for the edge's integrals: each impulse integrated
 * directly over the signed normal relative speed u = s.g at contact (in
 * units of sqrt(2T/m), so the edge's step 4 eps/m is a = 2 eps/T), whose
 * density is the Maxwellian shifted by the partner's flow, phi(u - b)
 * (b = gammadot sigma s_x s_y), times Grad's 1 + c (u^2 - 1) for an
 * anisotropy along s.  Approaching pairs (u < 0): the core, weight
 * exp(eps/T), particle 1's jump h = (1 + e)|u|/2 along s; the entry,
 * weight 1, h = -(sqrt(u^2 + a) - |u|)/2.  Receding pairs inside: the
 * escape (u > sqrt a), h = -(u - sqrt(u^2 - a))/2, and the bounce
 * (u < sqrt a), h = -u, weight exp(eps/T).  Each coefficient of section
 * 12 is the edge's integral over the core's, times the core's
 * coefficient: no closed form of the edge enters. */
typedef struct edge_q {
  int event; /* 0 core, 1 entry, 2 escape, 3 bounce */
  int what;  /* 0 |u| h, 1 |u| h (u^2 - 1), 2 |u| h (shifted), 3 |u| 2 (h G_n + h^2) */
  double e, a, b;
} edge_q;

static double edge_integrand(double u, void *p) {
  const edge_q *q = p;
  double w = fabs(u), h;
  switch (q->event) {
  case 0: h = (1 + q->e) * w / 2; break;
  case 1: h = -(sqrt(w * w + q->a) - w) / 2; break;
  case 2: h = -(w - sqrt(fmax(w * w - q->a, 0))) / 2; break;
  default: h = -w; break;
  }
  double b = q->what >= 2 ? q->b : 0, f = exp(-(u - b) * (u - b) / 2) / sqrt(2 * M_PI);
  if (q->what == 1) return w * h * (u * u - 1) * f;
  if (q->what == 3) return w * f * 2 * (h * (u - b) + h * h);
  return w * h * f;
}

/* The events' integral of kind `what`, weighted (exp(beta) inside). */
static double edge_sum(double beta, double e, int what, double b, int edge) {
  gsl_integration_workspace *ws = gsl_integration_workspace_alloc(1000);
  double a = 2 * beta, E = exp(beta), sum = 0;
  const int events[2][3] = {{0, -1, -1}, {1, 2, 3}};
  for (int k = 0; k < 3; k++) {
    int ev = events[edge][k];
    if (ev < 0) continue;
    double lo = ev <= 1 ? -40 : ev == 2 ? sqrt(a) : 0, hi = ev <= 1 ? 0 : ev == 2 ? 40 : sqrt(a);
    edge_q q = {ev, what, e, a, b};
    gsl_function F = {edge_integrand, &q};
    double r, err;
    CHECK_SELF(gsl_integration_qags(&F, lo, hi, 1e-14, 1e-12, 1000, ws, &r, &err) == GSL_SUCCESS,
               "quadrature event %d", ev);
    sum += (ev == 1 ? 1 : E) * r;
  }
  gsl_integration_workspace_free(ws);
  return sum;
}

/* d/db at b = 0, Richardson on central differences */
static double edge_slope(double beta, double e, int what, int edge) {
  double h = 1e-3;
  double d1 = edge_sum(beta, e, what, h, edge) - edge_sum(beta, e, what, -h, edge);
  double d2 = edge_sum(beta, e, what, 2 * h, edge) - edge_sum(beta, e, what, -2 * h, edge);
  return (8 * d1 - d2) / (12 * h);
}

static void edge_quadrature(void) {
  gsl_error_handler_t *old = gsl_set_error_handler_off();
  const double betas[] = {0.01, 1 / 13.15, 0.5, 2, 8};
  double e = 0.5; /* any e with 1 - 3e != 0: the core only normalises */
  for (int i = 0; i < 5; i++) {
    double beta = betas[i], E = exp(beta);
    sqwi_well_transfer w;
    CHECK_OK(sqwi_well_transfer_eval(beta, &w));
    CHECK_REL(w.core, E, 1e-15, "core weight");
    double iso = (1 + e) * E * edge_sum(beta, e, 0, 0, 1) / (2 * edge_sum(beta, e, 0, 0, 0));
    double aniso = (1 + e) * E * edge_sum(beta, e, 1, 0, 1) / (2 * edge_sum(beta, e, 1, 0, 0));
    double shear = (1 + e) * E * edge_slope(beta, e, 2, 1) / edge_slope(beta, e, 2, 0);
    double flow = (1 + e) * (1 - 3 * e) * E * edge_slope(beta, e, 3, 1) / (4 * edge_slope(beta, e, 3, 0));
    /* to 1e-9 of the core's term, the scale each is added to */
    double scale = (1 + e) * E;
    CHECK(fabs(w.iso - iso) < 1e-9 * scale, "iso beta=%g: %.15g vs %.15g", beta, w.iso, iso);
    CHECK(fabs(w.aniso - aniso) < 1e-9 * scale, "aniso beta=%g: %.15g vs %.15g", beta, w.aniso, aniso);
    CHECK(fabs(w.shear - shear) < 1e-9 * scale, "shear beta=%g: %.15g vs %.15g", beta, w.shear, shear);
    CHECK(fabs(w.flow - flow) < 1e-9 * scale, "flow beta=%g: %.15g vs %.15g", beta, w.flow, flow);
    /* the pressure's edge term is the virial's, -(exp(eps/T) - 1) */
    CHECK_REL(iso, -expm1(beta), 1e-9, "edge virial beta=%g", beta);
  }
  /* beta = 0 (hard spheres): no edge */
  sqwi_well_transfer w0;
  CHECK_OK(sqwi_well_transfer_eval(0, &w0));
  CHECK(w0.core == 1 && w0.iso == 0 && w0.aniso == 0 && w0.shear == 0 && w0.flow == 0, "beta = 0");
  CHECK(sqwi_well_transfer_eval(-1, &w0) == SQW_EINVAL, "beta < 0");
  CHECK(sqwi_well_transfer_eval(710, &w0) == SQW_ERANGE, "exp(beta) overflows");
  gsl_set_error_handler(old);
}

/* A dilute model's Grad-Enskog state is sqw_steady_eval's, also within
 * 1 % of T_lb, where the gap nu - zeta is integrated (subtracted, eta was
 * 53 % off at T_lb (1 + 1e-15)); and below gammadot_c there is no state
 * (SQW_ENOSOL; it was SQW_ERANGE from the unrepresentable states near
 * T_lb). */
static void dilute_near_lb(void) {
  sqw_params p;
  sqw_params_default(&p);
  sqw_model *m = NULL;
  if (sqw_model_new(&p, &m, NULL)) return;
  sqw_critical c;
  CHECK_OK(sqw_critical_find(m, &c, NULL));
  for (int k = 2; k <= 15; k++) {
    double T = c.T_lb * (1 + pow(10, -k));
    sqw_steady st;
    sqw_enskog en;
    int a = sqw_steady_eval(m, T, &st, NULL), b = sqw_enskog_eval(m, T, &en, NULL);
    if (a != SQW_OK) continue; /* past a double's reach: steady says so too */
    CHECK(b == SQW_OK && fabs(en.gammadot / st.gammadot - 1) < 1e-12 &&
              fabs(en.eta / st.eta - 1) < 1e-12 && fabs(en.Pxy / st.Pxy - 1) < 1e-12,
          "T_lb (1 + 1e-%d): enskog gammadot %.17g eta %.17g, steady %.17g %.17g", k, en.gammadot,
          en.eta, st.gammadot, st.eta);
  }
  sqw_model_free(m);
  p.e = 0.5, p.phi = 0.3;
  if (sqw_model_new(&p, &m, NULL)) return;
  sqw_enskog en;
  sqw_error err = {0};
  int st = sqw_enskog_find(m, 1, &en, &err); /* gammadot_c = 7.69 */
  CHECK(st == SQW_ENOSOL && strcmp(err.param, "gammadot") == 0, "below gammadot_c: %d %s", st,
        err.message);
  sqw_model_free(m);
}

void suite_enskog(void) {
  dilute_near_lb();
  hard_spheres_published();
  elastic_limit();
  phi_to_zero();
  shear_inverse();
  refusals();
  second_virial();
  pressure_inelastic();
  hard_sphere_limit();
  edge_quadrature();
}
