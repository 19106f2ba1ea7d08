/* integrals.c - the reduced collision integrals (PHYSICS.md section 3).
 *
 * Each integral is  K Int_0^inf dc c^p w(c) B_k(c),  w = exp(-c^2/(2T)),
 * with an inner b-integral B_k(c) that does not depend on T.
 *
 * Inner integrals.  The b-ranges end in square-root singularities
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
 *
 * Outer integrals.  B_k(c) has a (c - c_lambda)^(3/2)-type kink at
 * c_lambda; the c-range is split there and c = c_lambda -+ u^2 makes each
 * side smooth in u.  The Gaussian tail beyond c^2 = 140 T is below 1e-20
 * of the integral for every moment used here and is dropped.
 * T-derivatives: d/dT w = c^2/(2T^2) w, d2/dT2 w = (c^4/(4T^4) - c^2/T^3) w.
 */
#include <math.h>

#include "internal.h"

/* Tolerances of the plain path.  Inner errors enter the outer integrand
 * as noise, so the inner target is tighter than the outer one. */
#define INNER_EPSREL 1e-13
#define INNER_EPSFLOOR 1e-15
#define OUTER_EPSREL 2e-12
#define OUTER_EPSFLOOR 1e-15
#define TAIL_X 70.0 /* cmax^2 = 2 TAIL_X T */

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
  return sqw_inner_at(&s, k, INNER_EPSREL, out, nevals);
}

double sqw_inner_zeta1_exact(const sqw_speed *s) {
  if (s->grazing) return 0.25 * s->N2 * s->N2;
  return 0.5 * s->N2 * s->lambda2 - 0.25 * s->lambda2 * s->lambda2;
}

/* ------------------------------------------------------------------ */
/* Direct kernels (spec formulas, for tests)                           */
/* ------------------------------------------------------------------ */

typedef struct direct_ctx {
  const sqw_speed *s;
  sqw_kernel k;
  double bmax;
  int grazing_band;
} direct_ctx;

static double direct_integrand(double th, void *p) {
  const direct_ctx *dc = p;
  const sqw_speed *s = dc->s;
  double scale = dc->grazing_band ? s->lambda : dc->bmax;
  double b = scale * sin(th), jac = scale * cos(th);
  if (dc->grazing_band) {
    double ch = sqw_chi0_grazing(s, b);
    return b * sin(ch) * sin(ch) * jac;
  }
  double chi = sqw_chi0_core(s, b), Nb2 = s->N2 - b * b;
  switch (dc->k) {
  case SQW_K_ZETA1: return b * Nb2 * jac;
  case SQW_K_NU0: return b * sin(chi) * sin(chi) * jac;
  case SQW_K_NU11: {
    double ch = cos(chi / 2);
    return b * Nb2 * (1 - 3 * ch * ch) * jac;
  }
  case SQW_K_NU12: return b * sqw_chi1(s, b) * sin(2 * chi) * jac;
  default: return 0;
  }
}

int sqw_inner_direct(const sqw_model *m, sqw_kernel k, double c,
                     double *out) {
  sqw_speed s;
  sqw_speed_init(&s, c, m->cl2 - c * c, m->p.lambda, m->cl2);
  direct_ctx dc = {&s, k, s.grazing ? s.N : s.lambda, 0};
  sqw_quad_result r;
  int st = sqw_quad(direct_integrand, &dc, 0, M_PI_2, 0, 1e-14, 1e-16, &r);
  double total = r.value;
  if (k == SQW_K_NU0 && s.grazing) {
    dc.grazing_band = 1;
    int st2 = sqw_quad(direct_integrand, &dc, asin(s.N / s.lambda), M_PI_2,
                       0, 1e-14, 1e-16, &r);
    total += r.value;
    if (st == SQW_OK) st = st2;
  }
  *out = total;
  return st;
}

/* ------------------------------------------------------------------ */
/* Outer integrals                                                     */
/* ------------------------------------------------------------------ */

/* c^p d^j/dT^j w(c) for j = 0, 1, 2. */
static double weight(double c, int p, int j, double T) {
  double c2 = c * c, P[3];
  sqw_dT_factors(c2, T, P);
  return pow(c, p) * exp(-c2 / (2 * T)) * P[j];
}

typedef struct outer_ctx {
  const sqw_model *m;
  sqw_kernel k;
  int p, j;
  double T;
  int side; /* 0: c = u, 1: c = cl - u^2, 2: c = cl + u^2 */
  int status;
  long nevals;
} outer_ctx;

static double outer_integrand(double u, void *p) {
  outer_ctx *oc = p;
  const sqw_model *m = oc->m;
  double c, cl2mc2, jac = 1;
  switch (oc->side) {
  case 1:
    c = m->cl - u * u;
    cl2mc2 = u * u * (2 * m->cl - u * u);
    jac = 2 * u;
    break;
  case 2:
    c = m->cl + u * u;
    cl2mc2 = -u * u * (2 * m->cl + u * u);
    jac = 2 * u;
    break;
  default:
    c = u;
    cl2mc2 = m->cl2 - c * c;
  }
  if (!(c > 1e-100) || jac == 0) return 0; /* integrand ~ c^3 there */
  double w = weight(c, oc->p, oc->j, oc->T);
  if (w == 0) return 0;
  sqw_speed s;
  sqw_speed_init(&s, c, cl2mc2, m->p.lambda, m->cl2);
  double B;
  int st = sqw_inner_at(&s, oc->k, INNER_EPSREL, &B, &oc->nevals);
  if (st != SQW_OK) {
    oc->status = st;
    return 0;
  }
  return w * B * jac;
}

/* One moment Int c^p d^j w/dT^j B_k dc over the split range. */
static int outer_moment(const sqw_model *m, sqw_kernel k, int j, double T,
                        double *out, long *nevals) {
  outer_ctx oc = {m, k, sqw_kernel_cpow(k), j, T, 0, SQW_OK, 0};
  double cmax = sqrt(2 * TAIL_X * T);
  sqw_quad_result r;
  double total = 0;
  int st;
  if (cmax <= m->cl) {
    oc.side = 0;
    st = sqw_quad(outer_integrand, &oc, 0, cmax, 0, OUTER_EPSREL,
                  OUTER_EPSFLOOR, &r);
    total = r.value;
  } else {
    /* Both sides together reach the tolerance: each gets half of it. */
    oc.side = 1;
    st = sqw_quad(outer_integrand, &oc, 0, sqrt(m->cl), 0, OUTER_EPSREL / 2,
                  OUTER_EPSFLOOR, &r);
    double below = r.value, below_abs = r.resabs;
    if (st == SQW_OK) {
      oc.side = 2;
      st = sqw_quad(outer_integrand, &oc, 0, sqrt(cmax - m->cl),
                    OUTER_EPSREL / 2 * fabs(below) + OUTER_EPSFLOOR * below_abs,
                    OUTER_EPSREL / 2, OUTER_EPSFLOOR, &r);
    }
    total = below + r.value;
  }
  if (nevals) *nevals += oc.nevals + r.nevals;
  if (st == SQW_OK) st = oc.status;
  *out = total;
  return st;
}

int sqw_outer_plain(const sqw_model *m, sqw_kernel k, double T, int nderiv,
                    sqw_fn3 *out, long *nevals) {
  double v[3] = {NAN, NAN, NAN};
  for (int j = 0; j <= nderiv && j < 3; j++) {
    int st = outer_moment(m, k, j, T, &v[j], nevals);
    if (st != SQW_OK) return st;
  }
  out->value = v[0];
  out->d1 = v[1];
  out->d2 = v[2];
  return SQW_OK;
}

/* ------------------------------------------------------------------ */
/* zeta1 in closed form                                                */
/* ------------------------------------------------------------------ */

/* Regularised incomplete gamma functions of integer order n >= 1,
 * P(n,x) + Q(n,x) = 1, each to full relative precision; ex = exp(-x). */
static double gamma_Q(int n, double x, double ex) {
  double term = 1, sum = 1;
  for (int k = 1; k < n; k++) {
    term *= x / k;
    sum += term;
  }
  return ex * sum;
}

static double gamma_P(int n, double x, double ex) {
  if (x >= n) return 1 - gamma_Q(n, x, ex);
  /* P = e^-x x^n/n! (1 + x/(n+1) + x^2/((n+1)(n+2)) + ...), no cancellation */
  double lead = ex;
  for (int k = 1; k <= n; k++) lead *= x / k;
  double term = 1, sum = 1;
  for (int k = n + 1; k < n + 200 && term > 1e-18 * sum; k++) {
    term *= x / k;
    sum += term;
  }
  return lead * sum;
}

/* Int_0^cl and Int_cl^inf of c^j exp(-c^2/(2T)) dc, j odd.  With
 * n = (j+1)/2 and x = cl^2/(2T): (2T)^n/2 (n-1)! {P, Q}(n, x). */
static void gauss_moment(int j, double T, double x, double ex, double *below,
                         double *above) {
  int n = (j + 1) / 2;
  double scale = 0.5;
  for (int k = 1; k <= n; k++) scale *= 2 * T;
  for (int k = 2; k < n; k++) scale *= k;
  *below = scale * gamma_P(n, x, ex);
  *above = scale * gamma_Q(n, x, ex);
}

/* c^5 Z(c) = a5 c^5 + a3 c^3 + a1 c on each side of c_lambda, Z the
 * elementary b-integral:  below: lambda^2 N^2/2 - lambda^4/4,
 * above: N^4/4, N^2 = 1 + 2/c^2. */
static double zeta1_moment(const sqw_model *m, int extra, double T, double x,
                           double ex) {
  double l2 = m->lambda2;
  double lo_coef[3] = {0, l2, l2 * (2 - l2) / 4}; /* c^1, c^3, c^5 */
  double hi_coef[3] = {1, 1, 0.25};
  double total = 0;
  for (int i = 0; i < 3; i++) {
    double below, above;
    gauss_moment(2 * i + 1 + extra, T, x, ex, &below, &above);
    total += lo_coef[i] * below + hi_coef[i] * above;
  }
  return total;
}

void sqw_zeta1_closed(const sqw_model *m, double T, sqw_fn3 *out) {
  double T2 = T * T, T3 = T2 * T, T4 = T2 * T2;
  double x = m->cl2 / (2 * T), ex = exp(-x);
  double M0 = zeta1_moment(m, 0, T, x, ex), M2 = zeta1_moment(m, 2, T, x, ex);
  double M4 = zeta1_moment(m, 4, T, x, ex);
  double K = 4.0 / 3.0;
  out->value = K * M0;
  out->d1 = K * M2 / (2 * T2);
  out->d2 = K * (M4 / (4 * T4) - M2 / T3);
}
