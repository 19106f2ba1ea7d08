/* SPDX-License-Identifier: GPL-3.0-or-later */
/* md_calendar.c - the event calendar: every particle once, keyed by the
 * time of its next event (md_ev_time), in a bucketed calendar (Paul, JCP
 * 221, 615 (2007)).  Time after the origin t_c is cut into buckets of
 * width W, bucket q = floor((t - t_c) / W).  Buckets up to the current one
 * (q <= cur) are in a small 4-ary min-heap; the next nb (a power of two
 * >= N) are unsorted doubly linked lists in a ring; later events wait in
 * one overflow list, scanned when the ring wraps.  Since floor is
 * monotone, an event in a list is later than every event in the heap: the
 * heap's top is the earliest event, exactly.  W is MD_CAL_PER_BUCKET mean
 * times between events (a few events per bucket, so the heap stays tiny
 * and insert, remove and pop cost O(1)); it is measured again and
 * everything rebucketed when the rate drifts by more than 4x or the ring
 * runs empty.  The list links sit in md_event beside the time they are
 * filed by.
 * ev[i].where: heap slot (>= 0), MD_CAL_OVF, or ring slot s as -2 - s. */
#include <math.h>
#include <stdlib.h>

#include "md_internal.h"

#define ARITY 4

/* Events per bucket that W aims at.  The ring then spans about
 * MD_CAL_PER_BUCKET mean times between a particle's events, and the
 * overflow (scanned at every wrap, one cache miss per entry at large N)
 * holds the tail beyond: about exp(-MD_CAL_PER_BUCKET) of the particles
 * where the times are exponential (a third of them at 1). */
#define MD_CAL_PER_BUCKET 4

static inline void put(sqw_md *md, int32_t slot, md_slot s) {
  md->heap[slot] = s;
  md->ev[s.i].where = slot;
}

static void sift_up(sqw_md *md, int32_t slot, md_slot s) {
  while (slot > 0) {
    int32_t up = (slot - 1) / ARITY;
    if (!(md->heap[up].t > s.t)) break;
    put(md, slot, md->heap[up]);
    slot = up;
  }
  put(md, slot, s);
}

static void sift_down(sqw_md *md, int32_t slot, md_slot s) {
  int32_t n = md->nheap;
  for (;;) {
    int32_t c = ARITY * slot + 1, best = c;
    if (c >= n) break;
    int32_t end = c + ARITY < n ? c + ARITY : n;
    for (int32_t k = c + 1; k < end; k++)
      if (md->heap[k].t < md->heap[best].t) best = k;
    if (!(md->heap[best].t < s.t)) break;
    put(md, slot, md->heap[best]);
    slot = best;
  }
  put(md, slot, s);
}

static int heap_push(sqw_md *md, md_slot s, sqw_error *err) {
  if (md->nheap == md->heap_cap) {
    int32_t cap = md->heap_cap * 2;
    md_slot *h = realloc(md->heap, (size_t)cap * sizeof *h);
    if (!h)
      return sqwi_fail(err, SQW_ENOMEM, "out of memory for the event calendar "
                      "(%d events in one bucket)", (int)cap);
    md->bytes += (size_t)(cap - md->heap_cap) * sizeof *h;
    md->heap = h, md->heap_cap = cap;
  }
  sift_up(md, md->nheap++, s);
  return SQW_OK;
}

static void heap_remove(sqw_md *md, int32_t slot) {
  md_slot last = md->heap[--md->nheap];
  if (slot == md->nheap) return;
  if (slot > 0 && md->heap[(slot - 1) / ARITY].t > last.t)
    sift_up(md, slot, last);
  else
    sift_down(md, slot, last);
}

static inline int32_t *list_head(sqw_md *md, int32_t where) {
  return where == MD_CAL_OVF ? &md->cal_ovf : &md->ring[-2 - where];
}

static void list_push(sqw_md *md, int32_t i, int32_t where) {
  int32_t *h = list_head(md, where);
  md->ev[i].cprev = -1;
  md->ev[i].cnext = *h;
  if (*h >= 0) md->ev[*h].cprev = i;
  *h = i;
  md->ev[i].where = where;
  if (where != MD_CAL_OVF) md->ring_count++;
}

static void list_unlink(sqw_md *md, int32_t i) {
  int32_t where = md->ev[i].where, nx = md->ev[i].cnext, pv = md->ev[i].cprev;
  if (pv >= 0) md->ev[pv].cnext = nx; else *list_head(md, where) = nx;
  if (nx >= 0) md->ev[nx].cprev = pv;
  if (where != MD_CAL_OVF) md->ring_count--;
}

/* Files i by its event time. */
static int place(sqw_md *md, int32_t i, sqw_error *err) {
  double t = md_ev_time(&md->ev[i]), q = floor((t - md->cal_t0) * md->cal_inv_w);
  if (q <= md->cal_cur) return heap_push(md, (md_slot){.t = t, .i = i}, err);
  if (q < md->cal_cur + (double)md->nring) {
    list_push(md, i, -2 - (int32_t)((int64_t)q & (md->nring - 1)));
  } else {
    list_push(md, i, MD_CAL_OVF);
  }
  return SQW_OK;
}

static void unplace(sqw_md *md, int32_t i) {
  int32_t w = md->ev[i].where;
  if (w >= 0)
    heap_remove(md, w);
  else
    list_unlink(md, i);
}

/* Everything bucketed again from now with bucket width W, or (W <= 0)
 * the mean time between events estimated from the calendar: the mean
 * time to the next event per particle over N. */
static int rebuild(sqw_md *md, double W, sqw_error *err) {
  if (!(W > 0 && isfinite(W))) {
    double sum = 0;
    size_t nf = 0;
    for (size_t k = 0; k < md->n; k++) { /* in the API's order: md_renumber.c */
      double dt = md_ev_time(&md->ev[md->slot[k]]) - md->now;
      if (isfinite(dt)) sum += dt, nf++;
    }
    W = nf && sum > 0 ? MD_CAL_PER_BUCKET * sum / (double)nf / (double)md->n : 1;
    if (!(W > 0 && isfinite(W))) W = 1;
  }
  md->cal_w = W;
  md->cal_inv_w = 1 / W;
  md->cal_t0 = md->now;
  md->cal_cur = 0;
  md->cal_mark_t = md->now;
  md->cal_pops = 0;
  md->nheap = 0;
  md->ring_count = 0;
  md->cal_ovf = -1;
  for (int32_t s = 0; s < md->nring; s++) md->ring[s] = -1;
  for (size_t k = 0; k < md->n; k++) {
    int st = place(md, md->slot[k], err);
    if (st) return st;
  }
  return SQW_OK;
}

int md_heap_build(sqw_md *md, sqw_error *err) { return rebuild(md, 0, err); }

int md_heap_update(sqw_md *md, int32_t i, sqw_error *err) {
  unplace(md, i);
  return place(md, i, err);
}

/* Overflow events that now fall inside the ring move in. */
static int pull_overflow(sqw_md *md, sqw_error *err) {
  int32_t k = md->cal_ovf;
  while (k >= 0) {
    int32_t next = md->ev[k].cnext;
    double q = floor((md_ev_time(&md->ev[k]) - md->cal_t0) * md->cal_inv_w);
    if (q < md->cal_cur + (double)md->nring) {
      list_unlink(md, k);
      int st = place(md, k, err);
      if (st) return st;
    }
    k = next;
  }
  return SQW_OK;
}

/* The ring wrapped: when it saw far more or far fewer events than
 * buckets, W becomes the measured mean time between events (rebuild);
 * else the overflow is pulled in. */
static int wrapped(sqw_md *md, sqw_error *err) {
  uint64_t pops = md->cal_pops, nb = (uint64_t)md->nring * MD_CAL_PER_BUCKET;
  if ((pops > 4 * nb || 4 * pops < nb) && pops > 0 && md->now > md->cal_mark_t)
    return rebuild(md, MD_CAL_PER_BUCKET * (md->now - md->cal_mark_t) / (double)pops, err);
  md->cal_pops = 0;
  md->cal_mark_t = md->now;
  return pull_overflow(md, err);
}

int md_cal_top(sqw_md *md, md_slot *top, sqw_error *err) {
  int st;
  while (md->nheap == 0) {
    if (md->ring_count == 0) {
      /* only overflow left: none at all, or rebucket around them */
      int32_t k = md->cal_ovf;
      double tmin = INFINITY;
      for (; k >= 0; k = md->ev[k].cnext) tmin = fmin(tmin, md_ev_time(&md->ev[k]));
      if (!(tmin < INFINITY)) {
        *top = (md_slot){.t = INFINITY, .i = -1};
        return SQW_OK;
      }
      if ((st = rebuild(md, 0, err))) return st;
      if (md->nheap == 0 && md->ring_count == 0) {
        /* every event beyond the ring (e.g. one far event): start there */
        md->cal_t0 = tmin;
        if ((st = pull_overflow(md, err))) return st;
      }
      continue;
    }
    md->cal_cur += 1;
    if (((int64_t)md->cal_cur & (md->nring - 1)) == 0 && (st = wrapped(md, err))) return st;
    /* the current bucket's list into the heap (a rebuild may have reset
     * cur: its bucket is then empty) */
    int32_t s = (int32_t)((int64_t)md->cal_cur & (md->nring - 1));
    int32_t k = md->ring[s];
    md->ring[s] = -1;
    while (k >= 0) {
      int32_t next = md->ev[k].cnext;
      /* its hot record (md_part) is read when it is popped, a few events
       * from now: fetched here, it is in cache then (at N = 702464 this
       * is 1.02x the pair event rate, docs/performance.md "Fourth pass") */
      __builtin_prefetch(&md->part[k]);
      md->ring_count--;
      if ((st = heap_push(md, (md_slot){.t = md_ev_time(&md->ev[k]), .i = k}, err))) return st;
      k = next;
    }
  }
  md->cal_pops++;
  *top = md->heap[0];
  return SQW_OK;
}
