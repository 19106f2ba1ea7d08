/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test_abi.c - the ABI policy of sqwell.h: struct sizes and offsets
 * pinned (LP64: 8-byte double and size_t, 4-byte int and enum, doubles
 * aligned to 8), reserved entries zeroed on output and required to be zero
 * on input.  A field inserted anywhere but in place of reserved entries
 * changes a size or an offset here. */
#include <stddef.h>
#include <string.h>

#include "harness.h"

#define D 8 /* double */
#define I 4 /* int, enum */
#define R (SQW_RESERVED * D)

static void layout(void) {
  CHECK(sizeof(double) == D && sizeof(int) == I && sizeof(size_t) == 8, "LP64");
  /* status, message[256], param[32], index, value, lo, hi, two ints, reserved */
  CHECK(sizeof(sqw_error) == I + 256 + 32 + 4 /* pad */ + 8 + 3 * D + 2 * I + R, "sqw_error");
  CHECK(offsetof(sqw_error, param) == I + 256 && offsetof(sqw_error, index) == 296 &&
            offsetof(sqw_error, value) == 304 && offsetof(sqw_error, lo_closed) == 328 &&
            offsetof(sqw_error, reserved) == 336,
        "sqw_error offsets");
  CHECK(sizeof(sqw_params) == 3 * D + 2 * I + R, "sqw_params %zu", sizeof(sqw_params));
  CHECK(offsetof(sqw_params, reserved) == 3 * D + 2 * I, "params reserved offset");
  CHECK(sizeof(sqw_fn3) == 3 * D && sizeof(sqw_complex) == 2 * D, "fn3, complex");
  CHECK(sizeof(sqw_integrals) == 4 * 3 * D && sizeof(sqw_rates) == 2 * 3 * D, "integrals, rates");
  CHECK(sizeof(sqw_bagnold) == 4 * D + R, "sqw_bagnold");
  /* 7 doubles, branch, stable, piece, 4 bytes of padding, reserved */
  CHECK(sizeof(sqw_steady) == 7 * D + 3 * I + 4 + R, "sqw_steady %zu", sizeof(sqw_steady));
  CHECK(offsetof(sqw_steady, piece) == 7 * D + 2 * I, "steady piece offset");
  CHECK(sizeof(sqw_fold) == 3 * D + I + 4 + R, "sqw_fold %zu", sizeof(sqw_fold));
  CHECK(sizeof(sqw_critical) == 10 * D + 8 + R, "sqw_critical %zu", sizeof(sqw_critical));
  CHECK(offsetof(sqw_critical, n_folds) == 10 * D, "critical n_folds offset");
  /* T, matrix (+4 padding), M[3][3], eig[3], A1..A3, s_linear, reserved */
  CHECK(sizeof(sqw_stability) == D + I + 4 + 9 * D + 3 * 2 * D + 4 * D + R,
        "sqw_stability %zu", sizeof(sqw_stability));
  CHECK(sizeof(sqw_evolve_opts) == 6 * D + R, "sqw_evolve_opts %zu", sizeof(sqw_evolve_opts));
  CHECK(sizeof(sqw_evolve_point) == 4 * D, "sqw_evolve_point");
}

static int reserved_zero(const double *r) {
  for (int i = 0; i < SQW_RESERVED; i++)
    if (r[i] != 0) return 0;
  return 1;
}

static void reserved_entries(void) {
  sqw_params p;
  memset(&p, 0x7f, sizeof p);
  sqw_params_default(&p);
  CHECK(reserved_zero(p.reserved), "sqw_params_default zeroes reserved");
  sqw_error err = {0};
  sqw_model *m = NULL;
  p.reserved[2] = 1;
  CHECK(sqw_model_new(&p, &m, &err) == SQW_EINVAL && m == NULL &&
            strstr(err.message, "params.reserved[2]"),
        "nonzero reserved: %s", err.message);
  m = test_model(0.99, 1.5, 0.01, SQW_NU12_PRINTED, SQW_METHOD_FAST);
  sqw_evolve_opts o = {.gammadot = 0.03, .T0 = 1, .tmax = 1};
  o.reserved[0] = -0.0; /* -0 == 0: accepted */
  sqw_evolve_point pts[4];
  size_t n;
  sqw_evolve_stop why;
  CHECK(sqw_evolve_run(m, &o, pts, 4, &n, &why, &err) == SQW_OK, "evolve with zero reserved");
  o.reserved[3] = 1e-300;
  CHECK(sqw_evolve_run(m, &o, pts, 4, &n, &why, &err) == SQW_EINVAL &&
            strstr(err.message, "opts.reserved[3]"),
        "evolve nonzero reserved: %s", err.message);
  /* results: reserved zero whatever was there */
  sqw_steady s[2];
  sqw_critical c;
  sqw_fold f[1];
  sqw_stability st;
  sqw_bagnold b;
  memset(s, 0xff, sizeof s);
  memset(&c, 0xff, sizeof c);
  memset(f, 0xff, sizeof f);
  memset(&st, 0xff, sizeof st);
  memset(&b, 0xff, sizeof b);
  CHECK_OK(sqw_steady_find(m, 0.03, s, 2, &n, NULL));
  CHECK_OK(sqw_critical_find(m, &c, NULL));
  CHECK_OK(sqw_folds_find(m, f, 1, &n, NULL));
  CHECK_OK(sqw_stability_eval(m, 1, SQW_MATRIX_PAPER, &st, NULL));
  CHECK_OK(sqw_bagnold_eval(m, 0.03, &b, NULL));
  CHECK(reserved_zero(s[0].reserved) && reserved_zero(s[1].reserved), "steady reserved");
  CHECK(reserved_zero(c.reserved) && reserved_zero(f[0].reserved), "critical, fold reserved");
  CHECK(reserved_zero(st.reserved) && reserved_zero(b.reserved), "stability, bagnold reserved");
  sqw_model_free(m);
}

void suite_abi(void) {
  layout();
  reserved_entries();
}
