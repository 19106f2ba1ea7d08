/* md_calendar.c - the event calendar: an indexed binary min-heap holding
 * every particle once, keyed by the time of its next event (ev[i].t).
 * hpos[i] is i's slot, so a rescheduled particle moves in O(log N). */
#include "md_internal.h"

static inline double key(const sqw_md *md, int32_t slot) {
  return md->ev[md->heap[slot]].t;
}

static inline void put(sqw_md *md, int32_t slot, int32_t i) {
  md->heap[slot] = i;
  md->hpos[i] = slot;
}

static void sift_up(sqw_md *md, int32_t slot) {
  int32_t i = md->heap[slot];
  double t = md->ev[i].t;
  while (slot > 0) {
    int32_t up = (slot - 1) / 2;
    if (!(key(md, up) > t)) break;
    put(md, slot, md->heap[up]);
    slot = up;
  }
  put(md, slot, i);
}

static void sift_down(sqw_md *md, int32_t slot) {
  int32_t n = (int32_t)md->n, i = md->heap[slot];
  double t = md->ev[i].t;
  for (;;) {
    int32_t c = 2 * slot + 1;
    if (c >= n) break;
    if (c + 1 < n && key(md, c + 1) < key(md, c)) c++;
    if (!(key(md, c) < t)) break;
    put(md, slot, md->heap[c]);
    slot = c;
  }
  put(md, slot, i);
}

void md_heap_build(sqw_md *md) {
  for (int32_t i = 0; i < (int32_t)md->n; i++) put(md, i, i);
  for (int32_t s = (int32_t)md->n / 2 - 1; s >= 0; s--) sift_down(md, s);
}

void md_heap_update(sqw_md *md, int32_t i) {
  int32_t slot = md->hpos[i];
  if (slot > 0 && key(md, (slot - 1) / 2) > md->ev[i].t)
    sift_up(md, slot);
  else
    sift_down(md, slot);
}
