/* SPDX-License-Identifier: GPL-3.0-or-later */
/* evolve.c - transients of the three moment equations at a fixed shear
 * rate (docs/physics.md section 5), with GSL's odeiv2.
 *
 * The only GSL calls here that can reach gsl_error() on a path we do not
 * rule out beforehand are the three gsl_odeiv2_*_alloc, and only when
 * malloc itself fails (README.md, "GSL error handler"). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include "internal.h"

#define ODE_EPSREL 1e-10
#define ODE_EPSABS 1e-14
#define DEFAULT_STEADY_TOL 1e-11
/* The work bound (sqwell.h): integrand evaluations rather than steps,
 * since outside the fast path's tables (T > 1e4, T < 1e-3) one step costs
 * some 2000 of them (0.1 us each) instead of 9 (table look-ups, 0.3 us
 * each), and on the plain path some 5e5 (seven rates, 7e4 each: 20 steps
 * fit in the bound).  The heaviest run to a steady state in the tests takes 2.6e6.
 * The fuzz build lowers it, to keep each input fast. */
#ifndef SQW_EVOLVE_MAX_EVALS
#define SQW_EVOLVE_MAX_EVALS 10000000L
#endif
#define MAX_EVALS SQW_EVOLVE_MAX_EVALS

typedef struct ode_ctx {
  const sqw_model *m;
  double gammadot;
  int status;  /* a failure of the rates, reported after the step */
  long nevals; /* integrand evaluations so far                   */
  double nu;   /* nu at the last rhs evaluation (for residual)   */
} ode_ctx;

/* The rates at T, continued as constants beyond the verified range
 * [SQW_T_MIN, SQW_T_MAX]: only trial stages of the step that leaves the
 * range see them, and that step ends the run (hot or cold). */
static int rates_at(ode_ctx *oc, double T, sqw_rates *r) {
  return sqwi_rates_n(oc->m, fmin(fmax(T, SQW_T_MIN), SQW_T_MAX), 0, r, &oc->nevals);
}

/* A trial state with T <= 0 (or a non-finite one) is the step's fault, not
 * the system's: GSL_EDOM makes odeiv2 halve the step and try again, where
 * GSL_EBADFUNC would end the run. */
static int rhs(double t, const double y[], double dydt[], void *p) {
  (void)t;
  ode_ctx *oc = p;
  double T = y[0], dP = y[1], Pxy = y[2], g = oc->gammadot;
  if (!(T > 0) || !isfinite(T + dP + Pxy)) return GSL_EDOM;
  sqw_rates r;
  int st = rates_at(oc, T, &r);
  if (st) {
    oc->status = st;
    return GSL_EBADFUNC;
  }
  oc->nu = r.nu.value;
  dydt[0] = -2.0 / 3.0 * g * Pxy - r.zeta.value * T;
  dydt[1] = -2 * g * Pxy - r.nu.value * dP;
  dydt[2] = -g * (T - dP / 3) - r.nu.value * Pxy;
  return isfinite(dydt[0] + dydt[1] + dydt[2]) ? GSL_SUCCESS : GSL_EDOM;
}

/* Largest rate of change relative to nu T; < 0 when it cannot be told.
 * One rates evaluation: nu comes from rhs's (on the plain path a rates
 * evaluation is some 7e4 integrand evaluations, a step's seven of them
 * its whole cost). */
static double residual(ode_ctx *oc, const double y[]) {
  double f[3];
  if (rhs(0, y, f, oc) != GSL_SUCCESS) return -1;
  double scale = fabs(oc->nu) * y[0];
  return fmax(fabs(f[0]), fmax(fabs(f[1]), fabs(f[2]))) / scale;
}

/* Appends a point, halving the stored trajectory when the buffer is full
 * (keeping the first point) and doubling the stride. */
static void record(sqw_evolve_point *pts, size_t cap, size_t *n,
                   size_t *stride, size_t *since, double t, const double y[],
                   int force) {
  if (!force && ++*since < *stride) return;
  *since = 0;
  if (*n == cap) {
    size_t k = 1;
    for (size_t i = 2; i < cap; i += 2) pts[k++] = pts[i];
    *n = k;
    *stride *= 2;
  }
  sqw_evolve_point p = {t, y[0], y[1], y[2]};
  pts[(*n)++] = p;
}

SQW_API int sqw_evolve_opts_check(const sqw_evolve_opts *o, sqw_error *err) {
  int st;
  if ((st = sqwi_check_ptr(err, "opts", o)) ||
      (st = sqwi_check_range(err, "gammadot", o->gammadot, 0, SQWI_OPEN, INFINITY, SQWI_OPEN)) ||
      (st = sqwi_check_range(err, "T0", o->T0, SQW_T_MIN, SQWI_CLOSED, SQW_T_MAX, SQWI_CLOSED)) ||
      /* a realizable start: Pxx = T + 2dP/3 >= 0, Pyy = Pzz = T - dP/3 >= 0 */
      (st = sqwi_check_range(err, "dP0", o->dP0, -1.5 * o->T0, SQWI_CLOSED, 3 * o->T0, SQWI_CLOSED)))
    return st;
  double pxx = o->T0 + 2 * o->dP0 / 3, pyy = o->T0 - o->dP0 / 3;
  double pxy_max = sqrt(fmax(pxx * pyy, 0)); /* Pxy^2 <= Pxx Pyy */
  /* 0 - pxy_max, not -pxy_max: at pxy_max = 0 the range read "-0 <= Pxy0" */
  if ((st = sqwi_check_range(err, "Pxy0", o->Pxy0, 0 - pxy_max, SQWI_CLOSED, pxy_max, SQWI_CLOSED)) ||
      (st = sqwi_check_range(err, "tmax", o->tmax, 0, SQWI_OPEN, SQW_TMAX_MAX, SQWI_CLOSED)) ||
      (st = sqwi_check_range(err, "steady_tol", o->steady_tol, 0, SQWI_CLOSED, 1, SQWI_OPEN)) ||
      (st = sqwi_check_reserved(err, "opts", o->reserved)))
    return st;
  return SQW_OK;
}

/* Checks the options; on success *T_cold is where the run stops cold. */
static int check_opts(const sqw_model *m, const sqw_evolve_opts *o, double *T_cold,
                      sqw_error *err) {
  int st;
  if ((st = sqw_evolve_opts_check(o, err)) || (st = sqwi_check_gammadot(err, m, o->gammadot)))
    return st;
  sqw_critical crit;
  *T_cold = SQW_T_MIN;
  st = sqwi_critical_n(m, &crit, NULL);
  if (st == SQW_OK && isfinite(crit.T_lb)) *T_cold = crit.T_lb;
  else if (st != SQW_OK && st != SQW_ENOSOL)
    return sqwi_fail(err, st, "critical point: %s", sqw_strerror(st));
  if (!(o->T0 > *T_cold))
    return sqwi_fail_param(err, SQW_EINVAL, "T0", -1, (double)(o->T0),
                    "T0 = %.17g is out of range: need T0 > T_lb = %.17g", o->T0, *T_cold);
  return SQW_OK;
}

SQW_API int sqw_evolve_run(const sqw_model *m, const sqw_evolve_opts *o,
                       sqw_evolve_point *pts, size_t cap, size_t *n,
                       sqw_evolve_stop *why, sqw_error *err) {
  int st;
  if ((st = sqwi_check_ptr(err, "model", m))) return st;
  if ((st = sqwi_check_dilute(err, m, "sqw_evolve_run"))) return st;
  if ((st = sqwi_check_ptr(err, "opts", o))) return st;
  if ((st = sqwi_check_ptr(err, "pts", pts))) return st;
  if ((st = sqwi_check_ptr(err, "n", n))) return st;
  if ((st = sqwi_check_ptr(err, "why", why))) return st;
  if (cap < 2)
    return sqwi_fail_param(err, SQW_EINVAL, "cap", -1, (double)(cap), "cap = %zu is out of range: need cap >= 2", cap);
  double T_cold = SQW_T_MIN;
  if ((st = check_opts(m, o, &T_cold, err))) return st;
  double tol = o->steady_tol > 0 ? o->steady_tol : DEFAULT_STEADY_TOL;

  /* the series goes to a scratch buffer: pts is written only on success */
  sqw_evolve_point *buf = malloc(cap * sizeof *buf);
  ode_ctx oc = {m, o->gammadot, SQW_OK, 0, NAN};
  gsl_odeiv2_system sys = {rhs, NULL, 3, &oc};
  gsl_odeiv2_step *step = buf ? gsl_odeiv2_step_alloc(gsl_odeiv2_step_rkf45, 3) : NULL;
  gsl_odeiv2_control *con = step ? gsl_odeiv2_control_y_new(ODE_EPSABS, ODE_EPSREL) : NULL;
  gsl_odeiv2_evolve *ev = con ? gsl_odeiv2_evolve_alloc(3) : NULL;
  if (!ev) {
    gsl_odeiv2_control_free(con);
    gsl_odeiv2_step_free(step);
    free(buf);
    return sqwi_fail(err, SQW_ENOMEM, "evolve: out of memory");
  }
  double y[3] = {o->T0, o->dP0, o->Pxy0}, t = 0, h = 1e-3;
  double y_in[3] = {y[0], y[1], y[2]}, t_in = 0; /* the last state inside the range */
  size_t count = 0, stride = 1, since = 0;
  record(buf, cap, &count, &stride, &since, t, y, 1);
  sqw_evolve_stop reason = SQW_STOP_TIME;
  long steps = 0; /* accepted, for the message */
  for (;;) {
    int gs = gsl_odeiv2_evolve_apply(ev, con, step, &sys, &t, o->tmax, &h, y);
    if (gs != GSL_SUCCESS || !isfinite(y[0] + y[1] + y[2])) {
      st = oc.status ? oc.status : SQW_ENOCONV;
      break;
    }
    if (y[0] > SQW_T_MAX) { reason = SQW_STOP_HOT; break; }
    if (y[0] < T_cold) { reason = SQW_STOP_COLD; break; }
    memcpy(y_in, y, sizeof y);
    t_in = t;
    double res = residual(&oc, y);
    if (res >= 0 && res < tol) { reason = SQW_STOP_STEADY; break; }
    if (t >= o->tmax) { reason = SQW_STOP_TIME; break; }
    steps++;
    if (oc.nevals >= MAX_EVALS) { st = SQW_ENOCONV; break; }
    record(buf, cap, &count, &stride, &since, t, y, 0);
  }
  gsl_odeiv2_evolve_free(ev);
  gsl_odeiv2_control_free(con);
  gsl_odeiv2_step_free(step);
  if (st) {
    free(buf);
    if (oc.nevals >= MAX_EVALS) /* the message says how to go on */
      return sqwi_fail(err, st, "evolve: %ld steps, %ld evaluations (the budget) reached only "
                      "t = %.17g < tmax (T = %.17g, dP = %.17g, Pxy = %.17g: a new start)",
                      steps, oc.nevals, t, y[0], y[1], y[2]);
    return sqwi_fail(err, st, "evolve at t = %.17g, T = %.17g: %s", t, y[0], sqw_strerror(st));
  }
  /* the end point, the last state inside the accepted range of T (its rates
   * are verified), replacing the last sample if that is where it was */
  if (!(y[0] >= SQW_T_MIN && y[0] <= SQW_T_MAX)) {
    memcpy(y, y_in, sizeof y);
    t = t_in;
  }
  if (count > 1 && buf[count - 1].t == t) count--;
  record(buf, cap, &count, &stride, &since, t, y, 1);
  memcpy(pts, buf, count * sizeof *buf);
  free(buf);
  *n = count;
  *why = reason;
  return SQW_OK;
}
