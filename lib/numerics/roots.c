/* SPDX-License-Identifier: GPL-3.0-or-later */
/* roots.c - bracketed root finding (Brent-Dekker).
 *
 * Ours rather than gsl_root_fsolver_brent: GSL's solver reports a
 * non-finite function value or a lost bracket through gsl_error(), and its
 * allocation failure too; here every failure is a status and nothing is
 * allocated.  The function reports its own failures through *status. */
#include <float.h>
#include <math.h>

#include "internal.h"

int sqwi_brent(sqwi_scalar_fn f, void *ctx, double a, double b, double fa,
              double fb, double xtol_rel, double *root) {
  if (!(isfinite(fa) && isfinite(fb)) || fa * fb > 0) return SQW_ENOCONV;
  if (fa == 0) { *root = a; return SQW_OK; }
  if (fb == 0) { *root = b; return SQW_OK; }
  double c = a, fc = fa, d = b - a, e = d;
  for (int iter = 0; iter < 200; iter++) {
    if ((fb > 0) == (fc > 0)) { c = a; fc = fa; d = e = b - a; }
    if (fabs(fc) < fabs(fb)) {
      a = b; b = c; c = a;
      fa = fb; fb = fc; fc = fa;
    }
    double tol = 2 * DBL_EPSILON * fabs(b) + 0.5 * xtol_rel * fabs(b);
    double m = 0.5 * (c - b);
    if (fabs(m) <= tol || fb == 0) { *root = b; return SQW_OK; }
    if (fabs(e) >= tol && fabs(fa) > fabs(fb)) {
      double s = fb / fa, p, q;
      if (a == c) { /* secant */
        p = 2 * m * s;
        q = 1 - s;
      } else {      /* inverse quadratic interpolation */
        double r = fb / fc, t = fa / fc;
        p = s * (2 * m * t * (t - r) - (b - a) * (r - 1));
        q = (t - 1) * (r - 1) * (s - 1);
      }
      if (p > 0) q = -q; else p = -p;
      if (2 * p < fmin(3 * m * q - fabs(tol * q), fabs(e * q))) {
        e = d;
        d = p / q;
      } else {
        d = m;
        e = m;
      }
    } else {
      d = m;
      e = m;
    }
    a = b;
    fa = fb;
    b += fabs(d) > tol ? d : (m > 0 ? tol : -tol);
    int st = SQW_OK;
    fb = f(b, ctx, &st);
    if (st != SQW_OK) return st;
    if (!isfinite(fb)) return SQW_ENOCONV;
  }
  return SQW_ENOCONV;
}
