/* SPDX-License-Identifier: GPL-3.0-or-later */
/* critical.c - the critical point and the list of folds (docs/physics.md
 * section 6).  Both come from the landscape of folds.c: T_c is the minimum
 * fold with the smallest shear rate (the GLOBAL minimum of gammadot(T));
 * here only the expansion around it is added. */
#include <math.h>
#include <string.h>

#include "internal.h"

/* The expansion coefficients at T_c from the rates there. */
static int expansion(const sqw_model *m, double T_c, sqw_critical *c,
                     long *nevals) {
  sqw_rates r;
  int st = sqwi_rates_n(m, T_c, 2, &r, nevals);
  if (st) return st;
  double nu = r.nu.value, n1 = r.nu.d1, n2 = r.nu.d2;
  double z = r.zeta.value, z1 = r.zeta.d1, z2 = r.zeta.d2;
  double gap = nu - z, F = sqwi_critical_F(&r), F1 = sqwi_critical_F1(&r);
  double G = sqwi_gammadot2(nu, z, gap);
  /* G' = 3/2 nu F/gap^2; its derivative, kept whole although F ~ 0 */
  double G2 = 1.5 * (n1 * F + nu * F1) / (gap * gap) -
              3 * nu * F * (n1 - z1) / (gap * gap * gap);
  c->T_c = T_c;
  c->gammadot_c = sqrt(G);
  c->eta_c = m->nstar * T_c * gap / (nu * nu);
  c->C1 = G2 / (4 * G);
  c->C2 = 1 / T_c + (n1 - z1) / gap - 2 * n1 / nu;
  c->C1_paper = (z * (nu - 2 * z) * n2 + nu * nu * z2) / (4 * nu * z * gap) -
                (nu - 4 * z) * (z * n1 - nu * z1) * (z * n1 - nu * z1) /
                    (8 * nu * z * z * gap * gap);
  c->C2_paper = 1 / T_c - ((nu - 2 * z) * n1 + nu * z1) / (nu * gap);
  c->sqrt_law = sqrt(c->C2 * c->C2 * c->eta_c * c->eta_c / (c->C1 * c->gammadot_c));
  if (!(c->C1 > 0) || !isfinite(c->sqrt_law)) return SQW_ENOCONV;
  return SQW_OK;
}

int sqwi_critical_n(const sqw_model *m, sqw_critical *out, long *nevals) {
  const sqwi_landscape *L;
  int st = sqwi_landscape_get(m, &L, nevals);
  if (st) return st;
  const sqw_fold *best = NULL;
  for (size_t i = 0; i < L->nfolds; i++)
    if (L->folds[i].kind == SQW_FOLD_MIN &&
        (!best || L->folds[i].gammadot < best->gammadot))
      best = &L->folds[i];
  /* no minimum, or gammadot still lower at the bottom of the range */
  if (!best || !(best->gammadot < L->G_bottom)) return SQW_ENOSOL;
  sqw_critical c = {0};
  if ((st = expansion(m, best->T, &c, nevals))) return st;
  c.T_lb = L->T_lb;
  c.T_nu0 = L->T_nu0;
  c.n_folds = L->nfolds;
  *out = c;
  return SQW_OK;
}

static int landscape_failure(sqw_error *err, const sqw_model *m, int st) {
  if (st == SQW_ENOSOL)
    return sqwi_fail(err, st,
                    "e = %.17g: no sheared steady state exists (zeta = 0 "
                    "at e = 1), so there is no critical point",
                    m->p.e);
  return sqwi_fail(err, st, "folds of the flow curve: %s", sqw_strerror(st));
}

SQW_API int sqw_critical_find(const sqw_model *m, sqw_critical *out,
                               sqw_error *err) {
  int st;
  if ((st = sqwi_check_ptr(err, "model", m))) return st;
  if ((st = sqwi_check_ptr(err, "out", out))) return st;
  const sqwi_landscape *L;
  if ((st = sqwi_landscape_get(m, &L, NULL))) return landscape_failure(err, m, st);
  sqw_critical c;
  st = sqwi_critical_n(m, &c, NULL);
  if (st == SQW_ENOSOL)
    return sqwi_fail(err, st,
                    "no critical point: gammadot(T) has no minimum above "
                    "T = %.17g (it keeps falling towards the lowest accepted "
                    "temperature SQW_T_MIN)",
                    L->T_bottom);
  if (st) return sqwi_fail(err, st, "critical point: %s", sqw_strerror(st));
  *out = c;
  return SQW_OK;
}

SQW_API int sqw_folds_find(const sqw_model *m, sqw_fold *out, size_t cap,
                      size_t *n, sqw_error *err) {
  int st;
  if ((st = sqwi_check_ptr(err, "model", m))) return st;
  if ((st = sqwi_check_ptr(err, "n", n))) return st;
  if (cap > 0 && (st = sqwi_check_ptr(err, "out", out))) return st;
  const sqwi_landscape *L;
  if ((st = sqwi_landscape_get(m, &L, NULL))) return landscape_failure(err, m, st);
  if (L->nfolds > cap) {
    if (cap == 0 && !out) {
      *n = L->nfolds;
      return SQW_OK;
    }
    return sqwi_fail_param(err, SQW_ERANGE, "cap", -1, (double)(cap),
                    "cap = %zu is too small: the flow curve has %zu folds",
                    cap, L->nfolds);
  }
  if (L->nfolds) memcpy(out, L->folds, L->nfolds * sizeof *out);
  *n = L->nfolds;
  return SQW_OK;
}
