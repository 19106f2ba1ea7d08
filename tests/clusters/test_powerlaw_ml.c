/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test_powerlaw_ml.c - the Poisson maximum-likelihood fit of c_k ~
 * k^-beta (sqw_fit_powerlaw_ml): exact data, its error against a
 * finite-difference Hessian of the likelihood, bias and pulls on Poisson
 * samples against the least-squares fit, and the exact Borel c_k at
 * M2 = 4 against the moment equation the fit must solve.  Run from the
 * cluster_theory suite; SQW_VERBOSE=1 prints the numbers. */
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <gsl/gsl_sf_psi.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "harness.h"
#include "sqwell_cluster.h"

void cluster_powerlaw_ml_tests(void);

/* ln L(a, beta) = sum n_k (a - beta ln k) - e^a k^-beta (constants dropped) */
static double loglik(const double *n, int kmin, int kmax, double a, double beta) {
  double l = 0;
  for (int k = kmin; k <= kmax; k++) l += n[k] * (a - beta * log(k)) - exp(a - beta * log(k));
  return l;
}

static void ml_exact(void) {
  double n[13] = {0};
  const double betas[] = {2.67, 0, -1.3, 6};
  for (int q = 0; q < 4; q++) {
    for (int k = 1; k <= 12; k++) n[k] = 1e5 * pow(k, -betas[q]);
    sqw_fit_powerlaw_result p;
    memset(&p, 0xff, sizeof p);
    CHECK(sqw_fit_powerlaw_ml(n, 13, 1, 12, &p, NULL) == SQW_OK, "exact beta %g", betas[q]);
    CHECK(fabs(p.beta - betas[q]) < 1e-12, "beta %.15g want %g", p.beta, betas[q]);
    CHECK(fabs(p.ln_amp - log(1e5)) < 1e-11, "ln_amp %.15g", p.ln_amp);
    CHECK(p.chi2_dof < 1e-12 && p.n_used == 12 && p.n_skipped == 0 && p.reserved[0] == 0 &&
              p.reserved[SQW_RESERVED - 1] == 0,
          "chi2 %g bins %zu %zu", p.chi2_dof, p.n_used, p.n_skipped);
  }
  /* the errors: the inverse of the finite-difference Hessian of ln L */
  for (int k = 1; k <= 10; k++) n[k] = floor(300 * pow(k, -2.67) + 0.5);
  n[9] = 0;
  sqw_fit_powerlaw_result p;
  CHECK_OK(sqw_fit_powerlaw_ml(n, 11, 1, 10, &p, NULL));
  double a = p.ln_amp, b = p.beta, h = 1e-4;
  double haa = (loglik(n, 1, 10, a + h, b) - 2 * loglik(n, 1, 10, a, b) + loglik(n, 1, 10, a - h, b)) / (h * h);
  double hbb = (loglik(n, 1, 10, a, b + h) - 2 * loglik(n, 1, 10, a, b) + loglik(n, 1, 10, a, b - h)) / (h * h);
  double hab = (loglik(n, 1, 10, a + h, b + h) - loglik(n, 1, 10, a + h, b - h) -
                loglik(n, 1, 10, a - h, b + h) + loglik(n, 1, 10, a - h, b - h)) / (4 * h * h);
  double det = haa * hbb - hab * hab;
  CHECK_REL(p.beta_err, sqrt(-haa / det), 1e-5, "beta_err against the Hessian");
  CHECK_REL(p.ln_amp_err, sqrt(-hbb / det), 1e-5, "ln_amp_err against the Hessian");
  /* cov(a, beta) = -(H^-1)_ab = hab / det */
  CHECK_REL(p.cov, hab / det, 1e-5, "cov against the Hessian");
  /* the maximum: the score vanishes */
  double ga = (loglik(n, 1, 10, a + h, b) - loglik(n, 1, 10, a - h, b)) / (2 * h);
  double gb = (loglik(n, 1, 10, a, b + h) - loglik(n, 1, 10, a, b - h)) / (2 * h);
  CHECK(fabs(ga) < 1e-6 && fabs(gb) < 1e-6, "score %g %g", ga, gb);
}

/* Poisson samples n_k ~ Poisson(n1 k^-2.67), k = 1..10, empty bins and
 * all: the bias of beta in units of its spread, and the pulls.  The
 * least-squares fit's bias is measured beside it. */
static void ml_poisson(void) {
  gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(r, 2011);
  const long sets = test_scaled(4000, 400);
  const double n1s[] = {300, 1000}, beta0 = 2.67;
  for (int q = 0; q < 2; q++) {
    double sb = 0, sbb = 0, sp = 0, spp = 0, so = 0, serr = 0, sdev = 0;
    long nold = 0, bad = 0;
    for (long s = 0; s < sets; s++) {
      double n[11] = {0};
      for (int k = 1; k <= 10; k++) n[k] = gsl_ran_poisson(r, n1s[q] * pow(k, -beta0));
      sqw_fit_powerlaw_result p, o;
      if (sqw_fit_powerlaw_ml(n, 11, 1, 10, &p, NULL) != SQW_OK) { bad++; continue; }
      double d = p.beta - beta0, pull = d / p.beta_err;
      sb += d, sbb += d * d, sp += pull, spp += pull * pull, serr += p.beta_err,
          sdev += p.chi2_dof;
      if (sqw_fit_powerlaw(n, 11, 1, 10, &o, NULL) == SQW_OK) so += o.beta - beta0, nold++;
    }
    double m = (double)(sets - bad), bias = sb / m, sd = sqrt(sbb / m - bias * bias);
    double mp = sp / m, vp = spp / m - mp * mp, old_bias = so / (double)nold;
    if (getenv("SQW_VERBOSE"))
      fprintf(stderr, "ML beta, n_1 = %g, %ld sets: bias %+.4f (%+.3f sd), sd %.4f, mean beta_err "
              "%.4f, pulls mean %+.3f var %.3f, mean deviance/dof %.3f; least squares: bias "
              "%+.4f (%+.3f sd)\n", n1s[q], sets, bias, bias / sd, sd, serr / m, mp, vp,
              sdev / m, old_bias, old_bias / sd);
    CHECK(bad == 0, "n_1 %g: %ld fits failed", n1s[q], bad);
    /* bands: 0.1 sd for the bias, 0.1 for the pull variance, 5 % for the
     * error against the spread; at 4000 sets these are 6, 4.5 and 4.5
     * standard deviations of the sampling; a thinned run (SQW_TEST_SCALE)
     * widens them to 4 of its own standard deviations */
    double tb = fmax(0.1, 4 / sqrt(m)), tv = fmax(0.1, 4 * sqrt(2 / m)),
           te = fmax(0.05, 4 / sqrt(2 * m));
    CHECK(fabs(bias) < tb * sd, "n_1 %g: ML bias %g = %.3f sd", n1s[q], bias, bias / sd);
    CHECK(fabs(vp - 1) < tv, "n_1 %g: pull variance %.3f", n1s[q], vp);
    CHECK(fabs(serr / m / sd - 1) < te, "n_1 %g: mean beta_err %g, spread %g", n1s[q],
          serr / m, sd);
    /* the least squares of ln n_k, empty bins dropped, is biased low by
     * about one of its own errors at n_1 = 300 (the reason for the ML fit) */
    if (n1s[q] == 300)
      CHECK(old_bias < -0.06 && old_bias < -0.5 * sd, "least squares bias %g", old_bias);
  }
  gsl_rng_free(r);
}

/* The exact Borel c_k(t) = k^(k-3) x^(k-1) e^(-k x) / (k-1)!, x = K0 t, at
 * M2 = 1/(1 - x) = 4.  As counts (any scale), the ML fit over [1, 10]
 * solves <ln k>_beta = sum c_k ln k / sum c_k: solved here by bisection.
 * It is a mean of the local slopes -d ln c_k / d ln k = -k (ln k + (k-3)/k
 * + ln x - x - psi(k)), which run from 2.46 (k = 1) to 2.87 (k = 10). */
static void ml_borel(void) {
  const double x = 0.75;
  double n[11] = {0}, lib[11];
  CHECK_OK(sqw_smol_product_ck(1.0, x, 10, lib, NULL));
  double num = 0, den = 0;
  for (int k = 1; k <= 10; k++) {
    double c = exp((k - 3) * log(k) + (k - 1) * log(x) - k * x - lgamma(k));
    CHECK_REL(lib[k], c, 1e-12, "Borel c_%d", k);
    n[k] = 1e6 * c, num += c * log(k), den += c;
  }
  double lbar = num / den, lo = 0, hi = 6;
  for (int i = 0; i < 200; i++) {
    double mid = 0.5 * (lo + hi), s0 = 0, s1 = 0;
    for (int k = 1; k <= 10; k++) s0 += pow(k, -mid), s1 += pow(k, -mid) * log(k);
    if (s1 / s0 > lbar) lo = mid; else hi = mid;
  }
  double want = 0.5 * (lo + hi);
  double slope[11];
  for (int k = 1; k <= 10; k += 9) {
    slope[k] = -k * (log(k) + (k - 3.0) / k + log(x) - x - gsl_sf_psi(k));
    /* the closed form against a difference of ln c(k), k continuous */
    double h = 1e-4, lc[2];
    for (int s = 0; s < 2; s++) {
      double kk = k + (s ? h : -h);
      lc[s] = (kk - 3) * log(kk) + (kk - 1) * log(x) - kk * x - lgamma(kk);
    }
    CHECK(fabs(slope[k] + k * (lc[1] - lc[0]) / (2 * h)) < 1e-6, "local slope at k = %d", k);
  }
  double slope1 = slope[1], slope10 = slope[10];
  sqw_fit_powerlaw_result p, o;
  CHECK_OK(sqw_fit_powerlaw_ml(n, 11, 1, 10, &p, NULL));
  CHECK_OK(sqw_fit_powerlaw(n, 11, 1, 10, &o, NULL));
  if (getenv("SQW_VERBOSE"))
    fprintf(stderr, "Borel at M2 = 4, k = 1..10: ML beta %.10f (moment equation %.10f), local "
            "slopes %.4f ... %.4f; least squares (weights n_k) %.4f\n", p.beta, want, slope1,
            slope10, o.beta);
  CHECK(fabs(p.beta - want) < 1e-10, "Borel: ML beta %.12g, moment equation %.12g", p.beta, want);
  CHECK(p.beta > slope1 && p.beta < slope10,
        "Borel: beta %g within the local slopes %g ... %g", p.beta, slope1, slope10);
  /* the curvature shows: deviance per dof far above 1 at 1e6 counts */
  CHECK(p.chi2_dof > 10, "Borel is not a power law: deviance/dof %g", p.chi2_dof);
}

static void ml_bad_input(void) {
  double n[8] = {0, 5, 3, 0, 1, 0, 0, 0};
  sqw_fit_powerlaw_result p = {.beta = 7};
  sqw_error e = {0};
  CHECK(sqw_fit_powerlaw_ml(n, 8, 1, 2, &p, &e) == SQW_EINVAL && strstr(e.message, "kmax"),
        "two bins: %s", e.message);
  CHECK(sqw_fit_powerlaw_ml(n, 8, 0, 5, &p, &e) == SQW_EINVAL && strstr(e.message, "kmin"),
        "kmin 0: %s", e.message);
  CHECK(sqw_fit_powerlaw_ml(n, 8, 1, 8, &p, &e) == SQW_EINVAL && strstr(e.message, "len"),
        "kmax = len: %s", e.message);
  CHECK(sqw_fit_powerlaw_ml(n, 8, 3, 7, &p, &e) == SQW_EINVAL && strstr(e.message, "non-empty"),
        "one non-empty bin: %s", e.message);
  CHECK(sqw_fit_powerlaw_ml(NULL, 8, 1, 5, &p, &e) == SQW_EINVAL && strstr(e.message, "counts"),
        "NULL: %s", e.message);
  n[4] = NAN;
  CHECK(sqw_fit_powerlaw_ml(n, 8, 1, 5, &p, &e) == SQW_EINVAL && strstr(e.message, "counts[4]"),
        "NaN: %s", e.message);
  n[4] = -1;
  CHECK(sqw_fit_powerlaw_ml(n, 8, 1, 5, &p, &e) == SQW_EINVAL && strstr(e.message, "counts[4]"),
        "negative: %s", e.message);
  CHECK(p.beta == 7, "not written on failure");
  /* counts only at the two ends: a finite maximum still */
  double ends[6] = {0, 4, 0, 0, 0, 1};
  CHECK(sqw_fit_powerlaw_ml(ends, 6, 1, 5, &p, &e) == SQW_OK && isfinite(p.beta) &&
            isfinite(p.beta_err),
        "ends: %s", e.message);
}

void cluster_powerlaw_ml_tests(void) {
  ml_exact();
  ml_poisson();
  ml_borel();
  ml_bad_input();
}
