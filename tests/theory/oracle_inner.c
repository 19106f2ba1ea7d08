/* SPDX-License-Identifier: GPL-3.0-or-later */
/* oracle_inner.c - the inner b-integrals straight from the spec's
 * formulas (docs/physics.md sections 2-3, geometry.c's plain chi0, chi1), no
 * rewriting and no hard-sphere subtraction: the tests' oracle of
 * kernels.c.  Not part of the library. */
#include <math.h>

#include "oracle.h"

/* ------------------------------------------------------------------ */

typedef struct direct_ctx {
  const sqw_speed *s;
  sqw_kernel k;
  double bmax;
  int grazing_band;
} direct_ctx;

static double direct_integrand(double th, void *p) {
  const direct_ctx *dc = p;
  const sqw_speed *s = dc->s;
  double scale = dc->grazing_band ? s->lambda : dc->bmax;
  double b = scale * sin(th), jac = scale * cos(th);
  if (dc->grazing_band) {
    double ch = sqw_chi0_grazing(s, b);
    return b * sin(ch) * sin(ch) * jac;
  }
  double chi = sqw_chi0_core(s, b), Nb2 = s->N2 - b * b;
  switch (dc->k) {
  case SQW_K_ZETA1: return b * Nb2 * jac;
  case SQW_K_NU0: return b * sin(chi) * sin(chi) * jac;
  case SQW_K_NU11: {
    double ch = cos(chi / 2);
    return b * Nb2 * (1 - 3 * ch * ch) * jac;
  }
  case SQW_K_NU12: return b * sqw_chi1(s, b) * sin(2 * chi) * jac;
  default: return 0;
  }
}

int sqw_inner_direct(const sqw_model *m, sqw_kernel k, double c,
                     double *out) {
  sqw_speed s;
  sqw_speed_init(&s, c, m->cl2 - c * c, m->p.lambda, m->cl2);
  direct_ctx dc = {&s, k, s.grazing ? s.N : s.lambda, 0};
  sqw_quad_result r;
  int st = sqw_quad(direct_integrand, &dc, 0, M_PI_2, 0, 1e-14, 1e-16, &r);
  double total = r.value;
  if (k == SQW_K_NU0 && s.grazing) {
    dc.grazing_band = 1;
    int st2 = sqw_quad(direct_integrand, &dc, asin(s.N / s.lambda), M_PI_2,
                       0, 1e-14, 1e-16, &r);
    total += r.value;
    if (st == SQW_OK) st = st2;
  }
  *out = total;
  return st;
}
