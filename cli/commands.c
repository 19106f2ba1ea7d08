/* SPDX-License-Identifier: GPL-3.0-or-later */
/* commands.c - the subcommands of sqwell. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

/* Reads the required positive temperature option --T. */
static int get_T(cli_ctx *cx, double *T) { return opt_double(cx, "T", T, NULL); }

static int cmd_version(cli_ctx *cx, doc *d) {
  (void)cx;
  doc_str(d, "version", sqw_version());
  doc_num(d, "version_number", sqw_version_number());
  return EXIT_OK;
}

static int cmd_integrals(cli_ctx *cx, doc *d) {
  double T = NAN;
  int rc = get_T(cx, &T);
  if (rc) return rc;
  sqw_integrals I;
  sqw_error err = {0, ""};
  int st = sqw_integrals_eval(cx->model, T, &I, &err);
  if (st) return report(st, &err);
  doc_num(d, "lambda", cx->params.lambda);
  doc_num(d, "T", T);
  doc_num(d, "zeta1", I.zeta1.value);
  doc_num(d, "nu0", I.nu0.value);
  doc_num(d, "nu11", I.nu11.value);
  doc_num(d, "nu12", I.nu12.value);
  doc_num(d, "dzeta1_dT", I.zeta1.d1);
  doc_num(d, "dnu0_dT", I.nu0.d1);
  doc_num(d, "dnu11_dT", I.nu11.d1);
  doc_num(d, "dnu12_dT", I.nu12.d1);
  return EXIT_OK;
}

static int cmd_rates(cli_ctx *cx, doc *d) {
  double T = NAN;
  int rc = get_T(cx, &T);
  if (rc) return rc;
  sqw_rates r;
  sqw_error err = {0, ""};
  int st = sqw_rates_eval(cx->model, T, &r, &err);
  if (st) return report(st, &err);
  doc_num(d, "T", T);
  doc_num(d, "nu", r.nu.value);
  doc_num(d, "zeta", r.zeta.value);
  doc_num(d, "dnu_dT", r.nu.d1);
  doc_num(d, "dzeta_dT", r.zeta.d1);
  return EXIT_OK;
}

static int cmd_bagnold(cli_ctx *cx, doc *d) {
  double g = NAN;
  int rc = opt_double(cx, "gammadot", &g, NULL);
  if (rc) return rc;
  sqw_bagnold b;
  sqw_error err = {0, ""};
  int st = sqw_bagnold_eval(cx->model, g, &b, &err);
  if (st) return report(st, &err);
  doc_num(d, "gammadot", b.gammadot);
  doc_num(d, "T", b.T);
  doc_num(d, "eta", b.eta);
  doc_num(d, "dT", b.dT);
  return EXIT_OK;
}

static const char *branch_name(sqw_branch b) {
  return b == SQW_BRANCH_UPPER ? "upper" : "lower";
}

/* The fields of one steady state, as a row or as scalars. */
static void steady_row(row *r, const sqw_steady *s, int with_branch) {
  if (with_branch) row_str(r, "branch", branch_name(s->branch));
  row_num(r, "piece", s->piece);
  row_num(r, "T", s->T);
  row_num(r, "gammadot", s->gammadot);
  row_num(r, "eta", s->eta);
  row_num(r, "Pxy", s->Pxy);
  row_num(r, "dP", s->dP);
  row_num(r, "dT", s->dT);
  row_bool(r, "stable", s->stable);
}

static int cmd_steady(cli_ctx *cx, doc *d) {
  double T = NAN;
  int rc = get_T(cx, &T);
  if (rc) return rc;
  sqw_steady s;
  sqw_error err = {0, ""};
  int st = sqw_steady_at_T(cx->model, T, &s, &err);
  if (st) return report(st, &err);
  row r = {.n = 0};
  steady_row(&r, &s, 0);
  for (int i = 0; i < r.n; i++) d->scalars[d->nscalars++] = r.f[i];
  return EXIT_OK;
}

static int cmd_shear(cli_ctx *cx, doc *d) {
  double g = NAN;
  int rc = opt_double(cx, "gammadot", &g, NULL);
  if (rc) return rc;
  size_t n;
  sqw_error err = {0, ""};
  int st = sqw_shear_states(cx->model, g, NULL, 0, &n, &err);
  if (st) return report(st, &err);
  sqw_steady *s = malloc((n ? n : 1) * sizeof *s);
  if (!s) {
    fprintf(stderr, "sqwell: out of memory for %zu states\n", n);
    return EXIT_NUM;
  }
  if ((st = sqw_shear_states(cx->model, g, s, n, &n, &err))) {
    free(s);
    return report(st, &err);
  }
  doc_num(d, "gammadot", g);
  doc_list(d, "states");
  for (size_t i = 0; i < n; i++) {
    row *r = doc_row(d);
    if (r) steady_row(r, &s[i], 1);
  }
  free(s);
  return EXIT_OK;
}

/* An option's value as the user wrote it, for messages. */
static const char *given(cli_ctx *cx, const char *name) {
  const char *s = "";
  opt_string(cx, name, &s);
  return s;
}

/* Rows of the flow curve are computed and written FLOW_CHUNK at a time, so
 * that memory does not grow with --n. */
#define FLOW_CHUNK 1024

static void flow_row(row *r, double T, const sqw_steady *s, int status) {
  if (status == SQW_OK) {
    row_bool(r, "exists", 1);
    steady_row(r, s, 1);
    return;
  } /* no steady state at this T: the row says so */
  row_bool(r, "exists", 0);
  row_str(r, "branch", "none");
  row_num(r, "piece", NAN);
  row_num(r, "T", T);
  const char *keys[] = {"gammadot", "eta", "Pxy", "dP", "dT"};
  for (int k = 0; k < 5; k++) row_num(r, keys[k], NAN);
  row_bool(r, "stable", 0);
}

static int cmd_flow(cli_ctx *cx, doc *d) {
  double Tmin = NAN, Tmax = NAN, nd = NAN;
  int rc;
  if ((rc = opt_double(cx, "Tmin", &Tmin, NULL)) ||
      (rc = opt_double(cx, "Tmax", &Tmax, NULL)) ||
      (rc = opt_double(cx, "n", &nd, NULL)))
    return rc;
  /* the values as given: "%g" would print 1.00000000001e12 as 1e+12 */
  if (!(Tmin >= SQW_T_MIN && Tmin <= SQW_T_MAX)) {
    fprintf(stderr, "sqwell: --Tmin = %s is out of range: need %g <= Tmin <= %g\n",
            given(cx, "Tmin"), SQW_T_MIN, SQW_T_MAX);
    return EXIT_USAGE;
  }
  if (!(Tmax > Tmin && Tmax <= SQW_T_MAX)) {
    fprintf(stderr, "sqwell: --Tmax = %s is out of range: need Tmin = %s < Tmax <= %g\n",
            given(cx, "Tmax"), given(cx, "Tmin"), SQW_T_MAX);
    return EXIT_USAGE;
  }
  if (!(nd >= 2 && nd <= 1e6 && nd == floor(nd))) {
    fprintf(stderr, "sqwell: --n = %s is out of range: need an integer 2 <= n <= 1000000\n",
            given(cx, "n"));
    return EXIT_USAGE;
  }
  size_t n = (size_t)nd;
  double T[FLOW_CHUNK];
  sqw_steady s[FLOW_CHUNK];
  int ps[FLOW_CHUNK];
  doc_list(d, "points");
  for (size_t i0 = 0; i0 < n; i0 += FLOW_CHUNK) {
    size_t m = n - i0 < FLOW_CHUNK ? n - i0 : FLOW_CHUNK;
    for (size_t k = 0; k < m; k++) {
      size_t i = i0 + k;
      T[k] = i == n - 1 ? Tmax : Tmin * pow(Tmax / Tmin, (double)i / (double)(n - 1));
    }
    sqw_error err = {0, ""};
    int st = sqw_flow_curve(cx->model, T, m, s, ps, &err);
    if (st) return report(st, &err); /* rows before i0 are already out */
    for (size_t k = 0; k < m; k++) {
      row *r = doc_row(d);
      if (!r) break;
      flow_row(r, T[k], &s[k], ps[k]);
    }
    if ((rc = emit_rows(cx, d))) return rc;
  }
  return EXIT_OK;
}

static const char *fold_kind_name(sqw_fold_kind k) {
  return k == SQW_FOLD_MIN ? "minimum" : "maximum";
}

/* Every fold of the flow curve as a list "folds" (hottest first). */
static int folds_list(cli_ctx *cx, doc *d) {
  size_t n;
  sqw_error err = {0, ""};
  int st = sqw_folds(cx->model, NULL, 0, &n, &err);
  if (st) return report(st, &err);
  sqw_fold *f = malloc((n ? n : 1) * sizeof *f);
  if (!f) {
    fprintf(stderr, "sqwell: out of memory for %zu folds\n", n);
    return EXIT_NUM;
  }
  if ((st = sqw_folds(cx->model, f, n, &n, &err))) {
    free(f);
    return report(st, &err);
  }
  doc_list(d, "folds");
  for (size_t i = 0; i < n; i++) {
    row *r = doc_row(d);
    if (!r) break;
    row_str(r, "kind", fold_kind_name(f[i].kind));
    row_num(r, "T", f[i].T);
    row_num(r, "gammadot", f[i].gammadot);
    row_num(r, "eta", f[i].eta);
  }
  free(f);
  return EXIT_OK;
}

static int cmd_critical(cli_ctx *cx, doc *d) {
  sqw_critical c;
  sqw_error err = {0, ""};
  int st = sqw_critical_point(cx->model, &c, &err);
  if (st) return report(st, &err);
  doc_num(d, "T_c", c.T_c);
  doc_num(d, "gammadot_c", c.gammadot_c);
  doc_num(d, "eta_c", c.eta_c);
  doc_num(d, "C1", c.C1);
  doc_num(d, "C2", c.C2);
  if (isfinite(c.T_lb)) doc_num(d, "T_lb", c.T_lb); else doc_null(d, "T_lb");
  if (isfinite(c.T_nu0)) doc_num(d, "T_nu0", c.T_nu0); else doc_null(d, "T_nu0");
  doc_num(d, "n_folds", (double)c.n_folds);
  return folds_list(cx, d);
}

static int cmd_stability(cli_ctx *cx, doc *d) {
  double T = NAN;
  const char *which = "fixed-shear";
  int rc = get_T(cx, &T);
  if (rc) return rc;
  opt_string(cx, "matrix", &which);
  sqw_matrix mk;
  if (strcmp(which, "fixed-shear") == 0) mk = SQW_MATRIX_FIXED_SHEAR;
  else if (strcmp(which, "paper") == 0) mk = SQW_MATRIX_PAPER;
  else {
    fprintf(stderr, "sqwell: --matrix: '%s' is not one of fixed-shear, paper\n", which);
    return EXIT_USAGE;
  }
  sqw_stability s;
  sqw_error err = {0, ""};
  int st = sqw_stability_at_T(cx->model, T, mk, &s, &err);
  if (st) return report(st, &err);
  doc_num(d, "T", T);
  doc_str(d, "matrix", which);
  const char *lin = NULL;
  opt_string(cx, "s-linear", &lin);
  if (lin) {
    if (strcmp(lin, "yes") != 0 && strcmp(lin, "no") != 0) {
      fprintf(stderr, "sqwell: --s-linear: '%s' is not one of yes, no\n", lin);
      return EXIT_USAGE;
    }
    if (strcmp(lin, "yes") == 0) doc_num(d, "s_linear", s.s_linear);
  }
  doc_list(d, "eigenvalues");
  for (int i = 0; i < 3; i++) {
    row *r = doc_row(d);
    if (!r) break;
    row_num(r, "re", s.eig[i].re);
    row_num(r, "im", s.eig[i].im);
  }
  return EXIT_OK;
}

static int cmd_evolve(cli_ctx *cx, doc *d) {
  sqw_evolve_opts o = {.gammadot = NAN, .T0 = NAN, .dP0 = 0, .Pxy0 = 0, .tmax = NAN, .steady_tol = 0};
  double npts = 200;
  int rc;
  if ((rc = opt_double(cx, "gammadot", &o.gammadot, NULL)) ||
      (rc = opt_double(cx, "T0", &o.T0, NULL)) ||
      (rc = opt_double(cx, "dP0", &o.dP0, NULL)) ||
      (rc = opt_double(cx, "Pxy0", &o.Pxy0, NULL)) ||
      (rc = opt_double(cx, "tmax", &o.tmax, NULL)) ||
      (rc = opt_double(cx, "points", &npts, NULL)))
    return rc;
  if (!(npts >= 2 && npts <= 1e6 && npts == floor(npts))) {
    fprintf(stderr, "sqwell: --points = %s is out of range: need an integer 2 <= points <= 1000000\n",
            given(cx, "points"));
    return EXIT_USAGE;
  }
  size_t cap = (size_t)npts, n = 0;
  sqw_evolve_point *pts = malloc(cap * sizeof *pts);
  if (!pts) {
    fprintf(stderr, "sqwell: out of memory for %zu points\n", cap);
    return EXIT_NUM;
  }
  sqw_evolve_stop why;
  sqw_error err = {0, ""};
  int st = sqw_evolve(cx->model, &o, pts, cap, &n, &why, &err);
  if (st) {
    free(pts);
    return report(st, &err);
  }
  static const char *reasons[] = {"steady", "cold", "time", "hot"};
  doc_num(d, "gammadot", o.gammadot);
  doc_str(d, "reason", reasons[why]);
  doc_list(d, "series");
  for (size_t i = 0; i < n; i++) {
    row *r = doc_row(d);
    if (!r) break;
    row_num(r, "t", pts[i].t);
    row_num(r, "T", pts[i].T);
    row_num(r, "dP", pts[i].dP);
    row_num(r, "Pxy", pts[i].Pxy);
  }
  free(pts);
  return EXIT_OK;
}

/* The main job: the critical point and a short flow curve, with the
 * paper's numbers beside ours. */
static int cmd_summary(cli_ctx *cx, doc *d) {
  (void)d;
  sqw_critical c;
  sqw_error err = {0, ""};
  int st = sqw_critical_point(cx->model, &c, &err);
  if (st) return report(st, &err);
  const sqw_params *p = &cx->params;
  printf("libsqwell %s: sheared dilute cohesive granular gas (square well)\n", sqw_version());
  printf("e = %.15g, lambda = %.15g, phi = %.15g, nu12 %s (reduced units m = d = eps = 1)\n\n",
         p->e, p->lambda, p->phi, p->nu12 == SQW_NU12_PRINTED ? "printed" : "derived");
  printf("critical point      T_c        = %.10f\n", c.T_c);
  printf("                    gammadot_c = %.10f\n", c.gammadot_c);
  printf("                    eta_c      = %.10f\n", c.eta_c);
  printf("expansion           C1 = %.8g, C2 = %.8g;  eta - eta_c = +-%.6g (gammadot - gammadot_c)^1/2\n",
         c.C1, c.C2, c.sqrt_law);
  if (isfinite(c.T_lb)) printf("lower bound         T_lb       = %.10f   (nu = zeta)\n", c.T_lb);
  else printf("lower bound         T_lb       = none above T = %g\n", SQW_T_MIN);
  if (isfinite(c.T_nu0)) printf("nu = 0 at           T_nu0      = %.10f\n", c.T_nu0);
  else printf("nu = 0 at           T_nu0      = none above T = %g\n", SQW_T_MIN);
  sqw_fold folds[64];
  size_t nf = 0;
  if (c.n_folds > 1 && c.n_folds <= 64 &&
      sqw_folds(cx->model, folds, 64, &nf, &err) == SQW_OK) {
    printf("the flow curve folds %zu times (pieces numbered from the hottest):\n", nf);
    for (size_t i = 0; i < nf; i++)
      printf("  fold %zu  %s  T = %.10g  gammadot = %.10g%s\n", i,
             fold_kind_name(folds[i].kind), folds[i].T, folds[i].gammadot,
             folds[i].T == c.T_c ? "  (global minimum: T_c)" : "");
  }
  int paper = p->e == 0.99 && p->lambda == 1.5 && p->phi == 0.01;
  if (paper) {
    printf("\nthe paper quotes    T_c = 0.910, gammadot_c* = 0.0228 (3 digits): %s\n",
           p->nu12 == SQW_NU12_PRINTED && fabs(c.T_c - 0.910) < 5e-4 &&
                   fabs(c.gammadot_c - 0.0228) < 5e-5
               ? "reproduced"
               : "compare with --nu12 printed");
    printf("                    T_LB = 0.0144, nu = 0 at 0.00451, T_CL = 0.04: not reproducible\n"
           "                    from its printed equations (docs/physics.md s.9); ours are above.\n");
  }
  /* a short flow curve: both branches around T_c, and the Bagnold regime */
  double lo = isfinite(c.T_lb) ? c.T_lb : SQW_T_MIN;
  double Ts[] = {lo * 1.05, lo * 1.5, lo * 3, 0.3 * c.T_c, 0.7 * c.T_c, c.T_c,
                 1.5 * c.T_c, 3 * c.T_c, 10 * c.T_c, 100 * c.T_c};
  size_t n = sizeof Ts / sizeof Ts[0];
  sqw_steady s[10];
  int ps[10];
  if ((st = sqw_flow_curve(cx->model, Ts, n, s, ps, &err))) return report(st, &err);
  printf("\nflow curve (unstable: fixed-shear Jacobian has an eigenvalue with Re > 0)\n");
  printf("%14s %14s %14s %14s %7s %5s %9s %14s\n", "T", "gammadot", "eta", "dT", "branch",
         "piece", "stable", "T/T_Bagnold");
  for (size_t i = 0; i < n; i++) {
    if (ps[i] != SQW_OK) {
      printf("%14.6g %14s\n", Ts[i], "no steady state");
      continue;
    }
    sqw_bagnold b;
    double ratio = sqw_bagnold_eval(cx->model, s[i].gammadot, &b, NULL) == SQW_OK
                       ? s[i].T / b.T : NAN;
    /* at T_c itself the slope and the leading eigenvalue are zero */
    int at_c = Ts[i] == c.T_c;
    printf("%14.6g %14.6g %14.6g %14.6g %7s %5d %9s %14.6g\n", s[i].T, s[i].gammadot,
           s[i].eta, s[i].dT, at_c ? "both" : branch_name(s[i].branch), s[i].piece,
           at_c ? "marginal" : s[i].stable ? "yes" : "no", ratio);
  }
  return EXIT_SUMMARY_PRINTED;
}

int cmd_clusters(cli_ctx *cx, doc *d); /* clusters.c */
int cmd_md(cli_ctx *cx, doc *d);       /* md.c */

const command commands[] = {
    {"summary", "the main job: critical point and flow curve for the parameters",
     "", {NULL}, {NULL}, FMT_TEXT, cmd_summary},
    {"version", "print the library version", "", {NULL}, {NULL}, FMT_TEXT,
     cmd_version},
    {"integrals",
     "reduced integrals zeta1, nu0, nu11, nu12 and their T-derivatives at T",
     "--T T", {"T", NULL}, {"T", NULL}, FMT_TEXT, cmd_integrals},
    {"rates", "collision frequency nu and cooling rate zeta (1/t0) at T",
     "--T T", {"T", NULL}, {"T", NULL}, FMT_TEXT, cmd_rates},
    {"bagnold", "hard-sphere Bagnold T, eta, dT at a shear rate",
     "--gammadot G", {"gammadot", NULL}, {"gammadot", NULL}, FMT_TEXT,
     cmd_bagnold},
    {"steady", "steady state at T: gammadot, eta, Pxy, dP, dT, stability",
     "--T T", {"T", NULL}, {"T", NULL}, FMT_TEXT, cmd_steady},
    {"shear", "every steady state at a shear rate, one per monotone piece",
     "--gammadot G", {"gammadot", NULL}, {"gammadot", NULL}, FMT_TEXT, cmd_shear},
    {"flow", "flow curve at N log-spaced temperatures in [Tmin, Tmax]",
     "--Tmin A --Tmax B --n N", {"Tmin", "Tmax", "n", NULL}, {"Tmin", "Tmax", "n", NULL},
     FMT_CSV, cmd_flow},
    {"critical", "critical point T_c, gammadot_c, eta_c, C1, C2, T_lb, T_nu0, every fold",
     "", {NULL}, {NULL}, FMT_TEXT, cmd_critical},
    {"map", "T_c, gammadot_c over an (e, lambda) grid, one table build per lambda", "--e-list E1,E2,... --lambda-list L1,L2,...", {"e-list", "lambda-list", NULL}, {"e-list", "lambda-list", NULL}, FMT_CSV, cmd_map},
    {"evolve", "time series of T, dP, Pxy at a fixed shear rate, and why it stopped",
     "--gammadot G --T0 T [--dP0 X --Pxy0 Y] --tmax t [--points N]",
     {"gammadot", "T0", "dP0", "Pxy0", "tmax", "points", NULL}, {"gammadot", "T0", "tmax", NULL},
     FMT_TEXT, cmd_evolve},
    {"stability", "eigenvalues of the fixed-shear Jacobian or the paper's matrix at T",
     "--T T [--matrix fixed-shear|paper] [--s-linear yes|no]",
     {"T", "matrix", "s-linear", NULL}, {"T", NULL}, FMT_TEXT,
     cmd_stability},
    {"clusters", "cluster statistics (n_clusters, M2, largest, c_k) of an extended XYZ snapshot",
     "--snapshot FILE [--cutoff X (lambda)] [--shift D] [--boundary lees-edwards|walls|periodic]"
     " [--kmin A --kmax B: fit c_k ~ k^-beta]",
     {"snapshot", "cutoff", "shift", "boundary", "kmin", "kmax", NULL}, {"snapshot", NULL},
     FMT_TEXT, cmd_clusters},
    {"md", "event-driven MD: time series and steady T, eta, dT with error bars",
     "[--gammadot G --cells K --boundary lees-edwards|walls|periodic --wall bounce-back|printed "
     "--T0 T --time t --discard t --sample dt --seed S --eps 1|0 --snapshot FILE "
     "--snapshot-every dt --ck FILE]",
     {"gammadot", "cells", "boundary", "wall", "T0", "time", "discard", "sample", "seed", "eps",
      "snapshot", "snapshot-every", "ck", NULL}, {NULL}, FMT_TEXT, cmd_md},
};
const int ncommands = (int)(sizeof commands / sizeof commands[0]);
