/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test_transients.c - the contract of sqw_evolve_run at the edges of its range
 * (hard starts run, every run ends or reports)
 * and a failed run writes nothing. */
#include <float.h>
#include <stdlib.h>
#include <string.h>

#include "harness.h"

static int run(const sqw_model *m, double g, double T0, double tmax, sqw_evolve_point *pts,
               size_t cap, size_t *n, sqw_evolve_stop *why, sqw_error *err) {
  sqw_evolve_opts o = {.gammadot = g, .T0 = T0, .tmax = tmax};
  return sqw_evolve_run(m, &o, pts, cap, n, why, err);
}

/* Row 4: a first trial step that overshoots to T <= 0 (or above SQW_T_MAX)
 * is shrunk, not fatal.  Oracles: the second-order Taylor expansion of T(t)
 * at t = 0, and a run split in two halves. */
static void hard_starts(void) {
  sqw_model *dense = test_model(0.99, 1.5, 0.49, SQW_NU12_PRINTED, SQW_METHOD_FAST);
  sqw_model *m = test_model(0.99, 1.5, 0.01, SQW_NU12_PRINTED, SQW_METHOD_FAST);
  sqw_evolve_point pts[64], half[64];
  size_t n = 0, nh = 0;
  sqw_evolve_stop why;
  sqw_error err = {0};
  const struct { sqw_model *m; double g, T0, tmax; } c[] = {
      {dense, 1, 1e9, 1e-3}, {m, 1, 9.9e11, 1e-3}, {m, 1e3, 1e12, 1e-3}};
  for (int i = 0; i < 3; i++) {
    n = 0;
    int st = run(c[i].m, c[i].g, c[i].T0, c[i].tmax, pts, 64, &n, &why, &err), st1 = st;
    CHECK(st == SQW_OK && n > 0 && why == SQW_STOP_TIME && pts[n - 1].t == c[i].tmax,
          "hard start %d: st %d why %d: %s", i, st, why, err.message);
    /* the same run in two calls, the second from the first one's end */
    st = run(c[i].m, c[i].g, c[i].T0, c[i].tmax / 2, half, 64, &nh, &why, &err);
    if (st != SQW_OK || st1 != SQW_OK || nh == 0 || n == 0) {
      CHECK(0, "hard start %d: first half: st %d: %s", i, st, err.message);
      continue;
    }
    sqw_evolve_opts o = {.gammadot = c[i].g, .T0 = half[nh - 1].T, .dP0 = half[nh - 1].dP,
                         .Pxy0 = half[nh - 1].Pxy, .tmax = c[i].tmax / 2};
    st |= sqw_evolve_run(c[i].m, &o, half, 64, &nh, &why, &err);
    CHECK(st == SQW_OK && nh > 0, "hard start %d in halves: %s", i, err.message);
    if (st != SQW_OK || nh == 0) continue;
    CHECK_REL(half[nh - 1].T, pts[n - 1].T, 1e-7, "hard start %d: halves agree (T)", i);
    CHECK_REL(half[nh - 1].Pxy, pts[n - 1].Pxy, 1e-7, "hard start %d: halves agree (Pxy)", i);
    /* T(t) = T0 + t T' + t^2/2 T'' with T' = -zeta T0 and, since Pxy0 = dP0
     * = 0 and dPxy/dt = -g T0, T'' = (zeta + T0 zeta') zeta T0 + 2/3 g^2 T0;
     * a t with (zeta, nu, g) t <= 1e-3 leaves a third-order error near 1e-9 */
    sqw_rates r;
    sqw_rates_eval(c[i].m, c[i].T0, &r, NULL);
    double z = r.zeta.value, T0 = c[i].T0, g = c[i].g;
    double t = 1e-3 / fmax(z, fmax(r.nu.value, g)); /* before Pxy relaxes */
    double taylor = T0 - t * z * T0 + t * t / 2 * ((z + T0 * r.zeta.d1) * z * T0 + 2.0 / 3 * g * g * T0);
    n = 0;
    st = run(c[i].m, g, T0, t, pts, 64, &n, &why, &err);
    CHECK(st == SQW_OK && why == SQW_STOP_TIME && n > 0, "short run %d: %s", i, err.message);
    CHECK_REL(st == SQW_OK && n > 0 ? pts[n - 1].T : NAN, taylor, 3e-9, "hard start %d: T(t) against its Taylor series", i);
  }
  sqw_model_free(dense);
  sqw_model_free(m);
}

/* Row 7: T leaving the accepted range is a stop ("hot"); a run that would
 * take more than the work bound is a status.  Row 6: on failure nothing
 * is written. */
static void runs_end_or_report(void) {
  sqw_model *el = test_model(1.0, 1.5, 0.01, SQW_NU12_PRINTED, SQW_METHOD_FAST);
  sqw_evolve_point pts[16];
  size_t n = 0;
  sqw_evolve_stop why;
  sqw_error err = {0};
  /* e = 1: nothing cools the gas, T grows until it leaves the range */
  int st = run(el, 1e4, 1, 1e15, pts, 16, &n, &why, &err);
  CHECK(st == SQW_OK && why == SQW_STOP_HOT, "e = 1 runs hot: st %d why %d %s", st, why, err.message);
  CHECK(st == SQW_OK && n >= 2 && n <= 16 && pts[n - 1].T <= SQW_T_MAX && pts[n - 1].T > 0.1 * SQW_T_MAX,
        "hot: the end point is the last state in range (T = %g)",
        st == SQW_OK && n >= 1 && n <= 16 ? pts[n - 1].T : NAN);
  int mono = 1;
  for (size_t k = 1; st == SQW_OK && k < n && k < 16; k++) mono &= pts[k].t > pts[k - 1].t && pts[k].T > pts[k - 1].T;
  CHECK(mono, "hot: t and T increase");
  /* e = 1 at a small shear rate: T climbs past 1e4, where a step costs
   * ~2000 evaluations, too slowly to leave the range within the budget;
   * the run ends with a status, and pts, n and why keep what they held */
  for (size_t k = 0; k < 16; k++) pts[k] = (sqw_evolve_point){-1, -1, -1, -1};
  n = 12345;
  why = (sqw_evolve_stop)77;
  st = run(el, 1, 1, 1e15, pts, 16, &n, &why, &err);
  CHECK(st == SQW_ENOCONV && strstr(err.message, "budget") && strstr(err.message, "T = "),
        "budget: st %d: %s", st, err.message);
  int untouched = n == 12345 && why == (sqw_evolve_stop)77;
  for (size_t k = 0; k < 16; k++) untouched &= pts[k].t == -1 && pts[k].T == -1;
  CHECK(untouched, "a failed run writes nothing");
  sqw_model_free(el);
}

/* The whole trajectory against the test's own integration of the moment
 * equations as docs/physics.md section 5 prints them (classical RK4 with a
 * fixed step, from one stored point to the next; nu and zeta from
 * sqw_rates_eval, whose values the rates suite checks on their own).  A
 * change of any one equation that keeps the steady states (a factor on
 * ddP/dt, say) shows in the transient.  Starts isotropic and far from the
 * steady state, hot and cold, so that all three components move. */
static void moments_rhs(const sqw_model *m, double g, const double y[3], double f[3]) {
  sqw_rates r;
  sqw_rates_eval(m, y[0], &r, NULL);
  f[0] = -2.0 / 3.0 * g * y[2] - r.zeta.value * y[0];
  f[1] = -2 * g * y[2] - r.nu.value * y[1];
  f[2] = -g * (y[0] - y[1] / 3) - r.nu.value * y[2];
}

static void rk4(const sqw_model *m, double g, double y[3], double t0, double t1, int steps) {
  double h = (t1 - t0) / steps, k1[3], k2[3], k3[3], k4[3], u[3];
  for (int s = 0; s < steps; s++) {
    moments_rhs(m, g, y, k1);
    for (int d = 0; d < 3; d++) u[d] = y[d] + h / 2 * k1[d];
    moments_rhs(m, g, u, k2);
    for (int d = 0; d < 3; d++) u[d] = y[d] + h / 2 * k2[d];
    moments_rhs(m, g, u, k3);
    for (int d = 0; d < 3; d++) u[d] = y[d] + h * k3[d];
    moments_rhs(m, g, u, k4);
    for (int d = 0; d < 3; d++) y[d] += h / 6 * (k1[d] + 2 * k2[d] + 2 * k3[d] + k4[d]);
  }
}

static void trajectories(void) {
  sqw_model *m = test_model(0.9, 1.5, 0.01, SQW_NU12_PRINTED, SQW_METHOD_FAST);
  if (!m) return;
  const struct { double g, T0, dP0, Pxy0; } c[] = {
      {0.05, 1, 0, 0}, {0.2, 20, 0, 0}, {0.5, 3, 1, -0.5}, {1, 0.5, -0.1, 0.02}};
  enum { CAP = 256 };
  sqw_evolve_point pts[CAP];
  double worst = 0;
  for (int i = 0; i < 4; i++) {
    sqw_rates r;
    sqw_rates_eval(m, c[i].T0, &r, NULL);
    /* a few relaxation times of the stresses, long before T settles */
    double tmax = 8 / fabs(r.nu.value);
    sqw_evolve_opts o = {.gammadot = c[i].g, .T0 = c[i].T0, .dP0 = c[i].dP0, .Pxy0 = c[i].Pxy0,
                         .tmax = tmax};
    size_t n = 0;
    sqw_evolve_stop why;
    sqw_error err = {0};
    int st = sqw_evolve_run(m, &o, pts, CAP, &n, &why, &err);
    CHECK(st == SQW_OK && n >= 2 && (why == SQW_STOP_TIME || why == SQW_STOP_STEADY), "trajectory %d: st %d n %zu why %d: %s", i,
          st, n, (int)why, err.message);
    if (st != SQW_OK || n < 2) continue;
    double y[3] = {c[i].T0, c[i].dP0, c[i].Pxy0}, dev[3] = {0, 0, 0}, big[3] = {0, 0, 0};
    for (size_t k = 1; k < n; k++) {
      rk4(m, c[i].g, y, pts[k - 1].t, pts[k].t, 200);
      double got[3] = {pts[k].T, pts[k].dP, pts[k].Pxy};
      for (int d = 0; d < 3; d++) {
        dev[d] = fmax(dev[d], fabs(got[d] - y[d]));
        big[d] = fmax(big[d], fabs(y[d]));
      }
      /* restart from the stored point: each segment is one comparison */
      y[0] = got[0], y[1] = got[1], y[2] = got[2];
    }
    /* the component's own scale; T sets the scale of all three */
    double sc = fmax(big[0], 1e-300);
    CHECK(dev[0] < 6e-11 * sc, "trajectory %d: T against RK4: %.3g of %.3g", i, dev[0], sc);
    CHECK(dev[1] < 6e-11 * sc && big[1] > 1e-3 * sc, "trajectory %d: dP against RK4: %.3g (|dP| up to %.3g)", i, dev[1], big[1]);
    CHECK(dev[2] < 6e-11 * sc && big[2] > 1e-3 * sc, "trajectory %d: Pxy against RK4: %.3g (|Pxy| up to %.3g)", i, dev[2], big[2]);
    for (int d = 0; d < 3; d++) worst = fmax(worst, dev[d] / sc);
  }
  if (getenv("SQW_TEST_VERBOSE")) fprintf(stderr, "transients: worst deviation from RK4 %.3g\n", worst);
  sqw_model_free(m);
}

void suite_transients(void) {
  hard_starts();
  runs_end_or_report();
  trajectories();
}
