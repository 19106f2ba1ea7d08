/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test_transients.c - the contract of sqw_evolve at the edges of its range
 * (issue 10, rows 4, 6, 7): hard starts run, every run ends or reports,
 * and a failed run writes nothing. */
#include <float.h>
#include <string.h>

#include "harness.h"

static int run(const sqw_model *m, double g, double T0, double tmax, sqw_evolve_point *pts,
               size_t cap, size_t *n, sqw_evolve_stop *why, sqw_error *err) {
  sqw_evolve_opts o = {.gammadot = g, .T0 = T0, .tmax = tmax};
  return sqw_evolve(m, &o, pts, cap, n, why, err);
}

/* Row 4: a first trial step that overshoots to T <= 0 (or above SQW_T_MAX)
 * is shrunk, not fatal.  Oracles: the second-order Taylor expansion of T(t)
 * at t = 0, and a run split in two halves. */
static void hard_starts(void) {
  sqw_model *dense = test_model(0.99, 1.5, 0.49, SQW_NU12_PRINTED, SQW_METHOD_FAST);
  sqw_model *m = test_model(0.99, 1.5, 0.01, SQW_NU12_PRINTED, SQW_METHOD_FAST);
  sqw_evolve_point pts[64], half[64];
  size_t n, nh;
  sqw_evolve_stop why;
  sqw_error err = {0};
  const struct { sqw_model *m; double g, T0, tmax; } c[] = {
      {dense, 1, 1e9, 1e-3}, {m, 1, 9.9e11, 1e-3}, {m, 1e3, 1e12, 1e-3}};
  for (int i = 0; i < 3; i++) {
    int st = run(c[i].m, c[i].g, c[i].T0, c[i].tmax, pts, 64, &n, &why, &err);
    CHECK(st == SQW_OK && why == SQW_STOP_TIME && pts[n - 1].t == c[i].tmax,
          "hard start %d: st %d why %d: %s", i, st, why, err.message);
    /* the same run in two calls, the second from the first one's end */
    st = run(c[i].m, c[i].g, c[i].T0, c[i].tmax / 2, half, 64, &nh, &why, &err);
    sqw_evolve_opts o = {.gammadot = c[i].g, .T0 = half[nh - 1].T, .dP0 = half[nh - 1].dP,
                         .Pxy0 = half[nh - 1].Pxy, .tmax = c[i].tmax / 2};
    st |= sqw_evolve(c[i].m, &o, half, 64, &nh, &why, &err);
    CHECK(st == SQW_OK, "hard start %d in halves: %s", i, err.message);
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
    st = run(c[i].m, g, T0, t, pts, 64, &n, &why, &err);
    CHECK(st == SQW_OK && why == SQW_STOP_TIME, "short run %d: %s", i, err.message);
    CHECK_REL(pts[n - 1].T, taylor, 3e-9, "hard start %d: T(t) against its Taylor series", i);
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
  size_t n;
  sqw_evolve_stop why;
  sqw_error err = {0};
  /* e = 1: nothing cools the gas, T grows until it leaves the range */
  int st = run(el, 1e4, 1, 1e15, pts, 16, &n, &why, &err);
  CHECK(st == SQW_OK && why == SQW_STOP_HOT, "e = 1 runs hot: st %d why %d %s", st, why, err.message);
  CHECK(n >= 2 && n <= 16 && pts[n - 1].T <= SQW_T_MAX && pts[n - 1].T > 0.1 * SQW_T_MAX,
        "hot: the end point is the last state in range (T = %g)", pts[n - 1].T);
  int mono = 1;
  for (size_t k = 1; k < n; k++) mono &= pts[k].t > pts[k - 1].t && pts[k].T > pts[k - 1].T;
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

void suite_transients(void) {
  hard_starts();
  runs_end_or_report();
}
