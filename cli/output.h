/* SPDX-License-Identifier: GPL-3.0-or-later */
/* output.h - one result document, rendered as text, CSV or JSON.
 *
 * A document is a flat list of scalar fields and lists of rows (each row
 * itself flat).  JSON: one object, each list under its key; CSV: a header
 * and one line per row, scalars repeated as columns (a document whose
 * lists have no rows is no table at all: nothing is written; with more
 * than one list, a column "list" names the row's list and the columns are
 * the union of the lists' keys, empty where a row has no such field);
 * text: aligned "key value" lines and each list as a table.
 *
 * A long single list streams: doc_flush writes what is buffered and drops
 * it, so memory stays that of one chunk of rows; doc_render writes the
 * rest.  A field that does not fit (DOC_FIELDS scalars, ROW_FIELDS per row,
 * DOC_LISTS lists) is never dropped silently: the document refuses to
 * render and names it in d->overflow (the tool exits 3). */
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

#define DOC_FIELDS 64
#define ROW_FIELDS 16
#define DOC_LISTS 4

typedef struct row {
  field f[ROW_FIELDS];
  int n;
  const char *overflow; /* the first key that did not fit, or NULL */
} row;

typedef struct out_list {
  const char *key;
  row *rows;
  size_t nrows, cap;
  /* the columns: the union of the rows' keys in order of appearance, fixed
   * when the head is written (a later row with another key is an overflow,
   * never a shifted line); text and CSV put each value under its key */
  const char *cols[ROW_FIELDS];
  int ncols;
} out_list;

typedef struct doc {
  field scalars[DOC_FIELDS];
  int nscalars;
  out_list lists[DOC_LISTS];
  int nlists;
  size_t written;       /* rows already written by doc_flush  */
  int started;          /* the head is written                */
  int oom;
  const char *overflow; /* a key that did not fit, or NULL    */
} doc;

void doc_init(doc *d);
void doc_free(doc *d);
void doc_num(doc *d, const char *key, double v);
void doc_str(doc *d, const char *key, const char *s);
void doc_bool(doc *d, const char *key, int b);
void doc_null(doc *d, const char *key);
/* Appends the fields of r as scalars (the same bounded path as doc_num). */
void doc_fields(doc *d, const row *r);
/* Starts a new list; the rows of doc_row go to the last one started. */
void doc_list(doc *d, const char *key);
/* A new empty row of the current list, or NULL when out of memory (or no
 * list was started: an overflow). */
row *doc_row(doc *d);
void row_num(row *r, const char *key, double v);
void row_str(row *r, const char *key, const char *s);
void row_bool(row *r, const char *key, int b);
/* A field with no value: "-" in text, empty in CSV, null in JSON. */
void row_null(row *r, const char *key);
/* Writes the head (on the first call that has rows) and the buffered rows,
 * then drops them; a document with more than one list is kept whole for
 * doc_render.  Every scalar must be set before the first call.
 * Returns 0, or -1 if the document ran out of memory, overflowed, or fp
 * has an error (ferror: a failed write, which glibc does not retry). */
int doc_flush(doc *d, out_format fmt, FILE *fp);
/* Writes whatever doc_flush has not, and the end of the document; the same
 * return values. */
int doc_render(doc *d, out_format fmt, FILE *fp);
/* A string as a JSON string (RFC 8259, invalid UTF-8 as U+FFFD) and as a
 * CSV cell (RFC 4180), the document's own escaping, for writers of other
 * shapes (sweep). */
void out_json_str(const char *s, FILE *fp);
void out_csv_str(const char *s, FILE *fp);

#endif
