/* SPDX-License-Identifier: GPL-3.0-or-later */
/* representable.c - the test every theory result passes before it is
 * returned: a subnormal number carries fewer digits than the others, and
 * an underflow to 0 or an overflow to inf is no number at all. */
#include <float.h>
#include <math.h>

#include "internal.h"

int sqwi_normal(const double *v, size_t n, int zero_ok) {
  for (size_t i = 0; i < n; i++) {
    double a = fabs(v[i]);
    if (!isfinite(a) || (a < DBL_MIN && !(zero_ok && a == 0))) return SQW_ERANGE;
  }
  return SQW_OK;
}
