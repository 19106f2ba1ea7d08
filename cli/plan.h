/* SPDX-License-Identifier: GPL-3.0-or-later */
/* plan.h - a sweep's plan: a command and the axes of a grid of its
 * options (docs/sweep.md). */
#ifndef SQW_CLI_PLAN_H
#define SQW_CLI_PLAN_H

#include <stddef.h>

#define PLAN_MAX_TASKS 100000

typedef struct plan_axis {
  char *key;   /* an option name, global or the command's, without "--" */
  char **vals; /* its values as written                                 */
  size_t n;
} plan_axis;

/* An explicit task: "task [FILE] = COMMAND --opt value ..." */
typedef struct plan_line {
  char *text; /* the command line as written                         */
  char *out;  /* where the task's whole document goes, or NULL        */
} plan_line;

/* Either a grid (command and axes) or a list of explicit tasks. */
typedef struct plan {
  char *command;
  plan_axis *ax; /* in the plan's order; the last varies fastest        */
  size_t nax;
  plan_line *lines;
  size_t nlines, ntasks;
} plan;

/* Reads and checks the plan's syntax (the options themselves are checked
 * by running each task's checks); 0, or -1 with the reason printed as
 * "sqwell: PATH:LINE: ...". */
int plan_read(const char *path, plan *p);
void plan_free(plan *p);
/* Task `task` (0 <= task < ntasks) as a command line: argv[0] "sqwell",
 * then its words, NULL-ended (*argc of them); *out the file its whole
 * document goes to, or NULL.  0, or -1 (out of memory).  Free with
 * plan_argv_free. */
int plan_argv(const plan *p, size_t task, char ***argv, int *argc, const char **out);
void plan_argv_free(char **argv);
/* The task's command line as one string "COMMAND --opt value ..." (its
 * identity in a journal; malloc'd). */
char *plan_key(const plan *p, size_t task);

#endif
