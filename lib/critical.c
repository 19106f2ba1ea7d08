/* critical.c - critical point, lower bound temperature and nu = 0
 * (PHYSICS.md sections 5-6).
 *
 * T_c solves F(T) = (nu - 2 zeta) zeta nu' + nu^2 zeta' = 0 with the
 * analytic derivatives (a simple root: full digits), not a minimisation of
 * gammadot (whose flat minimum would give half of them).  Brackets come
 * from a geometric march down from a temperature where gammadot(T) rises
 * (F > 0): the first sign change of F gives T_c, the first of nu - zeta
 * below it T_lb, the first of nu below that T_nu0. */
#include <math.h>

#include "internal.h"

#define MARCH 1.5 /* ratio of successive temperatures of a bracket march */

typedef struct crit_ctx {
  const sqw_model *m;
  int which; /* 0: F, 1: nu - zeta, 2: nu */
  long *nevals;
} crit_ctx;

static double crit_fn(double T, void *p, int *status) {
  const crit_ctx *cc = p;
  sqw_rates r;
  int st = sqw_rates_n(cc->m, T, cc->which == 0 ? 1 : 0, &r, cc->nevals);
  if (st) {
    *status = st;
    return 0;
  }
  switch (cc->which) {
  case 0: return sqw_critical_F(&r);
  case 1: return r.nu.value - r.zeta.value;
  default: return r.nu.value;
  }
}

/* Marches T down from `start` (where fn > 0) by MARCH until fn <= 0 or T
 * falls below SQW_T_FLOOR; on a sign change solves for the root.  *root is
 * NaN when there is none above the floor. */
static int march_root(const sqw_model *m, int which, double start,
                      double fstart, double *root, long *nevals) {
  crit_ctx cc = {m, which, nevals};
  double hi = start, fhi = fstart;
  int st = SQW_OK;
  *root = NAN;
  for (;;) {
    double lo = hi / MARCH;
    if (lo < SQW_T_FLOOR) return SQW_OK;
    double flo = crit_fn(lo, &cc, &st);
    if (st) return st;
    if (flo <= 0) return sqw_brent(crit_fn, &cc, lo, hi, flo, fhi, 1e-14, root);
    hi = lo;
    fhi = flo;
  }
}

/* Same search, but for the first T below `start` where either F < 0 or
 * nu - zeta <= 0, whichever comes first; returns the bracket. */
static int march_to_minimum(const sqw_model *m, double start, double *lo,
                            double *hi, int *hit_lb, long *nevals) {
  double T = start;
  for (;;) {
    double next = T / MARCH;
    if (next < SQW_T_FLOOR) return SQW_ENOCONV;
    sqw_rates r;
    int st = sqw_rates_n(m, next, 1, &r, nevals);
    if (st) return st;
    if (!(r.nu.value > r.zeta.value)) {
      *hit_lb = 1;
      *lo = next;
      *hi = T;
      return SQW_OK;
    }
    if (sqw_critical_F(&r) < 0) {
      *hit_lb = 0;
      *lo = next;
      *hi = T;
      return SQW_OK;
    }
    T = next;
  }
}

int sqw_critical_n(const sqw_model *m, sqw_critical *out, long *nevals) {
  sqw_rates r;
  int st;
  /* a start where gammadot rises with T (Bagnold regime) */
  double T0 = 10;
  for (;;) {
    if ((st = sqw_rates_n(m, T0, 1, &r, nevals))) return st;
    if (!(r.zeta.value > 0)) return SQW_ENOSOL; /* e = 1 */
    if (r.nu.value > r.zeta.value && sqw_critical_F(&r) > 0) break;
    T0 *= 4;
    if (T0 > 1e6) return SQW_ENOCONV;
  }
  double lo, hi;
  int hit_lb;
  if ((st = march_to_minimum(m, T0, &lo, &hi, &hit_lb, nevals))) return st;
  crit_ctx cF = {m, 0, nevals}, cG = {m, 1, nevals};
  double T_lb = NAN, T_c;
  int fst = SQW_OK;
  if (hit_lb) {
    /* no F < 0 sample above T_lb: find T_lb first; F(T_lb) =
     * zeta^2 (zeta' - nu') < 0 there since nu - zeta rises through 0 */
    double glo = crit_fn(lo, &cG, &fst), ghi = crit_fn(hi, &cG, &fst);
    if (fst) return fst;
    if ((st = sqw_brent(crit_fn, &cG, lo, hi, glo, ghi, 1e-14, &T_lb))) return st;
    double Flb = crit_fn(T_lb, &cF, &fst), Fhi = crit_fn(hi, &cF, &fst);
    if (fst) return fst;
    if (!(Flb < 0)) return SQW_ENOCONV;
    if ((st = sqw_brent(crit_fn, &cF, T_lb, hi, Flb, Fhi, 1e-14, &T_c))) return st;
  } else {
    double Flo = crit_fn(lo, &cF, &fst), Fhi = crit_fn(hi, &cF, &fst);
    if (fst) return fst;
    if ((st = sqw_brent(crit_fn, &cF, lo, hi, Flo, Fhi, 1e-14, &T_c))) return st;
    double glo = crit_fn(lo, &cG, &fst);
    if (fst) return fst;
    if ((st = march_root(m, 1, lo, glo, &T_lb, nevals))) return st;
  }
  double T_nu0 = NAN;
  if (isfinite(T_lb)) {
    /* nu > zeta > 0 just above T_lb; start the nu march there */
    crit_ctx cN = {m, 2, nevals};
    double start = T_lb, fs = crit_fn(start, &cN, &fst);
    if (fst) return fst;
    if (fs > 0 && (st = march_root(m, 2, start, fs, &T_nu0, nevals))) return st;
  }

  /* the expansion around T_c */
  if ((st = sqw_rates_n(m, T_c, 2, &r, nevals))) return st;
  double nu = r.nu.value, n1 = r.nu.d1, n2 = r.nu.d2;
  double z = r.zeta.value, z1 = r.zeta.d1, z2 = r.zeta.d2;
  double gap = nu - z, F = sqw_critical_F(&r);
  double F1 = (n1 - 2 * z1) * z * n1 + (nu - 2 * z) * z1 * n1 +
              (nu - 2 * z) * z * n2 + 2 * nu * n1 * z1 + nu * nu * z2;
  double G = 1.5 * nu * nu * z / gap;
  /* G' = 3/2 nu F/gap^2; its derivative, kept whole although F ~ 0 */
  double G2 = 1.5 * (n1 * F + nu * F1) / (gap * gap) -
              3 * nu * F * (n1 - z1) / (gap * gap * gap);
  sqw_critical c;
  c.T_c = T_c;
  c.gammadot_c = sqrt(G);
  c.eta_c = m->nstar * T_c * gap / (nu * nu);
  c.C1 = G2 / (4 * G);
  c.C2 = 1 / T_c + (n1 - z1) / gap - 2 * n1 / nu;
  c.C1_paper = (z * (nu - 2 * z) * n2 + nu * nu * z2) / (4 * nu * z * gap) -
               (nu - 4 * z) * (z * n1 - nu * z1) * (z * n1 - nu * z1) /
                   (8 * nu * z * z * gap * gap);
  c.C2_paper = 1 / T_c - ((nu - 2 * z) * n1 + nu * z1) / (nu * gap);
  c.sqrt_law = sqrt(c.C2 * c.C2 * c.eta_c * c.eta_c / (c.C1 * c.gammadot_c));
  c.T_lb = T_lb;
  c.T_nu0 = T_nu0;
  c.T_floor = SQW_T_FLOOR;
  if (!(c.C1 > 0) || !isfinite(c.sqrt_law)) return SQW_ENOCONV;
  *out = c;
  return SQW_OK;
}

SQW_API int sqw_critical_point(const sqw_model *m, sqw_critical *out,
                               sqw_error *err) {
  int st;
  if ((st = sqw_check_ptr(err, "model", m))) return st;
  if ((st = sqw_check_ptr(err, "out", out))) return st;
  st = sqw_critical_n(m, out, NULL);
  if (st == SQW_ENOSOL)
    return sqw_fail(err, st,
                    "e = %.17g: no sheared steady state exists (zeta = 0 "
                    "at e = 1), so there is no critical point",
                    m->p.e);
  if (st) return sqw_fail(err, st, "critical point: %s", sqw_strerror(st));
  return SQW_OK;
}
