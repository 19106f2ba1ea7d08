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
 * with N^2 - 1 = 2/c^2 exact.  On both sides of c_lambda the parts of the
 * nu11 and nu12 kernels that integrate in closed form (to zero, or to
 * -lambda^2 kappa/4 for nu11 below c_lambda) are subtracted analytically,
 * so B11 and B12, which vanish like 1/c^2 as c -> inf, keep full relative
 * accuracy at high T and for thin wells (lambda -> 1, c_lambda large).
 * Everything is algebraic (square roots and divisions): the inner
 * integrals are most of a table build.
 */
#include <math.h>

#include "internal.h"

#define INNER_EPSFLOOR 1e-15

int sqwi_kernel_cpow(sqwi_kernel k) { return k == SQWI_K_ZETA1 ? 5 : 7; }

double sqwi_kernel_prefactor(const sqw_model *m, sqwi_kernel k) {
  switch (k) {
  case SQWI_K_ZETA1: return 4.0 / 3.0;
  case SQWI_K_NU0: return 1.0 / 5.0;
  case SQWI_K_NU11: return 4.0 / 15.0;
  case SQWI_K_NU12: return m->K12;
  default: return 0;
  }
}

/* ------------------------------------------------------------------ */
/* Inner integrands in theta                                           */
/* ------------------------------------------------------------------ */

enum part { CORE_BELOW, CORE_ABOVE, GRAZING };

typedef struct inner_ctx {
  const sqwi_speed *s;
  sqwi_kernel k;
  enum part part;
} inner_ctx;

/* sin and cos of eps = asin(x) >= 0 for b = lambda sin(theta), from the
 * rewriting above: x = (b/lambda)(N^2-1) / (N [sqrt(N^2-y^2) + sqrt(1-y^2)])
 * with y = sin(theta).  Algebraic, like everything below: the inner
 * integrals are most of a table build, and a trigonometric call costs
 * several times a square root. */
static void eps_lambda(const sqwi_speed *s, double sn, double cs, double *se,
                       double *ce) {
  double x = sn * s->N2m1 / (s->N * (sqrt(s->N2m1 + cs * cs) + cs));
  *se = x;
  *ce = sqrt((1 - x) * (1 + x));
}

#define KBIT(k) (1u << (k))

/* psi = theta + x, x >= 0 small, from sin and cos of theta and of x: what
 * both core kernels need, each piece free of cancellation as x -> 0.
 *   s2p = sin(2 psi),
 *   d11 = sin(x) sin(2 theta + x) = sin^2 psi - sin^2 theta,
 *   s4t = sin(4 theta),  ds = sin(4 theta) - sin(4 psi) = -2 cos(4 theta + 2x) sin 2x. */
typedef struct psi_shift {
  double s2p, d11, s4t, ds;
} psi_shift;

static psi_shift shifted(double sn, double cs, double sx, double cx) {
  double s2t = 2 * sn * cs, c2t = (cs - sn) * (cs + sn); /* 2 theta */
  double s2x = 2 * sx * cx, c2x = 1 - 2 * sx * sx;       /* 2 x     */
  double s4t = 2 * s2t * c2t, c4t = (c2t - s2t) * (c2t + s2t);
  psi_shift p = {s2t * c2x + c2t * s2x, (s2t * cx + c2t * sx) * sx, s4t,
                 -2 * (c4t * c2x - s4t * s2x) * s2x};
  return p;
}

/* c < c_lambda: every b < lambda hits the core; b = lambda sin(theta).
 * Writes out[k] for each kernel k in mask; they share the angles.  Takes
 * sin and cos of theta (not theta) so that a caller can keep cos(theta)
 * accurate near theta = pi/2.
 *
 * Here psi = alpha + eps = theta + delta, delta = asin(b/N) - asin(b/(N lambda))
 * = asin(lambda y/N) - asin(y/N) with y = sin(theta), so that
 *   sin(delta) = y (lambda^2 - 1) / (lambda q + r),
 *   q = sqrt(N^2 - y^2),  r = sqrt(N^2 - b^2),
 * which vanishes with lambda^2 - 1 and has no cancellation.  As for c >
 * c_lambda, the hard-sphere-like parts are taken out: in nu11
 * (1 - 3 sin^2 psi) = (1 - 3 y^2) - 3 sin(delta) sin(2 theta + delta), the
 * first part integrating to -lambda^2 kappa / 4 in closed form
 * (core_below_closed); in nu12, chi1 jac = -lambda y cos^2 + D and
 * -sin(4 psi) = -sin(4 theta) + ds, and y^2 cos^2 sin(4 theta) integrates
 * to zero.  Without this, B11 and B12 of a thin well (lambda -> 1, c up to
 * c_lambda ~ 1/sqrt(lambda - 1)) lose log10(c^2) digits. */
static void core_below(const sqwi_speed *s, unsigned mask, double sn,
                       double cs, double out[SQWI_K_COUNT]) {
  double l = s->lambda;
  double b = l * sn, jac = l * cs;
  double Nb2 = s->kappa + s->lambda2 * cs * cs; /* N^2 - b^2 */
  if (mask & KBIT(SQWI_K_ZETA1)) out[SQWI_K_ZETA1] = b * Nb2 * jac;
  if (!(mask & ~KBIT(SQWI_K_ZETA1))) return;
  double lm1 = (l - 1) * (l + 1); /* lambda^2 - 1 with its digits */
  double r = sqrt(Nb2), q = sqrt(s->N2m1 + cs * cs);
  double sd = sn * lm1 / (l * q + r);                  /* sin(delta) */
  psi_shift ps = shifted(sn, cs, sd, sqrt((1 - sd) * (1 + sd)));
  if (mask & KBIT(SQWI_K_NU0)) out[SQWI_K_NU0] = b * ps.s2p * ps.s2p * jac;
  if (mask & KBIT(SQWI_K_NU11)) out[SQWI_K_NU11] = -3 * b * Nb2 * ps.d11 * jac;
  if (mask & KBIT(SQWI_K_NU12)) {
    /* chi1 jac = -(T1 + T2 + T3) (docs/physics.md s.3, times jac):
     * T1 = lambda y (kappa + lambda^2 cos^2), T2 + T3 = lambda y cos r
     * (lambda^2 - 1) / (q (lambda q + r)); all terms positive.  D = chi1
     * jac + lambda y cos^2, the part that does not integrate to zero. */
    double D = -(l * sn * s->kappa + l * sn * cs * cs * lm1 +
                 l * sn * cs * r * lm1 / (q * (l * q + r)));
    out[SQWI_K_NU12] = b * (D * (-ps.s4t + ps.ds) - l * sn * cs * cs * ps.ds);
  }
}

/* The closed-form part of B_k below c_lambda that core_below leaves out:
 * lambda^2 Int_0^(pi/2) y cos (kappa + lambda^2 cos^2)(1 - 3 y^2) dtheta. */
static double core_below_closed(const sqwi_speed *s, sqwi_kernel k) {
  return k == SQWI_K_NU11 && !s->grazing ? -0.25 * s->lambda2 * s->kappa : 0;
}

/* c > c_lambda: core hits for b < N; b = N sin(theta), alpha = theta. */
static void core_above(const sqwi_speed *s, unsigned mask, double sn,
                       double cs, double out[SQWI_K_COUNT]) {
  double N = s->N, N2 = s->N2;
  if (mask & KBIT(SQWI_K_ZETA1)) out[SQWI_K_ZETA1] = N2 * N2 * sn * cs * cs * cs;
  if (!(mask & ~KBIT(SQWI_K_ZETA1))) return;
  double r1 = sqrt(-s->kappa + N2 * cs * cs); /* sqrt(lambda^2 - b^2)  */
  double r0 = sqrt(s->lambda2 - sn * sn);     /* sqrt(lambda^2 - sin^2) */
  double se = sn * s->N2m1 / (N * r0 + r1);   /* sin(eps)               */
  psi_shift ps = shifted(sn, cs, se, sqrt(1 - se * se)); /* psi = theta + eps */
  if (mask & KBIT(SQWI_K_NU0)) out[SQWI_K_NU0] = N2 * sn * cs * ps.s2p * ps.s2p;
  if (mask & KBIT(SQWI_K_NU11))
    /* (1 - 3 sin^2 psi) = (1 - 3 sin^2 theta) - 3 d11; the first part
     * integrates to zero against sin cos^3. */
    out[SQWI_K_NU11] = -3 * N2 * N2 * sn * cs * cs * cs * ps.d11;
  if (mask & KBIT(SQWI_K_NU12)) {
    /* chi1 = -sin cos - sin cos^2 D, D = N^3/r1 - 1/r0 (-> 0 as N -> 1);
     * -sin(4 psi) = -sin(4 theta) + ds; the product sin cos * sin(4 theta)
     * integrates to zero against N^2 sin cos. */
    double Nm1 = s->N2m1 / (N + 1);
    double D = Nm1 * (N2 + N + 1) / r1 + s->N2m1 * sn * sn / ((r0 + r1) * r0 * r1);
    out[SQWI_K_NU12] = N2 * sn * cs * (-sn * cs * ps.ds - sn * cs * cs * D * (-ps.s4t + ps.ds));
  }
}

/* c > c_lambda, N < b < lambda: the well only; b = lambda sin(theta). */
static double grazing(const sqwi_speed *s, double sn, double cs) {
  double se, ce;
  eps_lambda(s, sn, cs, &se, &ce);
  double s2 = 2 * se * ce; /* sin(2 eps) */
  return s->lambda2 * sn * cs * s2 * s2;
}

static double inner_integrand(double th, void *p) {
  const inner_ctx *ic = p;
  double out[SQWI_K_COUNT], sn = sin(th), cs = cos(th);
  switch (ic->part) {
  case CORE_BELOW: core_below(ic->s, KBIT(ic->k), sn, cs, out); return out[ic->k];
  case CORE_ABOVE: core_above(ic->s, KBIT(ic->k), sn, cs, out); return out[ic->k];
  default: return grazing(ic->s, sn, cs);
  }
}

int sqwi_inner_at(const sqwi_speed *s, sqwi_kernel k, double epsrel,
                 double *out, long *nevals) {
  inner_ctx ic = {s, k, s->grazing ? CORE_ABOVE : CORE_BELOW};
  sqwi_quad_result r;
  int st = sqwi_quad(inner_integrand, &ic, 0, M_PI_2, 0, epsrel,
                    INNER_EPSFLOOR, &r);
  double total = r.value + core_below_closed(s, k);
  if (nevals) *nevals += r.nevals;
  if (st == SQW_OK && k == SQWI_K_NU0 && s->grazing) {
    double thN = atan2(s->N, sqrt(-s->kappa)); /* asin(N/lambda) */
    ic.part = GRAZING;
    st = sqwi_quad(inner_integrand, &ic, thN, M_PI_2, 0, epsrel,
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
  const sqwi_speed *s;
  double a;   /* width of the near-singularity; 0: plain theta */
  int graze;  /* the grazing band (nu0 only) */
} nu_all_ctx;

static void inner_nu_all(double v, void *p, double *out) {
  const nu_all_ctx *nc = p;
  const sqwi_speed *s = nc->s;
  double sn, cs, jac = 1;
  if (nc->a > 0) { /* v = t, phi = a sinh t; sinh and cosh from one expm1 */
    double E = expm1(v), r = 1 / (E + 1);
    double phi = nc->a * 0.5 * E * (E + 2) * r;
    sn = cos(phi);
    cs = sin(phi);
    jac = nc->a * (1 + 0.5 * E * E * r);
  } else { /* v = tan(theta/2): sin and cos are rational in v */
    double d = 1 / (1 + v * v);
    sn = 2 * v * d;
    cs = (1 - v) * (1 + v) * d;
    jac = 2 * d;
  }
  if (nc->graze) {
    out[0] = jac * grazing(s, sn, cs);
    return;
  }
  double k[SQWI_K_COUNT];
  unsigned mask = KBIT(SQWI_K_NU0) | KBIT(SQWI_K_NU11) | KBIT(SQWI_K_NU12);
  if (s->grazing) core_above(s, mask, sn, cs, k); else core_below(s, mask, sn, cs, k);
  out[0] = jac * k[SQWI_K_NU0];
  out[1] = jac * k[SQWI_K_NU11];
  out[2] = jac * k[SQWI_K_NU12];
}

#define PHI_SPLIT 0.5 /* the sinh map covers phi in [0, PHI_SPLIT] */
/* Panels each part starts with: one panel of 24 nodes meets 3e-14 almost
 * never, and knowing it saves the failed first try (measured over
 * lambda = 1.05, 1.5, 5: 3, 2, 1 need the fewest evaluations). */
#define P_CORE 3
#define P_SINH 2
#define P_GRAZE 1

int sqwi_inner_nu_all(const sqwi_speed *s, double epsrel, double out[3],
                     long *nevals) {
  double a = sqrt(fabs(s->kappa)) / (s->grazing ? s->N : s->lambda);
  nu_all_ctx nc = {s, 0, 0};
  int st;
  if (a < 0.1) {
    double part[3];
    st = sqwi_quad_vec(inner_nu_all, &nc, 3, 0, tan(0.5 * (M_PI_2 - PHI_SPLIT)), P_CORE, 0, epsrel,
                      INNER_EPSFLOOR, out, nevals);
    nc.a = fmax(a, 1e-300);
    if (st == SQW_OK)
      st = sqwi_quad_vec(inner_nu_all, &nc, 3, 0, asinh(PHI_SPLIT / nc.a), P_SINH, 0,
                        epsrel, INNER_EPSFLOOR, part, nevals);
    for (int k = 0; k < 3; k++) out[k] += part[k];
  } else {
    st = sqwi_quad_vec(inner_nu_all, &nc, 3, 0, 1, P_CORE, 0, epsrel, INNER_EPSFLOOR, out, nevals);
  }
  out[1] += core_below_closed(s, SQWI_K_NU11);
  if (st == SQW_OK && s->grazing) {
    /* N < b < lambda: phi from 0 to pi/2 - asin(N/lambda), by the same
     * map, whose width here is that of sqrt(N^2 - 1 + cos^2 theta) in
     * eps: sqrt(N^2 - 1), which goes to 0 as c -> inf.  Its share of B0
     * vanishes like 1/c^4 there: it needs epsrel of B0, not of itself. */
    double g, phiN = atan2(sqrt(-s->kappa), s->N);
    nu_all_ctx gc = {s, sqrt(s->N2m1), 1};
    st = sqwi_quad_vec(inner_nu_all, &gc, 1, 0, asinh(phiN / gc.a), P_GRAZE, epsrel * fabs(out[0]),
                      epsrel, INNER_EPSFLOOR, &g, nevals);
    out[0] += g;
  }
  return st;
}

int sqwi_inner(const sqw_model *m, sqwi_kernel k, double c, double *out,
              long *nevals) {
  sqwi_speed s;
  sqwi_speed_init(&s, c, m->cl2 - c * c, m->p.lambda, m->cl2);
  return sqwi_inner_at(&s, k, SQWI_INNER_EPSREL, out, nevals);
}

double sqwi_inner_zeta1_exact(const sqwi_speed *s) {
  if (s->grazing) return 0.25 * s->N2 * s->N2;
  return 0.5 * s->N2 * s->lambda2 - 0.25 * s->lambda2 * s->lambda2;
}
