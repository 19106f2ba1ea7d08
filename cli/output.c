/* SPDX-License-Identifier: GPL-3.0-or-later */
/* output.c - rendering of CLI result documents (see output.h). */
#include "output.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void doc_init(doc *d) { memset(d, 0, sizeof *d); }

void doc_free(doc *d) {
  free(d->rows);
  doc_init(d);
}

static field *add(field *arr, int *n, int cap, const char *key,
                  field_type t) {
  if (*n >= cap) return NULL;
  field *f = &arr[(*n)++];
  memset(f, 0, sizeof *f);
  f->key = key;
  f->type = t;
  return f;
}

#define NSCAL ((int)(sizeof((doc *)0)->scalars / sizeof(field)))
#define NROWF ((int)(sizeof((row *)0)->f / sizeof(field)))

void doc_num(doc *d, const char *key, double v) {
  field *f = add(d->scalars, &d->nscalars, NSCAL, key, F_NUM);
  if (f) f->num = v;
}
void doc_str(doc *d, const char *key, const char *s) {
  field *f = add(d->scalars, &d->nscalars, NSCAL, key, F_STR);
  if (f) f->str = s;
}
void doc_bool(doc *d, const char *key, int b) {
  field *f = add(d->scalars, &d->nscalars, NSCAL, key, F_BOOL);
  if (f) f->flag = b;
}
void doc_null(doc *d, const char *key) {
  add(d->scalars, &d->nscalars, NSCAL, key, F_NULL);
}

void doc_list(doc *d, const char *key) { d->list_key = key; }

row *doc_row(doc *d) {
  if (d->nrows == d->cap) {
    size_t cap = d->cap ? 2 * d->cap : 64;
    row *r = realloc(d->rows, cap * sizeof *r);
    if (!r) {
      d->oom = 1;
      return NULL;
    }
    d->rows = r;
    d->cap = cap;
  }
  row *r = &d->rows[d->nrows++];
  r->n = 0;
  return r;
}

void row_num(row *r, const char *key, double v) {
  field *f = add(r->f, &r->n, NROWF, key, F_NUM);
  if (f) f->num = v;
}
void row_str(row *r, const char *key, const char *s) {
  field *f = add(r->f, &r->n, NROWF, key, F_STR);
  if (f) f->str = s;
}
void row_bool(row *r, const char *key, int b) {
  field *f = add(r->f, &r->n, NROWF, key, F_BOOL);
  if (f) f->flag = b;
}

/* Value of a field as it is printed; digits: 17 for CSV/JSON. */
static void value_str(const field *f, out_format fmt, char *buf, size_t n) {
  switch (f->type) {
  case F_NUM:
    if (!isfinite(f->num))
      snprintf(buf, n, "%s", fmt == FMT_JSON ? "null" : "nan");
    else
      snprintf(buf, n, fmt == FMT_TEXT ? "%.12g" : "%.17g", f->num);
    break;
  case F_STR:
    snprintf(buf, n, fmt == FMT_JSON ? "\"%s\"" : "%s", f->str ? f->str : "");
    break;
  case F_BOOL: snprintf(buf, n, "%s", f->flag ? "true" : "false"); break;
  default: snprintf(buf, n, "%s", fmt == FMT_TEXT ? "-" : "null");
  }
  if (f->type == F_NULL && fmt == FMT_CSV) buf[0] = '\0';
}

/* Writes "key" or "value" items of n fields joined by sep. */
static void put_fields(const field *f, int n, out_format fmt, int values,
                       const char *sep, int *first, FILE *fp) {
  char buf[64];
  for (int i = 0; i < n; i++) {
    if (values) value_str(&f[i], fmt, buf, sizeof buf);
    fprintf(fp, "%s%s", *first ? "" : sep, values ? buf : f[i].key);
    *first = 0;
  }
}

/* The head: everything before the first row.  Called once, when the first
 * rows are written or at the end, so that CSV and text see a row's keys. */
static void put_head(const doc *d, out_format fmt, FILE *fp) {
  char buf[64];
  int first = 1;
  const row *r0 = d->nrows ? &d->rows[0] : NULL;
  switch (fmt) {
  case FMT_JSON:
    fputc('{', fp);
    for (int i = 0; i < d->nscalars; i++) {
      value_str(&d->scalars[i], FMT_JSON, buf, sizeof buf);
      fprintf(fp, "%s\"%s\": %s", i ? ", " : "", d->scalars[i].key, buf);
    }
    if (d->list_key) fprintf(fp, "%s\"%s\": [", d->nscalars ? ", " : "", d->list_key);
    break;
  case FMT_CSV: /* no header without a row to go under it */
    if (d->list_key && !r0) break;
    put_fields(d->scalars, d->nscalars, fmt, 0, ",", &first, fp);
    if (r0) put_fields(r0->f, r0->n, fmt, 0, ",", &first, fp);
    fputc('\n', fp);
    break;
  default: {
    int w = 0;
    for (int i = 0; i < d->nscalars; i++) {
      int l = (int)strlen(d->scalars[i].key);
      if (l > w) w = l;
    }
    for (int i = 0; i < d->nscalars; i++) {
      value_str(&d->scalars[i], FMT_TEXT, buf, sizeof buf);
      fprintf(fp, "%-*s  %s\n", w, d->scalars[i].key, buf);
    }
    if (!r0) break;
    fprintf(fp, "%s:\n", d->list_key);
    for (int i = 0; i < r0->n; i++) fprintf(fp, "%19s", r0->f[i].key);
    fputc('\n', fp);
  }
  }
}

/* One row; `index` counts the rows of the whole document. */
static void put_row(const doc *d, const row *r, size_t index, out_format fmt, FILE *fp) {
  char buf[64];
  int first = 1;
  switch (fmt) {
  case FMT_JSON:
    fprintf(fp, "%s{", index ? ", " : "");
    for (int i = 0; i < r->n; i++) {
      value_str(&r->f[i], FMT_JSON, buf, sizeof buf);
      fprintf(fp, "%s\"%s\": %s", i ? ", " : "", r->f[i].key, buf);
    }
    fputc('}', fp);
    break;
  case FMT_CSV:
    put_fields(d->scalars, d->nscalars, fmt, 1, ",", &first, fp);
    put_fields(r->f, r->n, fmt, 1, ",", &first, fp);
    fputc('\n', fp);
    break;
  default:
    for (int i = 0; i < r->n; i++) {
      value_str(&r->f[i], FMT_TEXT, buf, sizeof buf);
      fprintf(fp, "%19s", buf);
    }
    fputc('\n', fp);
  }
}

static int fp_status(const doc *d, FILE *fp) { return d->oom || ferror(fp) ? -1 : 0; }

int doc_flush(doc *d, out_format fmt, FILE *fp) {
  if (d->oom || !d->nrows) return fp_status(d, fp);
  if (!d->started) put_head(d, fmt, fp);
  d->started = 1;
  for (size_t r = 0; r < d->nrows; r++) put_row(d, &d->rows[r], d->written + r, fmt, fp);
  d->written += d->nrows;
  d->nrows = 0;
  return fp_status(d, fp);
}

int doc_render(doc *d, out_format fmt, FILE *fp) {
  if (doc_flush(d, fmt, fp)) return -1;
  if (!d->started) put_head(d, fmt, fp);
  d->started = 1;
  int first = 1;
  switch (fmt) {
  case FMT_JSON: fputs(d->list_key ? "]}\n" : "}\n", fp); break;
  case FMT_CSV: /* a document without a list is one line of scalars */
    if (d->list_key) break;
    put_fields(d->scalars, d->nscalars, fmt, 1, ",", &first, fp);
    fputc('\n', fp);
    break;
  default:
    if (d->list_key && !d->written) fprintf(fp, "%s: none\n", d->list_key);
  }
  return fp_status(d, fp);
}
