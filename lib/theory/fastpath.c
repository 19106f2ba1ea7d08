/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fastpath.c - the numbers of the fast path for one lambda (owned and
 * shared by tables.c): T-independent inner integrals tabulated once, and
 * the T-moments tabulated on top of them.
 *
 * Level 1, the inner b-integrals as functions of c (docs/physics.md s.3: T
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
 * moments (3 kernels x value, d/dT, d2/dT2) at once.  Two ways:
 *  - adaptive Gauss-Legendre 16 against 8 points, pieces 0 and 1 in x
 *    (smooth across the kink), piece 2 in c ("direct": the oracle, and
 *    the fallback outside level 2);
 *  - the trapezoidal rule on one fixed grid for every T (sampling level
 *    2), in variables v that make each side of the kink an integrand
 *    analytic in the strip |Im v| < pi/4 and decaying exponentially at
 *    both ends, so that the rule converges like exp(-2 pi d/h):
 *      c < c_lambda:  c = c_lambda (1 - exp(-e^v))
 *      c > c_lambda:  c = c_lambda (1 + exp(v - e^-v))
 *    At the small-c and large-c ends c ~ e^v, where the Gaussian
 *    c^p exp(-c^2/2T) has the same shape at every T, only shifted; at
 *    c_lambda the approach is doubly exponential.  The values of the
 *    level-1 series at the nodes are computed once; a temperature then
 *    costs one exponential per node that matters.
 *
 * Level 2, the moments as functions of log10 T over the whole accepted
 * range [SQW_T_MIN, SQW_T_MAX], one series per half decade or less (short
 * series: a temperature costs their length in multiply-adds), each
 * moment scaled by the power of T it grows with.  A temperature then
 * costs a few Clenshaw sums, and only the derivative orders asked for.
 * Everything is built before the tables are returned, so they stay
 * immutable and need no locking. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"

#define B_TOL 5e-13
#define B_INNER_EPSREL 3e-14
#define B_MIN_NODES 16 /* first try; later ones start from the neighbour */
#define B_MAX_NODES 64
#define M_TOL 1e-12
#define M_MIN_NODES 16
#define M_MAX_NODES 48
#define LOG_TMIN (-8.0) /* log10 SQW_T_MIN */
#define LOG_TMAX 12.0   /* log10 SQW_T_MAX */
#define LOG_STEP 0.5    /* initial level-2 intervals in log10 T */
#define QUAD_EPSREL 1e-13
#define QUAD_EPSFLOOR 1e-15
#define GRID_H 0.1     /* trapezoid step in v: error ~ exp(-2 pi 0.6/h) */
#define GRID_V_EDGE 3.9 /* e^v e^(-e^v) < 1e-18 beyond: the kink side */
#define NK 3 /* kernels nu0, nu11, nu12 */
#define NM 9 /* 3 derivative orders x 3 kernels, moment q = 3 j + k */

struct sqwi_fast {
  double lambda, cl, cl2, c1; /* c_lambda^2, c_lambda, end of piece 1 */
  sqwi_chebtab B[3];   /* level 1, per piece, 3 functions */
  sqwi_chebtab M;      /* level 2, 9 functions of log10 T */
  long build_evals;
};

/* Power of T that moment q = 3 j + k is scaled by: nu0 ~ T^4 at high T
 * (nu11, nu12 ~ T^3, one power less, which their series absorb), each
 * T-derivative one power less.  One power per derivative order for all
 * three kernels, so that a model can add their series into one (nu*). */
static int moment_power(int q) { return 4 - q / 3; }

/* Tp[i] = T^i, i = 0..4, by multiplication. */
static void powers(double T, double Tp[5]) {
  Tp[0] = 1;
  for (int i = 1; i < 5; i++) Tp[i] = Tp[i - 1] * T;
}

/* ------------------------------------------------------------------ */
/* Level 1                                                             */
/* ------------------------------------------------------------------ */

/* c and c_lambda^2 - c^2 at piece variable x. */
static double piece_c(const sqwi_fast *f, int piece, double x,
                      double *cl2mc2) {
  double c;
  switch (piece) {
  case 0:
  case 1:
    c = sqwi_c_near_cl(f->cl, piece == 0 ? -1 : 1, x, cl2mc2);
    break;
  default:
    c = f->c1 / sqrt(x);
    *cl2mc2 = f->cl2 - c * c;
  }
  return c;
}

typedef struct b_sampler_ctx {
  const sqwi_fast *f;
  int piece;
  long nevals;
} b_sampler_ctx;

/* f0, f11, f12 at piece variable x by the inner integrals. */
static int b_sampler(double x, void *p, double *out) {
  b_sampler_ctx *bc = p;
  double cl2mc2, c = piece_c(bc->f, bc->piece, x, &cl2mc2);
  sqwi_speed s;
  sqwi_speed_init(&s, c, cl2mc2, bc->f->lambda, bc->f->cl2);
  int st = sqwi_inner_nu_all(&s, B_INNER_EPSREL, out, &bc->nevals);
  out[1] *= c * c;
  out[2] *= c * c;
  return st;
}

/* ------------------------------------------------------------------ */
/* One temperature from level 1                                        */
/* ------------------------------------------------------------------ */

typedef struct moment_ctx {
  const sqwi_fast *f;
  int piece, nm, hint;
  double T;
  long nevals;
  int in_c; /* integration variable c (piece 0 below c_lambda/2, piece 2) */
} moment_ctx;

/* The nm moment integrands at integration variable v. */
static void moment_integrands(moment_ctx *mc, double v, double *out) {
  const sqwi_fast *f = mc->f;
  double cl2mc2, c, x, jac;
  if (mc->in_c) { /* x from c: c from x would lose digits as c -> 0 */
    c = v;
    x = mc->piece == 2 ? (f->c1 / c) * (f->c1 / c) : sqrt(f->cl - c);
    jac = 1;
  } else {
    x = v;
    c = piece_c(f, mc->piece, x, &cl2mc2);
    jac = 2 * x;
  }
  double c2 = c * c, T = mc->T;
  double w = exp(-c2 / (2 * T)) * jac;
  double fk[NK];
  if (!(w > 0) || !(c > 0) || sqwi_chebtab_eval(&f->B[mc->piece], x, NK, fk, &mc->hint)) {
    for (int i = 0; i < mc->nm; i++) out[i] = 0;
    return;
  }
  double c7 = c2 * c2 * c2 * c;
  double base[NK] = {c7 * fk[0], c7 * fk[1] / c2, c7 * fk[2] / c2};
  double P[3];
  sqwi_dT_factors(c2, T, P);
  for (int q = 0; q < mc->nm; q++) out[q] = w * base[q % 3] * P[q / 3];
}

static void moment_vec(double v, void *p, double *out) {
  moment_integrands(p, v, out);
}

/* Adds the integral of all moments over [a, b] of one piece to sum[]. */
static int vquad(moment_ctx *mc, double a, double b, double *sum) {
  double part[NM];
  long n = 0;
  int st = sqwi_quad_vec(moment_vec, mc, mc->nm, a, b, 1, 0, QUAD_EPSREL,
                        QUAD_EPSFLOOR, part, &n);
  mc->nevals += n;
  for (int q = 0; q < mc->nm; q++) sum[q] += part[q];
  return st;
}

/* The nm = 3 (nderiv + 1) moments at T, by the level-1 integral. */
static int moments_direct(const sqwi_fast *f, double T, int nm, double *sum,
                          long *nevals) {
  moment_ctx mc = {f, 0, nm, -1, T, 0, 1};
  for (int q = 0; q < NM; q++) sum[q] = 0;
  double cmax = sqrt(SQWI_TAIL_C2 * T); /* the plain path's tail cut */
  double chalf = 0.5 * f->cl;   /* piece 0 in c below, in x above */
  int st = vquad(&mc, 0, fmin(cmax, chalf), sum);
  if (st == SQW_OK && cmax > chalf) {
    mc.in_c = 0;
    double x0_lo = cmax < f->cl ? sqrt(f->cl - cmax) : 0;
    st = vquad(&mc, x0_lo, sqrt(f->cl - chalf), sum);
  }
  if (st == SQW_OK && cmax > f->cl) {
    mc.piece = 1;
    mc.hint = -1;
    st = vquad(&mc, 0, sqrt(fmin(cmax, f->c1) - f->cl), sum);
  }
  if (st == SQW_OK && cmax > f->c1) {
    mc.piece = 2;
    mc.hint = -1;
    mc.in_c = 1;
    st = vquad(&mc, f->c1, cmax, sum);
  }
  if (nevals) *nevals += mc.nevals;
  return st;
}

/* ------------------------------------------------------------------ */
/* One temperature from the fixed grid                                  */
/* ------------------------------------------------------------------ */

/* Both sides of c_lambda in one list, increasing in c. */
typedef struct grid {
  int n;
  double *c2;   /* c^2 at node i                                       */
  double *base; /* NK per node: h dc/dv (c^7 f0, c^5 f11, c^5 f12)     */
} grid;

/* Node at v on side 0 (c < c_lambda) or 1 (c > c_lambda). */
static int grid_node(const sqwi_fast *f, int side, double v, int *hint,
                     double *c2, double base[NK]) {
  double c, jac, x;
  int piece;
  if (side == 0) {
    double E = exp(v);
    c = -f->cl * expm1(-E);
    jac = f->cl * E * exp(-E);
    x = sqrt(f->cl) * exp(-0.5 * E); /* c_lambda - c = x^2, kept exact */
    piece = 0;
  } else {
    double em = exp(-v), s = f->cl * exp(v - em); /* s = c - c_lambda */
    c = f->cl + s;
    jac = s * (1 + em);
    if (s <= f->c1 - f->cl) {
      piece = 1;
      x = sqrt(s);
    } else {
      piece = 2;
      x = (f->c1 / c) * (f->c1 / c);
    }
  }
  double fk[NK];
  int st = sqwi_chebtab_eval(&f->B[piece], x, NK, fk, &hint[piece]);
  double cc = c * c, c5 = cc * cc * c, hj = GRID_H * jac;
  *c2 = cc;
  base[0] = hj * c5 * cc * fk[0];
  base[1] = hj * c5 * fk[1];
  base[2] = hj * c5 * fk[2];
  return st;
}

/* Nodes from where the smallest T's Gaussian starts to matter, c = 1e-3
 * sqrt(T_MIN), to where the largest T's ends, c^2 = 140 T_MAX. */
static int grid_build(const sqwi_fast *f, grid *g) {
  double vlo[2] = {log(1e-3 * sqrt(SQW_T_MIN) / f->cl) - 1, -GRID_V_EDGE};
  double vhi[2] = {GRID_V_EDGE, log(sqrt(SQWI_TAIL_C2 * SQW_T_MAX) / f->cl) + 1};
  int n[2], hint[3] = {-1, -1, -1};
  for (int side = 0; side < 2; side++) n[side] = (int)ceil((vhi[side] - vlo[side]) / GRID_H) + 1;
  g->n = n[0] + n[1];
  g->c2 = malloc((size_t)g->n * sizeof *g->c2);
  g->base = malloc((size_t)g->n * NK * sizeof *g->base);
  if (!g->c2 || !g->base) return SQW_ENOMEM;
  int i = 0, st = SQW_OK;
  for (int side = 0; side < 2; side++)
    for (int k = 0; k < n[side] && st == SQW_OK; k++, i++)
      st = grid_node(f, side, vlo[side] + k * GRID_H, hint, &g->c2[i], &g->base[NK * i]);
  return st;
}

static void grid_free(grid *g) {
  free(g->c2);
  free(g->base);
}

/* All NM moments at T by the trapezoidal rule on the grid. */
static void grid_moments(const grid *g, double T, double *out) {
  double lo = 1e-6 * T, hi = SQWI_TAIL_C2 * T; /* the c^2 that matter at T */
  int a = 0, b = g->n;
  while (a < b) { /* first node with c^2 >= lo */
    int mid = (a + b) / 2;
    if (g->c2[mid] < lo) a = mid + 1; else b = mid;
  }
  for (int q = 0; q < NM; q++) out[q] = 0;
  double iT = 1 / T, iT2 = iT * iT;
  for (int i = a; i < g->n && g->c2[i] <= hi; i++) {
    double c2 = g->c2[i], w = exp(-0.5 * c2 * iT);
    double P1 = 0.5 * c2 * iT2, P2 = P1 * P1 - c2 * iT2 * iT;
    const double *bs = g->base + NK * i;
    for (int k = 0; k < NK; k++) {
      double bw = bs[k] * w;
      out[k] += bw;
      out[3 + k] += bw * P1;
      out[6 + k] += bw * P2;
    }
  }
}

/* ------------------------------------------------------------------ */
/* Level 2 and the build                                               */
/* ------------------------------------------------------------------ */

static int m_sampler(double logT, void *p, double *out) {
  const grid *g = p;
  double T = pow(10, logT), Tp[5];
  grid_moments(g, T, out);
  powers(T, Tp);
  for (int q = 0; q < NM; q++) out[q] /= Tp[moment_power(q)];
  return SQW_OK;
}

int sqwi_fast_build(double lambda, sqwi_fast **out, long *nevals) {
  sqwi_fast *f = calloc(1, sizeof *f);
  if (!f) return SQW_ENOMEM;
  f->lambda = lambda;
  f->cl2 = sqwi_cl2(lambda);
  f->cl = sqrt(f->cl2);
  f->c1 = 2 * f->cl + 1;
  int st = SQW_OK;
  b_sampler_ctx bc = {f, 0, 0};
  /* Every piece is least smooth at x = 0 (c = c_lambda for pieces 0 and
   * 1, c = inf for piece 2, where B has logarithmic terms): the pieces
   * start out graded geometrically towards it (by factors of 8: fewer
   * samples than 2 or 4 for the same accuracy, now that each interval
   * gets the node count it needs), so that the fitter does not spend its
   * samples discovering that.  These choices and B_MIN_NODES were
   * measured: samples per build summed over lambda = 1.0001 ... 100
   * went from 5551 to 4935 (368 to 262 at lambda = 1.5). */
  double ends[3] = {sqrt(f->cl), sqrt(f->c1 - f->cl), 1.0};
  const int grading[3] = {2, 2, 4};
  for (int piece = 0; piece < 3 && st == SQW_OK; piece++) {
    double breaks[16];
    int nb = 0;
    breaks[nb++] = 0;
    for (int k = grading[piece]; k >= 0; k--) {
      /* the last, widest interval of pieces 0 and 1 nearly always needed
       * one bisection, its first samples wasted: split it from the start */
      if (k == 0 && piece < 2) breaks[nb++] = 0.4 * ends[piece];
      breaks[nb++] = ldexp(ends[piece], -3 * k);
    }
    bc.piece = piece;
    st = sqwi_chebtab_build(&f->B[piece], NK, b_sampler, &bc, breaks, nb, B_TOL,
                           B_MIN_NODES, B_MAX_NODES);
  }
  grid g = {0, NULL, NULL};
  if (st == SQW_OK) st = grid_build(f, &g);
  if (st == SQW_OK) {
    double breaks[64];
    int nb = 0;
    for (int i = 0; LOG_TMIN + i * LOG_STEP <= LOG_TMAX; i++) breaks[nb++] = LOG_TMIN + i * LOG_STEP;
    st = sqwi_chebtab_build(&f->M, NM, m_sampler, &g, breaks, nb, M_TOL,
                           M_MIN_NODES, M_MAX_NODES);
  }
  grid_free(&g);
  f->build_evals = bc.nevals;
  if (nevals) *nevals += f->build_evals;
  if (st) {
    sqwi_fast_free(f);
    return st;
  }
  *out = f;
  return SQW_OK;
}

void sqwi_fast_free(sqwi_fast *f) {
  if (!f) return;
  for (int i = 0; i < 3; i++) sqwi_chebtab_free(&f->B[i]);
  sqwi_chebtab_free(&f->M);
  free(f);
}

int sqwi_fast_segments(const sqwi_fast *f) {
  return f ? f->B[0].nseg + f->B[1].nseg + f->B[2].nseg : 0;
}

int sqwi_fast_moment_segments(const sqwi_fast *f) { return f ? f->M.nseg : 0; }

long sqwi_fast_build_evals(const sqwi_fast *f) { return f ? f->build_evals : 0; }

/* Moments q = 3 j + k into value, d1, d2 of the three kernels; orders
 * above nderiv were not computed and are NaN. */
static void unpack_moments(const double *v, int nderiv, sqw_fn3 out[3]) {
  for (int k = 0; k < NK; k++) {
    out[k].value = v[k];
    out[k].d1 = nderiv >= 1 ? v[3 + k] : NAN;
    out[k].d2 = nderiv >= 2 ? v[6 + k] : NAN;
  }
}

/* The level-2 interval of log10 T, or -1 outside [T_MIN, T_MAX]. */
static int interval_of(const sqwi_chebtab *t, double logT) {
  if (!(logT >= LOG_TMIN && logT <= LOG_TMAX)) return -1;
  int i = (int)((logT - LOG_TMIN) / LOG_STEP);
  return i < t->nint ? i : t->nint - 1; /* T = T_MAX ends the last one */
}

int sqwi_outer_fast(const sqw_model *m, double T, int nderiv, sqw_fn3 out[3],
                   long *nevals) {
  const sqwi_fast *f = m->fast;
  int nm = NK * (nderiv + 1);
  double v[NM] = {0};
  double logT = log10(T);
  int st, i = interval_of(&f->M, logT);
  if (i >= 0 && sqwi_chebtab_eval_in(&f->M, i, logT, nm, v) == SQW_OK) {
    double Tp[5];
    powers(T, Tp);
    for (int q = 0; q < nm; q++) v[q] *= Tp[moment_power(q)];
    if (nevals) *nevals += 1;
  } else if ((st = moments_direct(f, T, nm, v, nevals))) {
    return st;
  }
  unpack_moments(v, nderiv, out);
  return SQW_OK;
}

int sqwi_outer_fast_direct(const sqw_model *m, double T, int nderiv,
                          sqw_fn3 out[3], long *nevals) {
  double v[NM];
  int st = moments_direct(m->fast, T, NK * (nderiv + 1), v, nevals);
  if (st) return st;
  unpack_moments(v, nderiv, out);
  return SQW_OK;
}

int sqwi_fast_nu_series(const sqwi_fast *f, const double w[3], sqwi_chebtab *out) {
  const sqwi_chebtab *M = &f->M;
  memset(out, 0, sizeof *out);
  size_t ncoef = 0;
  for (int k = 0; k < M->nseg; k++) ncoef += (size_t)M->segs[k].len * 2;
  out->segs = malloc((size_t)M->nseg * sizeof *out->segs);
  out->coef = malloc(ncoef * sizeof *out->coef);
  out->start = malloc((size_t)M->nint * sizeof *out->start);
  if (!out->segs || !out->coef || !out->start) {
    sqwi_chebtab_free(out);
    return SQW_ENOMEM;
  }
  out->nfunc = 2;
  out->nseg = M->nseg;
  out->nint = M->nint;
  memcpy(out->start, M->start, (size_t)M->nint * sizeof *out->start);
  size_t at = 0;
  for (int k = 0; k < M->nseg; k++) {
    const sqwi_cheb_seg *s = &M->segs[k];
    const double *c = M->coef + s->offset;
    out->segs[k] = *s;
    out->segs[k].offset = at;
    for (int j = 0; j < s->len; j++, at += 2)
      for (int d = 0; d < 2; d++) /* value and d/dT: moments 3 d + kernel */
        out->coef[at + d] = w[0] * c[(size_t)j * NM + 3 * d] + w[1] * c[(size_t)j * NM + 3 * d + 1] +
                            w[2] * c[(size_t)j * NM + 3 * d + 2];
  }
  return SQW_OK;
}

int sqwi_fast_nu(const sqwi_chebtab *nu, double T, sqw_fn3 *out) {
  double logT = log10(T), v[2];
  int i = interval_of(nu, logT);
  if (i < 0 || sqwi_chebtab_eval_in(nu, i, logT, 2, v)) return SQW_EINVAL;
  double T3 = T * T * T;
  out->value = v[0] * T3 * T;
  out->d1 = v[1] * T3;
  out->d2 = NAN;
  return SQW_OK;
}
