/* SPDX-License-Identifier: GPL-3.0-or-later */
/* folds.c - the shape of the flow curve gammadot(T) (docs/physics.md sections
 * 5-6): the lower bound T_lb, every fold (extremum) on (T_lb, SQW_T_MAX],
 * and T_nu0.
 *
 * gammadot(T) can fold several times and two folds can lie arbitrarily
 * close, so a march that stops at the first sign change is not enough.
 * Instead: a log-T grid over the whole accepted range, walked from the hot
 * end; on each grid interval
 *  - a sign change of f (f = nu - zeta for T_lb, F for the folds, nu for
 *    T_nu0) is one root, solved by Brent;
 *  - no sign change, but the slope f' changes sign: f has an extremum
 *    inside, located by Brent on f'; if f changes sign there, two roots
 *    hide in the interval (the pair a coarse grid would miss), each then
 *    solved on its half.
 * A pair of folds whose shear rates agree to SQW_FOLD_FLAT is flat to
 * rounding and is dropped (documented in sqwell.h).
 *
 * For a plain-path model the grid is sampled with a fast-path twin (the
 * tables agree with the plain path to 1e-10); every bracket is checked and
 * every root solved with the model itself. */
#include <float.h>
#include <math.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"

#define GRID_PER_DECADE 24
#define SQW_FOLD_FLAT 1e-12 /* relative gammadot difference of a flat pair */
/* The gap nu - zeta is integrated from T_lb below this relative distance */
#define NEAR_LB 1e-2

double sqwi_critical_F(const sqw_rates *r) {
  double nu = r->nu.value, zeta = r->zeta.value;
  return (nu - 2 * zeta) * zeta * r->nu.d1 + nu * nu * r->zeta.d1;
}

double sqwi_critical_F1(const sqw_rates *r) {
  double nu = r->nu.value, n1 = r->nu.d1, n2 = r->nu.d2;
  double z = r->zeta.value, z1 = r->zeta.d1, z2 = r->zeta.d2;
  return (n1 - 2 * z1) * z * n1 + (nu - 2 * z) * z1 * n1 +
         (nu - 2 * z) * z * n2 + 2 * nu * n1 * z1 + nu * nu * z2;
}

/* The functions whose roots the scan looks for, and their slopes. */
enum { FN_GAP, FN_GAP1, FN_F, FN_F1, FN_NU, FN_NU1 };

static double fn_of(int which, const sqw_rates *r) {
  switch (which) {
  case FN_GAP: return r->nu.value - r->zeta.value;
  case FN_GAP1: return r->nu.d1 - r->zeta.d1;
  case FN_F: return sqwi_critical_F(r);
  case FN_F1: return sqwi_critical_F1(r);
  case FN_NU: return r->nu.value;
  default: return r->nu.d1;
  }
}

typedef struct fn_ctx {
  const sqw_model *m;
  int which;
  long *nevals;
} fn_ctx;

static double fn_eval(double T, void *p, int *status) {
  const fn_ctx *c = p;
  sqw_rates r;
  int nd = c->which == FN_F1 ? 2 : 1;
  int st = sqwi_rates_n(c->m, T, nd, &r, c->nevals);
  if (st) {
    *status = st;
    return 0;
  }
  return fn_of(c->which, &r);
}

/* Root of fn `which` of the model on [a, b]; the bracket is checked with
 * the model itself (it came from the grid, maybe sampled by the twin). */
static int solve(const sqw_model *m, int which, double a, double b,
                 double xtol, double *root, long *nevals) {
  fn_ctx c = {m, which, nevals};
  int st = SQW_OK;
  double fa = fn_eval(a, &c, &st), fb = fn_eval(b, &c, &st);
  if (st) return st;
  if (fa * fb > 0) return SQW_ENOCONV; /* twin and model disagree */
  return sqwi_brent(fn_eval, &c, a, b, fa, fb, xtol, root);
}

/* Roots of f on the grid interval [a, b] (f(a) = fa, f(b) = fb, slopes
 * sa, sb), hottest first into r[0..1]; *k gets 0, 1 or 2. */
static int interval_roots(const sqw_model *m, int which, double a, double b,
                          double fa, double fb, double sa, double sb,
                          double xtol, double r[2], int *k, long *nevals) {
  *k = 0;
  if (fa == 0 || fb == 0 || (fa < 0) != (fb < 0)) {
    if (fb == 0) { r[(*k)++] = b; return SQW_OK; }
    if (fa == 0) return SQW_OK; /* belongs to the next interval down */
    *k = 1;
    return solve(m, which, a, b, xtol, &r[0], nevals);
  }
  if (!((sa < 0) != (sb < 0)) || sa == 0 || sb == 0) return SQW_OK;
  double x;
  int st = solve(m, which + 1, a, b, 1e-12, &x, nevals);
  if (st) return st;
  fn_ctx c = {m, which, nevals};
  double fx = fn_eval(x, &c, &st);
  if (st) return st;
  if (fx == 0 || (fx < 0) != (fb < 0)) {
    if (fx == 0) { r[(*k)++] = x; return SQW_OK; }
    if ((st = solve(m, which, x, b, xtol, &r[0], nevals))) return st;
    if ((st = solve(m, which, a, x, xtol, &r[1], nevals))) return st;
    *k = 2;
  }
  return SQW_OK;
}

typedef struct grid_pt {
  double T;
  int ok;    /* rates evaluated */
  double f[6]; /* fn_of for every FN_ */
} grid_pt;

static int grid_eval(const sqw_model *scan, double T, grid_pt *p,
                     long *nevals) {
  sqw_rates r;
  int st = sqwi_rates_n(scan, T, 2, &r, nevals);
  if (st) return st;
  p->T = T;
  p->ok = 1;
  for (int i = 0; i < 6; i++) p->f[i] = fn_of(i, &r);
  return SQW_OK;
}

/* gammadot from rates and a gap nu - zeta known better than their
 * difference; NaN outside the steady region. */
static double gammadot_of(const sqw_rates *r, double gap) {
  double nu = r->nu.value, zeta = r->zeta.value;
  if (!(zeta > 0) || !(gap > 0)) return NAN;
  return sqrt(sqwi_gammadot2(nu, zeta, gap));
}

/* Drops adjacent fold pairs that are flat to rounding, then names the
 * kinds: F > 0 at SQW_T_MAX and every fold is a simple root of F, so going
 * down in T the first fold is a minimum and the kinds alternate. */
static void tidy_folds(sqwi_landscape *L) {
  size_t n = L->nfolds, w = 0;
  sqw_fold *f = L->folds;
  for (size_t i = 0; i < n; i++) {
    if (w > 0 && fabs(f[w - 1].gammadot - f[i].gammadot) <=
                     SQW_FOLD_FLAT * f[i].gammadot) {
      w--; /* the pair cancels */
      continue;
    }
    f[w++] = f[i];
  }
  L->nfolds = w;
  for (size_t i = 0; i < w; i++)
    f[i].kind = i % 2 == 0 ? SQW_FOLD_MIN : SQW_FOLD_MAX;
}

static int add_fold(const sqw_model *m, sqwi_landscape *L, size_t *cap,
                    double T, long *nevals) {
  sqw_rates r;
  int st = sqwi_rates_n(m, T, 2, &r, nevals);
  if (st) return st;
  if (L->nfolds == *cap) {
    size_t nc = *cap ? 2 * *cap : 8;
    sqw_fold *nf = realloc(L->folds, nc * sizeof *nf);
    if (!nf) return SQW_ENOMEM;
    L->folds = nf;
    *cap = nc;
  }
  double gap = r.nu.value - r.zeta.value;
  sqw_fold *f = &L->folds[L->nfolds++];
  memset(f, 0, sizeof *f);
  f->T = T;
  f->gammadot = gammadot_of(&r, gap);
  f->eta = m->nstar * T * gap / (r.nu.value * r.nu.value);
  f->kind = SQW_FOLD_MIN; /* named in tidy_folds */
  return isfinite(f->gammadot) ? SQW_OK : SQW_ENOCONV;
}

/* The whole analysis, sampling with `scan` and solving with `m`. */
static int analyse(const sqw_model *m, const sqw_model *scan,
                   sqwi_landscape *L, long *nevals) {
  size_t cap = 0;
  L->nfolds = 0;
  L->folds = NULL;
  L->T_lb = L->T_nu0 = NAN;
  double step = pow(10.0, 1.0 / GRID_PER_DECADE);
  int ngrid = (int)ceil(log10(SQW_T_MAX / SQW_T_MIN) * GRID_PER_DECADE);
  grid_pt hi, lo;
  int st = grid_eval(scan, SQW_T_MAX, &hi, nevals);
  if (st) return st;
  {
    sqw_rates r;
    if ((st = sqwi_rates_n(m, SQW_T_MAX, 1, &r, nevals))) return st;
    if (!(r.zeta.value > 0)) return SQW_ENOSOL; /* e = 1 */
    if (!(hi.f[FN_GAP] > 0) || !(hi.f[FN_F] > 0)) return SQW_ENOCONV;
    L->G_top = gammadot_of(&r, r.nu.value - r.zeta.value);
  }
  /* stage 0: folds and T_lb; stage 1: T_nu0 below T_lb */
  int stage = 0;
  for (int i = 1; i <= ngrid; i++) {
    double T = i == ngrid ? SQW_T_MIN : SQW_T_MAX / pow(step, i);
    if ((st = grid_eval(scan, T, &lo, nevals))) return st;
    double r[2];
    int k;
    if (stage == 0) {
      /* T_lb: the hottest root of nu - zeta */
      if ((st = interval_roots(m, FN_GAP, lo.T, hi.T, lo.f[FN_GAP],
                               hi.f[FN_GAP], lo.f[FN_GAP1], hi.f[FN_GAP1], 0,
                               r, &k, nevals)))
        return st;
      double a = lo.T;
      if (k > 0) a = L->T_lb = r[0];
      /* folds on (a, hi.T]; F(T_lb) = -zeta^2 (nu' - zeta') < 0 */
      double fa = lo.f[FN_F], sa = lo.f[FN_F1];
      if (k > 0) {
        grid_pt at;
        if ((st = grid_eval(m, a, &at, nevals))) return st;
        fa = at.f[FN_F];
        sa = at.f[FN_F1];
      }
      int kf;
      double rf[2];
      if ((st = interval_roots(m, FN_F, a, hi.T, fa, hi.f[FN_F], sa,
                               hi.f[FN_F1], 1e-14, rf, &kf, nevals)))
        return st;
      for (int j = 0; j < kf; j++)
        if (!(k > 0 && rf[j] <= L->T_lb) &&
            (st = add_fold(m, L, &cap, rf[j], nevals)))
          return st;
      if (k > 0) {
        stage = 1;
        /* nu > zeta > 0 just above T_lb: the nu search starts there */
        hi = lo;
        if ((st = grid_eval(scan, L->T_lb, &hi, nevals))) return st;
        if (!(hi.f[FN_NU] > 0)) break;
        continue;
      }
    } else {
      if ((st = interval_roots(m, FN_NU, lo.T, hi.T, lo.f[FN_NU],
                               hi.f[FN_NU], lo.f[FN_NU1], hi.f[FN_NU1], 1e-14,
                               r, &k, nevals)))
        return st;
      if (k > 0) {
        L->T_nu0 = r[0];
        break;
      }
    }
    hi = lo;
  }
  tidy_folds(L);
  L->T_bottom = isfinite(L->T_lb) ? L->T_lb : SQW_T_MIN;
  if (isfinite(L->T_lb)) {
    L->G_bottom = INFINITY;
  } else {
    sqw_rates r;
    if ((st = sqwi_rates_n(m, SQW_T_MIN, 1, &r, nevals))) return st;
    L->G_bottom = gammadot_of(&r, r.nu.value - r.zeta.value);
    if (!isfinite(L->G_bottom)) return SQW_ENOCONV;
  }
  return SQW_OK;
}

/* The analysis, packed into one block (the model frees it with free()). */
static sqwi_landscape *landscape_new(const sqw_model *m, long *nevals) {
  sqwi_landscape work = {0};
  const sqw_model *scan = m;
  sqw_model *twin = NULL;
  if (!m->fast) {
    sqw_params p = m->p;
    p.method = SQW_METHOD_FAST;
    if (sqw_model_new(&p, &twin, NULL) == SQW_OK && twin->fast) scan = twin;
  }
  work.status = analyse(m, scan, &work, nevals);
  sqw_model_free(twin);
  if (work.status) work.nfolds = 0;
  sqwi_landscape *L = malloc(sizeof *L + work.nfolds * sizeof(sqw_fold));
  if (L) {
    *L = work;
    L->folds = (sqw_fold *)(L + 1);
    if (work.nfolds) memcpy(L->folds, work.folds, work.nfolds * sizeof(sqw_fold));
  }
  free(work.folds);
  return L;
}

/* Computed once per model on first use and kept: the model stays
 * logically immutable, and concurrent first callers race benignly (the
 * loser frees its copy). */
int sqwi_landscape_get(const sqw_model *m, const sqwi_landscape **out,
                      long *nevals) {
  sqw_model *mm = (sqw_model *)m; /* the cache is not part of the value */
  sqwi_landscape *L = atomic_load_explicit(&mm->land, memory_order_acquire);
  if (!L) {
    sqwi_landscape *fresh = landscape_new(m, nevals);
    if (!fresh) return SQW_ENOMEM;
    if (fresh->status == SQW_ENOMEM) { /* not kept: may pass next time */
      free(fresh);
      return SQW_ENOMEM;
    }
    sqwi_landscape *expected = NULL;
    if (atomic_compare_exchange_strong_explicit(&mm->land, &expected, fresh,
                                                memory_order_acq_rel,
                                                memory_order_acquire))
      L = fresh;
    else {
      free(fresh);
      L = expected;
    }
  }
  *out = L;
  return L->status;
}

size_t sqwi_landscape_piece(const sqwi_landscape *L, double T) {
  size_t k = 0;
  while (k < L->nfolds && L->folds[k].T > T) k++;
  return k;
}

/* 4-point Gauss-Legendre nodes and weights on [-1, 1] */
static const double GL_X[4] = {-0.86113631159405257522, -0.33998104358485626480,
                               0.33998104358485626480, 0.86113631159405257522};
static const double GL_W[4] = {0.34785484513745385737, 0.65214515486254614263,
                               0.65214515486254614263, 0.34785484513745385737};

int sqwi_gap_above_lb(const sqw_model *m, const sqwi_landscape *L, double s,
                     double *gap, long *nevals) {
  double sum = 0;
  for (int i = 0; i < 4; i++) {
    sqw_rates r;
    int st = sqwi_rates_n(m, L->T_lb + 0.5 * s * (1 + GL_X[i]), 1, &r, nevals);
    if (st) return st;
    sum += GL_W[i] * (r.nu.d1 - r.zeta.d1);
  }
  *gap = 0.5 * s * sum;
  return SQW_OK;
}

int sqwi_gap_at(const sqw_model *m, const sqwi_landscape *L, double T,
               const sqw_rates *r, double *gap, long *nevals) {
  if (isfinite(L->T_lb) && T > L->T_lb && T - L->T_lb < NEAR_LB * L->T_lb)
    return sqwi_gap_above_lb(m, L, T - L->T_lb, gap, nevals);
  *gap = r->nu.value - r->zeta.value;
  return SQW_OK;
}

int sqwi_near_lb(const sqwi_landscape *L, double s) {
  return isfinite(L->T_lb) && s < NEAR_LB * L->T_lb;
}
