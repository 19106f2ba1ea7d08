/* SPDX-License-Identifier: GPL-3.0-or-later */
/* errors.c - version, status codes and argument checks. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>

#include "internal.h"

SQW_API const char *sqw_version(void) { return SQW_VERSION_STRING; }
SQW_API int sqw_version_number(void) { return SQW_VERSION_NUMBER; }

SQW_API const char *sqw_strerror(int status) {
  switch (status) {
  case SQW_OK: return "success";
  case SQW_EINVAL: return "invalid argument";
  case SQW_ENOSOL: return "no solution exists";
  case SQW_ENOCONV: return "numerical method did not converge";
  case SQW_ENOMEM: return "out of memory";
  case SQW_ERANGE: return "result out of the representable range";
  default: return "unknown status";
  }
}

int sqw_fail(sqw_error *err, int status, const char *fmt, ...) {
  if (err) {
    va_list ap;
    err->status = status;
    va_start(ap, fmt);
    vsnprintf(err->message, sizeof err->message, fmt, ap);
    va_end(ap);
  }
  return status;
}

/* Describes the accepted interval, e.g. "need 0 < e <= 1". */
static void describe_range(char *buf, size_t n, const char *name, double lo,
                           int lo_closed, double hi, int hi_closed) {
  if (isinf(lo) && isinf(hi))
    snprintf(buf, n, "need a finite %s", name);
  else if (isinf(hi))
    snprintf(buf, n, "need %s %s %.17g", name, lo_closed ? ">=" : ">", lo);
  else if (isinf(lo))
    snprintf(buf, n, "need %s %s %.17g", name, hi_closed ? "<=" : "<", hi);
  else
    snprintf(buf, n, "need %.17g %s %s %s %.17g", lo, lo_closed ? "<=" : "<",
             name, hi_closed ? "<=" : "<", hi);
}

int sqw_check_range(sqw_error *err, const char *name, double x, double lo,
                    int lo_closed, double hi, int hi_closed) {
  int ok = isfinite(x) && (lo_closed ? x >= lo : x > lo) &&
           (hi_closed ? x <= hi : x < hi);
  if (ok) return SQW_OK;
  char range[160];
  describe_range(range, sizeof range, name, lo, lo_closed, hi, hi_closed);
  return sqw_fail(err, SQW_EINVAL, "%s = %.17g is out of range: %s", name, x,
                  range);
}

int sqw_check_ptr(sqw_error *err, const char *name, const void *p) {
  if (p) return SQW_OK;
  return sqw_fail(err, SQW_EINVAL, "%s is NULL: need a valid pointer", name);
}

int sqw_check_reserved(sqw_error *err, const char *name, const double *r) {
  for (int i = 0; i < SQW_RESERVED; i++)
    if (r[i] != 0)
      return sqw_fail(err, SQW_EINVAL,
                      "%s.reserved[%d] = %.17g: need 0 (initialise the struct "
                      "with its default or with = {0})",
                      name, i, r[i]);
  return SQW_OK;
}

int sqw_check_finite(sqw_error *err, const char *what, const double *v,
                     size_t n) {
  for (size_t i = 0; i < n; i++)
    if (!isfinite(v[i]))
      return sqw_fail(err, SQW_ENOCONV,
                      "%s: the computation gave a non-finite value", what);
  return SQW_OK;
}

int sqw_check_model_T(sqw_error *err, const sqw_model *m, double T) {
  int st;
  if ((st = sqw_check_ptr(err, "model", m))) return st;
  return sqw_check_range(err, "T", T, SQW_T_MIN, 1, SQW_T_MAX, 1);
}
