/* SPDX-License-Identifier: GPL-3.0-or-later */
/* jacobian.c - the 3x3 matrices of linear stability at a steady state and
 * their eigenvalues (docs/physics.md section 7).
 *
 * Eigenvalues from the characteristic cubic (gsl_poly_complex_solve_cubic,
 * a closed form with no error path and no allocation), each polished by
 * Newton steps on the cubic. */
#include <math.h>
#include <string.h>

#include <gsl/gsl_complex.h>
#include <gsl/gsl_poly.h>

#include "internal.h"

/* Complex arithmetic by hand: GSL's are calls into the shared library,
 * and a 1000-point flow curve polishes 3000 roots (a tenth of the run). */
static sqw_complex cmul(sqw_complex x, sqw_complex y) {
  sqw_complex r = {x.re * y.re - x.im * y.im, x.re * y.im + x.im * y.re};
  return r;
}
static double cabs2(sqw_complex x) { return x.re * x.re + x.im * x.im; }

/* s^3 + a s^2 + b s + c (Horner) and its derivative 3 s^2 + 2 a s + b. */
static sqw_complex cubic(sqw_complex z, double a, double b, double c) {
  sqw_complex p = {z.re + a, z.im};
  p = cmul(p, z);
  p.re += b;
  p = cmul(p, z);
  p.re += c;
  return p;
}
static sqw_complex cubic_slope(sqw_complex z, double a, double b) {
  sqw_complex p = {3 * z.re + 2 * a, 3 * z.im};
  p = cmul(p, z);
  p.re += b;
  return p;
}

/* Newton polish of a root of s^3 + a s^2 + b s + c, kept while it helps. */
static sqw_complex polish(sqw_complex z, double a, double b, double c) {
  sqw_complex p = cubic(z, a, b, c);
  for (int it = 0; it < 3; it++) {
    sqw_complex dp = cubic_slope(z, a, b);
    double d2 = cabs2(dp);
    if (d2 == 0 || !isfinite(d2)) break;
    /* p / dp = p conj(dp) / |dp|^2 */
    sqw_complex q = {(p.re * dp.re + p.im * dp.im) / d2, (p.im * dp.re - p.re * dp.im) / d2};
    sqw_complex zn = {z.re - q.re, z.im - q.im}, pn = cubic(zn, a, b, c);
    if (!(cabs2(pn) < cabs2(p))) break;
    z = zn;
    p = pn;
  }
  return z;
}

void sqwi_stability_from(const sqw_steady *s, const sqw_rates *r,
                        sqw_matrix which, sqw_stability *out) {
  double g = s->gammadot, T = s->T, dP = s->dP, Pxy = s->Pxy;
  double nu = r->nu.value, nuT = r->nu.d1, zeta = r->zeta.value, zetaT = r->zeta.d1;
  memset(out, 0, sizeof *out);
  double (*M)[3] = out->M;
  /* fixed shear rate: linearisation of the moment equations of s.5 */
  M[0][0] = -(zeta + zetaT * T); M[0][1] = 0;      M[0][2] = -2.0 / 3.0 * g;
  M[1][0] = -nuT * dP;           M[1][1] = -nu;    M[1][2] = -2 * g;
  M[2][0] = -(g + nuT * Pxy);    M[2][1] = g / 3;  M[2][2] = -nu;
  if (which == SQW_MATRIX_PAPER) { /* gammadot follows T along the curve */
    double gT = s->dgammadot_dT;
    M[0][0] -= 2.0 / 3.0 * gT * Pxy;
    M[1][0] -= 2 * gT * Pxy;
    M[2][0] -= gT * (T - dP / 3);
  }
  out->T = T;
  out->matrix = which;
  out->A1 = -(M[0][0] + M[1][1] + M[2][2]);
  out->A2 = M[0][0] * M[1][1] - M[0][1] * M[1][0] + M[0][0] * M[2][2] -
            M[0][2] * M[2][0] + M[1][1] * M[2][2] - M[1][2] * M[2][1];
  double det = M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1]) -
               M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0]) +
               M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0]);
  out->A3 = -det;
  out->s_linear = -out->A3 / out->A2;
  gsl_complex z[3];
  gsl_poly_complex_solve_cubic(out->A1, out->A2, out->A3, &z[0], &z[1], &z[2]);
  for (int i = 0; i < 3; i++) {
    sqw_complex zi = {GSL_REAL(z[i]), GSL_IMAG(z[i])};
    out->eig[i] = polish(zi, out->A1, out->A2, out->A3);
  }
  /* sort by decreasing real part (then imaginary part) */
  for (int i = 0; i < 3; i++)
    for (int j = i + 1; j < 3; j++) {
      sqw_complex a = out->eig[i], b = out->eig[j];
      if (b.re > a.re || (b.re == a.re && b.im > a.im)) {
        out->eig[i] = b;
        out->eig[j] = a;
      }
    }
}
