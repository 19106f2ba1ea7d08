/* SPDX-License-Identifier: GPL-3.0-or-later */
/* sqwell.c - command-line front end: option parsing and dispatch.
 *
 *   sqwell [global options] [COMMAND [options]]
 *
 * Options take a value as "--name value" or "--name=value", may stand
 * before or after the command, and may be given once each.  Everything
 * is checked (options.c, then the parameters, then the command's own
 * check) before a model exists, and a model is made only for a command
 * that needs one. */
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

/* The global options: the model's parameters and the output format. */
typedef struct global_args {
  double e, lambda, phi;
  int nu12, method, hardcore, density, format;
} global_args;

static const char *const nu12_words[] = {"printed", "derived", NULL};
static const char *const method_words[] = {"fast", "plain", NULL};
static const char *const hardcore_words[] = {"first-order", "exact", NULL};
static const char *const density_words[] = {"dilute", "enskog", NULL};
static const char *const format_words[] = {"text", "csv", "json", NULL};

/* e, lambda and phi have no default here: unset keeps sqw_params_default's,
 * which the help quotes; their ranges are sqw_params_check's, stated by
 * the parser so that a message gives every value it accepts (a subnormal
 * e is no value of "0 < e <= 1") */
static const opt_spec global_opts[NGLOBAL] = {
    [G_E] = {.name = "e", OPT_NUM(global_args, e), .lo = 0, .lo_open = 1, .hi = 1, .meta = "E",
             .help = "restitution coefficient (unset: 0.99)"},
    [G_LAMBDA] = {.name = "lambda", OPT_NUM(global_args, lambda), .lo = SQW_LAMBDA_MIN,
                  .hi = SQW_LAMBDA_MAX, .meta = "L", .help = "well range / diameter (unset: 1.5)"},
    [G_PHI] = {.name = "phi", OPT_NUM(global_args, phi), .lo = SQW_PHI_MIN, .hi = 0.5,
               .hi_open = 1, .meta = "PHI", .help = "packing fraction (unset: 0.01)"},
    [G_NU12] = {.name = "nu12", OPT_ENUM(global_args, nu12, nu12_words), .def = "printed",
                .help = "prefactor of nu12: 2/5 as printed, or 1/5 as derived"},
    [G_METHOD] = {.name = "method", OPT_ENUM(global_args, method, method_words), .def = "fast",
                  .help = "tabulated fast path, or adaptive 2D quadrature at every T (the oracle)"},
    [G_HARDCORE] = {.name = "hardcore", OPT_ENUM(global_args, hardcore, hardcore_words),
                    .def = "first-order", .help = "hard core first order in 1-e (the paper), or exact in e"},
    [G_DENSITY] = {.name = "density", OPT_ENUM(global_args, density, density_words),
                   .def = "dilute",
                   .help = "Boltzmann gas, or Enskog (chi(phi), collisional transfer: command enskog)"},
    [G_FORMAT] = {.name = "format", OPT_ENUM(global_args, format, format_words),
                  .help = "output format (text; csv for map)"},
};

static void print_global_help(FILE *fp) {
  fprintf(fp,
          "usage: sqwell [global options] [COMMAND [options]]\n"
          "\n"
          "Kinetic theory of sheared dilute cohesive granular gases\n"
          "(square-well inelastic spheres, Takada & Hayakawa).  With no\n"
          "command it prints the main job for the given parameters.\n"
          "\n"
          "global options:\n");
  opt_help(global_opts, NGLOBAL, fp);
  fprintf(fp, "  %-22s %s\n\ncommands:\n", "-h, --help",
          "this help; sqwell COMMAND --help for one command");
  for (int i = 0; i < ncommands; i++)
    fprintf(fp, "  %-12s %s\n", commands[i]->name, commands[i]->summary);
  fprintf(fp,
          "\nexit status: 0 success, 1 no solution exists, 2 usage error or\n"
          "invalid input, 3 numerical failure or output not written, 128+N\n"
          "stopped by signal N (md, sweep: temporaries removed).  Errors go\n"
          "to stderr.\n");
}

static void print_command_help(const command *c) {
  printf("usage: sqwell [global options] %s%s\n\n%s\n", c->name,
         c->nopts ? " [options]" : "", c->summary);
  if (c->nopts) {
    printf("\noptions:\n");
    opt_help(c->opts, c->nopts, stdout);
  }
  printf("\nSee sqwell --help for the global options.\n");
}

void cli_err(const cli_ctx *cx, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  vfprintf(cx && cx->errf ? cx->errf : stderr, fmt, ap);
  va_end(ap);
}

int cli_write_failed(const cli_ctx *cx, int errnum) {
  if (errnum) cli_err(cx, "sqwell: cannot write the output (%s)\n", CLI_STRERROR(errnum));
  else cli_err(cx, "sqwell: cannot write the output\n");
  return EXIT_WRITE_FAILED;
}

/* Why a document did not render: memory, a field past its capacity (a
 * bug: a test of the command shows it), or the write. */
static int render_failed(const cli_ctx *cx, const doc *d, int errnum) {
  if (d->overflow) {
    cli_err(cx, "sqwell: internal error: output field '%s' exceeds the document's "
                    "capacity (output.h)\n", d->overflow);
    return EXIT_NUM;
  }
  if (d->oom) {
    cli_err(cx, "sqwell: out of memory\n");
    return EXIT_NUM;
  }
  return cli_write_failed(cx, errnum);
}

int emit_rows(cli_ctx *cx, doc *d) {
  errno = 0;
  return doc_flush(d, cx->format, cx->out ? cx->out : stdout) ? render_failed(cx, d, errno)
                                                              : EXIT_OK;
}

/* Every path ends here.  A failed write is exit 3 even when glibc dropped
 * its buffer after the failure, so that the last fflush succeeds: hence
 * ferror, not only fflush. */
static int finish(int rc) {
  if (rc == EXIT_WRITE_FAILED) return EXIT_NUM;
  errno = 0;
  if (fflush(stdout) != 0 || ferror(stdout)) {
    cli_write_failed(NULL, errno);
    return EXIT_NUM;
  }
  return rc;
}

const char *opt_text(const cli_ctx *cx, int i) {
  if (cx->given[i].name) return cx->given[i].value;
  return cx->cmd->opts[i].def ? cx->cmd->opts[i].def : "";
}

/* The option given whose table name is the n bytes at name (a global one
 * or the command's), or NULL. */
static const opt_given *given_as(const cli_ctx *cx, const char *name, size_t n) {
  for (int i = 0; i < NGLOBAL; i++)
    if (cx->global_given && cx->global_given[i].name && strlen(global_opts[i].name) == n &&
        strncmp(global_opts[i].name, name, n) == 0)
      return &cx->global_given[i];
  for (int i = 0; cx->cmd && i < cx->cmd->nopts; i++)
    if (cx->given && cx->given[i].name && strlen(cx->cmd->opts[i].name) == n &&
        strncmp(cx->cmd->opts[i].name, name, n) == 0)
      return &cx->given[i];
  return NULL;
}

/* Prints the library's message about parameter err->param as the user
 * typed it: "--name = TYPED REST" when the parameter is an option given
 * and err->value is the value typed (0.9, not 0.90000000000000002, and
 * with the option's spelling); 0 if not.  It reads the error's fields,
 * never the message's words: REST is the message after its "param =
 * number" head, which the library writes first whenever it names one. */
static int print_as_typed(const cli_ctx *cx, const sqw_error *err, FILE *fp) {
  size_t n = strlen(err->param);
  const opt_given *g = cx && n && err->index < 0 ? given_as(cx, err->param, n) : NULL;
  double typed;
  if (!g || parse_double(g->value, &typed) != PARSE_OK || !(typed == err->value ||
      (isnan(typed) && isnan(err->value))))
    return 0;
  const char *msg = err->message, *rest = NULL;
  if (strncmp(msg, err->param, n) == 0 && strncmp(msg + n, " = ", 3) == 0) {
    char *end;
    strtod(msg + n + 3, &end);
    if (end != msg + n + 3) rest = end;
  }
  if (!rest) return 0;
  quoted q;
  fprintf(fp, "sqwell: --%s = %s%s\n", g->name, quote(&q, g->value), rest);
  return 1;
}

/* When the parameter a message names was not typed (a default, or one
 * derived from others), what was typed, so that the refusal names the
 * user's own values: " (gammadot not given; with --phi = 1e-9 as typed)". */
static void typed_context(const cli_ctx *cx, const sqw_error *err, FILE *fp) {
  size_t n = strlen(err->param);
  if (!cx || !n || given_as(cx, err->param, n)) return;
  /* only a parameter the user could have typed: an option's name */
  int alias, is_opt = opt_find(global_opts, NGLOBAL, err->param, &alias) >= 0 ||
                      (cx->cmd && opt_find(cx->cmd->opts, cx->cmd->nopts, err->param, &alias) >= 0);
  if (!is_opt) return;
  char buf[320];
  size_t k = 0;
  buf[0] = 0;
  for (int pass = 0; pass < 2; pass++) {
    const opt_spec *specs = pass ? (cx->cmd ? cx->cmd->opts : NULL) : global_opts;
    const opt_given *g = pass ? cx->given : cx->global_given;
    int ns = pass ? (cx->cmd ? cx->cmd->nopts : 0) : NGLOBAL;
    for (int i = 0; g && specs && i < ns && k < sizeof buf - 1; i++) {
      if (!g[i].name || (specs[i].type != OT_NUM && specs[i].type != OT_INT)) continue;
      quoted q;
      int w = snprintf(buf + k, sizeof buf - k, "%s--%s = %s", k ? ", " : "", g[i].name,
                       quote(&q, g[i].value));
      if (w < 0 || (size_t)w >= sizeof buf - k) {
        buf[k] = 0;
        break;
      }
      k += (size_t)w;
    }
  }
  fprintf(fp, " (%s not given%s%s%s)", err->param, k ? "; with " : "", buf, k ? " as typed" : "");
}

/* A library message on the terminal: it may carry a file name as given
 * (checkpoint paths), so control bytes go out escaped, never raw. */
static void put_clean(FILE *fp, const char *msg) {
  for (const unsigned char *c = (const unsigned char *)msg; *c; c++)
    if (*c < 0x20 || *c == 0x7f) fprintf(fp, "\\x%02x", *c);
    else fputc(*c, fp);
}

int report(const cli_ctx *cx, int status, const sqw_error *err) {
  const char *msg = err->message[0] ? err->message : sqw_strerror(status);
  FILE *fp = cx && cx->errf ? cx->errf : stderr;
  if (!print_as_typed(cx, err, fp)) {
    fputs("sqwell: ", fp);
    put_clean(fp, msg);
    typed_context(cx, err, fp);
    fputc('\n', fp);
  }
  switch (status) {
  case SQW_OK: return EXIT_OK;
  case SQW_EINVAL: return EXIT_USAGE;
  case SQW_ENOSOL: return EXIT_NOSOL;
  default: return EXIT_NUM;
  }
}

/* A model without tables: what bagnold and the checks of a shear rate
 * need (sqw_model_new of the plain path allocates and checks, no more). */
static int light_model(const sqw_params *p, sqw_model **m, sqw_error *err) {
  sqw_params q = *p;
  q.method = SQW_METHOD_PLAIN;
  return sqw_model_new(&q, m, err);
}

void model_words(doc *d, const sqw_params *p) {
  doc_str(d, "nu12", nu12_words[p->nu12 == SQW_NU12_DERIVED]);
  doc_str(d, "method", method_words[p->method == SQW_METHOD_PLAIN]);
  doc_str(d, "hardcore", hardcore_words[p->hardcore == SQW_HARDCORE_EXACT]);
  doc_str(d, "density", density_words[p->density == SQW_DENSITY_ENSKOG]);
}

/* 1 if the library refuses gammadot as out of range on model m */
static int gammadot_refused(const sqw_model *m, double g) {
  sqw_bagnold b;
  return sqw_bagnold_eval(m, g, &b, NULL) == SQW_EINVAL;
}

int check_gammadot(const cli_ctx *cx, double gammadot) {
  sqw_model *m = NULL;
  sqw_bagnold b;
  sqw_error err = {0};
  int st = light_model(&cx->params, &m, &err);
  /* the range check comes first; ENOSOL (e = 1) is for the command */
  if (st == SQW_OK && (st = sqw_bagnold_eval(m, gammadot, &b, &err)) != SQW_EINVAL) st = SQW_OK;
  const opt_given *g = given_as(cx, "gammadot", 8);
  if (st == SQW_EINVAL && g && gammadot > 0 && sqw_bagnold_eval(m, 1, &b, NULL) == SQW_OK) {
    /* above the largest shear rate whose Bagnold T is at most SQW_T_MAX
     * (T = c gammadot^2): that rate found to the ulp and stated with the
     * parser's range, every value of which is accepted (the library's
     * "0 < gammadot" offers subnormals the parser refuses) */
    double top = sqrt(SQW_T_MAX / b.T);
    for (int i = 0; i < 64 && gammadot_refused(m, top); i++) top = nextafter(top, 0);
    for (int i = 0; i < 64 && !gammadot_refused(m, nextafter(top, INFINITY)); i++)
      top = nextafter(top, INFINITY);
    char range[160];
    quoted q;
    opt_range_text(range, sizeof range, "gammadot", 0, 1, top, 0, 0, 1);
    cli_err(cx, "sqwell: --%s = %s is out of range: need %s (its Bagnold temperature would "
                "exceed T = %g above)\n", g->name, quote(&q, g->value), range, SQW_T_MAX);
    sqw_model_free(m);
    return EXIT_USAGE;
  }
  sqw_model_free(m);
  return st ? report(cx, st, &err) : EXIT_OK;
}

/* a and b: user text or the tool's own words, quoted either way */
static int usage_error(FILE *errf, const char *fmt, const char *a, const char *b) {
  quoted qa, qb;
  if (!errf) errf = stderr;
  fprintf(errf, "sqwell: ");
  fprintf(errf, fmt, quote(&qa, a), quote(&qb, b));
  fprintf(errf, "\n(see sqwell --help)\n");
  return EXIT_USAGE;
}

#define MAX_ARGS 64
#define MAX_NAME 64

/* The options of one command line, split into "--name" and value. */
typedef struct cmdline {
  opt_given opt[MAX_ARGS];
  char names[MAX_ARGS][MAX_NAME]; /* the names of "--name=value" */
  int n, help;
  const command *cmd;
} cmdline;

static int split(int argc, char **argv, cmdline *cl, FILE *errf) {
  for (int i = 1; i < argc; i++) {
    const char *a = argv[i];
    if (strcmp(a, "-h") == 0 || strcmp(a, "--help") == 0) {
      cl->help = 1;
      continue;
    }
    if (strncmp(a, "--", 2) == 0 && a[2]) {
      const char *name = a + 2, *eq = strchr(name, '='), *val;
      if (cl->n == MAX_ARGS) return usage_error(errf, "too many options%s%s", "", "");
      if (eq) {
        size_t n = (size_t)(eq - name);
        if (n >= MAX_NAME) return usage_error(errf, "unknown option '%s'%s", a, "");
        memcpy(cl->names[cl->n], name, n);
        cl->names[cl->n][n] = '\0';
        name = cl->names[cl->n];
        val = eq + 1;
      } else {
        if (i + 1 >= argc) return usage_error(errf, "option --%s needs a value%s", name, "");
        val = argv[++i];
      }
      cl->opt[cl->n++] = (opt_given){name, val};
      continue;
    }
    if (cl->cmd) return usage_error(errf, "unexpected argument '%s' after command %s", a, cl->cmd->name);
    for (int c = 0; c < ncommands; c++)
      if (strcmp(a, commands[c]->name) == 0) cl->cmd = commands[c];
    if (!cl->cmd) return usage_error(errf, "unknown command '%s'%s", a, "");
  }
  return EXIT_OK;
}

/* Assigns every option to the global table or the command's, by name or
 * deprecated alias (one line on stderr), each at most once. */
static int assign(const cmdline *cl, opt_given *gg, opt_given *cg, FILE *errf) {
  FILE *ef = errf ? errf : stderr;
  const command *cmd = cl->cmd;
  for (int i = 0; i < cl->n; i++) {
    const char *name = cl->opt[i].name;
    int alias = 0, g = opt_find(global_opts, NGLOBAL, name, &alias), o = -1;
    if (g < 0) o = opt_find(cmd->opts, cmd->nopts, name, &alias);
    if (g < 0 && o < 0)
      return usage_error(errf, "unknown option --%s for command %s", name, cmd->name);
    opt_given *slot = g >= 0 ? &gg[g] : &cg[o];
    const char *table_name = g >= 0 ? global_opts[g].name : cmd->opts[o].name;
    if (slot->name && strcmp(slot->name, name) != 0) {
      fprintf(ef, "sqwell: option --%s given twice, as --%s and as --%s (its deprecated "
              "alias)\n(see sqwell --help)\n", table_name, table_name,
              strcmp(slot->name, table_name) ? slot->name : name);
      return EXIT_USAGE;
    }
    if (slot->name) return usage_error(errf, "option --%s given twice%s", name, "");
    if (alias)
      fprintf(ef, "sqwell: --%s is deprecated: use --%s\n", name, table_name);
    *slot = cl->opt[i];
  }
  for (int i = 0; i < cmd->nopts; i++)
    if (cmd->opts[i].required && !cg[i].name)
      return usage_error(errf, "command %s needs --%s", cmd->name, cmd->opts[i].name);
  return EXIT_OK;
}

/* The global options into cx: parameters (checked) and format. */
static int set_globals(cli_ctx *cx, const opt_given *gg) {
  global_args g;
  int rc = opt_parse(global_opts, NGLOBAL, gg, &g, cx->errf);
  if (rc) return rc;
  sqw_params *p = &cx->params;
  if (!isnan(g.e)) p->e = g.e; /* NAN: not given (a given NAN is refused) */
  if (!isnan(g.lambda)) p->lambda = g.lambda;
  if (!isnan(g.phi)) p->phi = g.phi;
  p->nu12 = g.nu12 == 1 ? SQW_NU12_DERIVED : SQW_NU12_PRINTED;
  p->method = g.method == 1 ? SQW_METHOD_PLAIN : SQW_METHOD_FAST;
  p->hardcore = g.hardcore == 1 ? SQW_HARDCORE_EXACT : SQW_HARDCORE_FIRST_ORDER;
  p->density = g.density == 1 ? SQW_DENSITY_ENSKOG : SQW_DENSITY_DILUTE;
  static const out_format formats[] = {FMT_TEXT, FMT_CSV, FMT_JSON};
  cx->format = g.format >= 0 ? formats[g.format] : cx->cmd->default_format;
  sqw_error err = {0};
  int st = sqw_params_check(p, &err);
  return st ? report(cx, st, &err) : EXIT_OK;
}

/* Runs the command with its parsed arguments; the model as it needs.  With
 * `take` the document is handed to it (while the arguments it may point
 * into are alive) instead of being rendered; with check_only nothing runs
 * past the command's checks. */
/* Every global option given is one the command reads (command.globals,
 * and its unused() for this run), one its result does not depend on (a
 * note on stderr says so), or refused here, naming it as typed; and a
 * dilute-only command is refused --density enskog: an option accepted and
 * then silently ignored (map's --e), or failing once the model is built
 * ("no convergence" rows of map), is neither. */
static int check_globals(const cli_ctx *cx) {
  const command *c = cx->cmd;
  for (int g = 0; g < NGLOBAL; g++) {
    const opt_given *v = &cx->global_given[g];
    if (!v->name) continue;
    char buf[200], uses[160];
    const char *why = c->unused ? c->unused(cx, g, buf, sizeof buf) : NULL;
    int reads = (c->globals & GU(g)) != 0;
    if (reads && !why) continue;
    if (!why) { /* the ones it reads, as a hint */
      size_t k = 0;
      uses[0] = 0;
      for (int h = 0; h < G_FORMAT && k < sizeof uses; h++)
        if (c->globals & GU(h))
          k += (size_t)snprintf(uses + k, sizeof uses - k, "%s--%s", k ? ", " : "",
                                global_opts[h].name);
      if (k) snprintf(buf, sizeof buf, "of the model's options it reads only %s", uses);
      else snprintf(buf, sizeof buf, "it reads none of the model's options");
      why = buf;
    }
    quoted q;
    if (reads || (c->indifferent & GU(g))) { /* the result is the same with it: said, not refused */
      cli_err(cx, "sqwell: note: --%s = %s does not enter command %s (%s)\n", v->name,
              quote(&q, v->value), c->name, why);
      continue;
    }
    cli_err(cx, "sqwell: --%s = %s: command %s does not use it (%s); refused rather than "
                "ignored\n", v->name, quote(&q, v->value), c->name, why);
    return EXIT_USAGE;
  }
  if (c->dilute_only && cx->params.density == SQW_DENSITY_ENSKOG) {
    quoted q;
    cli_err(cx, "sqwell: --%s = %s: command %s is the dilute theory's; an Enskog model's "
                "steady states are command enskog (--T T or --gammadot G)\n",
            cx->global_given[G_DENSITY].name, quote(&q, cx->global_given[G_DENSITY].value),
            c->name);
    return EXIT_USAGE;
  }
  return EXIT_OK;
}

static int run(cli_ctx *cx, const cli_models *models, const cli_take *take, int check_only) {
  const command *cmd = cx->cmd;
  int rc = check_globals(cx);
  if (!rc && cmd->check) rc = cmd->check(cx);
  if (rc || check_only) return rc;
  sqw_error err = {0};
  if (models->admit && (rc = models->admit(cmd->name, &err))) return report(cx, rc, &err);
  int st = cmd->model == MODEL_FULL    ? models->create(&cx->params, &cx->model, &err)
           : cmd->model == MODEL_LIGHT ? light_model(&cx->params, &cx->model, &err)
                                       : SQW_OK;
  if (st) return report(cx, st, &err);
  doc d;
  doc_init(&d);
  rc = cmd->run(cx, &d);
  if (rc == EXIT_SUMMARY_PRINTED) rc = EXIT_OK;
  else if (rc == EXIT_OK && take) take->fn(&d, cx->format, take->ctx);
  else if (rc == EXIT_OK && (errno = 0, doc_render(&d, cx->format, cx->out ? cx->out : stdout)))
    rc = render_failed(cx, &d, errno);
  doc_free(&d);
  if (cmd->model == MODEL_FULL) models->release(cx->model);
  else sqw_model_free(cx->model);
  return rc;
}

/* One command line, parsed, checked and run (help handled by the caller). */
static int run_line(int argc, char **argv, const cli_models *models, FILE *out, FILE *errf,
                    const cli_take *take, int check_only) {
  cmdline cl;
  memset(&cl, 0, sizeof cl);
  int rc = split(argc, argv, &cl, errf);
  if (rc) return rc;
  if (!cl.cmd) cl.cmd = commands[0]; /* the main job */
  const command *cmd = cl.cmd;
  opt_given gg[NGLOBAL], *cg = calloc((size_t)cmd->nopts + 1, sizeof *cg);
  void *args = calloc(1, cmd->args_size + 1);
  memset(gg, 0, sizeof gg);
  if (!cg || !args) {
    free(cg);
    free(args);
    fprintf(errf ? errf : stderr, "sqwell: out of memory\n");
    return EXIT_NUM;
  }
  cli_ctx cx;
  memset(&cx, 0, sizeof cx);
  sqw_params_default(&cx.params);
  cx.cmd = cmd;
  cx.args = args;
  cx.given = cg;
  cx.global_given = gg;
  cx.models = models;
  cx.out = out;
  cx.errf = errf;
  int parsed = 0;
  if (!(rc = assign(&cl, gg, cg, errf)) && !(rc = set_globals(&cx, gg)) &&
      !(rc = opt_parse(cmd->opts, cmd->nopts, cg, args, errf))) {
    parsed = 1;
    rc = run(&cx, models, take, check_only);
  }
  if (parsed) opt_free(cmd->opts, cmd->nopts, args);
  free(args);
  free(cg);
  return rc;
}

const char *cli_global_given(const cli_ctx *cx, const char *except) {
  for (int i = 0; i < NGLOBAL; i++)
    if (cx->global_given && cx->global_given[i].name && strcmp(global_opts[i].name, except))
      return cx->global_given[i].name;
  return NULL;
}

int cli_run_line(int argc, char **argv, const cli_models *models, FILE *out, FILE *errf,
                 const cli_take *take, int check_only) {
  return run_line(argc, argv, models, out, errf, take, check_only);
}

int sqwell_main(int argc, char **argv, const cli_models *models) {
  cmdline cl;
  memset(&cl, 0, sizeof cl);
  int rc = split(argc, argv, &cl, NULL);
  if (rc) return rc;
  if (cl.help) {
    if (cl.cmd) print_command_help(cl.cmd);
    else print_global_help(stdout);
    return finish(EXIT_OK);
  }
  return finish(run_line(argc, argv, models, NULL, NULL, NULL, 0));
}
