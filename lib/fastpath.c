/* fastpath.c - the fast path: T-independent inner integrals tabulated once
 * per model, and the T-moments tabulated on top of them.
 *
 * Level 1, the inner b-integrals as functions of c (PHYSICS.md s.3: T
 * enters only through w(c)).  Tabulated (chebyshev.c) are
 *   f0 = B0(c),  f11 = c^2 B11(c),  f12 = c^2 B12(c),
 * bounded at both ends (B11, B12 grow like N^2 ~ 2/c^2 as c -> 0 and vanish
 * like 1/c^2 as c -> inf), on three pieces, each in a variable in which B
 * is analytic:
 *   0: c in [0, c_lambda]    c = c_lambda - x^2   (the kink at c_lambda
 *   1: c in [c_lambda, c1]   c = c_lambda + x^2    goes like x^3)
 *   2: c in [c1, inf)        c = c1 / sqrt(x), x in (0, 1]  (B is a
 *                            series in 1/c^2 = x/c1^2)
 * From these, one temperature costs one smooth 1D integral of all nine
 * moments (3 kernels x value, d/dT, d2/dT2) at once: adaptive
 * Gauss-Legendre 16 against 8 points, pieces 0 and 1 in x (smooth across
 * the kink), piece 2 in c (where the Gaussian has its width sqrt(T)).
 *
 * Level 2, the moments as functions of log10 T on [1e-3, 1e4], one series
 * per decade or less, each moment scaled by the power of T it grows with.
 * A temperature in that range then costs a few Clenshaw sums; outside it
 * the level-1 integral is used.  Everything is built in sqw_model_new, so
 * the model stays immutable and needs no locking. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"

#define B_TOL 5e-13
#define B_INNER_EPSREL 3e-14
#define B_MIN_NODES 16
#define B_MAX_NODES 48
#define M_TOL 1e-12
#define M_MIN_NODES 16
#define M_MAX_NODES 48
#define LOG_TMIN (-3.0)
#define LOG_TMAX 4.0
#define QUAD_EPSREL 1e-13
#define QUAD_EPSFLOOR 1e-15
#define NK 3 /* kernels nu0, nu11, nu12 */
#define NM 9 /* 3 derivative orders x 3 kernels, moment q = 3 j + k */

struct sqw_fast {
  double c1;
  sqw_chebtab B[3];   /* level 1, per piece, 3 functions */
  sqw_chebtab M;      /* level 2, 9 functions of log10 T */
  long build_evals;
};

/* Power of T that moment q = 3 j + k grows with: nu0 ~ T^4 at high T,
 * nu11, nu12 ~ T^3; each T-derivative takes one power off. */
static int moment_power(int q) { return (q % 3 == 0 ? 4 : 3) - q / 3; }

/* Tp[i] = T^i, i = 0..4, by multiplication. */
static void powers(double T, double Tp[5]) {
  Tp[0] = 1;
  for (int i = 1; i < 5; i++) Tp[i] = Tp[i - 1] * T;
}

/* ------------------------------------------------------------------ */
/* Level 1                                                             */
/* ------------------------------------------------------------------ */

/* c and c_lambda^2 - c^2 at piece variable x. */
static double piece_c(const sqw_model *m, double c1, int piece, double x,
                      double *cl2mc2) {
  double c;
  switch (piece) {
  case 0:
    c = m->cl - x * x;
    *cl2mc2 = x * x * (2 * m->cl - x * x);
    break;
  case 1:
    c = m->cl + x * x;
    *cl2mc2 = -x * x * (2 * m->cl + x * x);
    break;
  default:
    c = c1 / sqrt(x);
    *cl2mc2 = m->cl2 - c * c;
  }
  return c;
}

typedef struct b_sampler_ctx {
  const sqw_model *m;
  double c1;
  int piece;
  long nevals;
} b_sampler_ctx;

/* f0, f11, f12 at piece variable x by the inner integrals. */
static int b_sampler(double x, void *p, double *out) {
  b_sampler_ctx *bc = p;
  double cl2mc2, c = piece_c(bc->m, bc->c1, bc->piece, x, &cl2mc2);
  sqw_speed s;
  sqw_speed_init(&s, c, cl2mc2, bc->m->p.lambda, bc->m->cl2);
  int st = sqw_inner_nu_all(&s, B_INNER_EPSREL, out, &bc->nevals);
  out[1] *= c * c;
  out[2] *= c * c;
  return st;
}

/* ------------------------------------------------------------------ */
/* One temperature from level 1                                        */
/* ------------------------------------------------------------------ */

typedef struct moment_ctx {
  const sqw_model *m;
  const sqw_fast *f;
  int piece, nm, hint;
  double T;
  long nevals;
} moment_ctx;

/* The nm moment integrands at integration variable v. */
static void moment_integrands(moment_ctx *mc, double v, double *out) {
  const sqw_fast *f = mc->f;
  double cl2mc2, c, x, jac;
  if (mc->piece == 2) {
    c = v;
    x = f->c1 / c;
    x *= x;
    jac = 1;
  } else {
    x = v;
    c = piece_c(mc->m, f->c1, mc->piece, x, &cl2mc2);
    jac = 2 * x;
  }
  double c2 = c * c, T = mc->T;
  double w = exp(-c2 / (2 * T)) * jac;
  double fk[NK];
  if (!(w > 0) || !(c > 0) || sqw_chebtab_eval(&f->B[mc->piece], x, NK, fk, &mc->hint)) {
    for (int i = 0; i < mc->nm; i++) out[i] = 0;
    return;
  }
  double c7 = c2 * c2 * c2 * c;
  double base[NK] = {c7 * fk[0], c7 * fk[1] / c2, c7 * fk[2] / c2};
  double P[3];
  sqw_dT_factors(c2, T, P);
  for (int q = 0; q < mc->nm; q++) out[q] = w * base[q % 3] * P[q / 3];
}

static void moment_vec(double v, void *p, double *out) {
  moment_integrands(p, v, out);
}

/* Adds the integral of all moments over [a, b] of one piece to sum[]. */
static int vquad(moment_ctx *mc, double a, double b, double *sum) {
  double part[NM];
  long n = 0;
  int st = sqw_quad_vec(moment_vec, mc, mc->nm, a, b, QUAD_EPSREL,
                        QUAD_EPSFLOOR, part, &n);
  mc->nevals += n;
  for (int q = 0; q < mc->nm; q++) sum[q] += part[q];
  return st;
}

/* The nm = 3 (nderiv + 1) moments at T, by the level-1 integral. */
static int moments_direct(const sqw_model *m, const sqw_fast *f, double T,
                          int nm, double *sum, long *nevals) {
  moment_ctx mc = {m, f, 0, nm, -1, T, 0};
  for (int q = 0; q < NM; q++) sum[q] = 0;
  double cmax = sqrt(140 * T); /* the plain path's Gaussian tail cut */
  double x0_lo = cmax < m->cl ? sqrt(m->cl - cmax) : 0;
  int st = vquad(&mc, x0_lo, sqrt(m->cl), sum);
  if (st == SQW_OK && cmax > m->cl) {
    mc.piece = 1;
    mc.hint = -1;
    st = vquad(&mc, 0, sqrt(fmin(cmax, f->c1) - m->cl), sum);
  }
  if (st == SQW_OK && cmax > f->c1) {
    mc.piece = 2;
    mc.hint = -1;
    st = vquad(&mc, f->c1, cmax, sum);
  }
  if (nevals) *nevals += mc.nevals;
  return st;
}

/* ------------------------------------------------------------------ */
/* Level 2 and the build                                               */
/* ------------------------------------------------------------------ */

typedef struct m_sampler_ctx {
  const sqw_model *m;
  const sqw_fast *f;
  long nevals;
} m_sampler_ctx;

static int m_sampler(double logT, void *p, double *out) {
  m_sampler_ctx *mc = p;
  double T = pow(10, logT), Tp[5];
  int st = moments_direct(mc->m, mc->f, T, NM, out, &mc->nevals);
  powers(T, Tp);
  for (int q = 0; q < NM; q++) out[q] /= Tp[moment_power(q)];
  return st;
}

int sqw_fast_build(sqw_model *m, long *nevals) {
  sqw_fast *f = calloc(1, sizeof *f);
  if (!f) return SQW_ENOMEM;
  f->c1 = 2 * m->cl + 1;
  int st = SQW_OK;
  b_sampler_ctx bc = {m, f->c1, 0, 0};
  /* Every piece is least smooth at x = 0 (c = c_lambda for pieces 0 and
   * 1, c = inf for piece 2, where B has logarithmic terms): the pieces
   * start out graded geometrically towards it, so that the fitter does
   * not spend its samples discovering that. */
  double ends[3] = {sqrt(m->cl), sqrt(f->c1 - m->cl), 1.0};
  const int grading[3] = {6, 6, 11};
  for (int piece = 0; piece < 3 && st == SQW_OK; piece++) {
    double breaks[16];
    int nb = 0;
    breaks[nb++] = 0;
    for (int k = grading[piece]; k >= 0; k--) breaks[nb++] = ldexp(ends[piece], -k);
    bc.piece = piece;
    st = sqw_chebtab_build(&f->B[piece], NK, b_sampler, &bc, breaks, nb, B_TOL,
                           B_MIN_NODES, B_MAX_NODES);
  }
  m_sampler_ctx mc = {m, f, 0};
  if (st == SQW_OK) {
    double breaks[16];
    int nb = 0;
    for (double x = LOG_TMIN; x <= LOG_TMAX + 0.5; x += 1) breaks[nb++] = x;
    st = sqw_chebtab_build(&f->M, NM, m_sampler, &mc, breaks, nb, M_TOL,
                           M_MIN_NODES, M_MAX_NODES);
  }
  f->build_evals = bc.nevals + mc.nevals;
  if (nevals) *nevals += f->build_evals;
  if (st) {
    sqw_fast_free(f);
    return st;
  }
  m->fast = f;
  return SQW_OK;
}

void sqw_fast_free(sqw_fast *f) {
  if (!f) return;
  for (int i = 0; i < 3; i++) sqw_chebtab_free(&f->B[i]);
  sqw_chebtab_free(&f->M);
  free(f);
}

int sqw_fast_segments(const sqw_fast *f) {
  return f ? f->B[0].nseg + f->B[1].nseg + f->B[2].nseg : 0;
}

int sqw_fast_moment_segments(const sqw_fast *f) { return f ? f->M.nseg : 0; }

long sqw_fast_build_evals(const sqw_fast *f) { return f ? f->build_evals : 0; }

/* Moments q = 3 j + k into value, d1, d2 of the three kernels; orders
 * above nderiv were not computed and are NaN. */
static void unpack_moments(const double *v, int nderiv, sqw_fn3 out[3]) {
  for (int k = 0; k < NK; k++) {
    out[k].value = v[k];
    out[k].d1 = nderiv >= 1 ? v[3 + k] : NAN;
    out[k].d2 = nderiv >= 2 ? v[6 + k] : NAN;
  }
}

int sqw_outer_fast(const sqw_model *m, double T, int nderiv, sqw_fn3 out[3],
                   long *nevals) {
  const sqw_fast *f = m->fast;
  int nm = NK * (nderiv + 1);
  double v[NM] = {0};
  double logT = log10(T);
  int st;
  if (logT >= LOG_TMIN && logT <= LOG_TMAX &&
      sqw_chebtab_eval(&f->M, logT, nm, v, NULL) == SQW_OK) {
    double Tp[5];
    powers(T, Tp);
    for (int q = 0; q < nm; q++) v[q] *= Tp[moment_power(q)];
    if (nevals) *nevals += 1;
  } else if ((st = moments_direct(m, f, T, nm, v, nevals))) {
    return st;
  }
  unpack_moments(v, nderiv, out);
  return SQW_OK;
}

int sqw_outer_fast_direct(const sqw_model *m, double T, int nderiv,
                          sqw_fn3 out[3], long *nevals) {
  double v[NM];
  int st = moments_direct(m, m->fast, T, NK * (nderiv + 1), v, nevals);
  if (st) return st;
  unpack_moments(v, nderiv, out);
  return SQW_OK;
}
