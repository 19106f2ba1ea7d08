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
/* The grid's cap, a bound on its time: some 0.25 ms a point on the fast
 * path, so 1e6 points are a few minutes (each list alone may hold 10000
 * values: 10000 x 10000 was accepted, a week of computing); the plain
 * path's adaptive quadrature at every T costs about 1000 times more a
 * point (0.16 s measured over e 0.5..0.95, lambda 1.2..3), so it gets a
 * thousandth of the points for the same time. */
#define MAP_MAX_POINTS 1000000
#define MAP_FAST_POINT_S 2.5e-4
#define MAP_PLAIN_POINT_S 0.25

typedef struct map_args {
  num_list e, lambda;
} map_args;
static const opt_spec map_opts[] = {
    {.name = "e-list", OPT_LIST(map_args, e), .lo = 0, .lo_open = 1, .hi = 1, .required = 1,
     .meta = "E1,E2,...", .help = "restitution coefficients"},
    {.name = "lambda-list", OPT_LIST(map_args, lambda), .lo = SQW_LAMBDA_MIN, .hi = SQW_LAMBDA_MAX,
     .required = 1, .meta = "L1,L2,...", .help = "well ranges"},
};

/* map's axes are its own lists: a global --e or --lambda would be ignored */
static const char *map_unused(const cli_ctx *cx, int g, char *buf, size_t n) {
  (void)cx;
  if (g != G_E && g != G_LAMBDA) return NULL;
  snprintf(buf, n, "its grid's values of %s are --%s-list", g == G_E ? "e" : "lambda",
           g == G_E ? "e" : "lambda");
  return buf;
}

/* Every grid point's parameters are checked before any is computed: bad
 * input prints nothing but the reason. */
static int check_map(cli_ctx *cx) {
  const map_args *a = cx->args;
  sqw_params p = cx->params, q;
  sqw_error err = {0};
  sqw_params_default(&q);
  int plain = p.method == SQW_METHOD_PLAIN;
  double points = (double)a->e.n * (double)a->lambda.n;
  double each = plain ? MAP_PLAIN_POINT_S : MAP_FAST_POINT_S;
  double cap = floor(MAP_MAX_POINTS * MAP_FAST_POINT_S / each);
  if (points > cap) {
    cli_err(cx, "sqwell: --%s (%zu values) x --%s (%zu values) is %.0f points, about %.3g s at "
            "%g s a point on the %s path: at most %.0f points%s\n", cx->given[0].name, a->e.n,
            cx->given[1].name, a->lambda.n, points, points * each, each, plain ? "plain" : "fast",
            cap, plain ? " with --method plain (the fast path takes 1000 times as many)" : "");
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

/* One grid point: the critical point, or a row that says there is none
 * (ENOSOL) or that the search failed (ENOCONV, ERANGE); any other status
 * (memory, an argument the checks let through) is the command's failure,
 * returned with *err, never a row. */
static int map_point(row *r, const sqw_params *p, sqw_tables *t, sqw_error *err) {
  sqw_model *m = NULL;
  sqw_critical c = {0};
  int st = t ? sqw_model_new_with_tables(p, t, &m, err) : sqw_model_new(p, &m, err);
  if (st == SQW_OK) st = sqw_critical_find(m, &c, err);
  sqw_model_free(m);
  if (st != SQW_OK && st != SQW_ENOSOL && st != SQW_ENOCONV && st != SQW_ERANGE) return st;
  row_num(r, "lambda", p->lambda);
  row_num(r, "e", p->e);
  row_str(r, "status", st == SQW_OK ? "ok" : st == SQW_ENOSOL ? "no-solution" : "no-convergence");
  static const char *const keys[] = {"T_c", "gammadot_c", "eta_c", "T_lb"};
  const double v[] = {c.T_c, c.gammadot_c, c.eta_c, c.T_lb};
  for (int k = 0; k < 4; k++) { /* no critical point: the values do not exist */
    if (st == SQW_OK) row_num(r, keys[k], v[k]);
    else row_null(r, keys[k]);
  }
  return SQW_OK;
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
      if ((st = map_point(r, &p, t, &err))) {
        rc = report(cx, st, &err);
        break;
      }
      /* the rows stream: memory stays that of MAP_CHUNK rows, whatever the grid */
      if ((i + 1) % MAP_CHUNK == 0 || i + 1 == a->e.n) rc = emit_rows(cx, d);
    }
    sqw_tables_free(t);
  }
  return rc;
}

const command cmd_map_def = {
    "map", "T_c, gammadot_c over an (e, lambda) grid, one table build per lambda",
    CMD_OPTS(map_opts, map_args), FMT_CSV, MODEL_NONE, check_map, cmd_map,
    .globals = GU_ALL & ~(GU(G_E) | GU(G_LAMBDA)), .dilute_only = 1, .unused = map_unused};
