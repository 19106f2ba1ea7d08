/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test_fmt.c - cli/fmt.c's sqw_fmt_g against glibc's snprintf("%.*g"),
 * byte for byte, and its power table against an independent bignum.
 *
 * Sets: specials (+-0, +-inf, +-nan), every power of two and of ten in
 * range with both neighbours, subnormals, DBL_MIN, DBL_MAX, constructed
 * decimal ties (and their neighbours) for every precision, random
 * "typical" values and random bit patterns (SQW_FMT_RANDOM of them,
 * default 1e6; the long run is SQW_FMT_RANDOM=100000000).  Every 17-digit
 * string must strtod back to x.  Each time the fast path declines, the
 * exact decimal expansion (glibc prints it) must show x within 1e-18 of
 * a unit in the last digit of a rounding tie: the fallback is there for
 * near-ties only.  With
 * SQW_VERBOSE the counts per set are printed. */
#include <float.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "../../cli/fmt.h"
#include "harness.h"

typedef struct {
  const char *name;
  long calls, diffs, fallbacks, bad_fallbacks, roundtrip_bad;
} fmt_stats;

static uint64_t xorshift(uint64_t *s) {
  *s ^= *s >> 12;
  *s ^= *s << 25;
  *s ^= *s >> 27;
  return *s * 0x2545f4914f6cdd1du;
}

/* Whether glibc's exact expansion of x has, after its first prec
 * significant digits, "5" then 18 zeros or "4" then 18 nines: within
 * 1e-18 of a unit of the last digit (2^-59.8) of a tie. */
static int near_tie(double x, int prec) {
  static const char nines[] = "999999999999999999", zeros[] = "000000000000000000";
  char e[128];
  snprintf(e, sizeof e, "%.*e", prec + 40, fabs(x));
  const char *tail = e + 1 + prec; /* digits e[0], e[2], e[3] ... */
  return (tail[0] == '5' && strncmp(tail + 1, zeros, 18) == 0) ||
         (tail[0] == '4' && strncmp(tail + 1, nines, 18) == 0);
}

/* Whether x's exact expansion is prec digits, a 5, nothing more. */
static int exact_tie(double x, int prec) {
  char e[128];
  snprintf(e, sizeof e, "%.*e", prec + 40, fabs(x));
  const char *tail = e + 1 + prec;
  if (*tail++ != '5') return 0;
  while (*tail == '0') tail++;
  return *tail == 'e';
}

static void one(fmt_stats *st, double x, int prec) {
  char fast[SQW_FMT_BUF], want[SQW_FMT_BUF], got[SQW_FMT_BUF];
  int wn = snprintf(want, sizeof want, "%.*g", prec, x);
  size_t fn = sqw_fmt_g_fast(fast, x, prec);
  size_t gn = sqw_fmt_g(got, x, prec);
  st->calls++;
  if (!fn) {
    st->fallbacks++;
    if (!near_tie(x, prec)) {
      if (st->bad_fallbacks++ < 5)
        fprintf(stderr, "fmt %s: fallback at %a (%.17g) prec %d, not a near-tie\n", st->name, x, x, prec);
    }
  } else if (strcmp(fast, want) != 0 || fn != (size_t)wn) {
    if (st->diffs++ < 5)
      fprintf(stderr, "fmt %s: %a prec %d: fast \"%s\" (%zu), snprintf \"%s\" (%d)\n", st->name, x, prec,
              fast, fn, want, wn);
  }
  if (strcmp(got, want) != 0 || gn != (size_t)wn) {
    if (st->diffs++ < 5)
      fprintf(stderr, "fmt %s: %a prec %d: \"%s\" (%zu), snprintf \"%s\" (%d)\n", st->name, x, prec, got, gn,
              want, wn);
  }
  if (prec == 17 && isfinite(x)) {
    double y = strtod(got, NULL);
    if (memcmp(&x, &y, sizeof x) != 0 && st->roundtrip_bad++ < 5)
      fprintf(stderr, "fmt %s: \"%s\" reads back as %a, not %a\n", st->name, got, y, x);
  }
}

static void all_precs(fmt_stats *st, double x) {
  for (int p = 1; p <= 17; p++) one(st, x, p);
}

/* x and its neighbours, every precision */
static void with_neighbours(fmt_stats *st, double x) {
  all_precs(st, x);
  all_precs(st, nextafter(x, INFINITY));
  all_precs(st, nextafter(x, -INFINITY));
}

static void report(fmt_stats *st, long min_calls) {
  CHECK(st->calls >= min_calls, "fmt %s: %ld calls, expected at least %ld", st->name, st->calls, min_calls);
  CHECK(st->diffs == 0, "fmt %s: %ld outputs differ from snprintf", st->name, st->diffs);
  CHECK(st->bad_fallbacks == 0, "fmt %s: %ld fallbacks away from a tie", st->name, st->bad_fallbacks);
  CHECK(st->roundtrip_bad == 0, "fmt %s: %ld 17-digit strings do not read back", st->name, st->roundtrip_bad);
  if (getenv("SQW_VERBOSE"))
    fprintf(stderr, "fmt %-10s %10ld calls, %ld fallbacks to snprintf\n", st->name, st->calls, st->fallbacks);
}

/* ---- the power table against a bignum (32-bit limbs, little-endian) ---- */
#define NL 48 /* 1536 bits: 10^340 < 2^1130, 2^-e < 2^1150 */
typedef struct { uint32_t l[NL]; } big;

static void big_mul10(big *b) {
  uint64_t c = 0;
  for (int i = 0; i < NL; i++) {
    c += (uint64_t)b->l[i] * 10;
    b->l[i] = (uint32_t)c;
    c >>= 32;
  }
}
static void big_div10(big *b) { /* floor division */
  uint64_t r = 0;
  for (int i = NL - 1; i >= 0; i--) {
    uint64_t cur = r << 32 | b->l[i];
    b->l[i] = (uint32_t)(cur / 10);
    r = cur % 10;
  }
}
static int big_bit(const big *b, int pos) {
  if (pos < 0 || pos >= 32 * NL) return 0;
  return (b->l[pos / 32] >> (pos % 32)) & 1;
}
/* floor(b / 2^pos) must be exactly hi 2^64 + lo (pos may be negative) */
static int big_is(const big *b, int pos, uint64_t hi, uint64_t lo) {
  for (int i = 0; i < 128; i++) {
    uint64_t w = i < 64 ? lo : hi;
    if (big_bit(b, pos + i) != (int)((w >> (i % 64)) & 1)) return 0;
  }
  for (int i = pos + 128; i < 32 * NL; i++)
    if (big_bit(b, i)) return 0;
  return 1;
}

static void table_check(void) {
  /* the range sqw_fmt_g needs: s = prec - 1 - floor(e2 log10 2) for
   * every binary exponent of a double, computed here in long double */
  int need_lo = 1000, need_hi = -1000;
  for (int e2 = -1074; e2 <= 1023; e2++) {
    int k0 = (int)floorl((long double)e2 * log10l(2.0L));
    if (-k0 < need_lo) need_lo = -k0;
    if (16 - k0 > need_hi) need_hi = 16 - k0;
  }
  int bad = 0, have = 0;
  for (int s = need_lo; s <= need_hi; s++) {
    uint64_t hi, lo;
    int e;
    if (!sqw_fmt_pow10_entry(s, &hi, &lo, &e)) {
      CHECK(0, "fmt table: no entry for 1e%d", s);
      continue;
    }
    have++;
    big b;
    memset(&b, 0, sizeof b);
    int ok;
    if (s >= 0) { /* 10^s, then floor(10^s / 2^e) */
      b.l[0] = 1;
      for (int i = 0; i < s; i++) big_mul10(&b);
      ok = big_is(&b, e, hi, lo);
    } else { /* floor(2^-e / 10^-s) by repeated floor division */
      if (-e >= 32 * NL) {
        CHECK(0, "fmt table: 1e%d exponent %d beyond the bignum", s, e);
        continue;
      }
      b.l[-e / 32] = 1u << (-e % 32);
      for (int i = 0; i < -s; i++) big_div10(&b);
      ok = big_is(&b, 0, hi, lo);
    }
    if (!(ok && hi >> 63) && bad++ < 5)
      fprintf(stderr, "fmt table: 1e%d is not floor(10^s 2^-e) with 128 bits\n", s);
  }
  CHECK(bad == 0, "fmt table: %d wrong entries", bad);
  CHECK(have == need_hi - need_lo + 1, "fmt table: %d of %d entries", have, need_hi - need_lo + 1);
}

/* ---- the sets ---- */

static void specials(void) {
  fmt_stats st = {"specials", 0, 0, 0, 0, 0};
  const double v[] = {0.0, -0.0, INFINITY, -INFINITY, NAN, -NAN, copysign(NAN, -1), copysign(NAN, 1),
                      1.0, -1.0, 0.5, 9.5, 99.5, 0.0001, 0.00001, 123456, 1e16, 1e17};
  for (size_t i = 0; i < sizeof v / sizeof v[0]; i++) all_precs(&st, v[i]);
  report(&st, 17 * 18);
  /* precisions the fast path leaves to snprintf: still its bytes */
  const int odd[] = {-1, 0, 18, 20, 25, 40};
  int bad = 0;
  for (size_t i = 0; i < sizeof odd / sizeof odd[0]; i++) {
    char got[SQW_FMT_BUF], want[SQW_FMT_BUF];
    size_t n = sqw_fmt_g(got, M_PI * 1e-300, odd[i]);
    snprintf(want, sizeof want, "%.*g", odd[i], M_PI * 1e-300);
    if (strcmp(got, want) != 0 || n != strlen(want)) bad++;
    CHECK(sqw_fmt_g_fast(got, 1.5, odd[i]) == 0, "fmt: fast path took prec %d", odd[i]);
  }
  CHECK(bad == 0, "fmt: %d precisions outside 1..17 differ from snprintf", bad);
}

static void powers(void) {
  fmt_stats two = {"pow2", 0, 0, 0, 0, 0}, ten = {"pow10", 0, 0, 0, 0, 0};
  for (int e = -1074; e <= 1023; e++) with_neighbours(&two, ldexp(1.0, e));
  for (int k = -324; k <= 308; k++) {
    char s[16];
    snprintf(s, sizeof s, "1e%d", k);
    double x = strtod(s, NULL); /* the double nearest 10^k */
    with_neighbours(&ten, x);
    with_neighbours(&ten, -x);
  }
  report(&two, 3 * 17 * 2098);
  report(&ten, 2 * 3 * 17 * 633);
}

static void subnormals(void) {
  fmt_stats st = {"subnormal", 0, 0, 0, 0, 0};
  with_neighbours(&st, DBL_TRUE_MIN);
  with_neighbours(&st, nextafter(DBL_MIN, 0));
  with_neighbours(&st, DBL_MIN);
  with_neighbours(&st, DBL_MAX);
  with_neighbours(&st, -DBL_MAX);
  all_precs(&st, nextafter(DBL_MAX, INFINITY)); /* inf */
  uint64_t seed = 12345;
  for (int i = 0; i < 20000; i++) {
    uint64_t b = xorshift(&seed) >> 12; /* exponent field 0 */
    b >>= xorshift(&seed) % 52;         /* every length of mantissa */
    double x;
    memcpy(&x, &b, sizeof x);
    one(&st, x, 17);
    one(&st, x, 12);
    one(&st, x, 1 + (int)(xorshift(&seed) % 17));
  }
  report(&st, 60000);
}

/* Decimal ties at prec p: x whose exact expansion has p+1 significant
 * digits, the last a 5.  Fractions: x = M 2^-j with M odd has the digits
 * of M 5^j (which ends in 5); choose M so that M 5^j has p+1 digits.
 * Integers: x = (2D+1) 5^j 2^(j-1) is (D + 1/2) 10^j; exact while
 * (2D+1) 5^j < 2^53.  Each with its neighbours (near, not at, ties). */
static void ties(void) {
  fmt_stats st = {"ties", 0, 0, 0, 0, 0};
  uint64_t seed = 777;
  long made = 0, not_tie = 0;
  for (int p = 1; p <= 17; p++) {
    uint64_t lo = 1, hi;
    for (int i = 0; i < p; i++) lo *= 10;
    hi = lo * 10; /* M 5^j in [10^p, 10^(p+1)) */
    uint64_t pow5 = 1;
    for (int j = 1; j <= 27; j++) {
      pow5 *= 5;
      uint64_t mlo = (lo + pow5 - 1) / pow5, mhi = (hi - 1) / pow5;
      if (mhi > (UINT64_C(1) << 53) - 1) mhi = (UINT64_C(1) << 53) - 1;
      if (mlo > mhi) continue;
      for (int r = 0; r < 40; r++) {
        uint64_t M = mlo + xorshift(&seed) % (mhi - mlo + 1);
        if (!(M & 1)) M = M + 1 <= mhi ? M + 1 : M - 1;
        if (M < mlo || !(M & 1)) continue;
        double x = ldexp((double)M, -j);
        if (!exact_tie(x, p)) not_tie++;
        made++;
        for (int sign = 0; sign < 2; sign++, x = -x) {
          one(&st, x, p);
          one(&st, nextafter(x, INFINITY), p);
          one(&st, nextafter(x, -INFINITY), p);
        }
      }
    }
    /* integers (D + 1/2) 10^j with D of p digits */
    pow5 = 1;
    for (int j = 1; j <= 22; j++) {
      pow5 *= 5;
      uint64_t dlo = lo / 10, dhi = lo - 1; /* D in [10^(p-1), 10^p) */
      for (int r = 0; r < 40; r++) {
        uint64_t D = dlo + xorshift(&seed) % (dhi - dlo + 1);
        uint64_t odd = 2 * D + 1;
        if (odd > ((UINT64_C(1) << 53) - 1) / pow5) continue;
        double x = ldexp((double)(odd * pow5), j - 1);
        if (!exact_tie(x, p)) not_tie++;
        made++;
        one(&st, x, p);
        one(&st, -x, p);
        one(&st, nextafter(x, INFINITY), p);
        one(&st, nextafter(x, -INFINITY), p);
      }
    }
  }
  CHECK(not_tie == 0, "fmt ties: %ld of %ld constructed values are not exact ties", not_tie, made);
  CHECK(made > 5000, "fmt ties: only %ld ties", made);
  /* every exact tie is decided by the fast path's own divisibility test */
  CHECK(st.fallbacks == 0, "fmt ties: %ld fallbacks at exact ties", st.fallbacks);
  report(&st, 3 * made);
}

static void random_values(void) {
  long n = test_scaled(1000000, 20000);
  const char *env = getenv("SQW_FMT_RANDOM");
  if (env) n = atol(env);
  fmt_stats bits = {"bits", 0, 0, 0, 0, 0}, typical = {"typical", 0, 0, 0, 0, 0};
  uint64_t seed = 0x9e3779b97f4a7c15u;
  for (long i = 0; i < n; i++) {
    uint64_t b = xorshift(&seed);
    double x;
    memcpy(&x, &b, sizeof x);
    int sel = (int)(i & 3);
    one(&bits, x, sel < 2 ? 17 : sel == 2 ? 12 : 1 + (int)(xorshift(&seed) % 16));
    if (sel >= 2 && isfinite(x)) { /* every value reads back from 17 digits */
      char buf[SQW_FMT_BUF];
      sqw_fmt_g(buf, x, 17);
      double y = strtod(buf, NULL);
      if (memcmp(&x, &y, sizeof x) != 0 && bits.roundtrip_bad++ < 5)
        fprintf(stderr, "fmt bits: \"%s\" reads back as %a, not %a\n", buf, y, x);
    }
  }
  /* what the CLI prints: |x| log-uniform in [1e-6, 1e6], 53-bit mantissas */
  for (long i = 0; i < n / 5; i++) {
    double u = (double)(xorshift(&seed) >> 11) * 0x1p-53, v = (double)(xorshift(&seed) >> 11) * 0x1p-53;
    double x = pow(10, -6 + 12 * u) * (1 + v);
    one(&typical, x, 17);
    one(&typical, x, 12);
  }
  report(&bits, n);
  report(&typical, 2 * (n / 5));
}

void suite_fmt(void) {
  table_check();
  specials();
  powers();
  subnormals();
  ties();
  random_values();
}
