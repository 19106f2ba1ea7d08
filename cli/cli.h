/* SPDX-License-Identifier: GPL-3.0-or-later */
/* cli.h - shared pieces of the sqwell command-line tool. */
#ifndef SQW_CLI_H
#define SQW_CLI_H

#include "output.h"
#include "sqwell.h"

/* Exit statuses of the tool. */
enum {
  EXIT_OK = 0,
  EXIT_NOSOL = 1, /* no solution exists                        */
  EXIT_USAGE = 2, /* usage error or invalid input              */
  EXIT_NUM = 3,   /* numerical failure (no convergence, range) */
  EXIT_SUMMARY_PRINTED = 100, /* handler printed its own output: success */
  EXIT_WRITE_FAILED = 101     /* stdout failed, already reported: exit 3  */
};

#define MAX_OPTS 16

/* A subcommand: its own options (besides the global ones) and handler. */
typedef struct cli_ctx cli_ctx;
typedef struct command {
  const char *name;
  const char *summary;
  const char *usage;               /* options line for --help          */
  const char *opts[MAX_OPTS];      /* names without "--", NULL-ended    */
  const char *required[MAX_OPTS];  /* subset that must be given         */
  out_format default_format;
  int (*run)(cli_ctx *cx, doc *d);
} command;

struct cli_ctx {
  sqw_params params;
  const command *cmd;
  const char *opt_val[MAX_OPTS];   /* value of cmd->opts[i] or NULL     */
  sqw_model *model;
  out_format format;
};

/* Reads numeric option `name` of the command; returns EXIT_OK or prints
 * the error and returns EXIT_USAGE.  `*out` keeps its value when the
 * option was not given and `given` (if not NULL) says whether it was. */
int opt_double(cli_ctx *cx, const char *name, double *out, int *given);
int opt_string(cli_ctx *cx, const char *name, const char **out);
/* Prints "sqwell: MESSAGE" for a failed library call and maps the status
 * to an exit code. */
int report(int status, const sqw_error *err);
/* Parses a whole string as a decimal floating-point number ("nan" and
 * "inf" included, so that the range check can name them); hexadecimal,
 * empty strings and trailing characters are PARSE_NOT_NUMBER, a number
 * that overflows or underflows a double PARSE_NOT_DOUBLE (read as inf or
 * 0, it would be reported as a value the user did not give). */
enum { PARSE_OK = 0, PARSE_NOT_NUMBER = -1, PARSE_NOT_DOUBLE = -2 };
int parse_double(const char *s, double *out);
/* Prints why option --name's value s was rejected; returns EXIT_USAGE. */
int parse_error(const char *name, const char *s, int why);
/* Writes the rows buffered in d to stdout and drops them (a long list
 * streams); EXIT_OK, or the error printed and its exit code. */
int emit_rows(cli_ctx *cx, doc *d);

/* Where the tool gets its model: sqw_model_new/sqw_model_free in main.c;
 * the fuzz harness reuses models, whose tables are most of a run's cost. */
typedef struct cli_models {
  int (*create)(const sqw_params *p, sqw_model **out, sqw_error *err);
  void (*release)(sqw_model *m);
} cli_models;
/* The whole tool: parses argv, runs the command, returns the exit status. */
int sqwell_main(int argc, char **argv, const cli_models *models);

/* map.c: the critical point over an (e, lambda) grid, shared tables. */
int cmd_map(cli_ctx *cx, doc *d);

extern const command commands[];
extern const int ncommands;

#endif
