/* SPDX-License-Identifier: GPL-3.0-or-later */
/* series.c - mean and honest error of a correlated time series
 * (docs/statistics.md): Flyvbjerg-Petersen blocking with a plateau test,
 * the integrated autocorrelation time with Sokal's automatic window, and
 * the equilibration detector MSER (White's marginal standard error). */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_fft_halfcomplex.h>
#include <gsl/gsl_fft_real.h>

#include "internal.h"

/* Sokal's window constant: the smallest W with W >= SOKAL_C tau(W). */
#define SOKAL_C 5.0
/* converged needs the window to hold at least CONV_NTAU tau samples, by
 * both views of tau (Sokal's, and the one the plateau level implies),
 * and the plateau level at least PLATEAU_NB_MIN blocks. */
#define CONV_NTAU 100.0
#define PLATEAU_NB_MIN 16
/* Candidate starts of sqw_series_discard_find over [0, n/2]. */
#define DISCARD_GRID 40
/* Enough for any size_t n: nb = n / 2^j >= 2. */
#define MAX_LEVELS 64
/* The model of the blocking curve: tau on a log grid from MODEL_TAU_LO to
 * MODEL_TAU_HI n samples, MODEL_NTAU points; the white share on
 * MODEL_NR points of [0, 1]; the Student-t dof floored at MODEL_DOF_MIN. */
#define MODEL_NTAU 80
#define MODEL_TAU_LO 0.05
#define MODEL_TAU_HI 1.0
#define MODEL_NR 11
#define MODEL_DOF_MIN 0.5

int sqwi_check_series(const double *x, size_t n, size_t least, sqw_error *err) {
  int st;
  if ((st = sqwi_check_ptr(err, "x", x))) return st;
  /* every refusal with its accepted interval (sqwell.h: lo/hi) */
  if (n < least)
    return sqwi_fail_range(err, sqwi_fail_param(err, SQW_EINVAL, "n", -1, (double)(n),
                                              "n = %zu is out of range: need n >= %zu", n, least),
                          (double)least, SQWI_CLOSED, INFINITY, SQWI_OPEN);
  for (size_t i = 0; i < n; i++)
    if (!isfinite(x[i]) || fabs(x[i]) > SQW_SERIES_X_MAX)
      return sqwi_fail_range(
          err, sqwi_fail_param(err, SQW_EINVAL, "x", (long long)(i), (double)(x[i]),
                              isfinite(x[i]) ? "x[%zu] = %.17g is out of range: need |x| <= %g "
                                               "(rescale the series)"
                                             : "x[%zu] = %.17g is not finite: need finite "
                                               "samples, |x| <= %g",
                              i, x[i], SQW_SERIES_X_MAX),
          -SQW_SERIES_X_MAX, SQWI_CLOSED, SQW_SERIES_X_MAX, SQWI_CLOSED);
  return SQW_OK;
}

/* Two-pass mean; the deviations then carry no cancellation error. */
static double mean_of(const double *x, size_t n) {
  double m = 0;
  for (size_t i = 0; i < n; i++) m += x[i];
  m /= (double)n;
  double c = 0;
  for (size_t i = 0; i < n; i++) c += x[i] - m;
  return m + c / (double)n;
}

/* Blocking of y[0..n-1] (destroyed: reused as the block means).  For level
 * j (blocks of 2^j, nb_j = floor(n / 2^j) >= 2): e[j] = sqrt(s2_j / nb_j),
 * s2_j the unbiased variance of the block means, and ee[j] = e[j] /
 * sqrt(2 (nb_j - 1)).  Returns the number of levels. */
static size_t blocking(double *y, size_t n, double *e, double *ee) {
  size_t L = 0;
  for (size_t nb = n; nb >= 2 && L < MAX_LEVELS; nb /= 2, L++) {
    double m = mean_of(y, nb), v = 0;
    for (size_t i = 0; i < nb; i++) v += (y[i] - m) * (y[i] - m);
    e[L] = sqrt(v / ((double)(nb - 1) * (double)nb));
    ee[L] = e[L] / sqrt(2.0 * (double)(nb - 1));
    for (size_t i = 0; i < nb / 2; i++) y[i] = 0.5 * (y[2 * i] + y[2 * i + 1]);
  }
  return L;
}

/* The plateau: the first level j with at least PLATEAU_NB_MIN blocks that
 *  (a) is long enough by the criterion of Lee et al. (PRE 83, 066706):
 *      B^3 > 2 n (e_j / e_0)^4, B = 2^j, i.e. B grows like (n tau^2)^(1/3),
 *      which balances the bias of short blocks against the noise of few;
 *  (b) carried forward, is consistent with every later level: e_l - e_j
 *      <= 2 ee_l (a curve still rising beyond that has no plateau yet).
 * Returns the level or -1. */
static int plateau(const double *e, const double *ee, size_t L, size_t n) {
  if (!(e[0] > 0)) return 0;
  for (size_t j = 0; j < L; j++) {
    if ((n >> j) < PLATEAU_NB_MIN) break;
    double B = ldexp(1.0, (int)j), r = e[j] / e[0];
    if (!(B * B * B > 2.0 * (double)n * r * r * r * r)) continue;
    int ok = 1;
    for (size_t l = j + 1; l < L && ok; l++)
      if (e[l] - e[j] > 2.0 * ee[l]) ok = 0;
    if (ok) return (int)j;
  }
  return -1;
}

/* One lag of Sokal's window: tau(w) = tau(w-1) + c_w / c_0; the window
 * closes at the smallest w with w >= SOKAL_C tau(w). */
static int window_closes(double *tau, double cw, double c0, size_t w) {
  *tau += cw / c0;
  return (double)w >= SOKAL_C * *tau;
}

/* Integrated autocorrelation time of y[0..n-1] (mean already removed):
 * tau = 1/2 + sum_{t=1}^{W} c_t / c_0 with Sokal's window W.  The
 * autocovariances c_t directly, one lag at a time, for the first
 * DIRECT_LAGS lags (a short tau ends there, O(n W)); past them all at once
 * by FFT, zero-padded to nfft = a power of two >= 2n (no wrap-around), O(n
 * log n).  buf holds nfft doubles.  With no window below n - 1, W = n - 1.
 * A series with zero variance: tau = 1/2, W = 0. */
#define DIRECT_LAGS 64
static void autocorr_time(const double *y, size_t n, double *buf, size_t nfft,
                          double *tau, size_t *W) {
  size_t nd = n < DIRECT_LAGS ? n : DIRECT_LAGS, w;
  double c0 = 0;
  for (size_t i = 0; i < n; i++) c0 += y[i] * y[i];
  *tau = 0.5, *W = 0;
  if (!(c0 > 0)) return;
  for (w = 1; w < nd; w++) {
    double c = 0;
    for (size_t i = 0; i + w < n; i++) c += y[i] * y[i + w];
    if (window_closes(tau, c, c0, w)) {
      *W = w;
      return;
    }
  }
  if (nd < n) {
    memcpy(buf, y, n * sizeof *buf);
    memset(buf + n, 0, (nfft - n) * sizeof *buf);
    gsl_fft_real_radix2_transform(buf, 1, nfft);
    /* half-complex: buf[0] and buf[nfft/2] real, buf[k], buf[nfft-k] re, im */
    buf[0] = buf[0] * buf[0];
    for (size_t k = 1; k < nfft / 2; k++) {
      double re = buf[k], im = buf[nfft - k];
      buf[k] = re * re + im * im;
      buf[nfft - k] = 0;
    }
    buf[nfft / 2] = buf[nfft / 2] * buf[nfft / 2];
    gsl_fft_halfcomplex_radix2_inverse(buf, 1, nfft);
    /* the same c_0 as the lags before (the FFT's differs by rounding) */
    for (; w < n; w++)
      if (window_closes(tau, buf[w] * (c0 / buf[0]), c0, w)) {
        *W = w;
        return;
      }
  }
  *W = n - 1;
}

static size_t pow2_at_least(size_t m) {
  size_t p = 1;
  while (p < m) p <<= 1;
  return p;
}

/* Workspace for n samples: the blocking copy (n) and the FFT (nfft). */
static double *work_alloc(size_t n, size_t *nfft, sqw_error *err) {
  double *w = NULL;
  if (n <= SIZE_MAX / (4 * sizeof(double)) - 1) {
    *nfft = pow2_at_least(2 * n);
    w = malloc((n + *nfft) * sizeof *w);
  }
  if (!w) sqwi_fail(err, SQW_ENOMEM, "out of memory for a series of %zu samples", n);
  return w;
}

/* Scales the centred y[0..n-1] by 2^-ex (exact: ldexp of each value, so
 * that a subnormal max |y|, ex < -1021, needs no factor 2^-ex beyond the
 * largest double) so that max |y| is in [1/2, 1), and returns ex: squares
 * of values near 1e-160 would underflow and give a zero error called
 * converged, and a factor 2^1030 was inf (NaN and inf errors for
 * deviations near 1e-310).  Everything is computed scaled and multiplied
 * by 2^ex at the end (ldexp: at worst a subnormal result, never inf). */
static int unit_scale(double *y, size_t n) {
  double amax = 0;
  for (size_t i = 0; i < n; i++) amax = fabs(y[i]) > amax ? fabs(y[i]) : amax;
  if (!(amax > 0)) return 0;
  int ex;
  frexp(amax, &ex);
  for (size_t i = 0; i < n; i++) y[i] = ldexp(y[i], -ex);
  return ex;
}

/* Variance of the mean of m consecutive samples, per unit variance, of a
 * process with autocorrelation rho(0) = 1, rho(k) = (1 - r) phi^k (k >= 1):
 * a white share r and an exponential one of time -1/ln phi.  om = 1 - phi,
 * passed apart for its accuracy when phi is near 1. */
static double vmean(double m, double r, double phi, double om) {
  double pm = pow(phi, m);
  return (r + (1 - r) * (1 + phi) / om) / m - 2 * (1 - r) * phi * (1 - pm) / (m * m * om * om);
}

/* The model's view of the error, for runs too short for a plateau: the
 * process above (variance c, white share r, time tau) fitted to the whole
 * blocking curve, each level's err_j^2 taken as E_j chi2_nu / nu with nu
 * = nb_j - 1 and E_j its expectation, (V(B) - V(nb B)) c / (nb - 1) (V
 * the variance of a mean of that many samples: the subtraction of the
 * sample mean is in it, which is what biases short blocks low).  c is
 * profiled out; (ln tau, r) on a grid with flat priors, tau in
 * [MODEL_TAU_LO, MODEL_TAU_HI n].  The estimate is the posterior median
 * of var(mean) = c V(n) (the maximum of the likelihood sits at too short
 * a tau in a window of a few tau and under-covers; the posterior's mean is
 * dragged by the unbounded tail), n_model = 1 / V(n) at that point, and
 * err_est the 68.27 % half-width of Student's t with n_model - 1 dof (at
 * least MODEL_DOF_MIN): few effective samples make a wide interval.  e2
 * the squared level errors (scaled), L levels. */
typedef struct grid_point { double nll, var, V; } grid_point;
static int by_var(const void *a, const void *b) {
  double x = ((const grid_point *)a)->var, y = ((const grid_point *)b)->var;
  return (x > y) - (x < y);
}
static void model_err(const double *e2, size_t L, size_t n, double *err_est,
                      double *n_model) {
  grid_point g[MODEL_NTAU * MODEL_NR];
  size_t ng = 0;
  double sum_nu = 0, best = INFINITY;
  for (size_t l = 0; l < L; l++) sum_nu += (double)((n >> l) - 1);
  for (int k = 0; k < MODEL_NTAU; k++) {
    double lt = log(MODEL_TAU_LO) +
                (log(MODEL_TAU_HI * (double)n) - log(MODEL_TAU_LO)) * k / (MODEL_NTAU - 1);
    double om = -expm1(-exp(-lt)), phi = 1 - om;
    for (int ir = 0; ir < MODEL_NR; ir++) {
      double r = (double)ir / (MODEL_NR - 1), sg = 0, slg = 0;
      int ok = 1;
      for (size_t l = 0; l < L && ok; l++) {
        double B = ldexp(1.0, (int)l), nb = (double)(n >> l);
        double gl = (vmean(B, r, phi, om) - vmean(nb * B, r, phi, om)) / (nb - 1);
        if (!(gl > 0)) ok = 0;
        else sg += (nb - 1) * e2[l] / gl, slg += 0.5 * (nb - 1) * log(gl);
      }
      double c = sg / sum_nu, V = vmean((double)n, r, phi, om);
      if (!ok || !(c > 0) || !(V > 0)) continue;
      g[ng].nll = 0.5 * sum_nu * log(c) + slg, g[ng].var = c * V, g[ng].V = V;
      if (g[ng].nll < best) best = g[ng].nll;
      ng++;
    }
  }
  if (ng == 0) { /* no level had spread */
    *err_est = 0, *n_model = (double)n;
    return;
  }
  qsort(g, ng, sizeof *g, by_var);
  double wsum = 0, acc = 0;
  for (size_t i = 0; i < ng; i++) wsum += exp(best - g[i].nll);
  size_t med = 0;
  for (; med + 1 < ng; med++)
    if ((acc += exp(best - g[med].nll)) >= 0.5 * wsum) break;
  double dof = 1 / g[med].V - 1;
  if (dof < MODEL_DOF_MIN) dof = MODEL_DOF_MIN;
  *n_model = 1 / g[med].V;
  *err_est = gsl_cdf_tdist_Pinv(0.841344746068543, dof) * sqrt(g[med].var);
}

/* Everything of sqw_series_stats for y[0..n-1], n >= 2; ws from
 * work_alloc(n). */
static void stats_of(const double *x, size_t n, double *ws, size_t nfft,
                     sqw_series_stats *s) {
  double *y = ws, *buf = ws + n;
  double m = mean_of(x, n), v = 0;
  for (size_t i = 0; i < n; i++) y[i] = x[i] - m;
  int u = unit_scale(y, n); /* y, v, e, ee, err_naive scaled by 2^-u until the end */
  for (size_t i = 0; i < n; i++) v += y[i] * y[i];
  v /= (double)(n - 1);
  double tau;
  size_t W;
  autocorr_time(y, n, buf, nfft, &tau, &W);
  double e[MAX_LEVELS], ee[MAX_LEVELS];
  size_t L = blocking(y, n, e, ee);
  int j = plateau(e, ee, L, n);
  double e2[MAX_LEVELS], err_est, n_model;
  for (size_t l = 0; l < L; l++) e2[l] = e[l] * e[l]; /* scaled: no underflow */
  model_err(e2, L, n, &err_est, &n_model);
  memset(s, 0, sizeof *s);
  s->err_estimate = ldexp(err_est, u);
  s->n_eff_model = n_model;
  s->n = n;
  s->mean = m;
  s->err_naive = sqrt(v / (double)n);
  /* An anticorrelated series has tau < 1/2, and a noisy window sum can
   * reach 0 or below: the floor keeps n_eff and var(mean) positive. */
  if (tau < 0.05) tau = 0.05;
  s->tau = tau;
  s->tau_err = sqrt(2.0 * (2.0 * (double)W + 1) / (double)n) * tau;
  s->n_eff = (double)n / (2 * tau);
  if (!(v > 0)) { /* constant: exact */
    s->err = 0, s->err_err = 0, s->tau = 0.5, s->tau_err = 0;
    s->n_eff = (double)n, s->converged = 1, s->level = 0, s->n_needed = 0;
    s->err_naive = 0, s->err_estimate = 0, s->n_eff_model = (double)n;
    return;
  }
  size_t lm = 0; /* the top of the blocking curve */
  for (size_t l = 0; l < L; l++)
    if (e[l] >= e[lm]) lm = l;
  if (j >= 0) {
    double tau_b = 0.5 * (e[j] / e[0]) * (e[j] / e[0]);
    s->converged = (double)n >= CONV_NTAU * tau && (double)n >= CONV_NTAU * tau_b;
  }
  if (s->converged) {
    /* The larger of the two views: the plateau level, and tau's
     * sqrt(2 tau var / n) (the two are correlated; the larger is closer
     * to honest where the window is short). */
    s->err = e[j], s->err_err = ee[j], s->level = j;
    double e_tau = sqrt(2 * tau) * s->err_naive;
    if (e_tau > s->err) s->err = e_tau, s->err_err = 0.5 * e_tau * s->tau_err / tau;
  } else {
    /* a lower bound: the largest level seen; and a guide to the length
     * that would do, from the larger of the two views of tau */
    s->err = e[lm], s->err_err = ee[lm], s->level = (int)lm;
    double tb = 0.5 * (e[lm] / e[0]) * (e[lm] / e[0]);
    s->n_needed = ceil(CONV_NTAU * (tau > tb ? tau : tb));
    if (s->n_needed <= (double)n) s->n_needed = 2.0 * (double)n;
  }
  /* back to the series' scale */
  s->err = ldexp(s->err, u), s->err_err = ldexp(s->err_err, u);
  s->err_naive = ldexp(s->err_naive, u);
}

SQW_API int sqw_series_blocking_eval(const double *x, size_t n, double *err_level,
                                double *err_level_err, size_t cap,
                                size_t *nlevels, sqw_error *err) {
  int st;
  if ((st = sqwi_check_series(x, n, 2, err)) || (st = sqwi_check_ptr(err, "nlevels", nlevels)))
    return st;
  if (cap > 0 && ((st = sqwi_check_ptr(err, "err_level", err_level)) ||
                  (st = sqwi_check_ptr(err, "err_level_err", err_level_err))))
    return st;
  double *y = malloc(n * sizeof *y);
  if (!y) return sqwi_fail(err, SQW_ENOMEM, "out of memory for a series of %zu samples", n);
  double m = mean_of(x, n);
  for (size_t i = 0; i < n; i++) y[i] = x[i] - m;
  int u = unit_scale(y, n);
  double e[MAX_LEVELS], ee[MAX_LEVELS];
  size_t L = blocking(y, n, e, ee);
  for (size_t l = 0; l < L; l++) e[l] = ldexp(e[l], u), ee[l] = ldexp(ee[l], u);
  free(y);
  size_t k = L < cap ? L : cap;
  for (size_t l = 0; l < k; l++) err_level[l] = e[l], err_level_err[l] = ee[l];
  *nlevels = k;
  return SQW_OK;
}

/* MSER (White, Simulation 69, 323 (1997)), ws n doubles: over the candidate starts t0
 * = k (n/2) / DISCARD_GRID, the one with the smallest marginal standard
 * error sum_{i >= t0} (x_i - mean_t0)^2 / (n - t0)^2, the first on ties
 * (the least discard).  A transient inflates the spread of what is kept;
 * dropping more than it costs samples.  It needs no tau: a rule that
 * maximises n / (2 tau) picks, among the candidates, the window whose
 * tau came out low, and the error bar of that window with it (paper's
 * system, gammadot* = 0.1, 16 seeds of 1200 t0: chi2/dof 2.98 against
 * the model's estimate, 1.24 with MSER).  One scale for every candidate,
 * so that the sums compare. */
static size_t discard_of(const double *x, size_t n, double *ws) {
  size_t best = 0, half = n / 2, G = half < DISCARD_GRID ? half : DISCARD_GRID;
  double *y = ws, mu = mean_of(x, n), best_mser = INFINITY;
  for (size_t i = 0; i < n; i++) y[i] = x[i] - mu;
  unit_scale(y, n);
  for (size_t k = 0; k <= G; k++) {
    size_t t0 = G ? (size_t)((double)k * (double)half / (double)G) : 0, m = n - t0;
    double mt = mean_of(y + t0, m), v = 0;
    for (size_t i = t0; i < n; i++) v += (y[i] - mt) * (y[i] - mt);
    double mser = v / ((double)m * (double)m);
    if (mser < best_mser) best_mser = mser, best = t0;
  }
  return best;
}

SQW_API int sqw_series_discard_find(const double *x, size_t n, size_t *discard,
                               sqw_error *err) {
  int st;
  if ((st = sqwi_check_series(x, n, 4, err)) || (st = sqwi_check_ptr(err, "discard", discard)))
    return st;
  /* MSER needs one centred copy, not work_alloc's FFT buffer */
  double *ws = n <= SIZE_MAX / sizeof(double) ? malloc(n * sizeof *ws) : NULL;
  if (!ws) return sqwi_fail(err, SQW_ENOMEM, "out of memory for a series of %zu samples", n);
  *discard = discard_of(x, n, ws);
  free(ws);
  return SQW_OK;
}

SQW_API int sqw_series_stats_eval(const double *x, size_t n, size_t discard,
                                  sqw_series_stats *out, sqw_error *err) {
  int st;
  if ((st = sqwi_check_series(x, n, discard == SQW_SERIES_DETECT ? 4 : 2, err)) ||
      (st = sqwi_check_ptr(err, "out", out)))
    return st;
  if (discard != SQW_SERIES_DETECT && discard > n - 2)
    return sqwi_fail_range(err, sqwi_fail_param(err, SQW_EINVAL, "discard", -1, (double)(discard),
                                              "discard = %zu is out of range: need discard <= "
                                              "n - 2 = %zu (or SQW_SERIES_DETECT)", discard, n - 2),
                          0, SQWI_CLOSED, (double)(n - 2), SQWI_CLOSED);
  size_t nfft;
  double *ws = work_alloc(n, &nfft, err);
  if (!ws) return SQW_ENOMEM;
  size_t d = discard == SQW_SERIES_DETECT ? discard_of(x, n, ws) : discard;
  sqw_series_stats s;
  stats_of(x + d, n - d, ws, nfft, &s);
  free(ws);
  s.discard = d;
  *out = s;
  return SQW_OK;
}
