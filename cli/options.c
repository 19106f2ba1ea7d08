/* SPDX-License-Identifier: GPL-3.0-or-later */
/* options.c - the typed option parser (options.h). */
#include "options.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

enum { USAGE = 2, NUMERIC = 3 }; /* the exit statuses of cli.h */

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

const char *quote(quoted *q, const char *text) {
  char *o = q->s;
  size_t i = 0;
  for (; text[i] && i < QUOTE_BYTES; i++) {
    unsigned char c = (unsigned char)text[i];
    if (c < 0x20 || c >= 0x7f || c == '\\') {
      static const char hex[] = "0123456789abcdef";
      *o++ = '\\', *o++ = 'x', *o++ = hex[c >> 4], *o++ = hex[c & 15];
    } else {
      *o++ = (char)c;
    }
  }
  if (text[i]) *o++ = '.', *o++ = '.', *o++ = '.';
  *o = '\0';
  return q->s;
}

/* "lo <= name <= hi" and its one-sided forms */
static void describe_range(const opt_spec *s, char *buf, size_t n) {
  int has_lo = isfinite(s->lo), has_hi = isfinite(s->hi);
  const char *lo_op = s->lo_open ? "<" : "<=", *hi_op = s->hi_open ? "<" : "<=";
  const char *kind = s->type == OT_INT ? "an integer " : "";
  if (has_lo && has_hi)
    snprintf(buf, n, "%s%.17g %s %s %s %.17g", kind, s->lo, lo_op, s->name, hi_op, s->hi);
  else if (has_lo)
    snprintf(buf, n, "%s%s %s %.17g", kind, s->name, s->lo_open ? ">" : ">=", s->lo);
  else if (has_hi)
    snprintf(buf, n, "%s%s %s %.17g", kind, s->name, hi_op, s->hi);
  else
    snprintf(buf, n, "%s", s->type == OT_INT ? "an integer" : "a finite number");
}

int opt_range_error(const opt_spec *s, const char *name, const char *value, FILE *errf) {
  if (!errf) errf = stderr;
  char range[160];
  quoted q;
  describe_range(s, range, sizeof range);
  fprintf(errf, "sqwell: --%s = %s is out of range: need %s\n", name, quote(&q, value), range);
  return USAGE;
}

static int in_range(const opt_spec *s, double v) {
  return isfinite(v) && (s->lo_open ? v > s->lo : v >= s->lo) &&
         (s->hi_open ? v < s->hi : v <= s->hi) && (s->type != OT_INT || v == floor(v));
}

/* One number of an OT_NUM, OT_INT or OT_LIST option; item is the text of
 * the list's element (for messages), NULL for a single value. */
static int number(const opt_spec *s, const char *name, const char *text, const char *item,
                  double *v, FILE *errf) {
  int why = parse_double(text, v);
  quoted q;
  if (why == PARSE_NOT_NUMBER) {
    fprintf(errf, "sqwell: --%s: '%s' is not a decimal number\n", name, quote(&q, text));
    return USAGE;
  }
  if (!why && in_range(s, *v)) return 0;
  char range[160];
  describe_range(s, range, sizeof range);
  if (why == PARSE_NOT_DOUBLE) {
    /* a decimal number no double holds: read, it would be 0 or a
     * subnormal with lost digits, or inf (a value the user did not give) */
    int big = fabs(strtod(text, NULL)) > 1;
    fprintf(errf, "sqwell: --%s%s%s is not representable as a double: its magnitude is %s "
            "(%s); need %s\n", name, item ? ": " : " = ", quote(&q, text),
            big ? "above the largest, 1.7976931348623157e+308"
                : "below the smallest normal one, 2.2250738585072014e-308",
            big ? "it would be read as inf" : "it would be read as 0 or lose its digits", range);
    return USAGE;
  }
  fprintf(errf, "sqwell: --%s%s%s is out of range: need %s\n", name, item ? ": " : " = ",
          quote(&q, text), range);
  return USAGE;
}

#define LIST_MAX 10000

static int parse_list(const opt_spec *s, const char *name, const char *text, num_list *out,
                      FILE *errf) {
  size_t cap = 1;
  for (const char *p = text; *p; p++) cap += *p == ',';
  if (cap > LIST_MAX) {
    fprintf(errf, "sqwell: --%s: more than %d values\n", name, LIST_MAX);
    return USAGE;
  }
  double *v = malloc(cap * sizeof *v);
  char *buf = malloc(strlen(text) + 1);
  if (!v || !buf) {
    free(v);
    free(buf);
    fprintf(errf, "sqwell: out of memory\n");
    return NUMERIC;
  }
  strcpy(buf, text);
  size_t k = 0;
  for (char *item = buf;;) {
    char *comma = strchr(item, ',');
    if (comma) *comma = '\0';
    int rc = number(s, name, item, item, &v[k], errf);
    if (rc) {
      free(v);
      free(buf);
      return rc;
    }
    k++;
    if (!comma) break;
    item = comma + 1;
  }
  free(buf);
  out->v = v;
  out->n = k;
  return 0;
}

/* Stores the value text of spec s (given as --name) into args. */
static int store(const opt_spec *s, const char *name, const char *text, char *args, FILE *errf) {
  void *dst = args + s->off;
  double v;
  int rc;
  switch (s->type) {
  case OT_NUM:
  case OT_INT:
    if ((rc = number(s, name, text, NULL, &v, errf))) return rc;
    if (s->type == OT_NUM) *(double *)dst = v;
    else *(long long *)dst = (long long)v;
    return 0;
  case OT_ENUM:
    for (int i = 0; s->words[i]; i++)
      if (strcmp(text, s->words[i]) == 0) {
        *(int *)dst = i;
        return 0;
      }
    quoted q;
    fprintf(errf, "sqwell: --%s: '%s' is not one of", name, quote(&q, text));
    for (int i = 0; s->words[i]; i++) fprintf(errf, "%s %s", i ? "," : "", s->words[i]);
    fputc('\n', errf);
    return USAGE;
  case OT_STR: /* every one is a file name: "" names none (refused before anything runs) */
    if (!*text) {
      fprintf(errf, "sqwell: --%s: an empty file name\n", name);
      return USAGE;
    }
    *(const char **)dst = text;
    return 0;
  default:
    return parse_list(s, name, text, dst, errf);
  }
}

/* The value of an option neither given nor defaulted: "not given". */
static void unset(const opt_spec *s, char *args) {
  void *dst = args + s->off;
  switch (s->type) {
  case OT_NUM: *(double *)dst = NAN; break;
  case OT_INT: *(long long *)dst = 0; break;
  case OT_ENUM: *(int *)dst = -1; break;
  case OT_STR: *(const char **)dst = NULL; break;
  default: *(num_list *)dst = (num_list){NULL, 0};
  }
}

int opt_parse(const opt_spec *specs, int n, const opt_given *given, void *args, FILE *errf) {
  if (!errf) errf = stderr;
  for (int i = 0; i < n; i++) unset(&specs[i], args);
  for (int i = 0; i < n; i++) {
    const opt_spec *s = &specs[i];
    int rc = 0;
    if (given[i].name) rc = store(s, given[i].name, given[i].value, args, errf);
    else if (s->def) rc = store(s, s->name, s->def, args, errf);
    if (rc) {
      opt_free(specs, n, args);
      return rc;
    }
  }
  return 0;
}

void opt_free(const opt_spec *specs, int n, void *args) {
  for (int i = 0; i < n; i++)
    if (specs[i].type == OT_LIST) {
      num_list *l = (num_list *)((char *)args + specs[i].off);
      free(l->v);
      *l = (num_list){NULL, 0};
    }
}

int opt_find(const opt_spec *specs, int n, const char *name, int *alias) {
  for (int i = 0; i < n; i++) {
    if (strcmp(specs[i].name, name) == 0) return *alias = 0, i;
    if (specs[i].alias && strcmp(specs[i].alias, name) == 0) return *alias = 1, i;
  }
  return -1;
}

void opt_help(const opt_spec *specs, int n, FILE *fp) {
  for (int i = 0; i < n; i++) {
    const opt_spec *s = &specs[i];
    char lhs[224], range[160] = "";
    char words[96] = "";
    for (int w = 0; s->type == OT_ENUM && s->words[w]; w++)
      snprintf(words + strlen(words), sizeof words - strlen(words), "%s%s", w ? "|" : "",
               s->words[w]);
    snprintf(lhs, sizeof lhs, "--%s %s", s->name, s->meta ? s->meta : words);
    /* "a finite number" says nothing in a help line */
    if ((s->type == OT_NUM || s->type == OT_INT || s->type == OT_LIST) &&
        (isfinite(s->lo) || isfinite(s->hi))) {
      describe_range(s, range, sizeof range);
      if (s->type == OT_LIST) strcat(range, " each");
    }
    fprintf(fp, "  %-22s %s", lhs, s->help);
    if (range[0]) fprintf(fp, "; %s", range);
    if (s->required) fputs(" (required)", fp);
    else if (s->def) fprintf(fp, " (default %s)", s->def);
    if (s->alias) fprintf(fp, " [--%s: deprecated alias]", s->alias);
    fputc('\n', fp);
  }
}
