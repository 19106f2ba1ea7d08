/* SPDX-License-Identifier: GPL-3.0-or-later */
/* cluster_fit.c - fits to cluster statistics: 1/M2 against time
 * (docs/physics.md section 10), and the power law c_k ~ k^-beta (the
 * Poisson maximum likelihood, and the older least squares of ln c_k
 * against ln k). */
#include <math.h>
#include <stdlib.h>

#include "internal.h"
#include "sqwell_cluster.h"

/* y = a + b x by weighted least squares, or b alone with a = a0 held.
 * caa, cab, cbb: (X^T W X)^-1, the covariance when the weights are inverse
 * variances; chi2 = sum w (y - a - b x)^2.  Centred sums keep it accurate
 * when the x are far from 0. */
typedef struct line {
  double a, b, caa, cab, cbb, chi2;
} line;

static int fit_line(const double *x, const double *y, const double *w,
                    size_t n, int fix_a, double a0, line *L) {
  /* the sums are of x scaled by its largest deviation s, so that distinct
   * x 1e-300 apart do not underflow sxx to 0 (read as "one time"); b and
   * the covariances take s back, and may overflow then: the callers'
   * SQW_ERANGE naming the output */
  double W = 0, xm = 0, ym = 0, sxx = 0, sxy = 0, s = 0;
  if (fix_a) {
    for (size_t i = 0; i < n; i++) s = fmax(s, fabs(x[i]));
    if (!(s > 0)) return SQW_EINVAL;
    for (size_t i = 0; i < n; i++) {
      double u = x[i] / s;
      sxx += w[i] * u * u;
      sxy += w[i] * u * (y[i] - a0);
    }
    if (!(sxx > 0)) return SQW_EINVAL;
    L->a = a0, L->b = sxy / sxx / s, L->caa = 0, L->cab = 0, L->cbb = 1 / sxx / s / s;
  } else {
    for (size_t i = 0; i < n; i++) W += w[i], xm += w[i] * x[i], ym += w[i] * y[i];
    xm /= W, ym /= W;
    for (size_t i = 0; i < n; i++) s = fmax(s, fabs(x[i] - xm));
    if (!(s > 0)) return SQW_EINVAL;
    for (size_t i = 0; i < n; i++) {
      double u = (x[i] - xm) / s;
      sxx += w[i] * u * u;
      sxy += w[i] * u * (y[i] - ym);
    }
    if (!(sxx > 0)) return SQW_EINVAL;
    L->b = sxy / sxx / s, L->a = ym - L->b * xm;
    L->cbb = 1 / sxx / s / s, L->cab = -xm * L->cbb, L->caa = 1 / W + xm * xm * L->cbb;
  }
  L->chi2 = 0;
  for (size_t i = 0; i < n; i++) {
    double r = y[i] - L->a - L->b * x[i];
    L->chi2 += w[i] * r * r;
  }
  return SQW_OK;
}

/* Largest |t - t_c|, M2 and 1/M2, counts and 1/counts the fits accept:
 * their squares, summed over any n, stay far from overflow. */
#define FIT_MAX 1e100

/* SQW_ERANGE naming the first of a fit's n outputs (names[i] = v[i]) that
 * is not finite, SQW_OK if none: every path of every fit ends here before
 * it writes its result, so that success comes with finite numbers only
 * (an input near the ends of its range can still overflow a derived
 * number, e.g. an error sqrt(s^2 / sxx) whose sxx is 1e-200). */
static int outputs_finite(sqw_error *err, const char *fn, const char *const *names,
                          const double *v, int n) {
  for (int i = 0; i < n; i++)
    if (!isfinite(v[i]))
      return sqwi_fail(err, SQW_ERANGE,
                       "%s: %s = %g overflows (inputs too close to the ends of their ranges)",
                       fn, names[i], v[i]);
  return SQW_OK;
}

/* Workspace of three arrays of n doubles (x, y, w), or NULL. */
static double *workspace(size_t n, sqw_error *err) {
  double *ws = n <= ((size_t)-1) / (3 * sizeof(double)) ? malloc((3 * n + 1) * sizeof *ws) : NULL;
  if (!ws) sqwi_fail(err, SQW_ENOMEM, "no memory for a fit of %zu points", n);
  return ws;
}

SQW_API int sqw_fit_m2(const double *t, const double *M2, size_t n,
                       const sqw_fit_m2_opts *opts, sqw_fit_m2_result *out,
                       sqw_error *err) {
  int st;
  if ((st = sqwi_check_ptr(err, "opts", opts)) || (st = sqwi_check_ptr(err, "out", out)) ||
      (st = sqwi_check_ptr(err, "t", t)) || (st = sqwi_check_ptr(err, "M2", M2)) ||
      (st = sqwi_check_range(err, "opts->t_c", opts->t_c, -INFINITY, SQWI_OPEN, INFINITY, SQWI_OPEN)) ||
      (st = sqwi_check_reserved(err, "opts", opts->reserved)))
    return st;
  if (isnan(opts->t_lo) || isnan(opts->t_hi) || !(opts->t_lo <= opts->t_hi))
    return sqwi_fail_param(err, SQW_EINVAL, "opts->t_lo", -1, (double)(opts->t_lo), "opts->t_lo = %g, opts->t_hi = %g: need t_lo <= t_hi",
                    opts->t_lo, opts->t_hi);
  if (opts->fix_alpha1 != 0 && opts->fix_alpha1 != 1)
    return sqwi_fail_param(err, SQW_EINVAL, "opts->fix_alpha1", -1, (double)(opts->fix_alpha1), "opts->fix_alpha1 = %d: need 0 or 1", opts->fix_alpha1);
  if (opts->fix_alpha1 &&
      (st = sqwi_check_range(err, "opts->alpha1_value", opts->alpha1_value, -INFINITY, SQWI_OPEN,
                            INFINITY, SQWI_OPEN)))
    return st;
  size_t m = 0, p = opts->fix_alpha1 ? 1 : 2;
  /* FIT_MAX bounds the inputs so that the sums of squares stay finite */
  if (opts->fix_alpha1 && !(fabs(opts->alpha1_value) <= FIT_MAX))
    return sqwi_fail_param(err, SQW_EINVAL, "opts->alpha1_value", -1, (double)(opts->alpha1_value), "opts->alpha1_value = %g: need |alpha1_value| <= %g",
                    opts->alpha1_value, FIT_MAX);
  for (size_t i = 0; i < n; i++) {
    if (!isfinite(t[i]))
      return sqwi_fail_param(err, SQW_EINVAL, "t", (long long)(i), (double)(t[i]), "t[%zu] = %g is not finite", i, t[i]);
    if (t[i] < opts->t_lo || t[i] > opts->t_hi) continue;
    if (!(fabs(t[i] - opts->t_c) <= FIT_MAX))
      return sqwi_fail_param(err, SQW_EINVAL, "t", (long long)(i), (double)(t[i]), "t[%zu] = %g: need |t - t_c| <= %g (t_c = %g)", i,
                      t[i], FIT_MAX, opts->t_c);
    if (!(M2[i] >= 1 / FIT_MAX && M2[i] <= FIT_MAX))
      return sqwi_fail_param(err, SQW_EINVAL, "M2", (long long)(i), (double)(M2[i]), "M2[%zu] = %g: need %g <= M2 <= %g", i, M2[i],
                      1 / FIT_MAX, FIT_MAX);
    m++;
  }
  if (m < p + 1)
    return sqwi_fail_param(err, SQW_EINVAL, "t_lo", -1, opts->t_lo,
                    "opts->t_lo, opts->t_hi: %zu points in [%g, %g], need at least %zu",
                    m, opts->t_lo, opts->t_hi, p + 1);
  double *x = workspace(m, err);
  if (!x) return SQW_ENOMEM;
  double *y = x + m, *w = y + m;
  for (size_t i = 0, j = 0; i < n; i++)
    if (t[i] >= opts->t_lo && t[i] <= opts->t_hi)
      x[j] = t[i] - opts->t_c, y[j] = 1 / M2[i], w[j] = 1, j++;
  line L;
  st = fit_line(x, y, w, m, opts->fix_alpha1, opts->alpha1_value, &L);
  free(x);
  if (st) return sqwi_fail_param(err, st, "t", -1, NAN, "t: every point of the window has the same time");
  double s2 = L.chi2 / (double)(m - p); /* unit weights: variance from the scatter */
  static const char *const names[] = {"alpha1", "alpha2", "alpha1_err", "alpha2_err",
                                      "cov", "rms"};
  const double v[] = {L.a, -L.b, sqrt(s2 * L.caa), sqrt(s2 * L.cbb), -s2 * L.cab,
                      sqrt(L.chi2 / (double)m)};
  if ((st = outputs_finite(err, "sqw_fit_m2", names, v, 6))) return st;
  out->alpha1 = v[0];
  out->alpha2 = v[1];
  out->alpha1_err = v[2];
  out->alpha2_err = v[3];
  out->cov = v[4];
  out->K0 = v[1];
  out->rms = v[5];
  out->n_used = m;
  for (int i = 0; i < SQW_RESERVED; i++) out->reserved[i] = 0;
  return SQW_OK;
}

/* The outputs of both power-law fits, in the order of their result. */
static const char *const powerlaw_names[] = {"beta", "beta_err", "ln_amp", "ln_amp_err",
                                             "cov", "chi2_dof"};

SQW_API int sqw_fit_powerlaw(const double *counts, size_t len, size_t kmin,
                             size_t kmax, sqw_fit_powerlaw_result *out, sqw_error *err) {
  int st;
  if ((st = sqwi_check_ptr(err, "counts", counts)) || (st = sqwi_check_ptr(err, "out", out)))
    return st;
  if (!(kmin >= 1 && kmin < kmax && kmax < len))
    return sqwi_fail_param(err, SQW_EINVAL, "kmin", -1, (double)(kmin),
                    "kmin = %zu, kmax = %zu, len = %zu: need 1 <= kmin < kmax < len",
                    kmin, kmax, len);
  size_t m = 0;
  for (size_t k = kmin; k <= kmax; k++) {
    if (!(counts[k] == 0 || (counts[k] >= 1 / FIT_MAX && counts[k] <= FIT_MAX)))
      return sqwi_fail_param(err, SQW_EINVAL, "counts", (long long)(k), (double)(counts[k]), "counts[%zu] = %g: need 0 or %g <= count <= %g", k,
                      counts[k], 1 / FIT_MAX, FIT_MAX);
    if (counts[k] > 0) m++;
  }
  if (m < 3)
    return sqwi_fail_param(err, SQW_EINVAL, "counts", -1, (double)m,
                    "counts: %zu non-empty bins in [kmin, kmax] = [%zu, %zu], need at least 3",
                    m, kmin, kmax);
  double *x = workspace(m, err);
  if (!x) return SQW_ENOMEM;
  double *y = x + m, *w = y + m;
  for (size_t k = kmin, j = 0; k <= kmax; k++)
    if (counts[k] > 0)
      x[j] = log((double)k), y[j] = log(counts[k]), w[j] = counts[k], j++;
  line L;
  st = fit_line(x, y, w, m, 0, 0, &L);
  free(x);
  if (st) return sqwi_fail(err, st, "counts: the fit is degenerate");
  const double v[] = {-L.b, sqrt(L.cbb), L.a, sqrt(L.caa), -L.cab, L.chi2 / (double)(m - 2)};
  if ((st = outputs_finite(err, "sqw_fit_powerlaw", powerlaw_names, v, 6))) return st;
  out->beta = v[0] + 0.0; /* a flat law is beta = 0, not -0 */
  out->beta_err = v[1];
  out->ln_amp = v[2];
  out->ln_amp_err = v[3];
  out->cov = v[4];
  out->chi2_dof = v[5];
  out->n_used = m;
  out->n_skipped = kmax - kmin + 1 - m;
  for (int i = 0; i < SQW_RESERVED; i++) out->reserved[i] = 0;
  return SQW_OK;
}

/* Poisson maximum likelihood of n_k ~ A k^-beta ---------------------- */

/* The moments of ln k under the weights k^-beta, k = kmin..kmax:
 * m1 = <ln k>, var = <ln^2 k> - m1^2; S0 = sum k^-beta.  Weights taken
 * relative to the largest one (k = kmin for beta >= 0, kmax otherwise),
 * so that no beta overflows. */
typedef struct lnk_moments { double S0, ln_S0, m1, var; } lnk_moments;

static lnk_moments lnk_moments_at(double beta, size_t kmin, size_t kmax) {
  double lref = log((double)(beta >= 0 ? kmin : kmax)), s0 = 0, s1 = 0, s2 = 0;
  for (size_t k = kmin; k <= kmax; k++) {
    double l = log((double)k), w = exp(-beta * (l - lref)), d = l - lref;
    s0 += w, s1 += w * d, s2 += w * d * d;
  }
  lnk_moments m;
  double d1 = s1 / s0;
  m.m1 = lref + d1;
  m.var = s2 / s0 - d1 * d1;
  if (m.var < 0) m.var = 0;
  m.ln_S0 = log(s0) - beta * lref;
  m.S0 = exp(m.ln_S0);
  return m;
}

/* The beta where <ln k>(beta) = lbar: <ln k> falls from ln kmax (beta ->
 * -inf) to ln kmin (+inf), with slope -var(ln k).  Newton inside a
 * bracket that it keeps (bisection when a step leaves it), to an absolute
 * 1e-13.  SQW_ENOCONV when lbar is not strictly inside. */
static int ml_beta(double lbar, size_t kmin, size_t kmax, double *beta) {
  double lo = -1, hi = 4;
  for (int i = 0; i < 60 && lnk_moments_at(lo, kmin, kmax).m1 < lbar; i++) hi = lo, lo = 2 * lo - 1;
  for (int i = 0; i < 60 && lnk_moments_at(hi, kmin, kmax).m1 > lbar; i++) lo = hi, hi = 2 * hi + 1;
  if (!(lnk_moments_at(lo, kmin, kmax).m1 >= lbar && lnk_moments_at(hi, kmin, kmax).m1 <= lbar))
    return SQW_ENOCONV;
  double b = 0.5 * (lo + hi);
  for (int it = 0; it < 200; it++) {
    lnk_moments m = lnk_moments_at(b, kmin, kmax);
    double f = m.m1 - lbar;
    if (f > 0) lo = b; else hi = b;
    double nb = m.var > 0 ? b + f / m.var : 0.5 * (lo + hi);
    if (!(nb > lo && nb < hi)) nb = 0.5 * (lo + hi);
    if (fabs(nb - b) <= 1e-13 || hi - lo <= 1e-13) {
      *beta = nb;
      return SQW_OK;
    }
    b = nb;
  }
  return SQW_ENOCONV;
}

SQW_API int sqw_fit_powerlaw_ml(const double *counts, size_t len, size_t kmin,
                                size_t kmax, sqw_fit_powerlaw_result *out, sqw_error *err) {
  int st;
  if ((st = sqwi_check_ptr(err, "counts", counts)) || (st = sqwi_check_ptr(err, "out", out)))
    return st;
  if (!(kmin >= 1 && kmin + 2 <= kmax && kmax < len))
    return sqwi_fail_param(err, SQW_EINVAL, "kmin", -1, (double)(kmin),
                    "kmin = %zu, kmax = %zu, len = %zu: need 1 <= kmin, kmin + 2 <= kmax < len",
                    kmin, kmax, len);
  double N = 0, sum_nl = 0;
  size_t nonempty = 0;
  for (size_t k = kmin; k <= kmax; k++) {
    if (!isfinite(counts[k]) || counts[k] < 0)
      return sqwi_fail_param(err, SQW_EINVAL, "counts", (long long)(k), (double)(counts[k]), "counts[%zu] = %g: need a finite count >= 0", k,
                      counts[k]);
    if (counts[k] > 0) nonempty++, N += counts[k], sum_nl += counts[k] * log((double)k);
  }
  if (nonempty < 2)
    return sqwi_fail_param(err, SQW_EINVAL, "counts", -1, (double)nonempty,
                    "counts: %zu non-empty bins in [kmin, kmax] = [%zu, %zu], need at least 2",
                    nonempty, kmin, kmax);
  if (!isfinite(N)) /* each count is finite, their sum is not */
    return sqwi_fail_param(err, SQW_EINVAL, "counts", -1, N,
                    "counts: their total over [kmin, kmax] = [%zu, %zu] is past the largest "
                    "double: scale the counts down", kmin, kmax);
  double beta;
  if (ml_beta(sum_nl / N, kmin, kmax, &beta))
    return sqwi_fail(err, SQW_ENOCONV,
                    "counts: the likelihood has no maximum in beta (the counts of [%zu, %zu] "
                    "sit at one end)", kmin, kmax);
  lnk_moments m = lnk_moments_at(beta, kmin, kmax);
  if (!(m.var > 0))
    return sqwi_fail(err, SQW_ENOCONV, "counts: the fitted beta = %g leaves no information", beta);
  /* A = N / S0; the information of (ln A, beta) is N [[1, -m1], [-m1,
   * <ln^2 k>]] (observed = expected for this exponential family); its
   * inverse has var(beta) = 1/(N var), var(ln A) = <ln^2 k>/(N var),
   * cov(ln A, beta) = m1/(N var). */
  double ln_amp = log(N) - m.ln_S0, nv = N * m.var;
  /* Poisson deviance G^2 = 2 sum [n ln(n/mu) - (n - mu)], ~ chi^2 with
   * (bins - 2) degrees of freedom for counts that are not small */
  double dev = 0;
  for (size_t k = kmin; k <= kmax; k++) {
    double ln_mu = ln_amp - beta * log((double)k), mu = exp(ln_mu), n = counts[k];
    double q = (n - mu) / mu; /* NaN or inf where mu over- or underflows */
    /* n ln(n/mu) - (n - mu) with ln(n/mu) = log1p(q): no cancellation
     * where the fit is close; far from it ln n - ln mu, which neither
     * n/mu nor an underflowing mu can turn into an infinity */
    dev += 2 * (n > 0 ? (fabs(q) < 0.5 ? n * log1p(q) : n * (log(n) - ln_mu)) - (n - mu) : mu);
  }
  size_t bins = kmax - kmin + 1;
  double res[6] = {beta, sqrt(1 / nv), ln_amp, sqrt((m.var + m.m1 * m.m1) / nv), m.m1 / nv,
                   dev / (double)(bins - 2)};
  if ((st = outputs_finite(err, "sqw_fit_powerlaw_ml", powerlaw_names, res, 6))) return st;
  out->beta = res[0] + 0.0;
  out->beta_err = res[1];
  out->ln_amp = res[2];
  out->ln_amp_err = res[3];
  out->cov = res[4];
  out->chi2_dof = res[5] > 0 ? res[5] : 0;
  out->n_used = bins;
  out->n_skipped = 0;
  for (int i = 0; i < SQW_RESERVED; i++) out->reserved[i] = 0;
  return SQW_OK;
}
