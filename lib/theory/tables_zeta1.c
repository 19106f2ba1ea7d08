/* SPDX-License-Identifier: GPL-3.0-or-later */
/* tables_zeta1.c - the zeta1 closed form (docs/physics.md s.3) for the fast
 * path: the same incomplete gamma functions as zeta1.c's
 * sqwi_zeta1_closed, which stays the plain path's and this one's oracle,
 * computed together instead of one by one.
 *
 * zeta1 and its T-derivatives are sums of S_n P(n, x) and S_n Q(n, x),
 * x = c_lambda^2/(2T), n = 1 .. 3 + nderiv, S_n = (2T)^n (n-1)!/2.  With
 * t_k = x^k/k!:  Q(n, x) = e^-x (t_0 + ... + t_(n-1)), all terms positive;
 * P(n, x) = 1 - Q(n, x) where x >= n_max = 5 (P >= 1/2 there: no
 * cancellation), else one series for P(n_max, x) and then
 * P(n, x) = P(n + 1, x) + e^-x t_n downwards, again sums of positive
 * terms.  One exponential and at most one series per temperature. */
#include <math.h>

#include "internal.h"

#define NMAX 5

/* 1/k for the series: multiplications instead of divisions on the
 * recurrence's path (constant expressions, folded by the compiler). */
#define R(k) (1.0 / (k))
#define R8(k) R(k), R(k + 1), R(k + 2), R(k + 3), R(k + 4), R(k + 5), R(k + 6), R(k + 7)
static const double inv[64] = {0, R(1), R(2), R(3), R(4), R(5), R(6), R(7),
                               R8(8), R8(16), R8(24), R8(32), R8(40), R8(48), R8(56)};

void sqwi_zeta1_fast(const sqw_model *m, double T, int nderiv, sqw_fn3 *out) {
  /* every P, Q up to NMAX, so that a value does not depend on nderiv */
  int nmax = NMAX, nd = nderiv < 0 ? 0 : nderiv > 2 ? 2 : nderiv;
  double x = m->cl2 / (2 * T), ex = exp(-x);
  double t[NMAX + 1], Q[NMAX + 1], P[NMAX + 1], S[NMAX + 1];
  t[0] = 1;
  Q[0] = 0;
  S[1] = T;
  for (int n = 1; n <= nmax; n++) {
    t[n] = t[n - 1] * x / n;
    Q[n] = Q[n - 1] + ex * t[n - 1];
    if (n > 1) S[n] = S[n - 1] * 2 * T * (n - 1);
  }
  if (x >= nmax) {
    for (int n = 1; n <= nmax; n++) P[n] = 1 - Q[n];
  } else {
    /* P(nmax) = e^-x t_nmax (1 + x/(nmax+1) + x^2/((nmax+1)(nmax+2)) + ...) */
    double term = 1, sum = 1;
    for (int k = nmax + 1; k < nmax + 200 && term > 1e-18 * sum; k++) {
      term *= k < 64 ? x * inv[k] : x / k;
      sum += term;
    }
    P[nmax] = ex * t[nmax] * sum;
    for (int n = nmax - 1; n >= 1; n--) P[n] = P[n + 1] + ex * t[n];
  }
  /* c^5 Z(c) = a5 c^5 + a3 c^3 + a1 c below and above c_lambda (see
   * zeta1.c): coefficients of c^1, c^3, c^5 */
  double l2 = m->lambda2;
  const double lo[3] = {0, l2, l2 * (2 - l2) / 4}, hi[3] = {1, 1, 0.25};
  double M[3] = {0, NAN, NAN}; /* extra power of c: 0, 2, 4 */
  for (int e = 0; e <= nd; e++) {
    M[e] = 0;
    for (int i = 0; i < 3; i++) {
      int n = i + 1 + e;
      M[e] += S[n] * (lo[i] * P[n] + hi[i] * Q[n]);
    }
  }
  double K = 4.0 / 3.0, T2 = T * T;
  out->value = K * M[0];
  out->d1 = K * M[1] / (2 * T2);
  out->d2 = K * (M[2] / (4 * T2 * T2) - M[1] / (T2 * T));
}
