/* SPDX-License-Identifier: GPL-3.0-or-later */
/* shear.c - every steady state at a shear rate, and the flow curve at
 * given temperatures (docs/physics.md section 5).
 *
 * gammadot(T) is monotone on each piece between two folds (folds.c), so a
 * shear rate has at most one state per piece, bracketed by the piece's
 * ends.  On the piece next to T_lb the unknown is s = T - T_lb: there
 * gammadot ~ 1/s, so the root is well conditioned in s, while in T it sits
 * within a few ulp of T_lb at the top of the accepted shear range. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"

/* A target that matches a fold's shear rate this closely is at the fold:
 * the roots on both sides would coincide with it to sqrt(rounding). */
#define AT_FOLD 1e-13

typedef struct piece_ctx {
  const sqw_model *m;
  const sqwi_landscape *L;
  double target;
  int in_s; /* unknown is s = T - T_lb */
} piece_ctx;

/* Rates and gap at x (T, or s = T - T_lb) for the state there. */
static int at_x(const piece_ctx *c, double x, int nderiv, double *T,
                sqw_rates *r, double *gap) {
  *T = c->in_s ? c->L->T_lb + x : x;
  int st = sqwi_rates_n(c->m, *T, nderiv, r, NULL);
  if (st) return st;
  if (c->in_s && sqwi_near_lb(c->L, x))
    return sqwi_gap_above_lb(c->m, c->L, x, gap, NULL);
  *gap = r->nu.value - r->zeta.value;
  return SQW_OK;
}

/* gammadot(x)/target - 1 */
static double piece_fn(double x, void *p, int *status) {
  const piece_ctx *c = p;
  double T, gap;
  sqw_rates r;
  int st = at_x(c, x, 0, &T, &r, &gap);
  if (st) {
    *status = st;
    return 0;
  }
  double nu = r.nu.value, zeta = r.zeta.value;
  if (!(gap > 0) || !(zeta > 0)) return 1e300; /* only at T_lb itself */
  return sqrt(sqwi_gammadot2(nu, zeta, gap)) / c->target - 1;
}

static int state_at_x(const piece_ctx *c, double x, sqw_steady *out) {
  double T, gap;
  sqw_rates r;
  int st = at_x(c, x, 1, &T, &r, &gap);
  if (st) return st;
  if ((st = sqwi_state_from_gap(c->m, T, &r, gap, out))) return st;
  out->piece = (int)sqwi_landscape_piece(c->L, T);
  return SQW_OK;
}

/* The state on piece j (between fold j-1, or SQW_T_MAX, and fold j, or the
 * bottom), which contains the target strictly inside its range. */
static int solve_piece(const sqw_model *m, const sqwi_landscape *L, size_t j,
                       double target, sqw_steady *out) {
  double T_hot = j == 0 ? SQW_T_MAX : L->folds[j - 1].T;
  double T_cold = j == L->nfolds ? L->T_bottom : L->folds[j].T;
  piece_ctx c = {m, L, target, j == L->nfolds && isfinite(L->T_lb)};
  double a = c.in_s ? T_hot - L->T_lb : T_hot, b = c.in_s ? 0 : T_cold;
  int st = SQW_OK;
  double fa = piece_fn(a, &c, &st), fb;
  if (st) return st;
  if (c.in_s) {
    /* gammadot ~ 1/s: step s down until gammadot passes the target */
    b = a;
    fb = fa;
    for (int k = 0; fb <= 0; k++) {
      if (k > 300 || !(b > 0)) return SQW_ENOCONV;
      a = b;
      fa = fb;
      b /= 16;
      fb = piece_fn(b, &c, &st);
      if (st) return st;
    }
  } else {
    fb = piece_fn(b, &c, &st);
    if (st) return st;
  }
  double x;
  if (fa * fb > 0) {
    /* the target sits within rounding of a piece end: take that end */
    x = fabs(fa) < fabs(fb) ? a : b;
    if (!(fmin(fabs(fa), fabs(fb)) < 1e-12)) return SQW_ENOCONV;
  } else if ((st = sqwi_brent(piece_fn, &c, a, b, fa, fb, 1e-15, &x))) {
    return st;
  }
  return state_at_x(&c, x, out);
}

/* Every state at gammadot, hottest first, into out[cap]; *n the count
 * (out may be NULL with cap 0).  SQW_ERANGE when cap is too small. */
static int all_states(const sqw_model *m, const sqwi_landscape *L,
                      double target, sqw_steady *out, size_t cap,
                      size_t *n) {
  size_t count = 0, nf = L->nfolds;
  int st;
  for (size_t j = 0; j <= nf; j++) {
    sqw_steady s;
    /* a target at fold j-1: the state there, once, for both pieces */
    if (j > 0 && fabs(L->folds[j - 1].gammadot - target) <= AT_FOLD * target) {
      if ((st = sqwi_steady_n(m, L->folds[j - 1].T, &s, NULL))) return st;
      if (count < cap) out[count] = s;
      count++;
    }
    double g_hot = j == 0 ? L->G_top : L->folds[j - 1].gammadot;
    double g_cold = j == nf ? L->G_bottom : L->folds[j].gammadot;
    if (!(target > fmin(g_hot, g_cold) && target < fmax(g_hot, g_cold)))
      continue;
    if ((j > 0 && fabs(g_hot - target) <= AT_FOLD * target) ||
        (j < nf && fabs(g_cold - target) <= AT_FOLD * target))
      continue;
    if ((st = solve_piece(m, L, j, target, &s))) return st;
    if (count < cap) out[count] = s;
    count++;
  }
  *n = count;
  return count > cap ? SQW_ERANGE : SQW_OK;
}

SQW_API int sqw_steady_find(const sqw_model *m, double gammadot,
                             sqw_steady *out, size_t cap, size_t *n,
                             sqw_error *err) {
  int st;
  if ((st = sqwi_check_ptr(err, "model", m))) return st;
  if ((st = sqwi_check_dilute(err, m, "sqw_steady_find"))) return st;
  if ((st = sqwi_check_ptr(err, "n", n))) return st;
  if (cap > 0 && (st = sqwi_check_ptr(err, "out", out))) return st;
  if ((st = sqwi_check_gammadot(err, m, gammadot))) return st;
  const sqwi_landscape *L;
  st = sqwi_landscape_get(m, &L, NULL);
  if (st == SQW_ENOSOL) { /* e = 1: no sheared steady state at all */
    *n = 0;
    return SQW_OK;
  }
  if (st) return sqwi_fail(err, st, "folds of the flow curve: %s", sqw_strerror(st));
  /* count first, so that nothing is written unless everything fits */
  size_t count;
  sqw_steady buf[16];
  st = all_states(m, L, gammadot, buf, 16, &count);
  if (st == SQW_ERANGE) {
    sqw_steady *big = malloc(count * sizeof *big);
    if (!big) return sqwi_fail(err, SQW_ENOMEM, "shear states: out of memory");
    size_t again;
    st = all_states(m, L, gammadot, big, count, &again);
    if (st == SQW_OK && count <= cap) memcpy(out, big, count * sizeof *big);
    free(big);
  } else if (st == SQW_OK && count <= cap && count > 0) {
    memcpy(out, buf, count * sizeof *buf);
  }
  if (st)
    return sqwi_fail(err, st, "steady states at gammadot = %.17g: %s",
                    gammadot, sqw_strerror(st));
  if (count > cap && !(cap == 0 && !out))
    return sqwi_fail_param(err, SQW_ERANGE, "cap", -1, (double)(cap),
                    "cap = %zu is too small: gammadot = %.17g has %zu steady "
                    "states",
                    cap, gammadot, count);
  *n = count;
  return SQW_OK;
}

SQW_API int sqw_flow_curve_eval(const sqw_model *m, const double *T, size_t n,
                           sqw_steady *out, int *point_status,
                           sqw_error *err) {
  int st;
  if ((st = sqwi_check_ptr(err, "model", m))) return st;
  if ((st = sqwi_check_dilute(err, m, "sqw_flow_curve_eval"))) return st;
  if (n == 0) return SQW_OK;
  if ((st = sqwi_check_ptr(err, "T", T))) return st;
  if ((st = sqwi_check_ptr(err, "out", out))) return st;
  if ((st = sqwi_check_ptr(err, "point_status", point_status))) return st;
  for (size_t i = 0; i < n; i++)
    if ((st = sqwi_check_range_at(err, "T", (long long)i, T[i], SQW_T_MIN, SQWI_CLOSED, SQW_T_MAX, SQWI_CLOSED)))
      return st;
  /* outputs only on success: the points go to scratch first */
  sqw_steady *s = malloc(n * sizeof *s);
  int *ps = malloc(n * sizeof *ps);
  if (!s || !ps) {
    free(s);
    free(ps);
    return sqwi_fail(err, SQW_ENOMEM, "flow curve: out of memory for %zu points", n);
  }
  for (size_t i = 0; i < n; i++) {
    st = sqwi_steady_n(m, T[i], &s[i], NULL);
    if (st == SQW_ENOSOL) memset(&s[i], 0, sizeof s[i]);
    ps[i] = st;
    if (st != SQW_OK && st != SQW_ENOSOL) {
      free(s);
      free(ps);
      return sqwi_fail(err, st, "flow curve at T = %.17g: %s", T[i],
                      sqw_strerror(st));
    }
  }
  memcpy(out, s, n * sizeof *s);
  memcpy(point_status, ps, n * sizeof *ps);
  free(s);
  free(ps);
  return SQW_OK;
}
