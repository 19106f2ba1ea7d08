/* SPDX-License-Identifier: GPL-3.0-or-later */
/* md_run.c - the event loop: take the earliest event from the calendar,
 * bring the observables' integrals to its time, execute it (md_events.c,
 * md_cells.c) and predict again.  It sits above events, cells, calendar and
 * observables, and nothing below calls it back. */
#include <math.h>

#include "md_bc.h"

int md_advance(sqw_md *md, double t_end, uint64_t max_events, int *hooked, sqw_error *err) {
  int st = SQW_OK;
  for (uint64_t done = 0; done < max_events; done++) {
    md_slot top;
    if ((st = md_cal_top(md, &top, err))) return st;
    int32_t i = top.i;
    double t = top.t;
    if (!(t <= t_end)) {
      md_obs_flight(md, t_end);
      md->now = t_end;
      md->le_offset = md_bc_offset(md, t_end);
      return SQW_OK;
    }
    if (isinf(t)) return SQW_OK; /* nothing moves: no event ever */
    md_obs_flight(md, t);
    md->now = t;
    md->le_offset = md_bc_offset(md, t);
    const md_event *e = &md->ev[i];
    if (e->tp <= e->tx) {
      if (md->ev[e->partner].coll != e->pcoll) {
        md_count(md, MD_OUT_OUTDATED);
        st = md_predict(md, i, err);
      } else {
        st = md_pair_event(md, i, e->partner, e->pkind, err);
      }
    } else if (e->xkind >> 3 == MD_WALL) {
      st = md_wall_event(md, i, err);
    } else {
      int what = e->xkind & 7, image = e->xkind >> 3 == MD_IMAGE;
      md_to_now(md, i);
      md_count(md, image ? MD_OUT_IMAGE : MD_OUT_CELL);
      if (md_do_crossing(md, i, what, image))
        st = md_predict_layer(md, i, what >> 1, (what & 1) ? 1 : -1, err);
      else
        st = md_predict(md, i, err);
    }
    if (st) return st;
    if (md->renumber_every && --md->renumber_left == 0) {
      md_renumber(md);
      md->renumber_left = md->renumber_every;
    }
    if (--md->progress_left == 0) {
      md->progress_left = SQW_MD_PROGRESS_EVENTS;
      int h = md->progress ? md->progress(md->progress_ctx, md) : 0;
      if (h) {
        *hooked = 1;
        return sqwi_fail(err, h, "stopped by the progress hook at t = %.17g", md->now);
      }
    }
  }
  if (isinf(t_end)) return SQW_OK;
  md_slot top;
  if ((st = md_cal_top(md, &top, err))) return st;
  if (!(top.t <= t_end)) { /* the budget ended just there */
    md_obs_flight(md, t_end);
    md->now = t_end;
    md->le_offset = md_bc_offset(md, t_end);
    return SQW_OK;
  }
  return sqwi_fail(err, SQW_ERANGE,
                  "event budget of %llu events ran out at t = %.17g before "
                  "t_end = %.17g", (unsigned long long)max_events, md->now, t_end);
}

SQW_API int sqw_md_advance(sqw_md *md, double t_end, uint64_t max_events,
                           sqw_error *err) {
  int st;
  if ((st = sqwi_check_ptr(err, "md", md))) return st;
  if (isnan(t_end) || t_end < md->now)
    return sqwi_fail_param(err, SQW_EINVAL, "t_end", -1, (double)(t_end),
                    "t_end = %.17g is out of range: need t_end >= the clock "
                    "t = %.17g", t_end, md->now);
  int hooked = 0;
  st = md_advance(md, t_end, max_events, &hooked, err);
  /* the running sums drift by round-off over many events: restart them,
   * except where the hook stopped the call: its continuation is then one
   * uninterrupted call's, sums and windows too, to the bit */
  if (!hooked) md_obs_recompute_S(md);
  return st;
}

SQW_API int sqw_md_progress_set(sqw_md *md, sqw_md_progress_fn fn, void *ctx, sqw_error *err) {
  int st;
  if ((st = sqwi_check_ptr(err, "md", md))) return st;
  md->progress = fn;
  md->progress_ctx = ctx;
  return SQW_OK;
}
