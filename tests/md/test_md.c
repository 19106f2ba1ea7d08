/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test_md.c - exact properties of the event-driven engine (docs/simulation.md
 * section 6, first part): conservation to round-off, the sheared energy
 * balance to round-off, the Lees-Edwards crossing rule against a closed
 * form, a brute-force audit of the captured set and of overlaps (a missed
 * event shows up there), determinism, independence of the cell size,
 * threads, and every failure as a status. */
#include <float.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#include "harness.h"
#include "sqwell_cluster.h"
#include "md/md_bc.h"

/* SQW_MD_SCALE=K (0.05 ... 1000, default 1) lengthens or shortens the MD
 * runs: make validate uses 10, make check-valgrind 0.1 (memcheck needs the
 * code paths, not the statistics; tolerances follow the error bars). */
double md_test_scale(void) {
  const char *s = getenv("SQW_MD_SCALE");
  double k = s ? atof(s) : 1;
  return k >= 0.05 && k <= 1000 ? k : 1;
}

static sqw_md *make(const sqw_md_params *p) {
  sqw_md *md = NULL;
  sqw_error err = {0};
  int st = sqw_md_new(p, &md, &err);
  CHECK(st == SQW_OK, "sqw_md_new: %d %s", st, err.message);
  return md;
}

/* Every advance in this file has a finite event budget, so a broken engine
 * fails (SQW_ERANGE) instead of hanging: 2e7 events per call is >= 20 times
 * what any call here needs (the longest, 15 t0 at phi = 0.1, ~1e5). */
#define MD_TEST_BUDGET 20000000u

static int run(sqw_md *md, double t) {
  sqw_error err = {0};
  int st = sqw_md_advance(md, t, MD_TEST_BUDGET, &err);
  CHECK(st == SQW_OK, "advance to %g: %d %s", t, st, err.message);
  return st;
}

static uint64_t all_events(const sqw_md *md) {
  sqw_md_info f;
  sqw_md_info_get(md, &f, NULL);
  uint64_t s = 0;
  for (int k = 0; k < SQW_MD_EV_STALE; k++) s += f.events[k];
  return s;
}

/* e = 1, gammadot = 0, square wells at phi = 0.1: E = K - eps N_inside and
 * the momentum are conserved to round-off over ~1e6 events. */
static void conservation(void) {
  sqw_md_params p;
  sqw_md_params_default(&p);
  p.cells = 3, p.phi = 0.1, p.e = 1, p.gammadot = 0, p.T0 = 1;
  p.boundary = SQW_MD_PERIODIC;
  sqw_md *md = make(&p);
  if (!md) return;
  sqw_md_energy E0, E;
  sqw_md_energy_get(md, &E0, NULL);
  double worst = 0, pmax = 0;
  uint64_t n = 0, want = (uint64_t)(1e6 * fmin(md_test_scale(), 1));
  for (int s = 1; s <= 100 && n < want; s++) {
    if (run(md, 15.0 * s)) break;
    sqw_md_energy_get(md, &E, NULL);
    worst = fmax(worst, fabs((E.K + E.U) - (E0.K + E0.U)) / E0.K);
    for (int d = 0; d < 3; d++) pmax = fmax(pmax, fabs(E.P[d]));
    n = all_events(md);
  }
  sqw_md_info f;
  sqw_md_info_get(md, &f, NULL);
  CHECK(n >= want, "only %llu events", (unsigned long long)n);
  CHECK(f.events[SQW_MD_EV_ENTRY] > 1000 && f.events[SQW_MD_EV_BOUNCE] > 1000,
        "the well was exercised: %llu entries, %llu bounces",
        (unsigned long long)f.events[SQW_MD_EV_ENTRY],
        (unsigned long long)f.events[SQW_MD_EV_BOUNCE]);
  /* measured 6.2e-13 after 1.01e6 events (round-off random walk, ~sqrt(n)
   * DBL_EPSILON); the run is seeded, so the margin cannot flake */
  CHECK(worst < 2e-12, "energy drift %.3e over %llu events", worst,
        (unsigned long long)n);
  /* |P| in units of one particle's thermal momentum (~1) */
  CHECK(pmax < 1e-11, "momentum %.3e", pmax);
  sqw_md_free(md);
}

/* The exact balance under Lees-Edwards (docs/simulation.md s.5):
 * Delta(K_pec - eps N_inside) = -gammadot (Int S_xy dt + sum dp_x r_y)
 * - dissipation, with K summed directly from the particles. */
static void energy_balance(sqw_md_boundary bc) {
  sqw_md_params p;
  sqw_md_params_default(&p);
  p.cells = 3, p.phi = 0.05, p.e = 0.9, p.gammadot = 0.2, p.T0 = 4;
  p.boundary = bc;
  sqw_md *md = make(&p);
  if (!md) return;
  sqw_md_energy E0, E;
  sqw_md_energy_get(md, &E0, NULL);
  double worst = 0;
  for (int s = 1; s <= 20; s++) {
    if (run(md, 5.0 * s)) break;
    sqw_md_energy_get(md, &E, NULL);
    double lhs = (E.K + E.U) - (E0.K + E0.U) - E.wall_work;
    double rhs = -E.work - E.dissipated;
    worst = fmax(worst, fabs(lhs - rhs) / (fabs(E.work) + E.dissipated));
  }
  CHECK(E.dissipated > 0.1 * E0.K && fabs(E.work) > 0.1 * E0.K,
        "balance terms are sizeable: work %g dissipated %g K0 %g", E.work,
        E.dissipated, E0.K);
  /* measured 6.2e-15 (Lees-Edwards), 7.6e-15 (walls) */
  CHECK(worst < 1e-12, "sheared energy balance off by %.3e (relative)", worst);
  for (int d = 0; d < 3 && bc == SQW_MD_LEES_EDWARDS; d++) /* walls take some */
    CHECK(fabs(E.P[d]) < 1e-11, "peculiar momentum %d: %.3e", d, E.P[d]);
  sqw_md_free(md);
}

/* Brute force over all pairs: no overlap, and the captured flags agree
 * with the distances away from the edge (a missed entry, exit or core hit
 * would break one of these). */
static void audit(const sqw_md *md, const char *what) {
  size_t n = md->n, bad_cap = 0, overlaps = 0, inside = 0;
  double *x = malloc(3 * n * sizeof *x);
  sqw_md_state_get(md, x, NULL, NULL);
  double L = md->L, D = md->le_offset;
  for (size_t i = 0; i < n; i++)
    for (size_t k = i + 1; k < n; k++) {
      double r[3];
      for (int d = 0; d < 3; d++) r[d] = x[3 * i + d] - x[3 * k + d];
      if (md->le) {
        if (r[1] > L / 2) r[1] -= L, r[0] -= D;
        else if (r[1] < -L / 2) r[1] += L, r[0] += D;
      } else if (!md->walls) {
        r[1] -= L * rint(r[1] / L);
      }
      r[0] -= L * rint(r[0] / L);
      r[2] -= L * rint(r[2] / L);
      double rr = sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
      int cap = md_is_captured(md, md->slot[i], md->slot[k]); /* API numbers */
      inside += cap;
      if (rr < 1 - 1e-9) overlaps++;
      if (md->p.eps > 0 && ((rr < md->p.lambda - 1e-9 && !cap) ||
                            (rr > md->p.lambda + 1e-9 && cap)))
        bad_cap++;
    }
  CHECK(overlaps == 0, "%s: %zu overlapping pairs", what, overlaps);
  CHECK(bad_cap == 0, "%s: %zu pairs with a wrong captured flag", what, bad_cap);
  CHECK(inside == md->inside, "%s: %zu captured pairs, counter %zu", what,
        inside, md->inside);
  free(x);
}

static void audits(void) {
  const struct { sqw_md_boundary bc; double e, g, phi, lambda; int cells; } c[] = {
      {SQW_MD_LEES_EDWARDS, 0.9, 0.3, 0.05, 1.5, 4}, /* shifted-row pairs often */
      {SQW_MD_WALLS, 0.9, 0.3, 0.05, 1.5, 3},
      {SQW_MD_PERIODIC, 1, 0, 0.15, 1.5, 3},
      {SQW_MD_PERIODIC, 0.8, 0, 0.1, 2, 4}, /* wide wells: up to 64 partners */
  };
  for (size_t j = 0; j < sizeof c / sizeof c[0]; j++) {
    sqw_md_params p;
    sqw_md_params_default(&p);
    p.cells = c[j].cells, p.phi = c[j].phi, p.e = c[j].e, p.gammadot = c[j].g;
    p.T0 = 2, p.boundary = c[j].bc, p.lambda = c[j].lambda;
    sqw_md *md = make(&p);
    if (!md) continue;
    int nchk = md_test_scale() < 1 ? 2 : 10;
    for (int s = 1; s <= nchk; s++) {
      if (run(md, 3.0 * s)) break;
      audit(md, j == 0 ? "lees-edwards" : j == 1 ? "walls" : "periodic");
    if (j == 3) {
      size_t most = 0;
      for (size_t i = 0; i < md->n; i++) most = md->ncap[i] > most ? md->ncap[i] : most;
      CHECK(most > 5, "lambda = 2 at e = 0.8 forms bound clusters: most partners %zu", most);
    }
    }
    sqw_md_free(md);
  }
}

/* One particle flying alone across y = +-L/2 many times: the closed form
 * of the Lees-Edwards rule, x(t) = x0 + (v_x - gammadot L k) t mod L after
 * k upward crossings (D from the absolute time), v_x -> v_x - gammadot L k. */
static void le_crossing(void) {
  sqw_md_params p;
  sqw_md_params_default(&p);
  p.cells = 1, p.phi = 1e-4, p.eps = 0, p.gammadot = 0.1, p.T0 = 1, p.seed = 7;
  sqw_md *md = make(&p);
  if (!md) return;
  /* make particle 0 fast in y so it crosses before anything else happens */
  md_part *q = &md->part[0];
  double v0[3] = {0.3, 40, -0.2}, r0[3];
  memcpy(r0, q->r, sizeof r0);
  md_cell_remove(md, 0);
  if (md->ev[0].icell >= 0) md_image_remove(md, 0);
  memcpy(q->v, v0, sizeof v0);
  md_cell_file(md, 0);
  md_predict(md, 0, NULL);
  double L = md->L, t = 3 * L / v0[1] + 0.1; /* three upward crossings */
  if (run(md, t)) return;
  sqw_md_info f;
  sqw_md_info_get(md, &f, NULL);
  double x[3 * 4], v[3 * 4];
  sqw_md_state_get(md, x, v, NULL);
  int k = (int)floor((r0[1] + v0[1] * t + L / 2) / L);
  double gL = p.gammadot * L;
  double xe = fmod(r0[0] + (v0[0] - k * gL) * t, L);
  if (xe < 0) xe += L;
  double ye = r0[1] + v0[1] * t - k * L;
  CHECK(k == 3, "three crossings expected, got %d", k);
  CHECK(f.events[SQW_MD_EV_CORE] == 0, "no collision in this test");
  CHECK(fabs(x[0] - xe) < 1e-11 * L, "x after crossings %.17g want %.17g", x[0], xe);
  CHECK(fabs(x[1] - ye) < 1e-11 * L, "y after crossings %.17g want %.17g", x[1], ye);
  CHECK(fabs(v[0] - (v0[0] - k * gL)) < 1e-12 * gL, "v_x %.17g want %.17g", v[0],
        v0[0] - k * gL);
  CHECK(fabs(f.shift - fmod(gL * t, L)) < 1e-12 * L, "D(t) %.17g", f.shift);
  sqw_md_free(md);
}

/* Same seed: bitwise the same; another seed: different. */
static void determinism(void) {
  sqw_md_params p;
  sqw_md_params_default(&p);
  p.cells = 3, p.phi = 0.05, p.e = 0.95, p.gammadot = 0.2, p.T0 = 4;
  double *s[3];
  for (int j = 0; j < 3; j++) {
    p.seed = j < 2 ? 11 : 12;
    sqw_md *md = make(&p);
    s[j] = calloc(6 * md->n, sizeof(double));
    run(md, 30);
    sqw_md_state_get(md, s[j], s[j] + 3 * md->n, NULL);
    sqw_md_free(md);
  }
  CHECK(memcmp(s[0], s[1], 6 * 108 * sizeof(double)) == 0, "same seed differs");
  CHECK(memcmp(s[0], s[2], 6 * 108 * sizeof(double)) != 0, "seed is ignored");
  for (int j = 0; j < 3; j++) free(s[j]);
}

/* The cell width is a performance choice only: over a short run (a few
 * collisions per particle, before round-off differences are amplified)
 * the trajectories agree to round-off, and the event counts exactly. */
static void cell_size(void) {
  sqw_md_params p;
  sqw_md_params_default(&p);
  p.cells = 4, p.phi = 0.02, p.e = 0.9, p.gammadot = 0.2, p.T0 = 4;
  double *s[2];
  uint64_t ev[2][SQW_MD_EV_KINDS];
  int nc[2];
  double L = 0;
  for (int j = 0; j < 2; j++) {
    p.cell_width = j ? 2.2 : 1;
    sqw_md *md = make(&p);
    s[j] = calloc(3 * md->n, sizeof(double));
    run(md, 4);
    sqw_md_state_get(md, s[j], NULL, NULL);
    sqw_md_info f;
    sqw_md_info_get(md, &f, NULL);
    memcpy(ev[j], f.events, sizeof ev[j]);
    nc[j] = f.ncell;
    L = f.L;
    sqw_md_free(md);
  }
  double worst = 0;
  for (size_t i = 0; i < 3 * 256; i++) {
    double d = s[0][i] - s[1][i];
    worst = fmax(worst, fabs(d - L * rint(d / L))); /* a wrap may differ */
  }
  CHECK(nc[0] > nc[1] + 3, "cells per side %d vs %d", nc[0], nc[1]);
  CHECK(worst < 1e-8, "trajectories differ by %.3e with the cell size", worst);
  for (int k = 0; k < SQW_MD_EV_CELL; k++)
    CHECK(ev[0][k] == ev[1][k], "event kind %d: %llu vs %llu", k,
          (unsigned long long)ev[0][k], (unsigned long long)ev[1][k]);
  CHECK(ev[0][SQW_MD_EV_CORE] > 50, "enough collisions: %llu",
        (unsigned long long)ev[0][SQW_MD_EV_CORE]);
  free(s[0]);
  free(s[1]);
}

/* Failures are statuses with the parameter named. */
static void errors(void) {
  sqw_md_params p, q;
  sqw_md_params_default(&p);
  sqw_error err = {0};
  sqw_md *md = NULL;
  q = p, q.cells = 0;
  CHECK(sqw_md_new(&q, &md, &err) == SQW_EINVAL && strstr(err.message, "cells"),
        "cells 0: %s", err.message);
  q = p, q.phi = 0.7;
  CHECK(sqw_md_new(&q, &md, &err) == SQW_EINVAL && strstr(err.message, "phi"),
        "phi 0.7: %s", err.message);
  /* a box too narrow for 4 cells: cell_width is named when the least width
   * (cell_width = 1) fits, cells when even that does not (issue 20 H4).
   * cells = 2 at phi = 0.01: L = (32 pi / 6 / 0.01)^(1/3) = 11.877, the
   * widest cell_width L / (4 lambda) = 1.9795 */
  double L2 = cbrt(32 * M_PI / 6 / 0.01), cw_max = L2 / (4 * 1.5);
  q = p, q.cells = 2, q.phi = 0.01, q.lambda = 1.5, q.eps = 1;
  const double cws[3] = {1e300, cw_max * (1 + 1e-9), 2};
  for (int k = 0; k < 3; k++) {
    q.cell_width = cws[k];
    CHECK(sqw_md_params_check(&q, &err) == SQW_EINVAL && !strcmp(err.param, "cell_width") &&
              err.value == cws[k] && err.lo == 1 && fabs(err.hi / cw_max - 1) < 1e-12 &&
              strstr(err.message, "cell_width = ") == err.message,
          "cell_width %g, cells 2: param %s, hi %.17g (want %.17g): %s", cws[k], err.param, err.hi,
          cw_max, err.message);
  }
  q.cell_width = cw_max * (1 - 1e-9);
  CHECK(sqw_md_params_check(&q, &err) == SQW_OK, "cell_width just below %g: %s", cw_max, err.message);
  q.cells = 1, q.cell_width = 1; /* L = 5.94 < 4 x 1.5 */
  CHECK(sqw_md_params_check(&q, &err) == SQW_EINVAL && !strcmp(err.param, "cells"),
        "cells 1: param %s: %s", err.param, err.message);
  q = p, q.gammadot = -1;
  CHECK(sqw_md_new(&q, &md, &err) == SQW_EINVAL && strstr(err.message, "gammadot"),
        "gammadot < 0: %s", err.message);
  q = p, q.boundary = (sqw_md_boundary)9;
  CHECK(sqw_md_new(&q, &md, &err) == SQW_EINVAL && strstr(err.message, "boundary"),
        "boundary: %s", err.message);
  q = p, q.boundary = SQW_MD_PERIODIC;
  CHECK(sqw_md_new(&q, &md, &err) == SQW_EINVAL && strstr(err.message, "gammadot"),
        "periodic with shear: %s", err.message);
  q = p, q.e = 1;
  CHECK(sqw_md_new(&q, &md, &err) == SQW_EINVAL && strstr(err.message, "T0"),
        "e = 1 without T0: %s", err.message);
  q = p, q.eps = 0.5;
  CHECK(sqw_md_new(&q, &md, &err) == SQW_EINVAL && strstr(err.message, "eps"),
        "eps: %s", err.message);
  CHECK(md == NULL, "no output on failure");
  CHECK(sqw_md_new(NULL, &md, NULL) == SQW_EINVAL, "NULL params");

  q = p, q.cells = 3, q.T0 = 1;
  md = make(&q);
  if (!md) return;
  CHECK(sqw_md_advance(md, -1, 10, &err) == SQW_EINVAL && strstr(err.message, "t_end"),
        "negative time: %s", err.message);
  CHECK(sqw_md_advance(md, NAN, 10, &err) == SQW_EINVAL, "NaN time");
  CHECK(sqw_md_advance(md, 1e9, 1000, &err) == SQW_ERANGE, "event budget: %s",
        err.message);
  CHECK(sqw_md_advance(md, INFINITY, 500, &err) == SQW_OK, "by a number of events");
  sqw_md_window w;
  sqw_md_window_reset(md);
  CHECK(sqw_md_window_get(md, &w, &err) == SQW_EINVAL, "empty window");
  /* an overlap planted by hand is reported, not followed */
  md_part *a = &md->part[0], *b = &md->part[1];
  for (int d = 0; d < 3; d++) b->r[d] = a->r[d] + a->v[d] * (md->now - a->t) + 0.3 * (d == 0),
                              b->v[d] = a->v[d];
  b->t = md->now;
  md_cell_remove(md, 1);
  if (md->ev[1].icell >= 0) md_image_remove(md, 1);
  md_cell_file(md, 1);
  CHECK(md_predict(md, 1, &err) == SQW_ENOCONV && strstr(err.message, "overlap"),
        "overlap: %s", err.message);
  sqw_md_free(md);

  /* inelastic collapse: a dense, very inelastic gas cools into clusters
   * whose core-hit rate diverges; the guard stops it */
  q = p, q.cells = 3, q.phi = 0.3, q.e = 0.05, q.eps = 0, q.gammadot = 0, q.T0 = 1;
  q.boundary = SQW_MD_PERIODIC;
  md = make(&q);
  if (!md) return;
  int st = sqw_md_advance(md, 1e6, 50000000, &err);
  CHECK(st == SQW_ENOCONV && strstr(err.message, "collapse"), "collapse: %d %s", st,
        err.message);
  sqw_md_free(md);
}

/* Two simulations in two threads: each bitwise equal to its sequential
 * run (no shared state).  `make check-tsan` runs this suite. */
typedef struct tjob { sqw_md_params p; double x[6 * 108]; int st; } tjob;

static void *tmain(void *v) {
  tjob *j = v;
  sqw_md *md = NULL;
  j->st = sqw_md_new(&j->p, &md, NULL);
  if (!j->st) j->st = sqw_md_advance(md, 20, MD_TEST_BUDGET, NULL);
  if (!j->st) sqw_md_state_get(md, j->x, j->x + 3 * 108, NULL);
  sqw_md_free(md);
  return NULL;
}

void suite_md_threads(void) {
  static tjob seq[2], par[2];
  for (int j = 0; j < 2; j++) {
    sqw_md_params_default(&seq[j].p);
    seq[j].p.cells = 3, seq[j].p.phi = 0.05, seq[j].p.T0 = 3, seq[j].p.seed = 5 + j;
    seq[j].p.gammadot = 0.1 + 0.1 * j;
    par[j].p = seq[j].p;
    tmain(&seq[j]);
  }
  pthread_t th[2];
  for (int j = 0; j < 2; j++) pthread_create(&th[j], NULL, tmain, &par[j]);
  for (int j = 0; j < 2; j++) pthread_join(th[j], NULL);
  for (int j = 0; j < 2; j++) {
    CHECK(seq[j].st == SQW_OK && par[j].st == SQW_OK, "thread %d status", j);
    CHECK(memcmp(seq[j].x, par[j].x, sizeof seq[j].x) == 0,
          "thread %d differs from its sequential run", j);
  }
}

/* Block averaging: exact small cases, then iid and block-correlated
 * samples from the engine's own generator, whose true errors are known. */
static void block_mean(void) {
  double m, e, two[2] = {1, 4}, c[64];
  CHECK(sqw_md_block_mean(two, 2, &m, &e, NULL) == SQW_OK && m == 2.5 && fabs(e - 1.5) < 1e-15,
        "two samples: mean %g err %g", m, e);
  for (int i = 0; i < 64; i++) c[i] = 3;
  CHECK(sqw_md_block_mean(c, 64, &m, &e, NULL) == SQW_OK && m == 3 && e == 0, "constant");
  CHECK(sqw_md_block_mean(c, 1, &m, &e, NULL) == SQW_EINVAL, "one sample");
  /* non-finite samples, and ones whose squares overflow, are refused by
   * name (they gave SQW_OK with a mean or error of nan or inf) */
  {
    double bad[4][4] = {{1, NAN, 2, 3}, {1, INFINITY, 2, 3}, {1e300, -1e300, 1e300, 1},
                        {1.7e308, 1.7e308, 1, 1}};
    int where[4] = {1, 1, 0, 0};
    for (int k = 0; k < 4; k++) {
      sqw_error E = {0};
      m = e = -7;
      int st = sqw_md_block_mean(bad[k], 4, &m, &e, &E);
      CHECK(st == SQW_EINVAL && strcmp(E.param, "x") == 0 && E.index == where[k] && m == -7 &&
                e == -7,
            "block mean of bad series %d: status %d param '%s' index %lld", k, st, E.param,
            (long long)E.index);
    }
  }
  enum { N = 1 << 14 };
  static double x[N], y[N];
  md_rng r;
  md_rng_seed(&r, 3);
  for (int i = 0; i < N; i++) x[i] = md_rng_normal(&r);
  /* scale-free: samples of 1e-200 have the error of 1 times 1e-200 (their
   * squares underflowed: err = 0 with SQW_OK) */
  {
    double e1, es, m1, ms;
    for (int i = 0; i < N; i++) y[i] = 1e-200 * x[i];
    sqw_md_block_mean(x, N, &m1, &e1, NULL);
    CHECK(sqw_md_block_mean(y, N, &ms, &es, NULL) == SQW_OK && fabs(es / 1e-200 / e1 - 1) < 1e-12,
          "block mean at 1e-200: err %g, at 1: %g", es, e1);
  }
  for (int i = 0; i < N; i++) y[i] = x[i / 16]; /* 1024 independent values, each 16 times */
  sqw_md_block_mean(x, N, &m, &e, NULL);
  /* the largest of the levels with >= 16 blocks: each estimate has
   * relative noise 1/sqrt(2 (nb - 1)) <= 18 %; measured 1.17 and 1.20
   * times the true error */
  CHECK(e > 0.95 / sqrt(N) && e < 1.25 / sqrt(N), "iid: err %g, want ~%g", e, 1 / sqrt(N));
  sqw_md_block_mean(y, N, &m, &e, NULL);
  CHECK(e > 0.95 / sqrt(N / 16) && e < 1.25 / sqrt(N / 16), "blocks of 16: err %g, want ~%g", e,
        1 / sqrt(N / 16));
}

/* T0 and gammadot whose velocities or energies over- or underflow are
 * refused with the parameter named; every success has finite numbers. */
static void scales(void) {
  sqw_md_params p;
  sqw_md_params_default(&p);
  p.cells = 3;
  sqw_error err = {0};
  sqw_md *md = NULL;
  const struct { double T0, g; const char *name; int code; } c[] = {
      {1e308, 0.1, "T0", SQW_EINVAL},     /* K = 1.5 N T0 overflows      */
      {1e290, 0.1, "T0", SQW_EINVAL},     /* above SQW_T_MAX: t would not move */
      {1e-320, 0.1, "T0", SQW_EINVAL},    /* subnormal: sqrt(T0) loses bits */
      {1e-300, 0.1, "T0", SQW_EINVAL},    /* below SQW_T_MIN: the series of T underflow */
      {NAN, 1e-300, "gammadot", SQW_EINVAL}, /* below SQW_MD_GAMMADOT_MIN: eta leaves the series' range */
      {NAN, 1e200, "gammadot", SQW_EINVAL},  /* the flow gammadot L overflows */
      {1, 1e160, "gammadot", SQW_EINVAL},
  };
  for (size_t j = 0; j < sizeof c / sizeof c[0]; j++) {
    sqw_md_params q = p;
    q.T0 = c[j].T0, q.gammadot = c[j].g;
    err.message[0] = 0;
    int st = sqw_md_new(&q, &md, &err);
    CHECK(st == c[j].code && strstr(err.message, c[j].name) && md == NULL,
          "T0 %g gammadot %g: status %d (want %d), %s", c[j].T0, c[j].g, st, c[j].code,
          err.message);
  }
  /* the edges that are accepted give finite energies */
  const double ok[][2] = {{SQW_T_MAX, 0.1}, {SQW_T_MIN, 0.1}, {NAN, SQW_MD_GAMMADOT_MIN}};
  for (size_t j = 0; j < sizeof ok / sizeof ok[0]; j++) {
    sqw_md_params q = p;
    q.T0 = ok[j][0], q.gammadot = ok[j][1];
    int st = sqw_md_new(&q, &md, &err);
    CHECK(st == SQW_OK, "T0 %g gammadot %g: %s", ok[j][0], ok[j][1], err.message);
    if (st) continue;
    sqw_md_energy E;
    CHECK(sqw_md_energy_get(md, &E, NULL) == SQW_OK && isfinite(E.K) && E.K > 0,
          "T0 %g: K = %g", ok[j][0], E.K);
    sqw_md_info f;
    sqw_md_info_get(md, &f, NULL);
    CHECK(f.T0 >= DBL_MIN && isfinite(f.T0), "resolved T0 %g", f.T0);
    sqw_md_free(md);
    md = NULL;
  }
  /* md accepts lambda and phi the theory does not: the default T0 (the
   * theory's Bagnold T) is then refused naming md's parameter, and a
   * given T0 runs */
  const struct { double lambda, phi; const char *name, *range; } th[] = {
      {1.5, 0.5, "phi", "phi < 0.5"},
      {1.2, 0.6, "phi", "phi < 0.5"},
  };
  for (size_t j = 0; j < sizeof th / sizeof th[0]; j++) {
    sqw_md_params q = p;
    q.lambda = th[j].lambda, q.phi = th[j].phi, q.cells = 4;
    err.message[0] = 0;
    int st = sqw_md_new(&q, &md, &err);
    CHECK(st == SQW_EINVAL && md == NULL && strcmp(err.param, th[j].name) == 0 &&
              strstr(err.message, th[j].range) && strstr(err.message, "give T0"),
          "lambda %.17g phi %g, default T0: %d %s", th[j].lambda, th[j].phi, st, err.message);
    q.T0 = 2;
    st = sqw_md_new(&q, &md, &err);
    CHECK(st == SQW_OK, "lambda %.17g phi %g T0 2: %s", th[j].lambda, th[j].phi, err.message);
    sqw_md_free(md);
    md = NULL;
  }
  /* lambda does not enter Bagnold's T: any md lambda (below the theory's
   * SQW_LAMBDA_MIN too, hard spheres or the well) takes the default T0,
   * the same as lambda 1.5's */
  sqw_md_info f0;
  sqw_md_params q0 = p;
  q0.cells = 4;
  CHECK_OK(sqw_md_new(&q0, &md, &err));
  sqw_md_info_get(md, &f0, NULL);
  sqw_md_free(md);
  md = NULL;
  const double lams[] = {nextafter(1, 2), 1.00005, 1.2, 2};
  for (size_t j = 0; j < 2 * sizeof lams / sizeof lams[0]; j++) {
    sqw_md_params q = q0;
    q.lambda = lams[j / 2], q.eps = (double)(j % 2);
    int st = sqw_md_new(&q, &md, &err);
    sqw_md_info f;
    if (st == SQW_OK) sqw_md_info_get(md, &f, NULL);
    CHECK(st == SQW_OK && f.T0 == f0.T0, "lambda %.17g eps %g, default T0: %d %s (T0 %.17g, %.17g)",
          q.lambda, q.eps, st, err.message, st ? NAN : f.T0, f0.T0);
    sqw_md_free(md);
    md = NULL;
  }
}

/* An elastic gas cannot collapse: dense and hot (core hits per
 * particle per t0, measured 1.13e4: more than collapse_hits = 1e4 per t0) it runs. */
static void no_false_collapse(void) {
  sqw_md_params p;
  sqw_md_params_default(&p);
  p.cells = 3, p.phi = 0.49, p.e = 1, p.eps = 0, p.gammadot = 0, p.T0 = 1e5;
  p.boundary = SQW_MD_PERIODIC;
  double t = 1.2 * md_test_scale() < 0.3 ? 0.3 : 1.2;
  sqw_md *md = make(&p);
  if (!md) return;
  sqw_error err = {0};
  int st = sqw_md_advance(md, t, MD_TEST_BUDGET, &err);
  sqw_md_info f;
  sqw_md_info_get(md, &f, NULL);
  double per = 2.0 * (double)f.events[SQW_MD_EV_CORE] / (double)f.n / t;
  CHECK(st == SQW_OK, "elastic dense gas: %d %s", st, err.message);
  CHECK(t < 1 || per > 1.05e4, "core hits per particle per t0: %g (more than the old\n        per-t0 guard allowed)", per);
  sqw_md_free(md);
}

/* A graze: |r| just below 1 and b = r.v just below 0 while the same v.n
 * computed from n = r/|r| is >= 0.  The predicted core hit (dt = 0, the
 * root clamped) must execute, not be skipped and predicted again forever;
 * a finite budget makes the old loop fail as SQW_ERANGE. */
static int graze_case(sqw_md *md, md_rng *g) {
  double L = md->L, c[3] = {L / 2, 0, L / 2};
  for (int tries = 0; tries < 200000; tries++) {
    double u[3], w[3], s = 0, uw = 0;
    for (int d = 0; d < 3; d++) u[d] = md_rng_normal(g), s += u[d] * u[d];
    for (int d = 0; d < 3; d++) u[d] *= (1 - 1e-13) / sqrt(s);
    for (int d = 0; d < 3; d++) w[d] = md_rng_normal(g), uw += u[d] * w[d];
    for (int d = 0; d < 3; d++) w[d] -= uw / (1 - 2e-13) * u[d]; /* about tangent */
    for (int j = 0; j < 2; j++) {
      md_part *q = &md->part[j];
      md_cell_remove(md, j);
      if (md->ev[j].icell >= 0) md_image_remove(md, j);
      for (int d = 0; d < 3; d++)
        q->r[d] = c[d] - (j ? u[d] : 0), q->v[d] = (j ? -0.5 : 0.5) * w[d];
      q->t = md->now;
      md->ev[j].coll++; /* the others' predictions with j are void */
      md_cell_file(md, j);
    }
    double r[3], v[3], rn2 = 0, b = 0, vn = 0;
    md_pair_sep(md, 0, 1, r, v);
    for (int d = 0; d < 3; d++) rn2 += r[d] * r[d], b += r[d] * v[d];
    for (int d = 0; d < 3; d++) vn += v[d] * (r[d] / sqrt(rn2));
    if (rn2 < 1 && b < 0 && vn >= 0) return 1;
  }
  return 0;
}

static void graze(void) {
  sqw_md_params p;
  sqw_md_params_default(&p);
  p.cells = 1, p.phi = 1e-3, p.e = 1, p.eps = 0, p.gammadot = 0, p.T0 = 1;
  p.boundary = SQW_MD_PERIODIC;
  sqw_md *md = make(&p);
  if (!md) return;
  md_rng g;
  md_rng_seed(&g, 99);
  int found = graze_case(md, &g);
  CHECK(found, "no graze with b < 0 <= v.n found");
  if (found) {
    sqw_error err = {0};
    CHECK(md_predict(md, 0, &err) == SQW_OK && md_predict(md, 1, &err) == SQW_OK,
          "predict: %s", err.message);
    int st = sqw_md_advance(md, md->now + 1e-6, 1000, &err);
    CHECK(st == SQW_OK, "graze: %d %s", st, err.message);
    sqw_md_info f;
    sqw_md_info_get(md, &f, NULL);
    CHECK(f.events[SQW_MD_EV_CORE] >= 1, "the grazing hit was executed");
  }
  sqw_md_free(md);
}

/* A well exit that finds the pair moving inward (b <= 0) changes nothing
 * and is counted as stale, not as a bounce. */
static void exit_noop(void) {
  sqw_md_params p;
  sqw_md_params_default(&p);
  p.cells = 1, p.phi = 1e-3, p.e = 1, p.gammadot = 0, p.T0 = 1;
  p.boundary = SQW_MD_PERIODIC;
  sqw_md *md = make(&p);
  if (!md) return;
  double L = md->L;
  for (int j = 0; j < 2; j++) {
    md_part *q = &md->part[j];
    md_cell_remove(md, j);
    if (md->ev[j].icell >= 0) md_image_remove(md, j);
    q->r[0] = L / 2 + 1.2 * j, q->r[1] = 0, q->r[2] = L / 2;
    q->v[0] = j ? -0.5 : 0.5, q->v[1] = 0.1, q->v[2] = 0; /* approaching */
    q->t = md->now;
    md->ev[j].coll++;
    md_cell_file(md, j);
  }
  sqw_error err = {0};
  CHECK(md_capture(md, 0, 1, &err) == SQW_OK, "capture: %s", err.message);
  sqw_md_info a, b;
  sqw_md_info_get(md, &a, NULL);
  double v0[2][3];
  memcpy(v0[0], md->part[0].v, sizeof v0[0]);
  memcpy(v0[1], md->part[1].v, sizeof v0[1]);
  CHECK(md_pair_event(md, 0, 1, MD_EXIT, &err) == SQW_OK, "exit: %s", err.message);
  sqw_md_info_get(md, &b, NULL);
  CHECK(b.events[SQW_MD_EV_BOUNCE] == a.events[SQW_MD_EV_BOUNCE] &&
            b.events[SQW_MD_EV_ESCAPE] == a.events[SQW_MD_EV_ESCAPE],
        "an inward exit counted as a bounce or an escape");
  CHECK(b.events[SQW_MD_EV_STALE] == a.events[SQW_MD_EV_STALE] + 1, "counted as stale");
  CHECK(memcmp(v0[0], md->part[0].v, sizeof v0[0]) == 0 &&
            memcmp(v0[1], md->part[1].v, sizeof v0[1]) == 0,
        "an inward exit changed the velocities");
  CHECK(md->inside == 1, "still captured: %zu", md->inside);
  sqw_md_free(md);
}

/* Memory is O(N) at every phi the API accepts: 4 particles at phi = 1e-9
 * (L ~ 1.3e3 lambda: 2e9 cells of width lambda) and at 1e-12 take a few kB,
 * and bytes per particle at fixed N do not grow as phi falls. */
static void memory(void) {
  const double phis[] = {1e-12, 1e-9, 1e-3, 0.01, 0.1};
  for (int big = 0; big < 2; big++) {
    double most = 0;
    for (size_t j = 0; j < sizeof phis / sizeof phis[0]; j++) {
      sqw_md_params p;
      sqw_md_params_default(&p);
      p.cells = big ? 10 : 1, p.phi = phis[j], p.T0 = 1, p.gammadot = 0;
      p.boundary = SQW_MD_PERIODIC;
      if (!big && phis[j] > 1e-3) continue; /* 4 particles: too few cells */
      sqw_md *md = make(&p);
      if (!md) continue;
      sqw_md_info f;
      sqw_md_info_get(md, &f, NULL);
      CHECK(sqw_md_advance(md, 1, 1000000, NULL) == SQW_OK, "phi %g runs", phis[j]);
      double per = (double)f.bytes / (double)f.n;
      most = fmax(most, per);
      if (!big) CHECK(f.bytes < 100000, "4 particles at phi %g: %zu bytes", phis[j], f.bytes);
      sqw_md_free(md);
    }
    /* measured 292 B (N = 4000, lambda = 1.5: 128 of them the captured
     * lists); the sizeof of the simulation adds 1 kB to N = 4 */
    if (big) CHECK(most <= 300, "N = 4000: %g bytes per particle at worst", most);
  }
}

/* The cell width (md_init.c, cell_count): within its bounds at every phi,
 * the least width where the gas is dense or the well's events dominate
 * (the paper's system: 1 x lambda, measured fastest), and at low density
 * the closed form of the crossing-dominated limit, w^3 = MD_CROSSING_COST
 * / (18 n), which the pair events shift by n^(2/3) (0.2 % at phi = 1e-5). */
static void cell_rule(void) {
  const double phis[] = {1e-9, 1e-6, 1e-3, 0.005, 0.01, 0.03, 0.1, 0.3};
  for (int hs = 0; hs < 2; hs++)
    for (size_t j = 0; j < sizeof phis / sizeof phis[0]; j++) {
      sqw_md_params p;
      sqw_md_params_default(&p);
      p.cells = 6, p.phi = phis[j], p.T0 = 1, p.gammadot = 0, p.boundary = SQW_MD_PERIODIC;
      if (hs) p.eps = 0, p.e = 1;
      sqw_md *md = make(&p);
      if (!md) continue;
      double range = hs ? 1 : p.lambda, w = md->cell_side;
      CHECK(md->nc >= 4 && md->nc <= MD_NC_MAX && w >= range * (1 - 1e-12) &&
                (double)md->ncells <= fmax((double)MD_CELLS_PER_PARTICLE * (double)md->n, 64),
            "%s, phi %g: nc %d, width %g", hs ? "hard spheres" : "square well", phis[j], md->nc, w);
      if (phis[j] >= 0.1)
        CHECK(md->nc == (int)floor(md->L / range), "phi %g: dense, least width: nc %d, L/range %g",
              phis[j], md->nc, md->L / range);
      sqw_md_free(md);
    }
  /* the paper's system at its sizes keeps the least width */
  const int cells[] = {5, 7, 14, 28};
  for (int j = 0; j < 4; j++) {
    sqw_md_params p;
    sqw_md_params_default(&p);
    p.cells = cells[j];
    sqw_md *md = make(&p);
    if (!md) continue;
    CHECK(md->nc == (int)floor(md->L / p.lambda), "paper's system, N %zu: nc %d, L/lambda %g",
          md->n, md->nc, md->L / p.lambda);
    sqw_md_free(md);
  }
  /* hard spheres at phi = 0.01 (N = 4000): wider than the least width */
  sqw_md_params p;
  sqw_md_params_default(&p);
  p.cells = 10, p.phi = 0.01, p.eps = 0, p.e = 1, p.T0 = 1, p.gammadot = 0;
  p.boundary = SQW_MD_PERIODIC;
  sqw_md *md = make(&p);
  if (md) {
    CHECK(md->cell_side > 1.5 && md->cell_side < 2.5, "hard spheres, phi 0.01: width %g",
          md->cell_side);
    sqw_md_free(md);
  }
  /* the low-density limit, N = 32000 at phi = 1e-5: within a cell step */
  p.cells = 20, p.phi = 1e-5;
  md = make(&p);
  if (md) {
    double n = (double)md->n / (md->L * md->L * md->L), w = cbrt(MD_CROSSING_COST / (18 * n));
    CHECK(fabs(md->nc - md->L / w) < 1 + 0.01 * md->L / w,
          "phi 1e-5: nc %d, L/w %g (w = %g, the crossing-dominated limit)", md->nc, md->L / w, w);
    sqw_md_free(md);
  }
}

/* The one name table: every kind round-trips, nothing else parses, and
 * the words are the documented ones (docs/md.md, snapshot boundary=). */
static void boundary_names(void) {
  const char *want[] = {"lees-edwards", "periodic", "walls"};
  const sqw_md_boundary kinds[] = {SQW_MD_LEES_EDWARDS, SQW_MD_PERIODIC, SQW_MD_WALLS};
  for (int k = 0; k < 3; k++) {
    const char *n = sqw_md_boundary_name(kinds[k]);
    sqw_md_boundary b = (sqw_md_boundary)-1;
    CHECK(n && strcmp(n, want[k]) == 0, "name of kind %d: %s", k, n ? n : "(null)");
    CHECK(sqw_md_boundary_parse(want[k], &b, NULL) == SQW_OK && b == kinds[k], "parse %s", want[k]);
  }
  CHECK(sqw_md_boundary_name((sqw_md_boundary)3) == NULL &&
            sqw_md_boundary_name((sqw_md_boundary)-1) == NULL,
        "no name for a value that is not a kind");
  const char *bad[] = {"Lees-Edwards", "wall", "", "periodic ", "lees-edwards\n"};
  for (int k = 0; k < 5; k++) {
    sqw_error err = {0};
    sqw_md_boundary b = SQW_MD_WALLS;
    CHECK(sqw_md_boundary_parse(bad[k], &b, &err) == SQW_EINVAL && b == SQW_MD_WALLS &&
              strcmp(err.param, "boundary") == 0 && strstr(err.message, "periodic"),
          "refuse '%s': %s", bad[k], err.message);
  }
  sqw_error err = {0};
  sqw_md_boundary b;
  CHECK(sqw_md_boundary_parse(NULL, &b, &err) == SQW_EINVAL && strcmp(err.param, "boundary") == 0,
        "NULL name: %s", err.message);
  CHECK(sqw_md_boundary_parse("walls", NULL, &err) == SQW_EINVAL, "NULL out");
  /* the shear property against what the engine does with each kind: none
   * refuses a shear rate, driven measures the rate the gas takes */
  CHECK(sqw_md_boundary_shear((sqw_md_boundary)3) == -1, "no shear kind for a non-kind");
  for (int k = 0; k < 3; k++) {
    int sh = sqw_md_boundary_shear(kinds[k]);
    sqw_md_params p;
    sqw_md_params_default(&p);
    p.cells = 3, p.boundary = kinds[k], p.T0 = 50, p.gammadot = 0.5;
    if (kinds[k] == SQW_MD_WALLS) p.phi = 0.005;
    sqw_md *md = NULL;
    sqw_error e2 = {0};
    int st = sqw_md_new(&p, &md, &e2);
    CHECK((sh == SQW_MD_SHEAR_NONE) == (st == SQW_EINVAL && strcmp(e2.param, "gammadot") == 0),
          "%s: shear kind %d, gammadot 0.5 gives %d %s", want[k], sh, st, e2.message);
    if (st == SQW_OK) {
      sqw_md_sample smp;
      CHECK_OK(sqw_md_sample_next(md, &p, 2, 0, NULL, &smp, &e2));
      CHECK((sh == SQW_MD_SHEAR_DRIVEN) == (smp.gammadot_bulk != p.gammadot) &&
                (sh == SQW_MD_SHEAR_IMPOSED || sh == SQW_MD_SHEAR_DRIVEN),
            "%s: shear kind %d, bulk rate %g at gammadot %g", want[k], sh, smp.gammadot_bulk,
            p.gammadot);
    }
    sqw_md_free(md);
  }
  /* the one boundary -> cluster geometry map */
  const double L[3] = {10, 11, 12};
  sqw_cluster_box box;
  CHECK_OK(sqw_md_boundary_box(SQW_MD_LEES_EDWARDS, L, 3.5, &box, NULL));
  CHECK(box.L[0] == 10 && box.L[1] == 11 && box.L[2] == 12 && box.shift == 3.5 && box.periodic_y == 1,
        "LE box");
  CHECK_OK(sqw_md_boundary_box(SQW_MD_PERIODIC, L, 3.5, &box, NULL));
  CHECK(box.shift == 0 && box.periodic_y == 1, "periodic box: no offset");
  CHECK_OK(sqw_md_boundary_box(SQW_MD_WALLS, L, 3.5, &box, NULL));
  CHECK(box.shift == 0 && box.periodic_y == 0, "walls box: no image in y");
  CHECK(sqw_md_boundary_box((sqw_md_boundary)7, L, 0, &box, &err) == SQW_EINVAL &&
            strcmp(err.param, "boundary") == 0,
        "box of a kind that is not one: %s", err.message);
  /* the params check uses the same table */
  sqw_md_params p;
  sqw_md_params_default(&p);
  p.boundary = (sqw_md_boundary)3;
  CHECK(sqw_md_params_check(&p, &err) == SQW_EINVAL && strcmp(err.param, "boundary") == 0,
        "params with boundary 3: %s", err.message);
}

/* Renumbering (md_renumber.c) is a relabelling: the same seed with
 * renumbering off and with a renumbering every few dozen events gives
 * bitwise the same run.  Compared at the end of each of several advances:
 * the public state, info, energy, window and profile (memcmp), and, per
 * original particle, its record, events and captured partners (by
 * original number) inside the engine. */
static int same_particle(const sqw_md *a, const sqw_md *b, int32_t k) {
  int32_t i = a->slot[k], j = b->slot[k];
  const md_part *p = &a->part[i], *q = &b->part[j];
  const md_event *e = &a->ev[i], *f = &b->ev[j];
  const md_guard *g = &a->guard[i], *h = &b->guard[j];
  if (memcmp(p->r, q->r, sizeof p->r) || memcmp(p->v, q->v, sizeof p->v) ||
      memcmp(&p->t, &q->t, sizeof p->t) || p->cell != q->cell || e->coll != f->coll ||
      e->where != f->where || memcmp(e->ci, f->ci, sizeof e->ci) || e->icell != f->icell ||
      e->pkind != f->pkind || e->xkind != f->xkind || g->hits != h->hits ||
      memcmp(&g->hit_t0, &h->hit_t0, sizeof g->hit_t0) ||
      memcmp(&e->tp, &f->tp, sizeof e->tp) || memcmp(&e->tx, &f->tx, sizeof e->tx) ||
      e->pcoll != f->pcoll || (e->partner < 0) != (f->partner < 0) ||
      (e->partner >= 0 && a->id[e->partner] != b->id[f->partner]) || a->ncap[i] != b->ncap[j])
    return 0;
  for (int c = 0; c < a->ncap[i]; c++) /* the same partners in the same order */
    if (a->id[a->cap[(size_t)i * a->maxcap + c]] != b->id[b->cap[(size_t)j * b->maxcap + c]])
      return 0;
  return 1;
}

static void renumber_case(const char *what, const sqw_md_params *p, double t_end, int runs) {
  sqw_md *a = make(p), *b = make(p);
  if (!a || !b) {
    sqw_md_free(a);
    sqw_md_free(b);
    return;
  }
  CHECK((a->bshift > 0) == runs, "%s: list heads per run of %d cells", what, 1 << a->bshift);
  size_t n = a->n;
  a->renumber_every = 0; /* never */
  b->renumber_every = b->renumber_left = 37;
  double *sa = calloc(12 * n, sizeof *sa), *sb = sa + 6 * n;
  int chunks = 8, bad = 0;
  uint64_t ev = 0;
  for (int c = 1; c <= chunks && !bad; c++) {
    double t = t_end * c / chunks;
    if (run(a, t) || run(b, t)) break;
    sqw_md_state_get(a, sa, sa + 3 * n, NULL);
    sqw_md_state_get(b, sb, sb + 3 * n, NULL);
    sqw_md_info fa, fb;
    sqw_md_energy ea, eb;
    sqw_md_window wa, wb;
    double pa[2 * 8], pb[2 * 8];
    sqw_md_info_get(a, &fa, NULL), sqw_md_info_get(b, &fb, NULL);
    sqw_md_energy_get(a, &ea, NULL), sqw_md_energy_get(b, &eb, NULL);
    sqw_md_window_get(a, &wa, NULL), sqw_md_window_get(b, &wb, NULL);
    sqw_md_profile_get(a, 8, pa, pa + 8, NULL), sqw_md_profile_get(b, 8, pb, pb + 8, NULL);
    bad += memcmp(sa, sb, 6 * n * sizeof *sa) != 0;
    bad += 2 * (memcmp(&fa, &fb, sizeof fa) != 0);
    bad += 4 * (memcmp(&ea, &eb, sizeof ea) != 0);
    bad += 8 * (memcmp(&wa, &wb, sizeof wa) != 0);
    bad += 16 * (memcmp(pa, pb, sizeof pa) != 0);
    for (size_t k = 0; k < n && !bad; k++) bad += 32 * !same_particle(a, b, (int32_t)k);
    CHECK(!bad, "%s: renumbered run differs at t = %g (what: %d)", what, t, bad);
    ev = 0;
    for (int k = 0; k < SQW_MD_EV_KINDS; k++) ev += fa.events[k];
  }
  size_t moved = 0;
  for (size_t i = 0; i < n; i++) moved += b->id[i] != (int32_t)i;
  /* the comparison means something only if the numbers did change, often */
  CHECK(b->renumbers >= 100 && moved > n / 2 && a->renumbers == 0,
        "%s: %llu renumberings (%zu of %zu particles moved), %llu events", what,
        (unsigned long long)b->renumbers, moved, n, (unsigned long long)ev);
  free(sa);
  sqw_md_free(a);
  sqw_md_free(b);
}

static void renumber(void) {
  sqw_md_params p;
  sqw_md_params_default(&p);
  /* the paper's phi: 14 cells per particle, a list head per 8 cells; at
   * phi = 0.05 per 2; hard spheres at phi = 0.1 one per cell */
  p.cells = 5, p.e = 0.95, p.gammadot = 0.2, p.T0 = 4;
  renumber_case("Lees-Edwards, square well, phi 0.01", &p, 40, 1);
  p.phi = 0.05;
  renumber_case("Lees-Edwards, square well, phi 0.05", &p, 15, 1);
  p.boundary = SQW_MD_WALLS, p.wall = SQW_MD_WALL_PRINTED;
  renumber_case("walls (printed), square well", &p, 15, 1);
  p.wall = SQW_MD_WALL_BOUNCE_BACK;
  renumber_case("walls (bounce-back), square well", &p, 15, 1);
  sqw_md_params_default(&p);
  p.cells = 5, p.eps = 0, p.e = 1, p.gammadot = 0, p.T0 = 1, p.phi = 0.1;
  p.boundary = SQW_MD_PERIODIC;
  renumber_case("periodic, hard spheres", &p, 10, 0);
  p.boundary = SQW_MD_LEES_EDWARDS, p.e = 0.9, p.gammadot = 0.3;
  renumber_case("Lees-Edwards, hard spheres", &p, 10, 0);
}

/* The engine counts what each event turned out to be (md_outcome) under
 * one public kind (md_outcome_kind): every outcome has a public kind, every
 * public kind is fed, and only the two bookkeeping kinds merge outcomes (a
 * graze and an outdated partner are both STALE; image and cell crossings
 * are both CELL).  Each kind of the dynamics has exactly one outcome, so an
 * entry left out of the table (0, SQW_MD_EV_CORE) fails here.  That each
 * executed event counts exactly once, under the kind whose rule it obeyed,
 * is md_exact's event-by-event check. */
static void event_kinds(void) {
  int feeds[SQW_MD_EV_KINDS] = {0}, bad = 0;
  for (int o = 0; o < MD_OUTCOMES; o++) {
    int k = md_outcome_kind[o];
    if (k >= SQW_MD_EV_KINDS) bad++;
    else feeds[k]++;
  }
  CHECK(bad == 0, "%d outcomes map past SQW_MD_EV_KINDS", bad);
  for (int k = 0; k < SQW_MD_EV_KINDS; k++) {
    int merged = k == SQW_MD_EV_STALE || k == SQW_MD_EV_CELL;
    CHECK(merged ? feeds[k] == 2 : feeds[k] == 1, "public kind %d is fed by %d outcomes", k,
          feeds[k]);
  }
  CHECK(md_outcome_kind[MD_OUT_GRAZE] == SQW_MD_EV_STALE &&
            md_outcome_kind[MD_OUT_OUTDATED] == SQW_MD_EV_STALE &&
            md_outcome_kind[MD_OUT_IMAGE] == SQW_MD_EV_CELL &&
            md_outcome_kind[MD_OUT_CELL] == SQW_MD_EV_CELL,
        "the merged outcomes are filed under STALE and CELL");
}

/* md_bc_wrap_sep (every pair separation) against x - L rint(x / L), the
 * expression it stands for, bitwise: on random separations out to
 * +-2.5 L (under Lees-Edwards dx is shifted by D < L first) and on the hard
 * ones, +-L/2 and their neighbours, +-L and 0. */
static void wrap_sep(void) {
  md_rng g;
  md_rng_seed(&g, 2112);
  long bad = 0, n = 0;
  for (int k = 0; k < 20000; k++) {
    double L = 4 + 400 * md_rng_uniform(&g), h = L / 2;
    double ys[] = {h, -h, nextafter(h, 0), nextafter(h, L), nextafter(-h, 0),
                   nextafter(-h, -L), (5 * md_rng_uniform(&g) - 2.5) * L,
                   (md_rng_uniform(&g) - 0.5) * L, L, -L, 0};
    for (size_t j = 0; j < sizeof ys / sizeof ys[0]; j++, n++) {
      double a = md_bc_wrap_sep(ys[j], L, h), b = ys[j] - L * rint(ys[j] / L);
      if (memcmp(&a, &b, sizeof a)) bad++;
    }
  }
  CHECK(bad == 0, "md_bc_wrap_sep differs from x - L rint(x/L) in %ld of %ld cases", bad, n);
}

/* The trajectory pinned: FNV-1a 64 of the final positions and velocities
 * (sqw_md_state_get, bytes in that order) and the events of every kind
 * (sqw_md_info) of four runs of N = 500, as the
 * tree before the particle record was split (0.5.2, 6a2be7d) computed them
 * with the Makefile's flags on x86-64 and glibc's libm.  A change of the
 * engine's layout or of the order of its loops must leave these bits; one
 * that changes the arithmetic (a new formula, another event order at equal
 * times) changes them, and is then to be justified and the pins renewed.
 * Each is run with renumbering off and with one every 37 events (the same
 * bits: a renumbering is a relabelling).  The hard spheres at phi = 0.01
 * were pinned anew in the fifth pass (cell_count: 16 cells per side, not
 * 25; the crossings, and so the event order, are the new grid's): its pin
 * is what the tree before (e6b6571) computes with cell_width = 1.8557,
 * which gives the same 16 cells. */
static uint64_t fnv_bytes(const void *b, size_t n, uint64_t h) {
  const unsigned char *c = b;
  for (size_t i = 0; i < n; i++) h = (h ^ c[i]) * 1099511628211ULL;
  return h;
}
static void golden_case(const char *what, const sqw_md_params *p, double t, uint64_t want,
                        uint64_t want_events) {
  for (int renum = 0; renum < 2; renum++) {
    sqw_md *md = make(p);
    if (!md) return;
    md->renumber_every = md->renumber_left = renum ? 37 : 0;
    if (run(md, t)) {
      sqw_md_free(md);
      return;
    }
    size_t n = md->n;
    double *x = malloc(6 * n * sizeof *x);
    if (!x) {
      CHECK(0, "%s: out of memory", what);
      sqw_md_free(md);
      return;
    }
    sqw_md_state_get(md, x, x + 3 * n, NULL);
    uint64_t h = fnv_bytes(x, 6 * n * sizeof *x, 14695981039346656037ULL), ev = 0;
    sqw_md_info f;
    sqw_md_info_get(md, &f, NULL);
    for (int k = 0; k < SQW_MD_EV_KINDS; k++) ev += f.events[k]; /* stale ones too */
    CHECK(h == want && ev == want_events && (renum == 0 || md->renumbers > 100),
          "%s (renumbering %s, %llu renumberings): hash %016llx, %llu events; pinned %016llx, "
          "%llu events", what, renum ? "every 37 events" : "off",
          (unsigned long long)md->renumbers, (unsigned long long)h, (unsigned long long)ev,
          (unsigned long long)want, (unsigned long long)want_events);
    free(x);
    sqw_md_free(md);
  }
}
static void golden(void) {
  sqw_md_params p;
  sqw_md_params_default(&p); /* the paper's system: Lees-Edwards, square well */
  p.cells = 5;
  golden_case("Lees-Edwards, square well, phi 0.01, N 500", &p, 10, 0x7e0095315ba162f0ULL, 81337);
  p.boundary = SQW_MD_WALLS;
  golden_case("walls, square well, phi 0.01, N 500", &p, 10, 0xa3ec3b0ed26f46bfULL, 81758);
  p.eps = 0, p.e = 1, p.gammadot = 0, p.T0 = 1, p.boundary = SQW_MD_PERIODIC;
  golden_case("periodic, hard spheres, phi 0.01, N 500", &p, 100, 0x57d456bc3e1ae706ULL, 68041);
  p.phi = 0.1;
  golden_case("periodic, hard spheres, phi 0.1, N 500", &p, 20, 0xedc6a2f9019fe641ULL, 32571);
}

void suite_md(void) {
  wrap_sep();
  boundary_names();
  event_kinds();
  block_mean();
  conservation();
  energy_balance(SQW_MD_LEES_EDWARDS);
  energy_balance(SQW_MD_WALLS);
  audits();
  le_crossing();
  determinism();
  cell_size();
  errors();
  scales();
  no_false_collapse();
  graze();
  exit_noop();
  memory();
  cell_rule();
  renumber();
  golden();
}
