/* SPDX-License-Identifier: GPL-3.0-or-later */
/* internal.h - shared declarations of libsqwell; not installed. */
#ifndef SQW_INTERNAL_H
#define SQW_INTERNAL_H

#include <stdatomic.h>

#include "sqwell.h"

/* The theory's packing fractions: phi < SQWI_PHI_MAX (sqw_params_check;
 * the md engine's own bound is wider, and its default T0 needs this one). */
#define SQWI_PHI_MAX 0.5

/* fastpath.c: the numbers of the collision tables of one lambda (opaque
 * here); tables.c: their shared, reference-counted owner (sqwell.h). */
typedef struct sqwi_fast sqwi_fast;

/* folds.c: the shape of the flow curve, computed once per model on first
 * use (sqwi_landscape_get) and kept in the model. */
typedef struct sqwi_landscape {
  int status;       /* SQW_OK, or why the analysis failed (nothing else set) */
  double T_lb;      /* largest T with nu = zeta; NaN if none >= SQW_T_MIN */
  double T_nu0;     /* largest T < T_lb with nu = 0; NaN if none          */
  double T_bottom;  /* T_lb, or SQW_T_MIN without one                      */
  double G_bottom;  /* gammadot at T_bottom: +inf at T_lb                  */
  double G_top;     /* gammadot(SQW_T_MAX)                                */
  size_t nfolds;
  sqw_fold *folds;  /* hottest first, kinds alternating from a minimum;
                       in the same allocation (one free() frees all)   */
} sqwi_landscape;

/* The model: parameters plus constants derived from them.  Written once in
 * sqw_model_new(), read-only afterwards. */
struct sqw_model {
  sqw_params p;
  double delta;   /* 1 - e                                      */
  double lambda2; /* lambda^2                                   */
  double cl2;     /* c_lambda^2 = 2/(lambda^2 - 1)              */
  double cl;      /* c_lambda, edge of the grazing region in c   */
  double nstar;   /* n* = 6 phi/pi                              */
  double Pn;      /* n* sqrt(pi)                                */
  double K12;     /* prefactor of nu12: 2/5 printed, 1/5 derived */
  double chi;     /* Enskog contact value chi(phi); 1 when dilute */
  double zfac;    /* zeta's factor of delta: 1, or (1 + e)/2 with the
                     hard core exact in e (1 - e^2 = 2 delta zfac)   */
  double hs2;     /* nu's hard-sphere term exact in e: -delta^2/4 (0
                     at first order), times omega_HC               */
  const sqwi_fast *fast; /* the tables' numbers; NULL: plain path  */
  sqw_tables *tables;   /* the reference that keeps them alive     */
  struct sqwi_chebtab *nu; /* fast path: this model's series of nu*  */
  /* A cache, not part of the value: set once by sqwi_landscape_get. */
  _Atomic(sqwi_landscape *) land;
};

/* The Carnahan-Starling contact value of the pair correlation of hard
 * spheres, chi = (1 - phi/2)/(1 - phi)^3 (docs/physics.md section 12). */
static inline double sqwi_chi_cs(double phi) {
  double q = 1 - phi;
  return (1 - phi / 2) / (q * q * q);
}

/* c_lambda^2 = 2/(lambda^2 - 1), with lambda^2 - 1 factored so that it
 * keeps its digits as lambda -> 1; shared by models and tables. */
static inline double sqwi_cl2(double lambda) {
  return 2.0 / ((lambda - 1) * (lambda + 1));
}
/* SQW_OK if lambda^2 - 1 and c_lambda^2 are positive and finite, else
 * SQW_EINVAL naming lambda (tables.c). */
int sqwi_check_lambda(sqw_error *err, double lambda);
/* model.c: a model for p (checked) with no tables yet: the plain path. */
int sqwi_model_alloc(const sqw_params *p, sqw_model **out, sqw_error *err);
/* model.c: SQW_OK for a dilute model; SQW_EINVAL naming density for an
 * Enskog one, whose steady states the flow-curve function fn (its name,
 * for the message) does not give (docs/physics.md section 12). */
int sqwi_check_dilute(sqw_error *err, const sqw_model *m, const char *fn);

/* errors.c */
/* Fills err (if any) with status and a printf-style message; returns
 * status.  The failure names no parameter (param "", value NAN). */
int sqwi_fail(sqw_error *err, int status, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
/* The same for a failure about parameter `param` (element `index`, -1 for
 * none) of value `value` (NAN: not a number); the accepted interval, if
 * any, is set with sqwi_fail_range. */
int sqwi_fail_param(sqw_error *err, int status, const char *param,
                   long long index, double value, const char *fmt, ...)
    __attribute__((format(printf, 6, 7)));
/* The ends of an interval: SQWI_CLOSED (x may equal it) or SQWI_OPEN. */
enum { SQWI_OPEN = 0, SQWI_CLOSED = 1 };
/* Sets err's accepted interval (after sqwi_fail_param); returns status. */
int sqwi_fail_range(sqw_error *err, int status, double lo, int lo_closed, double hi,
                   int hi_closed);
/* SQW_OK if x is finite and inside [lo or (lo, hi] or hi, each end
 * SQWI_CLOSED or SQWI_OPEN), else SQW_EINVAL with a message naming `name`.
 * Pass +-INFINITY for an unbounded side. */
int sqwi_check_range(sqw_error *err, const char *name, double x, double lo,
                    int lo_closed, double hi, int hi_closed);
/* The same for the element x = name[index] of an array argument: the
 * message says "name[index] = x", err->param is name, err->index index. */
int sqwi_check_range_at(sqw_error *err, const char *name, long long index, double x, double lo,
                        int lo_closed, double hi, int hi_closed);
int sqwi_check_ptr(sqw_error *err, const char *name, const void *p);
/* SQW_OK if the SQW_RESERVED entries r of struct `name` are all zero. */
int sqwi_check_reserved(sqw_error *err, const char *name, const double *r);
/* The same for a tail of n entries (a struct whose new fields took some). */
int sqwi_check_reserved_n(sqw_error *err, const char *name, const double *r, int n);
/* series.c: SQW_OK if x is a series of at least `least` samples, each
 * finite with |x[i]| <= SQW_SERIES_X_MAX (so that sums of squares stay
 * finite); else SQW_EINVAL naming n or x[i] with the accepted range. */
int sqwi_check_series(const double *x, size_t n, size_t least, sqw_error *err);
/* SQW_ENOCONV unless every value is finite. */
int sqwi_check_finite(sqw_error *err, const char *what, const double *v,
                     size_t n);

/* quadrature.c: adaptive Gauss-Kronrod (GSL's 21-point rule) bisection.
 * Unlike gsl_integration_qag it never calls gsl_error: failure is a
 * status.  Stops when err <= max(epsabs, epsrel*|I|, epsfloor*Int|f|).
 * epsfloor is raised to 64 DBL_EPSILON, the rule's own roundoff floor.
 * Uses no heap.  Returns SQW_OK or SQW_ENOCONV. */
typedef double (*sqwi_integrand)(double x, void *ctx);
typedef struct sqwi_quad_result {
  double value, abserr, resabs;
  long nevals;
} sqwi_quad_result;
int sqwi_quad(sqwi_integrand f, void *ctx, double a, double b, double epsabs,
             double epsrel, double epsfloor, sqwi_quad_result *r);

/* Several integrands at the same nodes: adaptive Gauss-Legendre (16
 * points, error from 8) on `panels` equal panels to start with (where the
 * caller knows one is too few, the first split is known), bisecting the
 * panel worst for any component until every component meets
 * max(epsabs, epsrel |I|, epsfloor Int|f|).  For smooth (analytic)
 * integrands; out[n] is written even on failure. */
#define SQWI_QVEC_MAX 9
typedef void (*sqwi_vintegrand)(double x, void *ctx, double *out);
int sqwi_quad_vec(sqwi_vintegrand f, void *ctx, int n, double a, double b,
                 int panels, double epsabs, double epsrel, double epsfloor,
                 double *out, long *nevals);

/* roots.c: Brent-Dekker on a bracket [a, b] with f(a) f(b) <= 0 given.
 * f writes a non-OK status through its last argument to stop the search.
 * Converges to |dx| <= xtol_rel |x| + 2 eps |x|. */
typedef double (*sqwi_scalar_fn)(double x, void *ctx, int *status);
int sqwi_brent(sqwi_scalar_fn f, void *ctx, double a, double b, double fa,
              double fb, double xtol_rel, double *root);

/* geometry.c (docs/physics.md section 2) ---------------------------------- */

/* Everything about one relative speed c that the b-kernels need. */
typedef struct sqwi_speed {
  double c;
  double N2m1;  /* N^2 - 1 = 2/c^2, exact                              */
  double N2;    /* N^2                                                 */
  double N;     /* refractive index                                    */
  double kappa; /* N^2 - lambda^2 = 2 (cl^2 - c^2)/(c^2 cl^2), accurate */
  double lambda, lambda2;
  int grazing;  /* c > c_lambda: bmax = N < lambda, grazing band exists */
} sqwi_speed;

/* cl2_minus_c2 = c_lambda^2 - c^2, passed in so that a caller who knows it
 * exactly (c = c_lambda -+ u^2) keeps kappa accurate near c_lambda. */
void sqwi_speed_init(sqwi_speed *s, double c, double cl2_minus_c2,
                    double lambda, double cl2);

/* Elastic deflection angles and the first-order correction, straight from
 * docs/physics.md (no rewriting): the oracle of the well-conditioned forms. */
double sqwi_chi0_core(const sqwi_speed *s, double b);
double sqwi_chi0_grazing(const sqwi_speed *s, double b);
double sqwi_chi1(const sqwi_speed *s, double b);
/* Exact deflection of a core hit with restitution e, by following the
 * trajectory (refraction in, inelastic hit, refraction out).  Returns NaN
 * when the pair does not escape the well (capture). */
double sqwi_chi_exact(const sqwi_speed *s, double b, double e);

/* The b-kernels, one per reduced integral. */
typedef enum sqwi_kernel {
  SQWI_K_ZETA1 = 0, /* b (N^2 - b^2)                            */
  SQWI_K_NU0 = 1,   /* b sin^2 chi0, core and grazing           */
  SQWI_K_NU11 = 2,  /* b (N^2 - b^2) (1 - 3 cos^2(chi0/2))     */
  SQWI_K_NU12 = 3,  /* b chi1 sin(2 chi0)   (without K12)       */
  SQWI_K_COUNT = 4
} sqwi_kernel;

/* kernels.c (inner b-integrals), outer.c (plain outer integrals), zeta1.c */

/* c = c_lambda -+ u^2 (side -1: below c_lambda, +1: above), the map that
 * makes the outer integrands smooth at the kink; *cl2mc2 gets
 * c_lambda^2 - c^2 without cancellation.  Shared by outer.c and the fast
 * path's tables. */
static inline double sqwi_c_near_cl(double cl, int side, double u,
                                   double *cl2mc2) {
  double u2 = u * u;
  *cl2mc2 = side < 0 ? u2 * (2 * cl - u2) : -u2 * (2 * cl + u2);
  return side < 0 ? cl - u2 : cl + u2;
}
/* The outer integrals stop at c^2 = SQWI_TAIL_C2 T: the Gaussian tail
 * beyond is below 1e-20 of every moment used (outer.c, fastpath.c). */
#define SQWI_TAIL_C2 140.0

/* The plain path's target for the inner integrals: inner errors enter the
 * outer integrand (outer.c) as noise, so it is tighter than the outer one. */
#define SQWI_INNER_EPSREL 1e-13

/* Inner b-integral B_k at speed s, relative tolerance epsrel. */
int sqwi_inner_at(const sqwi_speed *s, sqwi_kernel k, double epsrel,
                 double *out, long *nevals);
/* B0, B11, B12 at once by the vector quadrature (for the fast path's
 * tables; the plain path keeps sqwi_inner_at, one kernel at a time). */
int sqwi_inner_nu_all(const sqwi_speed *s, double epsrel, double out[3],
                     long *nevals);
/* Inner b-integral B_k(c) of kernel k (adaptive).  nevals accumulates. */
int sqwi_inner(const sqw_model *m, sqwi_kernel k, double c, double *out,
              long *nevals);
/* Closed form of the zeta1 b-integral, Int_0^bmax b (N^2 - b^2) db. */
double sqwi_inner_zeta1_exact(const sqwi_speed *s);

/* The T-derivatives of the Gaussian weight w = exp(-c^2/(2T)), as factors:
 * d^j w/dT^j = P[j] w with P = {1, c^2/(2T^2), c^4/(4T^4) - c^2/T^3}.
 * Shared by the plain and the fast outer integrals. */
static inline void sqwi_dT_factors(double c2, double T, double P[3]) {
  double T2 = T * T;
  P[0] = 1;
  P[1] = c2 / (2 * T2);
  P[2] = c2 * c2 / (4 * T2 * T2) - c2 / (T2 * T);
}

/* Outer moments: value, d/dT, d2/dT2 of Int_0^inf c^p w(c) B_k(c) dc
 * with w = exp(-c^2/(2T)), by adaptive quadrature; derivatives above
 * nderiv (0..2) are not computed and set to NaN.  Prefactors not
 * applied. */
int sqwi_outer_plain(const sqw_model *m, sqwi_kernel k, double T, int nderiv,
                    sqw_fn3 *out, long *nevals);

/* zeta1 closed form (incomplete gamma functions of integer order). */
void sqwi_zeta1_closed(const sqw_model *m, double T, sqw_fn3 *out);

/* Power of c in the outer integral of kernel k, and the prefactor. */
int sqwi_kernel_cpow(sqwi_kernel k);
double sqwi_kernel_prefactor(const sqw_model *m, sqwi_kernel k);

/* chebyshev.c: piecewise Chebyshev tables of nfunc functions at once.
 * The sampler fills out[nfunc] at x and returns a status. */
typedef int (*sqwi_sampler)(double x, void *ctx, double *out);
#define SQWI_CHEB_MAXF 9
typedef struct sqwi_cheb_seg {
  double a, b;
  int len;       /* coefficients per function    */
  size_t offset; /* into coef: len x nfunc       */
} sqwi_cheb_seg;
typedef struct sqwi_chebtab sqwi_chebtab;
struct sqwi_chebtab {
  int nfunc, nseg;
  sqwi_cheb_seg *segs;
  double *coef;  /* per segment: len rows of nfunc coefficients   */
  int nint;      /* initial intervals [breaks[i], breaks[i+1]]     */
  int *start;    /* first segment of each initial interval         */
};
/* Fits each [breaks[i], breaks[i+1]] to tol (relative to each function's
 * size there), tripling the nodes from min_nodes up to max_nodes, then
 * bisecting. */
int sqwi_chebtab_build(sqwi_chebtab *t, int nfunc, sqwi_sampler f, void *ctx,
                      const double *breaks, int nbreaks, double tol,
                      int min_nodes, int max_nodes);
void sqwi_chebtab_free(sqwi_chebtab *t);
/* The first nout functions at x; SQW_EINVAL outside the table.  hint (may
 * be NULL) remembers the last segment, tried first next time. */
int sqwi_chebtab_eval(const sqwi_chebtab *t, double x, int nout, double *out,
                     int *hint);
/* The same, for an x known to lie in initial interval i: no search. */
int sqwi_chebtab_eval_in(const sqwi_chebtab *t, int i, double x, int nout,
                        double *out);

/* fastpath.c: the tables of one lambda.  Builds *out (SQW_OK, SQW_ENOMEM
 * or SQW_ENOCONV where the tolerance cannot be reached, lambda -> 1);
 * nevals accumulates the inner integrand evaluations spent. */
int sqwi_fast_build(double lambda, sqwi_fast **out, long *nevals);
void sqwi_fast_free(sqwi_fast *f);
int sqwi_fast_segments(const sqwi_fast *f);        /* level-1 segments */
int sqwi_fast_moment_segments(const sqwi_fast *f); /* level-2 segments */
long sqwi_fast_build_evals(const sqwi_fast *f);
/* The nu0, nu11, nu12 outer moments (no prefactors) from the tables
 * (level 2 inside [SQW_T_MIN, SQW_T_MAX], else level 1), and by level 1
 * only (adaptive quadrature of the level-1 series: the level-2 oracle). */
int sqwi_outer_fast(const sqw_model *m, double T, int nderiv, sqw_fn3 out[3],
                   long *nevals);
int sqwi_outer_fast_direct(const sqw_model *m, double T, int nderiv,
                          sqw_fn3 out[3], long *nevals);

/* A model's own level-2 series of its reduced nu*, sum_k w[k] (moment
 * k), value and d/dT, on the tables' segments (SQW_ENOMEM or SQW_OK), and
 * its value at T: nu0 + delta (nu11 + nu12) with prefactors and d/dT (d2
 * NaN); SQW_EINVAL outside [SQW_T_MIN, SQW_T_MAX]. */
int sqwi_fast_nu_series(const sqwi_fast *f, const double w[3], sqwi_chebtab *out);
int sqwi_fast_nu(const sqwi_chebtab *nu, double T, sqw_fn3 *out);

/* tables.c: the numbers inside shared tables, and a new reference to
 * them (for a model; sqw_tables_free drops it). */
const sqwi_fast *sqwi_tables_fast(const sqw_tables *t);
sqw_tables *sqwi_tables_retain(sqw_tables *t);

/* tables_zeta1.c: the zeta1 closed form of zeta1.c by another route
 * (all incomplete gamma functions from one exponential and at most one
 * series), derivatives up to nderiv only (higher ones NaN); the fast
 * path's zeta1, checked against sqwi_zeta1_closed. */
void sqwi_zeta1_fast(const sqw_model *m, double T, int nderiv, sqw_fn3 *out);

/* rates.c: the reduced integrals and rates with derivatives up to nderiv
 * (0..2; higher ones NaN), for internal callers that checked T already.
 * nevals (may be NULL) accumulates integrand evaluations. */
int sqwi_integrals_n(const sqw_model *m, double T, int nderiv,
                    sqw_integrals *out, long *nevals);
int sqwi_rates_n(const sqw_model *m, double T, int nderiv, sqw_rates *out,
                long *nevals);

/* zeta1 by 2D quadrature of its definition instead of the closed form:
 * the test oracle of the closed form (a test hook, not API). */
int sqwi_zeta1_quadrature(const sqw_model *m, double T, sqw_fn3 *out,
                         sqw_error *err);

/* folds.c ------------------------------------------------------------ */
/* F(T) = (nu - 2 zeta) zeta nu' + nu^2 zeta' (sign of d gammadot/dT) and
 * dF/dT (needs rates with nderiv = 2). */
double sqwi_critical_F(const sqw_rates *r);
double sqwi_critical_F1(const sqw_rates *r);
/* The model's landscape (computed on first use); returns its status. */
int sqwi_landscape_get(const sqw_model *m, const sqwi_landscape **out,
                      long *nevals);
/* The piece holding T: the number of folds hotter than T. */
size_t sqwi_landscape_piece(const sqwi_landscape *L, double T);
/* nu - zeta at T_lb + s, integrated from T_lb (4-point Gauss-Legendre of
 * nu' - zeta'): full relative accuracy however small s. */
int sqwi_gap_above_lb(const sqw_model *m, const sqwi_landscape *L, double s,
                     double *gap, long *nevals);
/* s = T - T_lb is close enough to T_lb for sqwi_gap_above_lb (1 %). */
int sqwi_near_lb(const sqwi_landscape *L, double s);
/* nu - zeta at T: integrated from T_lb within 1 % of it, else r's
 * difference. */
int sqwi_gap_at(const sqw_model *m, const sqwi_landscape *L, double T,
               const sqw_rates *r, double *gap, long *nevals);

/* gammadot^2 of the steady state, 3/2 nu^2 zeta/(nu - zeta), with the gap
 * nu - zeta passed in (docs/physics.md section 5). */
static inline double sqwi_gammadot2(double nu, double zeta, double gap) {
  return 1.5 * nu * nu * zeta / gap;
}

/* jacobian.c: matrix and eigenvalues at a steady state s with rates r. */
void sqwi_stability_from(const sqw_steady *s, const sqw_rates *r,
                        sqw_matrix which, sqw_stability *out);

/* steady.c: the steady state at T from rates with nderiv >= 1 and the gap
 * nu - zeta (sqwi_gap_at), with its stability.  SQW_ENOSOL where gap <= 0
 * or zeta <= 0.  piece is left to the caller. */
int sqwi_state_from_gap(const sqw_model *m, double T, const sqw_rates *r,
                       double gap, sqw_steady *s);
/* The same with the direct gap nu - zeta and without stability. */
int sqwi_state_from_rates(const sqw_model *m, double T, const sqw_rates *r,
                         sqw_steady *s);
/* The steady state at T (landscape, gap, stability, piece), for internal
 * callers; SQW_ENOSOL at or below T_lb. */
int sqwi_steady_n(const sqw_model *m, double T, sqw_steady *s, long *nevals);
/* SQW_ENOSOL with a message saying why there is no state at T. */
int sqwi_nosol_at_T(sqw_error *err, const sqw_model *m, double T);

/* critical.c: the critical point, for internal callers; nevals (may be
 * NULL) accumulates integrand evaluations. */
int sqwi_critical_n(const sqw_model *m, sqw_critical *out, long *nevals);
/* bagnold.c: the shear rate whose Bagnold temperature is SQW_T_MAX
 * (+inf at e = 1); larger shear rates are SQW_EINVAL. */
double sqwi_gammadot_max(const sqw_model *m);
int sqwi_check_gammadot(sqw_error *err, const sqw_model *m, double gammadot);

/* representable.c: SQW_ERANGE unless each of the n values is finite and
 * normal (|v| >= DBL_MIN), or (zero_ok) exactly 0: theory results pass
 * it before they are returned (a subnormal or an underflow to 0 is not a
 * result). */
int sqwi_normal(const double *v, size_t n, int zero_ok);

/* well_transfer.c: the square well's factors in the Grad-Enskog transfer
 * (docs/physics.md section 12.4) at beta = eps/T >= 0 (0: hard spheres):
 * the core's pair weight and the edge's dimensionless integrals, each
 * the factor of chi (and of lambda^3 or lambda^4) in the coefficient it
 * names.  SQW_ERANGE where exp(beta) overflows, SQW_EINVAL for beta < 0. */
typedef struct sqwi_well_transfer {
  double core;  /* g(d+)/chi = exp(beta): multiplies each hard-core term */
  double iso;   /* edge, pressure: -(exp(beta) - 1)                      */
  double aniso; /* edge, transfer of the kinetic anisotropy (k1)         */
  double shear; /* edge, the partner's flow in P^c_xy (kc)               */
  double flow;  /* edge, the partner's flow in the kinetic stress (c_a)  */
} sqwi_well_transfer;
int sqwi_well_transfer_eval(double beta, sqwi_well_transfer *out);
/* enskog.c: the Grad-Enskog state at T with the well's transfer taken at
 * beta (1/T is the model's; 0 gives the hard-sphere transfer of sections
 * 12.1-12.2); a status, no message. */
int sqwi_enskog_state(const sqw_model *m, double T, double beta, sqw_enskog *out);

/* errors.c: checks m and T (in the accepted range); shared by every T
 * entry point. */
int sqwi_check_model_T(sqw_error *err, const sqw_model *m, double T);

#endif
