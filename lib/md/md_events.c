/* SPDX-License-Identifier: GPL-3.0-or-later */
/* md_events.c - pair-event prediction and execution (docs/simulation.md
 * sections 2 and 4); the loop that calls them is md_run.c.  m = 1, so the reduced mass is 1/2 and the
 * normal relative kinetic energy is vn^2/4: an energy change dE of the
 * pair changes vn^2 by 4 dE. */
#include <math.h>

#include "md_bc.h"

/* Overlap beyond this (|r| < 1 - tolerance) is an error, not round-off. */
#define MD_OVERLAP_TOL 1e-6

void md_pair_sep(const sqw_md *md, int32_t i, int32_t k, double r[3],
                 double v[3]) {
  const md_part *a = &md->part[i], *b = &md->part[k];
  double ta = md->now - a->t, tb = md->now - b->t;
  for (int d = 0; d < 3; d++) {
    r[d] = (a->r[d] + a->v[d] * ta) - (b->r[d] + b->v[d] * tb);
    v[d] = a->v[d] - b->v[d];
  }
  md_bc_min_image(md, r, v);
}

/* The captured set: each particle lists its partners inside the well. */
int md_is_captured(const sqw_md *md, int32_t i, int32_t k) {
  const int32_t *c = md->cap + (size_t)i * md->maxcap;
  for (int j = 0; j < md->ncap[i]; j++)
    if (c[j] == k) return 1;
  return 0;
}

static int cap_add1(sqw_md *md, int32_t i, int32_t k) {
  if (md->ncap[i] >= md->maxcap) return 0;
  md->cap[(size_t)i * md->maxcap + md->ncap[i]++] = k;
  return 1;
}

static void cap_del1(sqw_md *md, int32_t i, int32_t k) {
  int32_t *c = md->cap + (size_t)i * md->maxcap;
  for (int j = 0; j < md->ncap[i]; j++)
    if (c[j] == k) {
      c[j] = c[--md->ncap[i]];
      return;
    }
}

int md_capture(sqw_md *md, int32_t i, int32_t k, sqw_error *err) {
  if (!cap_add1(md, i, k) || !cap_add1(md, k, i))
    return sqwi_fail(err, SQW_ENOCONV,
                    "more than %d particles inside the well of particle %d "
                    "(overlapping particles?)", md->maxcap, (int)md->id[i]);
  md->inside++;
  return SQW_OK;
}

static void release(sqw_md *md, int32_t i, int32_t k) {
  cap_del1(md, i, k);
  cap_del1(md, k, i);
  md->inside--;
}

/* Time until the pair's next event from now, and its kind (Bannerman et
 * al. 2014): the approaching root as c / (-b + sqrt(disc)) (no
 * cancellation), clamped to 0 when round-off already put the pair past
 * the surface; a well exit always the larger root.  INFINITY: none. */
typedef struct pair_ctx {
  double t;        /* the earliest pair event so far, its partner, kind */
  int32_t partner;
  uint32_t pcoll;
  int kind;
  int overlap;
  int32_t who;
  double r2;
} pair_ctx;

static int predict_pair(sqw_md *md, int32_t i, int32_t k, void *vctx) {
  pair_ctx *cx = vctx;
  double r[3], v[3];
  md_pair_sep(md, i, k, r, v);
  double r2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
  double b = r[0] * v[0] + r[1] * v[1] + r[2] * v[2];
  double v2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
  double dt = INFINITY;
  int kind = MD_NONE;
  if (r2 < (1 - MD_OVERLAP_TOL) * (1 - MD_OVERLAP_TOL)) {
    cx->overlap = 1, cx->who = k, cx->r2 = r2;
    return 1;
  }
  if (md->p.eps > 0 && md_is_captured(md, i, k)) {
    double disc;
    if (b < 0 && (disc = b * b - v2 * (r2 - 1)) > 0) {
      dt = (r2 - 1) / (-b + sqrt(disc));
      kind = MD_CORE;
    } else if (v2 > 0) {
      double s = sqrt(fmax(b * b - v2 * (r2 - md->lambda2), 0));
      /* b <= 0: inward or tangent, the larger root (never 0/0 at b = 0) */
      dt = b <= 0 ? (s - b) / v2 : (md->lambda2 - r2) / (b + s);
      kind = MD_EXIT;
    }
  } else if (b < 0) {
    double R2 = md->range2, disc = b * b - v2 * (r2 - R2);
    if (disc > 0) {
      dt = (r2 - R2) / (-b + sqrt(disc));
      kind = md->p.eps > 0 ? MD_ENTRY : MD_CORE;
    }
  }
  if (dt < 0) dt = 0;
  double t = md->now + dt;
  if (t < cx->t || isnan(dt)) {
    cx->t = isnan(dt) ? NAN : t;
    cx->kind = kind;
    cx->partner = k;
    cx->pcoll = md->ev[k].coll;
    if (isnan(dt)) return 1;
  }
  return 0;
}

/* Stores the search's result in ev[i] (the crossing is there already)
 * and reschedules i. */
static int finish(sqw_md *md, int32_t i, const pair_ctx *cx, sqw_error *err) {
  if (cx->overlap)
    return sqwi_fail(err, SQW_ENOCONV,
                    "particles %d and %d overlap at t = %.17g (|r| = %.17g)",
                    (int)md->id[i], (int)md->id[cx->who], md->now, sqrt(cx->r2));
  md_event *e = &md->ev[i];
  if (isnan(cx->t) || isnan(e->tx))
    return sqwi_fail(err, SQW_ENOCONV,
                    "non-finite event time for particle %d at t = %.17g",
                    (int)md->id[i], md->now);
  e->tp = cx->t;
  e->partner = cx->partner;
  e->pcoll = cx->pcoll;
  md->ev[i].pkind = (uint8_t)cx->kind;
  if (md->heap_ready) return md_heap_update(md, i, err);
  return SQW_OK;
}

int md_predict(sqw_md *md, int32_t i, sqw_error *err) {
  pair_ctx cx = {.t = INFINITY, .partner = -1, .kind = MD_NONE};
  md_next_crossing(md, i);
  md_for_neighbours(md, i, predict_pair, &cx);
  return finish(md, i, &cx, err);
}

/* Exact because every pair of the old neighbourhood was searched by one
 * side since its last velocity change, and the side that searched keeps
 * the earliest it found (tp), or finds it stale and searches everything
 * when that time comes: no pair event is ever later than the calendar. */
int md_predict_layer(sqw_md *md, int32_t i, int d, int step, sqw_error *err) {
  const md_event *e = &md->ev[i];
  if (e->partner >= 0 && md->ev[e->partner].coll != e->pcoll) return md_predict(md, i, err);
  pair_ctx cx = {.t = e->tp, .partner = e->partner, .pcoll = e->pcoll,
                 .kind = md->ev[i].pkind};
  md_next_crossing(md, i);
  md_for_layer(md, i, d, step, predict_pair, &cx);
  return finish(md, i, &cx, err);
}

/* Inelastic collapse guard: infinitely many core hits in a finite time.
 * Hits of one particle are counted in windows of collapse_time mean
 * core-hit times 1/omega_E at the temperature of the moment (Enskog,
 * omega_E = 4 sqrt(pi) n chi sqrt(T)), so a hot or dense gas is judged by
 * its own collision rate, not by the clock.  An elastic gas cannot
 * collapse: the guard is off at e = 1. */
static int collapse_guard(sqw_md *md, int32_t i, sqw_error *err) {
  md_guard *p = &md->guard[i];
  double T = (md->S[0] + md->S[1] + md->S[2]) / (3 * (double)md->n);
  double window = md->p.collapse_time / (md->omega1 * sqrt(T > 0 ? T : 0));
  if (!(md->now - p->hit_t0 <= window)) p->hit_t0 = md->now, p->hits = 0;
  if (++p->hits > md->p.collapse_hits)
    return sqwi_fail(err, SQW_ENOCONV,
                    "inelastic collapse: particle %d had more than %g core "
                    "hits within %g mean collision times (t = %.17g)", (int)md->id[i],
                    md->p.collapse_hits, md->p.collapse_time, md->now);
  return SQW_OK;
}

/* Prediction and execution decide "approaching" on the same number,
 * b = r.v from md_pair_sep at the clock: a core hit or entry acts iff
 * b < 0 and an exit iff b > 0, exactly the signs under which predict_pair
 * returned that kind.  An event whose sign test fails (a graze after
 * round-off) changes nothing, counts as stale and is predicted again from
 * the same b, which then predicts something else: never the same dt = 0
 * entry again and again. */
int md_pair_event(sqw_md *md, int32_t i, int32_t k, int kind,
                      sqw_error *err) {
  md_to_now(md, i);
  md_to_now(md, k);
  double r[3], v[3];
  md_pair_sep(md, i, k, r, v);
  double rn = sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
  double b = r[0] * v[0] + r[1] * v[1] + r[2] * v[2];
  double n[3] = {r[0] / rn, r[1] / rn, r[2] / rn}, vn = b / rn;
  double dvn = 0, eps = md->p.eps, e = md->p.e;
  int st = SQW_OK;
  md_outcome ev = MD_OUT_GRAZE;
  switch (kind) {
  case MD_CORE:
    if (b < 0) {
      dvn = -(1 + e) * vn;
      md->dissipated += (1 - e * e) * vn * vn / 4;
      ev = MD_OUT_CORE;
      if (e < 1 && ((st = collapse_guard(md, i, err)) || (st = collapse_guard(md, k, err))))
        return st;
    }
    break;
  case MD_ENTRY:
    if (b < 0) { /* vn' = -sqrt(vn^2 + 4 eps); vn' - vn = 4 eps/(vn' + vn) */
      dvn = 4 * eps / (-sqrt(vn * vn + 4 * eps) + vn);
      ev = MD_OUT_ENTRY;
      if ((st = md_capture(md, i, k, err))) return st;
    }
    break;
  default: /* exit */
    if (b > 0 && vn * vn > 4 * eps) { /* escape: vn' = +sqrt(vn^2 - 4 eps) */
      dvn = -4 * eps / (sqrt(vn * vn - 4 * eps) + vn);
      release(md, i, k);
      ev = MD_OUT_ESCAPE;
    } else if (b > 0) {
      dvn = -2 * vn; /* bounce off the edge */
      ev = MD_OUT_BOUNCE;
    }
  }
  md_count(md, ev);
  if (ev != MD_OUT_GRAZE) {
    md_obs_S(md, i, -1);
    md_obs_S(md, k, -1);
    double dp[3];
    for (int d = 0; d < 3; d++) {
      dp[d] = 0.5 * dvn * n[d];
      md->part[i].v[d] += dp[d];
      md->part[k].v[d] -= dp[d];
    }
    /* collisional virial sum dp_1 r_12: xx yy zz xy xz yz */
    md->W[0] += dp[0] * r[0], md->W[1] += dp[1] * r[1], md->W[2] += dp[2] * r[2];
    md->W[3] += dp[0] * r[1], md->W[4] += dp[0] * r[2], md->W[5] += dp[1] * r[2];
    md_obs_S(md, i, +1);
    md_obs_S(md, k, +1);
    /* velocities changed: predictions made with the old ones are stale */
    md->ev[i].coll++;
    md->ev[k].coll++;
  }
  if ((st = md_predict(md, i, err))) return st;
  return md_predict(md, k, err);
}
