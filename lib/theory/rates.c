/* SPDX-License-Identifier: GPL-3.0-or-later */
/* rates.c - reduced integrals and the rates nu*(T), zeta*(T)
 * (docs/physics.md sections 3 and 4). */
#include <float.h>
#include <math.h>

#include "internal.h"

int sqwi_integrals_n(const sqw_model *m, double T, int nderiv,
                    sqw_integrals *out, long *nevals) {
  sqw_integrals r;
  if (m->fast) sqwi_zeta1_fast(m, T, nderiv, &r.zeta1);
  else sqwi_zeta1_closed(m, T, &r.zeta1);
  sqw_fn3 *nu[3] = {&r.nu0, &r.nu11, &r.nu12};
  if (m->fast) {
    sqw_fn3 v[3];
    int st = sqwi_outer_fast(m, T, nderiv, v, nevals);
    if (st) return st;
    for (int i = 0; i < 3; i++) *nu[i] = v[i];
  }
  for (int i = 0; i < 3; i++) {
    sqwi_kernel k = (sqwi_kernel)(SQWI_K_NU0 + i);
    if (!m->fast) {
      int st = sqwi_outer_plain(m, k, T, nderiv, nu[i], nevals);
      if (st) return st;
    }
    double K = sqwi_kernel_prefactor(m, k);
    nu[i]->value *= K;
    nu[i]->d1 *= K;
    nu[i]->d2 *= K;
  }
  *out = r;
  return SQW_OK;
}

static int integral_failure(sqw_error *err, int st, const char *what,
                            double T) {
  return sqwi_fail(err, st, "%s at T = %.17g: %s", what, T, sqw_strerror(st));
}

SQW_API int sqw_integrals_eval(const sqw_model *m, double T,
                               sqw_integrals *out, sqw_error *err) {
  int st;
  if ((st = sqwi_check_model_T(err, m, T))) return st;
  if ((st = sqwi_check_ptr(err, "out", out))) return st;
  sqw_integrals r;
  if ((st = sqwi_integrals_n(m, T, 2, &r, NULL)))
    return integral_failure(err, st, "collision integrals", T);
  if ((st = sqwi_check_finite(err, "collision integrals", &r.zeta1.value,
                             sizeof r / sizeof(double))))
    return st;
  if (sqwi_normal(&r.zeta1.value, sizeof r / sizeof(double), 1))
    return sqwi_fail(err, SQW_ERANGE,
                    "collision integrals at T = %.17g: a value below %g "
                    "(subnormal: not representable to double precision)", T, DBL_MIN);
  *out = r;
  return SQW_OK;
}

int sqwi_zeta1_quadrature(const sqw_model *m, double T, sqw_fn3 *out,
                         sqw_error *err) {
  int st;
  if ((st = sqwi_check_model_T(err, m, T))) return st;
  if ((st = sqwi_check_ptr(err, "out", out))) return st;
  sqw_fn3 r;
  if ((st = sqwi_outer_plain(m, SQWI_K_ZETA1, T, 2, &r, NULL)))
    return integral_failure(err, st, "zeta1 quadrature", T);
  double K = sqwi_kernel_prefactor(m, SQWI_K_ZETA1);
  out->value = K * r.value;
  out->d1 = K * r.d1;
  out->d2 = K * r.d2;
  return SQW_OK;
}

/* f = scale T^a g, Ta = T^a: value and two T-derivatives by the product
 * rule. */
static sqw_fn3 times_power(double T, double a, double Ta, double scale,
                           sqw_fn3 g) {
  Ta *= scale;
  sqw_fn3 f = {Ta * g.value, Ta * (g.d1 + a * g.value / T),
               Ta * (g.d2 + 2 * a * g.d1 / T + a * (a - 1) * g.value / (T * T))};
  return f;
}

int sqwi_rates_n(const sqw_model *m, double T, int nderiv, sqw_rates *out,
                long *nevals) {
  double d = m->delta;
  sqw_fn3 nu_red, zeta1;
  /* The fast path's common case: the model's own series of nu* (its
   * three kernels added) and zeta1 from one exponential. */
  if (m->nu && nderiv <= 1 && sqwi_fast_nu(m->nu, T, &nu_red) == SQW_OK) {
    sqwi_zeta1_fast(m, T, nderiv, &zeta1);
    if (nevals) *nevals += 1;
  } else {
    sqw_integrals I;
    int st = sqwi_integrals_n(m, T, nderiv, &I, nevals);
    if (st) return st;
    nu_red.value = I.nu0.value + d * (I.nu11.value + I.nu12.value);
    nu_red.d1 = I.nu0.d1 + d * (I.nu11.d1 + I.nu12.d1);
    nu_red.d2 = I.nu0.d2 + d * (I.nu11.d2 + I.nu12.d2);
    zeta1 = I.zeta1;
  }
  double Tm25 = 1 / (T * T * sqrt(T)); /* T^(-5/2) without pow() */
  out->nu = times_power(T, -3.5, Tm25 / T, m->Pn, nu_red);
  out->zeta = times_power(T, -2.5, Tm25, m->Pn * d, zeta1);
  /* normal numbers or 0 (zeta = 0 exactly at e = 1): never subnormal */
  if (sqwi_normal(&out->nu.value, 1 + (size_t)nderiv, 1) ||
      sqwi_normal(&out->zeta.value, 1 + (size_t)nderiv, 1))
    return SQW_ERANGE;
  return SQW_OK;
}

SQW_API int sqw_rates_eval(const sqw_model *m, double T, sqw_rates *out,
                           sqw_error *err) {
  int st;
  if ((st = sqwi_check_model_T(err, m, T))) return st;
  if ((st = sqwi_check_ptr(err, "out", out))) return st;
  sqw_rates r;
  st = sqwi_rates_n(m, T, 2, &r, NULL);
  if (st == SQW_ERANGE)
    return sqwi_fail(err, st,
                    "rates at T = %.17g are not representable in double", T);
  if (st) return integral_failure(err, st, "rates", T);
  *out = r;
  return SQW_OK;
}
