/* SPDX-License-Identifier: GPL-3.0-or-later */
/* oracle_inner.c - the inner b-integrals straight from the spec's
 * formulas (docs/physics.md sections 2-3, geometry.c's plain chi0, chi1), no
 * rewriting and no hard-sphere subtraction: the tests' oracle of
 * kernels.c.  Not part of the library. */
#include <math.h>

#include "oracle.h"

/* ------------------------------------------------------------------ */

typedef struct direct_ctx {
  const sqwi_speed *s;
  sqwi_kernel k;
  double bmax;
  int grazing_band;
} direct_ctx;

static double direct_integrand(double th, void *p) {
  const direct_ctx *dc = p;
  const sqwi_speed *s = dc->s;
  double scale = dc->grazing_band ? s->lambda : dc->bmax;
  double b = scale * sin(th), jac = scale * cos(th);
  if (dc->grazing_band) {
    double ch = sqwi_chi0_grazing(s, b);
    return b * sin(ch) * sin(ch) * jac;
  }
  double chi = sqwi_chi0_core(s, b), Nb2 = s->N2 - b * b;
  switch (dc->k) {
  case SQWI_K_ZETA1: return b * Nb2 * jac;
  case SQWI_K_NU0: return b * sin(chi) * sin(chi) * jac;
  case SQWI_K_NU11: {
    double ch = cos(chi / 2);
    return b * Nb2 * (1 - 3 * ch * ch) * jac;
  }
  case SQWI_K_NU12: return b * sqwi_chi1(s, b) * sin(2 * chi) * jac;
  default: return 0;
  }
}

int sqw_inner_direct(const sqw_model *m, sqwi_kernel k, double c,
                     double *out) {
  sqwi_speed s;
  sqwi_speed_init(&s, c, m->cl2 - c * c, m->p.lambda, m->cl2);
  direct_ctx dc = {&s, k, s.grazing ? s.N : s.lambda, 0};
  sqwi_quad_result r;
  int st = sqwi_quad(direct_integrand, &dc, 0, M_PI_2, 0, 1e-14, 1e-16, &r);
  double total = r.value;
  if (k == SQWI_K_NU0 && s.grazing) {
    dc.grazing_band = 1;
    int st2 = sqwi_quad(direct_integrand, &dc, asin(s.N / s.lambda), M_PI_2,
                       0, 1e-14, 1e-16, &r);
    total += r.value;
    if (st == SQW_OK) st = st2;
  }
  *out = total;
  return st;
}
