/* SPDX-License-Identifier: GPL-3.0-or-later */
/* cluster_fit.c - straight-line fits to cluster statistics: 1/M2 against
 * time (docs/physics.md section 10) and ln c_k against ln k. */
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
  double W = 0, xm = 0, ym = 0, sxx = 0, sxy = 0;
  if (fix_a) {
    for (size_t i = 0; i < n; i++) {
      sxx += w[i] * x[i] * x[i];
      sxy += w[i] * x[i] * (y[i] - a0);
    }
    if (!(sxx > 0)) return SQW_EINVAL;
    L->a = a0, L->b = sxy / sxx, L->caa = 0, L->cab = 0, L->cbb = 1 / sxx;
  } else {
    for (size_t i = 0; i < n; i++) W += w[i], xm += w[i] * x[i], ym += w[i] * y[i];
    xm /= W, ym /= W;
    for (size_t i = 0; i < n; i++) {
      sxx += w[i] * (x[i] - xm) * (x[i] - xm);
      sxy += w[i] * (x[i] - xm) * (y[i] - ym);
    }
    if (!(sxx > 0)) return SQW_EINVAL;
    L->b = sxy / sxx, L->a = ym - L->b * xm;
    L->cbb = 1 / sxx, L->cab = -xm / sxx, L->caa = 1 / W + xm * xm / sxx;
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

/* SQW_ERANGE (with a message) unless the fitted line is finite: success
 * comes with finite numbers only. */
static int fit_overflows(const line *L, sqw_error *err) {
  if (isfinite(L->a) && isfinite(L->b) && isfinite(L->caa) && isfinite(L->cab) &&
      isfinite(L->cbb) && isfinite(L->chi2))
    return SQW_OK;
  return sqw_fail(err, SQW_ERANGE, "the fit overflows: a = %g, b = %g, chi2 = %g", L->a,
                  L->b, L->chi2);
}

/* Workspace of three arrays of n doubles (x, y, w), or NULL. */
static double *workspace(size_t n, sqw_error *err) {
  double *ws = n <= ((size_t)-1) / (3 * sizeof(double)) ? malloc((3 * n + 1) * sizeof *ws) : NULL;
  if (!ws) sqw_fail(err, SQW_ENOMEM, "no memory for a fit of %zu points", n);
  return ws;
}

SQW_API int sqw_fit_m2(const double *t, const double *M2, size_t n,
                       const sqw_m2_fit_opts *opts, sqw_m2_fit *out,
                       sqw_error *err) {
  int st;
  if ((st = sqw_check_ptr(err, "opts", opts)) || (st = sqw_check_ptr(err, "out", out)) ||
      (st = sqw_check_ptr(err, "t", t)) || (st = sqw_check_ptr(err, "M2", M2)) ||
      (st = sqw_check_range(err, "opts->t_c", opts->t_c, -INFINITY, 0, INFINITY, 0)) ||
      (st = sqw_check_reserved(err, "opts", opts->reserved)))
    return st;
  if (isnan(opts->t_lo) || isnan(opts->t_hi) || !(opts->t_lo <= opts->t_hi))
    return sqw_fail(err, SQW_EINVAL, "opts->t_lo = %g, opts->t_hi = %g: need t_lo <= t_hi",
                    opts->t_lo, opts->t_hi);
  if (opts->fix_alpha1 != 0 && opts->fix_alpha1 != 1)
    return sqw_fail(err, SQW_EINVAL, "opts->fix_alpha1 = %d: need 0 or 1", opts->fix_alpha1);
  if (opts->fix_alpha1 &&
      (st = sqw_check_range(err, "opts->alpha1_value", opts->alpha1_value, -INFINITY, 0,
                            INFINITY, 0)))
    return st;
  size_t m = 0, p = opts->fix_alpha1 ? 1 : 2;
  /* FIT_MAX bounds the inputs so that the sums of squares stay finite */
  if (opts->fix_alpha1 && !(fabs(opts->alpha1_value) <= FIT_MAX))
    return sqw_fail(err, SQW_EINVAL, "opts->alpha1_value = %g: need |alpha1_value| <= %g",
                    opts->alpha1_value, FIT_MAX);
  for (size_t i = 0; i < n; i++) {
    if (!isfinite(t[i]))
      return sqw_fail(err, SQW_EINVAL, "t[%zu] = %g is not finite", i, t[i]);
    if (t[i] < opts->t_lo || t[i] > opts->t_hi) continue;
    if (!(fabs(t[i] - opts->t_c) <= FIT_MAX))
      return sqw_fail(err, SQW_EINVAL, "t[%zu] = %g: need |t - t_c| <= %g (t_c = %g)", i,
                      t[i], FIT_MAX, opts->t_c);
    if (!(M2[i] >= 1 / FIT_MAX && M2[i] <= FIT_MAX))
      return sqw_fail(err, SQW_EINVAL, "M2[%zu] = %g: need %g <= M2 <= %g", i, M2[i],
                      1 / FIT_MAX, FIT_MAX);
    m++;
  }
  if (m < p + 1)
    return sqw_fail(err, SQW_EINVAL,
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
  if (st) return sqw_fail(err, st, "t: every point of the window has the same time");
  if (fit_overflows(&L, err)) return SQW_ERANGE;
  double s2 = L.chi2 / (double)(m - p); /* unit weights: variance from the scatter */
  out->alpha1 = L.a;
  out->alpha2 = -L.b;
  out->alpha1_err = sqrt(s2 * L.caa);
  out->alpha2_err = sqrt(s2 * L.cbb);
  out->cov = -s2 * L.cab;
  out->K0 = -L.b;
  out->rms = sqrt(L.chi2 / (double)m);
  out->n_used = m;
  for (int i = 0; i < SQW_RESERVED; i++) out->reserved[i] = 0;
  return SQW_OK;
}

SQW_API int sqw_fit_powerlaw(const double *counts, size_t len, size_t kmin,
                             size_t kmax, sqw_powerlaw_fit *out, sqw_error *err) {
  int st;
  if ((st = sqw_check_ptr(err, "counts", counts)) || (st = sqw_check_ptr(err, "out", out)))
    return st;
  if (!(kmin >= 1 && kmin < kmax && kmax < len))
    return sqw_fail(err, SQW_EINVAL,
                    "kmin = %zu, kmax = %zu, len = %zu: need 1 <= kmin < kmax < len",
                    kmin, kmax, len);
  size_t m = 0;
  for (size_t k = kmin; k <= kmax; k++) {
    if (!(counts[k] == 0 || (counts[k] >= 1 / FIT_MAX && counts[k] <= FIT_MAX)))
      return sqw_fail(err, SQW_EINVAL, "counts[%zu] = %g: need 0 or %g <= count <= %g", k,
                      counts[k], 1 / FIT_MAX, FIT_MAX);
    if (counts[k] > 0) m++;
  }
  if (m < 3)
    return sqw_fail(err, SQW_EINVAL,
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
  if (st) return sqw_fail(err, st, "counts: the fit is degenerate");
  if (fit_overflows(&L, err)) return SQW_ERANGE;
  out->beta = -L.b;
  out->beta_err = sqrt(L.cbb);
  out->ln_amp = L.a;
  out->ln_amp_err = sqrt(L.caa);
  out->cov = -L.cab;
  out->chi2_dof = L.chi2 / (double)(m - 2);
  out->n_used = m;
  out->n_skipped = kmax - kmin + 1 - m;
  for (int i = 0; i < SQW_RESERVED; i++) out->reserved[i] = 0;
  return SQW_OK;
}
