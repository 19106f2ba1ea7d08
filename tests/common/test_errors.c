/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test_errors.c - bad input gets SQW_EINVAL and a message naming the
 * parameter; never an abort (GSL's default handler stays installed). */
#include <math.h>
#include <string.h>

#include "harness.h"
#include "internal.h"
#include "sqwell_md.h"

#define CHECK_EINVAL(call, param)                                            \
  do {                                                                       \
    sqw_error err_ = {0};                                                \
    int st_ = (call);                                                        \
    CHECK(st_ == SQW_EINVAL && err_.status == SQW_EINVAL &&                  \
              strstr(err_.message, param) != NULL,                           \
          "%s: status %d message '%s'", #call, st_, err_.message);           \
  } while (0)

static void bad_params(void) {
  const double bad_e[] = {0, -0.5, 1.0000001, NAN, INFINITY, -INFINITY, 1e300};
  const double bad_lambda[] = {1, 0.5, -2, NAN, INFINITY, 1 + 1e-17, 1 + 1e-12, 1.0000999, 1e200};
  const double bad_phi[] = {0, 0.5, -0.1, NAN, INFINITY, 0.6, -INFINITY};
  for (int i = 0; i < 7; i++) {
    sqw_params p;
    sqw_model *m = (sqw_model *)&p; /* must be kept on failure (sqwell.h) */
    sqw_params_default(&p);
    p.e = bad_e[i];
    CHECK_EINVAL(sqw_model_new(&p, &m, &err_), "e");
    CHECK(m == (sqw_model *)&p, "out kept");
    sqw_params_default(&p);
    p.lambda = bad_lambda[i];
    CHECK_EINVAL(sqw_model_new(&p, &m, &err_), "lambda");
    sqw_params_default(&p);
    p.phi = bad_phi[i];
    CHECK_EINVAL(sqw_model_new(&p, &m, &err_), "phi");
  }
  sqw_params p;
  sqw_params_default(&p);
  p.nu12 = (sqw_nu12_convention)7;
  sqw_model *m;
  CHECK_EINVAL(sqw_model_new(&p, &m, &err_), "nu12");
  CHECK_EINVAL(sqw_model_new(NULL, &m, &err_), "params");
  sqw_params_default(&p);
  CHECK_EINVAL(sqw_model_new(&p, NULL, &err_), "out");
  CHECK(sqw_model_new(&p, &m, NULL) == SQW_OK, "NULL err is allowed");
  sqw_model_free(m);
  sqw_model_free(NULL);
}

static void bad_temperatures(void) {
  sqw_params p;
  sqw_params_default(&p);
  sqw_model *m;
  sqw_model_new(&p, &m, NULL);
  const double bad_T[] = {0, -1, NAN, INFINITY, -INFINITY, -1e-300};
  sqw_integrals I;
  sqw_rates r;
  sqw_fn3 f;
  sqw_bagnold b;
  for (int i = 0; i < 6; i++) {
    CHECK_EINVAL(sqw_integrals_eval(m, bad_T[i], &I, &err_), "T");
    CHECK_EINVAL(sqw_rates_eval(m, bad_T[i], &r, &err_), "T");
    CHECK_EINVAL(sqwi_zeta1_quadrature(m, bad_T[i], &f, &err_), "T");
    CHECK_EINVAL(sqw_bagnold_eval(m, bad_T[i], &b, &err_), "gammadot");
  }
  CHECK_EINVAL(sqw_integrals_eval(NULL, 1, &I, &err_), "model");
  CHECK_EINVAL(sqw_integrals_eval(m, 1, NULL, &err_), "out");
  CHECK_EINVAL(sqw_rates_eval(NULL, 1, &r, &err_), "model");
  CHECK_EINVAL(sqw_rates_eval(m, 1, NULL, &err_), "out");
  CHECK_EINVAL(sqw_bagnold_eval(NULL, 1, &b, &err_), "model");
  CHECK_EINVAL(sqw_model_params_get(NULL, &p, &err_), "model");
  sqw_model_free(m);
}

static void elastic_bagnold_has_no_solution(void) {
  sqw_params p;
  sqw_params_default(&p);
  p.e = 1;
  sqw_model *m;
  CHECK(sqw_model_new(&p, &m, NULL) == SQW_OK, "e = 1 is a valid model");
  sqw_bagnold b;
  sqw_error err = {0};
  CHECK(sqw_bagnold_eval(m, 0.1, &b, &err) == SQW_ENOSOL && strstr(err.message, "e = 1"),
        "Bagnold at e = 1: %s", err.message);
  sqw_rates r;
  CHECK(sqw_rates_eval(m, 1.0, &r, NULL) == SQW_OK && r.zeta.value == 0,
        "zeta = 0 at e = 1");
  sqw_model_free(m);
}

static void strings(void) {
  /* the linked library's version, rebuilt here from the three numbers */
  char want[32];
  snprintf(want, sizeof want, "%d.%d.%d", SQW_VERSION_MAJOR, SQW_VERSION_MINOR, SQW_VERSION_PATCH);
  CHECK(strcmp(sqw_version(), want) == 0, "version %s, want %s", sqw_version(), want);
  CHECK(sqw_version_number() ==
            SQW_VERSION_MAJOR * 10000 + SQW_VERSION_MINOR * 100 + SQW_VERSION_PATCH,
        "version number %d", sqw_version_number());
  /* every status has its own text; anything else a fixed "unknown" one */
  for (int a = SQW_OK; a <= SQW_EIO; a++)
    for (int b = a + 1; b <= SQW_EIO; b++)
      CHECK(strcmp(sqw_strerror(a), sqw_strerror(b)) != 0, "strerror %d and %d differ", a, b);
  CHECK(strcmp(sqw_strerror(-1), sqw_strerror(99)) == 0 && strstr(sqw_strerror(99), "unknown"),
        "unknown status: %s", sqw_strerror(99));
  CHECK(strcmp(sqw_strerror(SQW_OK), "success") == 0, "strerror ok");
}

/* Every constructor writes *out on success only (sqwell.h "Conventions"):
 * a variable that already holds an object keeps it through a failed call
 * (red team 5: sqw_model_new and sqw_tables_new set it to NULL, and the
 * model it held leaked).  Each failure is a different early or late exit. */
static void constructors_keep_out(void) {
  sqw_params p;
  sqw_params_default(&p);
  sqw_model *held = NULL, *m;
  sqw_tables *ht = NULL, *t;
  CHECK_OK(sqw_model_new(&p, &held, NULL));
  CHECK_OK(sqw_tables_new(p.lambda, &ht, NULL));
  sqw_params bad = p;
  bad.nu12 = 5;
  m = held;
  CHECK_EINVAL(sqw_model_new(&bad, &m, &err_), "nu12");
  CHECK(m == held, "sqw_model_new (nu12 = 5) keeps *out: %p, held %p", (void *)m, (void *)held);
  bad = p, bad.e = 2;
  CHECK_EINVAL(sqw_model_new(&bad, &m, &err_), "e");
  CHECK(m == held, "sqw_model_new (e = 2) keeps *out");
  CHECK_EINVAL(sqw_model_new(NULL, &m, &err_), "p");
  CHECK(m == held, "sqw_model_new (p NULL) keeps *out");
  bad = p, bad.lambda = 1.25; /* valid, but not the tables' lambda */
  CHECK_EINVAL(sqw_model_new_with_tables(&bad, ht, &m, &err_), "lambda");
  CHECK(m == held, "sqw_model_new_with_tables (lambda mismatch) keeps *out");
  CHECK_EINVAL(sqw_model_new_with_tables(&p, NULL, &m, &err_), "tables");
  CHECK(m == held, "sqw_model_new_with_tables (tables NULL) keeps *out");
  t = ht;
  CHECK_EINVAL(sqw_tables_new(0.5, &t, &err_), "lambda");
  CHECK(t == ht, "sqw_tables_new (lambda = 0.5) keeps *out");
  CHECK_EINVAL(sqw_tables_new(NAN, &t, &err_), "lambda");
  CHECK(t == ht, "sqw_tables_new (lambda NAN) keeps *out");
  /* the md ones, which followed the rule already */
  sqw_md_params mp;
  sqw_md_params_default(&mp);
  mp.cells = 2;
  sqw_md *hmd = NULL, *md;
  CHECK_OK(sqw_md_new(&mp, &hmd, NULL));
  mp.e = 2;
  md = hmd;
  CHECK_EINVAL(sqw_md_new(&mp, &md, &err_), "e");
  CHECK(md == hmd, "sqw_md_new (e = 2) keeps *out");
  CHECK_EINVAL(sqw_md_checkpoint_read("/nonexistent/x.ck", &md, &err_), "/nonexistent/x.ck");
  CHECK(md == hmd, "sqw_md_checkpoint_read (no file) keeps *out");
  /* still the objects they were: usable, then freed once (ASan: no leak) */
  sqw_params q;
  CHECK(sqw_model_params_get(held, &q, NULL) == SQW_OK && q.e == p.e, "held model usable");
  double lt = 0;
  CHECK(sqw_tables_lambda_get(ht, &lt, NULL) == SQW_OK && lt == p.lambda, "held tables usable");
  sqw_md_info inf;
  CHECK(sqw_md_info_get(hmd, &inf, NULL) == SQW_OK && inf.n == 32, "held simulation usable");
  sqw_model_free(held);
  sqw_tables_free(ht);
  sqw_md_free(hmd);
}

void suite_errors(void) {
  constructors_keep_out();
  bad_params();
  bad_temperatures();
  elastic_bagnold_has_no_solution();
  strings();
}
