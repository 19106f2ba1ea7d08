/* SPDX-License-Identifier: GPL-3.0-or-later */
/* output.c - rendering of CLI result documents (see output.h). */
#include "output.h"

#include "fmt.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void doc_init(doc *d) { memset(d, 0, sizeof *d); }

void doc_free(doc *d) {
  for (int i = 0; i < d->nlists; i++) free(d->lists[i].rows);
  doc_init(d);
}

/* A new field, or NULL with *overflow set to its key (first one kept). */
static field *add(field *arr, int *n, int cap, const char *key, field_type t,
                  const char **overflow) {
  if (*n >= cap) {
    if (!*overflow) *overflow = key;
    return NULL;
  }
  field *f = &arr[(*n)++];
  memset(f, 0, sizeof *f);
  f->key = key;
  f->type = t;
  return f;
}

static field *scalar(doc *d, const char *key, field_type t) {
  return add(d->scalars, &d->nscalars, DOC_FIELDS, key, t, &d->overflow);
}

void doc_num(doc *d, const char *key, double v) {
  field *f = scalar(d, key, F_NUM);
  if (f) f->num = v;
}
void doc_str(doc *d, const char *key, const char *s) {
  field *f = scalar(d, key, F_STR);
  if (f) f->str = s;
}
void doc_bool(doc *d, const char *key, int b) {
  field *f = scalar(d, key, F_BOOL);
  if (f) f->flag = b;
}
void doc_null(doc *d, const char *key) { scalar(d, key, F_NULL); }

void doc_fields(doc *d, const row *r) {
  if (r->overflow && !d->overflow) d->overflow = r->overflow;
  for (int i = 0; i < r->n; i++) {
    field *f = scalar(d, r->f[i].key, r->f[i].type);
    if (f) *f = r->f[i];
  }
}

void doc_list(doc *d, const char *key) {
  if (d->nlists == DOC_LISTS) {
    if (!d->overflow) d->overflow = key;
    return;
  }
  d->lists[d->nlists++] = (out_list){.key = key};
}

row *doc_row(doc *d) {
  if (!d->nlists) {
    if (!d->overflow) d->overflow = "(a row outside any list)";
    return NULL;
  }
  out_list *l = &d->lists[d->nlists - 1];
  if (l->nrows == l->cap) {
    size_t cap = l->cap ? 2 * l->cap : 64;
    row *r = realloc(l->rows, cap * sizeof *r);
    if (!r) {
      d->oom = 1;
      return NULL;
    }
    l->rows = r;
    l->cap = cap;
  }
  row *r = &l->rows[l->nrows++];
  r->n = 0;
  r->overflow = NULL;
  return r;
}

static field *cell(row *r, const char *key, field_type t) {
  return add(r->f, &r->n, ROW_FIELDS, key, t, &r->overflow);
}
void row_num(row *r, const char *key, double v) {
  field *f = cell(r, key, F_NUM);
  if (f) f->num = v;
}
void row_str(row *r, const char *key, const char *s) {
  field *f = cell(r, key, F_STR);
  if (f) f->str = s;
}
void row_bool(row *r, const char *key, int b) {
  field *f = cell(r, key, F_BOOL);
  if (f) f->flag = b;
}
void row_null(row *r, const char *key) { (void)cell(r, key, F_NULL); }

/* Value of a non-string field as it is printed; digits: 17 for CSV/JSON.
 * The one place numbers become text. */
static void value_str(const field *f, out_format fmt, char *buf, size_t n) {
  switch (f->type) {
  case F_NUM:
    if (isfinite(f->num)) { /* the bytes of %.12g / %.17g, several times faster (fmt.h) */
      sqw_fmt_g(buf, f->num, fmt == FMT_TEXT ? 12 : 17);
      break;
    }
    /* a number that is not finite does not exist: printed as null, the
     * same in every format (docs/cli.md: never nan) */
    /* fall through */
  default: snprintf(buf, n, "%s", fmt == FMT_TEXT ? "-" : fmt == FMT_CSV ? "" : "null"); break;
  case F_BOOL: snprintf(buf, n, "%s", f->flag ? "true" : "false"); break;
  }
}

/* Length of the valid UTF-8 sequence at s (1 to 4), or 0 if it is not one. */
static int utf8_len(const unsigned char *s) {
  int n = s[0] < 0x80 ? 1 : s[0] >= 0xc2 && s[0] <= 0xdf ? 2 : s[0] >= 0xe0 && s[0] <= 0xef ? 3
        : s[0] >= 0xf0 && s[0] <= 0xf4 ? 4 : 0;
  for (int i = 1; i < n; i++)
    if ((s[i] & 0xc0) != 0x80) return 0;
  /* overlong forms, surrogates and code points above U+10FFFF */
  if (n == 3 && ((s[0] == 0xe0 && s[1] < 0xa0) || (s[0] == 0xed && s[1] >= 0xa0))) return 0;
  if (n == 4 && ((s[0] == 0xf0 && s[1] < 0x90) || (s[0] == 0xf4 && s[1] >= 0x90))) return 0;
  return n;
}

/* A JSON string (RFC 8259): quotes, backslash and control characters
 * escaped; a byte that is not valid UTF-8 (a file name can hold any) is
 * U+FFFD, so that the document stays valid JSON. */
static void put_json_str(const char *s, FILE *fp) {
  fputc('"', fp);
  for (const unsigned char *p = (const unsigned char *)s; *p;) {
    unsigned char c = *p;
    int n = utf8_len(p);
    if (c == '"' || c == '\\') fprintf(fp, "\\%c", c);
    else if (c == '\n') fputs("\\n", fp);
    else if (c == '\t') fputs("\\t", fp);
    else if (c == '\r') fputs("\\r", fp);
    else if (c < 0x20) fprintf(fp, "\\u%04x", c);
    else if (n == 0) fputs("\\ufffd", fp);
    else fwrite(p, 1, (size_t)n, fp);
    p += n ? n : 1;
  }
  fputc('"', fp);
}

/* A CSV cell (RFC 4180): quoted, with quotes doubled, when it holds a
 * comma, a quote or a line break. */
/* CSV keeps a string's bytes exactly (it is data: a reader gets the file
 * name back), quoted where it holds a separator, a quote or any control
 * byte. */
static int has_control(const char *s) {
  for (const unsigned char *p = (const unsigned char *)s; *p; p++)
    if (*p < 0x20 || *p == 0x7f) return 1;
  return 0;
}
static void put_csv_str(const char *s, FILE *fp) {
  if (!strpbrk(s, ",\"") && !has_control(s)) {
    fputs(s, fp);
    return;
  }
  fputc('"', fp);
  for (const char *p = s; *p; p++) {
    if (*p == '"') fputc('"', fp);
    fputc(*p, fp);
  }
  fputc('"', fp);
}

/* A control byte of a string (a file name as the user gave it) as \xNN in
 * text, the format for a terminal: no escape sequence reaches it (JSON
 * escapes them itself, CSV keeps them exact inside quotes).  Returns the length written, or with fp NULL the length
 * it would be. */
static size_t put_plain(const char *s, FILE *fp) {
  size_t len = 0;
  for (const unsigned char *p = (const unsigned char *)s; *p; p++) {
    if (*p < 0x20 || *p == 0x7f) {
      if (fp) fprintf(fp, "\\x%02x", *p);
      len += 4;
    } else {
      if (fp) fputc(*p, fp);
      len++;
    }
  }
  return len;
}

/* A field's value; width > 0 right-aligns text in that many columns, with
 * at least one space before it however long it is (a table's columns stay
 * apart: -1.23456789012e-300 fills 19 and was glued to its neighbour). */
static void put_value(const field *f, out_format fmt, int width, FILE *fp) {
  char buf[64];
  const char *s = buf;
  if (f->type == F_STR) {
    s = f->str ? f->str : "";
    if (fmt == FMT_JSON) return put_json_str(s, fp);
    if (fmt == FMT_CSV) return put_csv_str(s, fp);
  } else {
    value_str(f, fmt, buf, sizeof buf);
  }
  /* "%*s" by hand: a flow curve writes thousands of values */
  int pad = width - (int)put_plain(s, NULL);
  if (width > 0 && pad < 1) pad = 1;
  for (; pad > 0; pad--) fputc(' ', fp);
  put_plain(s, fp);
}

/* "key": value, for JSON objects */
static void put_json_field(const field *f, int first, FILE *fp) {
  if (!first) fputs(", ", fp);
  put_json_str(f->key, fp);
  fputs(": ", fp);
  put_value(f, FMT_JSON, 0, fp);
}

/* The CSV columns of the rows: the first row's keys for one list, the
 * union of every row's keys in order of appearance for several; n gets
 * their number (at most DOC_LISTS * ROW_FIELDS distinct ones are kept). */
#define CSV_COLS (DOC_LISTS * ROW_FIELDS)
static int csv_columns(const doc *d, const char **cols) {
  int n = 0;
  if (d->nlists == 1) {
    for (; n < d->lists[0].ncols; n++) cols[n] = d->lists[0].cols[n];
    return n;
  }
  for (int l = 0; l < d->nlists; l++)
    for (size_t i = 0; i < d->lists[l].nrows; i++) {
      const row *r = &d->lists[l].rows[i];
      for (int k = 0; k < r->n; k++) {
        int j = 0;
        while (j < n && strcmp(cols[j], r->f[k].key) != 0) j++;
        if (j == n && n < CSV_COLS) cols[n++] = r->f[k].key;
      }
    }
  return n;
}

/* The key of the list whose rows first have field key, or NULL. */
static const char *list_with(const doc *d, const char *key) {
  for (int l = 0; l < d->nlists; l++)
    for (size_t i = 0; i < d->lists[l].nrows; i++)
      for (int k = 0; k < d->lists[l].rows[i].n; k++)
        if (strcmp(d->lists[l].rows[i].f[k].key, key) == 0) return d->lists[l].key;
  return NULL;
}

/* A CSV column's header: the row key, or LIST.KEY when a scalar has that
 * key too (md's mean T beside its series' T, shear's given gammadot beside
 * each state's), so that a reader keyed by name keeps both. */
static void put_csv_column(const doc *d, const char *key, FILE *fp) {
  for (int i = 0; i < d->nscalars; i++)
    if (strcmp(d->scalars[i].key, key) == 0) {
      const char *list = list_with(d, key);
      if (list) {
        put_csv_str(list, fp);
        fputc('.', fp);
      }
      break;
    }
  put_csv_str(key, fp);
}

static const row *first_row(const doc *d) {
  for (int l = 0; l < d->nlists; l++)
    if (d->lists[l].nrows) return &d->lists[l].rows[0];
  return NULL;
}

static void put_csv_scalars(const doc *d, int values, FILE *fp) {
  for (int i = 0; i < d->nscalars; i++) {
    if (i) fputc(',', fp);
    if (values) put_value(&d->scalars[i], FMT_CSV, 0, fp);
    else put_csv_str(d->scalars[i].key, fp);
  }
}

/* The head: everything before the first row.  Called once, when the first
 * rows are written or at the end, so that CSV and text see a row's keys. */
static void put_head(const doc *d, out_format fmt, FILE *fp) {
  const row *r0 = first_row(d);
  switch (fmt) {
  case FMT_JSON:
    fputc('{', fp);
    for (int i = 0; i < d->nscalars; i++) put_json_field(&d->scalars[i], i == 0, fp);
    break;
  case FMT_CSV: { /* no header without a row to go under it */
    if (d->nlists && !r0) break;
    const char *cols[CSV_COLS];
    int n = csv_columns(d, cols);
    put_csv_scalars(d, 0, fp);
    if (d->nlists > 1) fprintf(fp, "%slist", d->nscalars ? "," : "");
    for (int i = 0; i < n; i++) {
      if (i || d->nscalars || d->nlists > 1) fputc(',', fp);
      put_csv_column(d, cols[i], fp);
    }
    fputc('\n', fp);
    break;
  }
  default: {
    int w = 0;
    for (int i = 0; i < d->nscalars; i++) {
      int l = (int)strlen(d->scalars[i].key);
      if (l > w) w = l;
    }
    for (int i = 0; i < d->nscalars; i++) {
      fprintf(fp, "%-*s  ", w, d->scalars[i].key);
      put_value(&d->scalars[i], FMT_TEXT, 0, fp);
      fputc('\n', fp);
    }
  }
  }
}

/* The start of list l (JSON: its key; text: its title and column keys). */
static void put_list_head(const doc *d, int l, out_format fmt, FILE *fp) {
  const out_list *L = &d->lists[l];
  if (fmt == FMT_JSON) {
    if (d->nscalars || l) fputs(", ", fp);
    put_json_str(L->key, fp);
    fputs(": [", fp);
  } else if (fmt == FMT_TEXT && L->nrows) {
    fprintf(fp, "%s:\n", L->key);
    for (int i = 0; i < L->ncols; i++) /* a key of 19 or more: one space before it */
      fprintf(fp, strlen(L->cols[i]) < 19 ? "%19s" : " %s", L->cols[i]);
    fputc('\n', fp);
  }
}

static void put_list_end(const doc *d, int l, out_format fmt, FILE *fp) {
  if (fmt == FMT_JSON) fputc(']', fp);
  else if (fmt == FMT_TEXT && !d->lists[l].nrows && !(l == 0 && d->written))
    fprintf(fp, "%s: none\n", d->lists[l].key);
}

/* The field of r with key, or NULL. */
static const field *row_field(const row *r, const char *key) {
  for (int i = 0; i < r->n; i++)
    if (strcmp(r->f[i].key, key) == 0) return &r->f[i];
  return NULL;
}

/* One row of list l; `index` counts the rows of that list. */
static void put_row(const doc *d, int l, const row *r, size_t index, out_format fmt, FILE *fp) {
  switch (fmt) {
  case FMT_JSON:
    fprintf(fp, "%s{", index ? ", " : "");
    for (int i = 0; i < r->n; i++) put_json_field(&r->f[i], i == 0, fp);
    fputc('}', fp);
    break;
  case FMT_CSV:
    put_csv_scalars(d, 1, fp);
    if (d->nlists > 1) {
      const char *cols[CSV_COLS];
      int n = csv_columns(d, cols);
      if (d->nscalars) fputc(',', fp);
      put_csv_str(d->lists[l].key, fp);
      for (int c = 0; c < n; c++) {
        fputc(',', fp);
        for (int i = 0; i < r->n; i++)
          if (strcmp(r->f[i].key, cols[c]) == 0) put_value(&r->f[i], FMT_CSV, 0, fp);
      }
    } else {
      const out_list *L = &d->lists[l];
      for (int c = 0; c < L->ncols; c++) {
        if (c || d->nscalars) fputc(',', fp);
        const field *f = row_field(r, L->cols[c]);
        if (f) put_value(f, FMT_CSV, 0, fp);
      }
    }
    fputc('\n', fp);
    break;
  default: {
    const out_list *L = &d->lists[l];
    for (int c = 0; c < L->ncols; c++) {
      const field *f = row_field(r, L->cols[c]);
      if (f) put_value(f, FMT_TEXT, 19, fp);
      else fputs("                  -", fp);
    }
    fputc('\n', fp);
  }
  }
}

/* -1 (nothing written) if a field did not fit anywhere in the document */
/* Also the lists' columns: the union of their rows' keys until the head
 * is written, then fixed (a row with a key outside them overflows). */
static int check_overflow(doc *d) {
  for (int l = 0; l < d->nlists && !d->overflow; l++) {
    out_list *L = &d->lists[l];
    if (!d->started) L->ncols = 0;
    for (size_t i = 0; i < L->nrows && !d->overflow; i++) {
      const row *r = &L->rows[i];
      d->overflow = r->overflow;
      for (int k = 0; k < r->n && !d->overflow; k++) {
        int j = 0;
        while (j < L->ncols && strcmp(L->cols[j], r->f[k].key) != 0) j++;
        if (j < L->ncols) continue;
        if (d->started || L->ncols == ROW_FIELDS) d->overflow = r->f[k].key;
        else L->cols[L->ncols++] = r->f[k].key;
      }
    }
  }
  return d->overflow ? -1 : 0;
}

static int fp_status(const doc *d, FILE *fp) {
  return d->oom || d->overflow || ferror(fp) ? -1 : 0;
}

int doc_flush(doc *d, out_format fmt, FILE *fp) {
  if (check_overflow(d)) return -1;
  if (d->oom || d->nlists != 1 || !d->lists[0].nrows) return fp_status(d, fp);
  out_list *L = &d->lists[0];
  if (!d->started) {
    put_head(d, fmt, fp);
    put_list_head(d, 0, fmt, fp);
  }
  d->started = 1;
  for (size_t r = 0; r < L->nrows; r++) put_row(d, 0, &L->rows[r], d->written + r, fmt, fp);
  d->written += L->nrows;
  L->nrows = 0;
  return fp_status(d, fp);
}

int doc_render(doc *d, out_format fmt, FILE *fp) {
  if (doc_flush(d, fmt, fp)) return -1;
  if (d->started) { /* one list, streamed: its rest is written */
    put_list_end(d, 0, fmt, fp);
  } else {
    put_head(d, fmt, fp);
    for (int l = 0; l < d->nlists; l++) {
      put_list_head(d, l, fmt, fp);
      for (size_t r = 0; r < d->lists[l].nrows; r++)
        put_row(d, l, &d->lists[l].rows[r], r, fmt, fp);
      put_list_end(d, l, fmt, fp);
    }
  }
  d->started = 1;
  if (fmt == FMT_JSON) fputs("}\n", fp);
  /* a document without a list is one line of scalars */
  if (fmt == FMT_CSV && !d->nlists) {
    put_csv_scalars(d, 1, fp);
    fputc('\n', fp);
  }
  return fp_status(d, fp);
}

void out_json_str(const char *s, FILE *fp) { put_json_str(s, fp); }
void out_csv_str(const char *s, FILE *fp) { put_csv_str(s, fp); }
