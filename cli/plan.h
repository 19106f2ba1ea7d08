/* SPDX-License-Identifier: GPL-3.0-or-later */
/* plan.h - a sweep's plan: a command and the axes of a grid of its
 * options (docs/sweep.md). */
#ifndef SQW_CLI_PLAN_H
#define SQW_CLI_PLAN_H

#include <stddef.h>

#define PLAN_MAX_TASKS 1000000

typedef struct plan_axis {
  char *key;   /* an option name, global or the command's, without "--" */
  char **vals; /* its values as written                                 */
  size_t n;
} plan_axis;

typedef struct plan {
  char *command;
  plan_axis *ax; /* in the plan's order; the last varies fastest        */
  size_t nax, ntasks;
} plan;

/* Reads and checks the plan's syntax (the options themselves are checked
 * by running each task's checks); 0, or -1 with the reason printed as
 * "sqwell: PATH:LINE: ...". */
int plan_read(const char *path, plan *p);
void plan_free(plan *p);
/* The values of task `task` (0 <= task < ntasks), one per axis. */
void plan_task(const plan *p, size_t task, const char **vals);

#endif
