/* SPDX-License-Identifier: GPL-3.0-or-later */
/* jrow.c - a flat JSON object as an ordered list of keys and value tokens,
 * the form in which sweep keeps, journals, sends and writes one task's row.
 * A token is kept as its exact text, so a row read back from a journal or
 * from another MPI rank renders byte for byte as the one computed. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "jrow.h"
#include "output.h"

void jrow_free(jrow *r) {
  for (size_t i = 0; i < r->n; i++) free(r->key[i]), free(r->val[i]);
  free(r->key);
  free(r->val);
  memset(r, 0, sizeof *r);
}

const char *jrow_get(const jrow *r, const char *key) {
  for (size_t i = 0; i < r->n; i++)
    if (strcmp(r->key[i], key) == 0) return r->val[i];
  return NULL;
}

int jrow_add(jrow *r, const char *key, const char *tok) {
  if (jrow_get(r, key)) return 0; /* the first value of a key wins */
  char **k = realloc(r->key, (r->n + 1) * sizeof *k);
  if (!k) return -1;
  r->key = k;
  char **v = realloc(r->val, (r->n + 1) * sizeof *v);
  if (!v) return -1;
  r->val = v;
  if (!(r->key[r->n] = strdup(key))) return -1;
  if (!(r->val[r->n] = strdup(tok))) {
    free(r->key[r->n]);
    return -1;
  }
  r->n++;
  return 0;
}

int jrow_add_str(jrow *r, const char *key, const char *s) {
  char *buf = NULL;
  size_t n = 0;
  FILE *fp = open_memstream(&buf, &n);
  if (!fp) return -1;
  out_json_str(s, fp);
  if (fclose(fp)) {
    free(buf);
    return -1;
  }
  int rc = jrow_add(r, key, buf);
  free(buf);
  return rc;
}

int jrow_add_num(jrow *r, const char *key, double x) {
  char buf[40];
  if (x != x || x - x != 0) return jrow_add(r, key, "null");
  snprintf(buf, sizeof buf, "%.17g", x);
  return jrow_add(r, key, buf);
}

/* JSON's number grammar: -?(0|[1-9][0-9]*)(.[0-9]+)?([eE][+-]?[0-9]+)? */
int jrow_is_number(const char *s) {
  const char *p = s;
  if (*p == '-') p++;
  if (*p == '0') p++;
  else if (*p >= '1' && *p <= '9') while (*p >= '0' && *p <= '9') p++;
  else return 0;
  if (*p == '.') {
    if (!(*++p >= '0' && *p <= '9')) return 0;
    while (*p >= '0' && *p <= '9') p++;
  }
  if (*p == 'e' || *p == 'E') {
    p++;
    if (*p == '+' || *p == '-') p++;
    if (!(*p >= '0' && *p <= '9')) return 0;
    while (*p >= '0' && *p <= '9') p++;
  }
  return *p == 0;
}

static const char *ws(const char *p) {
  while (*p == ' ' || *p == '\t' || *p == '\r' || *p == '\n') p++;
  return p;
}

/* The end of the token at p (a string, number, true, false, null), or NULL. */
static const char *token_end(const char *p) {
  if (*p == '"') {
    for (p++; *p && *p != '"'; p++)
      if (*p == '\\' && !*++p) return NULL;
    return *p == '"' ? p + 1 : NULL;
  }
  const char *q = p;
  while (*q && !strchr(",} \t\r\n", *q)) q++;
  size_t n = (size_t)(q - p);
  char buf[64];
  if (n == 0 || n >= sizeof buf) return NULL;
  memcpy(buf, p, n);
  buf[n] = 0;
  if (strcmp(buf, "true") && strcmp(buf, "false") && strcmp(buf, "null") && !jrow_is_number(buf))
    return NULL;
  return q;
}

int jrow_parse(const char *s, jrow *r) {
  memset(r, 0, sizeof *r);
  const char *p = ws(s);
  if (*p++ != '{') return -1;
  p = ws(p);
  if (*p == '}') return *ws(p + 1) ? -1 : 0;
  for (;;) {
    p = ws(p);
    if (*p != '"') goto bad;
    const char *k0 = p + 1, *k1 = strchr(k0, '"');
    if (!k1 || memchr(k0, '\\', (size_t)(k1 - k0))) goto bad; /* our keys need no escapes */
    p = ws(k1 + 1);
    if (*p++ != ':') goto bad;
    p = ws(p);
    const char *e = token_end(p);
    if (!e) goto bad;
    char *key = strndup(k0, (size_t)(k1 - k0)), *tok = strndup(p, (size_t)(e - p));
    int rc = key && tok ? jrow_add(r, key, tok) : -1;
    free(key);
    free(tok);
    if (rc) goto bad;
    p = ws(e);
    if (*p == ',') {
      p++;
      continue;
    }
    if (*p == '}' && !*ws(p + 1)) return 0;
    goto bad;
  }
bad:
  jrow_free(r);
  return -1;
}

void jrow_write_json(const jrow *r, FILE *fp) {
  fputc('{', fp);
  for (size_t i = 0; i < r->n; i++) {
    if (i) fputs(", ", fp);
    out_json_str(r->key[i], fp);
    fputs(": ", fp);
    fputs(r->val[i], fp);
  }
  fputc('}', fp);
}

/* A JSON string token's text (escapes undone; \u above U+007F as UTF-8). */
static void put_unescaped(const char *tok, FILE *fp) {
  for (const char *p = tok + 1; *p && *p != '"'; p++) {
    if (*p != '\\') {
      fputc(*p, fp);
      continue;
    }
    switch (*++p) {
    case 'n': fputc('\n', fp); break;
    case 't': fputc('\t', fp); break;
    case 'r': fputc('\r', fp); break;
    case 'b': fputc('\b', fp); break;
    case 'f': fputc('\f', fp); break;
    case 'u': {
      unsigned c = 0;
      int k = 0;
      for (; k < 4 && p[1]; k++) {
        char h = *++p;
        c = c * 16 + (unsigned)(h >= 'a' ? h - 'a' + 10 : h >= 'A' ? h - 'A' + 10 : h - '0');
      }
      if (c < 0x80) fputc((int)c, fp);
      else if (c < 0x800) fputc(0xc0 | (int)(c >> 6), fp), fputc(0x80 | (int)(c & 0x3f), fp);
      else
        fputc(0xe0 | (int)(c >> 12), fp), fputc(0x80 | (int)((c >> 6) & 0x3f), fp),
            fputc(0x80 | (int)(c & 0x3f), fp);
      break;
    }
    default: fputc(*p, fp); /* \" \\ \/ */
    }
  }
}

void jrow_write_cell(const char *tok, FILE *fp) {
  if (!tok || strcmp(tok, "null") == 0) return;
  if (tok[0] != '"') {
    fputs(tok, fp);
    return;
  }
  char *buf = NULL;
  size_t n = 0;
  FILE *m = open_memstream(&buf, &n);
  if (!m) return;
  put_unescaped(tok, m);
  if (fclose(m) == 0) out_csv_str(buf, fp);
  free(buf);
}
