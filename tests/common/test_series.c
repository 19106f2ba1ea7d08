/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test_series.c - the error estimator of sqw_series_stats_eval against
 * AR(1) series, whose integrated autocorrelation time tau = (1+a)/(2(1-a))
 * and variance of the mean are known in closed form; the equilibration
 * detector against series with a known exponential transient.
 * SQW_VERBOSE=1 prints the coverage table (docs/statistics.md);
 * SQW_TEST_SCALE=K multiplies the number of series (0.01 ... 100). */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "harness.h"

/* xoshiro256** seeded by splitmix64: fixed, portable, no rand(). */
typedef struct rng { uint64_t s[4]; } rng;
static uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
static void rng_seed(rng *r, uint64_t seed) {
  for (int i = 0; i < 4; i++) {
    uint64_t z = (seed += 0x9e3779b97f4a7c15u);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
    r->s[i] = z ^ (z >> 31);
  }
}
static uint64_t rng_next(rng *r) {
  uint64_t *s = r->s, out = rotl(s[1] * 5, 7) * 9, t = s[1] << 17;
  s[2] ^= s[0], s[3] ^= s[1], s[1] ^= s[2], s[0] ^= s[3], s[2] ^= t;
  s[3] = rotl(s[3], 45);
  return out;
}
static double rng_u01(rng *r) { return ((double)(rng_next(r) >> 11) + 0.5) * 0x1.0p-53; }
static double rng_gauss(rng *r) { /* Box-Muller, one of the pair */
  double u = rng_u01(r), v = rng_u01(r);
  return sqrt(-2 * log(u)) * cos(6.283185307179586 * v);
}

/* x_t = a x_{t-1} + sqrt(1 - a^2) xi_t from the stationary x_0: var x = 1. */
static double ar1_a(double tau) { return (2 * tau - 1) / (2 * tau + 1); }
static void ar1(rng *r, double a, double *x, size_t n) {
  double c = sqrt(1 - a * a);
  x[0] = rng_gauss(r);
  for (size_t i = 1; i < n; i++) x[i] = a * x[i - 1] + c * rng_gauss(r);
}
/* Exact variance of the mean of m consecutive samples. */
static double ar1_var_mean(double a, double m) {
  return ((1 + a) / (1 - a) - 2 * a * (1 - pow(a, m)) / (m * (1 - a) * (1 - a))) / m;
}

static int verbose(void) {
  const char *v = getenv("SQW_VERBOSE");
  return v && atoi(v) > 0;
}
/* The number of series: n0 times SQW_TEST_SCALE (0.01 ... 100), >= 20. */
static long nseries(long n0) {
  const char *s = getenv("SQW_TEST_SCALE");
  double k = s ? atof(s) : 1;
  if (!(k >= 0.01 && k <= 100)) k = 1;
  long m = (long)(k * (double)n0);
  return m > 20 ? m : 20;
}
/* The coverage band: p +- 0.06 (0.623 ... 0.743 for p = 0.683: an error
 * bar off by up to ~10 % passes), widened to 4 binomial standard
 * deviations of m trials where those are wider (m < 1000). */
static int in_band(double f, double p, long m) {
  return fabs(f - p) <= fmax(0.06, 4 * sqrt(p * (1 - p) / (double)m));
}

#define P68 0.682689492137086 /* erf(1/sqrt 2) */
#define NS 2048               /* samples per series */

static int cmp_double(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* The old rule of the MD block mean: the largest error of the levels with
 * at least 16 blocks. */
static double old_rule(const double *x, size_t n) {
  double e[64], ee[64], best = 0;
  size_t L = 0;
  if (sqw_series_blocking_eval(x, n, e, ee, 64, &L, NULL)) return NAN;
  for (size_t l = 0; l < L && (n >> l) >= 16; l++)
    if (e[l] > best) best = e[l];
  return best;
}

/* Coverage and the plateau verdict over AR(1) series, tau = 0.5 ... n/5. */
static void ar1_coverage(void) {
  const double taus[] = {0.5, 2, 5, NS / 200.0, NS / 100.0, NS / 16.0, NS / 5.0};
  const long m = nseries(1000);
  double *x = malloc(NS * sizeof *x), *need = malloc((size_t)m * sizeof *need);
  CHECK(x != NULL && need != NULL, "memory");
  if (!x || !need) {
    free(x), free(need);
    return;
  }
  rng r;
  rng_seed(&r, 20111);
  if (verbose())
    fprintf(stderr, "  n = %d, %ld series per row; coverage of mean +- err\n"
                    "  %8s %6s %9s %9s %9s %9s %9s\n", NS, m, "tau", "conv",
            "cov|conv", "cov(all)", "cov(old)", "tau_hat", "tau cov");
  for (size_t q = 0; q < sizeof taus / sizeof taus[0]; q++) {
    double tau = taus[q], a = ar1_a(tau), sd = sqrt(ar1_var_mean(a, NS));
    long conv = 0, cov = 0, cov_all = 0, cov_old = 0, tcov = 0, bad = 0, nneed = 0;
    double tsum = 0, tss = 0;
    for (long s = 0; s < m; s++) {
      ar1(&r, a, x, NS);
      sqw_series_stats st;
      if (sqw_series_stats_eval(x, NS, 0, &st, NULL) != SQW_OK) { bad++; continue; }
      if (!(isfinite(st.mean) && isfinite(st.err) && isfinite(st.err_err) &&
            isfinite(st.tau) && isfinite(st.tau_err) && isfinite(st.n_eff) &&
            isfinite(st.n_needed) && st.err > 0 && st.n == NS && st.discard == 0))
        bad++;
      if (st.converged ? st.n_needed != 0 : !(st.n_needed > NS)) bad++;
      int in = fabs(st.mean) <= st.err;
      cov_all += in;
      if (st.converged) conv++, cov += in;
      else need[nneed++] = st.n_needed / (100 * tau);
      cov_old += fabs(st.mean) <= old_rule(x, NS);
      tsum += st.tau, tss += st.tau * st.tau;
      tcov += fabs(st.tau - tau) <= st.tau_err;
    }
    double fc = conv ? (double)cov / (double)conv : 0, fold = (double)cov_old / (double)m;
    double ft = (double)tcov / (double)m, tmean = tsum / (double)m;
    if (verbose())
      fprintf(stderr, "  %8.2f %6ld %9.3f %9.3f %9.3f %9.2f %9.3f   (sd of mean %.4f)\n",
              tau, conv, fc, (double)cov_all / (double)m, fold, tmean, ft, sd);
    CHECK(bad == 0, "tau %g: %ld series with a failed status or a non-finite or "
          "inconsistent field", tau, bad);
    /* where a plateau is claimed on enough series to measure, the 68 %
     * interval covers the true mean (0) 68 % of the time */
    if (conv >= m / 5)
      CHECK(in_band(fc, P68, conv), "tau %g: coverage %.3f of %ld converged series", tau,
            fc, conv);
    /* at the threshold (n = 100 tau) the few that pass had a low tau_hat
     * and under-cover: the documented limit (docs/statistics.md), held
     * to its measured size */
    else if (conv > 0)
      CHECK(fc > fmin(0.35, 0.55 - 4 * sqrt(0.25 / (double)conv)),
            "tau %g: coverage %.3f of the %ld converged at the threshold", tau, fc, conv);
    if (tau <= 5) CHECK(conv >= m * 95 / 100, "tau %g: only %ld of %ld converged", tau, conv, m);
    if (tau > NS / 20.0) {
      CHECK(conv == 0, "tau %g > n/20: %ld series claim convergence", tau, conv);
      /* n_needed, a guide: its median within a factor 4 of the 100 tau
       * that convergence asks (0.85 and 0.50 measured at n/16 and n/5:
       * tau_hat is biased low in a short window) */
      qsort(need, (size_t)nneed, sizeof *need, cmp_double);
      double med = nneed ? need[nneed / 2] : 0;
      if (verbose()) fprintf(stderr, "  %8.2f median n_needed / (100 tau) %.2f\n", tau, med);
      CHECK(med > 0.25 && med < 4, "tau %g: median n_needed / (100 tau) = %g", tau, med);
      /* the old rule's error bar fails the same coverage test: the test
       * has teeth (0.43 and 0.26 measured: a thinned run's wider band
       * needs >= 400 series to separate the first, >= 50 the second) */
      if (m >= 400 || (tau > NS / 10.0 && m >= 50))
        CHECK(!in_band(fold, P68, m) && fold < P68, "tau %g: old rule coverage %.3f", tau,
              fold);
    }
    /* tau within its stated error, where the window can hold it (Sokal's
     * sqrt(2 (2W+1)/n) tau is an upper estimate: 0.72 ... 0.80 measured) */
    if (tau <= NS / 100.0) {
      CHECK(ft >= P68 - 4 * sqrt(P68 * (1 - P68) / (double)m) &&
                ft <= 0.8 + 4 * sqrt(0.8 * 0.2 / (double)m),
            "tau %g: |tau_hat - tau| <= tau_err in %.3f of series", tau, ft);
      /* Sokal's window cuts the tail of rho: biased low by a few % (-2.3 %
       * at n/200); 4 standard errors of the mean on top */
      double tsd = sqrt(fmax(tss / (double)m - tmean * tmean, 0));
      CHECK(fabs(tmean - tau) <= 0.05 * tau + 4 * tsd / sqrt((double)m),
            "tau %g: mean tau_hat %g (sd %g)", tau, tmean, tsd);
    }
  }
  /* pooled over tau log-uniform in [0.5, n/5]: the claim a user meets,
   * borderline series (n near CONV_NTAU tau) included */
  long conv = 0, cov = 0;
  for (long s = 0; s < m; s++) {
    double tau = 0.5 * exp(rng_u01(&r) * log(NS / 5.0 / 0.5));
    ar1(&r, ar1_a(tau), x, NS);
    sqw_series_stats st;
    if (sqw_series_stats_eval(x, NS, 0, &st, NULL) == SQW_OK && st.converged)
      conv++, cov += fabs(st.mean) <= st.err;
  }
  double fc = conv ? (double)cov / (double)conv : 0;
  if (verbose())
    fprintf(stderr, "  tau log-uniform in [0.5, n/5]: %ld converged, coverage %.3f\n", conv, fc);
  CHECK(conv >= m / 4 && in_band(fc, P68, conv), "pooled: coverage %.3f of %ld converged", fc,
        conv);
  free(x);
  free(need);
}

/* Two time scales: a fast AR(1) (tau 2, var 1) plus 0.2 times a slow one
 * (tau 100, var 1), n = 16384 = 164 slow times.  tau_int = (2 + 0.04 100)
 * / 1.04 = 5.77, so n = 2840 tau_int and the verdict is "converged"; but
 * the slow mode, which carries 2/3 of var(mean), is resolved only by the
 * last levels, and Sokal's window closes on the fast mode.  The error bar
 * is then too small: the documented limit (docs/statistics.md), held to
 * its measured size. */
static void two_timescales(void) {
  const size_t n = 16384;
  const double af = ar1_a(2), as = ar1_a(100), b = 0.2;
  const long m = nseries(300);
  double *x = malloc(n * sizeof *x), *y = malloc(n * sizeof *y);
  CHECK(x != NULL && y != NULL, "memory");
  if (!x || !y) {
    free(x), free(y);
    return;
  }
  rng r;
  rng_seed(&r, 300);
  long conv = 0, cov = 0;
  double tsum = 0;
  for (long s = 0; s < m; s++) {
    ar1(&r, af, x, n);
    ar1(&r, as, y, n);
    for (size_t i = 0; i < n; i++) x[i] += b * y[i];
    sqw_series_stats st;
    CHECK_OK(sqw_series_stats_eval(x, n, 0, &st, NULL));
    tsum += st.tau;
    if (st.converged) conv++, cov += fabs(st.mean) <= st.err;
  }
  double fc = conv ? (double)cov / (double)conv : 0;
  if (verbose())
    fprintf(stderr, "  two time scales (tau 2 + 0.2 x tau 100, n = %zu): tau_int %.2f, mean "
            "tau_hat %.2f, %ld of %ld converged, coverage %.3f\n", n, (2 + b * b * 100) / (1 + b * b),
            tsum / (double)m, conv, m, fc);
  CHECK(conv > 0 && fc > fmin(0.45, 0.6 - 4 * sqrt(0.24 / (double)conv)),
        "two time scales: coverage %.3f of %ld", fc, conv);
  free(x);
  free(y);
}

/* One long AR(1) series: the blocking curve against the exact expectation
 * E[err_j^2] = (V(B) - V(nb B)) / (nb - 1), V(m) the variance of the mean
 * of m samples, B = 2^j; and its top against the exact error of the mean. */
static void blocking_curve(void) {
  /* a thinned run (valgrind) needs the code paths, not the million */
  const unsigned lg = nseries(1000) < 1000 ? 16 : 20;
  const size_t n = (size_t)1 << lg;
  const double tau = 10, a = ar1_a(tau);
  double *x = malloc(n * sizeof *x);
  CHECK(x != NULL, "memory");
  if (!x) return;
  rng r;
  rng_seed(&r, 7);
  ar1(&r, a, x, n);
  double e[64], ee[64];
  size_t L = 0;
  CHECK_OK(sqw_series_blocking_eval(x, n, e, ee, 64, &L, NULL));
  CHECK(L == lg, "levels %zu: blocks of 2^0 ... 2^%u leave >= 2 blocks", L, lg - 1);
  double worst = 0;
  for (size_t j = 0; j < L; j++) {
    double B = ldexp(1, (int)j), nb = (double)(n >> j);
    double want = sqrt((ar1_var_mean(a, B) - ar1_var_mean(a, nb * B)) / (nb - 1));
    double z = (e[j] - want) / ee[j];
    if (fabs(z) > fabs(worst)) worst = z;
    if (verbose())
      fprintf(stderr, "  level %2zu  B %7.0f  err %.5f +- %.5f  exact %.5f  (%+.2f sigma)\n",
              j, B, e[j], ee[j], want, z);
    CHECK(fabs(z) <= 3.5, "level %zu: err %g, exact %g, %.2f sigma", j, e[j], want, z);
    CHECK_REL(ee[j], e[j] / sqrt(2 * (nb - 1)), 1e-12, "err_err of level %zu", j);
  }
  sqw_series_stats st;
  CHECK_OK(sqw_series_stats_eval(x, n, 0, &st, NULL));
  double exact = sqrt(ar1_var_mean(a, (double)n));
  CHECK(st.converged == 1, "2^%u samples at tau 10 converge", lg);
  CHECK(fabs(st.err - exact) <= 3 * st.err_err, "err %g +- %g, exact %g", st.err, st.err_err,
        exact);
  CHECK(fabs(st.tau - tau) <= 3 * st.tau_err, "tau %g +- %g, exact %g", st.tau, st.tau_err, tau);
  CHECK_REL(st.err_naive, e[0], 1e-12, "level 0 is the naive error");
  CHECK_REL(st.n_eff, (double)n / (2 * st.tau), 1e-14, "n_eff");
  /* fewer levels asked: that many written */
  CHECK_OK(sqw_series_blocking_eval(x, n, e, ee, 3, &L, NULL));
  CHECK(L == 3, "cap 3: %zu levels", L);
  free(x);
}

/* x_t = A exp(-t / T) + AR(1), var 1: Chodera's rule must drop the
 * transient while it is above twice the noise of one sample (t < T
 * ln(A/2)) but not much more than up to where it falls below the error
 * of the mean sd (T ln(A / sd), plus n/10); the mean of the rest is then
 * covered by its error bar; on a stationary series the discard is small. */
static void discard_detection(void) {
  const size_t n = 4096;
  const double tau = 2, a = ar1_a(tau), A = 5, T = 100;
  const long m = nseries(100);
  double *x = malloc(n * sizeof *x);
  CHECK(x != NULL, "memory");
  if (!x) return;
  rng r;
  rng_seed(&r, 2016);
  const double sd = sqrt(ar1_var_mean(a, (double)n / 2));
  const double lo = T * log(A / 2), hi = T * log(A / sd) + n / 10.0;
  size_t dmin = n, dmax = 0;
  long below = 0, above = 0, cov = 0, conv = 0, stat_big = 0;
  double dsum = 0, ssum = 0;
  size_t dmax_stat = 0;
  for (long s = 0; s < m; s++) {
    ar1(&r, a, x, n);
    for (size_t i = 0; i < n; i++) x[i] += A * exp(-(double)i / T);
    size_t d = 0;
    CHECK_OK(sqw_series_discard_find(x, n, &d, NULL));
    below += (double)d < lo, above += (double)d > hi;
    dsum += (double)d;
    if (d < dmin) dmin = d;
    if (d > dmax) dmax = d;
    sqw_series_stats st;
    CHECK_OK(sqw_series_stats_eval(x, n, SQW_SERIES_DETECT, &st, NULL));
    CHECK(st.discard == d && st.n == n - d, "stats with detection: discard %zu, n %zu",
          st.discard, st.n);
    /* the tail's true mean, averaged over the samples used */
    double bias = A * T * (exp(-(double)d / T) - exp(-(double)n / T)) / (double)(n - d);
    if (st.converged) conv++, cov += fabs(st.mean - bias) <= st.err;
    /* stationary: the same noise without the transient */
    for (size_t i = 0; i < n; i++) x[i] -= A * exp(-(double)i / T);
    CHECK_OK(sqw_series_discard_find(x, n, &d, NULL));
    ssum += (double)d;
    if (d > dmax_stat) dmax_stat = d;
    stat_big += d > n / 8;
  }
  double fc = conv ? (double)cov / (double)conv : 0;
  if (verbose())
    fprintf(stderr, "  transient A %g T %g: mean discard %.0f (band %.0f ... %.0f), %ld below, "
            "%ld above, range %zu ... %zu; coverage after it %.3f of %ld\n  stationary: mean discard %.0f, "
            "max %zu, %ld above n/8\n", A, T, dsum / (double)m, lo, hi, below, above, dmin, dmax, fc,
            conv, ssum / (double)m, dmax_stat, stat_big);
  CHECK(below == 0, "%ld of %ld discards below T ln(A/2) = %g", below, m, lo);
  CHECK(above <= m / 50, "%ld of %ld discards above %g", above, m, hi);
  CHECK(conv >= m * 9 / 10 && in_band(fc, P68, conv), "coverage after the discard %.3f of %ld",
        fc, conv);
  CHECK(ssum / (double)m <= n / 40.0 && stat_big <= (m + 19) / 20,
        "stationary: mean discard %g, %ld of %ld above n/8", ssum / (double)m, stat_big, m);
  free(x);
}

/* Exact cases and bad input. */
static void edges(void) {
  double c[100];
  for (int i = 0; i < 100; i++) c[i] = 3.25;
  sqw_series_stats st;
  CHECK_OK(sqw_series_stats_eval(c, 100, 0, &st, NULL));
  CHECK(st.mean == 3.25 && st.err == 0 && st.err_err == 0 && st.err_naive == 0 &&
            st.tau == 0.5 && st.tau_err == 0 && st.n_eff == 100 && st.converged == 1 &&
            st.n_needed == 0,
        "constant: mean %g err %g tau %g n_eff %g converged %d", st.mean, st.err, st.tau,
        st.n_eff, st.converged);
  size_t d = 99;
  CHECK(sqw_series_discard_find(c, 100, &d, NULL) == SQW_OK && d == 0, "constant: discard %zu", d);
  /* two samples: the smallest series; a mean and a finite error */
  double two[2] = {1, 2};
  CHECK(sqw_series_stats_eval(two, 2, 0, &st, NULL) == SQW_OK && st.mean == 1.5 &&
            fabs(st.err - 0.5) < 1e-15 && st.converged == 0 && st.n_needed > 2,
        "two samples: mean %g err %g converged %d", st.mean, st.err, st.converged);
  /* alternating: tau < 1/2, still finite and positive */
  double alt[64];
  for (int i = 0; i < 64; i++) alt[i] = i % 2 ? 1 : -1;
  CHECK(sqw_series_stats_eval(alt, 64, 0, &st, NULL) == SQW_OK && st.tau > 0 &&
            st.tau < 0.5 && isfinite(st.n_eff) && isfinite(st.err),
        "alternating: tau %g", st.tau);
  double x[16];
  for (int i = 0; i < 16; i++) x[i] = i;
  const double bad[] = {NAN, INFINITY, -INFINITY};
  for (int b = 0; b < 3; b++) {
    x[5] = bad[b];
    sqw_error e = {0};
    CHECK(sqw_series_stats_eval(x, 16, 0, &st, &e) == SQW_EINVAL && strstr(e.message, "x[5]"),
          "stats non-finite: %s", e.message);
    CHECK(sqw_series_discard_find(x, 16, &d, &e) == SQW_EINVAL && strstr(e.message, "x[5]"),
          "discard non-finite: %s", e.message);
    size_t L;
    double el[8], eel[8];
    CHECK(sqw_series_blocking_eval(x, 16, el, eel, 8, &L, &e) == SQW_EINVAL &&
              strstr(e.message, "x[5]"),
          "blocking non-finite: %s", e.message);
    /* a non-finite sample in the discarded part is still an error */
    CHECK(sqw_series_stats_eval(x, 16, 8, &st, &e) == SQW_EINVAL && strstr(e.message, "x[5]"),
          "stats non-finite before the discard: %s", e.message);
  }
  x[5] = -1e141;
  {
    sqw_error e = {0};
    CHECK(sqw_series_stats_eval(x, 16, 0, &st, &e) == SQW_EINVAL && strstr(e.message, "x[5]"),
          "too large: %s", e.message);
  }
  /* the largest accepted magnitude: finite numbers */
  for (int i = 0; i < 16; i++) x[i] = (i % 3 ? 1 : -1) * SQW_SERIES_X_MAX;
  CHECK(sqw_series_stats_eval(x, 16, 0, &st, NULL) == SQW_OK && isfinite(st.err) &&
            isfinite(st.err_naive) && isfinite(st.mean) && isfinite(st.tau) && st.err > 0,
        "|x| = SQW_SERIES_X_MAX: err %g", st.err);
  for (int i = 0; i < 16; i++) x[i] = i;
  sqw_error e = {0};
  CHECK(sqw_series_stats_eval(x, 1, 0, &st, &e) == SQW_EINVAL && strstr(e.message, "n = 1"),
        "n = 1: %s", e.message);
  CHECK(sqw_series_stats_eval(x, 16, 15, &st, &e) == SQW_EINVAL &&
            strstr(e.message, "discard = 15"),
        "discard 15 of 16: %s", e.message);
  CHECK(sqw_series_stats_eval(x, 3, SQW_SERIES_DETECT, &st, &e) == SQW_EINVAL &&
            strstr(e.message, "n = 3"),
        "detect on 3: %s", e.message);
  CHECK(sqw_series_discard_find(x, 3, &d, &e) == SQW_EINVAL && strstr(e.message, "n = 3"),
        "discard on 3: %s", e.message);
  CHECK(sqw_series_stats_eval(NULL, 16, 0, &st, &e) == SQW_EINVAL && strstr(e.message, "x"),
        "NULL x: %s", e.message);
  CHECK(sqw_series_stats_eval(x, 16, 0, NULL, &e) == SQW_EINVAL && strstr(e.message, "out"),
        "NULL out: %s", e.message);
  CHECK(sqw_series_discard_find(x, 16, NULL, &e) == SQW_EINVAL && strstr(e.message, "discard"),
        "NULL discard: %s", e.message);
  size_t L = 7;
  CHECK(sqw_series_blocking_eval(x, 16, NULL, NULL, 0, &L, NULL) == SQW_OK && L == 0,
        "cap 0: %zu levels", L);
  CHECK(sqw_series_blocking_eval(x, 16, NULL, NULL, 4, &L, &e) == SQW_EINVAL &&
            strstr(e.message, "err_level"),
        "NULL err_level: %s", e.message);
  /* the discard given is honoured: the mean of the rest */
  CHECK(sqw_series_stats_eval(x, 16, 8, &st, NULL) == SQW_OK && st.mean == 11.5 &&
            st.n == 8 && st.discard == 8,
        "discard 8: mean %g n %zu", st.mean, st.n);
}

/* The documented rules of a verdict, on AR(1) series: a window of 60 tau
 * (under the n >= 100 tau of converged) is never called converged, however
 * flat its blocking curve looks; and a converged err is at least the
 * autocorrelation view sqrt(2 tau) err_naive and the plateau level's
 * blocking error (the larger of the two views). */
static void verdict_rules(void) {
  enum { N = 3000 };
  static double x[N];
  double e[32], ee[32];
  rng r;
  rng_seed(&r, 77);
  long m = nseries(200), conv30 = 0, nconv = 0, below = 0;
  for (long k = 0; k < m; k++) {
    sqw_series_stats s;
    ar1(&r, ar1_a(N / 60.0), x, N);
    if (sqw_series_stats_eval(x, N, 0, &s, NULL) == SQW_OK) conv30 += s.converged;
    ar1(&r, ar1_a(3.0), x, N);
    size_t L = 0;
    if (sqw_series_stats_eval(x, N, 0, &s, NULL) || sqw_series_blocking_eval(x, N, e, ee, 32, &L, NULL))
      continue;
    if (!s.converged) continue;
    nconv++;
    below += s.err < sqrt(2 * s.tau) * s.err_naive * (1 - 1e-12) ||
             (s.level >= 0 && (size_t)s.level < L && s.err < e[s.level] * (1 - 1e-12));
  }
  CHECK(conv30 == 0, "AR(1) windows of 60 tau: %ld of %ld called converged", conv30, m);
  CHECK(nconv > m / 2 && below == 0, "converged errors below a view: %ld of %ld", below, nconv);
}

/* Scale: a series times 2^-560 (about 2.6e-169, where squares underflow)
 * gives the same verdict, tau and level, and err, mean and the blocking
 * curve times 2^-560 exactly (the scaling is by a power of two). */
static void tiny_scale(void) {
  enum { N = 4096 };
  static double x[N], y[N];
  double e1[32], ee1[32], e2[32], ee2[32];
  rng r;
  rng_seed(&r, 91);
  ar1(&r, ar1_a(4.0), x, N);
  const double k = ldexp(1.0, -560);
  for (int i = 0; i < N; i++) y[i] = (x[i] + 0.37) * k, x[i] += 0.37;
  sqw_series_stats a, b;
  size_t La = 0, Lb = 0, da = 0, db = 0;
  CHECK(sqw_series_stats_eval(x, N, 0, &a, NULL) == SQW_OK &&
            sqw_series_stats_eval(y, N, 0, &b, NULL) == SQW_OK &&
            sqw_series_blocking_eval(x, N, e1, ee1, 32, &La, NULL) == SQW_OK &&
            sqw_series_blocking_eval(y, N, e2, ee2, 32, &Lb, NULL) == SQW_OK &&
            sqw_series_discard_find(x, N, &da, NULL) == SQW_OK &&
            sqw_series_discard_find(y, N, &db, NULL) == SQW_OK,
        "tiny series: status");
  CHECK(b.err > 0 && b.err == a.err * k && b.mean == a.mean * k && b.tau == a.tau &&
            b.converged == a.converged && b.level == a.level && da == db,
        "tiny series: err %g (want %g), tau %g/%g, converged %d/%d", b.err, a.err * k, b.tau,
        a.tau, b.converged, a.converged);
  int same = La == Lb;
  for (size_t l = 0; same && l < La; l++) same = e2[l] == e1[l] * k && ee2[l] == ee1[l] * k;
  CHECK(same, "tiny series: the blocking curve scales exactly");
}

/* The model's error, err_estimate, where a plateau cannot be had: AR(1)
 * series 100 down to 5 tau long, and the same with white noise of equal
 * variance on top (the white share of the model).  Its 68 % interval
 * covers the true mean in the measured fraction (docs/statistics.md),
 * while err (the lower bound) does not; n_eff_model follows the true
 * n / (2 tau); and for the white series var(mean) adds the white part's
 * 1/n. */
static void model_estimate(void) {
  const double ntaus[] = {100, 20, 10, 7, 5};
  const long m = nseries(1000);
  double *x = malloc(NS * sizeof *x), *ratio = malloc((size_t)m * sizeof *ratio),
         *ne = malloc((size_t)m * sizeof *ne);
  CHECK(x != NULL && ratio != NULL && ne != NULL, "memory");
  if (!x || !ratio || !ne) {
    free(x), free(ratio), free(ne);
    return;
  }
  rng r;
  rng_seed(&r, 70511);
  if (verbose())
    fprintf(stderr, "  err_estimate: n = %d, %ld series per row\n  %6s %6s %9s %9s %9s %9s %9s\n",
            NS, m, "n/tau", "white", "cov(est)", "cov(err)", "med ratio", "med n_eff", "true");
  for (int w = 0; w < 2; w++)
    for (size_t q = 0; q < sizeof ntaus / sizeof *ntaus; q++) {
      /* the AR(1)'s exponential time n / ntau: a = exp(-ntau / n) */
      double a = exp(-ntaus[q] / NS), white = w ? 1.0 : 0.0;
      double sd = sqrt(ar1_var_mean(a, NS) + white * white / NS);
      double n_true = (1 + white * white) / (sd * sd);
      long cov = 0, cov_lb = 0, bad = 0;
      for (long s = 0; s < m; s++) {
        ar1(&r, a, x, NS);
        for (size_t i = 0; w && i < NS; i++) x[i] += white * rng_gauss(&r);
        sqw_series_stats st;
        if (sqw_series_stats_eval(x, NS, 0, &st, NULL) != SQW_OK ||
            !(st.err_estimate > 0 && isfinite(st.err_estimate) && st.n_eff_model > 0 &&
              st.n_eff_model <= NS)) {
          bad++;
          ratio[s] = ne[s] = 0;
          continue;
        }
        cov += fabs(st.mean) <= st.err_estimate;
        cov_lb += fabs(st.mean) <= st.err;
        ratio[s] = st.err_estimate / sd, ne[s] = st.n_eff_model;
      }
      qsort(ratio, (size_t)m, sizeof *ratio, cmp_double);
      qsort(ne, (size_t)m, sizeof *ne, cmp_double);
      double fc = (double)cov / (double)m, flb = (double)cov_lb / (double)m;
      double mr = ratio[m / 2], mn = ne[m / 2];
      if (verbose())
        fprintf(stderr, "  %6.0f %6.1f %9.3f %9.3f %9.3f %9.1f %9.1f\n", ntaus[q], white, fc,
                flb, mr, mn, n_true);
      CHECK(bad == 0, "n/tau %g white %g: %ld failed or non-finite estimates", ntaus[q],
            white, bad);
      /* a posterior median over the model's time: conservative where
       * the window holds 7-20 tau (0.75 measured), never optimistic by
       * more than the band the plateau is held to */
      double bw = 4 * sqrt(P68 * (1 - P68) / (double)m); /* a thinned run's wider band */
      CHECK(fc >= P68 - fmax(0.06, bw) && fc <= P68 + fmax(0.09, bw),
            "n/tau %g white %g: err_estimate covers %.3f", ntaus[q], white, fc);
      /* its median within 30 % of the truth (Student's factor included:
       * it is a 68 % half-width, wider than the sd for few samples;
       * 0.99 ... 1.27 measured) */
      /* (in a thinned run, m < 200, the median of few ratios: only its scale) */
      CHECK(m < 200 ? mr > 0.5 && mr < 2 : mr > 0.7 && mr < 1.35,
            "n/tau %g white %g: median err_estimate / sd = %.3f", ntaus[q], white, mr);
      CHECK(mn > 0.5 * n_true && mn < 2.5 * n_true,
            "n/tau %g white %g: median n_eff_model %.1f, true %.1f", ntaus[q], white, mn, n_true);
      /* teeth: where no plateau can be had, the lower bound under-covers */
      if (ntaus[q] <= 10 && m >= 200)
        CHECK(flb < P68 - 4 * sqrt(P68 * (1 - P68) / (double)m),
              "n/tau %g white %g: the lower bound covers %.3f", ntaus[q], white, flb);
    }
  free(x), free(ratio), free(ne);
}

/* The discard and the estimate together, as md uses them: AR(1) series 16
 * exponential times long that start one sd high and relax at that time
 * (T at gammadot* = 0.1 over 1200 t0), the discard detected.  The model's
 * 68 % interval still covers the tail's true mean (measured 0.693 with
 * MSER; 0.663 with Chodera's maximum of n / (2 tau), the detector before
 * 0.5.1, whose choice of the window with the lowest tau lowers the error
 * with it).  What survives the discard of the start is in no error bar:
 * at 8 exponential times and 1.2 sd the same coverage is 0.58. */
static void detect_then_estimate(void) {
  const double texp = NS / 16.0, a = exp(-1 / texp), A = 1;
  const long m = nseries(1000);
  double *x = malloc(NS * sizeof *x);
  CHECK(x != NULL, "memory");
  if (!x) return;
  rng r;
  rng_seed(&r, 1997);
  long cov = 0, bad = 0;
  double dsum = 0;
  for (long s = 0; s < m; s++) {
    ar1(&r, a, x, NS);
    for (size_t i = 0; i < NS; i++) x[i] += A * exp(-(double)i / texp);
    sqw_series_stats st;
    if (sqw_series_stats_eval(x, NS, SQW_SERIES_DETECT, &st, NULL) != SQW_OK) {
      bad++;
      continue;
    }
    double d = (double)st.discard;
    double tail = A * texp * (exp(-d / texp) - exp(-(double)NS / texp)) / ((double)NS - d);
    cov += fabs(st.mean - tail) <= st.err_estimate;
    dsum += d;
  }
  double fc = (double)cov / (double)m;
  if (verbose())
    fprintf(stderr, "  detected discard then err_estimate (n = 16 tau, start 1 sd high): mean "
            "discard %.0f, coverage %.3f of %ld\n", dsum / (double)m, fc, m);
  CHECK(bad == 0, "%ld series failed", bad);
  double bw = 4 * sqrt(P68 * (1 - P68) / (double)m); /* a thinned run's wider band */
  CHECK(fc >= P68 - fmax(0.06, bw) && fc <= P68 + fmax(0.09, bw),
        "detected discard then err_estimate: coverage %.3f", fc);
  free(x);
}

/* Deviations below the smallest normal double (a mean near 1e-300 with
 * scatter 1e-310, and a series of subnormals): every field finite and
 * equal to the same series computed at a normal scale, scaled back (err
 * and err_naive were inf or NaN: the scale factor 2^1030 overflowed). */
static void subnormal_scale(void) {
  enum { N = 4096 };
  static double x[N], y[N], z[N], w[N];
  rng r;
  rng_seed(&r, 17);
  ar1(&r, ar1_a(3.0), x, N);
  const int k1 = -1000;
  for (int i = 0; i < N; i++) {
    x[i] = 0.37 + 1e-10 * x[i];             /* relative scatter 1e-10 */
    y[i] = ldexp(x[i], k1);                 /* ~3.4e-302, deviations ~3e-312 */
    z[i] = floor(ldexp(x[i] - 0.37, 73));   /* integers up to ~2^40 */
    w[i] = ldexp(z[i], -1074);              /* exact subnormals */
  }
  sqw_series_stats a, b, c, d;
  CHECK(sqw_series_stats_eval(x, N, 0, &a, NULL) == SQW_OK &&
            sqw_series_stats_eval(y, N, 0, &b, NULL) == SQW_OK &&
            sqw_series_stats_eval(z, N, 0, &c, NULL) == SQW_OK &&
            sqw_series_stats_eval(w, N, 0, &d, NULL) == SQW_OK,
        "subnormal deviations: status");
  const sqw_series_stats *big[2] = {&a, &c}, *tiny[2] = {&b, &d};
  int sc[2] = {k1, -1074};
  for (int t = 0; t < 2; t++) {
    const sqw_series_stats *p = big[t], *q = tiny[t];
    CHECK(isfinite(q->err) && isfinite(q->err_naive) && isfinite(q->err_err) &&
              isfinite(q->tau) && isfinite(q->n_eff) && isfinite(q->mean) && q->err > 0 &&
              q->err_naive > 0,
          "case %d: err %g err_naive %g err_err %g tau %g", t, q->err, q->err_naive, q->err_err,
          q->tau);
    CHECK_REL(q->err, ldexp(p->err, sc[t]), 1e-6, "case %d: err against the normal scale", t);
    CHECK_REL(q->err_naive, ldexp(p->err_naive, sc[t]), 1e-6, "case %d: err_naive", t);
    CHECK_REL(q->tau, p->tau, 1e-6, "case %d: tau", t);
    CHECK(q->converged == p->converged && q->level == p->level, "case %d: verdict %d/%d level %d/%d",
          t, q->converged, p->converged, q->level, p->level);
  }
}

void suite_series(void) {
  tiny_scale();
  subnormal_scale();
  verdict_rules();
  edges();
  ar1_coverage();
  blocking_curve();
  two_timescales();
  model_estimate();
  detect_then_estimate();
  discard_detection();
}
