/* SPDX-License-Identifier: GPL-3.0-or-later */
/* options.c - the typed option parser (options.h). */
#include "options.h"

#include <ctype.h>
#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdarg.h>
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

void opt_num_text(double v, char *buf, size_t n) {
  /* an integer as its digits (1e15 is 1000000000000000), else the fewest
   * digits that read back as v (1e-12, not 9.9999999999999998e-13) */
  if (v == floor(v) && fabs(v) < 9007199254740992.0) {
    snprintf(buf, n, "%.0f", v);
    return;
  }
  for (int p = 1; p <= 17; p++) {
    snprintf(buf, n, "%.*g", p, v);
    if (strtod(buf, NULL) == v) return;
  }
}

/* Appends to the string at buf (n bytes, k used), cut at its end; the new length */
static size_t append(char *buf, size_t n, size_t k, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));
static size_t append(char *buf, size_t n, size_t k, const char *fmt, ...) {
  if (k >= n) return n ? n - 1 : 0;
  va_list ap;
  va_start(ap, fmt);
  int w = vsnprintf(buf + k, n - k, fmt, ap);
  va_end(ap);
  return w < 0 ? k : k + (size_t)w < n ? k + (size_t)w : n - 1;
}

/* "lo op name op hi" of one interval (appended); lo or hi infinite: one-sided */
static size_t interval(char *buf, size_t n, size_t k, const char *name, double lo, int lo_open,
                       double hi, int hi_open) {
  char a[32], b[32];
  opt_num_text(lo, a, sizeof a);
  opt_num_text(hi, b, sizeof b);
  if (isfinite(lo) && isfinite(hi) && lo == hi) return append(buf, n, k, "%s = %s", name, a);
  if (isfinite(lo) && isfinite(hi))
    return append(buf, n, k, "%s %s %s %s %s", a, lo_open ? "<" : "<=", name,
                  hi_open ? "<" : "<=", b);
  if (isfinite(lo)) return append(buf, n, k, "%s %s %s", name, lo_open ? ">" : ">=", a);
  if (isfinite(hi)) return append(buf, n, k, "%s %s %s", name, hi_open ? "<" : "<=", b);
  return append(buf, n, k, "a finite number");
}

size_t opt_range_text(char *buf, size_t n, const char *name, double lo, int lo_open, double hi,
                      int hi_open, int zero_ok, int exact) {
  size_t k = 0;
  if (!n) return 0;
  buf[0] = 0;
  if (!exact) { /* the help's short form */
    if (zero_ok) k = append(buf, n, k, "%s = 0 or ", name);
    return interval(buf, n, k, name, lo, lo_open, hi, hi_open);
  }
  /* what the parser accepts: the interval's normal doubles, and 0 */
  if (!isfinite(lo)) lo = -DBL_MAX, lo_open = 0;
  if (!isfinite(hi)) hi = DBL_MAX, hi_open = 0;
  double plo = lo, nhi = hi;
  int plo_open = lo_open, nhi_open = hi_open;
  if (!(lo >= DBL_MIN)) plo = DBL_MIN, plo_open = 0;
  if (!(hi <= -DBL_MIN)) nhi = -DBL_MIN, nhi_open = 0;
  int pos = hi > plo || (hi == plo && !hi_open && !plo_open);
  int neg = nhi > lo || (nhi == lo && !nhi_open && !lo_open);
  int zero = zero_ok || ((lo < 0 || (lo == 0 && !lo_open)) && (hi > 0 || (hi == 0 && !hi_open)));
  if (pos && neg && lo == -hi && lo_open == hi_open) { /* symmetric: |name| */
    char abs_name[80];
    snprintf(abs_name, sizeof abs_name, "|%s|", name);
    if (zero) k = append(buf, n, k, "0 or ");
    return interval(buf, n, k, abs_name, DBL_MIN, 0, hi, hi_open);
  }
  if (neg) {
    k = interval(buf, n, k, name, lo, lo_open, nhi, nhi_open);
    if (zero || pos) k = append(buf, n, k, ", ");
  }
  if (zero) k = append(buf, n, k, "%s", pos ? "0 or " : "0");
  if (pos) k = interval(buf, n, k, name, plo, plo_open, hi, hi_open);
  if (!pos && !neg && !zero) k = append(buf, n, k, "no value");
  return k;
}

/* The range of spec s as its messages state it: exact (every value stated
 * is accepted: no subnormal, no inf) or the help's short form. */
static void describe_range(const opt_spec *s, char *buf, size_t n, int exact) {
  if (s->type == OT_INT) { /* integers: 0 and every |v| >= 1 are normal (the ranges are finite) */
    size_t k = append(buf, n, 0, "an integer");
    if (isfinite(s->lo) || isfinite(s->hi)) {
      k = append(buf, n, k, " ");
      opt_range_text(buf + k, n - k, s->name, s->lo, s->lo_open, s->hi, s->hi_open, 0, 0);
    }
    return;
  }
  opt_range_text(buf, n, s->name, s->lo, s->lo_open, s->hi, s->hi_open, s->zero_ok, exact);
}

int opt_range_error(const opt_spec *s, const char *name, const char *value, FILE *errf) {
  if (!errf) errf = stderr;
  char range[200];
  quoted q;
  describe_range(s, range, sizeof range, 1);
  fprintf(errf, "sqwell: --%s = %s is out of range: need %s\n", name, quote(&q, value), range);
  return USAGE;
}

static int in_range(const opt_spec *s, double v) {
  if (s->zero_ok && v == 0) return 1;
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
  char range[200];
  describe_range(s, range, sizeof range, 1);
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
    char lhs[224], range[200] = "";
    char words[96] = "";
    for (int w = 0; s->type == OT_ENUM && s->words[w]; w++)
      snprintf(words + strlen(words), sizeof words - strlen(words), "%s%s", w ? "|" : "",
               s->words[w]);
    snprintf(lhs, sizeof lhs, "--%s %s", s->name, s->meta ? s->meta : words);
    /* "a finite number" says nothing in a help line */
    if ((s->type == OT_NUM || s->type == OT_INT || s->type == OT_LIST) &&
        (isfinite(s->lo) || isfinite(s->hi))) {
      describe_range(s, range, sizeof range, 0);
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
