/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test_error_fields.c - a failure's structured fields (param, index, value,
 * the accepted interval) say what its message says, so that programs never
 * parse the message; and every field is rewritten by each failure. */
#include <math.h>
#include <string.h>

#include "harness.h"
#include "sqwell.h"
#include "sqwell_cluster.h"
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
  /* what sqw_md_new refuses, sqw_md_params_check refuses too (it passed
   * e = 1 with the default T0, and a phi whose Bagnold T0 is past 1e12) */
  {
    sqw_md_params_default(&q);
    q.cells = 3, q.e = 1;
    sqw_md *md0 = NULL;
    int s1 = sqw_md_params_check(&q, &err);
    CHECK(s1 == SQW_EINVAL && strcmp(err.param, "e") == 0, "md e = 1, default T0: %d '%s'", s1,
          err.param);
    CHECK(sqw_md_new(&q, &md0, NULL) == SQW_EINVAL && md0 == NULL, "md_new agrees");
    sqw_md_params_default(&q);
    q.phi = 1e-12;
    s1 = sqw_md_params_check(&q, &err);
    CHECK(s1 == SQW_EINVAL && strstr(err.message, "1e+12"), "md phi 1e-12, default T0: %d %s", s1,
          err.message);
    CHECK(sqw_md_new(&q, &md0, NULL) == SQW_EINVAL && md0 == NULL, "md_new agrees at phi 1e-12");
  }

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

  /* the series' refusals carry their interval too (lo/hi were NAN) */
  double x[8] = {1, 2, 3, 4, 5, 6, 7, 8};
  sqw_series_stats ss;
  memset(&err, 0x5a, sizeof err);
  expect(&err, sqw_series_stats_eval(x, 1, 0, &ss, &err), "series n 1", "n", -1, 1, 2, INFINITY);
  CHECK(err.lo_closed == 1, "series n: n >= 2 is closed");
  memset(&err, 0x5a, sizeof err);
  expect(&err, sqw_series_stats_eval(x, 8, 7, &ss, &err), "series discard 7", "discard", -1, 7,
         0, 6);
  CHECK(err.lo_closed == 1 && err.hi_closed == 1, "series discard: [0, n - 2]");
  x[3] = 1e200;
  memset(&err, 0x5a, sizeof err);
  expect(&err, sqw_series_stats_eval(x, 8, 0, &ss, &err), "series x 1e200", "x", 3, 1e200,
         -SQW_SERIES_X_MAX, SQW_SERIES_X_MAX);
  x[3] = NAN;
  size_t dsc;
  memset(&err, 0x5a, sizeof err);
  expect(&err, sqw_series_discard_find(x, 8, &dsc, &err), "series x NaN", "x", 3, NAN,
         -SQW_SERIES_X_MAX, SQW_SERIES_X_MAX);

  /* every SQW_EINVAL names its parameter in err->param (red team 6: these
   * left it "" though the message named the file, the window or the
   * counts) */
  {
    const char *const paths[3] = {"/nonexistent/x.ck", "/etc/passwd", "/tmp"};
    sqw_md *md = NULL;
    for (int k = 0; k < 3; k++) {
      memset(&err, 0x5a, sizeof err);
      st = sqw_md_checkpoint_read(paths[k], &md, &err);
      CHECK(st == SQW_EINVAL && strcmp(err.param, "path") == 0 && err.index == -1,
            "checkpoint read %s: %d param '%s'", paths[k], st, err.param);
    }
    sqw_md_params_default(&q);
    q.cells = 2;
    CHECK_OK(sqw_md_new(&q, &md, NULL));
    memset(&err, 0x5a, sizeof err);
    st = sqw_md_checkpoint_write(md, NULL, NULL, 0, "/nonexistent/x.ck", &err);
    CHECK(st == SQW_EINVAL && strcmp(err.param, "path") == 0, "checkpoint write: %d param '%s'",
          st, err.param);
    sqw_md_window w;
    memset(&err, 0x5a, sizeof err);
    st = sqw_md_window_get(md, &w, &err); /* nothing advanced: an empty window */
    CHECK(st == SQW_EINVAL && strcmp(err.param, "md") == 0, "empty window: %d param '%s'", st,
          err.param);
    sqw_md_free(md);
  }
  {
    double t[4] = {1, 2, 3, 4}, M2[4] = {1, 2, 3, 4}, counts[8] = {0, 5, 0, 0, 0, 0, 0, 0};
    sqw_fit_m2_opts fo;
    memset(&fo, 0, sizeof fo);
    fo.t_lo = 10, fo.t_hi = 20; /* no point inside */
    sqw_fit_m2_result fr;
    memset(&err, 0x5a, sizeof err);
    st = sqw_fit_m2(t, M2, 4, &fo, &fr, &err);
    CHECK(st == SQW_EINVAL && strcmp(err.param, "t_lo") == 0, "empty fit window: %d param '%s'",
          st, err.param);
    sqw_fit_powerlaw_result pr;
    memset(&err, 0x5a, sizeof err);
    st = sqw_fit_powerlaw_ml(counts, 8, 1, 6, &pr, &err);
    CHECK(st == SQW_EINVAL && strcmp(err.param, "counts") == 0, "one bin: %d param '%s'", st,
          err.param);
    memset(&err, 0x5a, sizeof err);
    st = sqw_fit_powerlaw(counts, 8, 1, 6, &pr, &err);
    CHECK(st == SQW_EINVAL && strcmp(err.param, "counts") == 0, "one bin (least squares): %d "
          "param '%s'", st, err.param);
    /* distinct times 1e-300 apart are no "same time" (the sum of squares
     * underflowed): a fit, or SQW_ERANGE naming the output that overflows */
    double tt[4] = {0, 1e-300, 2e-300, 3e-300}, tu[4] = {0, 1e-150, 2e-150, 3e-150},
           Mu[4] = {1, 1 / (1 - 1e-7), 1 / (1 - 2e-7), 1 / (1 - 3e-7)};
    fo.t_lo = 0, fo.t_hi = 1;
    st = sqw_fit_m2(tt, M2, 4, &fo, &fr, &err);
    CHECK(st == SQW_ERANGE, "t 1e-300 apart: %d %s", st, err.message);
    /* no -0 in what is printed: a range "need -0 <= Pxy0 <= 0", a flat
     * power law's beta */
    sqw_evolve_opts eo = {0};
    eo.gammadot = 0.1, eo.T0 = 1, eo.dP0 = 3, eo.Pxy0 = NAN, eo.tmax = 1;
    st = sqw_evolve_opts_check(&eo, &err);
    CHECK(st == SQW_EINVAL && err.lo == 0 && !signbit(err.lo) &&
              strstr(err.message, "need 0 <= Pxy0 <= 0"),
          "Pxy0's range at Pyy = 0: %s", err.message);
    double flat[8] = {0, 3, 3, 3, 0, 0, 0, 0};
    CHECK(sqw_fit_powerlaw(flat, 8, 1, 3, &pr, NULL) == SQW_OK && pr.beta == 0 &&
              !signbit(pr.beta),
          "a flat law's beta %g", pr.beta);
    /* the reasons said are the real ones (red team 7): an M2 past a double
     * before the gel time is not "at or past the gel time"; K0 M2_0 past
     * DBL_MAX has no gel time; counts each finite whose total is not */
    double M2v, tg;
    st = sqw_smol_product_M2(1e-308, 1e308, 0.99999, &M2v, &tg, &err);
    CHECK(st == SQW_ERANGE && strstr(err.message, "before the gel time"), "M2 past a double: %s",
          err.message);
    st = sqw_smol_product_M2(1.7e308, 1.7e308, 0, &M2v, &tg, &err);
    CHECK(st == SQW_ERANGE && strstr(err.message, "not representable"), "no gel time: %s",
          err.message);
    double huge[6] = {0, 1e308, 1e308, 1e308, 1e308, 1e308};
    st = sqw_fit_powerlaw_ml(huge, 6, 1, 5, &pr, &err);
    CHECK(st == SQW_EINVAL && strcmp(err.param, "counts") == 0 &&
              strstr(err.message, "total over [kmin, kmax] = [1, 5] is past the largest double"),
          "counts whose total overflows: %s", err.message);
    st = sqw_fit_m2(tu, Mu, 4, &fo, &fr, &err);
    CHECK(st == SQW_OK && fabs(fr.K0 / 1e143 - 1) < 1e-6, "t 1e-150 apart: %d K0 %g %s", st,
          fr.K0, err.message);
  }
}
