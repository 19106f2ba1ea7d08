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
  p->hardcore = SQW_HARDCORE_FIRST_ORDER;
  p->density = SQW_DENSITY_DILUTE;
  for (int i = 0; i < SQW_RESERVED - 1; i++) p->reserved[i] = 0;
}

SQW_API int sqw_params_check(const sqw_params *p, sqw_error *err) {
  int st;
  if ((st = sqwi_check_ptr(err, "params", p))) return st;
  if ((st = sqwi_check_reserved_n(err, "params", p->reserved, SQW_RESERVED - 1))) return st;
  if ((st = sqwi_check_range(err, "e", p->e, 0, SQWI_OPEN, 1, SQWI_CLOSED))) return st;
  if ((st = sqwi_check_range(err, "lambda", p->lambda, SQW_LAMBDA_MIN, SQWI_CLOSED, SQW_LAMBDA_MAX, SQWI_CLOSED)))
    return st;
  if ((st = sqwi_check_range(err, "phi", p->phi, SQW_PHI_MIN, SQWI_CLOSED, SQWI_PHI_MAX, SQWI_OPEN))) return st;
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
  if (p->hardcore != SQW_HARDCORE_FIRST_ORDER && p->hardcore != SQW_HARDCORE_EXACT)
    return sqwi_fail_param(err, SQW_EINVAL, "hardcore", -1, (double)p->hardcore,
                    "hardcore = %d is not a hard-core model: need "
                    "SQW_HARDCORE_FIRST_ORDER (0) or SQW_HARDCORE_EXACT (1)",
                    (int)p->hardcore);
  if (p->density != SQW_DENSITY_DILUTE && p->density != SQW_DENSITY_ENSKOG)
    return sqwi_fail_param(err, SQW_EINVAL, "density", -1, (double)p->density,
                    "density = %d is not a density model: need "
                    "SQW_DENSITY_DILUTE (0) or SQW_DENSITY_ENSKOG (1)",
                    (int)p->density);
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
  int exact = p->hardcore == SQW_HARDCORE_EXACT;
  m->zfac = exact ? (1 + p->e) / 2 : 1;
  m->hs2 = exact ? -m->delta * m->delta / 4 : 0;
  m->chi = p->density == SQW_DENSITY_ENSKOG ? sqwi_chi_cs(p->phi) : 1;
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
  if ((st = sqwi_check_ptr(err, "out", out))) return st; /* *out untouched on failure */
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
  if ((st = sqwi_check_ptr(err, "out", out))) return st; /* *out untouched on failure */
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
  /* and says so: sqw_model_params_get reports the path the model takes */
  sqw_model *m;
  if ((st = sqwi_model_alloc(p, &m, err))) return st;
  m->p.method = SQW_METHOD_PLAIN;
  *out = m;
  return SQW_OK;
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

int sqwi_check_dilute(sqw_error *err, const sqw_model *m, const char *fn) {
  if (m->p.density == SQW_DENSITY_DILUTE) return SQW_OK;
  return sqwi_fail_param(err, SQW_EINVAL, "density", -1, (double)m->p.density,
                        "density = %d (Enskog): %s is the dilute theory's; an Enskog "
                        "model's steady states are sqw_enskog_eval and sqw_enskog_find",
                        (int)m->p.density, fn);
}
