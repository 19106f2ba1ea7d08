/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * sqwell.h - kinetic theory of sheared, dilute, cohesive granular gases
 *
 * Inelastic hard spheres (restitution coefficient e) with a square-well
 * attraction of depth eps and range lambda*d, after Takada & Hayakawa,
 * "Rheology of dilute cohesive granular gases".  The specification is
 * docs/physics.md in the source tree (installed as
 * share/doc/libsqwell/physics.md under the prefix); section numbers below
 * refer to it.
 *
 * Units (docs/physics.md section 1): m = d = eps = 1.  T is T/eps, times are in
 * t0 = sqrt(m d^2/eps), shear rates gammadot* = gammadot t0, viscosity
 * eta* = eta d^2/sqrt(m eps), stresses P* = P/(n eps).
 *
 * Conventions of the whole API
 *  - Every function that can fail returns an int status (enum sqw_status);
 *    results go through out-pointers and are written only on success
 *    (a constructor's *out too: on failure it keeps what it held, so a
 *    variable that holds an object still holds it and must still be freed).
 *  - Every such function takes a last argument `sqw_error *err`, which may
 *    be NULL.  On failure it receives the status and a message that names
 *    the offending parameter and its accepted range.
 *  - A sqw_model is immutable after sqw_model_new() and may be shared by
 *    any number of threads without locking.
 *  - The library never calls abort() or exit(), never prints, and does not
 *    let GSL's error handler fire (the one exception: malloc failing inside
 *    GSL's own ODE workspace allocation in sqw_evolve_run); it does not touch
 *    the caller's handler either (README.md, "GSL error handler").
 *  - A success status comes with finite numbers only.
 *
 * ABI policy (before 1.0 too)
 *  - Structs that may grow end with `double reserved[SQW_RESERVED]`; a
 *    new field takes the place of reserved entries of the same size, so
 *    sizes and offsets never change within a major version (checked in CI
 *    by abidiff against a stored baseline, and by tests/test_abi.c).
 *  - Structs the library fills (results) have their reserved entries set
 *    to zero.  Structs the caller fills (sqw_params, sqw_evolve_opts) must
 *    have them zero: sqw_params_default() and a `= {...}` or `= {0}`
 *    initialiser do that; anything else is SQW_EINVAL.  A future field is
 *    then 0 for old callers, and 0 always means the present behaviour.
 *  - Small mathematical structs are frozen and have no reserved space:
 *    sqw_fn3, sqw_complex, sqw_rates, sqw_integrals, sqw_evolve_point.
 *    Enumerations only gain values.
 *  - The soname carries the major version (libsqwell.so.1) from 1.0 on.
 *    Before 1.0 a minor version may still change the API and ABI (listed
 *    in docs/changes.md, installed beside docs/physics.md), so the soname
 *    carries 0.MINOR (libsqwell.so.0.5): the loader refuses a mismatch
 *    rather than let a program read a struct of another layout.
 */
#ifndef SQWELL_H
#define SQWELL_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* ------------------------------------------------------------------ */
/* Version and export                                                  */
/* ------------------------------------------------------------------ */

#define SQW_VERSION_MAJOR 0
#define SQW_VERSION_MINOR 5
#define SQW_VERSION_PATCH 2
#define SQW_VERSION_NUMBER \
  (SQW_VERSION_MAJOR * 10000 + SQW_VERSION_MINOR * 100 + SQW_VERSION_PATCH)
#define SQW_VERSION_STRING "0.5.2"

#if defined(SQW_BUILDING_LIBRARY) && defined(__GNUC__)
#define SQW_API __attribute__((visibility("default")))
#else
#define SQW_API
#endif

/* The version of the library actually linked, e.g. "0.3.0". */
SQW_API const char *sqw_version(void);
/* SQW_VERSION_NUMBER of the library actually linked. */
SQW_API int sqw_version_number(void);

/* Reserved entries at the end of every struct that may grow. */
#define SQW_RESERVED 4

/* ------------------------------------------------------------------ */
/* Status codes and errors                                             */
/* ------------------------------------------------------------------ */

enum sqw_status {
  SQW_OK = 0,
  SQW_EINVAL = 1,    /* invalid argument: out of range, NaN, Inf, NULL  */
  SQW_ENOSOL = 2,    /* no solution exists (e.g. no steady state at T)  */
  SQW_ENOCONV = 3,   /* a numerical method did not reach its tolerance  */
  SQW_ENOMEM = 4,    /* out of memory                                   */
  SQW_ERANGE = 5,    /* result not representable (overflow/underflow)   */
  SQW_EIO = 6        /* a file could not be written (disk full, file
                        size limit): the old file is left as it was      */
};

/* Accepted ranges, besides the physical ones (0 < e <= 1, lambda > 1,
 * 0 < phi < 0.5, T > 0): the numerics are verified up to them, and
 * inputs beyond are SQW_EINVAL like any other invalid input. */
#define SQW_T_MIN 1e-8        /* temperatures T, T0, Tmin, Tmax         */
#define SQW_T_MAX 1e12
#define SQW_LAMBDA_MIN 1.0001 /* SQW_LAMBDA_MIN <= lambda: thinner wells
                                 defeat the quadrature at high T          */
#define SQW_LAMBDA_MAX 100.0  /* lambda <= SQW_LAMBDA_MAX                 */
#define SQW_PHI_MIN 1e-12     /* SQW_PHI_MIN <= phi < 0.5               */
#define SQW_TMAX_MAX 1e15     /* time limit of sqw_evolve_run                */
/* Shear rates: 0 < gammadot with a Bagnold temperature <= SQW_T_MAX. */

/* A short, static, English description of a status code. */
SQW_API const char *sqw_strerror(int status);

/* Filled by a failing call when the caller passes one.  `message` is for
 * people: it names the parameter and the accepted range, e.g.
 * "lambda = 0.9 is out of range: need lambda > 1".  Programs read the
 * fields instead (never parse the message: its wording may change):
 * `param` is the parameter or field as this API spells it ("lambda",
 * "T", "p.cells", "x"), `index` its index when it is an array element,
 * `value` the offending value, and lo/hi the accepted interval.
 * Initialise with `= {0}` (or leave it to the call: every failing call
 * writes every field). */
typedef struct sqw_error {
  int status;
  char message[256];
  char param[32];   /* "" when the failure names no parameter (ENOCONV)  */
  long long index;  /* element of an array argument, or -1               */
  double value;     /* the offending value; NAN when it is not a number
                       (a NULL pointer, a count, a missing solution)     */
  double lo, hi;    /* accepted interval; NAN when not an interval       */
  int lo_closed, hi_closed; /* 1: the end belongs to it                 */
  double reserved[SQW_RESERVED]; /* 0 */
} sqw_error;

/* ------------------------------------------------------------------ */
/* Parameters and model                                                */
/* ------------------------------------------------------------------ */

/* Prefactor K12 of the nu12 integral (docs/physics.md section 3). */
typedef enum sqw_nu12_convention {
  SQW_NU12_PRINTED = 0,  /* K12 = 2/5, as printed in the paper (default) */
  SQW_NU12_DERIVED = 1   /* K12 = 1/5, first order in delta of Eq. (nu)  */
} sqw_nu12_convention;

/* How the T-dependent integrals are computed. */
typedef enum sqw_method {
  SQW_METHOD_FAST = 0,  /* default: the T-independent inner b-integrals are
                           tabulated once at model creation as piecewise
                           Chebyshev series in c; each T then costs one
                           1D integral.  Agrees with PLAIN to 1e-12.     */
  SQW_METHOD_PLAIN = 1  /* adaptive 2D quadrature at every T: the oracle */
} sqw_method;

/* How the hard core's part of the rates depends on e (docs/physics.md
 * section 11). */
typedef enum sqw_hardcore {
  SQW_HARDCORE_FIRST_ORDER = 0, /* the paper: zeta and nu first order in
                                   delta = 1 - e throughout (default)     */
  SQW_HARDCORE_EXACT = 1        /* the core's energy loss (1 - e^2)/2 in
                                   place of delta, and nu's hard-sphere
                                   term exact in e; the well's corrections
                                   stay first order.  At T >> eps the
                                   rates, and the flow curve, are the
                                   Bagnold ones (section 8) exactly      */
} sqw_hardcore;

/* Dilute (Boltzmann) or dense (Enskog) gas (docs/physics.md section 12). */
typedef enum sqw_density {
  SQW_DENSITY_DILUTE = 0, /* the paper's Boltzmann gas (default)          */
  SQW_DENSITY_ENSKOG = 1  /* Enskog: every collision rate times the contact
                             value chi(phi) (Carnahan-Starling), and the
                             collisional transfer of momentum in the
                             stresses.  Its steady states come from
                             sqw_enskog_eval and sqw_enskog_find; the
                             functions of the dilute flow curve (steady,
                             shear states, folds, critical point,
                             stability, evolve) refuse such a model,
                             naming `density`                           */
} sqw_density;

typedef struct sqw_params {
  double e;                  /* restitution coefficient, 0 < e <= 1      */
  double lambda;             /* well range / diameter, lambda > 1        */
  double phi;                /* packing fraction, 0 < phi < 0.5          */
  sqw_nu12_convention nu12;  /* K12 convention                           */
  sqw_method method;         /* fast (default) or plain                  */
  sqw_hardcore hardcore;     /* first order (default) or exact in e; with
                                `density` in the place of reserved[0]    */
  sqw_density density;       /* dilute (default) or Enskog               */
  double reserved[SQW_RESERVED - 1]; /* must be 0 (ABI policy above)     */
} sqw_params;

/* The paper's parameters: e = 0.99, lambda = 1.5, phi = 0.01, printed,
 * fast path. */
SQW_API void sqw_params_default(sqw_params *p);

/* Checks every field; SQW_OK or SQW_EINVAL with the parameter named. */
SQW_API int sqw_params_check(const sqw_params *p, sqw_error *err);

typedef struct sqw_model sqw_model;

/* Creates an immutable model for `p` (copied).  *out is written on success
 * only.
 * With SQW_METHOD_FAST this builds the Chebyshev tables (a few ms). */
SQW_API int sqw_model_new(const sqw_params *p, sqw_model **out,
                          sqw_error *err);
/* Frees a model; NULL is a no-op. */
SQW_API void sqw_model_free(sqw_model *m);
/* The parameters the model was created with, except that `method` is the
 * path the model takes: SQW_METHOD_PLAIN where SQW_METHOD_FAST was asked
 * but its tables could not be built (sqw_tables_new, SQW_ENOCONV). */
SQW_API int sqw_model_params_get(const sqw_model *m, sqw_params *out,
                             sqw_error *err);

/* Shared collision tables -------------------------------------------- */

/* The fast path's tables depend on lambda alone: e and phi enter the
 * rates only as prefactors and the nu12 convention only as K12
 * (docs/physics.md section 4).  A map over (e, phi, convention) at one lambda
 * therefore needs one set of tables, built once and shared by any number
 * of models.
 *
 * A sqw_tables object is immutable once built and may be used from any
 * number of threads without locking.  It is reference counted (atomic
 * counts): sqw_tables_new gives the caller one reference, every model
 * created with it holds its own, and the tables are freed when the last
 * one is dropped.  The caller may therefore free its reference as soon as
 * its models exist.  The accuracy is the library's one: the fast path
 * agrees with the plain one to 1e-10 (sqw_method). */
typedef struct sqw_tables sqw_tables;

/* Builds the tables for lambda (a few ms).  SQW_EINVAL for a lambda that
 * sqw_params_check would reject, SQW_ENOMEM, SQW_ENOCONV where the tables
 * cannot reach their tolerance (not met from SQW_LAMBDA_MIN to
 * SQW_LAMBDA_MAX; were it, SQW_METHOD_PLAIN is the way, which
 * sqw_model_new takes by itself).  *out is written on success only. */
SQW_API int sqw_tables_new(double lambda, sqw_tables **out, sqw_error *err);
/* Drops the caller's reference; NULL is a no-op. */
SQW_API void sqw_tables_free(sqw_tables *t);
/* The lambda the tables were built for. */
SQW_API int sqw_tables_lambda_get(const sqw_tables *t, double *lambda,
                              sqw_error *err);

/* Like sqw_model_new, but with tables built beforehand instead of its
 * own: costs microseconds.  p->lambda must equal the tables' lambda
 * exactly (SQW_EINVAL naming lambda otherwise).  With SQW_METHOD_PLAIN
 * the tables are not used and not referenced.  Results are identical to
 * those of a model from sqw_model_new with the same parameters.  *out is
 * written on success only. */
SQW_API int sqw_model_new_with_tables(const sqw_params *p, sqw_tables *t,
                                      sqw_model **out, sqw_error *err);

/* ------------------------------------------------------------------ */
/* Reduced collision integrals (docs/physics.md section 3)                  */
/* ------------------------------------------------------------------ */

/* A function of T and its first two T-derivatives. */
typedef struct sqw_fn3 {
  double value, d1, d2;
} sqw_fn3;

/* zeta1(T), nu0(T), nu11(T), nu12(T) at the model's lambda; nu12 carries
 * the prefactor of the model's convention.  zeta1 is the closed form,
 * the others adaptive 2D quadrature over (c, b); T-derivatives come from
 * the moment integrals (d/dT w = c^2/(2T^2) w), not finite differences.
 * Relative accuracy 1e-10 for lambda in [1.05, 5], T in [1e-3, 1e4]. */
typedef struct sqw_integrals {
  sqw_fn3 zeta1, nu0, nu11, nu12;
} sqw_integrals;

/* T must be finite and > 0. */
SQW_API int sqw_integrals_eval(const sqw_model *m, double T,
                               sqw_integrals *out, sqw_error *err);


/* ------------------------------------------------------------------ */
/* Rates (docs/physics.md section 4)                                        */
/* ------------------------------------------------------------------ */

/* nu*(T) and zeta*(T) in units of 1/t0, with first and second T-derivatives:
 *   zeta* = delta Pn T^(-5/2) zeta1,  nu* = Pn T^(-7/2) [nu0 + delta (nu11 + nu12)]
 * with delta = 1 - e and Pn = n* sqrt(pi), n* = 6 phi/pi.  With the hard
 * core exact in e (section 11) zeta* has delta (1 + e)/2 in place of
 * delta and nu* gains -(delta^2/4) omega_HC, omega_HC = (16/5) n*
 * sqrt(pi T); an Enskog model (section 12) multiplies both by chi(phi).
 * nu* can be negative at low T (the first-order theory leaves its range):
 * reported as it is. */
typedef struct sqw_rates {
  sqw_fn3 nu, zeta;
} sqw_rates;

SQW_API int sqw_rates_eval(const sqw_model *m, double T, sqw_rates *out,
                           sqw_error *err);

/* ------------------------------------------------------------------ */
/* Hard-sphere (Bagnold) reference (docs/physics.md section 8)              */
/* ------------------------------------------------------------------ */

/* Santos et al. (2004) exact Grad results for inelastic hard spheres at
 * shear rate gammadot: temperature T, viscosity eta, temperature difference
 * dT.  Needs e < 1 (at e = 1 nothing balances the shear heating:
 * SQW_ENOSOL) and gammadot > 0 finite. */
typedef struct sqw_bagnold {
  double gammadot, T, eta, dT;
  double reserved[SQW_RESERVED]; /* 0 */
} sqw_bagnold;

SQW_API int sqw_bagnold_eval(const sqw_model *m, double gammadot,
                             sqw_bagnold *out, sqw_error *err);


/* ------------------------------------------------------------------ */
/* Steady states of simple shear (docs/physics.md section 5)                */
/* ------------------------------------------------------------------ */

/* The flow curve gammadot(T) is defined on (T_lb, SQW_T_MAX] (T_lb the
 * largest T with nu = zeta, or SQW_T_MIN when nu > zeta down to it).  It
 * rises to infinity at T_lb and with T (Bagnold), and in between it may
 * fold several times (docs/physics.md section 5).  Its folds (extrema) split it
 * into monotone pieces, numbered from the hottest: piece 0 is the Bagnold
 * piece, piece k lies between fold k-1 and fold k (sqw_folds_find).  A piece
 * where gammadot rises with T is stable in the paper's case; where it
 * falls, unstable (a saddle-node at every fold, section 7). */
typedef enum sqw_branch {
  SQW_BRANCH_LOWER = 0, /* d gammadot/dT < 0: a falling piece (unstable)  */
  SQW_BRANCH_UPPER = 1  /* d gammadot/dT >= 0: a rising piece             */
} sqw_branch;

/* A uniformly sheared steady state, in reduced units. */
typedef struct sqw_steady {
  double T;            /* temperature                                   */
  double gammadot;     /* shear rate sqrt(3/2 nu^2 zeta/(nu - zeta))    */
  double eta;          /* viscosity n* T (nu - zeta)/nu^2               */
  double Pxy;          /* shear stress -(T/nu) sqrt(3/2 zeta (nu-zeta)) */
  double dP;           /* normal stress difference Pxx - Pyy = 3 zeta T/nu */
  double dT;           /* temperature difference, equal to dP           */
  double dgammadot_dT; /* slope of the flow curve gammadot(T)           */
  sqw_branch branch;   /* from the sign of dgammadot_dT                 */
  int stable;          /* 1 if every eigenvalue of the fixed-shear
                          Jacobian has a negative real part             */
  int piece;           /* monotone piece of gammadot(T) holding T: 0 is
                          the hottest (Bagnold), counted down in T      */
  double reserved[SQW_RESERVED]; /* 0 */
} sqw_steady;

/* The steady state at temperature T.  SQW_ENOSOL where none exists:
 * T <= T_lb, or zeta <= 0 (e = 1).  Within 1 % of T_lb the gap nu - zeta
 * is integrated from T_lb (where it is zero) instead of subtracted, so
 * that gammadot, eta and Pxy keep their digits where nu - zeta is many
 * orders below nu.  The first call on a model finds the folds
 * (sqw_folds_find) and keeps them. */
SQW_API int sqw_steady_eval(const sqw_model *m, double T, sqw_steady *out,
                            sqw_error *err);

/* Every steady state at shear rate gammadot > 0, however many, hottest
 * first: at most one per monotone piece, each solved on its piece (next to
 * T_lb in the distance T - T_lb, in which the root is well conditioned),
 * so each reproduces gammadot to 1e-12 relative.  None below gammadot_c.
 * Writes *n; with out = NULL and cap = 0 it only counts.  If cap is less
 * than the count: SQW_ERANGE, nothing written.  A state exactly at a fold
 * is listed once.  An empty result is SQW_OK. */
SQW_API int sqw_steady_find(const sqw_model *m, double gammadot,
                             sqw_steady *out, size_t cap, size_t *n,
                             sqw_error *err);

/* The flow curve at the n temperatures T[i] (any order).  For each point
 * point_status[i] is SQW_OK (out[i] holds the state, with its piece) or
 * SQW_ENOSOL (no steady state there; out[i] is then zeroed).  Returns
 * SQW_OK unless an argument is invalid or a computation fails; on failure
 * neither out nor point_status is touched. */
SQW_API int sqw_flow_curve_eval(const sqw_model *m, const double *T, size_t n,
                           sqw_steady *out, int *point_status,
                           sqw_error *err);

/* ------------------------------------------------------------------ */
/* Grad-Enskog steady states (docs/physics.md section 12)              */
/* ------------------------------------------------------------------ */

/* The uniformly sheared steady state of the Grad-Enskog moment equations:
 * the kinetic stress from the model's rates (times chi for an Enskog
 * model) and the collision term of the shear-shifted partner; the
 * collisional transfer of momentum in the stresses, at core contact
 * (pair weight chi exp(eps/T)) and at the well's edge (section 12.4).  Per
 * particle and reduced like sqw_steady (P* = P/(n eps)); eta and eta_k
 * carry n* like sqw_steady's eta.  For a dilute model (density 0) every
 * transfer term is 0 and the state is sqw_steady_eval's (section 5). */
typedef struct sqw_enskog {
  double T;          /* temperature (kinetic)                           */
  double gammadot;   /* shear rate                                      */
  double chi;        /* the contact value used (1 when dilute)          */
  double eta;        /* total viscosity -n* Pxy / gammadot              */
  double eta_k;      /* its kinetic part -n* Pxy_k / gammadot           */
  double Pxy, Pxy_k; /* shear stress: total, kinetic                    */
  double p, p_k;     /* pressure (trace / 3): total, kinetic (= T)      */
  double dP, dP_k;   /* Pxx - Pyy: total, kinetic                       */
  double dT;         /* temperature difference Txx - Tyy (= dP_k)       */
  double Pxx, Pyy, Pzz; /* total normal stresses (Pyy = Pzz)            */
  double reserved[SQW_RESERVED]; /* 0 */
} sqw_enskog;

/* The state at T.  SQW_ENOSOL where none exists: nu <= 0 or zeta <= 0
 * (e = 1), a dilute model at nu <= zeta, or a density and e at which the
 * kinetic shear stress changes sign (1 - c_a <= 0, section 12).
 * SQW_ERANGE below about T = eps/709 for an Enskog model: the well's pair
 * weight exp(eps/T) and its edge terms are past a double there (no state
 * is computed; 1 - c_a is far below 0 already at the weights a double
 * holds).  For an Enskog model no landscape is built (one evaluation of
 * the rates); a dilute model's state is sqw_steady_eval's, its gap nu -
 * zeta integrated from T_lb within 1 % of it (the landscape built once). */
SQW_API int sqw_enskog_eval(const sqw_model *m, double T, sqw_enskog *out,
                            sqw_error *err);

/* The hottest state at shear rate gammadot > 0 (the Bagnold side): the
 * largest T in [SQW_T_MIN, SQW_T_MAX] where gammadot(T) crosses it, found
 * by a scan down from SQW_T_MAX in factors of 2 and Brent's method (T to
 * 1e-15 relative).  SQW_ENOSOL if there is none; SQW_EINVAL if it would
 * lie above SQW_T_MAX, and, before any search, for a gammadot whose
 * Bagnold temperature is above SQW_T_MAX (the rule for every shear rate,
 * above), even where this model's colder state would lie below it.
 * Other states (colder pieces) are not searched. */
SQW_API int sqw_enskog_find(const sqw_model *m, double gammadot,
                             sqw_enskog *out, sqw_error *err);

/* ------------------------------------------------------------------ */
/* Folds of the flow curve (docs/physics.md sections 5-6)                   */
/* ------------------------------------------------------------------ */

typedef enum sqw_fold_kind {
  SQW_FOLD_MIN = 0, /* local minimum of gammadot(T)                     */
  SQW_FOLD_MAX = 1  /* local maximum                                    */
} sqw_fold_kind;

typedef struct sqw_fold {
  double T, gammadot, eta;
  sqw_fold_kind kind;
  double reserved[SQW_RESERVED]; /* 0 */
} sqw_fold;

/* Every extremum of gammadot(T) on (T_lb, SQW_T_MAX], hottest first (so
 * the kinds alternate, starting with a minimum): the roots of
 * F(T) = (nu - 2 zeta) zeta nu' + nu^2 zeta', to 1e-14 relative in T.
 * Found on a log-T grid of 24 points per decade over the whole accepted
 * range; in a grid interval where F keeps its sign but F' changes sign, the
 * extremum of F is checked, so that a close pair of folds is not missed.
 * A pair whose shear rates agree to 1e-12 relative is flat to rounding and
 * not listed.  Same count/cap rule as sqw_steady_find.  With no fold
 * (possible only without a T_lb) *n = 0.  SQW_ENOSOL at e = 1. */
SQW_API int sqw_folds_find(const sqw_model *m, sqw_fold *out, size_t cap,
                      size_t *n, sqw_error *err);

/* ------------------------------------------------------------------ */
/* Critical point (docs/physics.md section 6)                               */
/* ------------------------------------------------------------------ */

typedef struct sqw_critical {
  double T_c;        /* the GLOBAL minimum of gammadot(T): the minimum fold
                        with the smallest gammadot (sqw_folds_find)            */
  double gammadot_c; /* critical shear rate gammadot(T_c)                */
  double eta_c;      /* eta(T_c) = n* T_c (nu - zeta)/nu^2               */
  double C1;         /* gammadot/gammadot_c = 1 + C1 (T-T_c)^2: G''/(4G)  */
  double C2;         /* eta/eta_c = 1 + C2 (T-T_c): eta'/eta              */
  double C1_paper;   /* Appendix G closed forms (equal at F = 0)          */
  double C2_paper;
  double sqrt_law;   /* eta - eta_c = +-sqrt_law (gammadot - gammadot_c)^(1/2),
                        sqrt_law = sqrt(C2^2 eta_c^2 / (C1 gammadot_c))    */
  double T_lb;       /* largest T with nu = zeta; NaN if none >= SQW_T_MIN */
  double T_nu0;      /* largest T < T_lb with nu = 0; NaN if none >= SQW_T_MIN */
  size_t n_folds;    /* number of folds (sqw_folds_find); 1 in the paper's case */
  double reserved[SQW_RESERVED]; /* 0 */
} sqw_critical;

/* SQW_ENOSOL when there is no sheared steady state at all (e = 1), or when
 * gammadot(T) has no minimum on the accepted range (it keeps falling down
 * to SQW_T_MIN: the critical shear rate is below what the range reaches). */
SQW_API int sqw_critical_find(const sqw_model *m, sqw_critical *out,
                               sqw_error *err);

/* ------------------------------------------------------------------ */
/* Linear stability (docs/physics.md section 7)                             */
/* ------------------------------------------------------------------ */

typedef enum sqw_matrix {
  SQW_MATRIX_FIXED_SHEAR = 0, /* physical: gammadot held fixed (default) */
  SQW_MATRIX_PAPER = 1        /* the paper's M (Appendix F): adds the
                                 gammadot_T terms; has a zero mode      */
} sqw_matrix;

typedef struct sqw_complex {
  double re, im;
} sqw_complex;

typedef struct sqw_stability {
  double T;
  sqw_matrix matrix;
  double M[3][3];       /* the matrix, state order (T, dP, Pxy)         */
  sqw_complex eig[3];   /* eigenvalues, by decreasing real part         */
  double A1, A2, A3;    /* det(s - M) = s^3 + A1 s^2 + A2 s + A3        */
  double s_linear;      /* -A3/A2: the paper's approximation of the
                           eigenvalue of smallest modulus               */
  double reserved[SQW_RESERVED]; /* 0 */
} sqw_stability;

/* Stability of the steady state at T.  SQW_ENOSOL where there is none. */
SQW_API int sqw_stability_eval(const sqw_model *m, double T, sqw_matrix which,
                               sqw_stability *out, sqw_error *err);

/* ------------------------------------------------------------------ */
/* Transients at a fixed shear rate (docs/physics.md section 5)             */
/* ------------------------------------------------------------------ */

/* Why sqw_evolve_run stopped. */
typedef enum sqw_evolve_stop {
  SQW_STOP_STEADY = 0, /* reached a steady state: every rate of change
                          below steady_tol * nu * T                        */
  SQW_STOP_COLD = 1,   /* T fell below T_lb (or SQW_T_MIN if there is no
                          T_lb): no uniform sheared state, the gas keeps
                          cooling (clusters form)                         */
  SQW_STOP_TIME = 2,   /* reached tmax                                  */
  SQW_STOP_HOT = 3     /* T rose above SQW_T_MAX, out of the accepted
                          range (e.g. e = 1: nothing balances the shear
                          heating)                                       */
} sqw_evolve_stop;


typedef struct sqw_evolve_opts {
  double gammadot;   /* shear rate, > 0                                  */
  double T0;         /* initial temperature, > 0                         */
  double dP0, Pxy0;  /* initial normal stress difference and shear stress
                        (0, 0: an isotropic start)                       */
  double tmax;       /* time limit (units of t0), > 0                    */
  double steady_tol; /* 0 for the default 1e-11                          */
  double reserved[SQW_RESERVED]; /* must be 0 (ABI policy above)         */
} sqw_evolve_opts;

typedef struct sqw_evolve_point {
  double t, T, dP, Pxy;
} sqw_evolve_point;

/* The checks of sqw_evolve_run that need no model: gammadot > 0 and finite,
 * T0 in [SQW_T_MIN, SQW_T_MAX], a realizable start (-3 T0/2 <= dP0 <=
 * 3 T0, Pxy0^2 <= Pxx Pyy), 0 < tmax <= SQW_TMAX_MAX, 0 <= steady_tol < 1,
 * reserved entries 0.  SQW_OK, or SQW_EINVAL with a message naming the
 * field, the same as sqw_evolve_run's.  For refusing options before a model
 * is built; sqw_evolve_run itself also needs gammadot within the model's
 * range and T0 > T_lb. */
SQW_API int sqw_evolve_opts_check(const sqw_evolve_opts *opts, sqw_error *err);

/* Integrates dT/dt = -(2/3) gammadot Pxy - zeta T, ddP/dt = -2 gammadot
 * Pxy - nu dP, dPxy/dt = -gammadot (T - dP/3) - nu Pxy with GSL's odeiv2
 * (adaptive Runge-Kutta-Fehlberg 4(5), relative tolerance 1e-10).  Writes
 * at most cap points into pts (the start, the end and, when the run is
 * longer, every k-th accepted step with k doubling as the buffer fills),
 * their number into *n and the reason it stopped into *why.  cap >= 2.
 * The end point is the last accepted state with T in [SQW_T_MIN,
 * SQW_T_MAX].  The work is bounded: 1e7 evaluations of the integrands
 * (1 to 5 s of CPU; a step costs 9 on the fast path, some 2000 outside
 * its tables (T > 1e4, T < 1e-3), some 5e5 on the plain path: 7 rates of
 * its 2D quadrature, 7e4 evaluations each, so that a plain run, an oracle
 * for short transients, reaches the bound after about 20 steps), after
 * which the call is SQW_ENOCONV,
 * its message giving the state reached, from which a new call can go on.
 * Runs to a steady state take 1e3 to 3e5 steps; the explicit stepper
 * needs about (nu/gammadot)^2 steps per e-fold of T, so a hot, dense gas
 * far from one (e = 1, where T grows without bound) reaches the bound.
 * Nothing is written on failure. */
SQW_API int sqw_evolve_run(const sqw_model *m, const sqw_evolve_opts *opts,
                       sqw_evolve_point *pts, size_t cap, size_t *n,
                       sqw_evolve_stop *why, sqw_error *err);

/* ------------------------------------------------------------------ */
/* Statistics of a correlated time series (docs/statistics.md)         */
/* ------------------------------------------------------------------ */

/* Used for every time-averaged output of the simulation, and for any
 * series a caller has.  x[0..n-1] are equally spaced samples of a
 * stationary (after the discard) process.  Units of time: one sample.
 *
 * Two views of the error of the mean.  Flyvbjerg-Petersen blocking, taken
 * down to 2 blocks, each level j (blocks of 2^j samples, nb of them) with
 * its own uncertainty err_j / sqrt(2 (nb - 1)); the plateau is the first
 * level with nb >= 16 that is long enough by the criterion of Lee et al.
 * (PRE 83, 066706 (2011): B^3 > 2 n (err_j / err_0)^4) and that no later
 * level exceeds by more than twice its uncertainty.  And the integrated
 * autocorrelation time with Sokal's automatic window (c = 5): tau = 1/2 +
 * sum_{t=1}^{W} rho(t), the smallest W >= 5 tau(W), so that var(mean) =
 * 2 tau var(x) / n.
 *
 * converged = 1 exactly when a plateau was found and the window holds at
 * least 100 tau samples by both views of tau (Sokal's, and 1/2 (err_j /
 * err_0)^2 at the plateau).  Then err is the larger of err_j and
 * sqrt(2 tau) err_naive, and is a 68 % error bar (tested on AR(1) series,
 * docs/statistics.md; a slow mode of small amplitude, whose own time is
 * far above tau, needs n well beyond 100 of that time: it is not seen).  converged = 0: err is the largest estimate of any
 * level, a LOWER BOUND, never a number to quote as final; run longer
 * (n_needed).
 *
 * A third view, for any length: err_estimate fits the whole blocking
 * curve with a white part plus one exponential (variance c, white share
 * r, time tau; maximum likelihood, each level chi2 with nb - 1 dof, the
 * sample mean's subtraction included in the model) and extrapolates it
 * to var(mean); n_eff_model = var(x) / var(mean) of that fit; err_estimate
 * is the 68.27 % half-width of Student's t with n_eff_model - 1 dof (at
 * least 0.5).  Tested on AR(1) series from 5 to 100 tau long (coverage
 * 63-76 %, docs/statistics.md).  It assumes one slow time: a slow mode
 * of small amplitude that the window does not resolve is not in it.  A constant series: err = 0, tau = 1/2, n_eff = n,
 * converged = 1. */
typedef struct sqw_series_stats {
  size_t n;          /* samples used (after the discard)                  */
  size_t discard;    /* samples left out at the start (as asked, or
                        detected by sqw_series_discard_find)                   */
  double mean;       /* mean of the samples used                          */
  double err;        /* standard error of the mean (see above)            */
  double err_err;    /* the uncertainty of err itself                     */
  double err_naive;  /* sqrt(var / n): the error if samples were iid      */
  double tau;        /* integrated autocorrelation time in samples (Sokal;
                        at least 0.05, for anticorrelated series)         */
  double tau_err;    /* its uncertainty, sqrt(2 (2 W + 1) / n) tau        */
  double n_eff;      /* effective independent samples n / (2 tau)         */
  int converged;     /* 1: a plateau, and n >= 100 tau (see above)        */
  int level;         /* blocking level: the plateau's (converged) or that
                        of the largest estimate (not); blocks of 2^level  */
  double n_needed;   /* when not converged: samples that would do, 100
                        times the larger view of tau (at least 2 n); else 0 */
  double err_estimate; /* the model's error (see above): a 68 % half-width
                        for any window length, the one to quote (marked
                        as such) when converged = 0                      */
  double n_eff_model;  /* effective samples of that model, var(x)/var(mean) */
  double reserved[SQW_RESERVED - 2]; /* 0 */
} sqw_series_stats;

/* |x| <= SQW_SERIES_X_MAX for every sample of the three functions: sums
 * of squares of any number of them stay finite.  Rescale larger data. */
#define SQW_SERIES_X_MAX 1e140

/* Mean, error, tau and the plateau verdict of x[discard..n-1].
 * discard: samples to leave out at the start, or SQW_SERIES_DETECT to
 * detect them (sqw_series_discard_find).  Needs at least 2 samples after the
 * discard (n >= 4 to detect); every x[0..n-1] must be finite with |x| <=
 * SQW_SERIES_X_MAX (SQW_EINVAL naming x[i] otherwise, the discarded part
 * included); SQW_ENOMEM.
 * Memory O(n), time O(n log n) (detection adds 41 passes over x). */
#define SQW_SERIES_DETECT ((size_t)-1)
SQW_API int sqw_series_stats_eval(const double *x, size_t n, size_t discard,
                                  sqw_series_stats *out, sqw_error *err);

/* The start of the stationary part of x: MSER (White, Simulation 69, 323
 * (1997)), the discard that minimises the marginal standard error of
 * what is kept, sum_{i >= t0} (x_i - mean)^2 / (n - t0)^2, over the
 * candidate starts t0 = floor(k floor(n/2) / 40), k = 0..40 (never more
 * than n/2; the smallest on ties).  Needs n >= 4 and x as for
 * sqw_series_stats_eval; memory n doubles, time 41 passes over x. */
SQW_API int sqw_series_discard_find(const double *x, size_t n, size_t *discard,
                               sqw_error *err);

/* The blocking curve: for level j = 0..*nlevels-1 (blocks of 2^j samples,
 * nb_j = floor(n / 2^j) >= 2 of them), the naive error of the block means
 * err_j = sqrt(s_j^2 / nb_j) (s_j^2 their unbiased variance) and its
 * uncertainty err_j / sqrt(2 (nb_j - 1)).  There are floor(log2 n)
 * levels (at most 64); writes min(cap, that) and sets *nlevels to it.
 * err_level and err_level_err may be NULL when cap = 0.  Needs n >= 2 and
 * x as for sqw_series_stats_eval. */
SQW_API int sqw_series_blocking_eval(const double *x, size_t n, double *err_level,
                                double *err_level_err, size_t cap,
                                size_t *nlevels, sqw_error *err);

#ifdef __cplusplus
}
#endif

#endif /* SQWELL_H */
