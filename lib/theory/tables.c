/* SPDX-License-Identifier: GPL-3.0-or-later */
/* tables.c - shared collision tables: the owner of one lambda's fast-path
 * numbers (fastpath.c), reference counted so that any number of models,
 * in any number of threads, can share them.
 *
 * The numbers are written once, before the object is returned, and only
 * read afterwards; the count is the only thing that changes, and it is
 * atomic.  The last reference to go frees the numbers: acq_rel on the
 * decrement orders every reader's last use before the free. */
#include <math.h>
#include <stdatomic.h>
#include <stdlib.h>

#include "internal.h"

struct sqw_tables {
  atomic_long refs;
  double lambda;
  sqwi_fast *fast;
};

SQW_API int sqw_tables_new(double lambda, sqw_tables **out, sqw_error *err) {
  int st;
  if ((st = sqwi_check_ptr(err, "out", out))) return st; /* *out untouched on failure */
  if ((st = sqwi_check_range(err, "lambda", lambda, SQW_LAMBDA_MIN, SQWI_CLOSED, SQW_LAMBDA_MAX, SQWI_CLOSED)) ||
      (st = sqwi_check_lambda(err, lambda)))
    return st;
  sqw_tables *t = malloc(sizeof *t);
  if (!t) return sqwi_fail(err, SQW_ENOMEM, "tables: out of memory");
  if ((st = sqwi_fast_build(lambda, &t->fast, NULL))) {
    free(t);
    if (st == SQW_ENOCONV)
      return sqwi_fail(err, st,
                      "tables for lambda = %.17g cannot reach their tolerance: "
                      "use SQW_METHOD_PLAIN",
                      lambda);
    return sqwi_fail(err, st, "tables: %s", sqw_strerror(st));
  }
  atomic_init(&t->refs, 1);
  t->lambda = lambda;
  *out = t;
  return SQW_OK;
}

int sqwi_check_lambda(sqw_error *err, double lambda) {
  double lm1 = (lambda - 1) * (lambda + 1); /* lambda^2 - 1, exact-ish */
  if (!(lm1 > 0) || !isfinite(sqwi_cl2(lambda)) || !isfinite(lambda * lambda))
    return sqwi_fail_param(err, SQW_EINVAL, "lambda", -1, (double)(lambda),
                    "lambda = %.17g is out of range: need 1 < lambda with "
                    "lambda^2 - 1 representable",
                    lambda);
  return SQW_OK;
}

sqw_tables *sqwi_tables_retain(sqw_tables *t) {
  atomic_fetch_add_explicit(&t->refs, 1, memory_order_relaxed);
  return t;
}

SQW_API void sqw_tables_free(sqw_tables *t) {
  if (!t) return;
  if (atomic_fetch_sub_explicit(&t->refs, 1, memory_order_acq_rel) != 1) return;
  sqwi_fast_free(t->fast);
  free(t);
}

SQW_API int sqw_tables_lambda_get(const sqw_tables *t, double *lambda,
                              sqw_error *err) {
  int st;
  if ((st = sqwi_check_ptr(err, "tables", t))) return st;
  if ((st = sqwi_check_ptr(err, "lambda", lambda))) return st;
  *lambda = t->lambda;
  return SQW_OK;
}

const sqwi_fast *sqwi_tables_fast(const sqw_tables *t) { return t->fast; }
