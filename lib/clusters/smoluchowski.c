/* SPDX-License-Identifier: GPL-3.0-or-later */
/* smoluchowski.c - exact pre-gel solution of Smoluchowski's equation with
 * the product kernel (docs/physics.md section 10). */
#include <gsl/gsl_sf_gamma.h>
#include <float.h>
#include <math.h>
#include <stdint.h>

#include "internal.h"
#include "sqwell_cluster.h"

SQW_API int sqw_smol_product_ck(double K0, double t, size_t kmax, double *ck,
                                sqw_error *err) {
  int st;
  if ((st = sqwi_check_ptr(err, "ck", ck)) ||
      (st = sqwi_check_range(err, "K0", K0, 0, SQWI_OPEN, INFINITY, SQWI_OPEN)) ||
      (st = sqwi_check_range(err, "t", t, 0, SQWI_CLOSED, INFINITY, SQWI_OPEN)))
    return st;
  if (kmax < 1 || kmax == SIZE_MAX)
    return sqwi_fail_param(err, SQW_EINVAL, "kmax", -1, (double)(kmax), "kmax = %zu: need 1 <= kmax < SIZE_MAX", kmax);
  double x = K0 * t;
  if (!(x <= 1))
    return sqwi_fail(err, SQW_ERANGE,
                    "K0 t = %.17g is past the gel time t_g = 1/K0: the pre-gel "
                    "solution ends at K0 t = 1", x);
  double lnx = log(x); /* -inf at t = 0: then only c_1 = 1 survives */
  ck[0] = 0;
  for (size_t k = 1; k <= kmax; k++) {
    if (k == 1) { ck[1] = exp(-x); continue; }
    if (x == 0) { ck[k] = 0; continue; }
    double dk = (double)k;
    gsl_sf_result lg; /* ln (k-1)!; no error path for an argument >= 1 */
    gsl_sf_lngamma_e(dk, &lg);
    ck[k] = exp((dk - 3) * log(dk) + (dk - 1) * lnx - dk * x - lg.val);
  }
  return SQW_OK;
}

SQW_API int sqw_smol_product_M2(double K0, double M2_0, double t, double *M2,
                                double *t_gel, sqw_error *err) {
  int st;
  if ((st = sqwi_check_ptr(err, "M2", M2)) ||
      (st = sqwi_check_range(err, "K0", K0, 0, SQWI_OPEN, INFINITY, SQWI_OPEN)) ||
      (st = sqwi_check_range(err, "M2_0", M2_0, 1, SQWI_CLOSED, INFINITY, SQWI_OPEN)) ||
      (st = sqwi_check_range(err, "t", t, 0, SQWI_CLOSED, INFINITY, SQWI_OPEN)))
    return st;
  double tg = 1 / (K0 * M2_0), d = 1 - K0 * M2_0 * t;
  /* (K0 M2_0 past DBL_MAX gives tg = 0: as unrepresentable as below DBL_MIN) */
  if (!isfinite(tg) || !(tg > 0) || K0 * M2_0 < DBL_MIN)
    return sqwi_fail_param(err, SQW_ERANGE, "K0", -1, (double)(K0),
                    "K0 = %g, M2_0 = %g: the gel time 1/(K0 M2_0) is not representable", K0,
                    M2_0);
  if (!(d > 0))
    return sqwi_fail_param(err, SQW_ERANGE, "t", -1, (double)(t),
                    "t = %.17g is at or past the gel time t_g = 1/(K0 M2_0) = "
                    "%.17g: M2 is infinite there", t, tg);
  if (!isfinite(M2_0 / d)) /* before the gel time, but past a double */
    return sqwi_fail_param(err, SQW_ERANGE, "t", -1, (double)(t),
                    "t = %.17g, before the gel time t_g = %.17g: M2 = M2_0 / (1 - t/t_g) = "
                    "%g / %g is past the largest double", t, tg, M2_0, d);
  *M2 = M2_0 / d;
  if (t_gel) *t_gel = tg;
  return SQW_OK;
}
