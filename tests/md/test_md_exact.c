/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test_md_exact.c - the MD engine replayed event by event against the
 * rules of docs/simulation.md, through the public API only.
 *
 * A small system is advanced one event at a time (sqw_md_advance with a
 * budget of one event); after each event the test reads the state and
 * checks, from its own implementation of the spec:
 *   - the collision rule of the event's kind (core hit: vn' = -e vn; well
 *     entry: vn' = -sqrt(vn^2 + 4 eps); escape: vn' = sqrt(vn^2 - 4 eps);
 *     bounce: vn' = -vn; wall: the printed rule v_x -> v_x +- U or the
 *     bounce-back rule v_x -> 2(+-U) - v_x, v_y -> -v_y; a Lees-Edwards
 *     wrap: v_x -> v_x -+ gammadot L), with the pair separation and
 *     relative velocity from the spec's Lees-Edwards images, and the
 *     contact distance (1 or lambda, or |y| = L/2 - 1/2 at a wall);
 *   - its own time integrals of S_ab = sum V_a V_b (Simpson's rule per
 *     flight, exact for the quadratic S_xx(t)), its own collisional
 *     virial sum dp_1 r_12, dissipation and wall momenta.
 * At the end the window's Pk, Pc, T, dT, eta, Pxy_wall and the energy
 * counters must equal those sums to round-off, and the replayed energy
 * balance must close.  Every advance has a budget of one event, so a broken
 * engine fails a check instead of hanging. */
#include <stdlib.h>
#include <string.h>

#include "harness.h"
#include "sqwell_md.h"

enum { XX, YY, ZZ, XY, XZ, YZ };

typedef struct replay {
  const char *name;
  size_t n;
  double L, g, e, eps, lam, U;
  int le, walls, printed;
  double *r0, *v0, *r1, *v1;
  double intS[6], W[6], diss, wall_dK, px_top, px_bot;
  double worst_rule, worst_contact; /* largest deviations seen */
  long seen[SQW_MD_EV_KINDS];
  long wraps, across; /* Lees-Edwards wraps, pair events across y = +-L/2 */
  int bad; /* failed checks of the event rules (reported once each kind) */
} replay;

/* S_ab of the peculiar velocities with positions propagated by tau from
 * the state (r, v) */
static void S_at(const replay *z, const double *r, const double *v, double tau, double S[6]) {
  memset(S, 0, 6 * sizeof *S);
  for (size_t i = 0; i < z->n; i++) {
    double y = r[3 * i + 1] + v[3 * i + 1] * tau;
    double V0 = v[3 * i] - z->g * y, V1 = v[3 * i + 1], V2 = v[3 * i + 2];
    S[XX] += V0 * V0, S[YY] += V1 * V1, S[ZZ] += V2 * V2;
    S[XY] += V0 * V1, S[XZ] += V0 * V2, S[YZ] += V1 * V2;
  }
}

static double K_of(const replay *z, const double *r, const double *v) {
  double S[6];
  S_at(z, r, v, 0, S);
  return 0.5 * (S[XX] + S[YY] + S[ZZ]);
}

/* the spec's pair separation (docs/simulation.md s.3), a - b at the clock */
static void sep(replay *z, size_t a, size_t b, double D, double dr[3], double dv[3]) {
  for (int d = 0; d < 3; d++) {
    dr[d] = z->r1[3 * a + d] - z->r1[3 * b + d];
    dv[d] = z->v0[3 * a + d] - z->v0[3 * b + d];
  }
  double L = z->L;
  if (z->le && fabs(dr[1]) > L / 2) z->across++;
  if (z->le) {
    if (dr[1] > L / 2) {
      dr[1] -= L, dr[0] -= D, dv[0] -= z->g * L;
    } else if (dr[1] < -L / 2) {
      dr[1] += L, dr[0] += D, dv[0] += z->g * L;
    }
  } else if (!z->walls) {
    dr[1] -= L * rint(dr[1] / L);
  }
  dr[0] -= L * rint(dr[0] / L);
  dr[2] -= L * rint(dr[2] / L);
}

static void rule_fail(replay *z, int kind, const char *what, double dev) {
  if (z->bad++ < 5)
    fprintf(stderr, "FAIL md_exact %s: event kind %d: %s (deviation %.3g)\n", z->name, kind,
            what, dev);
}

/* the pair event between a and b: the spec's change of vn, given vn */
static int pair_rule(replay *z, int kind, double vn, double *vn_new) {
  switch (kind) {
  case SQW_MD_EV_CORE: *vn_new = -z->e * vn; return vn < 0;
  case SQW_MD_EV_ENTRY: *vn_new = -sqrt(vn * vn + 4 * z->eps); return vn < 0;
  case SQW_MD_EV_ESCAPE: *vn_new = sqrt(vn * vn - 4 * z->eps); return vn > 0 && vn * vn > 4 * z->eps;
  default: /* bounce off the well edge: only without the energy to escape */
    *vn_new = -vn;
    return vn > 0 && vn * vn <= 4 * z->eps * (1 + 1e-12);
  }
}

static void check_pair(replay *z, int kind, size_t a, size_t b, double D) {
  double dr[3], dv[3];
  sep(z, a, b, D, dr, dv);
  double rn = sqrt(dr[0] * dr[0] + dr[1] * dr[1] + dr[2] * dr[2]);
  double want_r = kind == SQW_MD_EV_CORE ? 1 : z->lam;
  double dc = fabs(rn - want_r);
  if (dc > z->worst_contact) z->worst_contact = dc;
  if (!(dc < 1e-11)) rule_fail(z, kind, "pair not at contact distance", dc);
  double nrm[3] = {dr[0] / rn, dr[1] / rn, dr[2] / rn};
  double vn = dv[0] * nrm[0] + dv[1] * nrm[1] + dv[2] * nrm[2], vn_new;
  if (!pair_rule(z, kind, vn, &vn_new)) {
    rule_fail(z, kind, "the event is not the one the rule gives for this vn", vn);
    return;
  }
  double half = 0.5 * (vn_new - vn), dev = 0, scale = fabs(vn) + fabs(vn_new) + 1;
  for (int d = 0; d < 3; d++) {
    double dp = half * nrm[d];
    dev = fmax(dev, fabs(z->v1[3 * a + d] - z->v0[3 * a + d] - dp));
    dev = fmax(dev, fabs(z->v1[3 * b + d] - z->v0[3 * b + d] + dp));
  }
  dev /= scale;
  if (dev > z->worst_rule) z->worst_rule = dev;
  if (!(dev < 1e-14)) rule_fail(z, kind, "velocity change is not the spec's rule", dev);
  /* the collisional virial sum dp_1 r_12 (symmetric in the pair) */
  double dp[3] = {half * nrm[0], half * nrm[1], half * nrm[2]};
  z->W[XX] += dp[0] * dr[0], z->W[YY] += dp[1] * dr[1], z->W[ZZ] += dp[2] * dr[2];
  z->W[XY] += dp[0] * dr[1], z->W[XZ] += dp[0] * dr[2], z->W[YZ] += dp[1] * dr[2];
  if (kind == SQW_MD_EV_CORE) z->diss += (1 - z->e * z->e) * vn * vn / 4;
}

static void check_wall(replay *z, size_t i) {
  const double *v0 = z->v0 + 3 * i, *v1 = z->v1 + 3 * i;
  double y = z->r1[3 * i + 1];
  int top = y > 0;
  double dc = fabs(fabs(y) - (z->L / 2 - 0.5));
  if (dc > z->worst_contact) z->worst_contact = dc;
  if (!(dc < 1e-11)) rule_fail(z, SQW_MD_EV_WALL, "not at the wall's contact |y| = L/2 - 1/2", dc);
  double Uw = top ? z->U : -z->U;
  double vx = z->printed ? v0[0] + Uw : 2 * Uw - v0[0];
  double dev = fmax(fabs(v1[0] - vx), fmax(fabs(v1[1] + v0[1]), fabs(v1[2] - v0[2])));
  dev /= fabs(v0[0]) + fabs(v0[1]) + z->U + 1;
  if (dev > z->worst_rule) z->worst_rule = dev;
  if (!(dev < 1e-14)) rule_fail(z, SQW_MD_EV_WALL, "wall rule", dev);
  if (top) z->px_top += v1[0] - v0[0];
  else z->px_bot += v1[0] - v0[0];
  /* peculiar kinetic change at the wall (V_x = v_x - g y) */
  double Vx0 = v0[0] - z->g * y, Vx1 = v1[0] - z->g * y;
  z->wall_dK += 0.5 * (Vx1 * Vx1 - Vx0 * Vx0) + 0.5 * (v1[1] * v1[1] - v0[1] * v0[1]);
}

/* A Lees-Edwards wrap: v_x jumps by -+ gammadot L as y jumps by -+ L, so
 * that V is continuous. */
static void check_wrap(replay *z, size_t i, double dt) {
  double y0 = z->r0[3 * i + 1] + z->v0[3 * i + 1] * dt, y1 = z->r1[3 * i + 1];
  int up = y0 > 0; /* left through y = +L/2, back at -L/2 */
  double want = z->v0[3 * i] + (up ? -1 : 1) * z->g * z->L;
  double dev = fabs(z->v1[3 * i] - want) + fabs(fabs(y1 - y0) - z->L) * 1e-3;
  dev /= fabs(want) + 1;
  if (dev > z->worst_rule) z->worst_rule = dev;
  z->wraps++;
  if (!(dev < 1e-14) || z->v1[3 * i + 1] != z->v0[3 * i + 1] || z->v1[3 * i + 2] != z->v0[3 * i + 2])
    rule_fail(z, SQW_MD_EV_CELL, "Lees-Edwards wrap", dev);
}

static void replay_run(const char *name, const sqw_md_params *p, long nev) {
  sqw_md *md = NULL;
  sqw_error err = {0};
  int st = sqw_md_new(p, &md, &err);
  CHECK(st == SQW_OK, "%s: sqw_md_new: %s", name, err.message);
  if (st) return;
  sqw_md_info f0, f1;
  sqw_md_info_get(md, &f0, NULL);
  replay z = {.name = name, .n = f0.n, .L = f0.L, .g = p->gammadot, .e = p->e,
              .eps = p->eps, .lam = p->lambda, .le = p->boundary == SQW_MD_LEES_EDWARDS,
              .walls = p->boundary == SQW_MD_WALLS, .printed = p->wall == SQW_MD_WALL_PRINTED};
  z.U = z.walls ? z.g * z.L / 2 : 0;
  double *buf = malloc(12 * z.n * sizeof *buf);
  if (!buf) {
    sqw_md_free(md);
    CHECK(0, "%s: out of memory", name);
    return;
  }
  z.r0 = buf, z.v0 = buf + 3 * z.n, z.r1 = buf + 6 * z.n, z.v1 = buf + 9 * z.n;
  sqw_md_state_get(md, z.r0, z.v0, NULL);
  double K0 = K_of(&z, z.r0, z.v0);
  /* the start: peculiar velocities rescaled to exactly T0 (T with N) */
  CHECK_REL(K0, 1.5 * (double)z.n * p->T0, 1e-13, "%s: initial K = 3 N T0/2", name);
  size_t inside0 = f0.inside;
  double int_inside = 0, worst_D = 0;
  long done = 0;
  for (; done < nev; done++) {
    st = sqw_md_advance(md, INFINITY, 1, &err);
    if (st) break;
    sqw_md_info_get(md, &f1, NULL);
    sqw_md_state_get(md, z.r1, z.v1, NULL);
    double dt = f1.t - f0.t;
    int_inside += dt * (double)f0.inside;
    if (z.le) { /* D(t) = gammadot L t mod L, from the absolute time */
      double D = fmod(z.g * z.L * f1.t, z.L), dD = fabs(f1.shift - D);
      worst_D = fmax(worst_D, fmin(dD, z.L - dD));
    }
    /* the flight before the event: S(t) is quadratic in t, Simpson exact */
    double Sa[6], Sm[6], Sb[6];
    S_at(&z, z.r0, z.v0, 0, Sa);
    S_at(&z, z.r0, z.v0, dt / 2, Sm);
    S_at(&z, z.r0, z.v0, dt, Sb);
    for (int a = 0; a < 6; a++) z.intS[a] += dt / 6 * (Sa[a] + 4 * Sm[a] + Sb[a]);
    int kind = -1, nk = 0;
    for (int k = 0; k < SQW_MD_EV_KINDS; k++)
      if (f1.events[k] != f0.events[k]) kind = k, nk++;
    size_t ch[3], nch = 0;
    for (size_t i = 0; i < z.n; i++)
      if (memcmp(z.v0 + 3 * i, z.v1 + 3 * i, 3 * sizeof(double)) != 0 && nch < 3) ch[nch++] = i;
    if (nk != 1) {
      rule_fail(&z, kind, "not exactly one event counted", nk);
    } else {
      z.seen[kind]++;
      if (kind <= SQW_MD_EV_BOUNCE) {
        if (nch == 2) check_pair(&z, kind, ch[0], ch[1], f1.shift);
        else if (nch != 0 || kind == SQW_MD_EV_ENTRY || kind == SQW_MD_EV_ESCAPE)
          rule_fail(&z, kind, "a pair event changed other than two particles", (double)nch);
      } else if (kind == SQW_MD_EV_WALL) {
        if (nch == 1) check_wall(&z, ch[0]);
        else rule_fail(&z, kind, "a wall hit changed other than one particle", (double)nch);
      } else if (kind == SQW_MD_EV_CELL && z.le && nch == 1) {
        check_wrap(&z, ch[0], dt);
      } else if (nch != 0) {
        rule_fail(&z, kind, "a cell crossing or a stale event changed a velocity", (double)nch);
      }
    }
    memcpy(z.r0, z.r1, 6 * z.n * sizeof *buf); /* r1, v1 follow r0, v0 */
    f0 = f1;
  }
  CHECK(st == SQW_OK && done == nev, "%s: advance by one event (event %ld): %s", name, done,
        err.message);
  CHECK(z.bad == 0, "%s: %d of %ld events broke the spec's rules", name, z.bad, done);
  CHECK(worst_D < 1e-12 * z.L, "%s: shift D(t) off gammadot L t mod L by %.3g", name, worst_D);
  /* the run must have exercised what it is meant to */
  long need_pairs = z.seen[SQW_MD_EV_CORE] > 50 &&
                    (p->eps == 0 || (z.seen[SQW_MD_EV_ENTRY] > 20 && z.seen[SQW_MD_EV_ESCAPE] > 20));
  CHECK(need_pairs, "%s: events seen: core %ld entry %ld escape %ld bounce %ld wall %ld", name,
        z.seen[0], z.seen[1], z.seen[2], z.seen[3], z.seen[5]);
  if (z.walls) CHECK(z.seen[SQW_MD_EV_WALL] > 200, "%s: wall hits %ld", name, z.seen[5]);
  if (z.le && z.g > 0)
    CHECK(z.wraps > 100 && z.across > 50, "%s: %ld wraps, %ld pair events across the boundary", name,
          z.wraps, z.across);

  sqw_md_window w;
  sqw_md_energy E;
  CHECK_OK(sqw_md_window_get(md, &w, NULL));
  CHECK_OK(sqw_md_energy_get(md, &E, NULL));
  double V = z.L * z.L * z.L, t = f0.t, nd = (double)z.n / V;
  /* round-off: ~1e-13 relative to the scale of each tensor */
  double sk = (z.intS[XX] + z.intS[YY] + z.intS[ZZ]), sc = 0;
  for (int a = 0; a < 3; a++) sc += fabs(z.W[a]);
  sc += 1e-300;
  double dk = 0, dc = 0;
  for (int a = 0; a < 6; a++) {
    dk = fmax(dk, fabs(w.Pk[a] * V * t - z.intS[a]) / sk);
    dc = fmax(dc, fabs(w.Pc[a] * V * t - z.W[a]) / sc);
  }
  CHECK(dk < 1e-13, "%s: window Pk against the replayed Int S dt: %.3g", name, dk);
  CHECK(dc < 1e-13, "%s: window Pc against the replayed sum dp r: %.3g", name, dc);
  double P[6];
  for (int a = 0; a < 6; a++) P[a] = (z.intS[a] + z.W[a]) / (V * t);
  double Pscale = (P[XX] + P[YY] + P[ZZ]) / 3;
  CHECK_REL(w.T, sk / (3 * (double)z.n * t), 1e-13, "%s: T", name);
  CHECK(fabs(w.dT - (P[XX] - P[YY]) / nd) < 1e-12 * Pscale / nd, "%s: dT %.17g want %.17g", name,
        w.dT, (P[XX] - P[YY]) / nd);
  CHECK_REL(w.p, Pscale, 1e-13, "%s: pressure", name);
  if (z.g > 0) {
    double pxy = z.walls ? (z.px_bot - z.px_top) / (2 * z.L * z.L * t) : P[XY];
    CHECK(fabs(w.eta + pxy / z.g) < 1e-12 * Pscale / z.g, "%s: eta %.17g want %.17g", name,
          w.eta, -pxy / z.g);
    if (z.walls) {
      CHECK(fabs(w.Pxy_wall - pxy) < 1e-12 * Pscale, "%s: Pxy_wall %.17g want %.17g", name,
            w.Pxy_wall, pxy);
      if (z.printed) {
        /* each hit gives exactly +U (top) or -U (bottom) */
        double want = -z.U * (double)z.seen[SQW_MD_EV_WALL] / (2 * z.L * z.L * t);
        CHECK_REL(w.Pxy_wall, want, 1e-13, "%s: printed walls: Pxy_wall = -U N_hits/(2 L^2 t)", name);
      }
    }
  }
  CHECK_REL(w.inside, int_inside / t, 1e-13, "%s: time-averaged pairs inside the well", name);
  CHECK_REL(w.core_rate, 2.0 * (double)z.seen[SQW_MD_EV_CORE] / ((double)z.n * t), 1e-14,
            "%s: core hits per particle per unit time", name);
  /* the same run in calls of many events: the running sums between events
   * (which a budget of one event per call restarts every time) must give
   * the same window */
  sqw_md *md2 = NULL;
  double dk2 = INFINITY;
  if (sqw_md_new(p, &md2, NULL) == SQW_OK) {
    st = SQW_OK;
    for (int k = 1; k <= 4 && !st; k++)
      st = sqw_md_advance(md2, t * k / 4, (uint64_t)nev * 4 + 1000, &err);
    sqw_md_window w2;
    if (!st && sqw_md_window_get(md2, &w2, NULL) == SQW_OK) {
      dk2 = 0;
      for (int a = 0; a < 6; a++) {
        dk2 = fmax(dk2, fabs(w2.Pk[a] * V * t - z.intS[a]) / sk);
        dk2 = fmax(dk2, fabs(w2.Pc[a] * V * t - z.W[a]) / sc);
      }
    }
  }
  sqw_md_free(md2);
  CHECK(dk2 < 1e-13, "%s: in 4 calls: window Pk, Pc against the replayed sums: %.3g (st %d: %s)",
        name, dk2, st, err.message);
  double es = fabs(E.K) + 1;
  CHECK(fabs(E.dissipated - z.diss) < 1e-13 * es, "%s: dissipated %.17g want %.17g", name,
        E.dissipated, z.diss);
  double work = z.g * (z.intS[XY] + z.W[XY]);
  CHECK(fabs(E.work - work) < 1e-13 * es, "%s: shear work %.17g want %.17g", name, E.work, work);
  CHECK(fabs(E.wall_work - z.wall_dK) < 1e-13 * es, "%s: wall work %.17g want %.17g", name,
        E.wall_work, z.wall_dK);
  /* the replayed energy balance: only the test's own sums */
  double K1 = K_of(&z, z.r0, z.v0);
  double lhs = K1 - K0 - z.eps * ((double)f0.inside - (double)inside0);
  double rhs = -work - z.diss + z.wall_dK;
  CHECK(fabs(lhs - rhs) < 1e-12 * es, "%s: replayed energy balance %.3g vs %.3g", name, lhs, rhs);
  if (getenv("SQW_MD_VERBOSE"))
    fprintf(stderr, "md_exact %s: %ld events (core %ld entry %ld escape %ld bounce %ld wall %ld "
            "cell %ld, wraps %ld, across %ld) worst rule %.2g contact %.2g Pk %.2g Pc %.2g in 4 calls %.2g balance %.2g\n",
            name, done, z.seen[0], z.seen[1], z.seen[2], z.seen[3], z.seen[5], z.seen[4], z.wraps, z.across,
            z.worst_rule, z.worst_contact, dk, dc, dk2, fabs(lhs - rhs) / es);
  free(buf);
  sqw_md_free(md);
}

/* splitmix64 and Box-Muller: the test's own generator */
static uint64_t sm_next(uint64_t *s) {
  uint64_t z = (*s += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}
static double gauss(uint64_t *s) {
  double u = ((double)(sm_next(s) >> 11) + 0.5) / 9007199254740992.0;
  double v = ((double)(sm_next(s) >> 11) + 0.5) / 9007199254740992.0;
  return sqrt(-2 * log(u)) * cos(2 * M_PI * v);
}

/* The block error on synthetic series with a known answer: AR(1) series
 * x_t = rho x_(t-1) + sqrt(1 - rho^2) xi_t (unit variance, correlation
 * time (1 + rho)/(1 - rho) = 19 samples at rho = 0.9), started in its
 * stationary state, true mean 0.  Over M independent series the mean of
 * (mean/err)^2 must be near 1: the documented estimator errs on the large
 * side by up to ~17 %, and M = 400 gives a spread of ~0.07, so [0.6, 1.25]
 * (measured 0.75 at rho = 0, 1.08 at rho = 0.9; SQW_MD_VERBOSE=1 prints
 * them).  Bars too small by a factor
 * 1.2 or more fail it. */
static void block_error_calibrated(void) {
  enum { M = 400, NS = 4096 };
  double *x = malloc(NS * sizeof *x);
  if (!x) return;
  uint64_t seed = 12345;
  const double rhos[] = {0, 0.9};
  for (int r = 0; r < 2; r++) {
    double rho = rhos[r], c = sqrt(1 - rho * rho), chi2 = 0;
    int ok = 1;
    for (int m = 0; m < M; m++) {
      x[0] = gauss(&seed);
      for (int t = 1; t < NS; t++) x[t] = rho * x[t - 1] + c * gauss(&seed);
      double mean, err;
      if (sqw_md_block_mean(x, NS, &mean, &err, NULL) != SQW_OK || !(err > 0)) {
        ok = 0;
        break;
      }
      chi2 += mean * mean / (err * err);
    }
    chi2 /= M;
    CHECK(ok && chi2 > 0.6 && chi2 < 1.25,
          "block error on AR(1) rho = %g: mean (mean/err)^2 over %d series = %.3f (want ~1)", rho,
          M, chi2);
    if (getenv("SQW_MD_VERBOSE"))
      fprintf(stderr, "md_exact: block error, AR(1) rho = %g: <(mean/err)^2> = %.3f\n", rho, chi2);
  }
  free(x);
}

void suite_md_exact(void) {
  block_error_calibrated();
  sqw_md_params p;
  sqw_md_params_default(&p);
  p.cells = 2, p.phi = 0.05, p.e = 0.9, p.T0 = 1, p.gammadot = 0.5, p.seed = 7;
  replay_run("Lees-Edwards square well", &p, 40000);
  p.eps = 0, p.seed = 8;
  replay_run("Lees-Edwards hard spheres", &p, 10000);
  p.eps = 1, p.boundary = SQW_MD_WALLS, p.seed = 9;
  replay_run("bounce-back walls", &p, 15000);
  p.wall = SQW_MD_WALL_PRINTED, p.seed = 10;
  replay_run("printed walls", &p, 15000);
  p.boundary = SQW_MD_PERIODIC, p.gammadot = 0, p.wall = SQW_MD_WALL_BOUNCE_BACK, p.seed = 11;
  replay_run("periodic, cooling", &p, 10000);
}
