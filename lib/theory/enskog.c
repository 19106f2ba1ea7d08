/* SPDX-License-Identifier: GPL-3.0-or-later */
/* enskog.c - the Grad-Enskog steady state of uniform shear flow
 * (docs/physics.md section 12): the collision rates of the model (times
 * chi for an Enskog model), and the collisional transfer of momentum at
 * core contact and at the well's edge (section 12.4, well_transfer.c),
 * linear in the shear rate and in the kinetic anisotropy.
 * A dilute model gives the Boltzmann state of section 5 in the same
 * struct (every transfer coefficient 0). */
#include <float.h>
#include <math.h>
#include <string.h>

#include "internal.h"

/* The transfer coefficients of section 12, per particle. */
typedef struct transfer {
  double k1; /* P^c = ... + k1 Pi^k: transfer of the kinetic anisotropy */
  double ca; /* J_xy = ... + ca gammadot T: the shifted partner's flow  */
  double kc; /* P^c_xy = ... - kc sqrt(T) gammadot                    */
  double pc; /* P^c = pc T (isotropic part)                           */
} transfer;

/* At beta = eps/T (section 12.4); every coefficient 0 when dilute. */
static int transfer_of(const sqw_model *m, double beta, transfer *out) {
  transfer t = {0};
  if (m->p.density == SQW_DENSITY_ENSKOG) {
    sqwi_well_transfer w;
    int st = sqwi_well_transfer_eval(beta, &w);
    if (st) return st;
    double e = m->p.e, phi = m->p.phi, chi = m->chi;
    double l3 = m->p.lambda * m->p.lambda * m->p.lambda, l4 = l3 * m->p.lambda;
    /* the hard core's impulses at separation d (sections 12.1-12.2) ... */
    t.k1 = 0.8 * (1 + e) * phi * chi;
    t.ca = 0.4 * (1 + e) * (1 - 3 * e) * phi * chi;
    t.kc = 2.0 / 15.0 * (1 + e) * chi * m->Pn;
    t.pc = 2 * (1 + e) * phi * chi;
    /* ... weighted by g(d+) = chi exp(eps/T), and the well edge's at
     * lambda d (entry and escape elastic, bounce), section 12.4 */
    t.k1 = t.k1 * w.core + 1.6 * phi * chi * l3 * w.aniso;
    t.ca = t.ca * w.core + 1.6 * phi * chi * l3 * w.flow;
    t.kc = t.kc * w.core + 2.0 / 15.0 * chi * m->Pn * l4 * w.shear;
    t.pc = t.pc * w.core + 4 * phi * chi * l3 * w.iso;
  }
  *out = t;
  return SQW_OK;
}

/* The state at T from the rates there; SQW_ENOSOL where none exists. */
static int state_at(const sqw_model *m, double T, double beta, const sqw_rates *r, double gap,
                    sqw_enskog *s) {
  transfer t;
  int st = transfer_of(m, beta, &t);
  if (st) return st;
  double nu = r->nu.value, zeta = r->zeta.value;
  if (!(nu > 0) || !(zeta > 0) || !(1 - t.ca > 0)) return SQW_ENOSOL;
  /* x = gammadot^2 solves (2/3) B x^2 + (A + B nu^2 - (2/3) C) x - C nu^2 = 0 */
  /* with A = (1 + k1)(1 - ca) T nu, B = kc sqrt(T), C = (3/2) zeta T; a1
   * keeps the dilute gap nu - zeta whole: A - (2/3) C = T (nu - zeta)
   * + T nu ((1 + k1)(1 - ca) - 1) */
  double B = t.kc * sqrt(T), C = 1.5 * zeta * T;
  double a1 = T * gap + T * nu * (t.k1 - t.ca - t.k1 * t.ca) + B * nu * nu;
  double a2 = 2.0 / 3.0 * B, c0 = C * nu * nu, x;
  if (a1 > 0) x = 2 * c0 / (a1 + sqrt(a1 * a1 + 4 * a2 * c0));
  else if (a2 > 0) x = (-a1 + sqrt(a1 * a1 + 4 * a2 * c0)) / (2 * a2);
  else return SQW_ENOSOL; /* dilute, nu <= zeta */
  if (!(x > 0) || !isfinite(x)) return SQW_ENOSOL;
  memset(s, 0, sizeof *s);
  double g = sqrt(x);
  s->T = T;
  s->gammadot = g;
  s->chi = m->chi;
  s->Pxy_k = -g * T * (1 - t.ca) * nu / (nu * nu + 2.0 / 3.0 * x);
  s->dP_k = -2 * g * s->Pxy_k / nu;
  s->dT = s->dP_k;
  s->Pxy = (1 + t.k1) * s->Pxy_k - t.kc * sqrt(T) * g;
  s->dP = (1 + t.k1) * s->dP_k;
  s->p_k = T;
  s->p = T * (1 + t.pc);
  s->Pxx = s->p + (1 + t.k1) * 2 * s->dP_k / 3;
  s->Pyy = s->p - (1 + t.k1) * s->dP_k / 3;
  s->Pzz = s->Pyy;
  s->eta = -m->nstar * s->Pxy / g;
  s->eta_k = -m->nstar * s->Pxy_k / g;
  if (sqwi_normal(&s->T, 15, 0)) return SQW_ERANGE; /* T .. Pzz */
  return SQW_OK;
}

int sqwi_enskog_state(const sqw_model *m, double T, double beta, sqw_enskog *s) {
  sqw_rates r;
  int st = sqwi_rates_n(m, T, 0, &r, NULL);
  if (st) return st;
  double gap = r.nu.value - r.zeta.value;
  if (m->p.density == SQW_DENSITY_DILUTE) {
    /* the dilute state is sqw_steady_eval's: its gap nu - zeta integrated
     * from T_lb within 1 % of it (subtracted, it lost every digit there:
     * eta 53 % off at T_lb (1 + 1e-15)) */
    const sqwi_landscape *L;
    if ((st = sqwi_landscape_get(m, &L, NULL))) return st;
    if (isfinite(L->T_lb) && !(T > L->T_lb)) return SQW_ENOSOL;
    if ((st = sqwi_gap_at(m, L, T, &r, &gap, NULL))) return st;
  }
  return state_at(m, T, beta, &r, gap, s);
}

/* The model's state at T: the well at beta = eps/T = 1/T (reduced). */
static int enskog_n(const sqw_model *m, double T, sqw_enskog *s) {
  return sqwi_enskog_state(m, T, 1 / T, s);
}

static int nosol(sqw_error *err, const sqw_model *m, double T) {
  sqw_rates r;
  transfer t;
  if (transfer_of(m, 1 / T, &t) == SQW_OK && !(1 - t.ca > 0))
    return sqwi_fail_param(err, SQW_ENOSOL, "phi", -1, m->p.phi,
                          "phi = %.17g, e = %.17g: the Grad-Enskog kinetic stress has no "
                          "steady state (1 - c_a = %.17g <= 0, docs/physics.md section 12)",
                          m->p.phi, m->p.e, 1 - t.ca);
  if (sqwi_rates_n(m, T, 0, &r, NULL) == SQW_OK)
    return sqwi_fail_param(err, SQW_ENOSOL, "T", -1, T,
                          "T = %.17g: no Grad-Enskog steady state (need nu > 0, zeta > 0 "
                          "and, when dilute, nu > zeta: nu = %.17g, zeta = %.17g)",
                          T, r.nu.value, r.zeta.value);
  return sqwi_fail_param(err, SQW_ENOSOL, "T", -1, T, "T = %.17g: no steady state", T);
}

static int failure(sqw_error *err, int st, const sqw_model *m, double T) {
  if (st == SQW_ENOSOL) return nosol(err, m, T);
  if (st == SQW_ERANGE)
    return sqwi_fail(err, st, "Grad-Enskog state at T = %.17g is not representable%s", T,
                     m->p.density == SQW_DENSITY_ENSKOG && !isfinite(exp(1 / T))
                         ? " (the well's pair weight exp(eps/T) overflows)"
                         : "");
  return sqwi_fail(err, st, "Grad-Enskog state at T = %.17g: %s", T, sqw_strerror(st));
}

SQW_API int sqw_enskog_eval(const sqw_model *m, double T, sqw_enskog *out, sqw_error *err) {
  int st;
  if ((st = sqwi_check_model_T(err, m, T))) return st;
  if ((st = sqwi_check_ptr(err, "out", out))) return st;
  sqw_enskog s;
  if ((st = enskog_n(m, T, &s))) return failure(err, st, m, T);
  *out = s;
  return SQW_OK;
}

typedef struct shear_ctx {
  const sqw_model *m;
  double lg; /* log of the target shear rate */
} shear_ctx;

/* log gammadot(T) - log target, in u = log T */
static double shear_residual(double u, void *ctx, int *status) {
  shear_ctx *c = ctx;
  sqw_enskog s;
  int st = enskog_n(c->m, exp(u), &s);
  if (st) {
    *status = st;
    return NAN;
  }
  return log(s.gammadot) - c->lg;
}

/* Scan down from SQW_T_MAX by a factor 2 for the hottest bracket. */
#define SCAN_FACTOR 0.69314718055994531 /* log 2 */

SQW_API int sqw_enskog_find(const sqw_model *m, double gammadot, sqw_enskog *out,
                             sqw_error *err) {
  int st;
  if ((st = sqwi_check_ptr(err, "model", m))) return st;
  if ((st = sqwi_check_ptr(err, "out", out))) return st;
  if ((st = sqwi_check_gammadot(err, m, gammadot))) return st;
  if (!(m->p.e < 1))
    return sqwi_fail_param(err, SQW_ENOSOL, "e", -1, m->p.e,
                          "e = 1: elastic spheres have no sheared steady state (nothing "
                          "balances the viscous heating); need e < 1");
  shear_ctx c = {m, log(gammadot)};
  double hi = log(SQW_T_MAX), lo_end = log(SQW_T_MIN);
  int s = SQW_OK;
  double fhi = shear_residual(hi, &c, &s);
  if (s) return failure(err, s, m, SQW_T_MAX);
  if (!(fhi >= 0))
    return sqwi_fail_param(err, SQW_EINVAL, "gammadot", -1, gammadot,
                          "gammadot = %.17g: its Grad-Enskog temperature exceeds T = %g",
                          gammadot, SQW_T_MAX);
  /* the hottest root: the first sign change below SQW_T_MAX (at most
   * 87 steps of a factor 2 down to SQW_T_MIN) */
  for (double u = hi - SCAN_FACTOR;; u -= SCAN_FACTOR) {
    if (u < lo_end) u = lo_end;
    double f = shear_residual(u, &c, &s);
    /* a state past a double's reach (gammadot -> inf, eta -> 0 where the
     * dilute states end at T_lb) is the end of the states, as no state is */
    if (s == SQW_ERANGE) s = SQW_ENOSOL;
    if (s == SQW_ENOSOL || (s == SQW_OK && f < 0)) {
      double a = u, fa = f;
      if (s == SQW_ENOSOL) { /* the states end inside (u, hi]: find the end */
        double b = hi;
        for (int k = 0; k < 60; k++) {
          double mid = 0.5 * (a + b);
          s = SQW_OK;
          double fm = shear_residual(mid, &c, &s);
          if (s == SQW_ERANGE) s = SQW_ENOSOL;
          if (s == SQW_ENOSOL) a = mid;
          else if (s) return failure(err, s, m, exp(mid));
          else if (fm < 0) { a = mid; fa = fm; break; }
          else b = mid, hi = mid, fhi = fm;
        }
        if (s == SQW_ENOSOL || !(fa < 0))
          return sqwi_fail_param(err, SQW_ENOSOL, "gammadot", -1, gammadot,
                                "gammadot = %.17g: no Grad-Enskog steady state (gammadot(T) "
                                "stays above it down to T = %.6g, where the states end)",
                                gammadot, exp(b));
      }
      double root;
      s = SQW_OK;
      st = sqwi_brent(shear_residual, &c, a, hi, fa, fhi, 1e-15, &root);
      if (st) return sqwi_fail(err, st, "Grad-Enskog state at gammadot = %.17g: %s", gammadot,
                              sqw_strerror(st));
      sqw_enskog r;
      if ((st = enskog_n(m, exp(root), &r))) return failure(err, st, m, exp(root));
      *out = r;
      return SQW_OK;
    }
    if (s) return failure(err, s, m, exp(u));
    hi = u;
    fhi = f;
    if (u == lo_end)
      return sqwi_fail_param(err, SQW_ENOSOL, "gammadot", -1, gammadot,
                            "gammadot = %.17g: no Grad-Enskog steady state down to T = %g",
                            gammadot, SQW_T_MIN);
  }
}
