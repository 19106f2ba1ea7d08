/* SPDX-License-Identifier: GPL-3.0-or-later */
/* kernels.c - the inner b-integrals B_k(c) of the reduced collision
 * integrals (docs/physics.md section 3), which do not depend on T.
 *
 * Each integral is  K Int_0^inf dc c^p w(c) B_k(c),  w = exp(-c^2/(2T)).
 * The b-ranges end in square-root singularities
 * (asin(b/lambda) at b = lambda, asin(b/N) at b = N, and the
 * 1/sqrt(lambda - b) of chi1).  Writing b = bmax sin(theta) removes them
 * all.  The angles are rewritten so that nothing cancels:
 *   chi0_core = pi - 2 psi,  psi = alpha + eps,  alpha = asin(b/N),
 *   eps = asin(b/lambda) - asin(b/(N lambda))
 *       = asin( (b/lambda)(N^2-1) / (N [sqrt(N^2-y^2) + sqrt(1-y^2)]) ),
 *   chi0_grazing = -2 eps,
 * with N^2 - 1 = 2/c^2 exact.  For c > c_lambda (b = N sin theta, alpha =
 * theta) the hard-sphere parts of the nu11 and nu12 kernels integrate to
 * zero exactly; they are subtracted analytically, so B11 and B12, which
 * vanish like 1/c^2 as c -> inf, keep full relative accuracy at high T.
 */
#include <math.h>

#include "internal.h"

#define INNER_EPSFLOOR 1e-15

int sqw_kernel_cpow(sqw_kernel k) { return k == SQW_K_ZETA1 ? 5 : 7; }

double sqw_kernel_prefactor(const sqw_model *m, sqw_kernel k) {
  switch (k) {
  case SQW_K_ZETA1: return 4.0 / 3.0;
  case SQW_K_NU0: return 1.0 / 5.0;
  case SQW_K_NU11: return 4.0 / 15.0;
  case SQW_K_NU12: return m->K12;
  default: return 0;
  }
}

/* ------------------------------------------------------------------ */
/* Inner integrands in theta                                           */
/* ------------------------------------------------------------------ */

enum part { CORE_BELOW, CORE_ABOVE, GRAZING };

typedef struct inner_ctx {
  const sqw_speed *s;
  sqw_kernel k;
  enum part part;
} inner_ctx;

/* eps for b = lambda sin(theta): y = sin(theta), sqrt(1 - y^2) = cos. */
static double eps_lambda_sub(const sqw_speed *s, double sn, double cs) {
  return asin(sn * s->N2m1 / (s->N * (sqrt(s->N2m1 + cs * cs) + cs)));
}

#define KBIT(k) (1u << (k))

/* c < c_lambda: every b < lambda hits the core; b = lambda sin(theta).
 * Writes out[k] for each kernel k in mask; they share the angles.  Takes
 * sin and cos of theta (not theta) so that a caller can keep cos(theta)
 * accurate near theta = pi/2. */
static void core_below(const sqw_speed *s, unsigned mask, double sn,
                       double cs, double out[SQW_K_COUNT]) {
  double l = s->lambda;
  double b = l * sn, jac = l * cs;
  double Nb2 = s->kappa + s->lambda2 * cs * cs; /* N^2 - b^2 */
  if (mask & KBIT(SQW_K_ZETA1)) out[SQW_K_ZETA1] = b * Nb2 * jac;
  if (!(mask & ~KBIT(SQW_K_ZETA1))) return;
  double alpha = atan2(b, sqrt(Nb2));
  double psi = alpha + eps_lambda_sub(s, sn, cs);
  if (mask & KBIT(SQW_K_NU0)) {
    double s2 = sin(2 * psi);
    out[SQW_K_NU0] = b * s2 * s2 * jac;
  }
  if (mask & KBIT(SQW_K_NU11)) {
    double sp = sin(psi);
    out[SQW_K_NU11] = b * Nb2 * (1 - 3 * sp * sp) * jac;
  }
  if (mask & KBIT(SQW_K_NU12)) {
    /* chi1 * jac; its 1/sqrt(lambda^2 - b^2) term is cancelled by jac. */
    double chi1_jac =
        -(b * Nb2 + jac * b * sqrt(Nb2) / s->N2 -
          cs * b * Nb2 / (s->N2 * sqrt(s->N2m1 + cs * cs)));
    out[SQW_K_NU12] = b * chi1_jac * -sin(4 * psi);
  }
}

/* c > c_lambda: core hits for b < N; b = N sin(theta), alpha = theta. */
static void core_above(const sqw_speed *s, unsigned mask, double sn,
                       double cs, double out[SQW_K_COUNT]) {
  double N = s->N, N2 = s->N2;
  if (mask & KBIT(SQW_K_ZETA1)) out[SQW_K_ZETA1] = N2 * N2 * sn * cs * cs * cs;
  if (!(mask & ~KBIT(SQW_K_ZETA1))) return;
  double r1 = sqrt(-s->kappa + N2 * cs * cs); /* sqrt(lambda^2 - b^2)  */
  double r0 = sqrt(s->lambda2 - sn * sn);     /* sqrt(lambda^2 - sin^2) */
  double se = sn * s->N2m1 / (N * r0 + r1);   /* sin(eps)               */
  double ce = sqrt(1 - se * se);
  double s2t = 2 * sn * cs, c2t = (cs - sn) * (cs + sn); /* 2 theta */
  double s2e = 2 * se * ce, c2e = 1 - 2 * se * se;       /* 2 eps   */
  if (mask & KBIT(SQW_K_NU0)) {
    double s2 = s2t * c2e + c2t * s2e; /* sin(2 (theta + eps)) */
    out[SQW_K_NU0] = N2 * sn * cs * s2 * s2;
  }
  if (mask & KBIT(SQW_K_NU11))
    /* (1 - 3 sin^2 psi) = (1 - 3 sin^2 theta) - 3 sin(2 theta + eps) sin eps;
     * the first part integrates to zero against sin cos^3. */
    out[SQW_K_NU11] = -3 * N2 * N2 * sn * cs * cs * cs * (s2t * ce + c2t * se) * se;
  if (mask & KBIT(SQW_K_NU12)) {
    /* chi1 = -sin cos - sin cos^2 D, D = N^3/r1 - 1/r0 (-> 0 as N -> 1);
     * -sin(4 psi) = -sin(4 theta) + ds; the product sin cos * sin(4 theta)
     * integrates to zero against N^2 sin cos. */
    double Nm1 = s->N2m1 / (N + 1);
    double D = Nm1 * (N2 + N + 1) / r1 + s->N2m1 * sn * sn / ((r0 + r1) * r0 * r1);
    double s4t = 2 * s2t * c2t, c4t = (c2t - s2t) * (c2t + s2t);
    double ds = -2 * (c4t * c2e - s4t * s2e) * s2e; /* -2 cos(4t+2e) sin 2e */
    out[SQW_K_NU12] = N2 * sn * cs * (-sn * cs * ds - sn * cs * cs * D * (-s4t + ds));
  }
}

/* c > c_lambda, N < b < lambda: the well only; b = lambda sin(theta). */
static double grazing(const sqw_speed *s, double sn, double cs) {
  double s2 = sin(2 * eps_lambda_sub(s, sn, cs));
  return s->lambda2 * sn * cs * s2 * s2;
}

static double inner_integrand(double th, void *p) {
  const inner_ctx *ic = p;
  double out[SQW_K_COUNT], sn = sin(th), cs = cos(th);
  switch (ic->part) {
  case CORE_BELOW: core_below(ic->s, KBIT(ic->k), sn, cs, out); return out[ic->k];
  case CORE_ABOVE: core_above(ic->s, KBIT(ic->k), sn, cs, out); return out[ic->k];
  default: return grazing(ic->s, sn, cs);
  }
}

int sqw_inner_at(const sqw_speed *s, sqw_kernel k, double epsrel,
                 double *out, long *nevals) {
  inner_ctx ic = {s, k, s->grazing ? CORE_ABOVE : CORE_BELOW};
  sqw_quad_result r;
  int st = sqw_quad(inner_integrand, &ic, 0, M_PI_2, 0, epsrel,
                    INNER_EPSFLOOR, &r);
  double total = r.value;
  if (nevals) *nevals += r.nevals;
  if (st == SQW_OK && k == SQW_K_NU0 && s->grazing) {
    double thN = atan2(s->N, sqrt(-s->kappa)); /* asin(N/lambda) */
    ic.part = GRAZING;
    st = sqw_quad(inner_integrand, &ic, thN, M_PI_2, 0, epsrel,
                  INNER_EPSFLOOR, &r);
    total += r.value;
    if (nevals) *nevals += r.nevals;
  }
  *out = total;
  return st;
}

/* nu0, nu11, nu12 kernels at once, for the vector quadrature.  Near
 * c_lambda the kernels have a near-singularity at theta = pi/2 of width
 * a = sqrt|N^2 - lambda^2| / max(N, lambda) in phi = pi/2 - theta (the
 * square roots sqrt(kappa + lambda^2 cos^2) and sqrt(-kappa + N^2 cos^2)).
 * There phi = a sinh(t) spreads it over t ~ 1: smooth at every scale. */
typedef struct nu_all_ctx {
  const sqw_speed *s;
  double a;   /* width of the near-singularity; 0: plain theta */
  int graze;  /* the grazing band (nu0 only) */
} nu_all_ctx;

static void inner_nu_all(double v, void *p, double *out) {
  const nu_all_ctx *nc = p;
  const sqw_speed *s = nc->s;
  double sn, cs, jac = 1;
  if (nc->a > 0) { /* v = t, phi = a sinh t */
    double phi = nc->a * sinh(v);
    sn = cos(phi);
    cs = sin(phi);
    jac = nc->a * cosh(v);
  } else {
    sn = sin(v);
    cs = cos(v);
  }
  if (nc->graze) {
    out[0] = jac * grazing(s, sn, cs);
    return;
  }
  double k[SQW_K_COUNT];
  unsigned mask = KBIT(SQW_K_NU0) | KBIT(SQW_K_NU11) | KBIT(SQW_K_NU12);
  if (s->grazing) core_above(s, mask, sn, cs, k); else core_below(s, mask, sn, cs, k);
  out[0] = jac * k[SQW_K_NU0];
  out[1] = jac * k[SQW_K_NU11];
  out[2] = jac * k[SQW_K_NU12];
}

#define PHI_SPLIT 0.5 /* the sinh map covers phi in [0, PHI_SPLIT] */

int sqw_inner_nu_all(const sqw_speed *s, double epsrel, double out[3],
                     long *nevals) {
  double a = sqrt(fabs(s->kappa)) / (s->grazing ? s->N : s->lambda);
  nu_all_ctx nc = {s, 0, 0};
  int st;
  if (a < 0.1) {
    double part[3];
    st = sqw_quad_vec(inner_nu_all, &nc, 3, 0, M_PI_2 - PHI_SPLIT, epsrel,
                      INNER_EPSFLOOR, out, nevals);
    nc.a = fmax(a, 1e-300);
    if (st == SQW_OK)
      st = sqw_quad_vec(inner_nu_all, &nc, 3, 0, asinh(PHI_SPLIT / nc.a),
                        epsrel, INNER_EPSFLOOR, part, nevals);
    for (int k = 0; k < 3; k++) out[k] += part[k];
  } else {
    st = sqw_quad_vec(inner_nu_all, &nc, 3, 0, M_PI_2, epsrel, INNER_EPSFLOOR,
                      out, nevals);
  }
  if (st == SQW_OK && s->grazing) {
    /* N < b < lambda: phi from 0 to pi/2 - asin(N/lambda), same map */
    double g, phiN = atan2(sqrt(-s->kappa), s->N);
    nu_all_ctx gc = {s, fmax(a, 1e-300), 1};
    st = sqw_quad_vec(inner_nu_all, &gc, 1, 0, asinh(phiN / gc.a), epsrel,
                      INNER_EPSFLOOR, &g, nevals);
    out[0] += g;
  }
  return st;
}

int sqw_inner(const sqw_model *m, sqw_kernel k, double c, double *out,
              long *nevals) {
  sqw_speed s;
  sqw_speed_init(&s, c, m->cl2 - c * c, m->p.lambda, m->cl2);
  return sqw_inner_at(&s, k, SQW_INNER_EPSREL, out, nevals);
}

double sqw_inner_zeta1_exact(const sqw_speed *s) {
  if (s->grazing) return 0.25 * s->N2 * s->N2;
  return 0.5 * s->N2 * s->lambda2 - 0.25 * s->lambda2 * s->lambda2;
}
