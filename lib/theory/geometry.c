/* SPDX-License-Identifier: GPL-3.0-or-later */
/* geometry.c - two-body geometry of the square well (docs/physics.md section 2).
 *
 * c is the relative speed in units of sqrt(2 eps/m), b the impact parameter
 * in units of d.  The functions here are the formulas as the spec writes
 * them; kernels.c uses rewritten, well-conditioned forms and is tested
 * against these. */
#include <math.h>

#include "internal.h"

void sqwi_speed_init(sqwi_speed *s, double c, double cl2_minus_c2,
                    double lambda, double cl2) {
  double c2 = c * c;
  s->c = c;
  s->N2m1 = 2.0 / c2;
  s->N2 = 1.0 + s->N2m1;
  s->N = sqrt(s->N2);
  /* N^2 - lambda^2 = 2/c^2 - 2/cl^2, written so that it keeps its digits
   * when c is close to c_lambda. */
  s->kappa = 2.0 * cl2_minus_c2 / (c2 * cl2);
  s->lambda = lambda;
  s->lambda2 = lambda * lambda;
  s->grazing = cl2_minus_c2 < 0;
}

double sqwi_chi0_core(const sqwi_speed *s, double b) {
  double l = s->lambda, N = s->N;
  return M_PI - 2 * asin(b / l) - 2 * asin(b / N) + 2 * asin(b / (N * l));
}

double sqwi_chi0_grazing(const sqwi_speed *s, double b) {
  double l = s->lambda, N = s->N;
  return 2 * asin(b / (N * l)) - 2 * asin(b / l);
}

double sqwi_chi1(const sqwi_speed *s, double b) {
  double l2 = s->lambda2, N2 = s->N2, b2 = b * b;
  double cos2_thc = 1 - b2 / N2;
  return -(b * N2 / sqrt(l2 - b2) + b / sqrt(N2 - b2) -
           b / sqrt(N2 * l2 - b2)) *
         cos2_thc;
}

/* Follows the pair: straight line of impact parameter b outside, refracted
 * at r = lambda into a line of impact parameter b/N, inelastic hit at
 * r = 1 (normal speed times e, tangential kept), straight line out,
 * refracted again at r = lambda.  chi = pi - (polar angle swept). */
double sqwi_chi_exact(const sqwi_speed *s, double b, double e) {
  double l = s->lambda, N = s->N;
  double c2 = s->c * s->c;
  double vin2 = c2 + 2.0;                 /* speed^2 inside the well  */
  double sin_thc = b / N, cos2_thc = 1 - sin_thc * sin_thc;
  double vout2 = vin2 * (sin_thc * sin_thc + e * e * cos2_thc);
  double L = sqrt(vin2) * sin_thc;        /* angular momentum / mass  */
  double p_out = L / sqrt(vout2);         /* impact parameter inside  */
  double vf2 = vout2 - 2.0;               /* speed^2 after leaving    */
  if (!(vf2 > 0)) return NAN;             /* bound pair: captured     */
  double b_f = L / sqrt(vf2);
  if (!(b_f < l)) return NAN;             /* reflected at the edge    */
  double swept = asin(b / l) + asin(b / N) - asin(b / (N * l)) +
                 asin(p_out) - asin(p_out / l) + asin(b_f / l);
  return M_PI - swept;
}
