/* SPDX-License-Identifier: GPL-3.0-or-later */
/* zeta1.c - the cooling integral zeta1(T) in closed form (docs/physics.md
 * section 3): its b-integral is elementary, and the c-integral a sum of
 * incomplete gamma functions of integer order on either side of c_lambda.
 * The quadrature of its definition (outer.c) is the test oracle. */
#include <math.h>

#include "internal.h"

/* ------------------------------------------------------------------ */

/* Regularised incomplete gamma functions of integer order n >= 1,
 * P(n,x) + Q(n,x) = 1, each to full relative precision; ex = exp(-x). */
static double gamma_Q(int n, double x, double ex) {
  double term = 1, sum = 1;
  for (int k = 1; k < n; k++) {
    term *= x / k;
    sum += term;
  }
  return ex * sum;
}

static double gamma_P(int n, double x, double ex) {
  if (x >= n) return 1 - gamma_Q(n, x, ex);
  /* P = e^-x x^n/n! (1 + x/(n+1) + x^2/((n+1)(n+2)) + ...), no cancellation */
  double lead = ex;
  for (int k = 1; k <= n; k++) lead *= x / k;
  double term = 1, sum = 1;
  for (int k = n + 1; k < n + 200 && term > 1e-18 * sum; k++) {
    term *= x / k;
    sum += term;
  }
  return lead * sum;
}

/* Int_0^cl and Int_cl^inf of c^j exp(-c^2/(2T)) dc, j odd.  With
 * n = (j+1)/2 and x = cl^2/(2T): (2T)^n/2 (n-1)! {P, Q}(n, x). */
static void gauss_moment(int j, double T, double x, double ex, double *below,
                         double *above) {
  int n = (j + 1) / 2;
  double scale = 0.5;
  for (int k = 1; k <= n; k++) scale *= 2 * T;
  for (int k = 2; k < n; k++) scale *= k;
  *below = scale * gamma_P(n, x, ex);
  *above = scale * gamma_Q(n, x, ex);
}

/* c^5 Z(c) = a5 c^5 + a3 c^3 + a1 c on each side of c_lambda, Z the
 * elementary b-integral:  below: lambda^2 N^2/2 - lambda^4/4,
 * above: N^4/4, N^2 = 1 + 2/c^2. */
static double zeta1_moment(const sqw_model *m, int extra, double T, double x,
                           double ex) {
  double l2 = m->lambda2;
  double lo_coef[3] = {0, l2, l2 * (2 - l2) / 4}; /* c^1, c^3, c^5 */
  double hi_coef[3] = {1, 1, 0.25};
  double total = 0;
  for (int i = 0; i < 3; i++) {
    double below, above;
    gauss_moment(2 * i + 1 + extra, T, x, ex, &below, &above);
    total += lo_coef[i] * below + hi_coef[i] * above;
  }
  return total;
}

void sqwi_zeta1_closed(const sqw_model *m, double T, sqw_fn3 *out) {
  double T2 = T * T, T3 = T2 * T, T4 = T2 * T2;
  double x = m->cl2 / (2 * T), ex = exp(-x);
  double M0 = zeta1_moment(m, 0, T, x, ex), M2 = zeta1_moment(m, 2, T, x, ex);
  double M4 = zeta1_moment(m, 4, T, x, ex);
  double K = 4.0 / 3.0;
  out->value = K * M0;
  out->d1 = K * M2 / (2 * T2);
  out->d2 = K * (M4 / (4 * T4) - M2 / T3);
}
