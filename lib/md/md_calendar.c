/* SPDX-License-Identifier: GPL-3.0-or-later */
/* md_calendar.c - the event calendar: an indexed 4-ary min-heap holding
 * every particle once, keyed by the time of its next event.  The keys are
 * stored in the heap itself (not looked up in ev[]) and the four children
 * of a node share a cache line, so a sift costs about one cache miss per
 * level, and there are log4 N levels (perf at N = 87808: the binary heap
 * with keys looked up in ev[] took 22 % of the run time).
 * hpos[i] is i's slot, so a rescheduled particle moves in O(log N). */
#include "md_internal.h"

#define ARITY 4

static inline void put(sqw_md *md, int32_t slot, md_slot s) {
  md->heap[slot] = s;
  md->hpos[s.i] = slot;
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
  int32_t n = (int32_t)md->n;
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

void md_heap_build(sqw_md *md) {
  for (int32_t i = 0; i < (int32_t)md->n; i++)
    put(md, i, (md_slot){md_ev_time(&md->ev[i]), i});
  for (int32_t s = ((int32_t)md->n - 2) / ARITY; s >= 0; s--)
    sift_down(md, s, md->heap[s]);
}

void md_heap_update(sqw_md *md, int32_t i) {
  int32_t slot = md->hpos[i];
  md_slot s = {md_ev_time(&md->ev[i]), i};
  if (slot > 0 && md->heap[(slot - 1) / ARITY].t > s.t)
    sift_up(md, slot, s);
  else
    sift_down(md, slot, s);
}
