/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fmt.h - printf's "%.*g" of a double, without printf.
 *
 * sqw_fmt_g(buf, x, prec) writes exactly the bytes that glibc's
 *   snprintf(buf, SQW_FMT_BUF, "%.*g", prec, x)
 * writes in the C locale under the default rounding mode (to nearest):
 * the prec significant digits correctly rounded from the exact binary
 * value of x (ties to even), %g's choice of exponent form (decimal
 * exponent < -4 or >= prec), trailing zeros and a bare '.' removed, an
 * exponent of at least two digits; "inf", "-inf", "nan", "-nan" and
 * "-0" as glibc prints them.  The result is NUL-terminated; the return
 * value is its length (at most 24 for prec <= 17).
 *
 * How: x = m 2^q is multiplied by a 128-bit power of ten from a constant
 * table (scripts/fmt_pow10.py) so that the integer part of the product
 * holds the digits and its fraction decides the rounding, with an error
 * bound of about one unit in 2^64 of a digit.  When that bound cannot
 * tell which side of a half the exact value lies, an exact divisibility
 * test recognises a true decimal tie (rounded to even); anything else
 * that close (a near-tie within 2^-63) makes the fast path decline and
 * sqw_fmt_g calls snprintf itself, so the result is right by
 * construction either way.
 * prec outside 1..17 also goes to snprintf.  No state: thread-safe. */
#ifndef SQW_CLI_FMT_H
#define SQW_CLI_FMT_H

#include <stddef.h>
#include <stdint.h>

/* The buffer size every caller must provide. */
#define SQW_FMT_BUF 32

size_t sqw_fmt_g(char buf[SQW_FMT_BUF], double x, int prec);

/* The fast path alone: as sqw_fmt_g, or 0 (buf unspecified) when it
 * declines (prec outside 1..17, or a rounding it cannot decide).  For
 * tests and benchmarks that count how often the fallback fires. */
size_t sqw_fmt_g_fast(char buf[SQW_FMT_BUF], double x, int prec);

/* Entry s of the power table, for tests that recompute it: 10^s is
 * (hi 2^64 + lo + d) 2^e with hi >= 2^63 and 0 <= d < 1.  Returns 0
 * for s outside the table, 1 otherwise. */
int sqw_fmt_pow10_entry(int s, uint64_t *hi, uint64_t *lo, int *e);

#endif
