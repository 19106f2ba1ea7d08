/*
 * sqwell_cluster.h - cluster analysis of particle configurations
 *
 * Clusters in the sense of SIMULATION.md section 5: two particles belong
 * to one cluster when their centres are closer than a cutoff (the paper:
 * lambda d), with periodic, Lees-Edwards or wall boundaries; clusters are
 * the connected components.  The conventions of sqwell.h hold here too:
 * a status from every function that can fail, outputs written only on
 * success, `sqw_error *err` last (may be NULL), no global state.
 */
#ifndef SQWELL_CLUSTER_H
#define SQWELL_CLUSTER_H

#include <stddef.h>

#include "sqwell.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The simulation box. */
typedef struct sqw_cluster_box {
  double L[3];      /* box sides Lx, Ly, Lz, each > 0                                  */
  double shift;     /* Lees-Edwards: x-offset D(t) of the image box above in y, any real
                       (reduced mod Lx internally); 0 for plain periodic                */
  int periodic_y;   /* 1: periodic / Lees-Edwards in y; 0: walls in y (no wrap in y)    */
} sqw_cluster_box;

/* Summary of one configuration. */
typedef struct sqw_cluster_stats {
  size_t n;           /* particles                                                     */
  size_t n_clusters;  /* connected components                                          */
  size_t largest;     /* size of the largest cluster                                   */
  double M2;          /* sum_k k^2 c_k, c_k = n_k/N  (= sum over clusters s^2 / N)     */
} sqw_cluster_stats;

/* Clusters = connected components of "|r_i - r_j| < cutoff" (minimum image; across y the
 * Lees-Edwards rule of SIMULATION.md s.3: if dy > Ly/2 then dy -= Ly, dx -= shift; if
 * dy < -Ly/2 then dy += Ly, dx += shift; then wrap x and z). pos: 3n doubles x,y,z interleaved,
 * any coordinates (wrapped into the box internally). labels (n entries, may be NULL): cluster
 * index 0..n_clusters-1, numbered in order of each cluster's lowest particle index. size_hist
 * (n+1 entries, may be NULL): size_hist[k] = number of clusters of size k. Cost O(n) with a cell
 * list; allocates its own workspace (SQW_ENOMEM on failure). Needs cutoff > 0 and
 * cutoff < min(L)/2. Thread-safe, no global state.
 *
 * Details of this implementation:
 *  - The comparison is strict: a pair exactly at the cutoff is not joined.
 *  - With walls (periodic_y = 0) y is used as given, whatever its range;
 *    box->shift is then ignored (but must still be finite).
 *  - n = 0 is valid (pos may then be NULL): SQW_OK with n = n_clusters =
 *    largest = 0, M2 = 0 (the empty sum) and size_hist[0] = 0.
 *  - out must not be NULL.  Since cluster sizes add up to n, M1 = sum k c_k
 *    = 1 exactly for n > 0.
 *  - SQW_EINVAL, naming the parameter, for: pos NULL with n > 0, a
 *    non-finite coordinate (its index in pos), box or out NULL, L[i] not
 *    finite and > 0, a non-finite shift, periodic_y not 0 or 1, cutoff
 *    not in (0, min(L)/2). */
SQW_API int sqw_clusters(const double *pos, size_t n, const sqw_cluster_box *box,
                         double cutoff, size_t *labels, size_t *size_hist,
                         sqw_cluster_stats *out, sqw_error *err);

#ifdef __cplusplus
}
#endif

#endif
