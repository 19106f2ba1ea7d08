/* quadrature.c - adaptive Gauss-Kronrod bisection on GSL's 21-point rule.
 *
 * gsl_integration_qag/qags report a missed tolerance through gsl_error(),
 * which aborts under GSL's default handler.  The library must never let
 * that fire, so the adaptive loop is ours and a missed tolerance is a
 * status; the rule itself (gsl_integration_qk21) has no error path.
 * Intervals live on the C stack: no allocation, hence no ENOMEM. */
#include <float.h>
#include <math.h>

#include <gsl/gsl_integration.h>

#include "internal.h"

#define SQW_QUAD_LIMIT 512

typedef struct interval {
  double a, b, value, err, resabs;
} interval;

typedef struct counted {
  sqw_integrand f;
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

int sqw_quad(sqw_integrand f, void *ctx, double a, double b, double epsabs,
             double epsrel, double epsfloor, sqw_quad_result *r) {
  interval iv[SQW_QUAD_LIMIT];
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
  r->value = value;
  r->abserr = err;
  r->resabs = resabs;
  r->nevals = cf.n;
  return status;
}
