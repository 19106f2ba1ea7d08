/*
 * sqwell.h - kinetic theory of sheared, dilute, cohesive granular gases
 *
 * Inelastic hard spheres (restitution coefficient e) with a square-well
 * attraction of depth eps and range lambda*d, after Takada & Hayakawa,
 * "Rheology of dilute cohesive granular gases".  The specification is
 * PHYSICS.md; section numbers below refer to it.
 *
 * Units (PHYSICS.md section 1): m = d = eps = 1.  T is T/eps, times are in
 * t0 = sqrt(m d^2/eps), shear rates gammadot* = gammadot t0, viscosity
 * eta* = eta d^2/sqrt(m eps), stresses P* = P/(n eps).
 *
 * Conventions of the whole API
 *  - Every function that can fail returns an int status (enum sqw_status);
 *    results go through out-pointers and are written only on success.
 *  - Every such function takes a last argument `sqw_error *err`, which may
 *    be NULL.  On failure it receives the status and a message that names
 *    the offending parameter and its accepted range.
 *  - A sqw_model is immutable after sqw_model_new() and may be shared by
 *    any number of threads without locking.
 *  - The library never calls abort() or exit(), never prints, and never
 *    lets GSL's error handler fire; it does not touch the caller's handler
 *    either (see README.md, "GSL error handler").
 *  - A success status comes with finite numbers only.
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
#define SQW_VERSION_MINOR 1
#define SQW_VERSION_PATCH 0
#define SQW_VERSION_NUMBER \
  (SQW_VERSION_MAJOR * 10000 + SQW_VERSION_MINOR * 100 + SQW_VERSION_PATCH)
#define SQW_VERSION_STRING "0.1.0"

#if defined(SQW_BUILDING_LIBRARY) && defined(__GNUC__)
#define SQW_API __attribute__((visibility("default")))
#else
#define SQW_API
#endif

/* The version of the library actually linked, e.g. "0.1.0". */
SQW_API const char *sqw_version(void);
/* SQW_VERSION_NUMBER of the library actually linked. */
SQW_API int sqw_version_number(void);

/* ------------------------------------------------------------------ */
/* Status codes and errors                                             */
/* ------------------------------------------------------------------ */

enum sqw_status {
  SQW_OK = 0,
  SQW_EINVAL = 1,    /* invalid argument: out of range, NaN, Inf, NULL  */
  SQW_ENOSOL = 2,    /* no solution exists (e.g. no steady state at T)  */
  SQW_ENOCONV = 3,   /* a numerical method did not reach its tolerance  */
  SQW_ENOMEM = 4,    /* out of memory                                   */
  SQW_ERANGE = 5     /* result not representable (overflow/underflow)   */
};

/* A short, static, English description of a status code. */
SQW_API const char *sqw_strerror(int status);

/* Filled by a failing call when the caller passes one.  `message` names
 * the parameter and the accepted range, e.g.
 * "lambda = 0.9 is out of range: need lambda > 1". */
typedef struct sqw_error {
  int status;
  char message[256];
} sqw_error;

/* ------------------------------------------------------------------ */
/* Parameters and model                                                */
/* ------------------------------------------------------------------ */

/* Prefactor K12 of the nu12 integral (PHYSICS.md section 3). */
typedef enum sqw_nu12_convention {
  SQW_NU12_PRINTED = 0,  /* K12 = 2/5, as printed in the paper (default) */
  SQW_NU12_DERIVED = 1   /* K12 = 1/5, first order in delta of Eq. (nu)  */
} sqw_nu12_convention;

typedef struct sqw_params {
  double e;                  /* restitution coefficient, 0 < e <= 1      */
  double lambda;             /* well range / diameter, lambda > 1        */
  double phi;                /* packing fraction, 0 < phi < 0.5          */
  sqw_nu12_convention nu12;  /* K12 convention                           */
} sqw_params;

/* The paper's parameters: e = 0.99, lambda = 1.5, phi = 0.01, printed. */
SQW_API void sqw_params_default(sqw_params *p);

/* Checks every field; SQW_OK or SQW_EINVAL with the parameter named. */
SQW_API int sqw_params_check(const sqw_params *p, sqw_error *err);

typedef struct sqw_model sqw_model;

/* Creates an immutable model for `p` (copied).  *out is NULL on failure. */
SQW_API int sqw_model_new(const sqw_params *p, sqw_model **out,
                          sqw_error *err);
/* Frees a model; NULL is a no-op. */
SQW_API void sqw_model_free(sqw_model *m);
/* The parameters the model was created with. */
SQW_API int sqw_model_params(const sqw_model *m, sqw_params *out,
                             sqw_error *err);

/* ------------------------------------------------------------------ */
/* Reduced collision integrals (PHYSICS.md section 3)                  */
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

/* zeta1 by 2D quadrature of its definition instead of the closed form:
 * the test oracle of the closed form. */
SQW_API int sqw_zeta1_quadrature(const sqw_model *m, double T, sqw_fn3 *out,
                                 sqw_error *err);

/* ------------------------------------------------------------------ */
/* Rates (PHYSICS.md section 4)                                        */
/* ------------------------------------------------------------------ */

/* nu*(T) and zeta*(T) in units of 1/t0, with first and second T-derivatives:
 *   zeta* = delta Pn T^(-5/2) zeta1,  nu* = Pn T^(-7/2) [nu0 + delta (nu11 + nu12)]
 * with delta = 1 - e and Pn = n* sqrt(pi), n* = 6 phi/pi.  nu* can be
 * negative at low T (the first-order theory leaves its range): reported
 * as it is. */
typedef struct sqw_rates {
  sqw_fn3 nu, zeta;
} sqw_rates;

SQW_API int sqw_rates_eval(const sqw_model *m, double T, sqw_rates *out,
                           sqw_error *err);

/* ------------------------------------------------------------------ */
/* Hard-sphere (Bagnold) reference (PHYSICS.md section 8)              */
/* ------------------------------------------------------------------ */

/* Santos et al. (2004) exact Grad results for inelastic hard spheres at
 * shear rate gammadot: temperature T, viscosity eta, temperature difference
 * dT.  Needs e < 1 (at e = 1 nothing balances the shear heating:
 * SQW_ENOSOL) and gammadot > 0 finite. */
typedef struct sqw_bagnold {
  double gammadot, T, eta, dT;
} sqw_bagnold;

SQW_API int sqw_bagnold_eval(const sqw_model *m, double gammadot,
                             sqw_bagnold *out, sqw_error *err);

#ifdef __cplusplus
}
#endif

#endif /* SQWELL_H */
