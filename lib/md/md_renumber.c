/* SPDX-License-Identifier: GPL-3.0-or-later */
/* md_renumber.c - the particles renumbered from time to time in the Morton
 * order of their cells, so that particles near in space are near in
 * memory: a particle's neighbours, and the list links of its cell, then
 * share its cache lines and pages instead of sitting at random addresses
 * in a working set of 300 bytes per particle.
 *
 * A renumbering is a pure relabelling: every array indexed by particle
 * (the records, the events, the captured lists, the calendar's links, the
 * id map) is permuted, and every stored index (list links and heads, event
 * partners, captured partners, the calendar's heap and lists) mapped to
 * the new number; the order of every list stays as it was.  So each later
 * step sees the same particles in the same order as without it, and the
 * trajectory is bitwise the same.  The loops that run over all particles
 * and whose result depends on their order (sums of floating-point terms,
 * the calendar's rebuild) run in the order of the original numbers
 * (md->slot); the public API shows original numbers only (md->id). */
#include <stdlib.h>
#include <string.h>

#include "md_internal.h"

/* The low 11 bits of x spread to every third bit. */
static uint64_t spread3(uint64_t x) {
  x &= 0x7ff;
  x = (x | x << 16) & 0x00000000ff0000ffULL;
  x = (x | x << 8) & 0x000000f00f00f00fULL;
  x = (x | x << 4) & 0x00000c30c30c30c3ULL;
  x = (x | x << 2) & 0x0000249249249249ULL;
  return x;
}

/* The Morton code of cell coordinates (each < MD_NC_MAX < 2^11): 33 bits. */
static uint64_t morton(const int16_t c[3]) {
  return spread3((uint64_t)c[0]) | spread3((uint64_t)c[1]) << 1 | spread3((uint64_t)c[2]) << 2;
}

_Static_assert(MD_NC_MAX <= 2048, "cell coordinates fit in 11 bits");

/* Sorts the keys (Morton code << 31 | index) by their top 33 bits, LSD
 * radix in 3 passes of 11 bits; returns the buffer holding the result. */
static uint64_t *radix_sort(uint64_t *a, uint64_t *b, size_t n) {
  for (int shift = 31; shift < 64; shift += 11) {
    size_t count[2048] = {0};
    for (size_t j = 0; j < n; j++) count[(a[j] >> shift) & 2047]++;
    size_t sum = 0;
    for (int q = 0; q < 2048; q++) {
      size_t c = count[q];
      count[q] = sum;
      sum += c;
    }
    for (size_t j = 0; j < n; j++) b[count[(a[j] >> shift) & 2047]++] = a[j];
    uint64_t *t = a;
    a = b, b = t;
  }
  return a;
}

/* One element of every particle-indexed array, moved as a unit. */
typedef struct md_item {
  md_part part;
  md_event ev;
  md_guard guard;
  uint8_t ncap;
  int32_t id;
  int32_t cap[MD_MAXCAP_MAX];
} md_item;

static void get_item(const sqw_md *md, int32_t i, md_item *t) {
  t->part = md->part[i];
  t->ev = md->ev[i];
  t->guard = md->guard[i];
  t->ncap = md->ncap[i];
  t->id = md->id[i];
  if (md->maxcap)
    memcpy(t->cap, md->cap + (size_t)i * md->maxcap, (size_t)md->maxcap * sizeof *md->cap);
}

static void put_item(sqw_md *md, int32_t i, const md_item *t) {
  md->part[i] = t->part;
  md->ev[i] = t->ev;
  md->guard[i] = t->guard;
  md->ncap[i] = t->ncap;
  md->id[i] = t->id;
  if (md->maxcap)
    memcpy(md->cap + (size_t)i * md->maxcap, t->cap, (size_t)md->maxcap * sizeof *md->cap);
}

static void move_item(sqw_md *md, int32_t to, int32_t from) {
  md->part[to] = md->part[from];
  md->ev[to] = md->ev[from];
  md->guard[to] = md->guard[from];
  md->ncap[to] = md->ncap[from];
  md->id[to] = md->id[from];
  if (md->maxcap)
    memcpy(md->cap + (size_t)to * md->maxcap, md->cap + (size_t)from * md->maxcap,
           (size_t)md->maxcap * sizeof *md->cap);
}

static inline int32_t relabel(const int32_t *to, int32_t k) { return k >= 0 ? to[k] : k; }

int md_renumber(sqw_md *md) {
  size_t n = md->n;
  if (n < 2) return 0;
  uint64_t *a = malloc(n * sizeof *a), *b = malloc(n * sizeof *b);
  if (!a || !b) { /* an optimisation only: skipped, the results are the same */
    free(a);
    free(b);
    return 0;
  }
  for (size_t i = 0; i < n; i++) a[i] = morton(md->ev[i].ci) << 31 | (uint64_t)i;
  uint64_t *sorted = radix_sort(a, b, n);
  /* from[j]: the old number of the particle that becomes j; to[i]: the
   * new number of old i; the bitmap of the moves done (after to[]) */
  int32_t *from = (int32_t *)(sorted == a ? b : a), *to = (int32_t *)sorted;
  size_t moved = 0;
  for (size_t j = 0; j < n; j++) {
    from[j] = (int32_t)(sorted[j] & 0x7fffffff);
    moved += from[j] != (int32_t)j;
  }
  if (moved == 0) {
    free(a);
    free(b);
    return 0;
  }
  for (size_t j = 0; j < n; j++) to[from[j]] = (int32_t)j;
  uint64_t *done = (uint64_t *)(to + n); /* n / 8 bytes of the 4 n left */
  memset(done, 0, (n + 63) / 64 * sizeof *done);
  /* the permutation in place, cycle by cycle: new j takes old from[j] */
  md_item tmp;
  for (size_t s = 0; s < n; s++) {
    if (((done[s >> 6] >> (s & 63)) & 1) || from[s] == (int32_t)s) continue;
    get_item(md, (int32_t)s, &tmp);
    size_t j = s;
    for (;;) {
      done[j >> 6] |= 1ULL << (j & 63);
      size_t k = (size_t)from[j];
      if (k == s) break;
      move_item(md, (int32_t)j, (int32_t)k);
      j = k;
    }
    put_item(md, (int32_t)j, &tmp);
  }
  /* every stored index to the new numbers */
  for (size_t i = 0; i < n; i++) {
    md_part *p = &md->part[i];
    md_event *q = &md->ev[i];
    p->next = relabel(to, p->next), q->prev = relabel(to, q->prev);
    q->inext = relabel(to, q->inext), q->iprev = relabel(to, q->iprev);
    md->ev[i].partner = relabel(to, md->ev[i].partner);
    md->ev[i].cnext = relabel(to, md->ev[i].cnext);
    md->ev[i].cprev = relabel(to, md->ev[i].cprev);
    int32_t *c = md->cap + i * (size_t)md->maxcap;
    for (int q = 0; q < md->ncap[i]; q++) c[q] = to[c[q]];
    md->slot[md->id[i]] = (int32_t)i;
  }
  for (int32_t c = 0; c < md->nbucket; c++) md->head[c] = relabel(to, md->head[c]);
  for (int32_t c = 0; c < md->nc * md->nc; c++) md->ihead[c] = relabel(to, md->ihead[c]);
  for (int32_t s = 0; s < md->nring; s++) md->ring[s] = relabel(to, md->ring[s]);
  md->cal_ovf = relabel(to, md->cal_ovf);
  for (int32_t h = 0; h < md->nheap; h++) md->heap[h].i = to[md->heap[h].i];
  md->renumbers++;
  free(a);
  free(b);
  return 1;
}
