/* SPDX-License-Identifier: GPL-3.0-or-later */
/* bench_fmt.c - sqw_fmt_g against snprintf("%.*g") on the same doubles
 * in one run: `make bench-fmt`.  Not a test (tests/test_fmt.c is): it
 * reports ns per call, medians over repeats (the machine is shared), and
 * the ratio, for %.17g (CSV, JSON) and %.12g (text) on three sets:
 *   typical  |x| log-uniform in [1e-6, 1e6], full 53-bit mantissas (what
 *            the CLI prints: computed values)
 *   short    values with few digits (0.5, 100, 0.01932, 1e-3 ...)
 *   bits     uniformly random finite bit patterns (every exponent)
 * Each call's output is compared with snprintf's first; a difference is
 * reported and makes the exit status 1. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "fmt.h"

#define NVAL 9000 /* the doubles of `sqwell flow --points 1000` */
#define REPS 15

static uint64_t rng = 0x9e3779b97f4a7c15u;
static uint64_t next(void) { /* xorshift64* */
  rng ^= rng >> 12;
  rng ^= rng << 25;
  rng ^= rng >> 27;
  return rng * 0x2545f4914f6cdd1du;
}
static double unit(void) { return (double)(next() >> 11) * 0x1p-53; }

static double cpu_now(void) {
  struct timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static int cmp_dbl(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

static volatile size_t sink;

/* The two formatters, called the same way. */
static size_t fmt_fast(char *buf, double x, int prec) { return sqw_fmt_g(buf, x, prec); }
static size_t fmt_snprintf(char *buf, double x, int prec) {
  return (size_t)snprintf(buf, SQW_FMT_BUF, "%.*g", prec, x);
}

/* median ns per call of f over REPS passes of the whole set */
static double time_fmt(size_t (*f)(char *, double, int), const double *v, int prec) {
  double t[REPS];
  char buf[SQW_FMT_BUF];
  for (int r = 0; r < REPS; r++) {
    size_t acc = 0;
    double t0 = cpu_now();
    for (int i = 0; i < NVAL; i++) acc += f(buf, v[i], prec);
    t[r] = (cpu_now() - t0) / NVAL * 1e9;
    sink += acc;
  }
  qsort(t, REPS, sizeof t[0], cmp_dbl);
  return t[REPS / 2];
}

int main(void) {
  static double typical[NVAL], shorts[NVAL], bits[NVAL];
  static const double few[] = {0.5, 100, 0.01932, 1e-3, 2, 0.25, 1000,
                               42, 3.5, 1e6, 0.1, 7, 12.5, 1e-5, 300};
  for (int i = 0; i < NVAL; i++) {
    double mag = pow(10, -6 + 12 * unit());
    typical[i] = (next() & 1 ? -1 : 1) * mag * (1 + unit());
    shorts[i] = few[i % (int)(sizeof few / sizeof few[0])];
    double x;
    do {
      uint64_t b = next();
      memcpy(&x, &b, sizeof x);
    } while (!isfinite(x));
    bits[i] = x;
  }
  const struct { const char *name; const double *v; } sets[] = {
      {"typical", typical}, {"short", shorts}, {"bits", bits}};
  int bad = 0;
  long fallbacks = 0;
  printf("%-8s %4s %10s %12s %7s\n", "set", "prec", "fast ns", "snprintf ns",
         "ratio");
  for (size_t k = 0; k < sizeof sets / sizeof sets[0]; k++) {
    const int precs[] = {17, 12};
    for (int j = 0; j < 2; j++) {
      int prec = precs[j];
      for (int i = 0; i < NVAL; i++) {
        char a[SQW_FMT_BUF], b[SQW_FMT_BUF];
        if (!sqw_fmt_g_fast(a, sets[k].v[i], prec)) fallbacks++;
        sqw_fmt_g(a, sets[k].v[i], prec);
        snprintf(b, sizeof b, "%.*g", prec, sets[k].v[i]);
        if (strcmp(a, b) != 0) {
          if (bad++ < 10) printf("DIFF %a prec %d: %s, snprintf %s\n", sets[k].v[i], prec, a, b);
        }
      }
      double tf = time_fmt(fmt_fast, sets[k].v, prec), ts = time_fmt(fmt_snprintf, sets[k].v, prec);
      printf("%-8s %4d %10.1f %12.1f %6.1fx\n", sets[k].name, prec, tf, ts, ts / tf);
    }
  }
  printf("fallbacks to snprintf: %ld of %d calls; differences: %d\n", fallbacks,
         6 * NVAL, bad);
  return bad != 0;
}
