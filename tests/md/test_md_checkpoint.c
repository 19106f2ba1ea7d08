/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test_md_checkpoint.c - checkpoint and restart (docs/md.md "Checkpoint
 * and restart"): a restored simulation continues bitwise like the one
 * that never stopped (state, counters, sums, window; Lees-Edwards, walls
 * and periodic; hard spheres and the square well), a restarted sampled
 * run gives the uninterrupted run's series and summary, and every bad
 * file (foreign, truncated, corrupt, longer, another format or library
 * version or layout) is refused naming it; a failed write leaves the old
 * checkpoint whole and no temporary file behind. */
#include <dirent.h>
#include <errno.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "harness.h"
#include "md/md_internal.h"

#define BUDGET 50000000u

static char dir[64];

static void path_in(char *buf, size_t n, const char *name) {
  snprintf(buf, n, "%s/%s", dir, name);
}

static unsigned char *slurp(const char *path, size_t *n) {
  FILE *fp = fopen(path, "rb");
  if (!fp) return NULL;
  fseek(fp, 0, SEEK_END);
  long len = ftell(fp);
  fseek(fp, 0, SEEK_SET);
  unsigned char *b = malloc(len > 0 ? (size_t)len : 1);
  if (b && fread(b, 1, (size_t)len, fp) != (size_t)len) free(b), b = NULL;
  fclose(fp);
  *n = (size_t)len;
  return b;
}

static void spit(const char *path, const void *b, size_t n) {
  FILE *fp = fopen(path, "wb");
  if (!fp) return;
  fwrite(b, 1, n, fp);
  fclose(fp);
}

/* Everything observable of a simulation, for a bitwise comparison. */
typedef struct snap {
  double *x;
  sqw_md_info info;
  sqw_md_energy E;
  sqw_md_window w;
} snap;

static void take(const sqw_md *md, snap *s) {
  sqw_md_info_get(md, &s->info, NULL);
  s->x = malloc(6 * s->info.n * sizeof *s->x);
  sqw_md_state_get(md, s->x, s->x + 3 * s->info.n, NULL);
  memset(&s->E, 0, sizeof s->E);
  memset(&s->w, 0, sizeof s->w);
  sqw_md_energy_get(md, &s->E, NULL);
  sqw_md_window_get(md, &s->w, NULL);
}

static int same(const snap *a, const snap *b) {
  return a->info.n == b->info.n && memcmp(&a->info, &b->info, sizeof a->info) == 0 &&
         memcmp(a->x, b->x, 6 * a->info.n * sizeof *a->x) == 0 &&
         memcmp(&a->E, &b->E, sizeof a->E) == 0 && memcmp(&a->w, &b->w, sizeof a->w) == 0;
}

/* 0 - t1, checkpoint, t1 - t2 against a restore continued to t2 and a run
 * that never wrote a checkpoint. */
static void bitwise_case(const char *what, sqw_md_params p, double t1, double t2,
                         uint64_t renumber) {
  char ck[128];
  path_in(ck, sizeof ck, "engine.ck");
  sqw_md *a = NULL, *b = NULL, *c = NULL;
  sqw_error err = {0};
  CHECK_OK(sqw_md_new(&p, &a, &err));
  CHECK_OK(sqw_md_new(&p, &c, &err));
  if (!a || !c) return;
  if (renumber) /* renumbered every few events (md_renumber.c), a and c alike */
    a->renumber_every = a->renumber_left = c->renumber_every = c->renumber_left = renumber;
  CHECK_OK(sqw_md_advance(a, t1, BUDGET, &err));
  sqw_md_window_reset(a); /* a window that straddles the checkpoint */
  CHECK_OK(sqw_md_advance(a, t1 + 0.5 * (t2 - t1) * 0.1, BUDGET, &err));
  int st = sqw_md_checkpoint_write(a, NULL, NULL, 0, ck, &err);
  CHECK(st == SQW_OK, "%s: write: %s", what, err.message);
  st = sqw_md_checkpoint_read(ck, &b, &err);
  CHECK(st == SQW_OK, "%s: read: %s", what, err.message);
  if (!b) goto out;
  snap s0a, s0b;
  take(a, &s0a), take(b, &s0b);
  uint64_t s0b_renumbers = b->renumbers;
  CHECK(same(&s0a, &s0b), "%s: the restored state differs at the checkpoint", what);
  CHECK_OK(sqw_md_advance(a, t2, BUDGET, &err));
  CHECK_OK(sqw_md_advance(b, t2, BUDGET, &err));
  sqw_md_advance(c, t1, BUDGET, NULL);
  sqw_md_window_reset(c);
  sqw_md_advance(c, t1 + 0.5 * (t2 - t1) * 0.1, BUDGET, NULL);
  sqw_md_advance(c, t2, BUDGET, NULL);
  snap sa, sb, sc;
  take(a, &sa), take(b, &sb), take(c, &sc);
  uint64_t ev = 0;
  for (int k = 0; k < SQW_MD_EV_STALE; k++) ev += sb.info.events[k];
  /* the run must have done something after the checkpoint */
  CHECK(ev > s0b.info.events[0] + 1000, "%s: too few events (%llu)", what,
        (unsigned long long)ev);
  CHECK(same(&sa, &sb), "%s: the restored run differs from the uninterrupted one at t = %g",
        what, t2);
  if (renumber) /* the restored run went on renumbering, from the same count */
    CHECK(b->renumbers > s0b_renumbers && b->renumbers == a->renumbers &&
              b->renumber_left == a->renumber_left,
          "%s: renumberings %llu after the restart (%llu before), want %llu", what,
          (unsigned long long)b->renumbers, (unsigned long long)s0b_renumbers,
          (unsigned long long)a->renumbers);
  CHECK(memcmp(sa.x, sc.x, 6 * sa.info.n * sizeof *sa.x) == 0 &&
            memcmp(sa.info.events, sc.info.events, sizeof sa.info.events) == 0,
        "%s: writing a checkpoint changed the run", what);
  /* and the conservation law holds across the restart: K + U - (K0 + U0)
   * = -work - dissipated + wall_work (the restored K0 + U0 and sums) */
  double lhs = sb.E.K + sb.E.U, rhs = -sb.E.work - sb.E.dissipated + sb.E.wall_work;
  sqw_md_energy e0 = {0};
  sqw_md *f = NULL;
  sqw_md_new(&p, &f, NULL);
  if (f) sqw_md_energy_get(f, &e0, NULL);
  sqw_md_free(f);
  double K0U0 = e0.K + e0.U;
  CHECK(fabs(lhs - K0U0 - rhs) <= 1e-9 * (fabs(K0U0) + fabs(lhs) + 1),
        "%s: energy balance after the restart: %.17g vs %.17g", what, lhs - K0U0, rhs);
  free(sa.x), free(sb.x), free(sc.x);
  free(s0a.x), free(s0b.x);
out:
  sqw_md_free(a), sqw_md_free(b), sqw_md_free(c);
  unlink(ck);
}

static void bitwise(void) {
  sqw_md_params p;
  sqw_md_params_default(&p);
  p.cells = 4, p.phi = 0.05, p.T0 = 1, p.gammadot = 0.5;
  bitwise_case("lees-edwards, square well", p, 5, 12, 0);
  bitwise_case("lees-edwards, square well, renumbered every 37 events", p, 5, 12, 37);
  p.eps = 0;
  bitwise_case("lees-edwards, hard spheres", p, 5, 12, 0);
  p.boundary = SQW_MD_WALLS;
  bitwise_case("walls, hard spheres", p, 5, 12, 0);
  p.eps = 1;
  bitwise_case("walls, square well", p, 5, 12, 0);
  p.boundary = SQW_MD_PERIODIC, p.gammadot = 0, p.e = 1;
  bitwise_case("periodic, square well, elastic", p, 5, 12, 0);
  p.eps = 0, p.e = 0.9;
  bitwise_case("periodic, hard spheres", p, 5, 12, 0);
}

/* The sampled run: sqw_md_run over 0-40 against 0-20 with a checkpoint
 * and sqw_md_run_from to 40; every sample and the summary bitwise. */
typedef struct rec { sqw_md_sample s[64]; size_t n, first; } rec;

static int record(void *ctx, const sqw_md *md, const sqw_md_sample *s, size_t k) {
  (void)md;
  rec *r = ctx;
  if (r->n == 0) r->first = k;
  if (k < 64) r->s[k] = *s;
  r->n++;
  return 0;
}

static void sampled(void) {
  char ck[128];
  path_in(ck, sizeof ck, "run.ck");
  sqw_md_params p;
  sqw_md_params_default(&p);
  p.cells = 4, p.phi = 0.05, p.gammadot = 0.5; /* T0 the Bagnold one */
  sqw_md_run_opts o;
  sqw_md_run_opts_default(&o);
  o.time = 40, o.sample = 1;
  rec full = {0}, part = {0}, rest = {0};
  sqw_md_result rf, rp, rr;
  sqw_error err = {0};
  CHECK_OK(sqw_md_run(&p, &o, record, &full, &rf, &err));
  sqw_md_run_opts h = o;
  h.time = 20;
  /* more than SQW_MD_MAX_CHECKPOINTS on the way: refused before running */
  rec none = {0};
  int st = sqw_md_run_from(NULL, &p, &h, ck, 20.0 / SQW_MD_MAX_CHECKPOINTS / 2, record, &none,
                           &rp, &err);
  CHECK(st == SQW_EINVAL && strcmp(err.param, "every") == 0 && none.n == 0 &&
            err.lo == 20.0 / SQW_MD_MAX_CHECKPOINTS,
        "too many checkpoints: status %d, %s", st, err.message);
  st = sqw_md_run_from(NULL, &p, &h, ck, 7, record, &part, &rp, &err);
  CHECK(st == SQW_OK, "run to 20 with checkpoints: %s", err.message);
  sqw_md *md = NULL;
  st = sqw_md_checkpoint_read(ck, &md, &err);
  CHECK(st == SQW_OK, "read: %s", err.message);
  if (!md) return;
  sqw_md_run_opts co;
  const sqw_md_sample *cs = NULL;
  size_t ns = 0;
  CHECK_OK(sqw_md_checkpoint_series_get(md, &co, &cs, &ns, &err));
  CHECK(ns == 20 && co.time == 20 && co.sample == 1 && isnan(co.discard) && co.clusters == 1,
        "the checkpoint's run: %zu samples, time %g", ns, co.time);
  CHECK(ns == 20 && memcmp(cs, full.s, 20 * sizeof *cs) == 0,
        "the checkpoint's series is not the first 20 samples");
  /* contradicting the checkpoint: refused, naming the field */
  sqw_md_params q = p;
  q.seed = 2;
  st = sqw_md_run_from(md, &q, &o, NULL, 0, NULL, NULL, &rr, &err);
  CHECK(st == SQW_EINVAL && strcmp(err.param, "seed") == 0, "a different seed: %d %s", st,
        err.message);
  q = p, q.cells = 3;
  st = sqw_md_run_from(md, &q, &o, NULL, 0, NULL, NULL, &rr, &err);
  CHECK(st == SQW_EINVAL && strcmp(err.param, "cells") == 0, "different cells: %s", err.message);
  sqw_md_run_opts oo = o;
  oo.sample = 2;
  st = sqw_md_run_from(md, &p, &oo, NULL, 0, NULL, NULL, &rr, &err);
  CHECK(st == SQW_EINVAL && strcmp(err.param, "sample") == 0, "a different sample: %s",
        err.message);
  oo = o, oo.time = 10;
  st = sqw_md_run_from(md, &p, &oo, NULL, 0, NULL, NULL, &rr, &err);
  CHECK(st == SQW_EINVAL && strcmp(err.param, "time") == 0, "a time before the clock: %s",
        err.message);
  st = sqw_md_run_from(md, &p, &o, NULL, -1, NULL, NULL, &rr, &err);
  CHECK(st == SQW_EINVAL && strcmp(err.param, "every") == 0, "every < 0: %s", err.message);
  /* the refusals did not move it: the continuation */
  st = sqw_md_run_from(md, &p, &o, NULL, 0, record, &rest, &rr, &err);
  CHECK(st == SQW_OK, "run from the checkpoint to 40: %s", err.message);
  CHECK(rest.n == 20 && rest.first == 20, "the callback saw %zu samples from %zu", rest.n,
        rest.first);
  CHECK(memcmp(rest.s + 20, full.s + 20, 20 * sizeof *rest.s) == 0,
        "the restarted samples differ from the uninterrupted run's");
  CHECK(memcmp(&rr.summary, &rf.summary, sizeof rr.summary) == 0,
        "the restarted summary differs from the uninterrupted run's");
  CHECK(memcmp(&rr.info, &rf.info, sizeof rr.info) == 0, "the final info differs");
  /* continued once, its clock is past the run it carries: a second
   * continuation says so (it said "not on this run's sample grid" of a
   * time on the grid, with the stale count of samples) */
  st = sqw_md_run_from(md, &p, &o, NULL, 0, NULL, NULL, &rr, &err);
  CHECK(st == SQW_EINVAL && strcmp(err.param, "md") == 0 &&
            strstr(err.message, "advanced since its checkpoint (clock t = 40; the run it "
                                "carries has 20 samples, to t = 20)"),
        "a second continuation: %d %s", st, err.message);
  sqw_md_free(md);
  /* a simulation that carries no run cannot continue one */
  sqw_md *fresh = NULL;
  sqw_md_new(&p, &fresh, NULL);
  if (fresh) {
    CHECK_OK(sqw_md_checkpoint_series_get(fresh, &co, &cs, &ns, &err));
    CHECK(ns == 0 && co.time == 0 && isnan(co.discard) && cs == NULL,
          "a new simulation carries no run");
    CHECK_OK(sqw_md_checkpoint_write(fresh, NULL, NULL, 0, ck, &err));
    sqw_md_free(fresh);
    fresh = NULL;
    CHECK_OK(sqw_md_checkpoint_read(ck, &fresh, &err));
    /* at t = 0 it starts the run: sqw_md_run's, bitwise */
    rec again = {0};
    st = fresh ? sqw_md_run_from(fresh, &p, &o, NULL, 0, record, &again, &rr, &err) : -1;
    CHECK(st == SQW_OK && again.n == 40 && again.first == 0 &&
              memcmp(again.s, full.s, 40 * sizeof *again.s) == 0 &&
              memcmp(&rr.summary, &rf.summary, sizeof rr.summary) == 0 &&
              memcmp(&rr.info, &rf.info, sizeof rr.info) == 0,
          "a run from a fresh simulation's checkpoint is not sqw_md_run's: %d %s", st,
          err.message);
    sqw_md_free(fresh);
  }
  /* p against a fresh simulation: named, and "the simulation's" */
  fresh = NULL;
  sqw_md_new(&p, &fresh, NULL);
  if (fresh) {
    sqw_md_params q = p;
    q.e = 0.9;
    st = sqw_md_run_from(fresh, &q, &o, NULL, 0, NULL, NULL, &rr, &err);
    CHECK(st == SQW_EINVAL && strcmp(err.param, "e") == 0 &&
              strstr(err.message, "the simulation's e"),
          "a fresh simulation of other parameters: %d %s", st, err.message);
    sqw_md_free(fresh);
  }
  /* a simulation advanced since sqw_md_new, carrying no run, is refused */
  fresh = NULL;
  sqw_md_new(&p, &fresh, NULL);
  if (fresh) {
    CHECK_OK(sqw_md_advance(fresh, 0.5, BUDGET, &err));
    st = sqw_md_run_from(fresh, &p, &o, NULL, 0, NULL, NULL, &rr, &err);
    CHECK(st == SQW_EINVAL && strstr(err.message, "no run") && strstr(err.message, "t = 0.5"),
          "an advanced simulation without a run: %d %s", st, err.message);
    sqw_md_free(fresh);
  }
  unlink(ck);
}

/* The progress hook (sqw_md_progress_set): called after every
 * SQW_MD_PROGRESS_EVENTS events of a call, between events; a nonzero
 * return stops the call there with that status and the simulation goes
 * on bitwise as if it had not stopped; a hook changes nothing else. */
typedef struct hook_ctx {
  int calls, stop_at, status;
  double t[64];
} hook_ctx;

static int hook(void *ctx, const sqw_md *md) {
  hook_ctx *h = ctx;
  sqw_md_info f;
  sqw_md_info_get(md, &f, NULL);
  if (h->calls < 64) h->t[h->calls] = f.t;
  return ++h->calls == h->stop_at ? h->status : 0;
}

static uint64_t events_of(const sqw_md *md) {
  sqw_md_info f;
  sqw_md_info_get(md, &f, NULL);
  uint64_t n = 0;
  for (int k = 0; k < SQW_MD_EV_KINDS; k++) n += f.events[k];
  return n;
}

static void progress_hook(void) {
  sqw_md_params p;
  sqw_md_params_default(&p);
  p.cells = 4, p.phi = 0.05, p.gammadot = 0.5;
  sqw_error err = {0};
  CHECK(sqw_md_progress_set(NULL, hook, NULL, &err) == SQW_EINVAL && strcmp(err.param, "md") == 0,
        "a NULL md: %s", err.message);
  sqw_md *a = NULL, *b = NULL;
  if (sqw_md_new(&p, &a, &err) || sqw_md_new(&p, &b, &err)) {
    CHECK(0, "sqw_md_new: %s", err.message);
    sqw_md_free(a);
    return;
  }
  /* every SQW_MD_PROGRESS_EVENTS events since creation, across calls (a
   * first call shorter than the interval, then calls of ~1/40 of it),
   * counted by the events' own counters; the trajectory is the one
   * without a hook */
  hook_ctx h = {0};
  CHECK_OK(sqw_md_advance(a, 3, BUDGET, &err));
  CHECK_OK(sqw_md_advance(b, 3, BUDGET, &err));
  uint64_t e_set = events_of(a);
  CHECK_OK(sqw_md_progress_set(a, hook, &h, &err));
  for (int k = 1; k <= 120; k++) {
    CHECK_OK(sqw_md_advance(a, 3 + 0.375 * k, BUDGET, &err));
    CHECK_OK(sqw_md_advance(b, 3 + 0.375 * k, BUDGET, &err));
  }
  uint64_t calls_want = events_of(a) / SQW_MD_PROGRESS_EVENTS - e_set / SQW_MD_PROGRESS_EVENTS;
  snap sa, sb;
  take(a, &sa), take(b, &sb);
  CHECK(calls_want >= 3 && (uint64_t)h.calls == calls_want, "hook calls %d, events say %llu",
        h.calls, (unsigned long long)calls_want);
  CHECK(same(&sa, &sb), "a hook changed the run");
  for (int k = 1; k < h.calls && k < 64; k++)
    CHECK(h.t[k] > h.t[k - 1] && h.t[k] < 45, "hook call %d at t = %g after %g", k, h.t[k],
          h.t[k - 1]);
  free(sa.x), free(sb.x);
  /* a stop: the hook's status, the clock at an event before t_end (the
   * second multiple of the interval), and going on gives the
   * uninterrupted trajectory */
  h = (hook_ctx){0};
  h.stop_at = 2, h.status = SQW_ERANGE;
  uint64_t e0 = events_of(a);
  int st = sqw_md_advance(a, 90, BUDGET, &err);
  sqw_md_info f;
  sqw_md_info_get(a, &f, NULL);
  CHECK(st == SQW_ERANGE && strstr(err.message, "progress hook") && h.calls == 2 &&
            f.t == h.t[1] && f.t > 45 && f.t < 90 &&
            events_of(a) == (e0 / SQW_MD_PROGRESS_EVENTS + 2) * SQW_MD_PROGRESS_EVENTS,
        "a stopping hook: status %d, t = %g, %llu events: %s", st, f.t,
        (unsigned long long)(events_of(a) - e0), err.message);
  CHECK_OK(sqw_md_progress_set(a, NULL, NULL, &err));
  CHECK_OK(sqw_md_advance(a, 90, BUDGET, &err));
  CHECK_OK(sqw_md_advance(b, 90, BUDGET, &err));
  /* state, counters, energy and window: the uninterrupted call's, bitwise
   * (a stop by the hook leaves the running sums as they were) */
  take(a, &sa), take(b, &sb);
  CHECK(same(&sa, &sb), "after a stop the run is not the uninterrupted one");
  free(sa.x), free(sb.x);
  /* a checkpoint does not carry the hook */
  char ck[128];
  path_in(ck, sizeof ck, "hook.ck");
  h = (hook_ctx){0};
  CHECK_OK(sqw_md_progress_set(a, hook, &h, &err));
  CHECK_OK(sqw_md_checkpoint_write(a, NULL, NULL, 0, ck, &err));
  sqw_md *r = NULL;
  CHECK_OK(sqw_md_checkpoint_read(ck, &r, &err));
  if (r) {
    CHECK_OK(sqw_md_advance(r, 120, BUDGET, &err));
    CHECK(h.calls == 0 && events_of(r) - events_of(a) > SQW_MD_PROGRESS_EVENTS,
          "a restored simulation called the writer's hook %d times", h.calls);
    sqw_md_free(r);
  }
  unlink(ck);
  sqw_md_free(a), sqw_md_free(b);
  /* a run from a fresh simulation with a hook: sqw_md_run's, bitwise; a
   * hook that stops it: its status, *out untouched */
  sqw_md_run_opts o;
  sqw_md_run_opts_default(&o);
  o.time = 60, o.sample = 0.5; /* samples of 1/40 of the hook's interval */
  sqw_md_result r0, r1, r2;
  CHECK_OK(sqw_md_run(&p, &o, NULL, NULL, &r0, &err));
  sqw_md *m = NULL;
  h = (hook_ctx){0};
  if (sqw_md_new(&p, &m, &err) == SQW_OK) {
    sqw_md_progress_set(m, hook, &h, NULL);
    st = sqw_md_run_from(m, &p, &o, NULL, 0, NULL, NULL, &r1, &err);
    CHECK(st == SQW_OK && h.calls > 0 && memcmp(&r1.summary, &r0.summary, sizeof r0.summary) == 0 &&
              memcmp(&r1.info, &r0.info, sizeof r0.info) == 0,
          "a hooked run from sqw_md_new is not sqw_md_run's: %d %s (%d calls)", st, err.message,
          h.calls);
    sqw_md_free(m);
  }
  m = NULL;
  h = (hook_ctx){0};
  h.stop_at = 1, h.status = SQW_EINVAL;
  memset(&r2, 0x5a, sizeof r2);
  unsigned char untouched[sizeof r2];
  memcpy(untouched, &r2, sizeof r2);
  if (sqw_md_new(&p, &m, &err) == SQW_OK) {
    sqw_md_progress_set(m, hook, &h, NULL);
    st = sqw_md_run_from(m, &p, &o, NULL, 0, NULL, NULL, &r2, &err);
    CHECK(st == SQW_EINVAL && h.calls == 1 && strstr(err.message, "progress hook") &&
              memcmp(untouched, &r2, sizeof r2) == 0,
          "a run stopped by its hook: %d %s", st, err.message);
    sqw_md_free(m);
  }
}

/* Every bad file refused, the message naming it and the reason. */
static void expect_refused(const char *path, const char *why, const char *what) {
  sqw_md *md = NULL;
  sqw_error err = {0};
  int st = sqw_md_checkpoint_read(path, &md, &err);
  CHECK(st == SQW_EINVAL && md == NULL && strstr(err.message, path) &&
            strstr(err.message, why),
        "%s: status %d, message '%s' (want '%s')", what, st, err.message, why);
  sqw_md_free(md);
}

static void refusals(void) {
  char ck[128], bad[128];
  /* a FIFO: refused before the open, which would wait for a writer */
  char fifo[128];
  path_in(fifo, sizeof fifo, "ck.fifo");
  if (mkfifo(fifo, 0600) == 0) {
    expect_refused(fifo, "not a regular file", "a FIFO");
    unlink(fifo);
  } else {
    CHECK(0, "mkfifo %s", fifo);
  }
  path_in(ck, sizeof ck, "good.ck");
  path_in(bad, sizeof bad, "bad.ck");
  sqw_md_params p;
  sqw_md_params_default(&p);
  p.cells = 3, p.phi = 0.05, p.T0 = 1, p.gammadot = 0.5;
  sqw_md *md = NULL;
  sqw_md_new(&p, &md, NULL);
  if (!md) return;
  sqw_md_sample s[3];
  sqw_md_run_opts o;
  sqw_md_run_opts_default(&o);
  o.time = 10; /* the first 3 samples of its run: a consistent one */
  for (int k = 0; k < 3; k++) sqw_md_sample_next(md, &p, 1 + k, 1, NULL, &s[k], NULL);
  CHECK_OK(sqw_md_checkpoint_write(md, &o, s, 3, ck, NULL));
  sqw_md_free(md);
  size_t n = 0;
  unsigned char *b = slurp(ck, &n);
  if (!b) return;
  CHECK(n > 64 + sizeof(sqw_md), "the file has %zu bytes", n);
  /* the good one reads */
  md = NULL;
  CHECK_OK(sqw_md_checkpoint_read(ck, &md, NULL));
  sqw_md_free(md);
  /* foreign: text, an empty file, a file of another program */
  spit(bad, "t,T,eta\n0,1,2\n", 14);
  expect_refused(bad, "not a checkpoint", "a CSV file");
  spit(bad, "", 0);
  expect_refused(bad, "not a checkpoint", "an empty file");
  unsigned char *c = malloc(n);
  memcpy(c, b, n);
  c[0] ^= 0x20;
  spit(bad, c, n);
  expect_refused(bad, "not a checkpoint", "a changed magic");
  /* truncated anywhere */
  size_t cuts[] = {4, 63, 64, 65, 64 + sizeof(sqw_md) / 2, n / 2, n - 8, n - 1};
  for (size_t i = 0; i < sizeof cuts / sizeof cuts[0]; i++) {
    spit(bad, b, cuts[i]);
    char what[64];
    snprintf(what, sizeof what, "cut at %zu of %zu bytes", cuts[i], n);
    expect_refused(bad, cuts[i] < 8 ? "not a checkpoint" : "truncated", what);
  }
  /* longer than written */
  memcpy(c, b, n);
  unsigned char *l = malloc(n + 1);
  memcpy(l, b, n);
  l[n] = 0;
  spit(bad, l, n + 1);
  expect_refused(bad, "longer than written", "one byte appended");
  free(l);
  /* a bit flipped anywhere in the payload: the checksum (or, in the sizes,
   * the consistency checks) refuse it */
  unsigned seed = 12345;
  for (int i = 0; i < 40; i++) {
    seed = seed * 1103515245u + 12345u;
    size_t pos = 64 + (size_t)(seed >> 8) % (n - 64);
    int bit = (int)(seed >> 4) & 7;
    memcpy(c, b, n);
    c[pos] ^= (unsigned char)(1u << bit);
    spit(bad, c, n);
    sqw_md *m2 = NULL;
    sqw_error err = {0};
    int st = sqw_md_checkpoint_read(bad, &m2, &err);
    /* in the payload: the checksum's diagnosis, or truncated where the
     * flip made a count larger than the file */
    CHECK(st == SQW_EINVAL && m2 == NULL && strstr(err.message, bad) &&
              (pos < 64 || strstr(err.message, "corrupt") || strstr(err.message, "truncated")),
          "bit %d of byte %zu flipped: status %d '%s'", bit, pos, st, err.message);
    sqw_md_free(m2);
  }
  /* and in the last byte, the first payload byte, the checksum itself */
  size_t at[] = {64, n - 1, 48, 100}; /* 100: in the parameters, checked before the sum */
  for (size_t i = 0; i < 4; i++) {
    memcpy(c, b, n);
    c[at[i]] ^= 1;
    spit(bad, c, n);
    expect_refused(bad, "corrupt", "a flipped bit at a boundary");
  }
  memcpy(c, b, n);
  c[48] ^= 1;
  spit(bad, c, n);
  expect_refused(bad, "corrupt", "the checksum field flipped");
  /* header fields: format version (offset 8), byte order (12), library
   * version (16), layout (32), length (40) */
  memcpy(c, b, n);
  c[8] ^= 2;
  spit(bad, c, n);
  expect_refused(bad, "format version", "another format version");
  /* format 1 (0.5.1: one 104-byte particle record) is refused by its number */
  memcpy(c, b, n);
  uint32_t old_format = 1;
  memcpy(c + 8, &old_format, 4);
  spit(bad, c, n);
  expect_refused(bad, "format version 1, this library reads version 2", "format 1");
  memcpy(c, b, n);
  uint32_t order;
  memcpy(&order, c + 12, 4);
  order = ((order & 0xff) << 24) | ((order & 0xff00) << 8) | ((order >> 8) & 0xff00) | (order >> 24);
  memcpy(c + 12, &order, 4);
  spit(bad, c, n);
  expect_refused(bad, "byte order", "the other byte order");
  memcpy(c, b, n);
  memset(c + 16, 0, 16);
  memcpy(c + 16, "0.3.9", 5);
  spit(bad, c, n);
  expect_refused(bad, "written by libsqwell 0.3.9", "another library version");
  memcpy(c, b, n);
  c[33] ^= 0x10;
  spit(bad, c, n);
  expect_refused(bad, "layout", "another layout");
  memcpy(c, b, n);
  uint64_t len;
  memcpy(&len, c + 40, 8);
  len += 8;
  memcpy(c + 40, &len, 8);
  spit(bad, c, n);
  expect_refused(bad, "truncated", "a length that says more");
  /* the reserved header bytes (after the version's NUL: 22-31 for a
   * 5-character version; the last word, 56-63), outside the checksum: any
   * one not 0 is refused, naming it (they were read past unseen) */
  size_t vl = strlen(sqw_version());
  CHECK(vl == 5 && b[16 + vl] == 0, "the version '%s' is not 5 characters and a NUL", sqw_version());
  size_t reserved[] = {16 + vl + 1, 27, 31, 56, 60, 63};
  for (size_t i = 0; i < sizeof reserved / sizeof *reserved; i++) {
    memcpy(c, b, n);
    CHECK(c[reserved[i]] == 0, "reserved byte %zu written %d, want 0", reserved[i], c[reserved[i]]);
    c[reserved[i]] = 0x5a;
    spit(bad, c, n);
    char want[64], what[64];
    snprintf(want, sizeof want, "reserved header byte %zu is not 0", reserved[i]);
    snprintf(what, sizeof what, "reserved byte %zu set", reserved[i]);
    expect_refused(bad, want, what);
  }
  /* a version with no NUL in its 16 bytes: refused the same way */
  memcpy(c, b, n);
  memset(c + 16, 'x', 16);
  spit(bad, c, n);
  expect_refused(bad, "reserved header byte 31 is not 0", "a version of 16 bytes, no NUL");
  /* a missing file */
  char none[160];
  path_in(none, sizeof none, "none/such.ck");
  expect_refused(none, "cannot open", "a missing file");
  free(c);
  free(b);
  unlink(bad);
  unlink(ck);
}

static int count_tmp(void) {
  DIR *d = opendir(dir);
  int k = 0;
  struct dirent *e;
  while (d && (e = readdir(d)))
    if (strstr(e->d_name, ".tmp")) k++;
  if (d) closedir(d);
  return k;
}

/* A write that fails half-way (the file size limit, in a child) leaves
 * the old checkpoint bitwise as it was and no temporary file. */
static void failed_write(void) {
  char ck[128];
  path_in(ck, sizeof ck, "keep.ck");
  sqw_md_params p;
  sqw_md_params_default(&p);
  p.cells = 4, p.phi = 0.05, p.T0 = 1;
  sqw_md *md = NULL;
  sqw_md_new(&p, &md, NULL);
  if (!md) return;
  CHECK_OK(sqw_md_checkpoint_write(md, NULL, NULL, 0, ck, NULL));
  size_t n0 = 0;
  unsigned char *old = slurp(ck, &n0);
  sqw_md_advance(md, 3, BUDGET, NULL);
  fflush(NULL);
  pid_t pid = fork();
  if (pid == 0) {
    signal(SIGXFSZ, SIG_IGN);
    struct rlimit rl = {n0 / 2, n0 / 2};
    setrlimit(RLIMIT_FSIZE, &rl);
    sqw_error err = {0};
    int st = sqw_md_checkpoint_write(md, NULL, NULL, 0, ck, &err);
    int good = st == SQW_EIO && strstr(err.message, ck) && strstr(err.message, "old file");
    /* the child's copies freed: valgrind's leak check runs at its exit too */
    free(old);
    sqw_md_free(md);
    _exit(good ? 0 : 1);
  }
  int ws = 0;
  waitpid(pid, &ws, 0);
  CHECK(WIFEXITED(ws) && WEXITSTATUS(ws) == 0, "the failing write did not report SQW_EIO");
  size_t n1 = 0;
  unsigned char *now = slurp(ck, &n1);
  CHECK(old && now && n0 == n1 && memcmp(old, now, n0) == 0,
        "the old checkpoint changed under a failed write");
  CHECK(count_tmp() == 0, "a temporary file was left behind");
  /* the new one, when the write can finish, replaces it and reads back,
   * and takes the place of what a killed write left (.sqw-ck-H.tmp, H the
   * FNV-1a 64 of the name "keep.ck", computed here from its definition) */
  uint64_t h = 14695981039346656037ULL;
  for (const char *c = "keep.ck"; *c; c++) h = (h ^ (unsigned char)*c) * 1099511628211ULL;
  char hname[64], left[192];
  snprintf(hname, sizeof hname, ".sqw-ck-%016llx.tmp", (unsigned long long)h);
  path_in(left, sizeof left, hname);
  spit(left, "half a checkpoint", 17);
  CHECK_OK(sqw_md_checkpoint_write(md, NULL, NULL, 0, ck, NULL));
  CHECK(count_tmp() == 0, "a killed write's temporary file stays after the next write");
  sqw_md *r = NULL;
  CHECK_OK(sqw_md_checkpoint_read(ck, &r, NULL));
  sqw_md_info fi = {0};
  if (r) sqw_md_info_get(r, &fi, NULL);
  CHECK(fi.t == 3, "the replaced checkpoint is at t = %g, want 3", fi.t);
  /* a folder that does not exist */
  char none[160];
  path_in(none, sizeof none, "none/such.ck");
  sqw_error err = {0};
  int st = sqw_md_checkpoint_write(md, NULL, NULL, 0, none, &err);
  CHECK(st == SQW_EINVAL && strstr(err.message, none), "a missing folder: %s", err.message);
  CHECK(sqw_md_checkpoint_write(md, NULL, NULL, 1, ck, NULL) == SQW_EINVAL, "ns = 1, s NULL");
  /* a folder (or a device) at the name is never replaced */
  st = sqw_md_checkpoint_write(md, NULL, NULL, 0, dir, &err);
  struct stat sb;
  CHECK(st == SQW_EINVAL && strstr(err.message, "not a regular file") && stat(dir, &sb) == 0 &&
            S_ISDIR(sb.st_mode),
        "a folder as the checkpoint: %d %s", st, err.message);
  CHECK(sqw_md_checkpoint_write(NULL, NULL, NULL, 0, ck, NULL) == SQW_EINVAL, "md NULL");
  /* a long name is shortened in the message, so that the reason fits */
  {
    char lng[400];
    int k = snprintf(lng, sizeof lng, "%s/nodir/", dir);
    memset(lng + k, 'z', 300);
    lng[k + 300] = 0;
    sqw_error e2 = {0};
    st = sqw_md_checkpoint_write(md, NULL, NULL, 0, lng, &e2);
    CHECK(st == SQW_EINVAL && strstr(e2.message, "...zzzz") && strstr(e2.message, strerror(ENOENT)) &&
              strlen(e2.message) < sizeof e2.message - 1,
          "a long name: %s", e2.message);
    sqw_md *r2 = NULL;
    st = sqw_md_checkpoint_read(lng, &r2, &e2);
    CHECK(st == SQW_EINVAL && r2 == NULL && strstr(e2.message, "...zzzz") &&
              strstr(e2.message, strerror(ENOENT)),
          "a long name read: %s", e2.message);
  }
  CHECK(sqw_md_checkpoint_read(NULL, &r, NULL) == SQW_EINVAL, "path NULL");
  sqw_md_free(r);
  sqw_md_free(md);
  free(old), free(now);
  unlink(ck);
}


/* sqw_md_run_from checks its checkpoint's path before anything runs
 * (red team 5: each bad path ran the whole simulation, then EINVAL): no
 * sample is taken (the callback counts them), and a good path leaves no
 * file behind when the run stops before writing. */
static int count_samples(void *ctx, const sqw_md *md, const sqw_md_sample *s, size_t k) {
  (void)md, (void)s, (void)k;
  return ++*(int *)ctx > 1 ? SQW_EINVAL : SQW_OK; /* stop at the second */
}

static void path_first(void) {
  sqw_md_params p;
  sqw_md_params_default(&p);
  p.cells = 2, p.phi = 0.05, p.T0 = 1;
  sqw_md_run_opts o;
  sqw_md_run_opts_default(&o);
  o.time = 20;
  char nodir[160], afile[160];
  path_in(nodir, sizeof nodir, "nodir/x.ck");
  path_in(afile, sizeof afile, "plain");
  spit(afile, "x", 1);
  char under_file[200]; /* a "folder" that is a regular file */
  snprintf(under_file, sizeof under_file, "%s/x.ck", afile);
  const char *bad[] = {"", nodir, dir, "/dev/null", "/dev/full", under_file, "/proc/self/status"};
  const char *why[] = {"empty", "temporary", "not a regular file", "not a regular file",
                       "not a regular file", "temporary", "temporary"};
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    int calls = 0;
    sqw_md_result r;
    sqw_error err = {0};
    int st = sqw_md_run_from(NULL, &p, &o, bad[i], 0, count_samples, &calls, &r, &err);
    CHECK(st == SQW_EINVAL && calls == 0 && strstr(err.message, why[i]) &&
              (!*bad[i] || strstr(err.message, bad[i])),
          "checkpoint '%s': status %d after %d samples: %s", bad[i], st, calls, err.message);
  }
  unlink(afile);
  /* a name longer than its folder takes: refused before the run (it was
   * an I/O failure at the rename, after the run and the whole write) */
  {
    char name[301], longp[600];
    memset(name, 'z', 300), name[300] = 0;
    path_in(longp, sizeof longp, name);
    int calls = 0;
    sqw_md_result r;
    sqw_error err = {0};
    int st = sqw_md_run_from(NULL, &p, &o, longp, 0, count_samples, &calls, &r, &err);
    CHECK(st == SQW_EINVAL && calls == 0 && strcmp(err.param, "path") == 0 &&
              strstr(err.message, "a name of 300 bytes, more than its folder takes"),
          "a 300-byte name: status %d after %d samples: %s", st, calls, err.message);
  }
  /* a good path: the run starts; stopped at its second sample, before the
   * checkpoint at the end, it leaves neither the file nor the probe's
   * temporary one */
  char good[160];
  path_in(good, sizeof good, "first.ck");
  int calls = 0;
  sqw_md_result r;
  int st = sqw_md_run_from(NULL, &p, &o, good, 0, count_samples, &calls, &r, NULL);
  struct stat sb;
  CHECK(st == SQW_EINVAL && calls == 2 && stat(good, &sb) != 0 && count_tmp() == 0,
        "a good path: status %d after %d samples, file %s, %d temporary files", st, calls,
        stat(good, &sb) == 0 ? "written" : "absent", count_tmp());
  /* and without the stop the run writes it, which reads back */
  CHECK_OK(sqw_md_run_from(NULL, &p, &o, good, 0, NULL, NULL, &r, NULL));
  sqw_md *md = NULL;
  CHECK_OK(sqw_md_checkpoint_read(good, &md, NULL));
  sqw_md_free(md);
  unlink(good);
}

/* FNV-1a 64 over 8-byte words, the tail bytewise (md_checkpoint.c's
 * definition, written again here), for a file changed on purpose. */
static uint64_t fnv_words(const unsigned char *b, size_t n) {
  uint64_t h = 14695981039346656037ULL, w;
  size_t i = 0;
  for (; i + 8 <= n; i += 8) memcpy(&w, b + i, 8), h = (h ^ w) * 1099511628211ULL;
  for (; i < n; i++) h = (h ^ b[i]) * 1099511628211ULL;
  return h;
}

#define CHECK_WRITE_EINVAL(call, name)                                                   \
  do {                                                                                   \
    sqw_error e_ = {0};                                                                  \
    int st_ = (call);                                                                    \
    CHECK(st_ == SQW_EINVAL && strcmp(e_.param, name) == 0 && stat(ck, &sb) != 0,        \
          "%s: status %d param '%s' (want '%s'): %s", #call, st_, e_.param, name,        \
          e_.message);                                                                   \
  } while (0)

/* The run a checkpoint carries is checked as sqw_md_run_from checks its
 * options, its series against them and against the clock, at write
 * (SQW_EINVAL naming the field, nothing written) and at read (red team 5:
 * time NAN, sample -1, 11 samples of a run of 10, samples at t = 0 were
 * written, read back and restarted into a 13-row series). */
static void run_contradictions(void) {
  char ck[128];
  path_in(ck, sizeof ck, "run.ck");
  struct stat sb;
  sqw_md_params p;
  sqw_md_params_default(&p);
  p.cells = 2, p.phi = 0.05, p.T0 = 1;
  sqw_md *md = NULL;
  sqw_md_new(&p, &md, NULL);
  if (!md) return;
  sqw_md_run_opts o;
  sqw_md_run_opts_default(&o);
  o.time = 10, o.sample = 1;
  sqw_md_sample s[12], z[12];
  memset(z, 0, sizeof z);
  /* at t = 0: zeroed samples, and a run with none yet is the only one */
  CHECK_WRITE_EINVAL(sqw_md_checkpoint_write(md, &o, z, 3, ck, &e_), "s");
  o.time = NAN;
  CHECK_WRITE_EINVAL(sqw_md_checkpoint_write(md, &o, z, 0, ck, &e_), "time");
  o.time = 10, o.sample = -1;
  CHECK_WRITE_EINVAL(sqw_md_checkpoint_write(md, &o, z, 0, ck, &e_), "sample");
  o.sample = 1, o.clusters = 2;
  CHECK_WRITE_EINVAL(sqw_md_checkpoint_write(md, &o, z, 0, ck, &e_), "clusters");
  o.clusters = 1;
  for (int k = 0; k < 10; k++) CHECK_OK(sqw_md_sample_next(md, &p, k + 1, 1, NULL, &s[k], NULL));
  /* the whole run of 10 samples: 11 are more than it has */
  s[10] = s[9], s[10].t = 11;
  CHECK_WRITE_EINVAL(sqw_md_checkpoint_write(md, &o, s, 11, ck, &e_), "ns");
  /* 3 of them at t = 10: not the clock's samples */
  CHECK_WRITE_EINVAL(sqw_md_checkpoint_write(md, &o, s, 3, ck, &e_), "md");
  CHECK_WRITE_EINVAL(sqw_md_checkpoint_write(md, &o, s, 0, ck, &e_), "md");
  /* values as sqw_md_summarize refuses them */
  sqw_md_sample keep = s[4];
  s[4].T = INFINITY;
  CHECK_WRITE_EINVAL(sqw_md_checkpoint_write(md, &o, s, 10, ck, &e_), "s");
  s[4] = keep, s[4].dt = -1;
  CHECK_WRITE_EINVAL(sqw_md_checkpoint_write(md, &o, s, 10, ck, &e_), "s");
  s[4] = keep, s[4].t = 5.5;
  CHECK_WRITE_EINVAL(sqw_md_checkpoint_write(md, &o, s, 10, ck, &e_), "s");
  s[4] = keep;
  /* a time that is not a multiple of sample: its last sample is at time */
  o.time = 9.5;
  CHECK_WRITE_EINVAL(sqw_md_checkpoint_write(md, &o, s, 10, ck, &e_), "s");
  o.time = 10;
  CHECK_OK(sqw_md_checkpoint_write(md, &o, s, 10, ck, NULL));
  size_t n = 0;
  unsigned char *b = slurp(ck, &n);
  sqw_md *r = NULL;
  CHECK_OK(sqw_md_checkpoint_read(ck, &r, NULL));
  sqw_md_free(r);
  /* at read: the run section (time, sample, discard, clusters, has_run,
   * ns: 48 bytes before the samples) changed, the checksum made to match */
  size_t run_at = n - 10 * sizeof(sqw_md_sample) - 48;
  const double times[] = {9, NAN, 1e300, -1};
  for (int i = 0; b && n > run_at && i < 4; i++) {
    unsigned char *c = malloc(n);
    memcpy(c, b, n);
    memcpy(c + run_at, &times[i], sizeof times[i]);
    uint64_t h = fnv_words(c + 64, n - 64);
    memcpy(c + 48, &h, 8);
    char bad[128];
    path_in(bad, sizeof bad, "run_bad.ck");
    spit(bad, c, n);
    free(c);
    sqw_md *m2 = NULL;
    sqw_error err = {0};
    int st = sqw_md_checkpoint_read(bad, &m2, &err);
    CHECK(st == SQW_EINVAL && m2 == NULL && strstr(err.message, "its run contradicts itself") &&
              strstr(err.message, i == 0 ? "ns = 10" : i == 2 ? "SQW_MD_MAX_SAMPLES" : "time = "),
          "a run section with time = %g: status %d: %s", times[i], st, err.message);
    sqw_md_free(m2);
    unlink(bad);
  }
  free(b);
  unlink(ck);
  sqw_md_free(md);
}

void suite_md_checkpoint(void) {
  snprintf(dir, sizeof dir, "/tmp/sqw_ck_XXXXXX");
  if (!mkdtemp(dir)) {
    CHECK(0, "cannot make a temporary folder");
    return;
  }
  bitwise();
  sampled();
  progress_hook();
  refusals();
  failed_write();
  path_first();
  run_contradictions();
  rmdir(dir);
}
