/* SPDX-License-Identifier: GPL-3.0-or-later */
/* jrow.h - a flat JSON object as keys and exact value tokens (sweep rows). */
#ifndef SQW_CLI_JROW_H
#define SQW_CLI_JROW_H

#include <stddef.h>
#include <stdio.h>

typedef struct jrow {
  char **key, **val; /* val[i]: one JSON token (number, "string", true, null) */
  size_t n;
} jrow;

void jrow_free(jrow *r);
/* The token of key, or NULL. */
const char *jrow_get(const jrow *r, const char *key);
/* Appends key with a token / a string / a number (%.17g; null when not
 * finite); a key already present keeps its first value.  0 or -1 (memory). */
int jrow_add(jrow *r, const char *key, const char *tok);
int jrow_add_str(jrow *r, const char *key, const char *s);
int jrow_add_num(jrow *r, const char *key, double x);
/* 1 if s is a number in JSON's grammar. */
int jrow_is_number(const char *s);
/* Reads one flat object (values: strings, numbers, true, false, null);
 * 0, or -1 for anything else (a truncated journal line). */
int jrow_parse(const char *s, jrow *r);
/* {"k": tok, ...} on one line, no newline. */
void jrow_write_json(const jrow *r, FILE *fp);
/* The token as a CSV cell: numbers as they are, strings unescaped and
 * quoted where needed, null empty. */
void jrow_write_cell(const char *tok, FILE *fp);

#endif
