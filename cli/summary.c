/* SPDX-License-Identifier: GPL-3.0-or-later */
/* summary.c - the main job (sqwell with no command): the critical point,
 * the folds and a short flow curve, with the paper's numbers beside ours;
 * as text for reading, or as one document (--format csv|json) holding the
 * same numbers: the parameters, the critical point, the folds and the
 * flow-curve rows. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "cli.h"

#define NFLOW 10

typedef struct summary {
  sqw_critical c;
  sqw_fold *folds; /* every fold, hottest first */
  size_t nf;
  double Ts[NFLOW], ratio[NFLOW]; /* T/T_Bagnold */
  sqw_steady s[NFLOW];
  int ps[NFLOW];
  int nflow; /* temperatures above T_lb, in increasing order */
  int paper, reproduced; /* the paper's parameters; its T_c, gammadot_c to 3 digits */
} summary;

static int cmp_double(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

static int compute(const cli_ctx *cx, summary *S) {
  sqw_error err = {0};
  int st = sqw_critical_find(cx->model, &S->c, &err);
  if (st) return report(cx, st, &err);
  const sqw_critical *c = &S->c;
  const sqw_params *p = &cx->params;
  size_t n = 0;
  if ((st = sqw_folds_find(cx->model, NULL, 0, &n, &err))) return report(cx, st, &err);
  if (!(S->folds = malloc((n ? n : 1) * sizeof *S->folds))) {
    cli_err(cx, "sqwell: out of memory for %zu folds\n", n);
    return EXIT_NUM;
  }
  if ((st = sqw_folds_find(cx->model, S->folds, n, &S->nf, &err))) return report(cx, st, &err);
  /* the paper's parameters and its model (first order in 1 - e, dilute) */
  S->paper = p->e == 0.99 && p->lambda == 1.5 && p->phi == 0.01 &&
             p->hardcore == SQW_HARDCORE_FIRST_ORDER && p->density == SQW_DENSITY_DILUTE;
  S->reproduced = p->nu12 == SQW_NU12_PRINTED && fabs(c->T_c - 0.910) < 5e-4 &&
                  fabs(c->gammadot_c - 0.0228) < 5e-5;
  /* a short flow curve: both branches around T_c, and the Bagnold regime;
   * in T order and above T_lb, whatever T_c / T_lb is (0.3 T_c may lie
   * below 1.05 T_lb) */
  double lo = isfinite(c->T_lb) ? c->T_lb : SQW_T_MIN;
  double Ts[NFLOW] = {lo * 1.05,    lo * 1.5,   lo * 3,      0.3 * c->T_c,  0.7 * c->T_c,
                      c->T_c,       1.5 * c->T_c, 3 * c->T_c, 10 * c->T_c, 100 * c->T_c};
  qsort(Ts, NFLOW, sizeof Ts[0], cmp_double);
  S->nflow = 0;
  for (int i = 0; i < NFLOW; i++)
    if (Ts[i] > lo && (S->nflow == 0 || Ts[i] > S->Ts[S->nflow - 1])) S->Ts[S->nflow++] = Ts[i];
  if ((st = sqw_flow_curve_eval(cx->model, S->Ts, (size_t)S->nflow, S->s, S->ps, &err))) return report(cx, st, &err);
  for (int i = 0; i < S->nflow; i++) {
    sqw_bagnold b;
    S->ratio[i] = S->ps[i] == SQW_OK &&
                          sqw_bagnold_eval(cx->model, S->s[i].gammadot, &b, NULL) == SQW_OK
                      ? S->s[i].T / b.T
                      : NAN;
  }
  return EXIT_OK;
}

/* at T_c itself the slope and the leading eigenvalue are zero */
static const char *branch_at(const summary *S, int i) {
  return S->Ts[i] == S->c.T_c ? "both" : branch_name(S->s[i].branch);
}
static const char *stable_at(const summary *S, int i) {
  return S->Ts[i] == S->c.T_c ? "marginal" : S->s[i].stable ? "yes" : "no";
}

static void print_text(const cli_ctx *cx, const summary *S) {
  const sqw_params *p = &cx->params;
  const sqw_critical *c = &S->c;
  printf("libsqwell %s: sheared dilute cohesive granular gas (square well)\n", sqw_version());
  printf("e = %.15g, lambda = %.15g, phi = %.15g, nu12 %s (reduced units m = d = eps = 1)\n\n",
         p->e, p->lambda, p->phi, p->nu12 == SQW_NU12_PRINTED ? "printed" : "derived");
  printf("critical point      T_c        = %.10f\n", c->T_c);
  printf("                    gammadot_c = %.10f\n", c->gammadot_c);
  printf("                    eta_c      = %.10f\n", c->eta_c);
  printf("expansion           C1 = %.8g, C2 = %.8g;  eta - eta_c = +-%.6g (gammadot - gammadot_c)^1/2\n",
         c->C1, c->C2, c->sqrt_law);
  if (isfinite(c->T_lb)) printf("lower bound         T_lb       = %.10f   (nu = zeta)\n", c->T_lb);
  else printf("lower bound         T_lb       = none above T = %g\n", SQW_T_MIN);
  if (isfinite(c->T_nu0)) printf("nu = 0 at           T_nu0      = %.10f\n", c->T_nu0);
  else printf("nu = 0 at           T_nu0      = none above T = %g\n", SQW_T_MIN);
  if (S->nf > 1) {
    printf("the flow curve folds %zu times (pieces numbered from the hottest):\n", S->nf);
    for (size_t i = 0; i < S->nf; i++)
      printf("  fold %zu  %s  T = %.10g  gammadot = %.10g%s\n", i,
             fold_kind_name(S->folds[i].kind), S->folds[i].T, S->folds[i].gammadot,
             S->folds[i].T == c->T_c ? "  (global minimum: T_c)" : "");
  }
  if (S->paper) {
    printf("\nthe paper quotes    T_c = 0.910, gammadot_c* = 0.0228 (3 digits): %s\n",
           S->reproduced ? "reproduced" : "compare with --nu12 printed");
    printf("                    T_LB = 0.0144, nu = 0 at 0.00451, T_CL = 0.04: not reproducible\n"
           "                    from its printed equations (docs/physics.md s.9); ours are above.\n");
  }
  printf("\nflow curve (unstable: fixed-shear Jacobian has an eigenvalue with Re > 0)\n");
  printf("%14s %14s %14s %14s %7s %5s %9s %14s\n", "T", "gammadot", "eta", "dT", "branch",
         "piece", "stable", "T/T_Bagnold");
  for (int i = 0; i < S->nflow; i++) {
    if (S->ps[i] != SQW_OK) {
      printf("%14.6g %14s\n", S->Ts[i], "no steady state");
      continue;
    }
    const sqw_steady *s = &S->s[i];
    printf("%14.6g %14.6g %14.6g %14.6g %7s %5d %9s %14.6g\n", s->T, s->gammadot, s->eta, s->dT,
           branch_at(S, i), s->piece, stable_at(S, i), S->ratio[i]);
  }
}

/* The same numbers as a document, at full precision. */
static void fill_doc(const cli_ctx *cx, const summary *S, doc *d) {
  const sqw_params *p = &cx->params;
  const sqw_critical *c = &S->c;
  doc_str(d, "version", sqw_version());
  doc_num(d, "e", p->e);
  doc_num(d, "lambda", p->lambda);
  doc_num(d, "phi", p->phi);
  doc_str(d, "nu12", p->nu12 == SQW_NU12_PRINTED ? "printed" : "derived");
  doc_str(d, "method", p->method == SQW_METHOD_PLAIN ? "plain" : "fast");
  /* the paper's check only means something at its parameters */
  if (S->paper) doc_bool(d, "paper_reproduced", S->reproduced); else doc_null(d, "paper_reproduced");
  critical_doc(d, c, S->folds, S->nf);
  doc_list(d, "flow");
  for (int i = 0; i < S->nflow; i++) {
    row *r = doc_row(d);
    if (!r) return;
    int ok = S->ps[i] == SQW_OK;
    const sqw_steady *s = &S->s[i];
    row_bool(r, "exists", ok);
    row_num(r, "T", ok ? s->T : S->Ts[i]);
    row_num(r, "gammadot", ok ? s->gammadot : NAN);
    row_num(r, "eta", ok ? s->eta : NAN);
    row_num(r, "dT", ok ? s->dT : NAN);
    row_str(r, "branch", ok ? branch_at(S, i) : "none");
    row_num(r, "piece", ok ? s->piece : NAN);
    row_str(r, "stable", ok ? stable_at(S, i) : "none");
    row_num(r, "T_over_T_Bagnold", S->ratio[i]);
  }
}

static int cmd_summary(cli_ctx *cx, doc *d) {
  summary *S = calloc(1, sizeof *S);
  if (!S) {
    cli_err(cx, "sqwell: out of memory\n");
    return EXIT_NUM;
  }
  int rc = compute(cx, S);
  if (rc == EXIT_OK && cx->format == FMT_TEXT) {
    print_text(cx, S);
    rc = EXIT_SUMMARY_PRINTED;
  } else if (rc == EXIT_OK) {
    fill_doc(cx, S, d);
  }
  free(S->folds);
  free(S);
  return rc;
}

static const opt_spec no_opts[1];
const command cmd_summary_def = {
    "summary", "the main job: critical point and flow curve for the parameters",
    .opts = no_opts, .nopts = 0, .args_size = 1, FMT_TEXT, MODEL_FULL, NULL, cmd_summary,
    .globals = GU_ALL, .dilute_only = 1};
