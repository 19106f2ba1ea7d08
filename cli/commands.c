/* commands.c - the subcommands of sqwell. */
#include <math.h>
#include <stdio.h>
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

/* The main job: what a newcomer wants to see first. */
static int cmd_summary(cli_ctx *cx, doc *d) {
  sqw_rates r;
  sqw_error err = {0, ""};
  double T = 1.0;
  int st = sqw_rates_eval(cx->model, T, &r, &err);
  if (st) return report(st, &err);
  doc_num(d, "e", cx->params.e);
  doc_num(d, "lambda", cx->params.lambda);
  doc_num(d, "phi", cx->params.phi);
  doc_str(d, "nu12", cx->params.nu12 == SQW_NU12_PRINTED ? "printed" : "derived");
  doc_num(d, "T", T);
  doc_num(d, "nu", r.nu.value);
  doc_num(d, "zeta", r.zeta.value);
  return EXIT_OK;
}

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
};
const int ncommands = (int)(sizeof commands / sizeof commands[0]);
