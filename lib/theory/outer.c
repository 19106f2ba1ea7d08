/* SPDX-License-Identifier: GPL-3.0-or-later */
/* outer.c - the plain path's outer c-integrals of the reduced collision
 * integrals (docs/physics.md section 3): Int_0^inf c^p w(c) B_k(c) dc and two
 * T-derivatives, with B_k from kernels.c at every node.
 *
 * B_k(c) has a (c - c_lambda)^(3/2)-type kink at c_lambda; the c-range is
 * split there and c = c_lambda -+ u^2 makes each side smooth in u.  The
 * Gaussian tail beyond c^2 = 140 T is below 1e-20 of the integral for
 * every moment used here and is dropped.
 * T-derivatives: d/dT w = c^2/(2T^2) w, d2/dT2 w = (c^4/(4T^4) - c^2/T^3) w.
 */
#include <math.h>

#include "internal.h"

#define OUTER_EPSREL 2e-12
#define OUTER_EPSFLOOR 1e-15

/* ------------------------------------------------------------------ */

/* c^p d^j/dT^j w(c) for j = 0, 1, 2. */
static double weight(double c, int p, int j, double T) {
  double c2 = c * c, P[3];
  sqwi_dT_factors(c2, T, P);
  return pow(c, p) * exp(-c2 / (2 * T)) * P[j];
}

typedef struct outer_ctx {
  const sqw_model *m;
  sqwi_kernel k;
  int p, j;
  double T;
  int side; /* 0: c = u, 1: c = cl - u^2, 2: c = cl + u^2 */
  int status;
  long nevals;
} outer_ctx;

static double outer_integrand(double u, void *p) {
  outer_ctx *oc = p;
  const sqw_model *m = oc->m;
  double c, cl2mc2, jac = 1;
  switch (oc->side) {
  case 1:
  case 2:
    c = sqwi_c_near_cl(m->cl, oc->side == 1 ? -1 : 1, u, &cl2mc2);
    jac = 2 * u;
    break;
  default:
    c = u;
    cl2mc2 = m->cl2 - c * c;
  }
  if (!(c > 1e-100) || jac == 0) return 0; /* integrand ~ c^3 there */
  double w = weight(c, oc->p, oc->j, oc->T);
  if (w == 0) return 0;
  sqwi_speed s;
  sqwi_speed_init(&s, c, cl2mc2, m->p.lambda, m->cl2);
  double B;
  int st = sqwi_inner_at(&s, oc->k, SQWI_INNER_EPSREL, &B, &oc->nevals);
  if (st != SQW_OK) {
    oc->status = st;
    return 0;
  }
  return w * B * jac;
}

/* One moment Int c^p d^j w/dT^j B_k dc over the split range. */
static int outer_moment(const sqw_model *m, sqwi_kernel k, int j, double T,
                        double *out, long *nevals) {
  outer_ctx oc = {m, k, sqwi_kernel_cpow(k), j, T, 0, SQW_OK, 0};
  double cmax = sqrt(SQWI_TAIL_C2 * T);
  sqwi_quad_result r;
  double total = 0;
  int st;
  if (cmax <= m->cl) {
    oc.side = 0;
    st = sqwi_quad(outer_integrand, &oc, 0, cmax, 0, OUTER_EPSREL,
                  OUTER_EPSFLOOR, &r);
    total = r.value;
  } else {
    /* Both sides together reach the tolerance: each gets half of it. */
    oc.side = 1;
    st = sqwi_quad(outer_integrand, &oc, 0, sqrt(m->cl), 0, OUTER_EPSREL / 2,
                  OUTER_EPSFLOOR, &r);
    double below = r.value, below_abs = r.resabs;
    if (st == SQW_OK) {
      oc.side = 2;
      st = sqwi_quad(outer_integrand, &oc, 0, sqrt(cmax - m->cl),
                    OUTER_EPSREL / 2 * fabs(below) + OUTER_EPSFLOOR * below_abs,
                    OUTER_EPSREL / 2, OUTER_EPSFLOOR, &r);
    }
    total = below + r.value;
  }
  if (nevals) *nevals += oc.nevals + r.nevals;
  if (st == SQW_OK) st = oc.status;
  *out = total;
  return st;
}

int sqwi_outer_plain(const sqw_model *m, sqwi_kernel k, double T, int nderiv,
                    sqw_fn3 *out, long *nevals) {
  double v[3] = {NAN, NAN, NAN};
  for (int j = 0; j <= nderiv && j < 3; j++) {
    int st = outer_moment(m, k, j, T, &v[j], nevals);
    if (st != SQW_OK) return st;
  }
  out->value = v[0];
  out->d1 = v[1];
  out->d2 = v[2];
  return SQW_OK;
}
