/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test_error_fields.c - a failure's structured fields (param, index, value,
 * the accepted interval) say what its message says, so that programs never
 * parse the message; and every field is rewritten by each failure. */
#include <math.h>
#include <string.h>

#include "harness.h"
#include "sqwell_md.h"

/* err's fields against the expected ones (lo/hi NAN: no interval) */
static void expect(const sqw_error *err, int st, const char *what, const char *param,
                   long long index, double value, double lo, double hi) {
  CHECK(st == SQW_EINVAL && err->status == SQW_EINVAL, "%s: status %d", what, st);
  CHECK(strcmp(err->param, param) == 0, "%s: param '%s', want '%s'", what, err->param, param);
  CHECK(err->index == index, "%s: index %lld, want %lld", what, err->index, index);
  CHECK(isnan(value) ? isnan(err->value) : err->value == value, "%s: value %.17g, want %.17g",
        what, err->value, value);
  CHECK(isnan(lo) ? isnan(err->lo) : err->lo == lo, "%s: lo %.17g, want %.17g", what, err->lo, lo);
  CHECK(isnan(hi) ? isnan(err->hi) : err->hi == hi, "%s: hi %.17g, want %.17g", what, err->hi, hi);
  /* the message, for people, names the same parameter */
  CHECK(strstr(err->message, param) != NULL, "%s: message '%s' lacks '%s'", what, err->message,
        param);
  for (int i = 0; i < SQW_RESERVED; i++) CHECK(err->reserved[i] == 0, "%s: reserved", what);
}

void suite_error_fields(void) {
  sqw_params p;
  sqw_model *m = NULL;
  sqw_error err;
  memset(&err, 0x5a, sizeof err); /* garbage: each field must be written */

  sqw_params_default(&p);
  p.lambda = 0.9;
  expect(&err, sqw_model_new(&p, &m, &err), "lambda 0.9", "lambda", -1, 0.9, SQW_LAMBDA_MIN,
         SQW_LAMBDA_MAX);
  CHECK(err.lo_closed == 1 && err.hi_closed == 1, "lambda's interval closed");

  sqw_params_default(&p);
  p.e = 1.5;
  expect(&err, sqw_model_new(&p, &m, &err), "e 1.5", "e", -1, 1.5, 0, 1);
  CHECK(err.lo_closed == 0 && err.hi_closed == 1, "e's interval (0, 1]");

  sqw_params_default(&p);
  p.phi = NAN;
  expect(&err, sqw_model_new(&p, &m, &err), "phi NaN", "phi", -1, NAN, SQW_PHI_MIN, 0.5);

  sqw_params_default(&p);
  p.reserved[2] = 7;
  expect(&err, sqw_model_new(&p, &m, &err), "reserved", "params.reserved", 2, 7, NAN, NAN);

  /* a NULL pointer: the parameter named, no value */
  expect(&err, sqw_model_new(NULL, &m, &err), "NULL params", "params", -1, NAN, NAN, NAN);

  sqw_params_default(&p);
  p.method = (sqw_method)9;
  expect(&err, sqw_model_new(&p, &m, &err), "method 9", "method", -1, 9, NAN, NAN);

  /* md's parameters go through the same path */
  sqw_md_params q;
  sqw_md_params_default(&q);
  q.e = -1;
  expect(&err, sqw_md_params_check(&q, &err), "md e", "e", -1, -1, 0, 1);

  /* a failure without a parameter clears the fields of the one before */
  sqw_params_default(&p);
  p.e = 1.5;
  sqw_model_new(&p, &m, &err);
  sqw_params_default(&p);
  CHECK(sqw_model_new(&p, &m, NULL) == SQW_OK, "default model");
  sqw_steady s;
  int st = sqw_steady_eval(m, 1e-9, &s, &err); /* below SQW_T_MIN: names T */
  CHECK(st == SQW_EINVAL && strcmp(err.param, "T") == 0 && err.value == 1e-9 &&
            err.lo == SQW_T_MIN,
        "steady T 1e-9: status %d param '%s'", st, err.param);
  sqw_model_free(m);
}
