/* SPDX-License-Identifier: GPL-3.0-or-later */
/* cluster_scaling.c - eta and gammadot of a gas of clusters in effective
 * form (docs/physics.md section 10, docs/simulation.md section 7). */
#include <math.h>

#include "internal.h"
#include "sqwell_cluster.h"

SQW_API int sqw_cluster_scale(sqw_cluster_scaling form, double M2, double eta,
                              double gammadot, double *eta_eff,
                              double *gammadot_eff, sqw_error *err) {
  int st;
  if ((st = sqwi_check_ptr(err, "eta_eff", eta_eff)) ||
      (st = sqwi_check_ptr(err, "gammadot_eff", gammadot_eff)) ||
      (st = sqwi_check_range(err, "M2", M2, 1, SQWI_CLOSED, INFINITY, SQWI_OPEN)) ||
      (st = sqwi_check_range(err, "eta", eta, -INFINITY, SQWI_OPEN, INFINITY, SQWI_OPEN)) ||
      (st = sqwi_check_range(err, "gammadot", gammadot, -INFINITY, SQWI_OPEN, INFINITY, SQWI_OPEN)))
    return st;
  /* the sign of the exponents is all that tells the two forms apart */
  double s;
  if (form == SQW_SCALING_PAPER) s = -1;
  else if (form == SQW_SCALING_CLUSTER_GAS) s = 1;
  else
    return sqwi_fail_param(err, SQW_EINVAL, "form", -1, (double)((int)form),
                    "form = %d: need SQW_SCALING_PAPER (0) or "
                    "SQW_SCALING_CLUSTER_GAS (1)", (int)form);
  double e = eta * pow(M2, s / 6), g = gammadot * pow(M2, 5 * s / 6);
  if (!isfinite(e) || !isfinite(g))
    return sqwi_fail_param(err, SQW_ERANGE, "M2", -1, (double)(M2), "M2 = %.17g: the scaled values overflow", M2);
  *eta_eff = e;
  *gammadot_eff = g;
  return SQW_OK;
}
