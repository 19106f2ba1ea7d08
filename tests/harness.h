/* SPDX-License-Identifier: GPL-3.0-or-later */
/* harness.h - a minimal test harness: counts checks, reports failures.
 *
 * Two kinds of checks are counted apart, so that the summary says what
 * its number means:
 *   CHECK, CHECK_REL          against something independent of the code
 *                             under test (a closed form, an exact limit,
 *                             an independent integration, a conservation
 *                             law, a committed reference value);
 *   CHECK_SELF, CHECK_REL_SELF the library against itself (fast path
 *                             against plain path, one API against
 *                             another, a status or contract check).
 * A suite listed in test_main.c's self_suites counts all of its checks as
 * CHECK_SELF. */
#ifndef SQW_HARNESS_H
#define SQW_HARNESS_H

#include <math.h>
#include <stdio.h>

extern int h_pass, h_fail;           /* every check                     */
extern int h_self_pass, h_self_fail; /* of them, self-consistency ones  */

#define CHECK_KIND_(self, cond, ...)                              \
  do {                                                            \
    if (cond) {                                                   \
      h_pass++;                                                   \
      h_self_pass += (self);                                      \
    } else {                                                      \
      h_fail++;                                                   \
      h_self_fail += (self);                                      \
      fprintf(stderr, "FAIL %s:%d: ", __FILE__, __LINE__);        \
      fprintf(stderr, __VA_ARGS__);                               \
      fputc('\n', stderr);                                        \
    }                                                             \
  } while (0)

#define CHECK(cond, ...) CHECK_KIND_(0, cond, __VA_ARGS__)
#define CHECK_SELF(cond, ...) CHECK_KIND_(1, cond, __VA_ARGS__)

/* A call whose status must be SQW_OK before its outputs are read. */
#define CHECK_OK(call) CHECK_SELF((call) == SQW_OK, "%s", #call)

/* Relative difference, safe for b = 0. */
static inline double rel_diff(double a, double b) {
  double s = fabs(b) > 0 ? fabs(b) : 1;
  return fabs(a - b) / s;
}

#define CHECK_REL_KIND_(self, a, b, tol, ...)                              \
  do {                                                                     \
    double a_ = (a), b_ = (b), r_ = rel_diff(a_, b_);                      \
    if (r_ <= (tol) && isfinite(a_)) {                                     \
      h_pass++;                                                            \
      h_self_pass += (self);                                               \
    } else {                                                               \
      h_fail++;                                                            \
      h_self_fail += (self);                                               \
      fprintf(stderr, "FAIL %s:%d: got %.17g want %.17g (rel %.2e > %.1e): ", \
              __FILE__, __LINE__, a_, b_, r_, (double)(tol));              \
      fprintf(stderr, __VA_ARGS__);                                        \
      fputc('\n', stderr);                                                 \
    }                                                                      \
  } while (0)

#define CHECK_REL(a, b, tol, ...) CHECK_REL_KIND_(0, a, b, tol, __VA_ARGS__)
#define CHECK_REL_SELF(a, b, tol, ...) CHECK_REL_KIND_(1, a, b, tol, __VA_ARGS__)

/* The last of n stored points, or NaN when there is none (a failed call
 * leaves n as it was: initialise it to 0 before the call). */
#define LAST_OR_NAN(arr, n, cap, field) \
  ((n) >= 1 && (n) <= (cap) ? (arr)[(n) - 1].field : NAN)

/* Richardson-extrapolated central difference of samples f(x -+ h) and
 * f(x -+ h/2): error O(h^4). */
static inline double fd_richardson(double fm, double fp, double fm2,
                                   double fp2, double h) {
  double d1 = (fp - fm) / (2 * h), d2 = (fp2 - fm2) / h;
  return (4 * d2 - d1) / 3;
}

#include "sqwell.h"

/* The paper's defaults but for the given fields (test_main.c). */
sqw_params test_params(double e, double lambda, double phi,
                       sqw_nu12_convention nu12);
/* A model with the paper's defaults but for the given fields; checks that
 * creation succeeds (test_main.c). */
/* SQW_TEST_SCALE=K (0.01 ... 1, default 1) thins the sampled points of the
 * long accuracy sweeps (random doubles of the fmt suite, temperatures of
 * fast against plain): make check-valgrind uses 0.05, since memcheck needs
 * the code paths, not the coverage, and runs ~50 times slower.  n scaled,
 * at least `least`. */
long test_scaled(long n, long least);
sqw_model *test_model(double e, double lambda, double phi,
                      sqw_nu12_convention nu12, sqw_method method);
/* The same for parameters filled by the caller (the options test_model
 * does not take: hardcore, density). */
sqw_model *test_model_of(const sqw_params *p);

/* Every suite is a void function registered in test_main.c. */
void suite_geometry(void);
void suite_transients(void);
void suite_integrals(void);
void suite_rates(void);
void suite_hardcore(void); /* test_hardcore.c */
void suite_enskog(void);   /* test_enskog.c */
void suite_folds(void);
void suite_abi(void);
void suite_errors(void);
void suite_error_fields(void);
void suite_rheology(void);
void suite_fastpath(void);
void suite_evolve(void);
void suite_threads(void);
void suite_extremes(void);
void suite_md(void);
void suite_md_threads(void);
void suite_md_stats(void);
void suite_md_exact(void);
/* test_md.c: the SQW_MD_SCALE factor of the MD run lengths. */
double md_test_scale(void);
void suite_cluster(void);
void suite_cluster_theory(void);
void suite_tables(void);
void suite_fmt(void); /* cli/fmt.c */

#endif
