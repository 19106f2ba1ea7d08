/* SPDX-License-Identifier: GPL-3.0-or-later */
/* md_rng.c - xoshiro256** 1.0 seeded by splitmix64 (Blackman & Vigna,
 * https://prng.di.unimi.it): fast, 256-bit state, and the same stream on
 * every platform, so a seed fixes the trajectory bitwise. */
#include <math.h>

#include "md_internal.h"

static uint64_t splitmix64(uint64_t *x) {
  uint64_t z = (*x += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

void md_rng_seed(md_rng *r, uint64_t seed) {
  for (int i = 0; i < 4; i++) r->s[i] = splitmix64(&seed);
}

static inline uint64_t rotl(uint64_t x, int k) {
  return (x << k) | (x >> (64 - k));
}

uint64_t md_rng_next(md_rng *r) {
  uint64_t *s = r->s;
  uint64_t out = rotl(s[1] * 5, 7) * 9, t = s[1] << 17;
  s[2] ^= s[0];
  s[3] ^= s[1];
  s[1] ^= s[2];
  s[0] ^= s[3];
  s[2] ^= t;
  s[3] = rotl(s[3], 45);
  return out;
}

double md_rng_uniform(md_rng *r) {
  /* 53 random bits, offset by half a unit: never 0, never 1 */
  return ((double)(md_rng_next(r) >> 11) + 0.5) * 0x1.0p-53;
}

double md_rng_normal(md_rng *r) {
  /* one of the Box-Muller pair: simple, and the cost is only at start */
  double u1 = md_rng_uniform(r), u2 = md_rng_uniform(r);
  return sqrt(-2 * log(u1)) * cos(2 * M_PI * u2);
}
