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
  if ((st = sqw_check_ptr(err, "params", p))) return st;
  if ((st = sqw_check_reserved(err, "params", p->reserved))) return st;
  if ((st = sqw_check_range(err, "e", p->e, 0, 0, 1, 1))) return st;
  if ((st = sqw_check_range(err, "lambda", p->lambda, SQW_LAMBDA_MIN, 1, SQW_LAMBDA_MAX, 1)))
    return st;
  if ((st = sqw_check_range(err, "phi", p->phi, SQW_PHI_MIN, 1, 0.5, 0))) return st;
  if (p->nu12 != SQW_NU12_PRINTED && p->nu12 != SQW_NU12_DERIVED)
    return sqw_fail(err, SQW_EINVAL,
                    "nu12 = %d is not a convention: need SQW_NU12_PRINTED (0) "
                    "or SQW_NU12_DERIVED (1)",
                    (int)p->nu12);
  if (p->method != SQW_METHOD_FAST && p->method != SQW_METHOD_PLAIN)
    return sqw_fail(err, SQW_EINVAL,
                    "method = %d is not a method: need SQW_METHOD_FAST (0) "
                    "or SQW_METHOD_PLAIN (1)",
                    (int)p->method);
  return SQW_OK;
}

SQW_API int sqw_model_new(const sqw_params *p, sqw_model **out,
                          sqw_error *err) {
  int st;
  if ((st = sqw_check_ptr(err, "out", out))) return st;
  *out = NULL;
  if ((st = sqw_params_check(p, err))) return st;
  double lm1 = (p->lambda - 1) * (p->lambda + 1); /* lambda^2 - 1, exact-ish */
  if (!(lm1 > 0) || !isfinite(2.0 / lm1) || !isfinite(p->lambda * p->lambda))
    return sqw_fail(err, SQW_EINVAL,
                    "lambda = %.17g is out of range: need 1 < lambda with "
                    "lambda^2 - 1 representable",
                    p->lambda);
  sqw_model *m = malloc(sizeof *m);
  if (!m) return sqw_fail(err, SQW_ENOMEM, "model: out of memory");
  m->p = *p;
  m->delta = 1 - p->e;
  m->lambda2 = p->lambda * p->lambda;
  m->cl2 = 2.0 / lm1;
  m->cl = sqrt(m->cl2);
  m->nstar = 6 * p->phi / M_PI;
  m->Pn = m->nstar * sqrt(M_PI);
  m->K12 = p->nu12 == SQW_NU12_PRINTED ? 2.0 / 5.0 : 1.0 / 5.0;
  m->fast = NULL;
  atomic_init(&m->land, NULL);
  /* Where the tables cannot reach their tolerance (lambda very close to
   * 1) the model keeps the plain path: slower, never less accurate. */
  if (p->method == SQW_METHOD_FAST && (st = sqw_fast_build(m, NULL)) &&
      st != SQW_ENOCONV) {
    free(m);
    return sqw_fail(err, st, "model: %s", sqw_strerror(st));
  }
  *out = m;
  return SQW_OK;
}

SQW_API void sqw_model_free(sqw_model *m) {
  if (!m) return;
  sqw_fast_free(m->fast);
  free(atomic_load(&m->land)); /* one block (folds.c) */
  free(m);
}

SQW_API int sqw_model_params(const sqw_model *m, sqw_params *out,
                             sqw_error *err) {
  int st;
  if ((st = sqw_check_ptr(err, "model", m))) return st;
  if ((st = sqw_check_ptr(err, "out", out))) return st;
  *out = m->p;
  return SQW_OK;
}
