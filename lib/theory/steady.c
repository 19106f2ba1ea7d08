/* SPDX-License-Identifier: GPL-3.0-or-later */
/* steady.c - the steady state of simple shear at a temperature
 * (docs/physics.md section 5). */
#include <math.h>
#include <string.h>

#include "internal.h"

int sqwi_state_from_gap(const sqw_model *m, double T, const sqw_rates *r,
                       double gap, sqw_steady *s) {
  double nu = r->nu.value, zeta = r->zeta.value;
  if (!(zeta > 0) || !(gap > 0)) return SQW_ENOSOL;
  memset(s, 0, sizeof *s); /* padding too: states compare bitwise */
  double G = sqwi_gammadot2(nu, zeta, gap);
  s->T = T;
  s->gammadot = sqrt(G);
  s->Pxy = -(T / nu) * sqrt(1.5 * zeta * gap);
  s->dP = 3 * zeta * T / nu;
  s->dT = s->dP;
  s->eta = m->nstar * T * gap / (nu * nu);
  /* dG/dT = 3/2 nu F/(nu - zeta)^2, d gammadot/dT = (dG/dT)/(2 gammadot) */
  double dG = 1.5 * nu * sqwi_critical_F(r) / (gap * gap);
  s->dgammadot_dT = dG / (2 * s->gammadot);
  s->branch = s->dgammadot_dT >= 0 ? SQW_BRANCH_UPPER : SQW_BRANCH_LOWER;
  s->piece = 0;
  if (sqwi_normal(&s->gammadot, 1, 0) || sqwi_normal(&s->eta, 1, 0) ||
      sqwi_normal(&s->Pxy, 1, 0) || sqwi_normal(&s->dP, 1, 0) ||
      sqwi_normal(&s->dgammadot_dT, 1, 1))
    return SQW_ERANGE;
  sqw_stability stab;
  sqwi_stability_from(s, r, SQW_MATRIX_FIXED_SHEAR, &stab);
  s->stable = stab.eig[0].re < 0;
  return SQW_OK;
}

int sqwi_state_from_rates(const sqw_model *m, double T, const sqw_rates *r,
                         sqw_steady *s) {
  return sqwi_state_from_gap(m, T, r, r->nu.value - r->zeta.value, s);
}

int sqwi_steady_n(const sqw_model *m, double T, sqw_steady *s, long *nevals) {
  const sqwi_landscape *L;
  int st = sqwi_landscape_get(m, &L, nevals);
  if (st) return st;
  if (isfinite(L->T_lb) && !(T > L->T_lb)) return SQW_ENOSOL;
  sqw_rates r;
  double gap;
  if ((st = sqwi_rates_n(m, T, 1, &r, nevals))) return st;
  if ((st = sqwi_gap_at(m, L, T, &r, &gap, nevals))) return st;
  if ((st = sqwi_state_from_gap(m, T, &r, gap, s))) return st;
  s->piece = (int)sqwi_landscape_piece(L, T);
  return SQW_OK;
}

/* Why there is no state at T, for the message. */
int sqwi_nosol_at_T(sqw_error *err, const sqw_model *m, double T) {
  const sqwi_landscape *L;
  if (sqwi_landscape_get(m, &L, NULL) == SQW_OK && isfinite(L->T_lb) &&
      !(T > L->T_lb))
    return sqwi_fail_param(err, SQW_ENOSOL, "T", -1, (double)(T),
                    "T = %.17g: no steady state at or below T_lb = %.17g "
                    "(the largest T with nu = zeta)",
                    T, L->T_lb);
  sqw_rates r;
  if (sqwi_rates_n(m, T, 0, &r, NULL) == SQW_OK)
    return sqwi_fail_param(err, SQW_ENOSOL, "T", -1, (double)(T),
                    "T = %.17g: no steady state (need nu > zeta > 0: nu = "
                    "%.17g, zeta = %.17g)",
                    T, r.nu.value, r.zeta.value);
  return sqwi_fail_param(err, SQW_ENOSOL, "T", -1, (double)(T), "T = %.17g: no steady state", T);
}

SQW_API int sqw_steady_eval(const sqw_model *m, double T, sqw_steady *out,
                            sqw_error *err) {
  int st;
  if ((st = sqwi_check_model_T(err, m, T))) return st;
  if ((st = sqwi_check_ptr(err, "out", out))) return st;
  sqw_steady s;
  st = sqwi_steady_n(m, T, &s, NULL);
  if (st == SQW_ENOSOL) return sqwi_nosol_at_T(err, m, T);
  if (st) return sqwi_fail(err, st, "steady state at T = %.17g: %s", T,
                          sqw_strerror(st));
  *out = s;
  return SQW_OK;
}
