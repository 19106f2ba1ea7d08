/* SPDX-License-Identifier: GPL-3.0-or-later */
/* commands.c - the subcommands of sqwell on one model (the others: map.c,
 * md.c, clusters.c, summary.c), and the list of every command. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

/* Options shared by several commands: a temperature, a shear rate. */
#define T_RANGE .lo = SQW_T_MIN, .hi = SQW_T_MAX
#define GAMMADOT_RANGE .lo = 0, .lo_open = 1, .hi = HUGE_VAL

static int cmd_version(cli_ctx *cx, doc *d) {
  (void)cx;
  doc_str(d, "version", sqw_version());
  doc_num(d, "version_number", sqw_version_number());
  return EXIT_OK;
}

/* --T T alone: integrals, rates, steady */
typedef struct T_args {
  double T;
} T_args;
static const opt_spec T_opts[] = {
    {.name = "T", OPT_NUM(T_args, T), T_RANGE, .required = 1, .meta = "T", .help = "temperature"},
};

static int cmd_integrals(cli_ctx *cx, doc *d) {
  const T_args *a = cx->args;
  sqw_integrals I;
  sqw_error err = {0};
  int st = sqw_integrals_eval(cx->model, a->T, &I, &err);
  if (st) return report(cx, st, &err);
  doc_num(d, "lambda", cx->params.lambda);
  doc_num(d, "T", a->T);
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
  const T_args *a = cx->args;
  sqw_rates r;
  sqw_error err = {0};
  int st = sqw_rates_eval(cx->model, a->T, &r, &err);
  if (st) return report(cx, st, &err);
  doc_num(d, "T", a->T);
  doc_num(d, "nu", r.nu.value);
  doc_num(d, "zeta", r.zeta.value);
  doc_num(d, "dnu_dT", r.nu.d1);
  doc_num(d, "dzeta_dT", r.zeta.d1);
  return EXIT_OK;
}

/* --gammadot G alone: bagnold, shear */
typedef struct G_args {
  double gammadot;
} G_args;
static const opt_spec G_opts[] = {
    {.name = "gammadot", OPT_NUM(G_args, gammadot), GAMMADOT_RANGE, .required = 1, .meta = "G",
     .help = "shear rate (its Bagnold temperature at most 1e12)"},
};

static int check_G(cli_ctx *cx) { return check_gammadot(cx, ((const G_args *)cx->args)->gammadot); }

static int cmd_bagnold(cli_ctx *cx, doc *d) {
  const G_args *a = cx->args;
  sqw_bagnold b;
  sqw_error err = {0};
  int st = sqw_bagnold_eval(cx->model, a->gammadot, &b, &err);
  if (st) return report(cx, st, &err);
  doc_num(d, "gammadot", b.gammadot);
  doc_num(d, "T", b.T);
  doc_num(d, "eta", b.eta);
  doc_num(d, "dT", b.dT);
  return EXIT_OK;
}

const char *branch_name(sqw_branch b) {
  return b == SQW_BRANCH_UPPER ? "upper" : "lower";
}

/* The fields of one steady state, as a row or (doc_fields) as scalars. */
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
  const T_args *a = cx->args;
  sqw_steady s;
  sqw_error err = {0};
  int st = sqw_steady_eval(cx->model, a->T, &s, &err);
  if (st) return report(cx, st, &err);
  row r = {.n = 0};
  steady_row(&r, &s, 0);
  doc_fields(d, &r); /* bounded as every field is */
  return EXIT_OK;
}

/* enskog: --T T or --gammadot G (one of them) */
typedef struct enskog_args {
  double T, gammadot;
} enskog_args;
static const opt_spec enskog_opts[] = {
    {.name = "T", OPT_NUM(enskog_args, T), T_RANGE, .meta = "T",
     .help = "the state at this temperature"},
    {.name = "gammadot", OPT_NUM(enskog_args, gammadot), GAMMADOT_RANGE, .meta = "G",
     .help = "or the hottest state at this shear rate"},
};

static int check_enskog(cli_ctx *cx) {
  const enskog_args *a = cx->args;
  if (isnan(a->T) == isnan(a->gammadot)) {
    fprintf(stderr, "sqwell: command enskog needs %s of --T and --gammadot\n"
                    "(see sqwell --help)\n", isnan(a->T) ? "one" : "only one");
    return EXIT_USAGE;
  }
  return isnan(a->gammadot) ? EXIT_OK : check_gammadot(cx, a->gammadot);
}

static int cmd_enskog(cli_ctx *cx, doc *d) {
  const enskog_args *a = cx->args;
  sqw_enskog s;
  sqw_error err = {0};
  int st = isnan(a->gammadot) ? sqw_enskog_eval(cx->model, a->T, &s, &err)
                              : sqw_enskog_find(cx->model, a->gammadot, &s, &err);
  if (st) return report(cx, st, &err);
  doc_str(d, "density", cx->params.density == SQW_DENSITY_ENSKOG ? "enskog" : "dilute");
  doc_str(d, "hardcore", cx->params.hardcore == SQW_HARDCORE_EXACT ? "exact" : "first-order");
  doc_num(d, "chi", s.chi);
  doc_num(d, "T", s.T);
  doc_num(d, "gammadot", s.gammadot);
  doc_num(d, "eta", s.eta);
  doc_num(d, "eta_k", s.eta_k);
  doc_num(d, "Pxy", s.Pxy);
  doc_num(d, "Pxy_k", s.Pxy_k);
  doc_num(d, "p", s.p);
  doc_num(d, "p_k", s.p_k);
  doc_num(d, "dP", s.dP);
  doc_num(d, "dP_k", s.dP_k);
  doc_num(d, "dT", s.dT);
  doc_num(d, "Pxx", s.Pxx);
  doc_num(d, "Pyy", s.Pyy);
  doc_num(d, "Pzz", s.Pzz);
  return EXIT_OK;
}

static int cmd_shear(cli_ctx *cx, doc *d) {
  double g = ((const G_args *)cx->args)->gammadot;
  size_t n;
  sqw_error err = {0};
  int st = sqw_steady_find(cx->model, g, NULL, 0, &n, &err);
  if (st) return report(cx, st, &err);
  sqw_steady *s = malloc((n ? n : 1) * sizeof *s);
  if (!s) {
    cli_err(cx, "sqwell: out of memory for %zu states\n", n);
    return EXIT_NUM;
  }
  if ((st = sqw_steady_find(cx->model, g, s, n, &n, &err))) {
    free(s);
    return report(cx, st, &err);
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

/* flow: counts are --points everywhere (--n was flow's own spelling).
 * Without --Tmin the curve starts just above T_lb, where it begins (below
 * T_lb there is no steady state); --Tmax 1000 reaches the Bagnold regime. */
typedef struct flow_args {
  double Tmin, Tmax;
  long long points;
} flow_args;
enum { FLOW_TMIN, FLOW_TMAX, FLOW_POINTS };
#define FLOW_TMIN_OVER_TLB 1.01
static const opt_spec flow_opts[] = {
    [FLOW_TMIN] = {.name = "Tmin", OPT_NUM(flow_args, Tmin), T_RANGE, .meta = "A",
                   .help = "lowest temperature, by default 1.01 T_lb (the curve starts at T_lb; 1e-8 if none)"},
    [FLOW_TMAX] = {.name = "Tmax", OPT_NUM(flow_args, Tmax), T_RANGE, .def = "1000", .meta = "B",
                   .help = "highest temperature, > Tmin"},
    [FLOW_POINTS] = {.name = "points", OPT_INT(flow_args, points), .lo = 2, .hi = 1e6,
                     .def = "50", .meta = "N", .help = "number of log-spaced temperatures",
                     .alias = "n"},
};

/* Tmin < Tmax, with Tmin as given or as its default (tmin_text NULL) */
static int flow_range_error(cli_ctx *cx, double Tmin, const char *tmin_text) {
  const char *tmax = cx->given[FLOW_TMAX].name ? OPT_QUOTED(cx, FLOW_TMAX) : "1000 (the default)";
  /* the values as given: "%g" would print 1.00000000001e12 as 1e+12 */
  if (tmin_text)
    cli_err(cx, "sqwell: --Tmax = %s is out of range: need Tmin = %s < Tmax <= %g\n", tmax,
            tmin_text, SQW_T_MAX);
  else
    cli_err(cx,
            "sqwell: --Tmax = %s is out of range: need Tmin = %g T_lb = %.10g (the default) "
            "< Tmax <= %g\n",
            tmax, FLOW_TMIN_OVER_TLB, Tmin, SQW_T_MAX);
  return EXIT_USAGE;
}

static int check_flow(cli_ctx *cx) {
  const flow_args *a = cx->args;
  if (isnan(a->Tmin) || a->Tmax > a->Tmin) return EXIT_OK; /* the default: after the model */
  return flow_range_error(cx, a->Tmin, OPT_QUOTED(cx, FLOW_TMIN));
}

/* Rows of the flow curve are computed and written FLOW_CHUNK at a time, so
 * that memory does not grow with --points. */
#define FLOW_CHUNK 1024

/* A temperature without a steady state (below T_lb) keeps its row, with
 * exists false and no values. */
static void flow_row(row *r, double T, const sqw_steady *s, int status) {
  if (status == SQW_OK) {
    row_bool(r, "exists", 1);
    steady_row(r, s, 1);
    return;
  }
  row_bool(r, "exists", 0);
  row_null(r, "branch");
  row_null(r, "piece");
  row_num(r, "T", T);
  const char *keys[] = {"gammadot", "eta", "Pxy", "dP", "dT", "stable"};
  for (int k = 0; k < 6; k++) row_null(r, keys[k]);
}

static int cmd_flow(cli_ctx *cx, doc *d) {
  const flow_args *a = cx->args;
  double Tmin = a->Tmin, Tmax = a->Tmax;
  if (isnan(Tmin)) {
    sqw_critical c;
    sqw_error err = {0};
    int st = sqw_critical_find(cx->model, &c, &err);
    if (st == SQW_ENOSOL && cx->params.e == 1) { /* said in flow's words, not critical's */
      cli_err(cx, "sqwell: --e = %s: no sheared steady state exists at e = 1 (no cooling, "
                  "zeta = 0), so there is no flow curve (its default --Tmin is %g T_lb; with "
                  "--Tmin every row says exists false)\n",
              cx->global_given[G_E].name ? quote(&(quoted){{0}}, cx->global_given[G_E].value) : "1",
              FLOW_TMIN_OVER_TLB);
      return EXIT_NOSOL;
    }
    /* no minimum (ENOSOL at e < 1) means no T_lb either (gammadot rises
     * to infinity at T_lb and in Bagnold's limit, so a T_lb makes one):
     * the curve runs down to SQW_T_MIN, where the default starts */
    if (st == SQW_ENOSOL) c.T_lb = NAN;
    else if (st) return report(cx, st, &err);
    Tmin = isfinite(c.T_lb) ? FLOW_TMIN_OVER_TLB * c.T_lb : SQW_T_MIN;
    if (!(Tmax > Tmin)) return flow_range_error(cx, Tmin, NULL);
  }
  size_t n = (size_t)a->points;
  double T[FLOW_CHUNK];
  sqw_steady s[FLOW_CHUNK];
  int ps[FLOW_CHUNK], rc;
  doc_list(d, "points");
  for (size_t i0 = 0; i0 < n; i0 += FLOW_CHUNK) {
    size_t m = n - i0 < FLOW_CHUNK ? n - i0 : FLOW_CHUNK;
    for (size_t k = 0; k < m; k++) {
      size_t i = i0 + k;
      T[k] = i == n - 1 ? Tmax : Tmin * pow(Tmax / Tmin, (double)i / (double)(n - 1));
    }
    sqw_error err = {0};
    int st = sqw_flow_curve_eval(cx->model, T, m, s, ps, &err);
    if (st) return report(cx, st, &err); /* rows before i0 are already out */
    for (size_t k = 0; k < m; k++) {
      row *r = doc_row(d);
      if (!r) break;
      flow_row(r, T[k], &s[k], ps[k]);
    }
    if ((rc = emit_rows(cx, d))) return rc;
  }
  return EXIT_OK;
}

const char *fold_kind_name(sqw_fold_kind k) {
  return k == SQW_FOLD_MIN ? "minimum" : "maximum";
}

/* Every fold of the flow curve as a list "folds" (hottest first). */
void critical_doc(doc *d, const sqw_critical *c, const sqw_fold *f, size_t nf) {
  doc_num(d, "T_c", c->T_c);
  doc_num(d, "gammadot_c", c->gammadot_c);
  doc_num(d, "eta_c", c->eta_c);
  doc_num(d, "C1", c->C1);
  doc_num(d, "C2", c->C2);
  if (isfinite(c->T_lb)) doc_num(d, "T_lb", c->T_lb); else doc_null(d, "T_lb");
  if (isfinite(c->T_nu0)) doc_num(d, "T_nu0", c->T_nu0); else doc_null(d, "T_nu0");
  doc_num(d, "n_folds", (double)c->n_folds);
  doc_num(d, "sqrt_law", c->sqrt_law); /* last: the 0.2.0 columns keep their places */
  doc_list(d, "folds");
  for (size_t i = 0; i < nf; i++) {
    row *r = doc_row(d);
    if (!r) break;
    row_str(r, "kind", fold_kind_name(f[i].kind));
    row_num(r, "T", f[i].T);
    row_num(r, "gammadot", f[i].gammadot);
    row_num(r, "eta", f[i].eta);
    row_bool(r, "global_minimum", f[i].T == c->T_c);
  }
}

static int cmd_critical(cli_ctx *cx, doc *d) {
  sqw_critical c;
  sqw_error err = {0};
  size_t n;
  int st = sqw_critical_find(cx->model, &c, &err);
  if (!st) st = sqw_folds_find(cx->model, NULL, 0, &n, &err);
  if (st) return report(cx, st, &err);
  sqw_fold *f = malloc((n ? n : 1) * sizeof *f);
  if (!f) {
    cli_err(cx, "sqwell: out of memory for %zu folds\n", n);
    return EXIT_NUM;
  }
  if ((st = sqw_folds_find(cx->model, f, n, &n, &err))) {
    free(f);
    return report(cx, st, &err);
  }
  critical_doc(d, &c, f, n);
  free(f);
  return EXIT_OK;
}

typedef struct stability_args {
  double T;
  int matrix, s_linear;
} stability_args;
static const char *const matrix_words[] = {"fixed-shear", "paper", NULL};
static const char *const no_yes[] = {"no", "yes", NULL};
static const opt_spec stability_opts[] = {
    {.name = "T", OPT_NUM(stability_args, T), T_RANGE, .required = 1, .meta = "T",
     .help = "temperature"},
    {.name = "matrix", OPT_ENUM(stability_args, matrix, matrix_words), .def = "fixed-shear",
     .help = "the fixed-shear Jacobian or the paper's matrix M"},
    {.name = "s-linear", OPT_ENUM(stability_args, s_linear, no_yes), .def = "no",
     .help = "also the paper's approximation -A3/A2 (s_linear)"},
};

static int cmd_stability(cli_ctx *cx, doc *d) {
  const stability_args *a = cx->args;
  static const sqw_matrix kinds[] = {SQW_MATRIX_FIXED_SHEAR, SQW_MATRIX_PAPER};
  sqw_stability s;
  sqw_error err = {0};
  int st = sqw_stability_eval(cx->model, a->T, kinds[a->matrix], &s, &err);
  if (st) return report(cx, st, &err);
  doc_num(d, "T", a->T);
  doc_str(d, "matrix", matrix_words[a->matrix]);
  if (a->s_linear) doc_num(d, "s_linear", s.s_linear);
  doc_list(d, "eigenvalues");
  for (int i = 0; i < 3; i++) {
    row *r = doc_row(d);
    if (!r) break;
    row_num(r, "re", s.eig[i].re);
    row_num(r, "im", s.eig[i].im);
  }
  return EXIT_OK;
}

/* evolve: times are --time everywhere (--tmax was evolve's own spelling,
 * one letter from flow's temperature --Tmax) */
typedef struct evolve_args {
  double gammadot, T0, dP0, Pxy0, time;
  long long points;
} evolve_args;
static const opt_spec evolve_opts[] = {
    {.name = "gammadot", OPT_NUM(evolve_args, gammadot), GAMMADOT_RANGE, .required = 1,
     .meta = "G", .help = "shear rate"},
    {.name = "T0", OPT_NUM(evolve_args, T0), T_RANGE, .required = 1, .meta = "T",
     .help = "start temperature, above T_lb"},
    {.name = "dP0", OPT_NUM(evolve_args, dP0), OPT_ANY, .def = "0", .meta = "X",
     .help = "start normal-stress difference, -1.5 T0 <= X <= 3 T0"},
    {.name = "Pxy0", OPT_NUM(evolve_args, Pxy0), OPT_ANY, .def = "0", .meta = "Y",
     .help = "start shear stress, Y^2 <= Pxx Pyy"},
    {.name = "time", OPT_NUM(evolve_args, time), .lo = 0, .lo_open = 1, .hi = SQW_TMAX_MAX,
     .required = 1, .meta = "t", .help = "time limit", .alias = "tmax"},
    {.name = "points", OPT_INT(evolve_args, points), .lo = 2, .hi = 1e6, .def = "200",
     .meta = "N", .help = "at most this many points of the series"},
};

/* The start and the limits before any model: sqw_evolve_opts_check. */
static sqw_evolve_opts evolve_opts_of(const evolve_args *a) {
  sqw_evolve_opts o = {.gammadot = a->gammadot, .T0 = a->T0, .dP0 = a->dP0, .Pxy0 = a->Pxy0,
                       .tmax = a->time, .steady_tol = 0};
  return o;
}

static int check_evolve(cli_ctx *cx) {
  const evolve_args *a = cx->args;
  sqw_evolve_opts o = evolve_opts_of(a);
  sqw_error err = {0};
  int st = sqw_evolve_opts_check(&o, &err);
  if (st) return report(cx, st, &err);
  return check_gammadot(cx, a->gammadot);
}

static int cmd_evolve(cli_ctx *cx, doc *d) {
  const evolve_args *a = cx->args;
  sqw_evolve_opts o = evolve_opts_of(a);
  size_t cap = (size_t)a->points, n = 0;
  sqw_evolve_point *pts = malloc(cap * sizeof *pts);
  if (!pts) {
    cli_err(cx, "sqwell: out of memory for %zu points\n", cap);
    return EXIT_NUM;
  }
  sqw_evolve_stop why;
  sqw_error err = {0};
  int st = sqw_evolve_run(cx->model, &o, pts, cap, &n, &why, &err);
  if (st) {
    free(pts);
    return report(cx, st, &err);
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

typedef struct no_args {
  char unused;
} no_args;
static const opt_spec no_opts[1]; /* nopts 0 below */
#define CMD_NO_OPTS .opts = no_opts, .nopts = 0, .args_size = sizeof(no_args)

static const command version_def = {"version", "print the library version", CMD_NO_OPTS,
                                    FMT_TEXT, MODEL_NONE, NULL, cmd_version,
    .globals = GU(G_FORMAT), .indifferent = GU_MODEL};
static const command integrals_def = {
    "integrals", "reduced integrals zeta1, nu0, nu11, nu12 and their T-derivatives at T",
    CMD_OPTS(T_opts, T_args), FMT_TEXT, MODEL_FULL, NULL, cmd_integrals,
    .globals = GU(G_LAMBDA) | GU(G_NU12) | GU(G_METHOD) | GU(G_FORMAT),
    .indifferent = GU(G_E) | GU(G_PHI) | GU(G_HARDCORE) | GU(G_DENSITY)};
static const command rates_def = {
    "rates", "collision frequency nu and cooling rate zeta (1/t0) at T",
    CMD_OPTS(T_opts, T_args), FMT_TEXT, MODEL_FULL, NULL, cmd_rates,
    .globals = GU_ALL};
static const command bagnold_def = {
    "bagnold", "hard-sphere Bagnold T, eta, dT at a shear rate", CMD_OPTS(G_opts, G_args),
    FMT_TEXT, MODEL_LIGHT, check_G, cmd_bagnold,
    .globals = GU(G_E) | GU(G_PHI) | GU(G_DENSITY) | GU(G_FORMAT), .dilute_only = 1,
    .indifferent = GU(G_LAMBDA) | GU(G_NU12) | GU(G_METHOD) | GU(G_HARDCORE)};
static const command steady_def = {
    "steady", "steady state at T: gammadot, eta, Pxy, dP, dT, stability",
    CMD_OPTS(T_opts, T_args), FMT_TEXT, MODEL_FULL, NULL, cmd_steady,
    .globals = GU_ALL, .dilute_only = 1};
static const command shear_def = {
    "shear", "every steady state at a shear rate, one per monotone piece",
    CMD_OPTS(G_opts, G_args), FMT_TEXT, MODEL_FULL, check_G, cmd_shear,
    .globals = GU_ALL, .dilute_only = 1};
static const command enskog_def = {
    "enskog", "Grad-Enskog steady state at T or at a shear rate: total and kinetic stresses",
    CMD_OPTS(enskog_opts, enskog_args), FMT_TEXT, MODEL_FULL, check_enskog, cmd_enskog,
    .globals = GU_ALL};
static const command flow_def = {
    "flow", "flow curve at N log-spaced temperatures in [Tmin, Tmax]",
    CMD_OPTS(flow_opts, flow_args), FMT_TEXT, MODEL_FULL, check_flow, cmd_flow,
    .globals = GU_ALL, .dilute_only = 1};
static const command critical_def = {
    "critical", "critical point T_c, gammadot_c, eta_c, C1, C2, T_lb, T_nu0, every fold",
    CMD_NO_OPTS, FMT_TEXT, MODEL_FULL, NULL, cmd_critical,
    .globals = GU_ALL, .dilute_only = 1};
static const command evolve_def = {
    "evolve", "time series of T, dP, Pxy at a fixed shear rate, and why it stopped",
    CMD_OPTS(evolve_opts, evolve_args), FMT_TEXT, MODEL_FULL, check_evolve, cmd_evolve,
    .globals = GU_ALL, .dilute_only = 1};
static const command stability_def = {
    "stability", "eigenvalues of the fixed-shear Jacobian or the paper's matrix at T",
    CMD_OPTS(stability_opts, stability_args), FMT_TEXT, MODEL_FULL, NULL, cmd_stability,
    .globals = GU_ALL, .dilute_only = 1};

/* commands[0] is what runs without a command */
const command *const commands[] = {
    &cmd_summary_def, &version_def, &integrals_def, &rates_def, &bagnold_def, &steady_def,
    &shear_def, &enskog_def, &flow_def, &critical_def, &cmd_map_def, &evolve_def, &stability_def,
    &cmd_clusters_def, &cmd_md_def, &cmd_sweep_def,
};
const int ncommands = (int)(sizeof commands / sizeof commands[0]);
