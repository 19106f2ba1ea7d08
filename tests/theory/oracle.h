/* SPDX-License-Identifier: GPL-3.0-or-later */
/* oracle.h - test-only oracles built on the library's internals. */
#ifndef SQW_TEST_ORACLE_H
#define SQW_TEST_ORACLE_H

#include "internal.h"

/* Inner b-integral B_k(c) of kernel k evaluated with the plain formulas of
 * geometry.c (no hard-sphere subtraction): oracle_inner.c. */
int sqw_inner_direct(const sqw_model *m, sqwi_kernel k, double c, double *out);

#endif
