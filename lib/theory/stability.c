/* SPDX-License-Identifier: GPL-3.0-or-later */
/* stability.c - linear stability of the uniform shear state at T
 * (docs/physics.md section 7); the matrices are in jacobian.c. */
#include <math.h>

#include "internal.h"

SQW_API int sqw_stability_eval(const sqw_model *m, double T, sqw_matrix which,
                               sqw_stability *out, sqw_error *err) {
  int st;
  if ((st = sqwi_check_model_T(err, m, T))) return st;
  if ((st = sqwi_check_ptr(err, "out", out))) return st;
  if (which != SQW_MATRIX_FIXED_SHEAR && which != SQW_MATRIX_PAPER)
    return sqwi_fail_param(err, SQW_EINVAL, "matrix", -1, (double)((int)which),
                    "matrix = %d is not a stability matrix: need "
                    "SQW_MATRIX_FIXED_SHEAR (0) or SQW_MATRIX_PAPER (1)",
                    (int)which);
  sqw_steady s;
  st = sqwi_steady_n(m, T, &s, NULL);
  if (st == SQW_ENOSOL) return sqwi_nosol_at_T(err, m, T);
  sqw_rates r;
  if (st || (st = sqwi_rates_n(m, T, 1, &r, NULL)))
    return sqwi_fail(err, st, "steady state at T = %.17g: %s", T, sqw_strerror(st));
  sqw_stability res;
  sqwi_stability_from(&s, &r, which, &res);
  if ((st = sqwi_check_finite(err, "stability", &res.eig[0].re, 6))) return st;
  *out = res;
  return SQW_OK;
}
