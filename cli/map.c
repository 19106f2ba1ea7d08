/* SPDX-License-Identifier: GPL-3.0-or-later */
/* map.c - `sqwell map`: the critical point over an (e, lambda) grid in one
 * process, one set of collision tables per lambda shared by every e
 * (sqw_tables): a 30 x 4 stability diagram costs 4 table builds. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

#define MAP_MAX_LIST 10000

/* Parses "a,b,c" into a new array; EXIT_OK or prints why not and returns
 * EXIT_USAGE. */
static int parse_list(const char *name, const char *s, double **out, int *n) {
  *out = NULL;
  *n = 0;
  int cap = 1;
  for (const char *p = s; *p; p++) cap += *p == ',';
  if (cap > MAP_MAX_LIST) {
    fprintf(stderr, "sqwell: --%s: more than %d values\n", name, MAP_MAX_LIST);
    return EXIT_USAGE;
  }
  double *v = malloc((size_t)cap * sizeof *v);
  char *buf = malloc(strlen(s) + 1);
  if (!v || !buf) {
    free(v);
    free(buf);
    fprintf(stderr, "sqwell: out of memory\n");
    return EXIT_NUM;
  }
  strcpy(buf, s);
  int k = 0;
  char *item = buf;
  for (;;) {
    char *comma = strchr(item, ',');
    if (comma) *comma = '\0';
    if (parse_double(item, &v[k])) {
      fprintf(stderr, "sqwell: --%s: '%s' is not a decimal number\n", name, item);
      free(v);
      free(buf);
      return EXIT_USAGE;
    }
    k++;
    if (!comma) break;
    item = comma + 1;
  }
  free(buf);
  *out = v;
  *n = k;
  return EXIT_OK;
}

/* One grid point: the critical point, or a row that says there is none. */
static void map_point(row *r, const sqw_params *p, sqw_tables *t) {
  sqw_model *m = NULL;
  sqw_critical c;
  int st = t ? sqw_model_new_with_tables(p, t, &m, NULL) : sqw_model_new(p, &m, NULL);
  if (st == SQW_OK) st = sqw_critical_point(m, &c, NULL);
  sqw_model_free(m);
  row_num(r, "lambda", p->lambda);
  row_num(r, "e", p->e);
  row_str(r, "status", st == SQW_OK ? "ok" : st == SQW_ENOSOL ? "no-solution" : "no-convergence");
  row_num(r, "T_c", st == SQW_OK ? c.T_c : NAN);
  row_num(r, "gammadot_c", st == SQW_OK ? c.gammadot_c : NAN);
  row_num(r, "eta_c", st == SQW_OK ? c.eta_c : NAN);
  row_num(r, "T_lb", st == SQW_OK ? c.T_lb : NAN);
}

int cmd_map(cli_ctx *cx, doc *d) {
  const char *es = NULL, *ls = NULL;
  opt_string(cx, "e-list", &es);
  opt_string(cx, "lambda-list", &ls);
  double *e = NULL, *lambda = NULL;
  int ne = 0, nl = 0, rc;
  if ((rc = parse_list("e-list", es, &e, &ne)) || (rc = parse_list("lambda-list", ls, &lambda, &nl))) {
    free(e);
    return rc;
  }
  /* every value is checked before any point is computed: bad input
   * prints nothing but the reason */
  sqw_params p = cx->params, q = cx->params;
  sqw_error err = {0, ""};
  sqw_params_default(&q);
  for (int i = 0; i < ne + nl && rc == EXIT_OK; i++) {
    p.e = i < ne ? e[i] : q.e;
    p.lambda = i < ne ? q.lambda : lambda[i - ne];
    if (sqw_params_check(&p, &err)) {
      fprintf(stderr, "sqwell: --%s: %s\n", i < ne ? "e-list" : "lambda-list", err.message);
      rc = EXIT_USAGE;
    }
  }
  doc_list(d, "points");
  for (int j = 0; j < nl && rc == EXIT_OK; j++) {
    sqw_tables *t = NULL;
    int st = p.method == SQW_METHOD_FAST ? sqw_tables_new(lambda[j], &t, &err) : SQW_OK;
    if (st && st != SQW_ENOCONV) { /* ENOCONV: each model takes the plain path */
      rc = report(st, &err);
      break;
    }
    p.lambda = lambda[j];
    for (int i = 0; i < ne; i++) {
      row *r = doc_row(d);
      if (!r) break; /* the document reports it */
      p.e = e[i];
      map_point(r, &p, t);
    }
    sqw_tables_free(t);
  }
  free(e);
  free(lambda);
  return rc;
}
