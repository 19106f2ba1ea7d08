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
  case SQW_EIO: return "a file could not be written";
  default: return "unknown status";
  }
}

/* Every field, so that a caller's err never holds a stale part of an
 * earlier failure. */
static void fill(sqw_error *err, int status, const char *param,
                 long long index, double value, const char *fmt, va_list ap) {
  err->status = status;
  vsnprintf(err->message, sizeof err->message, fmt, ap);
  /* fields as the C API spells them in its docs: opts->t_lo is opts.t_lo */
  size_t k = 0;
  for (const char *c = param; *c && k + 1 < sizeof err->param; c++) {
    if (c[0] == '-' && c[1] == '>') err->param[k++] = '.', c++;
    else err->param[k++] = *c;
  }
  err->param[k] = 0;
  err->index = index;
  err->value = value;
  err->lo = err->hi = NAN;
  err->lo_closed = err->hi_closed = 0;
  for (int i = 0; i < SQW_RESERVED; i++) err->reserved[i] = 0;
}

int sqwi_fail(sqw_error *err, int status, const char *fmt, ...) {
  if (err) {
    va_list ap;
    va_start(ap, fmt);
    fill(err, status, "", -1, NAN, fmt, ap);
    va_end(ap);
  }
  return status;
}

int sqwi_fail_param(sqw_error *err, int status, const char *param,
                   long long index, double value, const char *fmt, ...) {
  if (err) {
    va_list ap;
    va_start(ap, fmt);
    fill(err, status, param, index, value, fmt, ap);
    va_end(ap);
  }
  return status;
}

int sqwi_fail_range(sqw_error *err, int status, double lo, int lo_closed, double hi,
                   int hi_closed) {
  if (err) {
    err->lo = lo, err->hi = hi;
    err->lo_closed = lo_closed, err->hi_closed = hi_closed;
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

int sqwi_check_range(sqw_error *err, const char *name, double x, double lo,
                    int lo_closed, double hi, int hi_closed) {
  return sqwi_check_range_at(err, name, -1, x, lo, lo_closed, hi, hi_closed);
}

int sqwi_check_range_at(sqw_error *err, const char *name, long long index, double x, double lo,
                        int lo_closed, double hi, int hi_closed) {
  int ok = isfinite(x) && (lo_closed ? x >= lo : x > lo) &&
           (hi_closed ? x <= hi : x < hi);
  if (ok) return SQW_OK;
  char range[160], what[96];
  describe_range(range, sizeof range, name, lo, lo_closed, hi, hi_closed);
  if (index >= 0) snprintf(what, sizeof what, "%s[%lld]", name, index);
  else snprintf(what, sizeof what, "%s", name);
  sqwi_fail_param(err, SQW_EINVAL, name, index, x, "%s = %.17g is out of range: %s",
                 what, x, range);
  if (err) {
    err->lo = lo, err->hi = hi;
    err->lo_closed = lo_closed, err->hi_closed = hi_closed;
  }
  return SQW_EINVAL;
}

int sqwi_check_ptr(sqw_error *err, const char *name, const void *p) {
  if (p) return SQW_OK;
  return sqwi_fail_param(err, SQW_EINVAL, name, -1, NAN,
                        "%s is NULL: need a valid pointer", name);
}

int sqwi_check_reserved(sqw_error *err, const char *name, const double *r) {
  return sqwi_check_reserved_n(err, name, r, SQW_RESERVED);
}

int sqwi_check_reserved_n(sqw_error *err, const char *name, const double *r, int n) {
  for (int i = 0; i < n; i++)
    if (r[i] != 0) {
      char field[32];
      snprintf(field, sizeof field, "%s.reserved", name);
      return sqwi_fail_param(err, SQW_EINVAL, field, i, r[i],
                            "%s.reserved[%d] = %.17g: need 0 (initialise the "
                            "struct with its default or with = {0})",
                            name, i, r[i]);
    }
  return SQW_OK;
}

int sqwi_check_finite(sqw_error *err, const char *what, const double *v,
                     size_t n) {
  for (size_t i = 0; i < n; i++)
    if (!isfinite(v[i]))
      return sqwi_fail(err, SQW_ENOCONV,
                      "%s: the computation gave a non-finite value", what);
  return SQW_OK;
}

int sqwi_check_model_T(sqw_error *err, const sqw_model *m, double T) {
  int st;
  if ((st = sqwi_check_ptr(err, "model", m))) return st;
  return sqwi_check_range(err, "T", T, SQW_T_MIN, SQWI_CLOSED, SQW_T_MAX, SQWI_CLOSED);
}
