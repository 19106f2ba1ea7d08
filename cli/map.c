/* SPDX-License-Identifier: GPL-3.0-or-later */
/* map.c - `sqwell map`: the critical point over an (e, lambda) grid in one
 * process, one set of collision tables per lambda shared by every e
 * (sqw_tables): a 30 x 4 stability diagram costs 4 table builds.  It makes
 * its own models, so the tool gives it none. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

#define MAP_CHUNK 256
/* The grid's cap: some 0.25 ms a point on the fast path, so a few minutes
 * (each list alone may hold 10000 values: 10000 x 10000 was accepted, a
 * week of computing) */
#define MAP_MAX_POINTS 1000000

typedef struct map_args {
  num_list e, lambda;
} map_args;
static const opt_spec map_opts[] = {
    {.name = "e-list", OPT_LIST(map_args, e), .lo = 0, .lo_open = 1, .hi = 1, .required = 1,
     .meta = "E1,E2,...", .help = "restitution coefficients"},
    {.name = "lambda-list", OPT_LIST(map_args, lambda), .lo = SQW_LAMBDA_MIN, .hi = SQW_LAMBDA_MAX,
     .required = 1, .meta = "L1,L2,...", .help = "well ranges"},
};

/* Every grid point's parameters are checked before any is computed: bad
 * input prints nothing but the reason. */
static int check_map(cli_ctx *cx) {
  const map_args *a = cx->args;
  sqw_params p = cx->params, q;
  sqw_error err = {0};
  sqw_params_default(&q);
  if ((double)a->e.n * (double)a->lambda.n > MAP_MAX_POINTS) {
    cli_err(cx, "sqwell: --%s (%zu values) x --%s (%zu values) is %.0f points: at most %d\n",
            cx->given[0].name, a->e.n, cx->given[1].name, a->lambda.n,
            (double)a->e.n * (double)a->lambda.n, MAP_MAX_POINTS);
    return EXIT_USAGE;
  }
  for (size_t i = 0; i < a->e.n + a->lambda.n; i++) {
    int is_e = i < a->e.n;
    p.e = is_e ? a->e.v[i] : q.e;
    p.lambda = is_e ? q.lambda : a->lambda.v[i - a->e.n];
    if (sqw_params_check(&p, &err)) {
      cli_err(cx, "sqwell: --%s: %s\n", is_e ? "e-list" : "lambda-list", err.message);
      return EXIT_USAGE;
    }
  }
  return EXIT_OK;
}

/* One grid point: the critical point, or a row that says there is none. */
static void map_point(row *r, const sqw_params *p, sqw_tables *t) {
  sqw_model *m = NULL;
  sqw_critical c = {0};
  int st = t ? sqw_model_new_with_tables(p, t, &m, NULL) : sqw_model_new(p, &m, NULL);
  if (st == SQW_OK) st = sqw_critical_find(m, &c, NULL);
  sqw_model_free(m);
  row_num(r, "lambda", p->lambda);
  row_num(r, "e", p->e);
  row_str(r, "status", st == SQW_OK ? "ok" : st == SQW_ENOSOL ? "no-solution" : "no-convergence");
  static const char *const keys[] = {"T_c", "gammadot_c", "eta_c", "T_lb"};
  const double v[] = {c.T_c, c.gammadot_c, c.eta_c, c.T_lb};
  for (int k = 0; k < 4; k++) { /* no critical point: the values do not exist */
    if (st == SQW_OK) row_num(r, keys[k], v[k]);
    else row_null(r, keys[k]);
  }
}

static int cmd_map(cli_ctx *cx, doc *d) {
  const map_args *a = cx->args;
  sqw_params p = cx->params;
  sqw_error err = {0};
  int rc = EXIT_OK;
  doc_list(d, "points");
  for (size_t j = 0; j < a->lambda.n && rc == EXIT_OK; j++) {
    sqw_tables *t = NULL;
    int st = p.method == SQW_METHOD_FAST ? sqw_tables_new(a->lambda.v[j], &t, &err) : SQW_OK;
    if (st && st != SQW_ENOCONV) { /* ENOCONV: each model takes the plain path */
      rc = report(cx, st, &err);
      break;
    }
    p.lambda = a->lambda.v[j];
    for (size_t i = 0; i < a->e.n && rc == EXIT_OK; i++) {
      row *r = doc_row(d);
      if (!r) break; /* the document reports it */
      p.e = a->e.v[i];
      map_point(r, &p, t);
      /* the rows stream: memory stays that of MAP_CHUNK rows, whatever the grid */
      if ((i + 1) % MAP_CHUNK == 0 || i + 1 == a->e.n) rc = emit_rows(cx, d);
    }
    sqw_tables_free(t);
  }
  return rc;
}

const command cmd_map_def = {
    "map", "T_c, gammadot_c over an (e, lambda) grid, one table build per lambda",
    CMD_OPTS(map_opts, map_args), FMT_CSV, MODEL_NONE, check_map, cmd_map};
