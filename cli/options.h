/* SPDX-License-Identifier: GPL-3.0-or-later */
/* options.h - table-driven, typed options of the sqwell commands.
 *
 * Each command declares its options once, in a table of opt_spec: name,
 * type, range or words, default, whether it is required, help text, and
 * the member of the command's argument struct that receives the value.
 * The parser checks every value (type, range, enum word) before anything
 * is computed and stores it typed; handlers read the struct's members, so
 * that a misspelt option in the code is a compile error, and the member's
 * C type must match the option's type (OPT_NUM etc. check it with
 * _Generic).  `sqwell CMD --help` is printed from the same table. */
#ifndef SQW_CLI_OPTIONS_H
#define SQW_CLI_OPTIONS_H

#include <math.h>
#include <stddef.h>
#include <stdio.h>

typedef enum {
  OT_NUM,  /* double, finite, in [lo, hi] (open ends by lo_open/hi_open) */
  OT_INT,  /* long long, an integer in [lo, hi]                          */
  OT_ENUM, /* int, the index of one of words                             */
  OT_STR,  /* const char *: a file name or free text                     */
  OT_LIST  /* num_list: comma-separated numbers, each in [lo, hi]        */
} opt_type;

/* OT_LIST's value: n numbers (owned by the parsed arguments) */
typedef struct num_list {
  double *v;
  size_t n;
} num_list;

typedef struct opt_spec {
  const char *name;          /* without "--"                                 */
  opt_type type;
  size_t off;                /* of the member in the command's args struct   */
  double lo, hi;             /* OT_NUM, OT_INT, OT_LIST                      */
  int lo_open, hi_open;
  int zero_ok;               /* OT_NUM: 0 is accepted too (lo > 0)          */
  const char *const *words;  /* OT_ENUM: NULL-ended                          */
  const char *def;           /* default, parsed like a typed value; NULL:
                                none (NAN, 0, -1 or NULL: "not given")       */
  int required;
  const char *meta;          /* the value's name in the help                 */
  const char *help;
  const char *alias;         /* a deprecated spelling, or NULL               */
  int output;                /* OT_STR: a file the command writes (a sweep
                                refuses two tasks writing one file)          */
} opt_spec;

/* off of member m of struct S, which must have C type T */
#define OPT_MEMBER(S, m, T) (offsetof(S, m) + 0 * sizeof(_Generic(((S *)0)->m, T: 1)))
#define OPT_NUM(S, m) .type = OT_NUM, .off = OPT_MEMBER(S, m, double)
#define OPT_INT(S, m) .type = OT_INT, .off = OPT_MEMBER(S, m, long long)
#define OPT_ENUM(S, m, w) .type = OT_ENUM, .off = OPT_MEMBER(S, m, int), .words = (w)
#define OPT_STR(S, m) .type = OT_STR, .off = OPT_MEMBER(S, m, const char *)
#define OPT_LIST(S, m) .type = OT_LIST, .off = OPT_MEMBER(S, m, num_list)
/* any finite number */
#define OPT_ANY .lo = -HUGE_VAL, .hi = HUGE_VAL

/* An option as given on the command line. */
typedef struct opt_given {
  const char *name;  /* as typed (an alias stays the alias), for messages */
  const char *value; /* as typed                                          */
} opt_given;

/* Fills the struct at args from the options given: given[i] is the value
 * of specs[i] (name NULL: not given; the default is used).  Returns 0 or
 * prints why not to errf (NULL: stderr) and returns the exit status (2
 * usage, 3 out of memory). */
int opt_parse(const opt_spec *specs, int n, const opt_given *given, void *args, FILE *errf);
/* Frees what opt_parse allocated in args (the lists). */
void opt_free(const opt_spec *specs, int n, void *args);
/* The index of option `name` in specs, by name or alias (*alias set when it
 * was the alias), or -1. */
int opt_find(const opt_spec *specs, int n, const char *name, int *alias);
/* "  --name META   help (default ...)" lines. */
void opt_help(const opt_spec *specs, int n, FILE *fp);
/* "--name = VALUE is out of range: need ...": the range of spec s. */
int opt_range_error(const opt_spec *s, const char *name, const char *value, FILE *errf);
/* A range as a message states it, into buf: with exact, the values the
 * parser accepts in it, so that every value stated is accepted (0 and
 * the normal doubles: "0 or 2.2250738585072014e-308 <= time <= 1e+15",
 * an infinite end as the largest double); else the help's short form
 * ("time > 0").  zero_ok: 0 besides the interval.  Returns the length. */
size_t opt_range_text(char *buf, size_t n, const char *name, double lo, int lo_open, double hi,
                      int hi_open, int zero_ok, int exact);
/* A number as messages show it: an integer's digits, else the fewest
 * digits that read back as v (1e-12, 1.0001; never 17 digits of noise). */
void opt_num_text(double v, char *buf, size_t n);

/* Parses a whole string as a decimal floating-point number ("nan" and
 * "inf" included, so that the range check can name them); hexadecimal,
 * empty strings and trailing characters are PARSE_NOT_NUMBER, a number
 * that overflows or underflows a double PARSE_NOT_DOUBLE (read as inf or
 * 0, it would be reported as a value the user did not give). */
enum { PARSE_OK = 0, PARSE_NOT_NUMBER = -1, PARSE_NOT_DOUBLE = -2 };
int parse_double(const char *s, double *out);
/* User text (an option's value, a word of a file, a file name) as a
 * message quotes it: its first QUOTE_BYTES bytes, then "..." if there is
 * more, with control bytes, DEL, backslash and non-ASCII bytes written
 * \xNN, so that a message stays short and nothing typed or read reaches
 * the terminal as a control sequence.  The result lives in *q. */
#define QUOTE_BYTES 40
typedef struct quoted {
  char s[4 * QUOTE_BYTES + 4];
} quoted;
const char *quote(quoted *q, const char *text);

#endif
