/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test_rheology.c - steady states, critical point and stability
 * (docs/physics.md sections 5-7, 9). */
#include <math.h>
#include <string.h>

#include "harness.h"
#include "internal.h"

static sqw_model *model(double e, double lambda, double phi,
                        sqw_nu12_convention conv) {
  return test_model(e, lambda, phi, conv, SQW_METHOD_FAST);
}

static sqw_model *paper(void) { return model(0.99, 1.5, 0.01, SQW_NU12_PRINTED); }

/* The steady state solves the moment equations of s.5. */
static void steady_state_solves_moment_equations(void) {
  sqw_model *m = paper();
  const double Ts[] = {0.03, 0.5, 0.91, 3.0, 300.0};
  for (int i = 0; i < 5; i++) {
    sqw_steady s;
    sqw_rates r;
    CHECK(sqw_steady_eval(m, Ts[i], &s, NULL) == SQW_OK, "steady at T=%g", Ts[i]);
    CHECK_OK(sqw_rates_eval(m, Ts[i], &r, NULL));
    double nu = r.nu.value, z = r.zeta.value, g = s.gammadot, T = s.T;
    double rT = -2.0 / 3 * g * s.Pxy - z * T;
    double rP = -2 * g * s.Pxy - nu * s.dP;
    double rX = -g * (T - s.dP / 3) - nu * s.Pxy;
    CHECK(fabs(rT) < 1e-14 * z * T && fabs(rP) < 1e-14 * nu * s.dP &&
              fabs(rX) < 1e-14 * g * T,
          "residuals %g %g %g at T=%g", rT, rP, rX, T);
    /* eta by its definition from the Pxy the residuals verify (steady.c
     * builds eta from the gap nu - zeta, not from Pxy); dT = dP is the
     * definition steady.c copies, so a self-consistency check only */
    CHECK_REL(s.eta, -m->nstar * s.Pxy / s.gammadot, 1e-14, "eta = -n* Pxy/gammadot");
    CHECK_SELF(s.dT == s.dP, "dT = dP");
  }
  sqw_model_free(m);
}

/* s.9: the paper's T_c = 0.910 and gammadot_c = 0.0228 at its 3 digits
 * (printed convention); derived moves T_c by ~0.3 %, gammadot_c ~0.05 %. */
static void paper_critical_point(void) {
  sqw_model *m = paper(), *d = model(0.99, 1.5, 0.01, SQW_NU12_DERIVED);
  sqw_critical c, cd;
  CHECK(sqw_critical_find(m, &c, NULL) == SQW_OK, "critical status");
  CHECK(fabs(c.T_c - 0.910) < 5e-4, "T_c = %.6f, paper 0.910", c.T_c);
  CHECK(fabs(c.gammadot_c - 0.0228) < 5e-5, "gammadot_c = %.6f, paper 0.0228", c.gammadot_c);
  CHECK(sqw_critical_find(d, &cd, NULL) == SQW_OK, "critical status derived");
  double dT = cd.T_c / c.T_c - 1, dg = cd.gammadot_c / c.gammadot_c - 1;
  CHECK(dT > 0.002 && dT < 0.004, "derived T_c shift %g (~0.3%%)", dT);
  CHECK(dg > 0.0003 && dg < 0.0007, "derived gammadot_c shift %g (~0.05%%)", dg);
  CHECK(c.T_lb < c.T_c && c.T_nu0 < c.T_lb, "T_nu0 < T_lb < T_c");
  sqw_rates r;
  CHECK_OK(sqw_rates_eval(m, c.T_lb, &r, NULL));
  CHECK_REL(r.nu.value, r.zeta.value, 1e-12, "nu = zeta at T_lb");
  CHECK_OK(sqw_rates_eval(m, c.T_nu0, &r, NULL));
  CHECK(fabs(r.nu.value) < 1e-12 * r.zeta.value, "nu = 0 at T_nu0: %g", r.nu.value);
  sqw_model_free(m);
  sqw_model_free(d);
}

/* T_c does not depend on phi, gammadot_c is proportional to it. */
static void phi_scaling(void) {
  sqw_model *a = model(0.95, 2.0, 0.01, SQW_NU12_PRINTED);
  sqw_model *b = model(0.95, 2.0, 0.0003, SQW_NU12_PRINTED);
  sqw_critical ca, cb;
  CHECK_OK(sqw_critical_find(a, &ca, NULL));
  CHECK_OK(sqw_critical_find(b, &cb, NULL));
  CHECK_REL(cb.T_c, ca.T_c, 1e-10, "T_c independent of phi");
  CHECK_REL(cb.gammadot_c / 0.0003, ca.gammadot_c / 0.01, 1e-10, "gammadot_c ~ phi");
  CHECK_REL(cb.eta_c, ca.eta_c, 1e-10, "eta_c independent of phi");
  CHECK_REL(cb.T_lb, ca.T_lb, 1e-10, "T_lb independent of phi");
  sqw_model_free(a);
  sqw_model_free(b);
}

/* C1 and C2 against finite differences of the computed flow curve, and
 * the paper's closed forms against the definitions. */
static void expansion_coefficients(void) {
  sqw_model *m = paper();
  sqw_critical c;
  CHECK_OK(sqw_critical_find(m, &c, NULL));
  CHECK_REL(c.C1_paper, c.C1, 1e-9, "C1 closed form = G''/(4G)");
  CHECK_REL(c.C2_paper, c.C2, 1e-12, "C2 closed form = eta'/eta");
  double h = 1e-3 * c.T_c;
  sqw_steady sp, sm, s0;
  CHECK_OK(sqw_steady_eval(m, c.T_c + h, &sp, NULL));
  CHECK_OK(sqw_steady_eval(m, c.T_c - h, &sm, NULL));
  CHECK_OK(sqw_steady_eval(m, c.T_c, &s0, NULL));
  CHECK_REL_SELF(s0.gammadot, c.gammadot_c, 1e-14, "gammadot_c = gammadot(T_c)");
  CHECK_REL_SELF(s0.eta, c.eta_c, 1e-14, "eta_c = eta(T_c)");
  double C1 = (sp.gammadot + sm.gammadot - 2 * s0.gammadot) / (2 * h * h * s0.gammadot);
  double C2 = (sp.eta - sm.eta) / (2 * h * s0.eta);
  CHECK_REL(C1, c.C1, 1e-4, "C1 vs flow curve");
  CHECK_REL(C2, c.C2, 1e-5, "C2 vs flow curve");
  /* the square-root law: a state near gammadot_c */
  double g = c.gammadot_c * (1 + 1e-6);
  sqw_steady st[2];
  size_t n;
  CHECK_OK(sqw_steady_find(m, g, st, 2, &n, NULL));
  double pred = c.sqrt_law * sqrt(g - c.gammadot_c);
  CHECK(n == 2, "two states near gammadot_c");
  CHECK_REL(st[0].eta - c.eta_c, pred, 1e-2, "upper: eta - eta_c = +law");
  CHECK_REL(st[1].eta - c.eta_c, -pred, 1e-2, "lower: eta - eta_c = -law");
  sqw_model_free(m);
}

/* d gammadot/dT = 0 at T_c makes det J vanish there: the leading
 * fixed-shear eigenvalue crosses zero at T_c. */
static double lead_eig(double T, void *p, int *status) {
  sqw_stability s;
  *status = sqw_stability_eval(p, T, SQW_MATRIX_FIXED_SHEAR, &s, NULL);
  return s.eig[0].re;
}

static void eigenvalue_crosses_zero_at_Tc(void) {
  sqw_model *m = paper();
  sqw_critical c;
  CHECK_OK(sqw_critical_find(m, &c, NULL));
  int st = 0;
  double a = 0.9 * c.T_c, b = 1.1 * c.T_c;
  double fa = lead_eig(a, m, &st), fb = lead_eig(b, m, &st), root = 0;
  CHECK(fa > 0 && fb < 0, "lower branch unstable, upper stable: %g %g", fa, fb);
  CHECK(sqwi_brent(lead_eig, m, a, b, fa, fb, 1e-13, &root) == SQW_OK, "root");
  CHECK_REL(root, c.T_c, 1e-9, "eigenvalue zero at T_c");
  sqw_model_free(m);
}

/* The paper's M maps the tangent of the steady curve to zero: one
 * eigenvalue vanishes at every T (relative to the others). */
static void paper_matrix_zero_mode(void) {
  sqw_model *m = paper();
  const double Ts[] = {0.025, 0.04, 0.3, 0.91, 5.0, 200.0};
  for (int i = 0; i < 6; i++) {
    sqw_stability s;
    CHECK(sqw_stability_eval(m, Ts[i], SQW_MATRIX_PAPER, &s, NULL) == SQW_OK, "M at %g", Ts[i]);
    double smallest = INFINITY, largest = 0;
    for (int k = 0; k < 3; k++) {
      double a = hypot(s.eig[k].re, s.eig[k].im);
      smallest = fmin(smallest, a);
      largest = fmax(largest, a);
    }
    CHECK(smallest < 1e-12 * largest, "zero mode of M at T=%g: %g vs %g", Ts[i], smallest, largest);
    CHECK(fabs(s.s_linear) < 1e-12 * largest, "s_linear ~ 0 for M at T=%g", Ts[i]);
    CHECK(s.eig[0].re >= s.eig[1].re && s.eig[1].re >= s.eig[2].re, "sorted");
  }
  /* fixed-shear: s_linear approximates the eigenvalue s of smallest
   * modulus; the neglected s^2 term of the cubic bounds its relative
   * error by about A1 |s| / A2 */
  sqw_stability j;
  CHECK_OK(sqw_stability_eval(m, 3.0, SQW_MATRIX_FIXED_SHEAR, &j, NULL));
  double s0 = j.eig[0].re;
  CHECK_REL(j.s_linear, s0, 2 * j.A1 * fabs(s0) / j.A2, "s_linear ~ leading eigenvalue");
  sqw_model_free(m);
}

/* gammadot(T) is monotone on each branch: decreasing on (T_lb, T_c),
 * increasing above T_c. */
static void branches_are_monotone(void) {
  sqw_model *m = paper();
  sqw_critical c;
  CHECK_OK(sqw_critical_find(m, &c, NULL));
  double prev = INFINITY;
  int ok = 1;
  for (int i = 1; i <= 40; i++) {
    double T = c.T_lb * pow(c.T_c / c.T_lb, i / 40.0);
    sqw_steady s;
    if (sqw_steady_eval(m, T, &s, NULL) != SQW_OK) { ok = 0; break; }
    if (!(s.gammadot <= prev * (1 + 1e-15))) ok = 0;
    prev = s.gammadot;
  }
  CHECK(ok, "lower branch decreasing");
  prev = 0;
  ok = 1;
  for (int i = 0; i <= 40; i++) {
    double T = c.T_c * pow(1e4 / c.T_c, i / 40.0);
    sqw_steady s;
    CHECK_OK(sqw_steady_eval(m, T, &s, NULL));
    if (!(s.gammadot >= prev * (1 - 1e-15))) ok = 0;
    prev = s.gammadot;
  }
  CHECK(ok, "upper branch increasing");
  sqw_model_free(m);
}

/* States at a shear rate: none below gammadot_c, two above, each solving
 * gammadot(T) = G, on the right side of T_c, with the right stability. */
static void shear_states(void) {
  sqw_model *m = paper();
  sqw_critical c;
  CHECK_OK(sqw_critical_find(m, &c, NULL));
  sqw_steady s[2];
  size_t n = 99;
  CHECK(sqw_steady_find(m, 0.999 * c.gammadot_c, s, 2, &n, NULL) == SQW_OK && n == 0,
        "no state below gammadot_c (n=%zu)", n);
  const double gs[] = {1.000001, 1.5, 10.0};
  for (int i = 0; i < 3; i++) {
    double g = gs[i] * c.gammadot_c;
    CHECK(sqw_steady_find(m, g, s, 2, &n, NULL) == SQW_OK && n == 2, "two states at %g", g);
    if (n != 2) continue;
    CHECK(s[0].T > c.T_c && s[1].T < c.T_c && s[1].T > c.T_lb, "either side of T_c");
    CHECK_REL(s[0].gammadot, g, 1e-12, "upper solves gammadot(T) = G");
    CHECK_REL(s[1].gammadot, g, 1e-12, "lower solves gammadot(T) = G");
    CHECK(s[0].branch == SQW_BRANCH_UPPER && s[1].branch == SQW_BRANCH_LOWER, "labels");
    CHECK(s[0].stable && !s[1].stable, "upper stable, lower unstable");
  }
  /* T_c +- sqrt(1e-6/C1) at gammadot_c (1 + 1e-6) */
  CHECK_OK(sqw_steady_find(m, c.gammadot_c * (1 + 1e-6), s, 2, &n, NULL));
  double off = sqrt(1e-6 / c.C1);
  CHECK_REL(s[0].T - c.T_c, off, 2e-2, "upper offset");
  CHECK_REL(c.T_c - s[1].T, off, 2e-2, "lower offset");
  sqw_model_free(m);
}

/* Upper branch at high shear: T/T_B and eta/eta_B tend to the limits L
 * that the first-order rates give against the all-order hard-sphere ones
 * (1 - 5 delta/6 etc., derived in the README), like 1/T. */
static void upper_branch_tends_to_bagnold(void) {
  double e = 0.99, d = 1 - e;
  sqw_model *m = paper();
  double LT = (1 - 5 * d / 6) * 3 * (1 + e) * (1 + e) * (3 - e) * (3 - e) / (16 * (2 + e));
  double Leta = (1 - 5 * d / 6) * 6 * (1 + e) * (3 - e) * (3 - e) / (16 * (2 + e)) * sqrt(LT);
  double prevT = 0, prevE = 0;
  for (double T = 1e2; T <= 1e4; T *= 10) {
    sqw_steady s;
    sqw_bagnold b;
    CHECK_OK(sqw_steady_eval(m, T, &s, NULL));
    CHECK_OK(sqw_bagnold_eval(m, s.gammadot, &b, NULL));
    double devT = s.T / b.T - LT, devE = s.eta / b.eta - Leta;
    CHECK(fabs(devT) < 5 / T && fabs(devE) < 5 / T, "T=%g devs %g %g", T, devT, devE);
    if (prevT != 0) {
      CHECK(fabs(prevT / devT - 10) < 1, "T/T_B - L ~ 1/T: %g", prevT / devT);
      CHECK(fabs(prevE / devE - 10) < 1, "eta/eta_B - L ~ 1/T: %g", prevE / devE);
    }
    prevT = devT;
    prevE = devE;
  }
  /* the limits themselves, at the top of the range: within 5/T */
  const double Ts[] = {1e10, 1e11}; /* T_B(gammadot(1e12)) is above SQW_T_MAX */
  for (int i = 0; i < 2; i++) {
    sqw_steady s;
    sqw_bagnold b;
    CHECK(sqw_steady_eval(m, Ts[i], &s, NULL) == SQW_OK &&
              sqw_bagnold_eval(m, s.gammadot, &b, NULL) == SQW_OK,
          "state and Bagnold at %g", Ts[i]);
    CHECK(fabs(s.T / b.T - LT) < 5 / Ts[i] && fabs(s.eta / b.eta - Leta) < 5 / Ts[i],
          "T = %g: T/T_B = %.15g (L %.15g), eta/eta_B = %.15g (L %.15g)", Ts[i], s.T / b.T, LT,
          s.eta / b.eta, Leta);
  }
  CHECK(fabs(LT - 1) < d && fabs(Leta - 1) < d, "limits are 1 + O(delta)");
  sqw_model_free(m);
}

static void bad_inputs(void) {
  sqw_model *m = paper();
  sqw_error err;
  sqw_steady s[2];
  sqw_stability stab;
  sqw_critical c;
  size_t n;
  int ps[2];
  const double bad[] = {0, -1, NAN, INFINITY, -INFINITY};
  for (int i = 0; i < 5; i++) {
    CHECK(sqw_steady_eval(m, bad[i], s, &err) == SQW_EINVAL && strstr(err.message, "T"), "steady T");
    CHECK(sqw_steady_find(m, bad[i], s, 2, &n, &err) == SQW_EINVAL && strstr(err.message, "gammadot"),
          "shear gammadot");
    CHECK(sqw_stability_eval(m, bad[i], 0, &stab, &err) == SQW_EINVAL && strstr(err.message, "T"),
          "stability T");
    double Ts[2] = {1.0, bad[i]};
    CHECK(sqw_flow_curve_eval(m, Ts, 2, s, ps, &err) == SQW_EINVAL && strncmp(err.message, "T[1] = ", 7) == 0 &&
              err.index == 1 && strcmp(err.param, "T") == 0,
          "flow T: %s (index %lld)", err.message, err.index);
  }
  CHECK(sqw_stability_eval(m, 1, (sqw_matrix)5, &stab, &err) == SQW_EINVAL &&
            strstr(err.message, "matrix"), "matrix kind");
  CHECK(sqw_critical_find(NULL, &c, &err) == SQW_EINVAL && strstr(err.message, "model"), "crit NULL");
  CHECK(sqw_critical_find(m, NULL, &err) == SQW_EINVAL, "crit out NULL");
  CHECK(sqw_steady_find(m, 1, NULL, 2, &n, &err) == SQW_EINVAL, "shear out NULL");
  CHECK(sqw_steady_find(m, 1, s, 2, NULL, &err) == SQW_EINVAL, "shear n NULL");
  CHECK(sqw_flow_curve_eval(m, NULL, 2, s, ps, &err) == SQW_EINVAL, "flow T NULL");
  /* below T_lb: no solution, a status, not a NaN */
  CHECK(sqw_steady_eval(m, 0.015, s, &err) == SQW_ENOSOL && strstr(err.message, "T_lb"),
        "no steady state below T_lb: %s", err.message);
  CHECK(sqw_stability_eval(m, 0.015, 0, &stab, &err) == SQW_ENOSOL, "no stability below T_lb");
  double Ts[2] = {0.015, 1.0};
  CHECK(sqw_flow_curve_eval(m, Ts, 2, s, ps, &err) == SQW_OK && ps[0] == SQW_ENOSOL && ps[1] == SQW_OK,
        "flow flags the point without a state");
  sqw_model_free(m);
  /* e = 1: no sheared steady state anywhere */
  sqw_model *el = model(1.0, 1.5, 0.01, SQW_NU12_PRINTED);
  CHECK(sqw_critical_find(el, &c, &err) == SQW_ENOSOL, "no critical point at e = 1");
  CHECK(sqw_steady_eval(el, 1.0, s, &err) == SQW_ENOSOL, "no steady state at e = 1");
  CHECK(sqw_steady_find(el, 0.1, s, 2, &n, &err) == SQW_OK && n == 0, "no shear state at e = 1");
  sqw_model_free(el);
}

void suite_rheology(void) {
  steady_state_solves_moment_equations();
  paper_critical_point();
  phi_scaling();
  expansion_coefficients();
  eigenvalue_crosses_zero_at_Tc();
  paper_matrix_zero_mode();
  branches_are_monotone();
  shear_states();
  upper_branch_tends_to_bagnold();
  bad_inputs();
}

/* Transients: above gammadot_c the gas settles on the upper branch (the
 * state sqw_steady_find finds), below it T runs away towards zero. */
/* sqw_evolve_opts_check gives sqw_evolve_run's verdict, and its message, on
 * every option that needs no model; what needs one (T0 > T_lb, gammadot
 * within the model's range) it lets through for sqw_evolve_run to refuse. */
static void evolve_opts_check_agrees(const sqw_model *m, double T_lb) {
  const sqw_evolve_opts base = {.gammadot = 0.03, .T0 = 1, .dP0 = 0, .Pxy0 = 0, .tmax = 10};
  sqw_evolve_opts cases[16];
  int nc = 0;
  const double bad[] = {0, -1, NAN, INFINITY};
  for (int i = 0; i < 4; i++) {
    cases[nc] = base; cases[nc++].gammadot = bad[i];
    cases[nc] = base; cases[nc++].T0 = bad[i];
    cases[nc] = base; cases[nc++].tmax = bad[i];
  }
  cases[nc] = base; cases[nc++].dP0 = 3.0000001;    /* Pyy < 0 */
  cases[nc] = base; cases[nc++].dP0 = -1.5000001;   /* Pxx < 0 */
  cases[nc] = base; cases[nc++].Pxy0 = 1.0000001;   /* Pxy^2 > Pxx Pyy = 1 */
  cases[nc] = base; cases[nc++].steady_tol = 1;
  sqw_evolve_point pts[8];
  size_t n;
  sqw_evolve_stop why;
  for (int i = 0; i < nc; i++) {
    sqw_error e1 = {0}, e2 = {0};
    int s1 = sqw_evolve_opts_check(&cases[i], &e1), s2 = sqw_evolve_run(m, &cases[i], pts, 8, &n, &why, &e2);
    CHECK(s1 == SQW_EINVAL && s2 == SQW_EINVAL && strcmp(e1.message, e2.message) == 0,
          "opts check case %d: %d '%s' against sqw_evolve_run's %d '%s'", i, s1, e1.message, s2, e2.message);
  }
  sqw_evolve_opts cold = base, fast = base, edge = base;
  cold.T0 = 0.5 * T_lb;
  fast.gammadot = 1e300;
  edge.dP0 = 3, edge.Pxy0 = 0; /* Pyy = 0 exactly: realizable */
  CHECK(sqw_evolve_opts_check(&cold, NULL) == SQW_OK && sqw_evolve_run(m, &cold, pts, 8, &n, &why, NULL) == SQW_EINVAL,
        "T0 below T_lb: only sqw_evolve_run knows");
  CHECK(sqw_evolve_opts_check(&fast, NULL) == SQW_OK && sqw_evolve_run(m, &fast, pts, 8, &n, &why, NULL) == SQW_EINVAL,
        "gammadot above the model's range: only sqw_evolve_run knows");
  CHECK(sqw_evolve_opts_check(&edge, NULL) == SQW_OK, "dP0 = 3 T0 is a realizable start");
  CHECK(sqw_evolve_opts_check(NULL, NULL) == SQW_EINVAL, "opts NULL");
}

void suite_evolve(void) {
  sqw_params p;
  sqw_params_default(&p);
  sqw_model *m;
  sqw_model_new(&p, &m, NULL);
  sqw_critical c;
  CHECK_OK(sqw_critical_find(m, &c, NULL));
  sqw_evolve_point pts[64];
  size_t n;
  sqw_evolve_stop why;
  sqw_error err;
  const double gs[] = {1.01, 1.3, 3.0};
  const double T0s[] = {0.05, 0.5, 20.0};
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      double g = gs[i] * c.gammadot_c;
      sqw_evolve_opts o = {.gammadot = g, .T0 = T0s[j], .dP0 = 0, .Pxy0 = 0, .tmax = 1e8, .steady_tol = 0};
      n = 0;
      int st = sqw_evolve_run(m, &o, pts, 64, &n, &why, &err);
      sqw_steady s[2];
      size_t ns;
      CHECK_OK(sqw_steady_find(m, g, s, 2, &ns, NULL));
      /* from a start on the lower branch's cold side it may fall below T_lb */
      if (st == SQW_OK && why == SQW_STOP_COLD && T0s[j] < s[1].T) continue;
      CHECK(st == SQW_OK && why == SQW_STOP_STEADY, "evolve g=%g T0=%g: st %d why %d", g, T0s[j], st, why);
      CHECK_REL(LAST_OR_NAN(pts, n, 64, T), s[0].T, 1e-6, "ends on the upper state g=%g T0=%g", g, T0s[j]);
      CHECK_REL(LAST_OR_NAN(pts, n, 64, Pxy), s[0].Pxy, 1e-6, "Pxy of the upper state");
      CHECK(n >= 2 && n <= 64 && pts[0].t == 0 && pts[0].T == T0s[j], "series bounds");
      int mono = 1;
      for (size_t k = 1; k < n && k < 64; k++) mono &= pts[k].t > pts[k - 1].t;
      CHECK(mono, "times increase");
    }
  sqw_evolve_opts below = {.gammadot = 0.8 * c.gammadot_c, .T0 = 1.0, .dP0 = 0, .Pxy0 = 0, .tmax = 1e8, .steady_tol = 0};
  n = 0;
  CHECK(sqw_evolve_run(m, &below, pts, 64, &n, &why, &err) == SQW_OK && why == SQW_STOP_COLD &&
            LAST_OR_NAN(pts, n, 64, T) < c.T_lb,
        "below gammadot_c: T runs away (why %d, T %g)", why, LAST_OR_NAN(pts, n, 64, T));
  n = 0;
  sqw_evolve_opts brief = {.gammadot = 2 * c.gammadot_c, .T0 = 1.0, .dP0 = 0, .Pxy0 = 0, .tmax = 10.0, .steady_tol = 0};
  CHECK(sqw_evolve_run(m, &brief, pts, 64, &n, &why, &err) == SQW_OK && why == SQW_STOP_TIME &&
            LAST_OR_NAN(pts, n, 64, t) == 10.0,
        "time limit");
  /* bad inputs */
  const double bad[] = {0, -1, NAN, INFINITY};
  for (int i = 0; i < 4; i++) {
    sqw_evolve_opts o = {.gammadot = bad[i], .T0 = 1, .dP0 = 0, .Pxy0 = 0, .tmax = 10, .steady_tol = 0};
    CHECK(sqw_evolve_run(m, &o, pts, 64, &n, &why, &err) == SQW_EINVAL && strstr(err.message, "gammadot"), "gammadot");
    o.gammadot = 0.03;
    o.T0 = bad[i];
    CHECK(sqw_evolve_run(m, &o, pts, 64, &n, &why, &err) == SQW_EINVAL && strstr(err.message, "T0"), "T0");
    o.T0 = 1;
    o.tmax = bad[i];
    CHECK(sqw_evolve_run(m, &o, pts, 64, &n, &why, &err) == SQW_EINVAL && strstr(err.message, "tmax"), "tmax");
    o.tmax = 10;
    if (i >= 2) {
      o.dP0 = bad[i];
      CHECK(sqw_evolve_run(m, &o, pts, 64, &n, &why, &err) == SQW_EINVAL && strstr(err.message, "dP0"), "dP0");
      o.dP0 = 0;
      o.Pxy0 = bad[i];
      CHECK(sqw_evolve_run(m, &o, pts, 64, &n, &why, &err) == SQW_EINVAL && strstr(err.message, "Pxy0"), "Pxy0");
    }
  }
  sqw_evolve_opts ok = {.gammadot = 0.03, .T0 = 1, .dP0 = 0, .Pxy0 = 0, .tmax = 10, .steady_tol = 0};
  CHECK(sqw_evolve_run(m, &ok, pts, 1, &n, &why, &err) == SQW_EINVAL && strstr(err.message, "cap"), "cap");
  CHECK(sqw_evolve_run(m, NULL, pts, 64, &n, &why, &err) == SQW_EINVAL, "opts NULL");
  ok.T0 = 0.5 * c.T_lb;
  CHECK(sqw_evolve_run(m, &ok, pts, 64, &n, &why, &err) == SQW_EINVAL && strstr(err.message, "T_lb"), "T0 below T_lb");
  evolve_opts_check_agrees(m, c.T_lb);
  sqw_model_free(m);
}
