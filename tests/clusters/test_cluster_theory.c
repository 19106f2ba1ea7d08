/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test_cluster_theory.c - Smoluchowski's exact solution against a direct
 * integration of the truncated equations, the gelation tail against
 * Stirling, the fits on exact and noisy synthetic data, and the cluster
 * scaling against Bagnold. */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "harness.h"
#include "sqwell_cluster.h"

/* The truncated system dc_k/dt = g sum_{i+j=k} K i j c_i c_j
 * - K k c_k sum_j j c_j for k <= KMAX; g = 1/2 is the printed equation. */
#define KMAX 200
typedef struct smol { double K, gain; } smol;

static int smol_rhs(double t, const double *c, double *dc, void *p) {
  (void)t;
  const smol *s = p;
  double m1 = 0;
  for (int j = 1; j <= KMAX; j++) m1 += j * c[j - 1];
  for (int k = 1; k <= KMAX; k++) {
    double gain = 0;
    for (int i = 1; i < k; i++) gain += (double)i * (k - i) * c[i - 1] * c[k - i - 1];
    dc[k - 1] = s->K * (s->gain * gain - k * c[k - 1] * m1);
  }
  return GSL_SUCCESS;
}

/* Integrates c (KMAX values, c[k-1] = c_k) from t0 to t1. */
static void smol_integrate(smol *s, double *c, double t0, double t1) {
  gsl_odeiv2_system sys = {smol_rhs, NULL, KMAX, s};
  gsl_odeiv2_driver *d = gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd,
                                                       1e-3, 1e-15, 1e-13);
  int st = gsl_odeiv2_driver_apply(d, &t0, t1, c);
  CHECK(st == GSL_SUCCESS, "odeiv2 status %d", st);
  gsl_odeiv2_driver_free(d);
}

static double moment(const double *c, int p) {
  double m = 0;
  for (int k = KMAX; k >= 1; k--) m += pow(k, p) * c[k - 1];
  return m;
}

/* Exact c_k against the ODE at K0 t = 0.1, 0.3, 0.5 (well before t_g).
 * Measured: max |c_k - ODE| = 1.1e-16 over all k <= 200 at each time
 * (the ODE's tolerance: 1e-15 absolute, 1e-13 relative), at most 2e-14
 * relative where c_k > 1e-3; M1 and M2 to 1e-14. */
static void exact_against_ode(void) {
  const double K0 = 0.37;
  smol s = {K0, 0.5};
  double c[KMAX] = {1}, ck[KMAX + 1], t = 0;
  const double xs[] = {0.1, 0.3, 0.5};
  for (int n = 0; n < 3; n++) {
    double t1 = xs[n] / K0;
    smol_integrate(&s, c, t, t1);
    t = t1;
    CHECK(sqw_smol_product_ck(K0, t, KMAX, ck, NULL) == SQW_OK, "ck");
    double worst = 0, worst_rel = 0;
    for (int k = 1; k <= KMAX; k++) {
      worst = fmax(worst, fabs(ck[k] - c[k - 1]));
      if (c[k - 1] > 1e-3) worst_rel = fmax(worst_rel, fabs(ck[k] / c[k - 1] - 1));
    }
    if (getenv("SQW_VERBOSE"))
      fprintf(stderr, "K0 t = %g: max abs %.2e, rel (c_k > 1e-3) %.2e\n", xs[n], worst, worst_rel);
    CHECK(worst < 1e-15, "K0 t = %g: max |c_k - ODE| = %.2e", xs[n], worst);
    CHECK(worst_rel < 1e-12, "K0 t = %g: relative %.2e where c_k > 1e-3", xs[n], worst_rel);
    double M2 = 0, tg = 0;
    CHECK(sqw_smol_product_M2(K0, 1, t, &M2, &tg, NULL) == SQW_OK, "M2");
    CHECK_REL(M2, 1 / (1 - xs[n]), 1e-15, "M2 closed form");
    CHECK_REL(tg, 1 / K0, 1e-15, "gel time");
    CHECK_REL(moment(c, 1), 1, 1e-13, "ODE conserves mass");
    CHECK_REL(moment(c, 2), M2, 1e-13, "ODE M2 at K0 t = %g", xs[n]);
  }
  /* the closed form sums to M1 = 1, M2 = 1/(1 - K0 t) */
  double *big = malloc(5001 * sizeof *big), m1 = 0, m2 = 0;
  CHECK(sqw_smol_product_ck(1, 0.5, 5000, big, NULL) == SQW_OK, "ck 5000");
  for (int k = 5000; k >= 1; k--) m1 += k * big[k], m2 += (double)k * k * big[k];
  CHECK_REL(m1, 1, 1e-14, "sum k c_k");
  CHECK_REL(m2, 2, 1e-14, "sum k^2 c_k");
  /* small k by hand: c_2 = x e^(-2x)/2, c_3 = x^2 e^(-3x)/2 */
  CHECK_REL(big[1], exp(-0.5), 1e-15, "c_1");
  CHECK_REL(big[2], 0.5 * exp(-1.0) / 2, 1e-14, "c_2");
  CHECK_REL(big[3], 1.0 * 0.25 * exp(-1.5) / 2, 1e-14, "c_3");
  /* t = 0: monodisperse */
  CHECK(sqw_smol_product_ck(1, 0, 5, big, NULL) == SQW_OK && big[1] == 1 && big[2] == 0 &&
            big[5] == 0, "t = 0");
  free(big);
}

/* At t_g: c_k = k^(-5/2) exp(-S)/sqrt(2 pi), S = 1/(12k) - 1/(360k^3) +
 * 1/(1260 k^5) (Stirling; the next term is below 1e-10 at k = 10).
 * Measured worst relative deviation up to k = 1e6: 6.2e-10 (lgamma and
 * k ln k near 1.4e7 each, cancelling to ln c_k ~ -36). */
static void gelation_tail(void) {
  size_t kmax = 1000000;
  double *ck = malloc((kmax + 1) * sizeof *ck);
  CHECK(sqw_smol_product_ck(2.5, 0.4, kmax, ck, NULL) == SQW_OK, "at t_g");
  double worst = 0;
  for (size_t k = 10; k <= kmax; k = k < 100 ? k + 1 : k * 2 + 1) {
    double dk = (double)k, S = 1 / (12 * dk) - 1 / (360 * dk * dk * dk) + 1 / (1260 * pow(dk, 5));
    double want = pow(dk, -2.5) * exp(-S) / sqrt(2 * M_PI);
    worst = fmax(worst, fabs(ck[k] / want - 1));
  }
  if (getenv("SQW_VERBOSE")) fprintf(stderr, "Stirling tail: worst relative %.2e\n", worst);
  CHECK(worst < 2e-9, "Stirling tail: worst relative %.2e", worst);
  /* the power-law fit sees the local slope 5/2 - dS/d ln k = 5/2 - 1/(12k),
   * k >= 20: beta between 5/2 - 1/240 and 5/2 */
  for (size_t k = 0; k <= 1000; k++) ck[k] *= 1e15; /* as counts */
  sqw_fit_powerlaw_result f;
  CHECK(sqw_fit_powerlaw(ck, 1001, 20, 1000, &f, NULL) == SQW_OK, "fit");
  if (getenv("SQW_VERBOSE")) fprintf(stderr, "beta at t_g, k in [20, 1000]: %.6f\n", f.beta);
  CHECK(f.beta > 2.5 - 1.0 / 240 && f.beta < 2.5 && f.n_used == 981 && f.n_skipped == 0, "beta at t_g %.6f",
        f.beta);
  free(ck);
}

/* The paper's M2(0)/(1 - 2 M2(0) K0 t) is the kernel 2 K0 i j; dropping the
 * 1/2 of the gain term instead does not conserve mass. */
static void factor_two(void) {
  const double K0 = 0.2, M20 = 1.5, t1 = 0.4 / (2 * K0 * M20);
  double c[KMAX] = {0.5, 0.25}, c2[KMAX] = {0.5, 0.25}, c3[KMAX] = {0.5, 0.25};
  CHECK_REL(moment(c, 1), 1, 1e-15, "start M1");
  CHECK_REL(moment(c, 2), M20, 1e-15, "start M2");
  smol doubled = {2 * K0, 0.5}, printed = {K0, 0.5}, nohalf = {K0, 1};
  smol_integrate(&doubled, c, 0, t1);
  smol_integrate(&printed, c2, 0, t1);
  smol_integrate(&nohalf, c3, 0, t1);
  double paper = M20 / (1 - 2 * M20 * K0 * t1), lib = 0;
  CHECK_REL(moment(c, 2), paper, 1e-12, "kernel 2 K0 ij gives the paper's M2");
  CHECK(sqw_smol_product_M2(2 * K0, M20, t1, &lib, NULL, NULL) == SQW_OK, "M2");
  CHECK_REL(lib, paper, 1e-15, "library with 2 K0");
  CHECK(sqw_smol_product_M2(K0, M20, t1, &lib, NULL, NULL) == SQW_OK, "M2");
  CHECK_REL(moment(c2, 2), lib, 1e-12, "printed kernel: M2_0/(1 - K0 M2_0 t)");
  CHECK(fabs(moment(c2, 2) - paper) > 0.1, "the two differ");
  CHECK(fabs(moment(c3, 1) - 1) > 0.05, "no 1/2: M1 = %g is not conserved", moment(c3, 1));
}

static void fit_exact(void) {
  /* 1/M2 = alpha1 - alpha2 (t - t_c) at t = 170 ... 200, window [180, 195] */
  double t[61], M2[61];
  for (int i = 0; i < 61; i++) t[i] = 170 + 0.5 * i, M2[i] = 1 / (0.8 - 0.012 * (t[i] - 180));
  sqw_fit_m2_opts o = {.t_c = 180, .t_lo = 180, .t_hi = 195};
  sqw_fit_m2_result f;
  memset(&f, 0xff, sizeof f);
  CHECK(sqw_fit_m2(t, M2, 61, &o, &f, NULL) == SQW_OK && f.n_used == 31, "fit %zu", f.n_used);
  CHECK(f.reserved[0] == 0 && f.reserved[SQW_RESERVED - 1] == 0, "reserved zeroed");
  CHECK_REL(f.alpha1, 0.8, 1e-14, "alpha1");
  CHECK_REL(f.alpha2, 0.012, 1e-12, "alpha2");
  CHECK_REL(f.K0, f.alpha2, 0, "K0 = alpha2");
  CHECK(f.alpha1_err < 1e-14 && f.alpha2_err < 1e-14 && f.rms < 1e-15, "errors %g %g",
        f.alpha1_err, f.alpha2_err);
  /* K0 from 1/M2 = 1 - K0 t (fixed intercept) */
  for (int i = 0; i < 61; i++) t[i] = 0.1 * i, M2[i] = 1 / (1 - 0.137 * t[i]);
  sqw_fit_m2_opts o1 = {.t_hi = 6, .fix_alpha1 = 1, .alpha1_value = 1};
  CHECK(sqw_fit_m2(t, M2, 61, &o1, &f, NULL) == SQW_OK && f.n_used == 61, "fixed");
  CHECK_REL(f.K0, 0.137, 1e-14, "K0");
  CHECK(f.alpha1 == 1 && f.alpha1_err == 0 && f.cov == 0, "fixed alpha1");
  /* the power law, with two empty bins */
  double n[11] = {0};
  for (int k = 1; k <= 10; k++) n[k] = 1e5 * pow(k, -2.67);
  n[4] = n[7] = 0;
  sqw_fit_powerlaw_result p;
  memset(&p, 0xff, sizeof p);
  CHECK(sqw_fit_powerlaw(n, 11, 1, 10, &p, NULL) == SQW_OK, "power law");
  CHECK(p.reserved[0] == 0 && p.reserved[SQW_RESERVED - 1] == 0, "reserved zeroed");
  CHECK_REL(p.beta, 2.67, 1e-14, "beta");
  CHECK_REL(p.ln_amp, log(1e5), 1e-14, "amplitude");
  CHECK(p.n_used == 8 && p.n_skipped == 2 && p.chi2_dof < 1e-20, "bins %zu %zu", p.n_used,
        p.n_skipped);
}

/* Noisy synthetic data, 400 seeds: the pulls (estimate - truth)/error have
 * mean 0 and variance 1 (48/46 for alpha2: Student t) if the reported
 * errors are right.  Measured: alpha2 pulls mean -0.012, variance 1.129;
 * beta pulls mean 0.036, variance 0.978; mean chi2_dof 1.016.  Bands:
 * about 3.5 sampling standard deviations (sd of the mean 0.05, of the
 * variance 0.07, of the mean chi2_dof 0.025). */
static void fit_noisy(void) {
  gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(r, 2026);
  double sa = 0, saa = 0, sb = 0, sbb = 0, schi = 0;
  const int runs = 400;
  for (int run = 0; run < runs; run++) {
    double t[50], M2[50];
    for (int i = 0; i < 50; i++) {
      t[i] = 180 + 0.3 * i;
      M2[i] = 1 / (0.8 - 0.012 * (t[i] - 180) + gsl_ran_gaussian(r, 0.005));
    }
    sqw_fit_m2_opts o = {.t_c = 180, .t_lo = 180, .t_hi = 200};
    sqw_fit_m2_result f;
    CHECK(sqw_fit_m2(t, M2, 50, &o, &f, NULL) == SQW_OK, "noisy M2 fit");
    double pa = (f.alpha2 - 0.012) / f.alpha2_err;
    sa += pa, saa += pa * pa;
    double n[11] = {0};
    for (int k = 1; k <= 10; k++) n[k] = gsl_ran_poisson(r, 1e5 * pow(k, -2.67));
    sqw_fit_powerlaw_result p;
    CHECK(sqw_fit_powerlaw(n, 11, 1, 10, &p, NULL) == SQW_OK, "noisy power law");
    double pb = (p.beta - 2.67) / p.beta_err;
    sb += pb, sbb += pb * pb, schi += p.chi2_dof;
  }
  gsl_rng_free(r);
  double ma = sa / runs, va = saa / runs - ma * ma, mb = sb / runs, vb = sbb / runs - mb * mb;
  CHECK(fabs(ma) < 0.18 && va > 0.75 && va < 1.25, "alpha2 pulls: mean %.3f var %.3f", ma, va);
  CHECK(fabs(mb) < 0.18 && vb > 0.75 && vb < 1.25, "beta pulls: mean %.3f var %.3f", mb, vb);
  CHECK(fabs(schi / runs - 1) < 0.1, "mean chi2_dof %.3f", schi / runs);
  if (getenv("SQW_VERBOSE"))
    fprintf(stderr, "pulls: alpha2 %.3f %.3f, beta %.3f %.3f, chi2 %.3f\n", ma, va, mb, vb,
            schi / runs);
}

/* Bagnold for a gas of clusters (phi unchanged, mass M2, diameter
 * M2^(1/3)): eta = M2^(2/3) eta_B(gammadot).  The cluster-gas form maps it
 * onto eta_B; the paper's leaves a factor M2^(4/3). */
static void scaling_bagnold(void) {
  sqw_model *m = test_model(0.9, 1.5, 0.01, SQW_NU12_PRINTED, SQW_METHOD_PLAIN);
  const double M2s[] = {1, 3.7, 50, 1e4};
  for (int i = 0; i < 4; i++) {
    double M2 = M2s[i], gd = 0.01, e1, g1, e2, g2, back_e, back_g;
    sqw_bagnold b, be;
    CHECK(sqw_bagnold_eval(m, gd, &b, NULL) == SQW_OK, "bagnold");
    double eta = pow(M2, 2.0 / 3) * b.eta;
    CHECK(sqw_cluster_scale(SQW_SCALING_CLUSTER_GAS, M2, eta, gd, &e1, &g1, NULL) == SQW_OK,
          "gas");
    CHECK(sqw_bagnold_eval(m, g1, &be, NULL) == SQW_OK, "bagnold eff");
    CHECK_REL(e1, be.eta, 1e-14, "cluster gas on Bagnold at M2 = %g", M2);
    CHECK(sqw_cluster_scale(SQW_SCALING_PAPER, M2, eta, gd, &e2, &g2, NULL) == SQW_OK, "paper");
    CHECK(sqw_bagnold_eval(m, g2, &be, NULL) == SQW_OK, "bagnold eff");
    CHECK_REL(e2 / be.eta, pow(M2, 4.0 / 3), 1e-14, "paper's form off Bagnold at M2 = %g", M2);
    /* the two forms are inverse to each other */
    CHECK(sqw_cluster_scale(SQW_SCALING_PAPER, M2, e1, g1, &back_e, &back_g, NULL) == SQW_OK,
          "back");
    CHECK_REL(back_e, eta, 1e-15, "inverse eta");
    CHECK_REL(back_g, gd, 1e-15, "inverse gammadot");
  }
  sqw_model_free(m);
}

int cluster_status_is(int st, int want, const sqw_error *err, const char *param); /* test_cluster.c */

static void bad_input(void) {
  sqw_error e = {0};
  double ck[4] = {7, 7, 7, 7}, M2 = 7, tg = 7;
  CHECK(cluster_status_is(sqw_smol_product_ck(0, 1, 3, ck, &e), SQW_EINVAL, &e, "K0"), "%s", e.message);
  CHECK(cluster_status_is(sqw_smol_product_ck(NAN, 1, 3, ck, &e), SQW_EINVAL, &e, "K0"), "%s", e.message);
  CHECK(cluster_status_is(sqw_smol_product_ck(1, -1, 3, ck, &e), SQW_EINVAL, &e, "t"), "%s", e.message);
  CHECK(cluster_status_is(sqw_smol_product_ck(1, 0.5, 0, ck, &e), SQW_EINVAL, &e, "kmax"), "%s", e.message);
  CHECK(cluster_status_is(sqw_smol_product_ck(1, 0.5, 3, NULL, &e), SQW_EINVAL, &e, "ck"), "%s", e.message);
  CHECK(cluster_status_is(sqw_smol_product_ck(1, 1.0000001, 3, ck, &e), SQW_ERANGE, &e, "gel"), "%s", e.message);
  CHECK(cluster_status_is(sqw_smol_product_ck(1e300, 1e300, 3, ck, &e), SQW_ERANGE, &e, "gel"), "%s", e.message);
  CHECK(ck[0] == 7 && ck[3] == 7, "ck written on failure");
  CHECK(sqw_smol_product_ck(1, 1, 3, ck, NULL) == SQW_OK, "t = t_g is allowed");
  CHECK(cluster_status_is(sqw_smol_product_M2(1, 0.5, 0.1, &M2, &tg, &e), SQW_EINVAL, &e, "M2_0"), "%s", e.message);
  CHECK(cluster_status_is(sqw_smol_product_M2(1, 1, 1, &M2, &tg, &e), SQW_ERANGE, &e, "gel"), "%s", e.message);
  CHECK(cluster_status_is(sqw_smol_product_M2(1, 2, 0.6, &M2, &tg, &e), SQW_ERANGE, &e, "gel"), "%s", e.message);
  CHECK(cluster_status_is(sqw_smol_product_M2(1, 1, INFINITY, &M2, &tg, &e), SQW_EINVAL, &e, "t"), "%s", e.message);
  CHECK(M2 == 7 && tg == 7, "M2 written on failure");

  double t[4] = {0, 1, 2, 3}, m2[4] = {1, 1.1, 1.2, 1.3};
  sqw_fit_m2_result f = {.alpha1 = 7};
  sqw_fit_m2_opts o = {.t_hi = 3};
  CHECK(cluster_status_is(sqw_fit_m2(t, m2, 4, NULL, &f, &e), SQW_EINVAL, &e, "opts"), "%s", e.message);
  o.t_lo = 2.5;
  CHECK(cluster_status_is(sqw_fit_m2(t, m2, 4, &o, &f, &e), SQW_EINVAL, &e, "t_lo"), "%s", e.message);
  o.t_lo = 4;
  CHECK(cluster_status_is(sqw_fit_m2(t, m2, 4, &o, &f, &e), SQW_EINVAL, &e, "t_lo"), "%s", e.message);
  o.t_lo = 0, o.t_c = NAN;
  CHECK(cluster_status_is(sqw_fit_m2(t, m2, 4, &o, &f, &e), SQW_EINVAL, &e, "t_c"), "%s", e.message);
  o.t_c = 0, o.fix_alpha1 = 1, o.alpha1_value = INFINITY;
  CHECK(cluster_status_is(sqw_fit_m2(t, m2, 4, &o, &f, &e), SQW_EINVAL, &e, "alpha1_value"), "%s", e.message);
  o.fix_alpha1 = 0;
  o.reserved[1] = 1;
  CHECK(cluster_status_is(sqw_fit_m2(t, m2, 4, &o, &f, &e), SQW_EINVAL, &e, "opts.reserved[1]"), "%s", e.message);
  o.reserved[1] = 0;
  m2[2] = -1;
  CHECK(cluster_status_is(sqw_fit_m2(t, m2, 4, &o, &f, &e), SQW_EINVAL, &e, "M2[2]"), "%s", e.message);
  m2[2] = 1.2, t[3] = NAN;
  CHECK(cluster_status_is(sqw_fit_m2(t, m2, 4, &o, &f, &e), SQW_EINVAL, &e, "t[3]"), "%s", e.message);
  double same[3] = {1, 1, 1};
  int st = sqw_fit_m2(same, m2, 3, &o, &f, &e);
  CHECK(cluster_status_is(st, SQW_EINVAL, &e, "same time"), "%d %d %s", st, e.status, e.message);
  CHECK(f.alpha1 == 7, "fit written on failure");

  double n[6] = {0, 10, 0, 3, 0, 0};
  sqw_fit_powerlaw_result p = {.beta = 7};
  CHECK(cluster_status_is(sqw_fit_powerlaw(n, 6, 1, 5, &p, &e), SQW_EINVAL, &e, "non-empty"), "%s", e.message);
  CHECK(cluster_status_is(sqw_fit_powerlaw(n, 6, 0, 5, &p, &e), SQW_EINVAL, &e, "kmin"), "%s", e.message);
  CHECK(cluster_status_is(sqw_fit_powerlaw(n, 6, 1, 6, &p, &e), SQW_EINVAL, &e, "kmax"), "%s", e.message);
  n[2] = NAN;
  CHECK(cluster_status_is(sqw_fit_powerlaw(n, 6, 1, 5, &p, &e), SQW_EINVAL, &e, "counts[2]"), "%s", e.message);
  CHECK(p.beta == 7, "power law written on failure");

  double ee = 7, gg = 7;
  CHECK(cluster_status_is(sqw_cluster_scale(SQW_SCALING_PAPER, 0.5, 1, 1, &ee, &gg, &e), SQW_EINVAL, &e, "M2"), "%s", e.message);
  CHECK(cluster_status_is(sqw_cluster_scale((sqw_cluster_scaling)2, 2, 1, 1, &ee, &gg, &e), SQW_EINVAL, &e, "form"), "%s", e.message);
  CHECK(cluster_status_is(sqw_cluster_scale(SQW_SCALING_PAPER, 2, NAN, 1, &ee, &gg, &e), SQW_EINVAL, &e, "eta"), "%s", e.message);
  CHECK(cluster_status_is(sqw_cluster_scale(SQW_SCALING_PAPER, 2, 1, 1, NULL, &gg, &e), SQW_EINVAL, &e, "eta_eff"), "%s", e.message);
  CHECK(cluster_status_is(sqw_cluster_scale(SQW_SCALING_CLUSTER_GAS, 1e300, 1e300, 1, &ee, &gg, &e), SQW_ERANGE, &e, "overflow"), "%s", e.message);
  CHECK(ee == 7 && gg == 7, "scaled values written on failure");
}

void cluster_powerlaw_ml_tests(void); /* test_powerlaw_ml.c */

void suite_cluster_theory(void) {
  exact_against_ode();
  gelation_tail();
  factor_two();
  fit_exact();
  fit_noisy();
  cluster_powerlaw_ml_tests();
  scaling_bagnold();
  bad_input();
}
