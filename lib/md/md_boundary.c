/* SPDX-License-Identifier: GPL-3.0-or-later */
/* md_boundary.c - the boundary kinds' one name table and its parser
 * (include/sqwell_md.h): every front end reads its words from here. */
#include <math.h>
#include <string.h>

#include "internal.h"
#include "sqwell_cluster.h"
#include "sqwell_md.h"

static const char *const names[SQW_MD_BOUNDARY_KINDS] = {SQW_MD_BOUNDARY_NAMES};

/* the table is indexed by value: a kind added to the enum but not here
 * (or the other way round) does not compile */
_Static_assert(SQW_MD_LEES_EDWARDS == 0 && SQW_MD_PERIODIC == 1 && SQW_MD_WALLS == 2 &&
                   sizeof names / sizeof names[0] == SQW_MD_BOUNDARY_KINDS,
               "SQW_MD_BOUNDARY_NAMES follows sqw_md_boundary");

SQW_API const char *sqw_md_boundary_name(sqw_md_boundary b) {
  return (int)b >= 0 && (int)b < SQW_MD_BOUNDARY_KINDS ? names[b] : NULL;
}

static const sqw_md_shear shears[SQW_MD_BOUNDARY_KINDS] = {
    SQW_MD_SHEAR_IMPOSED, SQW_MD_SHEAR_NONE, SQW_MD_SHEAR_DRIVEN};

SQW_API int sqw_md_boundary_shear(sqw_md_boundary b) {
  return sqw_md_boundary_name(b) ? (int)shears[b] : -1;
}

SQW_API int sqw_md_boundary_parse(const char *name, sqw_md_boundary *out, sqw_error *err) {
  int st;
  if ((st = sqwi_check_ptr(err, "out", out)) || (st = sqwi_check_ptr(err, "boundary", name)))
    return st;
  for (int k = 0; k < SQW_MD_BOUNDARY_KINDS; k++)
    if (strcmp(name, names[k]) == 0) {
      *out = (sqw_md_boundary)k;
      return SQW_OK;
    }
  /* the name as given, cut to what the message holds */
  return sqwi_fail_param(err, SQW_EINVAL, "boundary", -1, NAN,
                         "boundary = '%.64s' is not a boundary kind: need %s, %s or %s", name,
                         names[0], names[1], names[2]);
}

SQW_API int sqw_md_boundary_box(sqw_md_boundary b, const double L[3], double shift,
                                sqw_cluster_box *out, sqw_error *err) {
  int st;
  if ((st = sqwi_check_ptr(err, "L", L)) || (st = sqwi_check_ptr(err, "out", out))) return st;
  if (!sqw_md_boundary_name(b))
    return sqwi_fail_param(err, SQW_EINVAL, "boundary", -1, (double)(int)b,
                           "boundary = %d is not a boundary kind", (int)b);
  sqw_cluster_box box = {{L[0], L[1], L[2]}, b == SQW_MD_LEES_EDWARDS ? shift : 0,
                         b != SQW_MD_WALLS};
  *out = box;
  return SQW_OK;
}
