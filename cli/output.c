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

static void render_json(const doc *d, FILE *fp) {
  char buf[64];
  fputc('{', fp);
  for (int i = 0; i < d->nscalars; i++) {
    value_str(&d->scalars[i], FMT_JSON, buf, sizeof buf);
    fprintf(fp, "%s\"%s\": %s", i ? ", " : "", d->scalars[i].key, buf);
  }
  if (d->list_key) {
    fprintf(fp, "%s\"%s\": [", d->nscalars ? ", " : "", d->list_key);
    for (size_t r = 0; r < d->nrows; r++) {
      fprintf(fp, "%s{", r ? ", " : "");
      for (int i = 0; i < d->rows[r].n; i++) {
        value_str(&d->rows[r].f[i], FMT_JSON, buf, sizeof buf);
        fprintf(fp, "%s\"%s\": %s", i ? ", " : "", d->rows[r].f[i].key, buf);
      }
      fputc('}', fp);
    }
    fputc(']', fp);
  }
  fputs("}\n", fp);
}

static void render_csv(const doc *d, FILE *fp) {
  char buf[64];
  const row *first = d->nrows ? &d->rows[0] : NULL;
  int sep = 0;
  for (int i = 0; i < d->nscalars; i++)
    fprintf(fp, "%s%s", sep++ ? "," : "", d->scalars[i].key);
  if (first)
    for (int i = 0; i < first->n; i++)
      fprintf(fp, "%s%s", sep++ ? "," : "", first->f[i].key);
  fputc('\n', fp);
  size_t lines = d->list_key ? d->nrows : 1;
  for (size_t r = 0; r < lines; r++) {
    sep = 0;
    for (int i = 0; i < d->nscalars; i++) {
      value_str(&d->scalars[i], FMT_CSV, buf, sizeof buf);
      fprintf(fp, "%s%s", sep++ ? "," : "", buf);
    }
    if (d->list_key)
      for (int i = 0; i < d->rows[r].n; i++) {
        value_str(&d->rows[r].f[i], FMT_CSV, buf, sizeof buf);
        fprintf(fp, "%s%s", sep++ ? "," : "", buf);
      }
    fputc('\n', fp);
  }
}

static void render_text(const doc *d, FILE *fp) {
  char buf[64];
  int w = 0;
  for (int i = 0; i < d->nscalars; i++) {
    int l = (int)strlen(d->scalars[i].key);
    if (l > w) w = l;
  }
  for (int i = 0; i < d->nscalars; i++) {
    value_str(&d->scalars[i], FMT_TEXT, buf, sizeof buf);
    fprintf(fp, "%-*s  %s\n", w, d->scalars[i].key, buf);
  }
  if (!d->list_key) return;
  if (!d->nrows) {
    fprintf(fp, "%s: none\n", d->list_key);
    return;
  }
  fprintf(fp, "%s:\n", d->list_key);
  const row *first = &d->rows[0];
  for (int i = 0; i < first->n; i++) fprintf(fp, "%19s", first->f[i].key);
  fputc('\n', fp);
  for (size_t r = 0; r < d->nrows; r++) {
    for (int i = 0; i < d->rows[r].n; i++) {
      value_str(&d->rows[r].f[i], FMT_TEXT, buf, sizeof buf);
      fprintf(fp, "%19s", buf);
    }
    fputc('\n', fp);
  }
}

int doc_render(const doc *d, out_format fmt, FILE *fp) {
  if (d->oom) return -1;
  switch (fmt) {
  case FMT_JSON: render_json(d, fp); break;
  case FMT_CSV: render_csv(d, fp); break;
  default: render_text(d, fp);
  }
  return 0;
}
