/* rates.c - reduced integrals and the rates nu*(T), zeta*(T)
 * (PHYSICS.md sections 3 and 4). */
#include <math.h>

#include "internal.h"

static int plain_failure(sqw_error *err, int st, const char *what, double T) {
  return sqw_fail(err, st, "%s at T = %.17g: %s", what, T, sqw_strerror(st));
}

SQW_API int sqw_integrals_eval(const sqw_model *m, double T,
                               sqw_integrals *out, sqw_error *err) {
  int st;
  if ((st = sqw_check_model_T(err, m, T))) return st;
  if ((st = sqw_check_ptr(err, "out", out))) return st;
  sqw_integrals r;
  sqw_zeta1_closed(m, T, &r.zeta1);
  sqw_fn3 *nu[3] = {&r.nu0, &r.nu11, &r.nu12};
  for (int i = 0; i < 3; i++) {
    sqw_kernel k = (sqw_kernel)(SQW_K_NU0 + i);
    if ((st = sqw_outer_plain(m, k, T, nu[i], NULL)))
      return plain_failure(err, st, "collision integrals", T);
    double K = sqw_kernel_prefactor(m, k);
    nu[i]->value *= K;
    nu[i]->d1 *= K;
    nu[i]->d2 *= K;
  }
  if ((st = sqw_check_finite(err, "collision integrals", &r.zeta1.value,
                             sizeof r / sizeof(double))))
    return st;
  *out = r;
  return SQW_OK;
}

SQW_API int sqw_zeta1_quadrature(const sqw_model *m, double T, sqw_fn3 *out,
                                 sqw_error *err) {
  int st;
  if ((st = sqw_check_model_T(err, m, T))) return st;
  if ((st = sqw_check_ptr(err, "out", out))) return st;
  sqw_fn3 r;
  if ((st = sqw_outer_plain(m, SQW_K_ZETA1, T, &r, NULL)))
    return plain_failure(err, st, "zeta1 quadrature", T);
  double K = sqw_kernel_prefactor(m, SQW_K_ZETA1);
  out->value = K * r.value;
  out->d1 = K * r.d1;
  out->d2 = K * r.d2;
  return SQW_OK;
}

/* f = T^a g: value and two T-derivatives by the product rule. */
static sqw_fn3 times_power(double T, double a, sqw_fn3 g) {
  double Ta = pow(T, a);
  sqw_fn3 f = {Ta * g.value, Ta * (g.d1 + a * g.value / T),
               Ta * (g.d2 + 2 * a * g.d1 / T + a * (a - 1) * g.value / (T * T))};
  return f;
}

SQW_API int sqw_rates_eval(const sqw_model *m, double T, sqw_rates *out,
                           sqw_error *err) {
  int st;
  sqw_integrals I;
  if ((st = sqw_check_ptr(err, "out", out))) return st;
  if ((st = sqw_integrals_eval(m, T, &I, err))) return st;
  double d = m->delta, Pn = m->Pn;
  sqw_fn3 nu_red = {I.nu0.value + d * (I.nu11.value + I.nu12.value),
                    I.nu0.d1 + d * (I.nu11.d1 + I.nu12.d1),
                    I.nu0.d2 + d * (I.nu11.d2 + I.nu12.d2)};
  sqw_fn3 zeta_red = {d * I.zeta1.value, d * I.zeta1.d1, d * I.zeta1.d2};
  sqw_rates r;
  r.nu = times_power(T, -3.5, nu_red);
  r.zeta = times_power(T, -2.5, zeta_red);
  double *v[2] = {&r.nu.value, &r.zeta.value};
  for (int i = 0; i < 2; i++) {
    v[i][0] *= Pn;
    v[i][1] *= Pn;
    v[i][2] *= Pn;
  }
  if ((st = sqw_check_finite(err, "rates", &r.nu.value, 6)))
    return sqw_fail(err, SQW_ERANGE,
                    "rates at T = %.17g are not representable in double", T);
  *out = r;
  return SQW_OK;
}
