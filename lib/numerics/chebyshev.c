/* SPDX-License-Identifier: GPL-3.0-or-later */
/* chebyshev.c - piecewise Chebyshev tables of several functions at once.
 *
 * Each initial interval is fitted on first-kind Chebyshev nodes, as many
 * as the previous interval needed plus 6 (neighbours are alike:
 * one set of samples mostly suffices); if the tail of any function's
 * series is above tol times that function's size on the interval, the
 * node count is tripled (the old nodes are reused: first-kind nodes of
 * order 3n contain those of order n) up to max_nodes, and beyond that the
 * interval is bisected.  Stored series are truncated
 * where their remaining tail is below tol/4 of the size, and interleaved
 * (coefficient j of every function together), so that one Clenshaw
 * recurrence for all functions reads memory in order. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"

#define CHEB_DEPTH 12

typedef struct fitter {
  sqwi_chebtab *t;
  sqwi_sampler f;
  void *ctx;
  double tol;
  int min_nodes, max_nodes;
  size_t cap_segs, cap_coef, used_coef;
  int guess; /* first node count to try: the last accepted length + 4 */
} fitter;

static int push_segment(fitter *ft, double a, double b, int len,
                        const double *coef) {
  sqwi_chebtab *t = ft->t;
  size_t need = (size_t)len * (size_t)t->nfunc;
  if (t->nseg == (int)ft->cap_segs) {
    size_t cap = ft->cap_segs ? 2 * ft->cap_segs : 16;
    sqwi_cheb_seg *s = realloc(t->segs, cap * sizeof *s);
    if (!s) return SQW_ENOMEM;
    t->segs = s;
    ft->cap_segs = cap;
  }
  if (ft->used_coef + need > ft->cap_coef) {
    size_t cap = ft->cap_coef ? 2 * ft->cap_coef : 4096;
    while (cap < ft->used_coef + need) cap *= 2;
    double *c = realloc(t->coef, cap * sizeof *c);
    if (!c) return SQW_ENOMEM;
    t->coef = c;
    ft->cap_coef = cap;
  }
  sqwi_cheb_seg *s = &t->segs[t->nseg++];
  s->a = a;
  s->b = b;
  s->len = len;
  s->offset = ft->used_coef;
  memcpy(t->coef + ft->used_coef, coef, need * sizeof *coef);
  ft->used_coef += need;
  return SQW_OK;
}

/* Coefficients of one function from n samples on first-kind nodes;
 * ctab[j n + i] = cos(pi j (i + 1/2) / n), shared by all functions. */
static void dct(const double *v, int n, const double *ctab, double *c) {
  for (int j = 0; j < n; j++) {
    double s = 0;
    for (int i = 0; i < n; i++) s += v[i] * ctab[j * n + i];
    c[j] = (j == 0 ? 1.0 : 2.0) / n * s;
  }
}

static int fit(fitter *ft, double a, double b, int depth) {
  int nf = ft->t->nfunc, maxn = ft->max_nodes;
  double *vals = malloc((size_t)nf * maxn * sizeof *vals);
  double *next = malloc((size_t)nf * maxn * sizeof *next);
  double *coef = malloc((size_t)nf * maxn * sizeof *coef);
  double *y = malloc((size_t)nf * sizeof *y);
  double *ctab = malloc(((size_t)maxn * maxn + 4 * (size_t)maxn) * sizeof *ctab);
  int st = (vals && next && coef && y && ctab) ? SQW_OK : SQW_ENOMEM;
  int n = 0, accepted = 0;
  int first = ft->guess > ft->min_nodes ? ft->guess : ft->min_nodes;
  if (first > maxn) first = maxn;
  for (int target = first; st == SQW_OK && target <= maxn; target *= 3) {
    /* samples of order `target`; reuse the previous order's (every third) */
    for (int i = 0; i < target && st == SQW_OK; i++) {
      if (n && i % 3 == 1) {
        for (int q = 0; q < nf; q++) next[q * maxn + i] = vals[q * maxn + i / 3];
        continue;
      }
      double x = 0.5 * (a + b) + 0.5 * (b - a) * cos(M_PI * (i + 0.5) / target);
      st = ft->f(x, ft->ctx, y);
      for (int q = 0; q < nf; q++) next[q * maxn + i] = y[q];
    }
    if (st) break;
    n = target;
    memcpy(vals, next, (size_t)nf * maxn * sizeof *vals);
    int ok = 1, len = 3;
    /* cos(pi j (2i+1) / 2n) takes only the 4n values cos(pi k / 2n):
     * 4n cosines instead of n^2 (they were a tenth of a table build) */
    for (int k = 0; k < 4 * n; k++) ctab[(size_t)n * n + k] = cos(M_PI * k / (2.0 * n));
    for (int j = 0; j < n; j++)
      for (int i = 0; i < n; i++) ctab[j * n + i] = ctab[(size_t)n * n + (j * (2 * i + 1)) % (4 * n)];
    for (int q = 0; q < nf; q++) {
      double *c = coef + (size_t)q * maxn, size = 0;
      for (int i = 0; i < n; i++) {
        if (!isfinite(vals[q * maxn + i])) st = SQW_ENOCONV;
        size = fmax(size, fabs(vals[q * maxn + i]));
      }
      dct(vals + (size_t)q * maxn, n, ctab, c);
      double tail = fabs(c[n - 1]) + fabs(c[n - 2]) + fabs(c[n - 3]);
      if (!(tail <= ft->tol * size)) ok = 0;
      /* shortest series whose dropped tail is below tol/4 of the size */
      double drop = 0;
      int L = n;
      while (L > 3 && drop + fabs(c[L - 1]) <= 0.25 * ft->tol * size) drop += fabs(c[--L]);
      if (L > len) len = L;
    }
    if (st) break;
    if (ok) {
      double *packed = malloc((size_t)nf * len * sizeof *packed);
      if (!packed) { st = SQW_ENOMEM; break; }
      for (int j = 0; j < len; j++) /* interleaved: row j holds T_j of every function */
        for (int q = 0; q < nf; q++) packed[(size_t)j * nf + q] = coef[(size_t)q * maxn + j];
      st = push_segment(ft, a, b, len, packed);
      free(packed);
      accepted = 1;
      ft->guess = len + 6; /* neighbouring segments need similar lengths */
      break;
    }
  }
  free(vals);
  free(next);
  free(coef);
  free(y);
  free(ctab);
  if (st || accepted) return st;
  if (depth >= CHEB_DEPTH) return SQW_ENOCONV;
  double mid = 0.5 * (a + b);
  if ((st = fit(ft, a, mid, depth + 1))) return st;
  return fit(ft, mid, b, depth + 1);
}

int sqwi_chebtab_build(sqwi_chebtab *t, int nfunc, sqwi_sampler f, void *ctx,
                      const double *breaks, int nbreaks, double tol,
                      int min_nodes, int max_nodes) {
  memset(t, 0, sizeof *t);
  t->nfunc = nfunc;
  if (min_nodes < 4 || max_nodes < min_nodes || nfunc > SQWI_CHEB_MAXF) return SQW_EINVAL;
  fitter ft = {t, f, ctx, tol, min_nodes, max_nodes, 0, 0, 0, 0};
  int st = SQW_OK;
  t->nint = nbreaks - 1;
  t->start = malloc((size_t)(nbreaks > 1 ? nbreaks : 1) * sizeof *t->start);
  if (!t->start) st = SQW_ENOMEM;
  for (int i = 0; i + 1 < nbreaks && st == SQW_OK; i++) {
    t->start[i] = t->nseg;
    st = fit(&ft, breaks[i], breaks[i + 1], 0);
  }
  if (st) sqwi_chebtab_free(t);
  return st;
}

void sqwi_chebtab_free(sqwi_chebtab *t) {
  free(t->segs);
  free(t->coef);
  free(t->start);
  t->segs = NULL;
  t->coef = NULL;
  t->start = NULL;
  t->nseg = 0;
}

/* Clenshaw for NOUT functions at once, split into the even and the odd
 * part of each series so that two independent recurrences of half the
 * length replace one (the recurrence's latency is what a temperature
 * waits for):  with w = 2u^2 - 1, T_2k(u) = T_k(w) and T_2k+1(u) =
 * u V_k(w), where V_0 = 1, V_1 = 2w - 1 and V_k obeys the recurrence of
 * T_k.  Each step is (c - b2) + 2w b1, one multiply-add on the critical
 * path.  NOUT is a constant in each instance so that the loops unroll and
 * the recurrences stay in registers. */
#define CLENSHAW(NOUT)                                                      \
  do {                                                                      \
    double e1[SQWI_CHEB_MAXF] = {0}, e2[SQWI_CHEB_MAXF] = {0};                \
    double o1[SQWI_CHEB_MAXF] = {0}, o2[SQWI_CHEB_MAXF] = {0};                \
    for (int k = (len - 1) / 2; k >= 1; k--) {                              \
      const double *ce = c + (size_t)(2 * k) * nf;                          \
      const double *co = 2 * k + 1 < len ? ce + nf : zero;                  \
      _Pragma("GCC unroll 9") for (int q = 0; q < (NOUT); q++) {            \
        double be = (ce[q] - e2[q]) + w2 * e1[q];                           \
        double bo = (co[q] - o2[q]) + w2 * o1[q];                           \
        e2[q] = e1[q];                                                      \
        e1[q] = be;                                                         \
        o2[q] = o1[q];                                                      \
        o1[q] = bo;                                                         \
      }                                                                     \
    }                                                                       \
    const double *c1 = len > 1 ? c + nf : zero;                             \
    _Pragma("GCC unroll 9") for (int q = 0; q < (NOUT); q++)                \
        out[q] = ((c[q] - e2[q]) + w * e1[q]) +                             \
                 u * ((c1[q] - o2[q]) + (w2 - 1) * o1[q]);                  \
  } while (0)

static void seg_eval(const sqwi_chebtab *t, int k, double x, int nout,
                     double *out) {
  static const double zero[SQWI_CHEB_MAXF]; /* the coefficients past len */
  const sqwi_cheb_seg *s = &t->segs[k];
  double u = (2 * x - s->a - s->b) / (s->b - s->a), w = 2 * u * u - 1, w2 = 2 * w;
  const double *c = t->coef + s->offset;
  int nf = t->nfunc, len = s->len; /* all: a value must not depend on nout */
  switch (nout) {
  case 1: CLENSHAW(1); break;
  case 2: CLENSHAW(2); break;
  case 3: CLENSHAW(3); break;
  case 6: CLENSHAW(6); break;
  case 9: CLENSHAW(9); break;
  default: CLENSHAW(nout);
  }
}

int sqwi_chebtab_eval(const sqwi_chebtab *t, double x, int nout, double *out,
                     int *hint) {
  if (t->nseg == 0 || !(x >= t->segs[0].a) || !(x <= t->segs[t->nseg - 1].b))
    return SQW_EINVAL;
  int lo;
  if (hint && *hint >= 0 && *hint < t->nseg && t->segs[*hint].a <= x &&
      x <= t->segs[*hint].b) {
    lo = *hint; /* successive calls mostly land in the same segment */
  } else {
    int hi = t->nseg - 1;
    lo = 0;
    while (lo < hi) { /* last segment with a <= x */
      int mid = (lo + hi + 1) / 2;
      if (t->segs[mid].a <= x) lo = mid; else hi = mid - 1;
    }
    if (hint) *hint = lo;
  }
  seg_eval(t, lo, x, nout, out);
  return SQW_OK;
}

int sqwi_chebtab_eval_in(const sqwi_chebtab *t, int i, double x, int nout,
                        double *out) {
  if (i < 0 || i >= t->nint) return SQW_EINVAL;
  int k = t->start[i], end = i + 1 < t->nint ? t->start[i + 1] : t->nseg;
  if (!(x >= t->segs[k].a) || !(x <= t->segs[end - 1].b)) return SQW_EINVAL;
  while (k + 1 < end && x > t->segs[k].b) k++; /* mostly one segment */
  seg_eval(t, k, x, nout, out);
  return SQW_OK;
}
