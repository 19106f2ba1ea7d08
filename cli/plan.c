/* SPDX-License-Identifier: GPL-3.0-or-later */
/* plan.c - the plan of a sweep (docs/sweep.md): a small text file of
 * "key = value" lines, where a comma-separated value is an axis of the
 * grid and "a..b" an integer range; every combination is one task, one
 * command line of sqwell.  Read whole and checked before anything runs. */
#include <ctype.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "options.h"
#include "plan.h"

#define PLAN_MAX_BYTES (1 << 20) /* a plan is a few lines: 1 MB is a typo */
#define PLAN_MAX_VALUES 100000   /* values of one axis                    */

/* path and a are the user's (a file name, a plan's words): quoted, so
 * that no control byte reaches the terminal and a message stays short */
static int fail(const char *path, int line, const char *fmt, const char *a) {
  quoted qp, qa;
  fprintf(stderr, "sqwell: %s:%d: ", quote(&qp, path), line);
  fprintf(stderr, fmt, quote(&qa, a));
  fputc('\n', stderr);
  return -1;
}

static char *trim(char *s) {
  while (isspace((unsigned char)*s)) s++;
  char *e = s + strlen(s);
  while (e > s && isspace((unsigned char)e[-1])) *--e = 0;
  return s;
}

static int add_value(plan_axis *a, const char *v) {
  if (a->n == PLAN_MAX_VALUES) return -1;
  char **nv = realloc(a->vals, (a->n + 1) * sizeof *nv);
  if (!nv) return -1;
  a->vals = nv;
  if (!(a->vals[a->n] = strdup(v))) return -1;
  a->n++;
  return 0;
}

/* "a..b" with integers a <= b: every integer between; 1 if s is one, 0
 * if not a range, -1 on error (too many, out of memory) */
static int add_range(plan_axis *a, const char *s) {
  const char *dots = strstr(s, "..");
  if (!dots) return 0;
  char *end;
  errno = 0;
  long long lo = strtoll(s, &end, 10);
  if (end != dots || errno) return 0;
  long long hi = strtoll(dots + 2, &end, 10);
  /* hi - lo in unsigned arithmetic: the full range of long long fits */
  if (*end || errno || end == dots + 2 || hi < lo ||
      (unsigned long long)hi - (unsigned long long)lo >= PLAN_MAX_VALUES)
    return -1;
  char buf[32];
  for (long long k = lo;; k++) { /* k++ stops at hi: no overflow at LLONG_MAX */
    snprintf(buf, sizeof buf, "%lld", k);
    if (add_value(a, buf)) return -1;
    if (k == hi) break;
  }
  return 1;
}

void plan_free(plan *p) {
  for (size_t i = 0; i < p->nlines; i++) free(p->lines[i].text), free(p->lines[i].out);
  free(p->lines);
  for (size_t i = 0; i < p->nax; i++) {
    for (size_t j = 0; j < p->ax[i].n; j++) free(p->ax[i].vals[j]);
    free(p->ax[i].vals);
    free(p->ax[i].key);
  }
  free(p->ax);
  free(p->command);
  memset(p, 0, sizeof *p);
}

int plan_read(const char *path, plan *p) {
  memset(p, 0, sizeof *p);
  struct stat pre; /* before the open, which would wait on a FIFO */
  if (stat(path, &pre) == 0 && !S_ISREG(pre.st_mode))
    return fail(path, 0, "the plan is not a regular file%s", "");
  FILE *fp = fopen(path, "r");
  if (!fp) return fail(path, 0, "cannot read the plan%s", "");
  char *text = malloc(PLAN_MAX_BYTES + 1);
  size_t n = text ? fread(text, 1, PLAN_MAX_BYTES + 1, fp) : 0;
  int bad = ferror(fp);
  fclose(fp);
  if (!text) return fail(path, 0, "out of memory%s", "");
  if (bad || n > PLAN_MAX_BYTES) {
    free(text);
    return fail(path, 0, bad ? "cannot read the plan%s" : "larger than 1 MB: not a plan%s", "");
  }
  text[n] = 0;
  if (memchr(text, 0, n)) {
    free(text);
    return fail(path, 0, "a NUL byte: not a text file%s", "");
  }
  int rc = 0, line = 0;
  for (char *s = text, *next; s && *s && rc == 0; s = next) {
    line++;
    next = strchr(s, '\n');
    if (next) *next++ = 0;
    char *hash = strchr(s, '#');
    if (hash) *hash = 0;
    char *l = trim(s);
    if (!*l) continue;
    char *eq = strchr(l, '=');
    if (!eq) {
      rc = fail(path, line, "need 'key = value', got '%.40s'", l);
      break;
    }
    *eq = 0;
    char *key = trim(l), *val = trim(eq + 1);
    if (strncmp(key, "task", 4) == 0 && (key[4] == 0 || isspace((unsigned char)key[4]))) {
      char *out = trim(key + 4);
      plan_line *nl = realloc(p->lines, (p->nlines + 1) * sizeof *nl);
      if (!nl) {
        rc = fail(path, line, "out of memory%s", "");
        break;
      }
      p->lines = nl;
      plan_line *t = &p->lines[p->nlines++];
      t->text = strdup(val);
      t->out = *out ? strdup(out) : NULL;
      if (!t->text || (*out && !t->out)) rc = fail(path, line, "out of memory%s", "");
      else if (!*val) rc = fail(path, line, "a task needs a command line%s", "");
      else if (p->nlines > PLAN_MAX_TASKS) rc = fail(path, line, "more than 100000 tasks%s", "");
      continue;
    }
    for (char *c = key; *c; c++)
      if (!(isalnum((unsigned char)*c) || *c == '-' || *c == '_')) {
        rc = fail(path, line, "'%.40s' is not an option name", key);
        break;
      }
    if (rc) break;
    if (!*key || !*val) {
      rc = fail(path, line, "need 'key = value'%s", "");
      break;
    }
    if (strcmp(key, "command") == 0) {
      if (p->command) {
        rc = fail(path, line, "command given twice%s", "");
        break;
      }
      if (!(p->command = strdup(val))) rc = fail(path, line, "out of memory%s", "");
      continue;
    }
    for (size_t i = 0; i < p->nax; i++)
      if (strcmp(p->ax[i].key, key) == 0) rc = fail(path, line, "%.40s given twice", key);
    if (rc) break;
    plan_axis *ax = realloc(p->ax, (p->nax + 1) * sizeof *ax);
    if (!ax) {
      rc = fail(path, line, "out of memory%s", "");
      break;
    }
    p->ax = ax;
    plan_axis *a = &p->ax[p->nax++];
    memset(a, 0, sizeof *a);
    if (!(a->key = strdup(key))) {
      rc = fail(path, line, "out of memory%s", "");
      break;
    }
    for (char *v = val, *comma; v && rc == 0; v = comma) {
      comma = strchr(v, ',');
      if (comma) *comma++ = 0;
      char *one = trim(v);
      if (!*one) {
        rc = fail(path, line, "an empty value in the list of %.40s", key);
        break;
      }
      int r = add_range(a, one);
      if (r < 0 || (r == 0 && add_value(a, one)))
        rc = fail(path, line, "%.40s: a range a..b needs integers a <= b and at most "
                              "100000 values", key);
    }
  }
  free(text);
  if (rc == 0 && p->nlines && (p->command || p->nax))
    rc = fail(path, 0, "a plan is either 'task = ...' lines or a command and its grid, "
                       "not both%s", "");
  if (rc == 0 && !p->nlines && !p->command) rc = fail(path, 0, "no 'command = ...' line%s", "");
  size_t tasks = 1;
  for (size_t i = 0; rc == 0 && i < p->nax; i++) {
    if (tasks > PLAN_MAX_TASKS / p->ax[i].n) rc = fail(path, line, "more than 100000 tasks%s", "");
    tasks *= p->ax[i].n;
  }
  if (rc) {
    plan_free(p);
    return -1;
  }
  p->ntasks = p->nlines ? p->nlines : tasks;
  return 0;
}

void plan_argv_free(char **argv) {
  if (!argv) return;
  for (char **a = argv + 1; *a; a++) free(*a);
  free(argv);
}

int plan_argv(const plan *p, size_t task, char ***argv, int *argc, const char **out) {
  size_t cap = 2 * p->nax + 3;
  if (p->nlines) {
    cap = 2;
    for (const char *c = p->lines[task].text; *c; c++) cap += isspace((unsigned char)*c) != 0;
    cap += 1;
  }
  char **a = calloc(cap, sizeof *a);
  if (!a) return -1;
  int k = 0;
  a[k++] = "sqwell";
  *out = NULL;
  if (p->nlines) {
    *out = p->lines[task].out;
    const char *c = p->lines[task].text;
    for (;;) { /* words split at white space: a file name holds none */
      while (isspace((unsigned char)*c)) c++;
      if (!*c) break;
      const char *w = c;
      while (*c && !isspace((unsigned char)*c)) c++;
      if (!(a[k++] = strndup(w, (size_t)(c - w)))) goto oom;
    }
  } else {
    size_t t = task;
    const char *vals[p->nax ? p->nax : 1];
    for (size_t i = p->nax; i-- > 0;) {
      vals[i] = p->ax[i].vals[t % p->ax[i].n];
      t /= p->ax[i].n;
    }
    if (!(a[k++] = strdup(p->command))) goto oom;
    for (size_t i = 0; i < p->nax; i++) {
      size_t n = strlen(p->ax[i].key) + 3;
      if (!(a[k] = malloc(n))) goto oom;
      snprintf(a[k++], n, "--%s", p->ax[i].key);
      if (!(a[k++] = strdup(vals[i]))) goto oom;
    }
  }
  a[k] = NULL;
  *argv = a, *argc = k;
  return 0;
oom:
  plan_argv_free(a);
  return -1;
}

char *plan_key(const plan *p, size_t task) {
  char **a;
  int n;
  const char *out;
  if (plan_argv(p, task, &a, &n, &out)) return NULL;
  size_t len = 1;
  for (int i = 1; i < n; i++) len += strlen(a[i]) + 1;
  char *key = malloc(len);
  if (key) {
    key[0] = 0;
    for (int i = 1; i < n; i++) strcat(strcat(key, i > 1 ? " " : ""), a[i]);
  }
  plan_argv_free(a);
  return key;
}
