/* SPDX-License-Identifier: GPL-3.0-or-later */
/* model.c - parameters and the immutable model object. */
#include <math.h>
#include <stdlib.h>

#include "internal.h"

SQW_API void sqw_params_default(sqw_params *p) {
  if (!p) return;
  p->e = 0.99;
  p->lambda = 1.5;
  p->phi = 0.01;
  p->nu12 = SQW_NU12_PRINTED;
  p->method = SQW_METHOD_FAST;
  for (int i = 0; i < SQW_RESERVED; i++) p->reserved[i] = 0;
}

SQW_API int sqw_params_check(const sqw_params *p, sqw_error *err) {
  int st;
  if ((st = sqwi_check_ptr(err, "params", p))) return st;
  if ((st = sqwi_check_reserved(err, "params", p->reserved))) return st;
  if ((st = sqwi_check_range(err, "e", p->e, 0, SQWI_OPEN, 1, SQWI_CLOSED))) return st;
  if ((st = sqwi_check_range(err, "lambda", p->lambda, SQW_LAMBDA_MIN, SQWI_CLOSED, SQW_LAMBDA_MAX, SQWI_CLOSED)))
    return st;
  if ((st = sqwi_check_range(err, "phi", p->phi, SQW_PHI_MIN, SQWI_CLOSED, 0.5, SQWI_OPEN))) return st;
  if (p->nu12 != SQW_NU12_PRINTED && p->nu12 != SQW_NU12_DERIVED)
    return sqwi_fail_param(err, SQW_EINVAL, "nu12", -1, (double)p->nu12,
                    "nu12 = %d is not a convention: need SQW_NU12_PRINTED (0) "
                    "or SQW_NU12_DERIVED (1)",
                    (int)p->nu12);
  if (p->method != SQW_METHOD_FAST && p->method != SQW_METHOD_PLAIN)
    return sqwi_fail_param(err, SQW_EINVAL, "method", -1, (double)p->method,
                    "method = %d is not a method: need SQW_METHOD_FAST (0) "
                    "or SQW_METHOD_PLAIN (1)",
                    (int)p->method);
  return SQW_OK;
}

int sqwi_model_alloc(const sqw_params *p, sqw_model **out, sqw_error *err) {
  int st;
  if ((st = sqw_params_check(p, err)) || (st = sqwi_check_lambda(err, p->lambda)))
    return st;
  sqw_model *m = malloc(sizeof *m);
  if (!m) return sqwi_fail(err, SQW_ENOMEM, "model: out of memory");
  m->p = *p;
  m->delta = 1 - p->e;
  m->lambda2 = p->lambda * p->lambda;
  m->cl2 = sqwi_cl2(p->lambda);
  m->cl = sqrt(m->cl2);
  m->nstar = 6 * p->phi / M_PI;
  m->Pn = m->nstar * sqrt(M_PI);
  m->K12 = p->nu12 == SQW_NU12_PRINTED ? 2.0 / 5.0 : 1.0 / 5.0;
  m->fast = NULL;
  m->tables = NULL;
  m->nu = NULL;
  atomic_init(&m->land, NULL);
  *out = m;
  return SQW_OK;
}

SQW_API int sqw_model_new_with_tables(const sqw_params *p, sqw_tables *t,
                                      sqw_model **out, sqw_error *err) {
  int st;
  if ((st = sqwi_check_ptr(err, "out", out))) return st;
  *out = NULL;
  if ((st = sqwi_check_ptr(err, "tables", t))) return st;
  if ((st = sqw_params_check(p, err))) return st;
  double tl = 0;
  sqw_tables_lambda_get(t, &tl, NULL);
  if (p->method == SQW_METHOD_FAST && p->lambda != tl)
    return sqwi_fail_param(err, SQW_EINVAL, "lambda", -1, (double)(p->lambda),
                    "lambda = %.17g does not match the tables' lambda = %.17g",
                    p->lambda, tl);
  sqw_model *m;
  if ((st = sqwi_model_alloc(p, &m, err))) return st;
  if (p->method == SQW_METHOD_FAST) {
    /* the three kernels' series added into one for nu*: what one T costs */
    double w[3];
    for (int k = 0; k < 3; k++)
      w[k] = sqwi_kernel_prefactor(m, (sqwi_kernel)(SQWI_K_NU0 + k)) * (k ? m->delta : 1);
    m->nu = malloc(sizeof *m->nu);
    if (!m->nu || (st = sqwi_fast_nu_series(sqwi_tables_fast(t), w, m->nu))) {
      sqw_model_free(m);
      return sqwi_fail(err, SQW_ENOMEM, "model: out of memory");
    }
    m->tables = sqwi_tables_retain(t);
    m->fast = sqwi_tables_fast(t);
  }
  *out = m;
  return SQW_OK;
}

SQW_API int sqw_model_new(const sqw_params *p, sqw_model **out,
                          sqw_error *err) {
  int st;
  if ((st = sqwi_check_ptr(err, "out", out))) return st;
  *out = NULL;
  if ((st = sqw_params_check(p, err)) || (st = sqwi_check_lambda(err, p->lambda)))
    return st;
  sqw_tables *t = NULL;
  sqw_error terr;
  /* Where the tables cannot reach their tolerance (lambda very close to
   * 1) the model keeps the plain path: slower, never less accurate. */
  if (p->method == SQW_METHOD_FAST && (st = sqw_tables_new(p->lambda, &t, &terr)) &&
      st != SQW_ENOCONV) {
    if (err) *err = terr;
    return st;
  }
  if (t) {
    st = sqw_model_new_with_tables(p, t, out, err);
    sqw_tables_free(t); /* the model holds its own reference */
    return st;
  }
  return sqwi_model_alloc(p, out, err);
}

SQW_API void sqw_model_free(sqw_model *m) {
  if (!m) return;
  sqw_tables_free(m->tables);
  if (m->nu) sqwi_chebtab_free(m->nu);
  free(m->nu);
  free(atomic_load(&m->land)); /* one block (folds.c) */
  free(m);
}

SQW_API int sqw_model_params_get(const sqw_model *m, sqw_params *out,
                             sqw_error *err) {
  int st;
  if ((st = sqwi_check_ptr(err, "model", m))) return st;
  if ((st = sqwi_check_ptr(err, "out", out))) return st;
  *out = m->p;
  return SQW_OK;
}
