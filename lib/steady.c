/* steady.c - steady states of simple shear (PHYSICS.md section 5): at a
 * temperature, at a shear rate (all branches), along a flow curve. */
#include <math.h>

#include "internal.h"

double sqw_critical_F(const sqw_rates *r) {
  double nu = r->nu.value, zeta = r->zeta.value;
  return (nu - 2 * zeta) * zeta * r->nu.d1 + nu * nu * r->zeta.d1;
}

int sqw_state_from_rates(const sqw_model *m, double T, const sqw_rates *r,
                         sqw_steady *s) {
  double nu = r->nu.value, zeta = r->zeta.value;
  if (!(zeta > 0) || !(nu > zeta)) return SQW_ENOSOL;
  double gap = nu - zeta;
  double G = 1.5 * nu * nu * zeta / gap; /* gammadot^2 */
  s->T = T;
  s->gammadot = sqrt(G);
  s->Pxy = -(T / nu) * sqrt(1.5 * zeta * gap);
  s->dP = 3 * zeta * T / nu;
  s->dT = s->dP;
  s->eta = m->nstar * T * gap / (nu * nu);
  /* dG/dT = 3/2 nu F/(nu - zeta)^2, d gammadot/dT = (dG/dT)/(2 gammadot) */
  double dG = 1.5 * nu * sqw_critical_F(r) / (gap * gap);
  s->dgammadot_dT = dG / (2 * s->gammadot);
  s->branch = s->dgammadot_dT >= 0 ? SQW_BRANCH_UPPER : SQW_BRANCH_LOWER;
  s->stable = 0;
  return isfinite(s->gammadot) && isfinite(s->dgammadot_dT) ? SQW_OK
                                                             : SQW_ERANGE;
}

int sqw_steady_n(const sqw_model *m, double T, sqw_steady *s, long *nevals) {
  sqw_rates r;
  int st = sqw_rates_n(m, T, 1, &r, nevals);
  if (st) return st;
  if ((st = sqw_state_from_rates(m, T, &r, s))) return st;
  sqw_stability stab;
  sqw_stability_from(s, &r, SQW_MATRIX_FIXED_SHEAR, &stab);
  s->stable = stab.eig[0].re < 0;
  return SQW_OK;
}

static int nosol(sqw_error *err, const sqw_model *m, double T) {
  sqw_rates r;
  if (sqw_rates_n(m, T, 0, &r, NULL) == SQW_OK)
    return sqw_fail(err, SQW_ENOSOL,
                    "T = %.17g: no steady state (need nu > zeta > 0: nu = "
                    "%.17g, zeta = %.17g)",
                    T, r.nu.value, r.zeta.value);
  return sqw_fail(err, SQW_ENOSOL, "T = %.17g: no steady state", T);
}

SQW_API int sqw_steady_at_T(const sqw_model *m, double T, sqw_steady *out,
                            sqw_error *err) {
  int st;
  if ((st = sqw_check_model_T(err, m, T))) return st;
  if ((st = sqw_check_ptr(err, "out", out))) return st;
  sqw_steady s;
  st = sqw_steady_n(m, T, &s, NULL);
  if (st == SQW_ENOSOL) return nosol(err, m, T);
  if (st) return sqw_fail(err, st, "steady state at T = %.17g: %s", T,
                          sqw_strerror(st));
  *out = s;
  return SQW_OK;
}

SQW_API int sqw_flow_curve(const sqw_model *m, const double *T, size_t n,
                           sqw_steady *out, int *point_status,
                           sqw_error *err) {
  int st;
  if ((st = sqw_check_ptr(err, "model", m))) return st;
  if (n == 0) return SQW_OK;
  if ((st = sqw_check_ptr(err, "T", T))) return st;
  if ((st = sqw_check_ptr(err, "out", out))) return st;
  if ((st = sqw_check_ptr(err, "point_status", point_status))) return st;
  for (size_t i = 0; i < n; i++)
    if ((st = sqw_check_range(err, "T[i]", T[i], SQW_T_MIN, 1, SQW_T_MAX, 1)))
      return st;
  for (size_t i = 0; i < n; i++) {
    st = sqw_steady_n(m, T[i], &out[i], NULL);
    point_status[i] = st;
    if (st != SQW_OK && st != SQW_ENOSOL)
      return sqw_fail(err, st, "flow curve at T = %.17g: %s", T[i],
                      sqw_strerror(st));
  }
  return SQW_OK;
}

/* ------------------------------------------------------------------ */
/* States at a given shear rate                                        */
/* ------------------------------------------------------------------ */

typedef struct shear_ctx {
  const sqw_model *m;
  double gammadot;
} shear_ctx;

/* gammadot(T) - target.  Below T_lb (no state) gammadot is taken as +inf,
 * which keeps the lower-branch bracket one-sided and correct. */
static double shear_gap(double T, void *p, int *status) {
  const shear_ctx *sc = p;
  sqw_rates r;
  int st = sqw_rates_n(sc->m, T, 0, &r, NULL);
  if (st) {
    *status = st;
    return 0;
  }
  double nu = r.nu.value, zeta = r.zeta.value;
  if (!(nu > zeta) || !(zeta > 0)) return 1e300;
  return sqrt(1.5 * nu * nu * zeta / (nu - zeta)) - sc->gammadot;
}

/* One root of gammadot(T) = target between a (gap <= 0) and b (gap > 0). */
static int branch_root(const sqw_model *m, shear_ctx *sc, double a,
                       double fa, double b, double fb, sqw_steady *out) {
  double T;
  int st = sqw_brent(shear_gap, sc, a, b, fa, fb, 1e-14, &T);
  if (st) return st;
  return sqw_steady_n(m, T, out, NULL);
}

int sqw_shear_states_crit(const sqw_model *m, const sqw_critical *crit,
                          double gammadot, sqw_steady out[2], int *n) {
  *n = 0;
  if (gammadot < crit->gammadot_c) return SQW_OK;
  int st, stat = SQW_OK;
  shear_ctx sc = {m, gammadot};
  double Tc = crit->T_c, fc = crit->gammadot_c - gammadot;
  if (fc == 0) {
    *n = 1;
    return sqw_steady_n(m, Tc, &out[0], NULL);
  }
  /* upper branch: gammadot increases on (T_c, inf) */
  double b = Tc, fb = fc;
  while (fb <= 0) {
    b *= 2;
    if (b > 1e12) return SQW_ENOCONV;
    fb = shear_gap(b, &sc, &stat);
    if (stat) return stat;
  }
  if ((st = branch_root(m, &sc, Tc, fc, b, fb, &out[0]))) return st;
  out[0].branch = SQW_BRANCH_UPPER;
  /* lower branch: gammadot decreases on (T_lb, T_c) and diverges at T_lb */
  double lo = isfinite(crit->T_lb) ? crit->T_lb : 0;
  double a = Tc, fa = fc;
  for (int k = 1; fa <= 0; k++) {
    if (k > 1000) return SQW_ENOCONV;
    a = lo + (Tc - lo) * ldexp(1.0, -k);
    if (a <= lo || a < SQW_T_FLOOR) return SQW_ENOCONV;
    fa = shear_gap(a, &sc, &stat);
    if (stat) return stat;
  }
  if ((st = branch_root(m, &sc, a, fa, Tc, fc, &out[1]))) return st;
  out[1].branch = SQW_BRANCH_LOWER;
  *n = 2;
  return SQW_OK;
}

SQW_API int sqw_shear_states(const sqw_model *m, double gammadot,
                             sqw_steady out[2], int *n, sqw_error *err) {
  int st;
  if ((st = sqw_check_ptr(err, "model", m))) return st;
  if ((st = sqw_check_ptr(err, "out", out))) return st;
  if ((st = sqw_check_ptr(err, "n", n))) return st;
  if ((st = sqw_check_gammadot(err, m, gammadot))) return st;
  sqw_critical crit;
  st = sqw_critical_n(m, &crit, NULL);
  if (st == SQW_ENOSOL) { /* e = 1: no sheared steady state at all */
    *n = 0;
    return SQW_OK;
  }
  if (st) return sqw_fail(err, st, "critical point: %s", sqw_strerror(st));
  sqw_steady res[2];
  int count;
  if ((st = sqw_shear_states_crit(m, &crit, gammadot, res, &count)))
    return sqw_fail(err, st, "steady states at gammadot = %.17g: %s",
                    gammadot, sqw_strerror(st));
  for (int i = 0; i < count; i++) out[i] = res[i];
  *n = count;
  return SQW_OK;
}
