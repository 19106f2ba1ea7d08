/* SPDX-License-Identifier: GPL-3.0-or-later */
/* quadrature.c - adaptive Gauss-Kronrod bisection on GSL's 21-point rule.
 *
 * gsl_integration_qag/qags report a missed tolerance through gsl_error(),
 * which aborts under GSL's default handler.  The library must never let
 * that fire, so the adaptive loop is ours and a missed tolerance is a
 * status; the rule itself (gsl_integration_qk21) has no error path.
 * The first intervals live on the C stack (most integrals need only a
 * few); beyond those they move to the heap, so that a nest of these
 * loops fits in a caller's small thread stack (SQW_ENOMEM if malloc
 * fails). */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_integration.h>

#include "internal.h"

#define SQW_QUAD_LIMIT 512
#define QUAD_ON_STACK 24

/* Room for one more of n intervals of `size` bytes in *buf (capacity
 * *cap, first the stack array `small`): SQW_OK, or SQW_ENOMEM. */
static int grow(void **buf, int *cap, int n, size_t size, void *small,
                int limit) {
  if (n < *cap) return SQW_OK;
  void *big = malloc((size_t)limit * size);
  if (!big) return SQW_ENOMEM;
  memcpy(big, *buf, (size_t)n * size);
  if (*buf != small) free(*buf);
  *buf = big;
  *cap = limit;
  return SQW_OK;
}

typedef struct interval {
  double a, b, value, err, resabs;
} interval;

typedef struct counted {
  sqwi_integrand f;
  void *ctx;
  long n;
} counted;

static double counted_eval(double x, void *p) {
  counted *c = p;
  c->n++;
  return c->f(x, c->ctx);
}

static void rule(const gsl_function *g, interval *iv) {
  double resasc;
  gsl_integration_qk21(g, iv->a, iv->b, &iv->value, &iv->err, &iv->resabs,
                       &resasc);
}

int sqwi_quad(sqwi_integrand f, void *ctx, double a, double b, double epsabs,
             double epsrel, double epsfloor, sqwi_quad_result *r) {
  interval small[QUAD_ON_STACK], *iv = small;
  int cap = QUAD_ON_STACK;
  counted cf = {f, ctx, 0};
  gsl_function g = {counted_eval, &cf};
  int n = 1, status = SQW_OK;
  /* The 21-point rule never reports less than 50 eps Int|f| per interval
   * (its roundoff floor); asking for less could never be met. */
  if (epsfloor < 64 * DBL_EPSILON) epsfloor = 64 * DBL_EPSILON;
  iv[0].a = a;
  iv[0].b = b;
  rule(&g, &iv[0]);
  double value = iv[0].value, err = iv[0].err, resabs = iv[0].resabs;
  for (;;) {
    if (!isfinite(value) || !isfinite(err)) {
      status = SQW_ENOCONV;
      break;
    }
    double tol = fmax(epsabs, fmax(epsrel * fabs(value), epsfloor * resabs));
    if (err <= tol) break;
    if (n == SQW_QUAD_LIMIT) {
      status = SQW_ENOCONV;
      break;
    }
    int worst = 0;
    for (int i = 1; i < n; i++)
      if (iv[i].err > iv[worst].err) worst = i;
    interval *w = &iv[worst];
    double mid = 0.5 * (w->a + w->b);
    if (!(mid > w->a && mid < w->b)) { /* cannot split any further */
      status = SQW_ENOCONV;
      break;
    }
    interval left = {w->a, mid, 0, 0, 0}, right = {mid, w->b, 0, 0, 0};
    void *buf = iv;
    if ((status = grow(&buf, &cap, n, sizeof *iv, small, SQW_QUAD_LIMIT))) break;
    iv = buf;
    w = &iv[worst];
    rule(&g, &left);
    rule(&g, &right);
    value += left.value + right.value - w->value;
    err += left.err + right.err - w->err;
    resabs += left.resabs + right.resabs - w->resabs;
    *w = left;
    iv[n++] = right;
    /* Re-sum now and then so the running totals do not drift. */
    if ((n & 63) == 0) {
      value = err = resabs = 0;
      for (int i = 0; i < n; i++) {
        value += iv[i].value;
        err += iv[i].err;
        resabs += iv[i].resabs;
      }
    }
  }
  /* Final totals summed afresh, smallest drift. */
  value = err = resabs = 0;
  for (int i = 0; i < n; i++) {
    value += iv[i].value;
    err += iv[i].err;
    resabs += iv[i].resabs;
  }
  if (iv != small) free(iv);
  r->value = value;
  r->abserr = err;
  r->resabs = resabs;
  r->nevals = cf.n;
  return status;
}

/* ------------------------------------------------------------------ */
/* Vector version: several integrands sharing their nodes              */
/* ------------------------------------------------------------------ */

/* Gauss-Legendre 16 and 8 points on [-1, 1] (positive half, symmetric). */
static const double gl16[8][2] = {
    {0.989400934991649932601, 0.027152459411754094807},
    {0.944575023073232576090, 0.062253523938647892836},
    {0.865631202387831743866, 0.095158511682492784821},
    {0.755404408355003033891, 0.124628971255533872049},
    {0.617876244402643748452, 0.149595988816576732093},
    {0.458016777657227386350, 0.169156519395002538251},
    {0.281603550779258913231, 0.182603415044923588872},
    {0.095012509837637440174, 0.189450610455068496301}};
static const double gl8[4][2] = {
    {0.960289856497536231661, 0.101228536290376259222},
    {0.796666477413626739621, 0.222381034453374470600},
    {0.525532409916328985830, 0.313706645877887287284},
    {0.183434642495649804950, 0.362683783378361983003}};

#define VLIMIT 256
#define ERR_SAFETY 1e3

typedef struct vinterval {
  double a, b, val[SQWI_QVEC_MAX], err[SQWI_QVEC_MAX], abs[SQWI_QVEC_MAX];
} vinterval;

/* G16 on the interval, with |G16 - G8| as the measure of G8's error.  For
 * the analytic integrands it is used on, G16 squares that error relative
 * to the size of the integral; kept with a safety factor and never below
 * the rounding level. */
static void vrule(sqwi_vintegrand f, void *ctx, int n, vinterval *iv,
                  long *nevals) {
  double mid = 0.5 * (iv->a + iv->b), half = 0.5 * (iv->b - iv->a);
  double v16[SQWI_QVEC_MAX] = {0}, v8[SQWI_QVEC_MAX] = {0}, a16[SQWI_QVEC_MAX] = {0};
  double y[SQWI_QVEC_MAX];
  for (int i = 0; i < 8; i++)
    for (int side = -1; side <= 1; side += 2) {
      f(mid + side * half * gl16[i][0], ctx, y);
      for (int q = 0; q < n; q++) {
        v16[q] += gl16[i][1] * y[q];
        a16[q] += gl16[i][1] * fabs(y[q]);
      }
    }
  for (int i = 0; i < 4; i++)
    for (int side = -1; side <= 1; side += 2) {
      f(mid + side * half * gl8[i][0], ctx, y);
      for (int q = 0; q < n; q++) v8[q] += gl8[i][1] * y[q];
    }
  *nevals += 24;
  for (int q = 0; q < n; q++) {
    double d = half * fabs(v16[q] - v8[q]), size = half * a16[q];
    iv->val[q] = half * v16[q];
    iv->abs[q] = size;
    iv->err[q] = size > 0 ? fmax(ERR_SAFETY * d * (d / size), 1e-16 * size) : d;
  }
}

int sqwi_quad_vec(sqwi_vintegrand f, void *ctx, int n, double a, double b,
                 int panels, double epsabs, double epsrel, double epsfloor,
                 double *out, long *nevals) {
  vinterval small[QUAD_ON_STACK / 2], *iv = small;
  int cap = QUAD_ON_STACK / 2;
  long count = 0;
  int nint = panels < 1 ? 1 : panels > cap ? cap : panels, status = SQW_OK;
  double tot[SQWI_QVEC_MAX];
  for (int i = 0; i < nint; i++) {
    iv[i].a = i ? iv[i - 1].b : a;
    iv[i].b = i == nint - 1 ? b : a + (b - a) * (i + 1) / nint;
    vrule(f, ctx, n, &iv[i], &count);
  }
  for (;;) {
    double err[SQWI_QVEC_MAX] = {0}, ab[SQWI_QVEC_MAX] = {0}, tol[SQWI_QVEC_MAX];
    for (int q = 0; q < n; q++) tot[q] = 0;
    for (int i = 0; i < nint; i++)
      for (int q = 0; q < n; q++) {
        tot[q] += iv[i].val[q];
        err[q] += iv[i].err[q];
        ab[q] += iv[i].abs[q];
      }
    int done = 1;
    for (int q = 0; q < n; q++) {
      tol[q] = fmax(epsabs, fmax(epsrel * fabs(tot[q]), epsfloor * ab[q]));
      if (!(err[q] <= tol[q])) done = 0;
      if (!isfinite(tot[q])) status = SQW_ENOCONV;
    }
    if (done || status) break;
    if (nint == VLIMIT) { status = SQW_ENOCONV; break; }
    /* split the interval that is worst for any component */
    int worst = 0;
    double wv = -1;
    for (int i = 0; i < nint; i++)
      for (int q = 0; q < n; q++) {
        double r = tol[q] > 0 ? iv[i].err[q] / tol[q] : iv[i].err[q];
        if (r > wv) { wv = r; worst = i; }
      }
    void *buf = iv;
    if ((status = grow(&buf, &cap, nint, sizeof *iv, small, VLIMIT))) break;
    iv = buf;
    vinterval *w = &iv[worst];
    double mid = 0.5 * (w->a + w->b);
    if (!(mid > w->a && mid < w->b)) { status = SQW_ENOCONV; break; }
    vinterval right;
    right.a = mid;
    right.b = w->b;
    w->b = mid;
    vrule(f, ctx, n, w, &count);
    vrule(f, ctx, n, &right, &count);
    iv[nint++] = right;
  }
  if (iv != small) free(iv);
  for (int q = 0; q < n; q++) out[q] = tot[q];
  if (nevals) *nevals += count;
  return status;
}
