/* SPDX-License-Identifier: GPL-3.0-or-later */
/* bagnold.c - hard-sphere Grad results of Santos et al. (2004)
 * (docs/physics.md section 8), the high-shear reference of the flow curve. */
#include <float.h>
#include <math.h>

#include "internal.h"

/* T_B = coef gammadot^2 */
static double bagnold_T_coef(const sqw_model *m) {
  double e = m->p.e, phi = m->p.phi, ep = 1 + e, em = 3 - e;
  return 5 * M_PI * (2 + e) / (432 * (1 - e) * ep * ep * em * em) / (phi * phi);
}

double sqwi_gammadot_max(const sqw_model *m) {
  if (!(m->p.e < 1)) return INFINITY;
  return sqrt(SQW_T_MAX / bagnold_T_coef(m));
}

int sqwi_check_gammadot(sqw_error *err, const sqw_model *m, double gammadot) {
  double gmax = sqwi_gammadot_max(m);
  if (isfinite(gammadot) && gammadot > gmax)
    return sqwi_fail_param(err, SQW_EINVAL, "gammadot", -1, (double)(gammadot),
                    "gammadot = %.17g is out of range: need 0 < gammadot <= "
                    "%.17g (its Bagnold temperature would exceed T = %g)",
                    gammadot, gmax, SQW_T_MAX);
  return sqwi_check_range(err, "gammadot", gammadot, 0, SQWI_OPEN, INFINITY, SQWI_OPEN);
}

SQW_API int sqw_bagnold_eval(const sqw_model *m, double gammadot,
                             sqw_bagnold *out, sqw_error *err) {
  int st;
  if ((st = sqwi_check_ptr(err, "model", m))) return st;
  if ((st = sqwi_check_ptr(err, "out", out))) return st;
  if ((st = sqwi_check_gammadot(err, m, gammadot))) return st;
  double e = m->p.e, phi = m->p.phi;
  if (!(e < 1))
    return sqwi_fail(err, SQW_ENOSOL,
                    "e = 1: elastic hard spheres have no sheared steady state "
                    "(nothing balances the viscous heating); need e < 1");
  /* squares of normal numbers (gammadot^2 alone underflows first) */
  double g = gammadot / phi, ep = 1 + e, em = 3 - e, sT = sqrt(bagnold_T_coef(m)) * gammadot;
  double sd = sqrt(25 * M_PI * (2 + e) / (432 * ep * ep * em * em * em)) * g;
  sqw_bagnold b = {0};
  b.gammadot = gammadot;
  b.T = sT * sT;
  b.eta = 5 * (2 + e) / (72 * ep * ep * em * em * em) *
          sqrt(5 * (2 + e) / (3 * (1 - e))) * g;
  b.dT = sd * sd;
  if (sqwi_normal(&b.T, 3, 0))
    return sqwi_fail(err, SQW_ERANGE,
                    "Bagnold values at gammadot = %.17g are not representable "
                    "(T = %g, eta = %g, dT = %g: below %g or not finite)",
                    gammadot, b.T, b.eta, b.dT, DBL_MIN);
  *out = b;
  return SQW_OK;
}
