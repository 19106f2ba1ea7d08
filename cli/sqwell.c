/* SPDX-License-Identifier: GPL-3.0-or-later */
/* sqwell.c - command-line front end: option parsing and dispatch.
 *
 *   sqwell [global options] [COMMAND [options]]
 *
 * Options take a value as "--name value" or "--name=value", may stand
 * before or after the command, and may be given once each. */
#include <ctype.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

static const char *global_opts[] = {"e", "lambda", "phi", "nu12", "format",
                                    "method", NULL};

static void print_global_help(FILE *fp) {
  fprintf(fp,
          "usage: sqwell [global options] [COMMAND [options]]\n"
          "\n"
          "Kinetic theory of sheared dilute cohesive granular gases\n"
          "(square-well inelastic spheres, Takada & Hayakawa).  With no\n"
          "command it prints the main job for the given parameters.\n"
          "\n"
          "global options:\n"
          "  --e E              restitution coefficient, 0 < E <= 1 (0.99)\n"
          "  --lambda L         well range / diameter, L > 1 (1.5)\n"
          "  --phi PHI          packing fraction, 0 < PHI < 0.5 (0.01)\n"
          "  --nu12 printed|derived  prefactor of nu12: 2/5 or 1/5 (printed)\n"
          "  --format text|csv|json  output format (text; csv for flow)\n"
          "  --method fast|plain     tabulated fast path (default) or adaptive 2D\n"
          "                     quadrature at every T (the oracle; ~10 ms per T)\n"
          "  -h, --help         this help; sqwell COMMAND --help for one command\n"
          "\n"
          "commands:\n");
  for (int i = 0; i < ncommands; i++)
    fprintf(fp, "  %-12s %s\n", commands[i].name, commands[i].summary);
  fprintf(fp,
          "\nexit status: 0 success, 1 no solution exists, 2 usage error or\n"
          "invalid input, 3 numerical failure or output not written.  Errors go\n"
          "to stderr.\n");
}

static void print_command_help(const command *c) {
  printf("usage: sqwell [global options] %s %s\n\n%s\n", c->name, c->usage,
         c->summary);
  printf("\nSee sqwell --help for the global options.\n");
}

int parse_double(const char *s, double *out) {
  if (!s || !*s || isspace((unsigned char)s[0])) return PARSE_NOT_NUMBER;
  for (const char *p = s; *p; p++)
    if (*p == 'x' || *p == 'X' || *p == 'p' || *p == 'P') return PARSE_NOT_NUMBER; /* hex */
  char *end;
  errno = 0;
  double v = strtod(s, &end);
  if (*end != '\0') return PARSE_NOT_NUMBER;
  /* "1e-400" would be read as 0 and "1e400" as inf, and a message would
   * then show a value the user did not give; "inf" itself is no overflow */
  if (errno == ERANGE) return PARSE_NOT_DOUBLE;
  *out = v;
  return PARSE_OK;
}

int parse_error(const char *name, const char *s, int why) {
  fprintf(stderr, why == PARSE_NOT_DOUBLE
                      ? "sqwell: --%s = %s is out of range: need 0 or 2.2250738585072014e-308 <= "
                        "|value| <= 1.7976931348623157e+308, a normal double\n"
                      : "sqwell: --%s: '%s' is not a decimal number\n",
          name, s);
  return EXIT_USAGE;
}

static int write_failed(void) {
  fprintf(stderr, "sqwell: cannot write the output\n");
  return EXIT_WRITE_FAILED;
}

int emit_rows(cli_ctx *cx, doc *d) {
  if (!doc_flush(d, cx->format, stdout)) return EXIT_OK;
  if (!d->oom) return write_failed();
  fprintf(stderr, "sqwell: out of memory\n");
  return EXIT_NUM;
}

/* Every path ends here.  A failed write is exit 3 even when glibc dropped
 * its buffer after the failure, so that the last fflush succeeds: hence
 * ferror, not only fflush. */
static int finish(int rc) {
  if (rc == EXIT_WRITE_FAILED) return EXIT_NUM;
  if (fflush(stdout) != 0 || ferror(stdout)) {
    write_failed();
    return EXIT_NUM;
  }
  return rc;
}

static int find(const char *const *list, const char *name) {
  for (int i = 0; list[i]; i++)
    if (strcmp(list[i], name) == 0) return i;
  return -1;
}

int opt_string(cli_ctx *cx, const char *name, const char **out) {
  int i = find(cx->cmd->opts, name);
  if (i >= 0 && cx->opt_val[i]) *out = cx->opt_val[i];
  return EXIT_OK;
}

int opt_double(cli_ctx *cx, const char *name, double *out, int *given) {
  const char *s = NULL;
  opt_string(cx, name, &s);
  if (given) *given = s != NULL;
  if (!s) return EXIT_OK;
  int why = parse_double(s, out);
  return why ? parse_error(name, s, why) : EXIT_OK;
}

int report(int status, const sqw_error *err) {
  fprintf(stderr, "sqwell: %s\n", err->message[0] ? err->message
                                                  : sqw_strerror(status));
  switch (status) {
  case SQW_OK: return EXIT_OK;
  case SQW_EINVAL: return EXIT_USAGE;
  case SQW_ENOSOL: return EXIT_NOSOL;
  default: return EXIT_NUM;
  }
}

static int usage_error(const char *fmt, const char *a, const char *b) {
  fprintf(stderr, "sqwell: ");
  fprintf(stderr, fmt, a, b);
  fprintf(stderr, "\n(see sqwell --help)\n");
  return EXIT_USAGE;
}

/* Applies a global option's value to the context. */
static int set_global(cli_ctx *cx, const char *name, const char *val) {
  if (strcmp(name, "format") == 0) {
    if (strcmp(val, "text") == 0) cx->format = FMT_TEXT;
    else if (strcmp(val, "csv") == 0) cx->format = FMT_CSV;
    else if (strcmp(val, "json") == 0) cx->format = FMT_JSON;
    else return usage_error("--format: '%s' is not one of text, csv, json%s", val, "");
    return EXIT_OK;
  }
  if (strcmp(name, "method") == 0) {
    if (strcmp(val, "fast") == 0) cx->params.method = SQW_METHOD_FAST;
    else if (strcmp(val, "plain") == 0) cx->params.method = SQW_METHOD_PLAIN;
    else return usage_error("--method: '%s' is not one of fast, plain%s", val, "");
    return EXIT_OK;
  }
  if (strcmp(name, "nu12") == 0) {
    if (strcmp(val, "printed") == 0) cx->params.nu12 = SQW_NU12_PRINTED;
    else if (strcmp(val, "derived") == 0) cx->params.nu12 = SQW_NU12_DERIVED;
    else return usage_error("--nu12: '%s' is not one of printed, derived%s", val, "");
    return EXIT_OK;
  }
  double v;
  int why = parse_double(val, &v);
  if (why) return parse_error(name, val, why);
  if (strcmp(name, "e") == 0) cx->params.e = v;
  else if (strcmp(name, "lambda") == 0) cx->params.lambda = v;
  else cx->params.phi = v;
  return EXIT_OK;
}

int sqwell_main(int argc, char **argv, const cli_models *models) {
  cli_ctx cx;
  memset(&cx, 0, sizeof cx);
  sqw_params_default(&cx.params);
  const char *gval[8] = {0};
  const char *pending[64][2];
  int npending = 0, want_help = 0;
  const command *cmd = NULL;

  /* Pass 1: find the command and split "--name[=value]" pairs. */
  for (int i = 1; i < argc; i++) {
    const char *a = argv[i];
    if (strcmp(a, "-h") == 0 || strcmp(a, "--help") == 0) {
      want_help = 1;
      continue;
    }
    if (strncmp(a, "--", 2) == 0 && a[2]) {
      const char *name = a + 2, *eq = strchr(name, '='), *val;
      static char namebuf[64][64];
      if (npending == 64) return usage_error("too many options%s%s", "", "");
      if (eq) {
        size_t n = (size_t)(eq - name);
        if (n >= sizeof namebuf[0]) return usage_error("unknown option '%s'%s", a, "");
        memcpy(namebuf[npending], name, n);
        namebuf[npending][n] = '\0';
        name = namebuf[npending];
        val = eq + 1;
      } else {
        if (i + 1 >= argc)
          return usage_error("option --%s needs a value%s", name, "");
        val = argv[++i];
      }
      pending[npending][0] = name;
      pending[npending][1] = val;
      npending++;
      continue;
    }
    if (cmd) return usage_error("unexpected argument '%s' after command %s", a, cmd->name);
    for (int c = 0; c < ncommands; c++)
      if (strcmp(a, commands[c].name) == 0) cmd = &commands[c];
    if (!cmd) return usage_error("unknown command '%s'%s", a, "");
  }
  if (want_help) {
    if (cmd) print_command_help(cmd);
    else print_global_help(stdout);
    return finish(EXIT_OK);
  }
  if (!cmd) cmd = &commands[0]; /* the main job */
  cx.cmd = cmd;
  cx.format = cmd->default_format;

  /* Pass 2: assign every option to the global set or the command's. */
  for (int i = 0; i < npending; i++) {
    const char *name = pending[i][0], *val = pending[i][1];
    int g = find(global_opts, name), o = find(cmd->opts, name);
    if (g < 0 && o < 0)
      return usage_error("unknown option --%s for command %s", name, cmd->name);
    const char **slot = g >= 0 ? &gval[g] : &cx.opt_val[o];
    if (*slot) return usage_error("option --%s given twice%s", name, "");
    *slot = val;
    if (g >= 0) {
      int st = set_global(&cx, name, val);
      if (st) return st;
    }
  }
  for (int i = 0; cmd->required[i]; i++)
    if (!cx.opt_val[find(cmd->opts, cmd->required[i])])
      return usage_error("command %s needs --%s", cmd->name, cmd->required[i]);

  sqw_error err = {0, ""};
  int st = models->create(&cx.params, &cx.model, &err);
  if (st) return report(st, &err);
  doc d;
  doc_init(&d);
  int rc = cmd->run(&cx, &d);
  if (rc == EXIT_SUMMARY_PRINTED) {
    rc = EXIT_OK;
  } else if (rc == EXIT_OK && doc_render(&d, cx.format, stdout)) {
    if (d.oom) fprintf(stderr, "sqwell: out of memory\n");
    rc = d.oom ? EXIT_NUM : EXIT_WRITE_FAILED;
    if (rc == EXIT_WRITE_FAILED) write_failed();
  }
  doc_free(&d);
  models->release(cx.model);
  return finish(rc);
}
