/* SPDX-License-Identifier: GPL-3.0-or-later */
/* output.h - one result document, rendered as text, CSV or JSON.
 *
 * A document is a flat list of scalar fields and at most one list of rows
 * (each row itself flat).  JSON: one object, the list under its key;
 * CSV: a header and one line per row, scalars repeated as columns (a list
 * with no rows is no table at all: nothing is written); text: aligned
 * "key value" lines and the list as a table.
 *
 * A long list streams: doc_flush writes what is buffered and drops it, so
 * memory stays that of one chunk of rows; doc_render writes the rest. */
#ifndef SQW_CLI_OUTPUT_H
#define SQW_CLI_OUTPUT_H

#include <stdio.h>

typedef enum { FMT_TEXT, FMT_CSV, FMT_JSON } out_format;

typedef enum { F_NUM, F_STR, F_BOOL, F_NULL } field_type;

typedef struct field {
  const char *key;
  field_type type;
  double num;
  const char *str; /* static or owned by the caller until render */
  int flag;
} field;

typedef struct row {
  field f[16];
  int n;
} row;

typedef struct doc {
  field scalars[24];
  int nscalars;
  const char *list_key; /* NULL: no list */
  row *rows;
  size_t nrows, cap;
  size_t written; /* rows already written by doc_flush  */
  int started;    /* the head is written                */
  int oom;
} doc;

void doc_init(doc *d);
void doc_free(doc *d);
void doc_num(doc *d, const char *key, double v);
void doc_str(doc *d, const char *key, const char *s);
void doc_bool(doc *d, const char *key, int b);
void doc_null(doc *d, const char *key);
/* Starts the list (once per document) and returns a new empty row, or NULL
 * when out of memory. */
void doc_list(doc *d, const char *key);
row *doc_row(doc *d);
void row_num(row *r, const char *key, double v);
void row_str(row *r, const char *key, const char *s);
void row_bool(row *r, const char *key, int b);
/* Writes the head (on the first call that has rows) and the buffered rows,
 * then drops them.  Every scalar must be set before the first call.
 * Returns 0, or -1 if the document ran out of memory or fp has an error
 * (ferror: a failed write, which glibc does not retry). */
int doc_flush(doc *d, out_format fmt, FILE *fp);
/* Writes whatever doc_flush has not, and the end of the document; the same
 * return values. */
int doc_render(doc *d, out_format fmt, FILE *fp);

#endif
